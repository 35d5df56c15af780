#include "damper/orifice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "damper/fast_tanh.hpp"

namespace raildyn::damper {
namespace {

constexpr double kThinShortBoundary = 2.0;   // l/d_h
constexpr double kLongBoundary = 10.0;       // l/d_h
constexpr double kBoundaryBand = 0.1;        // forced classes may reach this far past 2
constexpr double kMaxForcedThin = kThinShortBoundary + kBoundaryBand;   // l/d_h = 2.1
constexpr double kMinForcedShort = kThinShortBoundary - kBoundaryBand;  // l/d_h = 1.9
constexpr double kMinTanhValue = 0.95;       // tanh(C_b) at λ = λ_crit, eq. (8)

void add(ParameterErrors& errors, std::string field, std::string message) {
  errors.emplace_back("hydraulic damper", std::move(field), std::move(message));
}

std::string field_of(std::string_view name, std::string_view field) {
  return std::string(name) + "." + std::string(field);
}

}  // namespace

OrificeClass orifice_class_for(double length_ratio) {
  if (!(length_ratio >= 0.0) || length_ratio > kLongBoundary) return OrificeClass::automatic;
  return length_ratio < kThinShortBoundary ? OrificeClass::thin_bladed : OrificeClass::short_tube;
}

bool near_class_boundary(double length_ratio) {
  // The same bounds as the forced classes' checks below: the warning band is where both may be forced.
  return length_ratio >= kMinForcedShort && length_ratio <= kMaxForcedThin;
}

void check_flow_law(const FlowLawParams& law, ParameterErrors& errors) {
  if (!(law.critical_flow_number > 0.0))
    add(errors, "flow_law.critical_flow_number", expected_got("> 0", law.critical_flow_number));
  // tanh(C_b) >= 0.95 written as C_b >= atanh(0.95) = 1.83178 (tanh is increasing).
  static const double min_tanh_coefficient = std::atanh(kMinTanhValue);
  if (!(law.tanh_coefficient >= min_tanh_coefficient))
    add(errors, "flow_law.tanh_coefficient",
        expected_got("C_b >= atanh(0.95) = " + number(min_tanh_coefficient) +
                         " so that tanh(C_b) >= 0.95 at the critical flow number (eq. 8)",
                     law.tanh_coefficient) +
            " (tanh(C_b) = " + number(std::tanh(law.tanh_coefficient)) + ")");
  if (!(law.short_law_switch > 0.0))
    add(errors, "flow_law.short_law_switch", expected_got("> 0", law.short_law_switch));
}

void check_orifice(const OrificeParams& params, std::string_view name, ParameterErrors& errors) {
  if (!(params.diameter > 0.0)) add(errors, field_of(name, "diameter"), expected_got("> 0 m", params.diameter, "m"));
  if (!(params.length >= 0.0)) add(errors, field_of(name, "length"), expected_got(">= 0 m", params.length, "m"));
  if (!(params.diameter > 0.0) || !(params.length >= 0.0)) return;  // no l/d
  const double ratio = params.length / params.diameter;
  const std::string at_ratio = " (l/d = " + number(ratio) + ")";
  if (ratio > kLongBoundary) {
    add(errors, field_of(name, "length"),
        expected_got("l/d <= 10, a length <= " + number(kLongBoundary * params.diameter) +
                         " m at this diameter (long orifices are out of the model's scope, "
                         "docs/theory/damper.md#flow-number); shorten it or widen the diameter",
                     params.length, "m") +
            at_ratio);
    return;
  }
  if (params.forced_class == OrificeClass::thin_bladed && ratio > kMaxForcedThin)
    add(errors, field_of(name, "length"),
        expected_got("l/d <= 2.1 for the thin-bladed law (eq. 9 is fitted below 2), a length <= " +
                         number(kMaxForcedThin * params.diameter) + " m at this diameter",
                     params.length, "m") +
            at_ratio);
  if (params.forced_class == OrificeClass::short_tube && ratio < kMinForcedShort)
    add(errors, field_of(name, "length"),
        expected_got("l/d >= 1.9 for a forced short class (eq. 10 holds from 2), a length >= " +
                         number(kMinForcedShort * params.diameter) + " m at this diameter",
                     params.length, "m") +
            at_ratio);
}

Orifice::Orifice(const OrificeParams& params, const FlowLawParams& law, std::string_view name)
    : laminar_law_(law.laminar_law), diameter_(params.diameter) {
  ParameterErrors errors;
  check_flow_law(law, errors);
  check_orifice(params, name, errors);
  if (!errors.empty()) throw errors.front();
  length_ratio_ = params.length / params.diameter;
  class_ = params.forced_class == OrificeClass::automatic ? orifice_class_for(length_ratio_) : params.forced_class;
  area_ = std::numbers::pi * diameter_ * diameter_ / 4.0;
  // Eq. (9), piecewise linear; continued past 2 only within the forced band.
  thin_limit_ = length_ratio_ <= 1.0 ? 0.61 + 0.17 * length_ratio_
                                     : 0.78 + 0.03 * (length_ratio_ - 1.0);
  thin_scale_ = law.tanh_coefficient / law.critical_flow_number;
  inverse_limit_ = 1.0 / (0.827 - 0.0085 * length_ratio_);  // eq. (11)
  laminar_term_ = 20.0 * (1.0 + 2.25 * length_ratio_);      // eq. (10)
  switch_number_ = law.short_law_switch;
  // Eqs. (12)-(13): continuity at the switch.
  const double at_switch = switch_number_ / (switch_number_ * inverse_limit_ + laminar_term_);
  laminar_factor_ = laminar_law_ == LaminarLaw::linear ? at_switch / switch_number_
                                                       : at_switch / std::sqrt(switch_number_);
}

double Orifice::thin_coefficient(double flow_number) const {
  return thin_limit_ * fast_tanh(thin_scale_ * flow_number);
}

double Orifice::short_coefficient(double flow_number) const {
  if (flow_number < switch_number_) {
    return laminar_law_ == LaminarLaw::linear ? laminar_factor_ * flow_number
                                              : laminar_factor_ * std::sqrt(flow_number);
  }
  // Eq. (10) multiplied through by λ: no division by λ (or ΔP).
  return flow_number / (flow_number * inverse_limit_ + laminar_term_);
}

double Orifice::flow_coefficient(double flow_number) const {
  return class_ == OrificeClass::short_tube ? short_coefficient(flow_number)
                                            : thin_coefficient(flow_number);
}

OrificeFlow Orifice::flow(double pressure_difference, const MeanFluid& fluid,
                          double area_fraction) const {
  // Ideal jet velocity sqrt(2|ΔP|/ρ) [m/s]; λ and C_q follow without dividing by ΔP.
  const double jet_velocity = std::sqrt(2.0 * std::abs(pressure_difference) / fluid.density);
  OrificeFlow out;
  out.flow_number = diameter_ * jet_velocity / fluid.kinematic_viscosity;  // eq. (5)
  out.flow_coefficient = flow_coefficient(out.flow_number);
  const double magnitude = out.flow_coefficient * area_fraction * area_ * jet_velocity;  // eq. (3)
  out.volume_flow = pressure_difference < 0.0 ? -magnitude : magnitude;
  out.mass_flow = fluid.density * out.volume_flow;
  return out;
}

namespace {
OrificeParams forced_thin(OrificeParams params) {
  params.forced_class = OrificeClass::thin_bladed;
  return params;
}
}  // namespace

OneWayValve::OneWayValve(const OrificeParams& params, const FlowLawParams& law,
                         double opening_start, double opening_range, std::string_view name)
    : orifice_(forced_thin(params), law, name),
      opening_start_(opening_start),
      opening_range_(opening_range) {}

double OneWayValve::opening_fraction(double pressure_difference) const {
  return std::clamp((pressure_difference - opening_start_) / opening_range_, 0.0, 1.0);
}

OrificeFlow OneWayValve::flow(double pressure_difference, const MeanFluid& fluid) const {
  if (!(pressure_difference > opening_start_)) return {};
  return orifice_.flow(pressure_difference, fluid, opening_fraction(pressure_difference));
}

}  // namespace raildyn::damper

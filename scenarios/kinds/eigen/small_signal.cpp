#include "scenarios/kinds/eigen/small_signal.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include <fmt/format.h>

#include "scenarios/input/damper_loader.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::eigen {

namespace {

/// Opening range of a closed check valve [Pa]: its area grows as ΔP/range, so at
/// a small-signal ΔP of 10 kPa it opens 1e-8 of its area and its flow (∝ area·ΔP
/// at low flow numbers) has no slope at ΔP = 0. The damper has no valve switch;
/// with the production range (0.1 bar) the one-sided ΔP² flow makes the
/// central-difference slope proportional to the step (a real eigenvalue of
/// +18 1/s at rest with the default step, +1800 1/s with 100 times it).
constexpr double kClosedValveRange = 1e12;

}  // namespace

vehicle::VehicleParams small_signal_params(const vehicle::VehicleParams& params) {
  vehicle::VehicleParams out = params;
  for (vehicle::ElementParams& e : out.elements) {
    if (const auto* b = std::get_if<vehicle::BilinearDamperParams>(&e.params)) {
      vehicle::SpringDamperParams linear;
      linear.damping[b->axis] = b->low_speed_damping;
      e.params = linear;
      continue;
    }
    auto* yd = std::get_if<vehicle::LineDamperParams>(&e.params);
    if (yd == nullptr) continue;
    if (auto* h = std::get_if<damper::HydraulicDamperParams>(&yd->model)) {
      if (h->flow_law.laminar_law == damper::LaminarLaw::paper_sqrt)
        throw std::invalid_argument("force element '" + e.name +
                                    "': flow_law.laminar_law: paper_sqrt has no derivative at zero flow; eigen "
                                    "needs laminar_law: linear (docs/theory/vehicle.md#linearization, "
                                    "small-signal laws)");
      h->friction.enabled = false;
      h->check_valve.opening_pressure_difference = kClosedValveRange;
    }
  }
  return out;
}

damper::MaxwellDamperParams maxwell_of_first_harmonic(double dynamic_stiffness, double dynamic_damping,
                                                       double frequency) {
  const double omega = 2.0 * M_PI * frequency;
  const std::complex<double> compliance = 1.0 / std::complex<double>(dynamic_stiffness, omega * dynamic_damping);
  const double ks = 1.0 / compliance.real(), c = -1.0 / (omega * compliance.imag());
  if (!(ks > 0.0) || !(c > 0.0) || !std::isfinite(ks) || !std::isfinite(c))
    throw std::invalid_argument(fmt::format(
        "first harmonic k' = {:.4g} N/m, c' = {:.4g} N*s/m at {:.4g} Hz is not a Maxwell element (k_s {:.4g}, c {:.4g})",
        dynamic_stiffness, dynamic_damping, frequency, ks, c));
  damper::MaxwellDamperParams m;
  m.law = damper::DashpotLawKind::linear;
  m.damping = c;
  m.series_stiffness = ks;
  m.parallel_stiffness = 0.0;
  return m;
}

bool is_nonlinear_damper(const vehicle::DamperModelParams& model) {
  const auto* m = std::get_if<damper::MaxwellDamperParams>(&model);
  return m == nullptr || m->law != damper::DashpotLawKind::linear;
}

std::vector<EquivalentDamper> equivalent_yaw_dampers(vehicle::VehicleParams& linearized,
                                                     const vehicle::VehicleParams& as_built, double amplitude,
                                                     double frequency, DescribingFunctionStore& dampers) {
  if (linearized.elements.size() != as_built.elements.size())
    throw std::invalid_argument("equivalent_yaw_dampers: the linearized vehicle has other elements than the one as built");
  std::vector<EquivalentDamper> out;
  for (std::size_t i = 0; i < linearized.elements.size(); ++i) {
    vehicle::ElementParams& e = linearized.elements[i];
    auto* yd = std::get_if<vehicle::LineDamperParams>(&e.params);
    if (yd == nullptr) continue;
    const vehicle::ElementParams& built = as_built.elements[i];
    const auto* built_damper = std::get_if<vehicle::LineDamperParams>(&built.params);
    if (built.name != e.name || built_damper == nullptr)
      throw std::invalid_argument("equivalent_yaw_dampers: element " + e.name + " differs in the vehicle as built");
    if (!is_nonlinear_damper(built_damper->model)) continue;
    characterization::SteadyFirstHarmonic h;
    try {
      h = dampers.first_harmonic(built_damper->model, amplitude, frequency);
    } catch (const std::runtime_error& x) {
      throw std::runtime_error(fmt::format("equivalent linearization of '{}': {}", e.name, x.what()));
    }
    const damper::MaxwellDamperParams m =
        maxwell_of_first_harmonic(h.point.dynamic_stiffness, h.point.dynamic_damping, frequency);
    out.push_back({e.name, amplitude, frequency, h.point.dynamic_stiffness, h.point.dynamic_damping, h.cycles,
                   m.series_stiffness, m.damping});
    yd->model = m;
  }
  return out;
}

}  // namespace raildyn::eigen

#pragma once
// Orifice flow of docs/theory/damper.md#orifice-flow, eqs. (3)-(13): flow number λ,
// flow coefficient C_q of thin-bladed and short orifices, and the volume and
// mass flow at the mean-pressure fluid state; plus the one-way valves (check
// valve, relief valves) whose opening area ramps with the pressure difference.

#include <string>
#include <string_view>

#include "damper/hydraulic_damper_params.hpp"
#include "damper/parameter_error.hpp"

namespace raildyn::damper {

/// Fluid state at the mean pressure P_m = (P_up + P_down)/2 of a flow path.
struct MeanFluid {
  double density;              ///< ρ(P_m) [kg/m³] > 0
  double kinematic_viscosity;  ///< ν(P_m) = μ/ρ [m²/s] > 0
};

/// Flow through one path; positive in the path's positive direction.
struct OrificeFlow {
  double volume_flow = 0.0;       ///< Q at the mean-pressure density [m³/s] (eq. 3)
  double flow_coefficient = 0.0;  ///< C_q [-]
  double flow_number = 0.0;       ///< λ [-] (eq. 5)
  double mass_flow = 0.0;         ///< ṁ = ρ(P_m) Q [kg/s]
};

/// Class that l/d_h gives: thin-bladed below 2, short from 2 to 10 (see
/// docs/theory/damper.md#flow-number). Returns `automatic` for l/d_h > 10 (long: out of scope) or < 0.
OrificeClass orifice_class_for(double length_ratio);
/// True for l/d_h in [1.9, 2.1], the band where either class may be forced and the two
/// laws differ about ×3 at λ = 200 (the YAML loader warns there when the class is automatic).
bool near_class_boundary(double length_ratio);

/// Appends an error for each flow-law constant out of range: critical_flow_number > 0,
/// tanh(C_b) >= 0.95, i.e. C_b >= atanh(0.95) = 1.83178 (eq. 8), short_law_switch > 0.
/// Fields are named "flow_law.<field>".
void check_flow_law(const FlowLawParams& law, ParameterErrors& errors);
/// Appends an error for each rule `params` breaks: diameter > 0 m, length >= 0 m,
/// l/d <= 10, a forced class within its law's range (thin-bladed l/d <= 2.1, short
/// l/d >= 1.9). Fields are named "<name>.diameter", "<name>.length".
void check_orifice(const OrificeParams& params, std::string_view name, ParameterErrors& errors);

class Orifice {
 public:
  /// Validates `law` (check_flow_law) and `params` (check_orifice); throws the first
  /// ParameterError, naming `name` (e.g. "orifice3").
  Orifice(const OrificeParams& params, const FlowLawParams& law, std::string_view name);

  /// C_q(λ) [-] of this orifice's class, λ >= 0 [-].
  double flow_coefficient(double flow_number) const;
  /// Flow for ΔP = P_up − P_down [Pa] with the fluid at the mean pressure;
  /// `area_fraction` [-] in [0, 1] scales the flow area (valves), not d_h.
  OrificeFlow flow(double pressure_difference, const MeanFluid& fluid,
                   double area_fraction = 1.0) const;

  OrificeClass orifice_class() const { return class_; }  ///< thin_bladed or short_tube
  double area() const { return area_; }                  ///< A_o = π d²/4 [m²]
  double diameter() const { return diameter_; }          ///< d = d_h [m]
  double length_ratio() const { return length_ratio_; }  ///< l/d_h [-]

 private:
  double thin_coefficient(double flow_number) const;   // eq. (7)
  double short_coefficient(double flow_number) const;  // eq. (10)

  OrificeClass class_ = OrificeClass::thin_bladed;
  LaminarLaw laminar_law_ = LaminarLaw::linear;
  double diameter_ = 0.0;      // [m]
  double area_ = 0.0;          // [m²]
  double length_ratio_ = 0.0;  // l/d [-]
  double thin_limit_ = 0.0;    // C_q∞, eq. (9)
  double thin_scale_ = 0.0;    // C_b/λ_crit [-]
  double inverse_limit_ = 0.0; // 1/C_qu, eq. (11)
  double laminar_term_ = 0.0;  // 20 (1 + 2.25 l/d), eq. (10)
  double switch_number_ = 0.0; // λ below which the laminar law holds [-]
  double laminar_factor_ = 0.0;  // C_q(λs)/λs (linear) or C_q(λs)/sqrt(λs) (paper_sqrt), eqs. (12)-(13)
};

/// A one-way, thin-bladed valve conducting only for ΔP > opening_start; its area
/// grows linearly to full over opening_range: the check valve (start 0,
/// range Δp_open) and the relief valves (start ΔP_cr, range full_open_pressure_rise).
class OneWayValve {
 public:
  /// `opening_start` [Pa] >= 0 and `opening_range` [Pa] > 0 are validated by the caller;
  /// the orifice is thin-bladed, so check_orifice with a forced thin class applies.
  OneWayValve(const OrificeParams& params, const FlowLawParams& law, double opening_start,
              double opening_range, std::string_view name);

  /// Opened area over full area [-] in [0, 1] at ΔP [Pa].
  double opening_fraction(double pressure_difference) const;
  /// Flow for ΔP = P_up − P_down [Pa]; zero unless ΔP > opening_start.
  OrificeFlow flow(double pressure_difference, const MeanFluid& fluid) const;

  double opening_start() const { return opening_start_; }  ///< [Pa]
  const Orifice& orifice() const { return orifice_; }

 private:
  Orifice orifice_;
  double opening_start_;  // [Pa]
  double opening_range_;  // [Pa]
};

}  // namespace raildyn::damper

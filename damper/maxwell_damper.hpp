#pragma once
// Maxwell damper element of docs/theory/damper.md#maxwell-baseline, the model multibody tools
// use for a yaw damper: a series spring k_s and a dashpot f(v), optionally a
// parallel spring k_p. It has the hydraulic damper's interface, so a scenario
// swaps the two by `type:`.
//
// One state: the series-spring force F_s = k_s (x − u) [N] (u the dashpot
// elongation), with Ḟ_s = k_s (ẋ − f⁻¹(F_s)); the element force is
// F = F_s + k_p x. The force, not u, is the state because the integrator then
// controls the error of the force itself, whatever k_s: with u as the state a
// relative error ε on u gives a force error k_s ε |u|, which grows without
// bound as k_s → ∞ (about 5 kN at 1e12 N/m, ε = 1e-6, |u| = 5 mm), and the
// state starts at the rest value F_s = 0 with no drift of u to carry.

#include <span>
#include <string>
#include <vector>

#include "damper/force_element.hpp"
#include "damper/maxwell_damper_params.hpp"
#include "damper/parameter_error.hpp"

namespace raildyn::damper {

/// The dashpot's force law f(v) and its inverse. Both are odd for the linear
/// and bilinear laws; the table may be asymmetric (rebound v > 0 and
/// compression v < 0 apart).
class DashpotLaw {
 public:
  /// Validates the law's parameters in `params` (as MaxwellDamper::check); throws
  /// the first ParameterError.
  explicit DashpotLaw(const MaxwellDamperParams& params);

  double force(double velocity) const;  ///< f(v) [N] for v [m/s]
  double velocity(double force) const;  ///< f⁻¹(F) [m/s] for F [N], analytic or by interpolation
  /// A force scale of the law [N]: F_b (bilinear), c · 0.1 m/s (linear), the
  /// largest tabulated |F| (table).
  double reference_force() const;

 private:
  MaxwellDamperParams params_;
  std::vector<double> table_v_, table_f_;  // table with the mirrored half when the input has v >= 0 only
};

class MaxwellDamper final : public ForceElement {
 public:
  /// Validates `params` (check()); throws the first ParameterError.
  explicit MaxwellDamper(const MaxwellDamperParams& params);

  /// Every rule `params` breaks, each naming its field path ("series_stiffness",
  /// "bilinear.knee_width", "table.forces[2]"), the value found and what is expected;
  /// empty for valid parameters. The constructor and the YAML loader both use it.
  static ParameterErrors check(const MaxwellDamperParams& params);

  /// One state: "spring_force" F_s [N], typical magnitude the law's reference force.
  std::vector<StateInfo> state_info() const override;
  /// F_s = 0: at rest and mid-stroke the element carries no force.
  void initial_state(std::span<double> z) const override;
  /// valid = false (derivative 0) only for a non-finite F_s.
  ElementOutput evaluate(const StrokeInput& input, std::span<const double> z, std::span<double> z_dot,
                         std::span<double> signals = {}) const override;
  /// force_spring [N] (F_s), force_parallel [N] (k_p x), dashpot_velocity [m/s]
  /// (u̇ = f⁻¹(F_s)), spring_deflection [m] (F_s/k_s), dissipation_power [W]
  /// (F_s u̇ >= 0: over a periodic cycle it equals ∮F dx).
  std::vector<SignalInfo> signal_info() const override;
  /// Empty for every finite F_s.
  std::string domain_error(const StrokeInput& input, std::span<const double> z) const override;

  const MaxwellDamperParams& params() const { return params_; }
  const DashpotLaw& law() const { return law_; }

 private:
  MaxwellDamperParams params_;
  DashpotLaw law_;
};

}  // namespace raildyn::damper

#pragma once
// The laws the `eigen` kind linearizes on (docs/theory/vehicle.md#linearization):
// bilinear dashpots on their low-speed slope c1, and each nonlinear yaw damper
// either replaced by the linear Maxwell element fitted to the first harmonic of
// the damper as built (valves, friction, joints) at a stated stroke amplitude and
// frequency, in periodic steady state (`equivalent`), or kept and linearized at
// zero amplitude on its small-signal laws (`zero_amplitude`: hydraulic dampers
// with friction off, the check valve closed and `laminar_law: linear`).

#include <string>
#include <vector>

#include "damper/maxwell_damper_params.hpp"
#include "scenarios/kinds/eigen/describing_function_store.hpp"
#include "scenarios/kinds/eigen/eigen_settings.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::eigen {

/// The bilinear dashpots as linear dashpots on c1 along their axis; in every
/// hydraulic damper friction off and the check valve closed (its opening range
/// made so large that a small signal opens nothing; it also ramps the piston
/// compression bleed). Throws std::invalid_argument naming the element for a
/// hydraulic damper with `laminar_law: paper_sqrt` (no derivative at zero flow).
vehicle::VehicleParams small_signal_params(const vehicle::VehicleParams& params);

/// The linear Maxwell element of one first harmonic K* = k′ + iωc′ [N/m]:
/// 1/K* = 1/k_s + 1/(iωc), so k_s = 1/Re(1/K*) and c = −1/(ω Im(1/K*)).
/// Throws std::invalid_argument if k′ or c′ do not give k_s > 0 and c > 0.
damper::MaxwellDamperParams maxwell_of_first_harmonic(double dynamic_stiffness, double dynamic_damping,
                                                       double frequency);

/// One yaw damper as replaced by `equivalent_yaw_dampers`.
struct EquivalentDamper {
  std::string element;        ///< element name
  double amplitude;           ///< stroke amplitude of the fit [m]
  double frequency;           ///< frequency of the fit [Hz]
  double dynamic_stiffness;   ///< k′ of the damper as built [N/m]
  double dynamic_damping;     ///< c′ [N·s/m]
  int cycles;                 ///< periods the rig ran to periodic steady state
  double series_stiffness;    ///< k_s of the equivalent Maxwell element [N/m]
  double damping;             ///< c of the equivalent Maxwell element [N·s/m]
};

/// Replaces every nonlinear line damper of `linearized` by the linear Maxwell
/// element of the first harmonic of the same element's damper in `as_built` (the
/// vehicle as given, before small_signal_params: valves, friction, joints as the
/// damper has them), in a sine test of `amplitude` [m] at `frequency` [Hz] on the
/// simulated rig in periodic steady state (characterization::steady_first_harmonic,
/// on the frequency grid of `dampers`). Linear Maxwell elements are kept. Throws
/// std::runtime_error if a rig test fails or finds no steady state,
/// std::invalid_argument if the two vehicles' elements differ.
std::vector<EquivalentDamper> equivalent_yaw_dampers(vehicle::VehicleParams& linearized,
                                                     const vehicle::VehicleParams& as_built, double amplitude,
                                                     double frequency, DescribingFunctionStore& dampers);

/// Whether a line damper's model is nonlinear (hydraulic, or a Maxwell element
/// with a bilinear or tabulated dashpot): the ones `equivalent` replaces.
bool is_nonlinear_damper(const vehicle::DamperModelParams& model);

}  // namespace raildyn::eigen

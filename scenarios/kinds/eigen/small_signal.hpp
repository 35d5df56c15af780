#pragma once
// The small-signal laws the `eigen` kind linearizes on (docs/theory/vehicle.md#linearization,
// rules 3 and 4): bilinear dashpots on their low-speed slope c1,
// hydraulic dampers with friction off and `laminar_law: linear`, and each
// nonlinear yaw damper either replaced by the linear Maxwell element fitted to
// its first harmonic at a stated stroke amplitude and frequency (`equivalent`)
// or kept as it is, linearized at zero amplitude (`zero_amplitude`).

#include <string>
#include <vector>

#include "damper/maxwell_damper_params.hpp"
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
  double dynamic_stiffness;   ///< k′ of the nonlinear damper [N/m]
  double dynamic_damping;     ///< c′ [N·s/m]
  double series_stiffness;    ///< k_s of the equivalent Maxwell element [N/m]
  double damping;             ///< c of the equivalent Maxwell element [N·s/m]
};

/// Replaces every yaw damper of `params` by the linear Maxwell element of its
/// first harmonic in a sine test of `amplitude` [m] at `frequency` [Hz] on the
/// simulated rig (characterization::characterize). Dampers with the same
/// parameters are characterized once. Throws std::runtime_error if a rig test fails.
std::vector<EquivalentDamper> equivalent_yaw_dampers(vehicle::VehicleParams& params, double amplitude,
                                                     double frequency);

}  // namespace raildyn::eigen

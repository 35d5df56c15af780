#pragma once
// Static equilibrium on the track before a run: v = 0, and q, z such that
// v̇ = 0 and ż = 0, with each hydraulic damper's fluid mass held at its value
// in the initial state. The states of an element with a conserved fluid mass
// (Element::conserved_fluid_mass: the hydraulic dampers) are not Newton unknowns:
// at every residual they are set at rest in closed form for the current stroke
// (Element::rest_state; damper/damper_rest_state.cpp: one pressure throughout, the
// gas-spring push-out, the fluid mass kept), which holds ż = 0 for them by construction. Newton on
// the body coordinates and the other element states (e.g. Maxwell dashpots),
// forward-difference Jacobian, least-squares steps.

#include <span>
#include <vector>

#include "vehicle/vehicle_model.hpp"

namespace raildyn::vehicle {

struct EquilibriumOptions {
  int max_iterations = 40;
  /// Converged when every body-coordinate step component is below this fraction of its state's typical magnitude [-].
  double step_tolerance = 1e-9;
  /// And every element state's rate below this fraction of its typical magnitude per second [1/s].
  double rate_tolerance = 1e-6;
};

struct EquilibriumResult {
  std::vector<double> y;         ///< equilibrium state (v = 0)
  int iterations = 0;
  double residual_norm = 0.0;    ///< max |v̇| [m/s², rad/s²] at the result
};

/// From `y0` (e.g. VehicleModel::initial_state()) at the operating point `op`.
/// Throws std::runtime_error if Newton does not converge or rhs is invalid.
EquilibriumResult static_equilibrium(const VehicleModel& model, const Operating& op, std::span<const double> y0,
                                     const EquilibriumOptions& options = {});

}  // namespace raildyn::vehicle

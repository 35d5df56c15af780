#pragma once
// A hydraulic damper at rest, in closed form: with zero stroke rate and every
// flow zero, the orifices, leakage gap and base valve allow no pressure
// difference, so both chambers and the reservoir share one pressure P. The
// damper then carries only its gas-spring push-out F = −(P − P_atm) A_r, which
// massless or massive end joints carry as k_s (x − x_p) = F. P follows from the
// fluid mass: M(P) = ρ(P) (V_reb(x_p) + V_com(x_p)) + ρ_res (V_air0 − V_air(P))
// increases strictly with P (denser oil, smaller air bags, and x_p moving the
// rod in), so it has one root, found by bisection.
//
// This replaces the damper states in the static equilibrium: Newton on the
// flow equations stalls there, since the square-root orifice laws have no
// derivative at zero flow.

#include <span>

#include "damper/hydraulic_damper.hpp"

namespace raildyn::vehicle {

/// Sets `z` (the damper's states; a temperature state is kept as it is: its rate at rest,
/// −hA (T − T_amb)/C, is zero only at the ambient temperature)
/// to the rest states at mounting stroke `stroke` [m] holding the total fluid mass
/// `fluid_mass` [kg] (HydraulicDamper::total_fluid_mass). Throws std::runtime_error
/// when no pressure in [1 Pa, 1 GPa] holds that mass in the chamber volumes.
void hydraulic_rest_state(const damper::HydraulicDamper& damper, double stroke, double fluid_mass,
                          std::span<double> z);

}  // namespace raildyn::vehicle

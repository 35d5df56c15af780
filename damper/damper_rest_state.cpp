#include "damper/damper_rest_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace raildyn::vehicle {

namespace {

constexpr double kMinPressure = 1.0;  ///< bracket of the rest pressure [Pa]
constexpr double kMaxPressure = 1e9;  ///< [Pa], far above any relief valve
constexpr int kBisections = 200;      ///< more than enough to reach adjacent doubles

/// Writes the rest states at common pressure p [Pa] into z.
void write_states(const damper::HydraulicDamper& d, const damper::FluidAtTemperature& fluid, double stroke, double p,
                  std::span<double> z) {
  const damper::HydraulicDamperParams& params = d.params();
  double x_p = stroke;  // rigid joints: the piston follows the mounting stroke
  if (const auto i = d.piston_position_index()) {
    // k_s (x − x_p) = F_hyd = −(P − P_atm) A_r (damper/hydraulic_damper.cpp, force_hydraulic).
    x_p = stroke + (p - damper::kAtmosphericPressure) * d.rod_area() / params.end_joints.stiffness;
    z[*i] = x_p;
  }
  if (const auto i = d.piston_velocity_index()) z[*i] = 0.0;
  if (params.chamber_states == damper::ChamberStates::pressures) {
    z[0] = z[1] = z[2] = p;
    return;
  }
  const double rho = fluid.density(p);
  const double length = d.chamber_length();
  z[0] = rho * d.annulus_area() * (length - x_p) - d.mass_state_reference()[0];
  z[1] = rho * d.piston_area() * (length + x_p) - d.mass_state_reference()[1];
  // Air bags at the reservoir pressure: P_air0 (V_air0/V_air)^n = P (eq. 49).
  z[2] = d.initial_air_volume() *
         std::pow(d.initial_air_pressure() / p, 1.0 / params.reservoir.bag_polytropic_index);
}

}  // namespace

void hydraulic_rest_state(const damper::HydraulicDamper& d, double stroke, double fluid_mass, std::span<double> z) {
  const auto t = d.temperature_index();
  const damper::FluidAtTemperature fluid = d.fluid().at(t ? z[*t] : d.params().thermal.temperature);
  auto excess = [&](double p) {  // M(P) − fluid_mass [kg], increasing in P
    write_states(d, fluid, stroke, p, z);
    return d.total_fluid_mass(z, stroke) - fluid_mass;
  };
  double lo = kMinPressure, hi = kMaxPressure;
  if (excess(lo) > 0.0 || excess(hi) < 0.0)
    throw std::runtime_error("hydraulic damper at rest: no pressure in [1 Pa, 1 GPa] holds the fluid mass " +
                             std::to_string(fluid_mass) + " kg at stroke " + std::to_string(stroke) + " m");
  // Bisection on log P: the bracket spans nine decades.
  for (int k = 0; k < kBisections && hi > lo * (1.0 + 4e-16); ++k) {
    const double mid = std::sqrt(lo * hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  write_states(d, fluid, stroke, 0.5 * (lo + hi), z);
}

}  // namespace raildyn::vehicle

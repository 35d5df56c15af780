// Static equilibrium with hydraulic yaw dampers (docs/theory/vehicle.md#static-equilibrium:
// "no drift on a perfect track, keeping each hydraulic damper's fluid mass").
// The dampers' states are set at rest in closed form (HydraulicDamper::rest_state, damper/damper_rest_state.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "damper/hydraulic_damper.hpp"
#include "helpers.hpp"
#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/sim/cvode_integrator.hpp"
#include "vehicle/equilibrium.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

const std::string kVehicles = std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/vehicles/";

/// Fluid mass of every hydraulic damper in y [kg] (strokes from an rhs evaluation at op).
std::vector<double> fluid_masses(const VehicleModel& m, const Operating& op, const std::vector<double>& y) {
  Workspace ws = m.make_workspace();
  std::vector<double> y_dot(m.size());
  m.rhs(op, y, y_dot, ws);
  std::vector<double> out;
  for (std::size_t e = 0; e < m.elements().size(); ++e) {
    const StateBlock& b = m.element_blocks()[e];
    if (const auto mass = m.element(e).conserved_fluid_mass(std::span<const double>(y).subspan(b.z_begin, b.z_count),
                                                              ws.elements[e].stroke))
      out.push_back(*mass);
  }
  return out;
}

}  // namespace

// The rest state itself: at a stroke of 20 mm (a damper pushed out of
// mid-stroke), one pressure throughout, the initial fluid mass, and ż = 0: no
// flow at zero stroke rate. Relative to the states' typical magnitudes ż/z is
// at round-off (the pressure inverts ρ(P) once: 1e-16 relative in P).
TEST(HydraulicEquilibrium, RestStateHasNoFlowAndKeepsTheFluidMass) {
  const VehicleParams p = input::load_vehicle_file(kVehicles + "hs_emu.yaml");
  const auto yd = std::find_if(p.elements.begin(), p.elements.end(), [](const auto& e) { return e.type == "line_damper"; });
  ASSERT_NE(yd, p.elements.end());
  const auto& params = std::get<damper::HydraulicDamperParams>(std::get<LineDamperParams>(yd->params).model);
  const damper::HydraulicDamper d(params);
  std::vector<double> z(d.num_states()), z_dot(d.num_states());
  d.initial_state(z);
  const double mass = d.total_fluid_mass(z, 0.0);
  const double stroke = 0.020;
  d.rest_state(stroke, mass, z);
  EXPECT_NEAR(d.total_fluid_mass(z, stroke), mass, 1e-14 * mass);  // the mass kept, to round-off
  const damper::ElementOutput out = d.evaluate({0.0, stroke, 0.0}, z, z_dot);
  ASSERT_TRUE(out.valid);
  const std::vector<damper::StateInfo> info = d.state_info();
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_LT(std::abs(z_dot[i]) / info[i].typical_magnitude, 1e-9) << info[i].name;
  // The only force at rest is the gas-spring push-out −(P − P_atm) A_r (compression, < 0).
  // 20 mm out of mid-stroke, less rod is inside: the air bags expand, P is below
  // P_air0 and the push-out weaker than at mid-stroke.
  const double mid_force = -(d.initial_air_pressure() - damper::kAtmosphericPressure) * d.rod_area();
  EXPECT_LT(out.force, 0.0);
  EXPECT_GT(out.force, mid_force);
}

// hs_emu with the hydraulic (production) yaw dampers on a perfect tangent
// track at 300 km/h: after the equilibrium, 2 s of running leave every body
// coordinate within 1e-10 (m, rad) of its equilibrium value, and each damper's
// fluid mass at its initial value. The bound is 10 times the integrator's
// absolute tolerance on the body coordinates (1e-8 of 1 mm): what remains is
// the integrator's own error, not the equilibrium's. It scales with that
// tolerance (measured: 1.0e-9 at 1e-6 of the typical magnitudes, 1.8e-11 at
// 1e-8, in the lateral wheelset and bogie coordinates), while the equilibrium
// converges to Newton steps below 1e-12 m. The defect this replaces (damper
// states by the global Newton, stalled at ~1e-4 relative) left unequal
// pressures whose flows move the car by far more.
TEST(HydraulicEquilibrium, HsEmuStaysPutAt300KmH) {
  const VehicleParams p = input::load_vehicle_file(kVehicles + "hs_emu.yaml");
  const VehicleModel m(p);
  const double V = 300.0 / 3.6;
  ConstantSpeedSystem sys(m, V);
  const std::vector<double> y0 = m.initial_state();
  const std::vector<double> mass0 = fluid_masses(m, sys.op(0.0), y0);
  ASSERT_EQ(mass0.size(), 4u);  // four hydraulic yaw dampers (docs/theory/vehicle.md#shipped-vehicles)

  const EquilibriumResult eq = static_equilibrium(m, sys.op(0.0), y0);
  EXPECT_LT(eq.residual_norm, 1e-8);  // [m/s², rad/s²], as test_running.cpp
  const std::vector<double> mass_eq = fluid_masses(m, sys.op(0.0), eq.y);
  for (std::size_t k = 0; k < mass0.size(); ++k) EXPECT_NEAR(mass_eq[k], mass0[k], 1e-14 * mass0[k]) << k;

  sim::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerances = tolerances(m, 1e-8);  // 1e-11 m, 1e-11 rad on the body coordinates
  std::vector<double> y = eq.y;
  sim::CvodeIntegrator integ(sys, 0.0, y, o);
  double worst = 0.0;
  std::string worst_name;
  for (int k = 1; k <= 20; ++k) {
    integ.advance_to(0.1 * k, y);
    for (std::size_t i = 0; i < m.num_q(); ++i) {
      if (std::abs(y[i] - eq.y[i]) > worst) {
        worst = std::abs(y[i] - eq.y[i]);
        worst_name = m.state_name(i);
      }
    }
  }
  std::printf("hs_emu hydraulic at 300 km/h: largest drift over 2 s %.3g (%s), %d Newton iterations\n", worst,
              worst_name.c_str(), eq.iterations);
  EXPECT_LT(worst, 1e-10) << worst_name;
  // Linear invariant of the flow equations: BDF keeps it to round-off of the mass (~0.3 kg).
  const std::vector<double> mass_end = fluid_masses(m, sys.op(2.0), y);
  for (std::size_t k = 0; k < mass0.size(); ++k) EXPECT_NEAR(mass_end[k], mass0[k], 1e-12 * mass0[k]) << k;
}

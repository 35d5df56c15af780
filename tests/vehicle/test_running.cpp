// The hs_emu car (built in code, Maxwell yaw dampers, S1002/60E1) running on
// tangent perfect track: equilibrium, symmetry, energy balance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "builders.hpp"
#include "helpers.hpp"
#include "scenarios/sim/cvode_integrator.hpp"
#include "vehicle/equilibrium.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

const VehicleModel& car() {
  static const VehicleModel m(hs_emu_car(s1002_wheel_rail(), ModelOptions{}));
  return m;
}

sim::IntegratorOptions integrator_options(const VehicleModel& m) {
  sim::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerances = tolerances(m, 1e-6);
  return o;
}

}  // namespace

// After the static equilibrium at 50 m/s the symmetric car does not move:
// every lateral, roll and yaw state stays below 1e-9 (m, rad) over 2 s, and the
// vertical ones stay at the equilibrium (no drift). The absolute tolerances are
// 1e-11 m / rad here, 100 times below the check: the lateral states sit at the
// integrator's noise floor (about atol: with 1e-9 m they reached 0.2-1.0e-9 m,
// depending on the rounding of CVODE's vector kernels; with 1e-11, 2e-12).
TEST(Running, SymmetricVehicleOnPerfectTrackStaysCentred) {
  const VehicleModel& m = car();
  const double V = 50.0;
  ConstantSpeedSystem sys(m, V);
  const EquilibriumResult eq = static_equilibrium(m, sys.op(0.0), m.initial_state());
  EXPECT_LT(eq.residual_norm, 1e-8);
  std::vector<double> y = eq.y;
  sim::IntegratorOptions o = integrator_options(m);
  o.absolute_tolerances = tolerances(m, 1e-8);
  sim::CvodeIntegrator integ(sys, 0.0, y, o);
  integ.advance_to(2.0, y);
  for (std::size_t i = 0; i < m.num_q(); ++i) {
    const std::string name = m.state_name(i);
    const bool lateral = name.ends_with("/y") || name.ends_with("/roll") || name.ends_with("/yaw");
    const double tol = 1e-9;
    if (lateral) EXPECT_LT(std::abs(y[i]), tol) << name;
    else EXPECT_NEAR(y[i], eq.y[i], tol) << name;
  }
}

// Energy: 2 mm lateral disturbance of every wheelset at 50 m/s. At samples of
// the run, the power of the element loads at the marker velocities and of the
// contact forces at the contact points' rigid-body velocities (not the
// generalized forces) balances dT/dt + dU_g/dt, T = ½ Σ (m v·v + ω·I ω) with the
// wheelsets' kinematic ż, φ̇ included, to 1e-3 of the peak power. Each
// element's own reported power F·v_rel equals minus the power it puts into the bodies.
TEST(Running, ElementPowersBalanceKineticAndPotentialEnergy) {
  const VehicleModel& m = car();
  const double V = 50.0;
  ConstantSpeedSystem sys(m, V);
  std::vector<double> y = static_equilibrium(m, sys.op(0.0), m.initial_state()).y;
  for (std::size_t w : m.wheelsets()) y[*m.dof_index(w, Dof::y)] += 2e-3;
  sim::CvodeIntegrator integ(sys, 0.0, y, integrator_options(m));
  Workspace ws = m.make_workspace();
  std::vector<double> y_dot(m.size());
  std::vector<double> imbalance;
  double peak = 0.0;
  for (double t = 0.005; t <= 1.0 + 1e-12; t += 0.005) {
    integ.advance_to(t, y);
    ASSERT_TRUE(m.rhs(sys.op(t), y, y_dot, ws));
    double dT = 0.0, dU = 0.0, p_el = 0.0, p_contact = 0.0;
    for (std::size_t b = 0; b < m.bodies().size(); ++b) {
      const BodyParams& p = m.bodies()[b];
      const PointMotion& mo = ws.body_motion[b];
      const Vector6& a = ws.body_acceleration[b];
      dT += p.mass * mo.velocity.dot(a.head<3>()) + mo.angular_velocity.dot(p.inertia.cwiseProduct(a.tail<3>()));
      dU += p.mass * 9.81 * mo.velocity.z();
    }
    for (std::size_t e = 0; e < m.elements().size(); ++e) {
      const auto [mi, mj] = m.element_markers(e);
      const ElementLoad& l = ws.elements[e];
      double into = 0.0;
      for (auto [mk, f, c] : {std::tuple{mi, l.force_i, l.moment_i}, std::tuple{mj, l.force_j, l.moment_j}}) {
        const std::size_t b = m.marker_body(mk);
        if (b >= m.bodies().size()) continue;  // the track does not move
        const PointMotion pm = point_motion(ws.body_motion[b], m.marker_arm(mk));
        into += f.dot(pm.velocity) + c.dot(pm.angular_velocity);
      }
      EXPECT_NEAR(l.power, -into, 1e-9 * std::max(1.0, std::abs(into))) << m.elements()[e].name;
      p_el += into;
    }
    for (std::size_t k = 0; k < m.wheelsets().size(); ++k) {
      const PointMotion& mo = ws.body_motion[m.wheelsets()[k]];
      for (const WheelResult& w : ws.wheelsets[k].wheels)
        for (const PointResult& pt : w.points) {
          const Eigen::Vector3d v = mo.velocity + mo.angular_velocity.cross(pt.arm);
          p_contact += pt.force.dot(v) + pt.moment.dot(mo.angular_velocity);
        }
    }
    imbalance.push_back(dT + dU - p_el - p_contact);
    peak = std::max({peak, std::abs(p_el), std::abs(p_contact), std::abs(dT)});
  }
  double worst = 0.0;
  for (double d : imbalance) worst = std::max(worst, std::abs(d));
  std::printf("energy balance: peak power %.4g W, worst imbalance %.3g W\n", peak, worst);
  EXPECT_GT(peak, 1.0);
  EXPECT_LT(worst, 1e-3 * peak);
}


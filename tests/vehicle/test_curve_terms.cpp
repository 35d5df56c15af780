// Curve terms of the model (docs/theory/vehicle.md#curve-terms): the inertial load and the
// cant's gravity component in the banked track frame, and the curve terms of the
// creepages with the chord offset and local yaw of a wheelset ahead of T's origin.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "builders.hpp"
#include "vehicle/equilibrium.hpp"
#include "vehicle/vehicle_model.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

constexpr double kRadius = 1000.0;  // [m]
constexpr double kCant = -0.1;      // [rad]: a left curve banked with the outer (right) rail up

/// 200 m of arc, radius 1000 m to the left, cant −0.1 rad (the track loader's sign for a left curve).
std::shared_ptr<const track::Layout> arc() {
  return std::make_shared<const track::Layout>(
      std::vector<track::Segment>{{track::SegmentKind::arc, 200.0, 1.0 / kRadius, kCant}});
}

/// A rigid 1000 kg block free in y and z, on springs k_y = k_z = 1 MN/m to the track.
VehicleParams block_on_springs() {
  VehicleParams v;
  v.name = "block";
  BodyParams b;
  b.name = "block";
  b.mass = 1000.0;
  b.inertia = {100.0, 100.0, 100.0};
  b.position = {0.0, 0.0, 1.0};
  b.free = {false, true, true, false, false, false};
  v.bodies.push_back(b);
  v.markers.push_back({"ground", kTrackBody, {0, 0, 1.0}});
  v.markers.push_back({"block_centre", "block", {0, 0, 1.0}});
  v.elements.push_back(spring("support", "ground", "block_centre", {0, 1e6, 1e6}));
  return v;
}

}  // namespace

// The load per unit mass on a body in the banked frame T at speed V on an arc of
// curvature κ with cant φ: the horizontal centripetal acceleration V²κ and gravity
// g, both resolved into T's axes (rotated by φ about x):
//   f_y = −g sin φ − V²κ cos φ,  f_z = −g cos φ + V²κ sin φ   (d'Alembert, hand).
// With φ < 0 for a left curve the lateral load vanishes at V² = g tan|φ| / κ (the
// balance speed), and a block on a lateral spring deflects by m f_y / k_y.
TEST(CurveTerms, InertialLoadAndCantInTheBankedFrame) {
  const VehicleModel m(block_on_springs(), {arc(), nullptr});
  const double g = 9.81;
  for (const double V : {0.0, 20.0, std::sqrt(g * std::tan(-kCant) * kRadius), 60.0}) {
    const Operating op{0.0, 100.0, V};
    std::vector<double> y = m.initial_state(), y_dot(m.size());
    Workspace ws = m.make_workspace();
    m.rhs(op, y, y_dot, ws);
    const double fy = -g * std::sin(kCant) - V * V / kRadius * std::cos(kCant);
    const double fz = -g * std::cos(kCant) + V * V / kRadius * std::sin(kCant);
    EXPECT_NEAR(ws.body_wrench[0][1], 1000.0 * fy, 1e-9) << "V = " << V;
    EXPECT_NEAR(ws.body_wrench[0][2], 1000.0 * fz, 1e-9) << "V = " << V;
    const EquilibriumResult eq = static_equilibrium(m, op, y);
    EXPECT_NEAR(eq.y[*m.dof_index(0, Dof::y)], 1000.0 * fy / 1e6, 1e-12) << "V = " << V;
  }
  // At the balance speed the lateral load is zero (to rounding).
  const double v_bal = std::sqrt(g * std::tan(-kCant) * kRadius);
  EXPECT_NEAR(-g * std::sin(kCant) - v_bal * v_bal / kRadius * std::cos(kCant), 0.0, 1e-12);
}

// Creepage curve terms of a wheelset that rolls radially and centred on a constant
// curve, conical wheels (slope 0.05) with the roll left out of the radii, spin on.
// From the rigid-body kinematics in creepage.hpp with y_rel = 0, zero yaw relative
// to the local track and r = r0 (so Ω r = V): the material velocity at the contact
// at lateral arm l is V − Ω r − Vκ l, so ξx = −κ l (the "∓ b κ" of docs/theory/vehicle.md#curve-terms: the outer
// wheel must roll farther), ξy = 0, and the spin is (Ω sin(±δ) + Vκ cos δ)/V =
// ±sin δ / r0 + κ cos δ with + toward the centre on the right wheel's normal.
// The wheelset sits 5 m ahead of T's origin, where the centreline in T lies at
// y = κ x²/2 (the circle x² + (y − R)² = R² to second order: the chord offset) with
// heading κ x (the local yaw): placed there it is centred and radial, and the
// model's y_rel and relative yaw are zero.
TEST(CurveTerms, RadialCentredWheelsetOnACurveHasTheCurveCreepages) {
  const double x = 5.0, kappa = 1.0 / kRadius, V = 30.0;
  ModelOptions o;
  o.roll_in_rolling_radius = false;
  VehicleParams v;
  v.name = "wheelset on a curve";
  v.bodies.push_back(wheelset_body("ws", x));
  v.markers.push_back({"ground", kTrackBody, {x, 0, 0.43}});
  v.markers.push_back({"ws_centre", "ws", {x, 0, 0.43}});
  v.elements.push_back(spring("restraint", "ground", "ws_centre", {0, 1e6, 0}, {0, 0, 0}, {0, 0, 1e6}));
  v.wheel_rail = cone_wheel_rail(0.05);
  v.options = o;
  const VehicleModel m(v, {arc(), nullptr});
  std::vector<double> y = m.initial_state(), y_dot(m.size());
  y[*m.dof_index(0, Dof::y)] = 0.5 * kappa * x * x;
  y[*m.dof_index(0, Dof::yaw)] = kappa * x;
  Workspace ws = m.make_workspace();
  ASSERT_TRUE(m.rhs({0.0, 100.0, V}, y, y_dot, ws));
  const WheelsetState& st = ws.wheelset_states[0];
  EXPECT_NEAR(st.y_rel, 0.0, 1e-15);
  EXPECT_NEAR(st.yaw - st.track_yaw, 0.0, 1e-15);
  EXPECT_NEAR(st.track_yaw, kappa * x, 1e-15);
  const double r0 = m.spin_radius();
  for (std::size_t w = 0; w < 2; ++w) {
    const PointResult& p = ws.wheelsets[0].wheels[w].points[0];
    ASSERT_TRUE(ws.contact_samples[0].points[w][0].present);
    const double l = p.arm.y(), delta = p.contact_angle, toward = (w == 0) ? -1.0 : 1.0;
    EXPECT_NEAR(p.creepage.longitudinal, -kappa * l, 1e-12) << "wheel " << w;
    EXPECT_NEAR(p.creepage.lateral, 0.0, 1e-12) << "wheel " << w;
    EXPECT_NEAR(p.creepage.spin, toward * std::sin(delta) / r0 + kappa * std::cos(delta), 1e-12) << "wheel " << w;
  }
  // Left on T's axis instead (y = 0), the same wheelset is κ x²/2 = 12.5 mm right of its rails.
  y[*m.dof_index(0, Dof::y)] = 0.0;
  m.rhs({0.0, 100.0, V}, y, y_dot, ws);
  EXPECT_NEAR(ws.wheelset_states[0].y_rel, -0.5 * kappa * x * x, 1e-15);
}

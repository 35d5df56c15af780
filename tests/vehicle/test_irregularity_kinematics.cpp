// Irregularity kinematics (docs/theory/vehicle.md#irregularities-at-the-wheels): a wheelset sees the
// track channels at its own arc position s + x_w: alignment y_a (its lateral
// position on the rails is y − y_a), vertical level z_v and cross-level θ_c (its
// kinematic z and roll, so that the rails at ±b are at z_v ± b θ_c, the manual's
// z_L,R), gauge deviation g (the 2-D tables' second argument: y_L,R = y_a ± g/2),
// and their rates V d/ds.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <vector>

#include "builders.hpp"
#include "vehicle/vehicle_model.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

/// Channels that are cubic in s, so the irregularity's C² spline reproduces them exactly:
/// alignment 1 mm + 20 µm/m s, vertical 0.5 mm + 1e-6 s² /m, cross-level 0.8 mrad − 1e-8 s³ rad/m³,
/// gauge 1.2 mm − 10 µm/m s (all small enough to stay inside the tables).
std::shared_ptr<const track::Irregularity> cubic_track() {
  std::vector<double> s;
  for (int i = 0; i <= 200; ++i) s.push_back(0.5 * i);
  std::array<std::vector<double>, track::channel_count> c;
  for (double x : s) {
    c[static_cast<std::size_t>(track::Channel::alignment)].push_back(1e-3 + 2e-5 * x);
    c[static_cast<std::size_t>(track::Channel::vertical)].push_back(0.5e-3 + 1e-6 * x * x);
    c[static_cast<std::size_t>(track::Channel::cross_level)].push_back(0.8e-3 - 1e-8 * x * x * x);
    c[static_cast<std::size_t>(track::Channel::gauge)].push_back(1.2e-3 - 1e-5 * x);
  }
  return std::make_shared<const track::Irregularity>(s, c);
}

}  // namespace

// A restrained wheelset 5 m ahead of T's origin at s = 40 m (so at s_w = 45 m), placed
// at y = y_a(s_w) on the rails: centred on them, so the table's roll is 0 and its z and
// roll are the track's z_v(s_w) and θ_c(s_w) (z on top of the table's rise, which the
// widened gauge lowers); z_L = z_v + b roll at b = 0.75 m is Irregularity::rails(s_w).z_left;
// the gauge deviation is g(s_w). At V = 30 m/s with
// ẏ = V y_a' (following the rails) the kinematic rates are V z_v' and V θ_c'.
TEST(IrregularityKinematics, TheWheelsetSeesTheChannelsAtItsArcPosition) {
  ModelOptions o;
  o.gauge_tables = true;
  VehicleParams v = restrained_wheelset(cone_wheel_rail(0.1), 1e6, 1e6, o);
  v.bodies[0].position.x() = 5.0;
  v.markers[0].position.x() = 5.0;
  v.markers[1].position.x() = 5.0;
  v.wheel_rail.gauge_grid = {-2e-3, 2e-3, 9};
  const auto irr = cubic_track();
  const VehicleModel m(v, {nullptr, irr});
  const double s0 = 40.0, sw = 45.0, V = 30.0;
  using track::Channel;
  std::vector<double> y = m.initial_state(), y_dot(m.size());
  y[*m.dof_index(0, Dof::y)] = irr->value(Channel::alignment, sw);
  y[m.v_offset() + *m.dof_index(0, Dof::y)] = V * irr->slope(Channel::alignment, sw);
  Workspace ws = m.make_workspace();
  ASSERT_TRUE(m.rhs({0.0, s0, V}, y, y_dot, ws));
  const WheelsetState& st = ws.wheelset_states[0];
  EXPECT_NEAR(irr->value(Channel::alignment, sw), 1e-3 + 2e-5 * sw, 1e-15);  // the spline is exact here
  EXPECT_NEAR(st.y_rel, 0.0, 1e-15);
  EXPECT_NEAR(st.gauge_deviation, 1.2e-3 - 1e-5 * sw, 1e-15);
  const ContactSample& cs = ws.contact_samples[0];
  EXPECT_NEAR(cs.roll, 0.0, 1e-12);  // centred on symmetric (widened) rails
  EXPECT_LT(cs.rise, 0.0);            // the cones sit lower between rails 1 mm wider
  EXPECT_NEAR(st.z - cs.rise, 0.5e-3 + 1e-6 * sw * sw, 1e-12);
  EXPECT_NEAR(st.roll, 0.8e-3 - 1e-8 * sw * sw * sw, 1e-12);
  EXPECT_NEAR(st.z - cs.rise + 0.75 * st.roll, irr->rails(sw).z_left, 1e-12);
  EXPECT_NEAR(st.z - cs.rise - 0.75 * st.roll, irr->rails(sw).z_right, 1e-12);
  EXPECT_NEAR(st.z_dot, V * 2e-6 * sw, 1e-12);
  EXPECT_NEAR(st.roll_dot, V * -3e-8 * sw * sw, 1e-12);
  // The body output carries the same kinematic z and roll.
  EXPECT_EQ(ws.body_motion[0].displacement.z(), st.z);
  EXPECT_EQ(ws.body_motion[0].rotation.x(), st.roll);
}

// Lateral alignment: the wheelset left where it was while the rails move under it by
// Δy_a is Δy_a off centre the other way (y_rel = y − y_a), i.e. as if it had moved −Δy_a
// on fixed rails: its contact sample equals the one at y = −Δy_a on the nominal track.
TEST(IrregularityKinematics, AlignmentShiftsTheWheelsetRelativeToItsRails) {
  ModelOptions o;
  o.gauge_tables = true;
  VehicleParams v = restrained_wheelset(cone_wheel_rail(0.1), 1e6, 1e6, o);
  v.wheel_rail.gauge_grid = {-2e-3, 2e-3, 9};
  const auto irr = cubic_track();
  const VehicleModel m(v, {nullptr, irr});
  std::vector<double> y = m.initial_state(), y_dot(m.size());
  Workspace ws = m.make_workspace();
  const double s = 60.0;
  ASSERT_TRUE(m.rhs({0.0, s, 30.0}, y, y_dot, ws));
  const double ya = irr->value(track::Channel::alignment, s), g = irr->value(track::Channel::gauge, s);
  ContactSample expected;
  ASSERT_TRUE(m.contact_tables().sample(-ya, g, expected));
  EXPECT_NEAR(ws.wheelset_states[0].y_rel, -ya, 1e-15);
  EXPECT_EQ(ws.contact_samples[0].roll, expected.roll);
  EXPECT_EQ(ws.contact_samples[0].points[0][0].y, expected.points[0][0].y);
  EXPECT_EQ(ws.contact_samples[0].points[1][0].rolling_radius, expected.points[1][0].rolling_radius);
}

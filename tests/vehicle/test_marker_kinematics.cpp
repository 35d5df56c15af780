// Marker kinematics (vehicle/marker.hpp) against the definitions written with
// plain cross products, and the property the model's power balance rests on:
// the moment map is the transpose of the velocity map, F·v_M = F·v_B + M·ω.
// Values: random rotations up to 0.05 rad (ten times a carbody's), rates up to
// 1 rad/s, arms up to 3 m, forces up to 50 kN. Both sides are sums of a few
// products of these: 1e-14 of the largest term is rounding only.
#include <gtest/gtest.h>

#include <random>

#include "vehicle/marker.hpp"

using raildyn::vehicle::PointMotion;

namespace {

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace

TEST(MarkerKinematics, EqualTheCrossProductDefinitionsAndAreTransposes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    PointMotion body;
    body.displacement = random_vector(rng, 0.01);
    body.velocity = random_vector(rng, 0.5);
    body.rotation = random_vector(rng, 0.05);
    body.angular_velocity = random_vector(rng, 1.0);
    const Eigen::Vector3d r = random_vector(rng, 3.0), f = random_vector(rng, 5e4);
    const Eigen::Vector3d &th = body.rotation, &om = body.angular_velocity;

    const PointMotion m = raildyn::vehicle::point_motion(body, r);
    const Eigen::Vector3d u = body.displacement + th.cross(r) + 0.5 * th.cross(th.cross(r));
    const Eigen::Vector3d v = body.velocity + om.cross(r) + 0.5 * (om.cross(th.cross(r)) + th.cross(om.cross(r)));
    EXPECT_LE((m.displacement - u).norm(), 1e-14 * 3.0 * 0.05 + 1e-17);
    EXPECT_LE((m.velocity - v).norm(), 1e-14 * 3.0);
    EXPECT_EQ(m.rotation, body.rotation);
    EXPECT_EQ(m.angular_velocity, body.angular_velocity);

    const Eigen::Vector3d moment = raildyn::vehicle::force_moment(th, r, f);
    const Eigen::Vector3d expected = r.cross(f) + 0.5 * (th.cross(r).cross(f) + r.cross(f.cross(th)));
    EXPECT_LE((moment - expected).norm(), 1e-14 * 3.0 * 5e4);
    // Power: the force at the marker does on the body what F and M do at its CG.
    EXPECT_NEAR(f.dot(m.velocity), f.dot(body.velocity) + moment.dot(om), 1e-14 * 5e4 * 3.0);
  }
}

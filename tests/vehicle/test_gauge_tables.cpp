// 2-D contact tables in the gauge deviation (docs/theory/wheelrail.md#gauge-deviation): a gauge
// deviation Δg moves each rail out by Δg/2, so the 2-D table at Δg must give the
// contact of the 1-D table built for the gauge 1435 mm + Δg, which is an independent
// contact search (S1002 on 60E1 1:40, hs_emu's back-to-back 1353 mm).
#include <gtest/gtest.h>

#include <cmath>

#include "builders.hpp"
#include "wheelrail/contact_tables.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

WheelRailParams setup(double gauge) {
  WheelRailParams p = s1002_wheel_rail();
  p.track.gauge = gauge;
  p.lateral_grid = {-8e-3, 8e-3, 161};   // 0.1 mm steps
  p.gauge_grid = {-1e-3, 2e-3, 7};       // 0.5 mm steps
  return p;
}

/// The axle height above the rail-top plane: the rise is relative to each table's own
/// centred wheelset, so compare the absolute height.
double axle_height(const ContactTables& t, const ContactSample& s) { return t.centred_axle_height() + s.rise; }

void expect_same_contact(const ContactTables& two_d, double dg, const ContactTables& one_d, double y, double tol) {
  ContactSample a, b;
  ASSERT_TRUE(two_d.sample(y, dg, a));
  ASSERT_TRUE(one_d.sample(y, 0.0, b));
  EXPECT_NEAR(a.roll, b.roll, tol) << "y = " << y;
  EXPECT_NEAR(axle_height(two_d, a), axle_height(one_d, b), tol) << "y = " << y;
  for (std::size_t w = 0; w < 2; ++w) {
    const ContactPointSample &p = a.points[w][0], &q = b.points[w][0];
    ASSERT_EQ(p.present, q.present);
    EXPECT_NEAR(p.y, q.y, tol) << "y = " << y << ", wheel " << w;
    EXPECT_NEAR(p.rolling_radius, q.rolling_radius, tol) << "y = " << y << ", wheel " << w;
    EXPECT_NEAR(p.contact_angle, q.contact_angle, 100 * tol) << "y = " << y << ", wheel " << w;  // [rad]
  }
}

}  // namespace

// On a node of the gauge grid (+1.5 mm, −1 mm) the 2-D table is the 1-D table of the
// modified gauge row by row: positions, radii and axle heights to 1e-9 m (the contact
// search's own convergence), contact angles to 1e-7 rad.
TEST(GaugeTables, ANodeOfThe2DTableIsThe1DTableAtThatGauge) {
  const ContactTables two_d(setup(1.435), true, true);
  for (const double dg : {1.5e-3, -1e-3}) {
    const ContactTables one_d(setup(1.435 + dg), true, false);
    for (const double y : {-6e-3, -2.5e-3, 0.0, 1.3e-3, 4e-3, 7e-3}) expect_same_contact(two_d, dg, one_d, y, 1e-9);
  }
}

// Between nodes the 2-D table interpolates linearly in Δg: at +0.25 mm it lies within
// 2 µm of the 1-D table at 1435.25 mm on the tread (the contact moves smoothly with the
// gauge there; the bound is the second difference of the three nearest nodes).
TEST(GaugeTables, BetweenNodesTheTableInterpolatesTheGauge) {
  const ContactTables two_d(setup(1.435), true, true);
  const ContactTables one_d(setup(1.43525), true, false);
  for (const double y : {-2e-3, 0.0, 2e-3}) {
    ContactSample a, b;
    ASSERT_TRUE(two_d.sample(y, 0.25e-3, a));
    ASSERT_TRUE(one_d.sample(y, 0.0, b));
    EXPECT_NEAR(a.points[0][0].rolling_radius, b.points[0][0].rolling_radius, 2e-6) << "y = " << y;
    EXPECT_NEAR(a.points[1][0].rolling_radius, b.points[1][0].rolling_radius, 2e-6) << "y = " << y;
  }
}

// Between two gauge nodes every column is the linear blend of the samples at the nodes
// (the straightforward formula, checked against ContactTables::sample, which shares the
// lateral interpolation between the two tables): a point present at both nodes blends
// every column, a point at one node only keeps that node's columns with its stiffness
// faded, (1 − w) K or w K. Positions on the tread, where the second point appears and
// fades in (|y| about 3.4 mm), and on the flange.
TEST(GaugeTables, BetweenNodesEveryColumnIsTheBlendOfTheNodes) {
  const WheelRailParams params = setup(1.435);
  const ContactTables tables(params, true, true);
  const double g0 = params.gauge_grid.at(3), g1 = params.gauge_grid.at(4);  // 0.5 and 1 mm
  auto near = [](double got, double want) { return std::abs(got - want) <= 1e-12 * std::abs(want) + 1e-300; };
  int one_table_only = 0;
  for (const double w : {0.2, 0.7}) {
    const double g = g0 + w * (g1 - g0);
    for (double y = -7.9e-3; y < 7.9e-3; y += 0.0373e-3) {
      ContactSample a, b, s;
      ASSERT_TRUE(tables.sample(y, g0, a));
      ASSERT_TRUE(tables.sample(y, g1, b));
      ASSERT_TRUE(tables.sample(y, g, s));
      auto mix = [w](double p, double q) { return (1.0 - w) * p + w * q; };
      EXPECT_TRUE(near(s.roll, mix(a.roll, b.roll))) << "y = " << y;
      EXPECT_TRUE(near(s.roll_dy, mix(a.roll_dy, b.roll_dy))) << "y = " << y;
      EXPECT_TRUE(near(s.roll_dyy, mix(a.roll_dyy, b.roll_dyy))) << "y = " << y;
      EXPECT_TRUE(near(s.rise, mix(a.rise, b.rise))) << "y = " << y;
      EXPECT_TRUE(near(s.rise_dy, mix(a.rise_dy, b.rise_dy))) << "y = " << y;
      EXPECT_TRUE(near(s.rise_dyy, mix(a.rise_dyy, b.rise_dyy))) << "y = " << y;
      for (std::size_t q = 0; q < 4; ++q) {
        const ContactPointSample &pa = a.points[q / 2][q % 2], &pb = b.points[q / 2][q % 2];
        const ContactPointSample& p = s.points[q / 2][q % 2];
        ASSERT_EQ(p.present, pa.present || pb.present) << "y = " << y << ", point " << q;
        if (!p.present) continue;
        const bool both = pa.present && pb.present;
        one_table_only += both ? 0 : 1;
        auto col = [&](double ContactPointSample::*c) { return both ? mix(pa.*c, pb.*c) : pa.present ? pa.*c : pb.*c; };
        EXPECT_TRUE(near(p.gap, col(&ContactPointSample::gap))) << "y = " << y << ", point " << q;
        EXPECT_TRUE(near(p.y, col(&ContactPointSample::y))) << "y = " << y << ", point " << q;
        EXPECT_TRUE(near(p.z, col(&ContactPointSample::z))) << "y = " << y << ", point " << q;
        EXPECT_TRUE(near(p.rolling_radius, col(&ContactPointSample::rolling_radius))) << "y = " << y;
        EXPECT_TRUE(near(p.contact_angle, col(&ContactPointSample::contact_angle))) << "y = " << y;
        EXPECT_TRUE(near(p.a_unit, col(&ContactPointSample::a_unit))) << "y = " << y << ", point " << q;
        EXPECT_TRUE(near(p.b_unit, col(&ContactPointSample::b_unit))) << "y = " << y << ", point " << q;
        const double k = both ? mix(pa.stiffness, pb.stiffness) : pa.present ? mix(pa.stiffness, 0.0) : mix(0.0, pb.stiffness);
        EXPECT_TRUE(near(p.stiffness, k)) << "y = " << y << ", point " << q;
      }
    }
  }
  EXPECT_GT(one_table_only, 0);  // the positions include points in one gauge table only
}

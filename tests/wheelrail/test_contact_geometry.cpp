#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "setups.hpp"
#include "wheelrail/contact_table.hpp"

using namespace raildyn::wheelrail;
using namespace raildyn::wheelrail::testing_setups;

// Symmetric setup: mirror symmetry of the geometry gives Δr(-y) = -Δr(y),
// δ_L(y) = δ_R(-y), r_L(y) = r_R(-y), roll(-y) = -roll(y) (docs/theory/wheelrail.md#frames-and-signs).
TEST(ContactGeometry, SymmetricSetupIsMirrorSymmetric) {
  const ContactModel m = s1002_60e1();
  const ContactTable t = build_contact_table(m, {-10e-3, 10e-3, 201});
  const std::size_t n = t.rows.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ContactState& a = t.rows[i];
    const ContactState& b = t.rows[n - 1 - i];
    ASSERT_NEAR(a.y, -b.y, 1e-15);
    EXPECT_NEAR(a.delta_r(), -b.delta_r(), 1e-10) << "y = " << a.y;
    EXPECT_NEAR(a.wheel(Side::left).contact().contact_angle, b.wheel(Side::right).contact().contact_angle, 1e-9)
        << "y = " << a.y;
    EXPECT_NEAR(a.roll, -b.roll, 1e-12) << "y = " << a.y;
    EXPECT_NEAR(a.rise, b.rise, 1e-10) << "y = " << a.y;
  }
  EXPECT_NEAR(t.rows[100].roll, 0.0, 1e-14);
  EXPECT_NEAR(t.rows[100].rise, 0.0, 1e-14);
}

// Cone without roll: each wheel slides along a straight generatrix over a
// fixed rail point, so r = r0 ± λ y exactly and Δr = 2 λ y (analytic).
TEST(ContactGeometry, ConeWithoutRollGivesLinearDeltaR) {
  const ContactModel m = cone_60e1(0.15, false);
  const ContactTable t = build_contact_table(m, {-15e-3, 15e-3, 61});
  for (const ContactState& s : t.rows) {
    EXPECT_NEAR(s.delta_r(), 2.0 * 0.15 * s.y, 1e-13) << "y = " << s.y;
    EXPECT_NEAR(s.wheel(Side::left).contact().rolling_radius -
                    t.rows[30].wheel(Side::left).contact().rolling_radius,
                0.15 * s.y, 1e-13);
  }
}

// The cone touches the inclined 60E1 where the rail's normal is tilted toward
// the track centre by atan(λ) - atan(1/40) = 0.124 rad in the rail frame:
// on the gauge side of the head, on the R80 arc (|u| in 10.228..26.027 mm,
// R80 spans normal angles 0.034-0.234 rad), transverse radius 80 mm.
TEST(ContactGeometry, ConeTouchesTheR80Arc) {
  const ContactModel m = cone_60e1(0.15, true);
  const ContactState st = m.solve(0.0);
  const ContactPoint& c = st.wheel(Side::left).contact();
  EXPECT_NEAR(1.0 / c.rail_lateral_curvature, 0.080, 1e-9);
  // Contact angle = cone angle (zero roll, centred): atan(0.15).
  EXPECT_NEAR(c.contact_angle, std::atan(0.15), 1e-12);
  EXPECT_LT(c.rail_u, -0.010228);
  EXPECT_GT(c.rail_u, -0.026027);
}

// Two-point contact is found, not smoothed away: between the last tread-only
// and the first flange-root row there is a shift where both points touch.
TEST(ContactGeometry, TwoPointContactDetectedAtTheJump) {
  const ContactModel m = s1002_60e1();
  // Bisection on y for the switch of the left wheel's rigid contact from the
  // tread-side point to the flange-side point.
  // The tread contact lies at s > -18 mm and the flange-root one at s < -28 mm
  // around the jump (4-5 mm); -23 mm separates them.
  double lo = 4.0e-3, hi = 5.0e-3;
  auto flange_active = [&](double y) { return m.solve(y).wheel(Side::left).contact().wheel_s < -0.023; };
  ASSERT_FALSE(flange_active(lo));
  ASSERT_TRUE(flange_active(hi));
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (flange_active(mid) ? hi : lo) = mid;
  }
  for (double y : {lo, hi}) {
    const ContactState st = m.solve(y);
    const WheelContact& w = st.wheel(Side::left);
    ASSERT_EQ(w.count, 2) << "y = " << y;
    EXPECT_TRUE(w.two_point) << "y = " << y;
    EXPECT_LT(w.points[0].gap + w.points[1].gap, 1e-12) << "y = " << y;
    // The flange-side point has the steeper contact and the larger radius.
    EXPECT_GT(w.points[1].contact_angle, w.points[0].contact_angle + 0.1);
    EXPECT_GT(w.points[1].rolling_radius, w.points[0].rolling_radius + 1e-3);
  }
}

// A gauge the wheelset cannot fit is rejected by name and value.
TEST(ContactGeometry, TooNarrowGaugeIsAnError) {
  try {
    s1002_60e1(1.360, 0.46, 1.415);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("track.gauge 1.415 m"), std::string::npos) << m;
    EXPECT_NE(m.find("expected a gauge wider"), std::string::npos) << m;
  }
  EXPECT_THROW(s1002_60e1(-1.0), std::invalid_argument);
}

// 2-D table in Δgauge: moving a rail outward by d is, for that wheel, the
// same as moving the wheelset inward by d. Cone without roll (exact): the
// radii sum falls by λ Δg, Δr stays 2 λ y.
TEST(ContactGeometry, GaugeDeviationEqualsOppositeWheelShift) {
  const ContactModel m = cone_60e1(0.15, false);
  const std::vector<ContactTable> t = build_contact_table_2d(m, {-5e-3, 5e-3, 11}, {-3e-3, 3e-3, 13});
  ASSERT_EQ(t.size(), 13u);
  for (const ContactTable& tab : t) {
    for (const ContactState& s : tab.rows) {
      // Left rail out by Δg/2: left radius as for a wheelset shift y - Δg/2.
      const double expected = 0.15 * (s.y - 0.5 * tab.gauge_deviation) + 0.15 * (-s.y - 0.5 * tab.gauge_deviation);
      const double r_sum = s.wheel(Side::left).contact().rolling_radius + s.wheel(Side::right).contact().rolling_radius;
      const double r_sum0 = t[6].rows[5].wheel(Side::left).contact().rolling_radius +
                            t[6].rows[5].wheel(Side::right).contact().rolling_radius;
      EXPECT_NEAR(r_sum - r_sum0, expected, 1e-13);
      EXPECT_NEAR(s.delta_r(), 0.3 * s.y, 1e-13);
    }
  }
}

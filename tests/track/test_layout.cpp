#include <gtest/gtest.h>

#include <cmath>

#include "track/layout.hpp"

namespace raildyn::track {
namespace {

// Tangent 100 m, clothoid 80 m to R = 1000 m left with 0.1 rad cant, arc 300 m, clothoid 80 m
// back, tangent 100 m.
Layout s_curve() {
  return Layout({{SegmentKind::tangent, 100.0, 0.0, 0.0},
                 {SegmentKind::clothoid, 80.0, 1e-3, 0.1},
                 {SegmentKind::arc, 300.0, 1e-3, 0.1},
                 {SegmentKind::clothoid, 80.0, 0.0, 0.0},
                 {SegmentKind::tangent, 100.0, 0.0, 0.0}});
}

TEST(Layout, ClothoidCurvatureAndCantLinearInS) {
  const Layout L = s_curve();
  EXPECT_DOUBLE_EQ(L.length(), 660.0);
  for (double s = 100.0; s <= 180.0; s += 7.3) {
    const LayoutPoint p = L.at(s);
    EXPECT_NEAR(p.curvature, 1e-3 * (s - 100.0) / 80.0, 1e-15) << s;
    EXPECT_NEAR(p.cant, 0.1 * (s - 100.0) / 80.0, 1e-14) << s;
    EXPECT_DOUBLE_EQ(p.dcurvature_ds, 1e-3 / 80.0);
    EXPECT_NEAR(p.cant_height, 1.5 * std::sin(p.cant), 1e-15);
  }
  EXPECT_NEAR(L.at(600.0).dcurvature_ds, 0.0, 0.0);
  EXPECT_NEAR(L.at(500.0).dcurvature_ds, -1e-3 / 80.0, 1e-18);
}

// Heading is the integral of κ: continuous at each junction and equal to the closed form.
TEST(Layout, HeadingContinuousAndIntegralOfCurvature) {
  const Layout L = s_curve();
  for (const double j : {100.0, 180.0, 480.0, 560.0}) {
    const LayoutPoint a = L.at(j - 1e-9);
    const LayoutPoint b = L.at(j);
    EXPECT_NEAR(a.heading, b.heading, 1e-11) << j;
    EXPECT_NEAR(a.x, b.x, 1e-8) << j;
    EXPECT_NEAR(a.y, b.y, 1e-8) << j;
  }
  // ∫κ ds: 80 m clothoid gives 0.04 rad, the 300 m arc 0.3 rad, the second clothoid 0.04 rad.
  EXPECT_NEAR(L.at(180.0).heading, 0.04, 1e-15);
  EXPECT_NEAR(L.at(480.0).heading, 0.34, 1e-14);
  EXPECT_NEAR(L.at(660.0).heading, 0.38, 1e-14);
  // κ > 0 curves left: the track moves to +y.
  EXPECT_GT(L.at(660.0).y, 0.0);
}

// Positions against the closed-form circle: after an arc of length s at curvature κ from the
// origin along x: x = sin(κs)/κ, y = (1 - cos(κs))/κ.
TEST(Layout, ArcPositionsMatchCircle) {
  const double k = 1.0 / 250.0;
  const Layout L({{SegmentKind::arc, 1500.0, k, 0.05}});
  for (double s = 0.0; s <= 1500.0; s += 123.0) {
    const LayoutPoint p = L.at(s);
    EXPECT_NEAR(p.x, std::sin(k * s) / k, 1e-9) << s;
    EXPECT_NEAR(p.y, (1.0 - std::cos(k * s)) / k, 1e-9) << s;
  }
  const Layout right({{SegmentKind::arc, 100.0, -k, -0.05}});
  EXPECT_LT(right.at(100.0).y, 0.0);
}

// A tangent after a curve, far down the line: the position is the curve's end plus s along
// its heading, at 30 km as at 30 m (the closed form, not a quadrature that grows with s).
TEST(Layout, FarDownATangentThePositionIsExact) {
  const Layout L({{SegmentKind::clothoid, 80.0, 1e-3, 0.0},
                  {SegmentKind::arc, 100.0, 1e-3, 0.0},
                  {SegmentKind::clothoid, 80.0, 0.0, 0.0},
                  {SegmentKind::tangent, 30000.0, 0.0, 0.0}});
  const LayoutPoint end = L.at(260.0);
  for (const double u : {30.0, 12345.6, 30000.0}) {
    const LayoutPoint p = L.at(260.0 + u);
    EXPECT_NEAR(p.x, end.x + u * std::cos(end.heading), 1e-9 * u) << u;
    EXPECT_NEAR(p.y, end.y + u * std::sin(end.heading), 1e-9 * u) << u;
    EXPECT_DOUBLE_EQ(p.heading, end.heading);
  }
}

// alignment_at() gives at()'s heading, curvature, cant and derivatives everywhere.
TEST(Layout, AlignmentAtAgreesWithAtWithoutThePosition) {
  const Layout L = s_curve();
  for (double s = 0.0; s <= L.length(); s += 13.7) {
    const LayoutPoint p = L.at(s), a = L.alignment_at(s);
    EXPECT_DOUBLE_EQ(a.s, p.s);
    EXPECT_DOUBLE_EQ(a.heading, p.heading) << s;
    EXPECT_DOUBLE_EQ(a.curvature, p.curvature) << s;
    EXPECT_DOUBLE_EQ(a.dcurvature_ds, p.dcurvature_ds) << s;
    EXPECT_DOUBLE_EQ(a.cant, p.cant) << s;
    EXPECT_DOUBLE_EQ(a.dcant_ds, p.dcant_ds) << s;
  }
  EXPECT_THROW(L.alignment_at(L.length() + 1.0), std::out_of_range);
}

// A clothoid from zero curvature against the Fresnel series
// y = a s³/6 - a³ s⁷/336 + a⁵ s¹¹/42240 - ..., a = dκ/ds (next term 1.6e-10 m here).
TEST(Layout, ClothoidOffsetMatchesFresnelSeries) {
  const double len = 120.0;
  const double k1 = 1.0 / 600.0;
  const Layout L({{SegmentKind::clothoid, len, k1, 0.0}});
  const double a = k1 / len;  // dκ/ds
  const double y = a * std::pow(len, 3) / 6.0 - std::pow(a, 3) * std::pow(len, 7) / 336.0 +
                   std::pow(a, 5) * std::pow(len, 11) / 42240.0;
  EXPECT_NEAR(L.at(len).y, y, 1e-9);
}

TEST(Layout, CantConversions) {
  EXPECT_NEAR(cant_angle(0.150), std::asin(0.1), 1e-15);
  EXPECT_NEAR(cant_height(cant_angle(0.160)), 0.160, 1e-15);
}

TEST(Layout, BadSegmentsNameFieldAndValue) {
  try {
    Layout({{SegmentKind::tangent, 10.0, 0.0, 0.0}, {SegmentKind::arc, -5.0, 1e-3, 0.0}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "layout: segments[1].length: expected > 0 m, got -5");
  }
  EXPECT_THROW(Layout({{SegmentKind::tangent, 10.0, 1e-3, 0.0}}), std::invalid_argument);
  EXPECT_THROW(Layout({{SegmentKind::arc, 10.0, 1e-3, 0.3}}), std::invalid_argument);
  EXPECT_THROW(Layout({{SegmentKind::arc, 10.0, NAN, 0.0}}), std::invalid_argument);
  EXPECT_THROW(Layout({}), std::invalid_argument);
  EXPECT_THROW(s_curve().at(661.0), std::out_of_range);
}

}  // namespace
}  // namespace raildyn::track

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "wheelrail/hertz.hpp"
#include "wheelrail/kalker.hpp"

using namespace raildyn::wheelrail;

namespace {
// A, B with the given θ: cos θ = (B - A)/(A + B), A + B = 1.
std::pair<double, double> ab_for(double theta_deg) {
  const double c = std::cos(theta_deg * std::numbers::pi / 180.0);
  return {0.5 * (1.0 - c), 0.5 * (1.0 + c)};
}
}  // namespace

// Published Hertz table (docs/theory/wheelrail.md#hertz, from Timoshenko & Goodier's table): θ = 45°
// gives m = 1.926, n = 0.604 (three decimals).
TEST(Hertz, CoefficientsAt45Degrees) {
  const auto [A, B] = ab_for(45.0);
  const HertzCoefficients c = hertz_coefficients(A, B);
  EXPECT_NEAR(c.theta, std::numbers::pi / 4.0, 1e-12);
  EXPECT_NEAR(c.m, 1.926, 5e-4);
  EXPECT_NEAR(c.n, 0.604, 5e-4);
}

// θ = 90° (A = B): circular contact, m = n = r = 1; a sphere of radius R on
// a plane (A = B = 1/(2R)): a = (3 N R/(4 E*))^(1/3), δ = a²/R,
// N = (4/3) E* sqrt(R) δ^1.5 (Hertz 1882; Johnson, Contact Mechanics, §4.2).
TEST(Hertz, CircularLimitIsTheSphereSolution) {
  const double R = 0.46, N = 1e5;
  const ElasticMaterial mat;
  const double e_star = mat.youngs_modulus / (2.0 * (1.0 - mat.poisson_ratio * mat.poisson_ratio));
  const double r_eff = R;
  const HertzContact h = hertz_contact(1.0 / (2.0 * R), 1.0 / (2.0 * R), N, mat);
  EXPECT_NEAR(h.coefficients.m, 1.0, 1e-12);
  EXPECT_NEAR(h.coefficients.n, 1.0, 1e-12);
  EXPECT_NEAR(h.coefficients.r, 1.0, 1e-12);
  const double a = std::cbrt(3.0 * N * r_eff / (4.0 * e_star));
  EXPECT_NEAR(h.a / a, 1.0, 1e-12);
  EXPECT_NEAR(h.b / a, 1.0, 1e-12);
  EXPECT_NEAR(h.approach / (a * a / r_eff), 1.0, 1e-12);
  EXPECT_NEAR(h.stiffness / (4.0 / 3.0 * e_star * std::sqrt(r_eff)), 1.0, 1e-12);
}

// Rolling-direction convention (docs/theory/wheelrail.md#hertz): a along x; if A < B, a = m c > b.
// The load-approach law N = K_H δ^1.5 holds at any load, and the ellipse
// reproduces the given curvature ratio through Johnson's relations
// B/A = ((a/b)² E(e) - K(e)) / (K(e) - E(e)) (independent check).
TEST(Hertz, OrientationAndConsistency) {
  const ElasticMaterial mat;
  const HertzContact wide = hertz_contact(1.0 / 0.46, 1.0 / 0.3 + 1.0 / 0.5, 7e4, mat);  // A < B
  EXPECT_GT(wide.a, wide.b);
  const HertzContact narrow = hertz_contact(4.0, 1.0, 7e4, mat);  // A > B
  EXPECT_LT(narrow.a, narrow.b);
  EXPECT_NEAR(wide.stiffness * std::pow(wide.approach, 1.5) / 7e4, 1.0, 1e-12);
  const double e = wide.coefficients.eccentricity;
  const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  const double ratio = ((wide.a / wide.b) * (wide.a / wide.b) * E - K) / (K - E);
  EXPECT_NEAR(ratio, (1.0 / 0.3 + 1.0 / 0.5) / (1.0 / 0.46), 1e-9);
  EXPECT_THROW(hertz_contact(1.0, -0.5, 1e4), std::invalid_argument);
}

// Kalker 1990, Table E.3 (and docs/theory/wheelrail.md#kalker): a/b = 1, ν = 0.25.
TEST(Kalker, TableValuesAtCircularContact) {
  const KalkerCoefficients c = kalker_coefficients(1.0, 0.25);
  EXPECT_DOUBLE_EQ(c.c11, 4.12);
  EXPECT_DOUBLE_EQ(c.c22, 3.67);
  EXPECT_DOUBLE_EQ(c.c23, 1.47);
}

// Interpolation as docs/theory/wheelrail.md#kalker states it: linear in ν between the 0.25 and 0.5
// columns, linear in the tabulated ratio. Expected values computed by hand
// from Table E.3 entries.
TEST(Kalker, InterpolatesLinearly) {
  // a/b = 1, ν = 0.3: C11 = 4.12 + 0.2 (5.20 - 4.12).
  EXPECT_NEAR(kalker_coefficients(1.0, 0.3).c11, 4.336, 1e-12);
  // a/b = 0.45, ν = 0.25: C22 halfway between 2.88 (0.4) and 3.01 (0.5).
  EXPECT_NEAR(kalker_coefficients(0.45, 0.25).c22, 2.945, 1e-12);
  // b/a = 0.5 (a/b = 2), ν = 0: C23 = 2.35 (table row).
  EXPECT_NEAR(kalker_coefficients(2.0, 0.0).c23, 2.35, 1e-12);
  // Between b/a = 0.5 and 0.4 at b/a = 0.45, ν = 0.5: C11 = (6.11 + 6.57)/2.
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.45, 0.5).c11, 6.34, 1e-12);
  EXPECT_THROW(kalker_coefficients(0.05, 0.3), std::out_of_range);
  EXPECT_THROW(kalker_coefficients(1.0, 0.6), std::out_of_range);
}

// The table a creep law holds, interpolated in ν once. kalker_coefficients() is now this
// table built for one call, so their equality only guards the two entry points; the values
// themselves are the literature checks above. What the table adds is checked here: between
// the ν columns (0, 0.25, 0.5) it is linear in ν, so at a table row (a/b = 1) ν = 0.125 is
// the mean of ν = 0 and 0.25; and the range checks.
TEST(Kalker, TableAtOneNuIsTheTwoWayInterpolation) {
  for (const double nu : {0.0, 0.1, 0.25, 0.3, 0.5}) {
    const KalkerTable table(nu);
    for (double a_over_b = 0.1; a_over_b <= 10.0; a_over_b *= 1.037) {
      const KalkerCoefficients t = table.at(a_over_b), k = kalker_coefficients(a_over_b, nu);
      EXPECT_EQ(t.c11, k.c11) << a_over_b << " " << nu;
      EXPECT_EQ(t.c22, k.c22) << a_over_b << " " << nu;
      EXPECT_EQ(t.c23, k.c23) << a_over_b << " " << nu;
      EXPECT_EQ(t.c33, k.c33) << a_over_b << " " << nu;
    }
  }
  EXPECT_NEAR(KalkerTable(0.3).at(1.0).c11, 4.336, 1e-12);
  const KalkerCoefficients mid = KalkerTable(0.125).at(1.0), lo = KalkerTable(0.0).at(1.0),
                           hi = KalkerTable(0.25).at(1.0);
  EXPECT_NEAR(mid.c11, 0.5 * (lo.c11 + hi.c11), 1e-12);
  EXPECT_NEAR(mid.c23, 0.5 * (lo.c23 + hi.c23), 1e-12);
  EXPECT_GT(std::abs(hi.c11 - lo.c11), 0.1);  // the columns differ, so the mean is a real check
  EXPECT_THROW(KalkerTable(0.3).at(10.5), std::out_of_range);
  EXPECT_THROW(KalkerTable(-0.1), std::out_of_range);
}

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "setups.hpp"
#include "wheelrail/conicity.hpp"
#include "wheelrail/contact_table.hpp"

using namespace raildyn::wheelrail;
using namespace raildyn::wheelrail::testing_setups;

namespace {
DeltaRFunction delta_r_of(const ContactModel& m, Grid g = {}) {
  const ContactTable t = build_contact_table(m, g);
  return DeltaRFunction(t.y(), t.delta_r());
}
}  // namespace

// docs/theory/wheelrail.md#equivalent-conicity: a cone with roll_in_rolling_radius off gives exactly its slope, by
// both EN 15302 methods (Annex B: Δr = 2λy is Klingel's linear case; Annex C:
// the regression line of a line), to 1e-6, at every amplitude.
TEST(Conicity, ConeWithoutRollIsItsSlope) {
  for (double lambda : {0.05, 0.15, 0.30}) {
    const DeltaRFunction dr = delta_r_of(cone_60e1(lambda, false));
    for (double amp = 0.5e-3; amp <= 7.01e-3; amp += 0.5e-3) {
      EXPECT_NEAR(equivalent_conicity(dr, amp), lambda, 1e-6) << "λ " << lambda << " ŷ " << amp;
      EXPECT_NEAR(equivalent_conicity(dr, amp, ConicityMethod::regression_annex_c), lambda, 1e-6);
    }
  }
}

// docs/theory/wheelrail.md#equivalent-conicity: with roll the small-amplitude value is λ/(1 - λ(r0 + R_r)/b),
// R_r the rail-head transverse radius at the contact (R80 here), b half the
// lateral distance between the contact points; to 0.5 % at every amplitude
// (the cone has no flange, so none is in flange contact).
TEST(Conicity, ConeWithRollMatchesTheRollFormula) {
  const double lambda = 0.15, r0 = 0.43;
  const ContactModel m = cone_60e1(lambda, true);
  const ContactState c = m.solve(0.0);
  const double b = 0.5 * (c.wheel(Side::left).contact().y - c.wheel(Side::right).contact().y);
  const double rail_radius = 1.0 / c.wheel(Side::left).contact().rail_lateral_curvature;
  const double expected = lambda / (1.0 - lambda * (r0 + rail_radius) / b);
  EXPECT_GT(expected / lambda, 1.09);  // docs/theory/wheelrail.md#equivalent-conicity: 1.09 to 1.17 λ at λ = 0.15
  EXPECT_LT(expected / lambda, 1.17);
  const DeltaRFunction dr = delta_r_of(m);
  for (double amp = 0.5e-3; amp <= 7.01e-3; amp += 0.5e-3) {
    EXPECT_NEAR(equivalent_conicity(dr, amp) / expected, 1.0, 5e-3) << "ŷ " << amp;
  }
}

// Published values quoted by the issue and docs/theory/wheelrail.md#equivalent-conicity (approximate):
// S1002 on 60E1 1:40,
// 1435/1360 mm, tan γe at 3 mm about 0.15-0.2.
TEST(Conicity, S1002On60E1At3mmIsInTheLiteratureBand) {
  const DeltaRFunction dr = delta_r_of(s1002_60e1());
  const double t = equivalent_conicity(dr, 3e-3);
  EXPECT_GT(t, 0.15);
  EXPECT_LT(t, 0.20);
}

// Annex B amplitude is half peak-to-peak: for an asymmetric Δr (a cone pair
// offset by δ0: Δr = 2λ(y - y0)) the result is still λ, centred on y0.
TEST(Conicity, OffsetLinearDeltaRStillGivesItsSlope) {
  std::vector<double> y, d;
  for (int i = 0; i <= 300; ++i) {
    y.push_back(-15e-3 + 1e-4 * i);
    d.push_back(2.0 * 0.2 * (y.back() - 1.3e-3));
  }
  const DeltaRFunction dr(y, d);
  EXPECT_NEAR(dr.equilibrium(), 1.3e-3, 1e-15);
  EXPECT_NEAR(equivalent_conicity(dr, 4e-3), 0.2, 1e-9);
}

TEST(Conicity, BadAmplitudeIsAnError) {
  const DeltaRFunction dr({-1e-3, 1e-3}, {-2e-4, 2e-4});
  EXPECT_THROW(equivalent_conicity(dr, 0.0), std::invalid_argument);
  EXPECT_THROW(equivalent_conicity(dr, 2e-3), std::runtime_error);
}

// Orifice laws of docs/theory/damper.md#orifice-flow. Expected values come from the
// manual's equations (7)-(13) evaluated in closed form in the test.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "damper/orifice.hpp"

namespace raildyn::damper {
namespace {

const OrificeParams kShort{0.45e-3, 1.8e-3};  // l/d = 4, the piston orifices
const OrificeParams kThin{0.40e-3, 0.40e-3};  // l/d = 1, the base orifice
const MeanFluid kOil{870.0, 31e-6};

// Eq. (10) with eq. (11): C_q = λ/(λ/C_qu + 20(1 + 2.25 l/d)).
double lichtarowicz(double lambda, double l_over_d) {
  return lambda / (lambda / (0.827 - 0.0085 * l_over_d) + 20.0 * (1.0 + 2.25 * l_over_d));
}

TEST(Orifice, ClassFollowsLengthOverDiameter) {
  EXPECT_EQ(orifice_class_for(0.0), OrificeClass::thin_bladed);
  EXPECT_EQ(orifice_class_for(1.999), OrificeClass::thin_bladed);
  EXPECT_EQ(orifice_class_for(2.0), OrificeClass::short_tube);
  EXPECT_EQ(orifice_class_for(10.0), OrificeClass::short_tube);
  EXPECT_EQ(orifice_class_for(10.01), OrificeClass::automatic);
  EXPECT_TRUE(near_class_boundary(1.95));
  EXPECT_FALSE(near_class_boundary(1.8));
  EXPECT_EQ(Orifice(kShort, {}, "o").orifice_class(), OrificeClass::short_tube);
  EXPECT_EQ(Orifice(kThin, {}, "o").orifice_class(), OrificeClass::thin_bladed);
  // A forced class is honoured near the boundary.
  const OrificeParams forced{1e-3, 2.05e-3, OrificeClass::thin_bladed};
  EXPECT_EQ(Orifice(forced, {}, "o").orifice_class(), OrificeClass::thin_bladed);
}

TEST(Orifice, ShortLawIsContinuousAtTheSwitchForBothLaminarLaws) {
  // Expected: eqs. (12)-(13) are built so C_q(10⁻) = C_q(10⁺) = eq. (10) at λ = 10.
  for (LaminarLaw law : {LaminarLaw::linear, LaminarLaw::paper_sqrt}) {
    FlowLawParams flow_law;
    flow_law.laminar_law = law;
    const Orifice o(kShort, flow_law, "o");
    const double at_switch = lichtarowicz(10.0, 4.0);
    EXPECT_NEAR(o.flow_coefficient(10.0), at_switch, 1e-15);
    EXPECT_NEAR(o.flow_coefficient(10.0 - 1e-9), at_switch, 1e-10);
  }
}

TEST(Orifice, LaminarLawsHaveTheirShapesBelowTheSwitch) {
  // Expected: linear C_q = C_q(10) λ/10; paper_sqrt C_q = C_q(10) sqrt(λ/10) (eqs. 12-13).
  const double at_switch = lichtarowicz(10.0, 4.0);
  const Orifice linear(kShort, {}, "o");
  FlowLawParams sqrt_law;
  sqrt_law.laminar_law = LaminarLaw::paper_sqrt;
  const Orifice paper(kShort, sqrt_law, "o");
  EXPECT_NEAR(linear.flow_coefficient(2.5), at_switch * 0.25, 1e-15);
  EXPECT_NEAR(paper.flow_coefficient(2.5), at_switch * 0.5, 1e-15);
}

TEST(Orifice, ThinLawReaches95PercentAtTheCriticalFlowNumber) {
  // Expected: eq. (8): C_q(λ_crit)/C_q∞ = tanh(C_b) >= 0.95; tanh(1.9) = 0.95624.
  const Orifice o(kThin, {}, "o");
  const double ratio = o.flow_coefficient(1700.0) / o.flow_coefficient(1e9);
  EXPECT_GE(ratio, 0.95);
  EXPECT_NEAR(ratio, std::tanh(1.9), 1e-12);
}

TEST(Orifice, ThinLawLimitIsPiecewiseLinearAndContinuousAtOne) {
  // Expected: eq. (9): 0.61 + 0.17 l/d up to 1, then 0.78 + 0.03 (l/d − 1).
  auto limit = [](double l_over_d) {
    return Orifice(OrificeParams{1e-3, l_over_d * 1e-3}, {}, "o").flow_coefficient(1e9);
  };
  EXPECT_NEAR(limit(0.0), 0.61, 1e-12);
  EXPECT_NEAR(limit(0.5), 0.695, 1e-12);
  EXPECT_NEAR(limit(1.0), 0.78, 1e-12);
  EXPECT_NEAR(limit(1.5), 0.795, 1e-12);
  EXPECT_NEAR(limit(1.0 - 1e-9), limit(1.0 + 1e-9), 1e-9);
}

TEST(Orifice, ShortLawHasLichtarowiczLimits) {
  const Orifice o(kShort, {}, "o");
  // Turbulent limit: C_qu = 0.827 − 0.0085 l/d (eq. 11) = 0.793 at l/d = 4.
  EXPECT_NEAR(o.flow_coefficient(1e12), 0.793, 1e-9);
  // Small-λ limit of eq. (10): λ/(20 (1 + 2.25 l/d)); seen when eq. (10) is kept
  // down to small λ by moving the switch.
  FlowLawParams keep_eq10;
  keep_eq10.short_law_switch = 1e-6;
  const Orifice eq10(kShort, keep_eq10, "o");
  const double lambda = 1e-3;
  EXPECT_NEAR(eq10.flow_coefficient(lambda) / (lambda / 200.0), 1.0, 1e-5);
  // Slopes at λ = 10: the linear law's C_q(10)/10 over eq. (10)'s K/(10/C_qu + K)²
  // is 1 + 10/(C_qu K) = 1.063 (the manual's "≈ 1.06", docs/theory/damper.md#short-orifices).
  const double h = 1e-6;
  const double slope_below = (o.flow_coefficient(10.0 - h) - o.flow_coefficient(10.0 - 2 * h)) / h;
  const double slope_above = (o.flow_coefficient(10.0 + 2 * h) - o.flow_coefficient(10.0 + h)) / h;
  const double expected = 1.0 + 10.0 / (0.793 * 200.0);
  EXPECT_NEAR(slope_below / slope_above, expected, 1e-5);
  EXPECT_NEAR(expected, 1.06, 0.005);
}

TEST(Orifice, FlowIsOddInPressureDifferenceAndContinuousThroughZero) {
  for (const OrificeParams& params : {kShort, kThin}) {
    const Orifice o(params, {}, "o");
    for (double dp : {1e-9, 1e-3, 10.0, 1e4, 5e6}) {
      const OrificeFlow plus = o.flow(dp, kOil);
      const OrificeFlow minus = o.flow(-dp, kOil);
      EXPECT_GT(plus.volume_flow, 0.0);
      EXPECT_EQ(minus.volume_flow, -plus.volume_flow);
      EXPECT_EQ(minus.flow_number, plus.flow_number);
      EXPECT_EQ(plus.mass_flow, kOil.density * plus.volume_flow);
    }
    EXPECT_EQ(o.flow(0.0, kOil).volume_flow, 0.0);
  }
  // Linear law: near ΔP = 0 the short orifice is a laminar conductance
  // Q = 2 k d A ΔP/(ρ ν) with k = C_q(10)/10 (eqs. 3, 5, 12): expected in closed form.
  const Orifice o(kShort, {}, "o");
  const double k = lichtarowicz(10.0, 4.0) / 10.0;
  const double conductance = 2.0 * k * kShort.diameter * o.area() / (kOil.density * kOil.kinematic_viscosity);
  EXPECT_NEAR(o.flow(1e-6, kOil).volume_flow, conductance * 1e-6, 1e-12 * conductance * 1e-6);
  EXPECT_NEAR(o.flow(-1e-6, kOil).volume_flow, -conductance * 1e-6, 1e-12 * conductance * 1e-6);
}

TEST(Orifice, PaperSqrtLawGivesThreeQuarterPowerFlow) {
  // Expected: C_q ∝ sqrt(λ) ∝ ΔP^(1/4) so Q ∝ ΔP^(3/4): ×16 in ΔP gives ×8 in Q.
  FlowLawParams law;
  law.laminar_law = LaminarLaw::paper_sqrt;
  const Orifice o(kShort, law, "o");
  EXPECT_NEAR(o.flow(16e-6, kOil).volume_flow / o.flow(1e-6, kOil).volume_flow, 8.0, 1e-9);
}

TEST(Orifice, FlowMatchesEquationThreeInTheTurbulentRange) {
  // Expected: Q = C_q A sqrt(2ΔP/ρ) with λ = d sqrt(2ΔP/ρ)/ν (eqs. 3, 5, 10).
  const Orifice o(kShort, {}, "o");
  const double dp = 5e6;
  const double u = std::sqrt(2.0 * dp / kOil.density);
  const double lambda = kShort.diameter * u / kOil.kinematic_viscosity;
  const OrificeFlow f = o.flow(dp, kOil);
  EXPECT_NEAR(f.flow_number, lambda, 1e-10 * lambda);
  EXPECT_NEAR(f.flow_coefficient, lichtarowicz(lambda, 4.0), 1e-14);
  EXPECT_NEAR(f.volume_flow, lichtarowicz(lambda, 4.0) * o.area() * u, 1e-12 * f.volume_flow);
}

TEST(Orifice, LongOrificeAndNegativeDiameterAreRejected) {
  try {
    Orifice(OrificeParams{0.4e-3, 4.1e-3}, {}, "orifice1");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("orifice1.length"), std::string::npos) << what;
    EXPECT_NE(what.find("l/d <= 10"), std::string::npos) << what;
  }
  try {
    Orifice(OrificeParams{-0.4e-3, 0.4e-3}, {}, "orifice3");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("orifice3.diameter"), std::string::npos) << what;
    EXPECT_NE(what.find("> 0 m"), std::string::npos) << what;
  }
  // A forced thin-bladed class far past l/d = 2 has no C_q∞ (eq. 9).
  EXPECT_THROW(Orifice(OrificeParams{1e-3, 3e-3, OrificeClass::thin_bladed}, {}, "o"),
               std::invalid_argument);
  FlowLawParams weak_tanh;
  weak_tanh.tanh_coefficient = 1.5;  // tanh(1.5) = 0.905 < 0.95
  EXPECT_THROW(Orifice(kThin, weak_tanh, "o"), std::invalid_argument);
}

TEST(OneWayValve, ConductsOneWayWithARampedArea) {
  // Check valve: closed for ΔP <= 0, area fraction ΔP/Δp_open, full beyond.
  const OrificeParams cv{4e-3, 1e-3};
  const OneWayValve valve(cv, {}, 0.0, 1e4, "check_valve");
  const Orifice full(cv, {}, "full");
  EXPECT_EQ(valve.flow(-100.0, kOil).volume_flow, 0.0);
  EXPECT_EQ(valve.flow(0.0, kOil).volume_flow, 0.0);
  EXPECT_DOUBLE_EQ(valve.flow(2.5e3, kOil).volume_flow, 0.25 * full.flow(2.5e3, kOil).volume_flow);
  EXPECT_DOUBLE_EQ(valve.flow(5e4, kOil).volume_flow, full.flow(5e4, kOil).volume_flow);
  // Relief valve: closed up to cracking, linear opening over the rise.
  const OneWayValve relief(OrificeParams{3e-3, 0.5e-3}, {}, 1e7, 1e6, "relief");
  EXPECT_EQ(relief.flow(0.999e7, kOil).volume_flow, 0.0);
  EXPECT_DOUBLE_EQ(relief.opening_fraction(1.05e7), 0.5);
  EXPECT_GT(relief.flow(1.05e7, kOil).volume_flow, 0.0);
  EXPECT_EQ(relief.orifice().orifice_class(), OrificeClass::thin_bladed);
}

}  // namespace
}  // namespace raildyn::damper

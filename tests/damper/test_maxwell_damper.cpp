// The Maxwell damper element (docs/theory/damper.md#maxwell-baseline) on its own: the
// dashpot laws, their inverses, the knee, validation and the state equation.
// Its behaviour on the rig (complex stiffness, k_s → ∞) is in
// tests/scenarios/test_maxwell_rig.cpp, which links the CVODE rig.

#include "damper/maxwell_damper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace raildyn::damper {
namespace {

// The typical yaw damper of docs/theory/damper.md#maxwell-baseline: c1 = 300 kN·s/m, F_b = 3 kN (v_b = 0.01 m/s), c2 = 20 kN·s/m.
MaxwellDamperParams bilinear(double knee_width = 0.0) {
  MaxwellDamperParams p;
  p.law = DashpotLawKind::bilinear;
  p.bilinear = {300e3, 3e3, 20e3, knee_width};
  return p;
}

MaxwellDamperParams table(std::vector<double> v, std::vector<double> f) {
  MaxwellDamperParams p;
  p.law = DashpotLawKind::table;
  p.table = {std::move(v), std::move(f)};
  return p;
}

// An asymmetric table: segment slopes 50, 200, 300, 20 kN·s/m from compression to rebound.
MaxwellDamperParams asymmetric_table() {
  return table({-0.1, -0.01, 0.0, 0.01, 0.1}, {-6.5e3, -2e3, 0.0, 3e3, 4.8e3});
}

std::vector<double> velocity_grid() {  // both signs, across every knee and past the table ends
  std::vector<double> v;
  for (int i = -300; i <= 300; ++i) v.push_back(1e-3 * i);
  return v;
}

std::string message_of(const MaxwellDamperParams& p) {
  try {
    MaxwellDamper element(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(DashpotLaw, InverseRoundTripsEveryLaw) {
  MaxwellDamperParams linear;
  linear.law = DashpotLawKind::linear;
  linear.damping = 750e3;
  const std::vector<MaxwellDamperParams> laws = {
      linear, bilinear(), bilinear(4e-3), asymmetric_table(),
      table({0.0, 0.01, 0.1}, {0.0, 3e3, 4.8e3})};  // mirrored half table
  for (const auto& p : laws) {
    const DashpotLaw law(p);
    for (double v : velocity_grid()) {
      // f⁻¹(f(v)) = v: analytic inverses and linear interpolation are exact up to round-off
      // of a few operations on numbers of magnitude 0.3 m/s.
      EXPECT_NEAR(law.velocity(law.force(v)), v, 1e-15) << "law " << static_cast<int>(p.law) << " v " << v;
    }
  }
}

TEST(DashpotLaw, SharpKneeSitsAtTheBlowOffForce) {
  const DashpotLaw law(bilinear());
  const double v_b = 0.01, h = 1e-6;  // v_b = F_b / c1 = 3 kN / 300 kN·s/m
  EXPECT_NEAR(law.force(v_b), 3e3, 1e-9);
  EXPECT_NEAR(law.velocity(3e3), v_b, 1e-15);
  EXPECT_NEAR(law.force(-v_b), -3e3, 1e-9);  // odd law
  // One-sided slopes on the two branches are c1 and c2 (the law is exactly linear on each side).
  EXPECT_NEAR((law.force(v_b) - law.force(v_b - h)) / h, 300e3, 1e-3);
  EXPECT_NEAR((law.force(v_b + h) - law.force(v_b)) / h, 20e3, 1e-3);
  // On the high branch: F_b + c2 (0.1 − 0.01) m/s = 3 kN + 1.8 kN.
  EXPECT_NEAR(law.force(0.1), 4.8e3, 1e-9);
}

TEST(DashpotLaw, SmoothKneeIsTheStatedQuadraticBlend) {
  const double w = 4e-3, v_b = 0.01;
  const DashpotLaw smooth(bilinear(w));
  const DashpotLaw sharp(bilinear());
  // Outside [v_b − w/2, v_b + w/2] the blend equals the sharp law.
  for (double v : {0.0, 0.005, v_b - w / 2, v_b + w / 2, 0.05, 0.2}) EXPECT_NEAR(smooth.force(v), sharp.force(v), 1e-9);
  // At v_b the blend lies (c1 − c2) w / 8 = 280e3 · 4e-3 / 8 = 140 N below F_b (maxwell_damper_params.hpp).
  EXPECT_NEAR(smooth.force(v_b), 3e3 - 140.0, 1e-9);
  // C¹: the slope is continuous at both ends of the blend and halfway, (c1 + c2)/2, at v_b.
  const double h = 1e-7;
  auto slope = [&](double v) { return (smooth.force(v + h) - smooth.force(v - h)) / (2 * h); };
  // A central difference straddling a blend end sees half a step of the ramp f″ = ∓(c1 − c2)/w:
  // c1 − (c1 − c2) h/(4w) and c2 + (c1 − c2) h/(4w); the round-off of the difference is ~1e-5 N·s/m.
  EXPECT_NEAR(slope(v_b - w / 2), 300e3 - 280e3 * h / (4 * w), 1e-3);
  EXPECT_NEAR(slope(v_b), 160e3, 1e-3);
  EXPECT_NEAR(slope(v_b + w / 2), 20e3 + 280e3 * h / (4 * w), 1e-3);
}

TEST(DashpotLaw, TableIsInterpolatedAndExtrapolatedWithTheEndSlopes) {
  const DashpotLaw law(asymmetric_table());
  EXPECT_NEAR(law.force(0.005), 1.5e3, 1e-9);     // halfway along 0..0.01 m/s → 0..3 kN
  EXPECT_NEAR(law.force(-0.055), -4.25e3, 1e-9);  // halfway along −0.1..−0.01 → −6.5..−2 kN
  EXPECT_NEAR(law.force(0.2), 6.8e3, 1e-9);       // last slope 20 kN·s/m: 4.8 kN + 0.1 m/s · 20 kN·s/m
  EXPECT_NEAR(law.force(-0.2), -11.5e3, 1e-9);    // first slope 50 kN·s/m: −6.5 kN − 0.1 m/s · 50 kN·s/m
  const DashpotLaw mirrored(table({0.0, 0.01, 0.1}, {0.0, 3e3, 4.8e3}));
  EXPECT_NEAR(mirrored.force(-0.05), -3.8e3, 1e-9);  // −f(0.05) = −(3 kN + 0.04 · 20 kN)
}

TEST(DashpotLaw, RejectsTablesThatAreNotStrictlyIncreasingThroughTheOrigin) {
  EXPECT_NE(message_of(table({0.0, 0.01, 0.1}, {0.0, 3e3, 2e3})).find("table.forces[2]"), std::string::npos);
  EXPECT_NE(message_of(table({0.0, 0.1, 0.05}, {0.0, 3e3, 4e3})).find("table.velocities[2]"), std::string::npos);
  EXPECT_NE(message_of(table({0.01, 0.1}, {1e3, 3e3})).find("a point at 0 m/s"), std::string::npos);
  EXPECT_NE(message_of(table({0.0, 0.1}, {10.0, 3e3})).find("f(0) = 0"), std::string::npos);
  EXPECT_NE(message_of(table({0.0, 0.1}, {0.0})).find("as many forces as velocities"), std::string::npos);
  EXPECT_NE(message_of(table({-0.1, 0.0}, {-3e3, 0.0})).find("rebound covered"), std::string::npos);
}

TEST(MaxwellDamper, RejectsNonPhysicalParametersNamingThem) {
  auto p = bilinear();
  p.series_stiffness = -1e6;
  EXPECT_EQ(message_of(p), "Maxwell damper parameter series_stiffness: expected > 0 N/m, got -1e+06 N/m");
  p = bilinear();
  p.parallel_stiffness = -1.0;
  EXPECT_EQ(message_of(p), "Maxwell damper parameter parallel_stiffness: expected >= 0 N/m, got -1 N/m");
  p = bilinear();
  p.bilinear.blow_off_force = 0.0;
  EXPECT_EQ(message_of(p), "Maxwell damper parameter bilinear.blow_off_force: expected > 0 N, got 0 N");
  p = bilinear(0.02);  // 2 v_b = 0.02 m/s: the blend would reach v = 0
  EXPECT_NE(message_of(p).find("bilinear.knee_width"), std::string::npos);
  p.law = DashpotLawKind::linear;
  p.damping = 0.0;
  EXPECT_EQ(message_of(p), "Maxwell damper parameter damping: expected > 0 N*s/m, got 0 N*s/m");
}

TEST(MaxwellDamper, StateEquationIsTheSeriesSpringDrivenByTheStrokeRate) {
  auto p = bilinear();
  p.parallel_stiffness = 0.2e6;
  const MaxwellDamper element(p);
  ASSERT_EQ(element.num_states(), 1u);
  std::vector<double> z(1), z_dot(1), signals(element.signal_info().size());
  element.initial_state(z);
  EXPECT_EQ(z[0], 0.0);
  z[0] = 4.8e3;  // on the high branch: u̇ = v_b + (4.8 − 3) kN / 20 kN·s/m = 0.1 m/s
  const auto out = element.evaluate({0.0, 2e-3, 0.15}, z, z_dot, signals);
  EXPECT_TRUE(out.valid);
  EXPECT_NEAR(out.force, 4.8e3 + 0.2e6 * 2e-3, 1e-9);    // F = F_s + k_p x
  EXPECT_NEAR(z_dot[0], 10e6 * (0.15 - 0.1), 1e-6);      // Ḟ_s = k_s (ẋ − u̇)
  EXPECT_NEAR(signals[2], 0.1, 1e-15);                   // dashpot_velocity
  EXPECT_NEAR(signals[4], 4.8e3 * 0.1, 1e-9);            // dissipation_power = F_s u̇
  EXPECT_TRUE(element.domain_error({0.0, 0.0, 0.0}, z).empty());
  z[0] = std::nan("");
  EXPECT_FALSE(element.evaluate({0.0, 0.0, 0.0}, z, z_dot).valid);
  EXPECT_FALSE(element.domain_error({0.0, 0.0, 0.0}, z).empty());
}

// Through the ForceElement interface (what the static equilibrium and the linearization
// use): no conserved quantity, and the rest state F_s = 0 has ż = 0 at zero stroke rate.
TEST(MaxwellDamper, ConservesNothingAndRestsAtZeroSpringForce) {
  MaxwellDamperParams p;
  p.parallel_stiffness = 1e5;
  const MaxwellDamper d(p);
  const ForceElement& element = d;
  std::vector<double> z{123.0}, z_dot(1);
  EXPECT_FALSE(element.conserved_fluid_mass(z, 0.01).has_value());
  element.rest_state(0.01, 0.0, z);
  EXPECT_EQ(z[0], 0.0);
  ASSERT_TRUE(element.evaluate({0.0, 0.01, 0.0}, z, z_dot).valid);
  EXPECT_EQ(z_dot[0], 0.0);
}

TEST(MaxwellDamper, CheckListsEveryBrokenRuleByItsField) {
  MaxwellDamperParams p;
  p.series_stiffness = -1.0;
  p.bilinear.knee_width = 1.0;  // >= 2 v_b = 0.02 m/s
  const ParameterErrors errors = MaxwellDamper::check(p);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].field(), "series_stiffness");
  EXPECT_EQ(errors[0].message(), "expected > 0 N/m, got -1 N/m");
  EXPECT_EQ(errors[1].field(), "bilinear.knee_width");
  EXPECT_TRUE(MaxwellDamper::check(MaxwellDamperParams{}).empty());
}

}  // namespace
}  // namespace raildyn::damper

// The `stability` kind's ramp method and bifurcation runs (docs/theory/vehicle.md#nonlinear-critical-speed)
// on the small linear bogie of stability_test_vehicle.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenarios/kinds/eigen/critical_speed.hpp"
#include "scenarios/kinds/stability/stability_runner.hpp"
#include "tests/scenarios/stability_test_vehicle.hpp"
#include "wheelrail/contact_table_store.hpp"

namespace raildyn {
namespace {

// The contact tables of every model in this file: one build per wheel/rail pairing,
// as one scenario run shares them (wheelrail/contact_table_store.hpp).
vehicle::ContactTableStore test_tables;
eigen::DescribingFunctionStore test_dampers;

/// The eigen kind's linear critical speed of the linear bogie [m/s] and its hunting frequency [Hz].
std::pair<double, double> eigen_critical_speed(const vehicle::VehicleParams& p) {
  eigen::CriticalSpeedSettings s;
  s.speed_min = 10.0;
  s.speed_max = 200.0;
  s.scan_step = 10.0;
  s.tolerance = 1e-3;
  const eigen::CriticalSpeedResult r = eigen::critical_speed(p, {}, s, eigen::LinearStores{test_tables, test_dampers});
  if (!r.speed || !r.at_unstable) throw std::runtime_error("the linear bogie has no linear critical speed below 200 m/s");
  return {*r.speed, r.at_unstable->modal.modes.at(r.at_unstable->modal.least_stable).frequency};
}

stability::RunSettings run_settings() {
  stability::RunSettings r;
  r.sample_rate = 100.0;  // 10 samples or more per period of the ~5 Hz hunting
  r.solver.relative_tolerance = 1e-6;
  return r;
}

}  // namespace

// docs/theory/vehicle.md#nonlinear-critical-speed (a): for a linear model the ramp method's speed, where the envelope's
// growth rate crosses zero, is the eigenvalue critical speed (eigen kind,
// bisection to 1e-3 m/s) within 1 % at a deceleration <= 0.1 m/s².
TEST(Stability, RampOnALinearModelGivesTheEigenvalueCriticalSpeed) {
  const vehicle::VehicleParams p = test::linear_bogie();
  const auto [vc, f_hunting] = eigen_critical_speed(p);
  stability::StudySettings s;
  stability::RampSettings& ramp = s.ramp.emplace();
  ramp.initial_speed = 1.03 * vc;
  ramp.final_speed = 0.97 * vc;
  ramp.deceleration = 0.1;
  ramp.lateral_disturbance = 0.5e-3;
  ramp.criterion = stability::RampCriterion::growth_rate;
  s.run = run_settings();
  const stability::StudyResult r = stability::run_study(p, s, test_tables);
  ASSERT_FALSE(r.failure) << r.failure->reason;
  ASSERT_TRUE(r.ramp);
  const stability::RampDetection& d = r.ramp->detection;
  ASSERT_TRUE(d.speed) << d.note;
  std::printf("linear bogie: ramp %.4f m/s (%.2f Hz), eigen %.4f m/s (%.2f Hz), %.1f s wall\n", *d.speed,
              d.hunting_frequency, vc, f_hunting, r.ramp->wall_time);
  EXPECT_NEAR(*d.speed, vc, 0.01 * vc);
  EXPECT_NEAR(d.hunting_frequency, f_hunting, 0.02 * f_hunting);  // 10 periods: a line spacing of f/10, refined
}

// docs/theory/vehicle.md#nonlinear-critical-speed (b) on the linear bogie: both branches are run at every speed, and
// the model being linear, each amplitude is proportional to its disturbance
// (large/small = 4 within 0.5 %, the integrator's rtol 1e-6 and the 100 Hz
// sampling of the peaks); below the critical speed the motion has decayed below
// its start, above it has grown.
TEST(Stability, BifurcationBranchesOfALinearModelScaleWithTheDisturbance) {
  const vehicle::VehicleParams p = test::linear_bogie();
  const double vc = eigen_critical_speed(p).first;
  stability::StudySettings s;
  stability::BifurcationSettings& b = s.bifurcation.emplace();
  b.speeds = {0.9 * vc, 1.05 * vc};
  b.large_disturbance = 0.4e-3;
  b.small_disturbance = 0.1e-3;
  b.settling_time = 3.0;
  b.measure_time = 1.0;  // > 1.5 periods of the 1.6 Hz hunting
  s.run = run_settings();
  const stability::StudyResult r = stability::run_study(p, s, test_tables);
  ASSERT_FALSE(r.failure) << r.failure->reason;
  ASSERT_TRUE(r.bifurcation);
  ASSERT_EQ(r.bifurcation->large.size(), 2u);
  ASSERT_EQ(r.bifurcation->small.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const stability::BifurcationPoint &l = r.bifurcation->large[i], &sm = r.bifurcation->small[i];
    std::printf("V %.2f m/s: large %.4g mm, small %.4g mm, ratio %.5f\n", l.speed, l.max_amplitude * 1e3,
                sm.max_amplitude * 1e3, l.max_amplitude / sm.max_amplitude);
    EXPECT_EQ(l.amplitude.size(), 2u);
    EXPECT_NEAR(l.max_amplitude / sm.max_amplitude, 4.0, 0.02);
  }
  EXPECT_LT(r.bifurcation->large[0].max_amplitude, b.large_disturbance);  // 0.9 Vc: decayed
  EXPECT_GT(r.bifurcation->large[1].max_amplitude, b.large_disturbance);  // 1.05 Vc: grown
}

}  // namespace raildyn

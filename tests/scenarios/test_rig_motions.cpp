// The rig's prescribed motions (sine, constant-velocity triangle, measured
// displacement file) and their agreement on the same damper.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "damper/hydraulic_damper.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"
#include "scenarios/kinds/damper_rig/rig_simulation.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace raildyn::rig {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TriangleMotion, RisesFallsAndKinksAtTheReversals) {
  const TriangleMotion m(5e-3, 0.01, 2);  // ±5 mm at 10 mm/s: period 4A/v = 2 s
  EXPECT_DOUBLE_EQ(m.period(), 2.0);
  EXPECT_DOUBLE_EQ(m.duration(), 4.0);
  EXPECT_NEAR(m.displacement(0.25), 2.5e-3, 1e-15);
  EXPECT_NEAR(m.displacement(0.5), 5e-3, 1e-15);
  EXPECT_NEAR(m.displacement(1.0), 0.0, 1e-15);
  EXPECT_NEAR(m.displacement(1.5), -5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(m.velocity(0.1), 0.01);
  EXPECT_DOUBLE_EQ(m.velocity(1.0), -0.01);
  EXPECT_DOUBLE_EQ(m.velocity(1.9), 0.01);
  const std::vector<double> expected{0.5, 1.5, 2.5, 3.5};  // quarter and three-quarter periods
  EXPECT_EQ(m.kinks(), expected);
}

// A natural cubic spline through a sampled sine reproduces it to O(h^4) in
// displacement and O(h^3) in velocity away from the ends.
TEST(TabulatedMotion, SplineReproducesASampledSine) {
  const double X = 5e-3, f = 0.5, w = 2 * kPi * f;
  std::vector<double> t, x;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(0.01 * k);
    x.push_back(X * std::sin(w * t.back()));
  }
  const TabulatedMotion m(t, x);
  for (double s = 0.5; s < 3.5; s += 0.0137) {
    // h = 10 ms: displacement error ~ (5/384) h^4 max|x''''| = 5/384 * 1e-8 * X w^4, far below 1e-9 m
    EXPECT_NEAR(m.displacement(s), X * std::sin(w * s), 1e-9);
    EXPECT_NEAR(m.velocity(s), X * w * std::cos(w * s), 1e-6 * X * w * 10);
  }
}

damper::HydraulicDamperParams paper_d04() { return {}; }  // the defaults are the paper set, 0.4 mm

// A constant-velocity stroke reaches steady flow. A sine with the same peak
// velocity but a ten times larger amplitude (±50 mm at 0.0318 Hz) is slow enough
// to be quasi-steady at its peak velocity, so the forces agree (measured 0.04 %;
// 0.5 % asserted). The ±5 mm sine at the same peak velocity (0.318 Hz) is 2.2 %
// lower there: the chambers' compressibility delays the force (the F-v
// hysteresis of docs/theory/damper.md#what-the-model-reproduces), which the test also checks.
TEST(RigMotions, TriangleAgreesWithASlowSineAtItsPeakVelocity) {
  const damper::HydraulicDamper d(paper_d04());
  const double v = 0.01;
  RigSolverSettings tight;
  tight.relative_tolerance = 1e-8;
  const TriangleMotion tri(5e-3, v, 3);
  std::vector<double> times;
  for (int k = 0; k <= 3 * 400; ++k) times.push_back(tri.duration() * k / (3 * 400));
  const auto rt = simulate_rig_case(d, tri, times, tight);
  ASSERT_FALSE(rt.failure) << rt.failure->reason;
  const double f_tri = rt.force.back();  // t = 3 T: x = 0, rising at v after a quarter period of it

  auto sine_force_at_peak_velocity = [&](double X) {
    const SineMotion sine(X, v / (2 * kPi * X), 3);
    std::vector<double> st;
    for (int k = 0; k <= 3 * 400; ++k) st.push_back(sine.duration() * k / (3 * 400));
    const auto rs = simulate_rig_case(d, sine, st, tight);
    EXPECT_FALSE(rs.failure);
    return rs.force.back();  // t = 3 periods: x = 0, ẋ = v̂
  };
  const double slow = sine_force_at_peak_velocity(50e-3);
  const double fast = sine_force_at_peak_velocity(5e-3);
  EXPECT_GT(f_tri, 1e3);
  EXPECT_NEAR(slow, f_tri, 5e-3 * f_tri) << "triangle " << f_tri << " N, slow sine " << slow << " N";
  EXPECT_LT(fast, slow - 0.01 * slow) << "±5 mm sine " << fast << " N";
}

// The same sine given as a displacement file (1 kHz samples) runs like the sine.
TEST(RigMotions, DisplacementFileRunsLikeTheSine) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "raildyn_rig_motion_file";
  fs::create_directories(dir);
  const double X = 5e-3, f = 0.5, w = 2 * kPi * f;
  {
    std::ofstream csv(dir / "sine.csv");
    csv << "# +-5 mm, 0.5 Hz, 4 cycles\ntime [s], displacement [mm]\n";
    csv.precision(17);
    for (int k = 0; k <= 8000; ++k) csv << 0.001 * k << ", " << 1e3 * X * std::sin(w * 0.001 * k) << "\n";
  }
  std::ofstream(dir / "scenario.yaml") << "kind: damper_rig\n"
                                       << "dampers: {d: " << RAILDYN_SOURCE_DIR << "/scenarios/data/dampers/paper_d04.yaml}\n"
                                       << "motion: {type: file, file: sine.csv, sample_rate: 400 Hz}\n"
                                       << "solver: {rtol: 1e-7}\n";
  const auto loaded = load_scenario(dir / "scenario.yaml", {});
  const auto run = run_rig(std::get<RigScenario>(loaded.scenario));
  ASSERT_FALSE(run.failure);
  ASSERT_EQ(run.dampers[0].cases.size(), 1u);
  const auto& file_case = run.dampers[0].cases[0];
  // the whole record is evaluated; its last 2 s are the 4th cycle of the sine
  const damper::HydraulicDamper d(paper_d04());
  const SineMotion sine(X, f, 4);
  std::vector<double> st;
  for (int k = 0; k <= 1600; ++k) st.push_back(0.005 * k);
  RigSolverSettings tight;
  tight.relative_tolerance = 1e-7;
  const auto rs = simulate_rig_case(d, sine, st, tight);
  double worst = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < rs.force.size(); ++i) {  // both sampled every 2.5 ms / 5 ms: compare at common times
    const std::size_t j = 2 * i;
    ASSERT_LT(j, file_case.result.force.size());
    worst = std::max(worst, std::abs(file_case.result.force[j] - rs.force[i]));
    peak = std::max(peak, std::abs(rs.force[i]));
  }
  // spline interpolation error of the stroke rate ~1e-8 relative at 1 kHz: forces agree to 0.1 % of the peak
  EXPECT_LT(worst, 1e-3 * peak) << "worst " << worst << " N of " << peak << " N";
  fs::remove_all(dir);
}

// docs/theory/damper.md#short-orifices: the two laminar laws "give the same rig forces to ~4 digits".
TEST(RigMotions, BothLaminarLawsGiveTheSameRigForces) {
  auto linear = paper_d04();
  auto paper = paper_d04();
  paper.flow_law.laminar_law = damper::LaminarLaw::paper_sqrt;
  const SineMotion sine(5e-3, 0.5, 4);
  std::vector<double> st;
  for (int k = 0; k <= 1600; ++k) st.push_back(0.005 * k);
  RigSolverSettings tight;
  tight.relative_tolerance = 1e-8;
  const auto a = simulate_rig_case(damper::HydraulicDamper(linear), sine, st, tight);
  const auto b = simulate_rig_case(damper::HydraulicDamper(paper), sine, st, tight);
  ASSERT_FALSE(a.failure);
  ASSERT_FALSE(b.failure) << b.failure->reason;
  const double peak_a = *std::max_element(a.force.begin(), a.force.end());
  const double peak_b = *std::max_element(b.force.begin(), b.force.end());
  EXPECT_NEAR(peak_b, peak_a, 5e-4 * peak_a);
}

}  // namespace
}  // namespace raildyn::rig

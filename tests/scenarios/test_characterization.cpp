// The damper_characterization kind and the Maxwell fit (docs/theory/damper.md#maxwell-fit):
// a Maxwell element's own characterization must give its parameters back.

#include "scenarios/kinds/damper_characterization/characterization_loader.hpp"
#include "scenarios/kinds/damper_characterization/characterization_report.hpp"
#include "scenarios/kinds/damper_characterization/characterization_runner.hpp"
#include "scenarios/kinds/damper_characterization/maxwell_fit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>
#include <filesystem>
#include <string>

#include "damper/maxwell_damper.hpp"
#include "scenarios/input/maxwell_loader.hpp"

namespace raildyn::characterization {
namespace {

namespace d = raildyn::damper;

d::MaxwellDamperParams load_text(input::Reader r) {
  std::string type;
  r.field("type", type);
  d::MaxwellDamperParams p;
  input::read_maxwell_damper(r, p);
  r.finish();
  return p;
}

d::MaxwellDamperParams shipped(const std::string& name) {
  return load_text(input::Reader::open(std::filesystem::path(RAILDYN_SOURCE_DIR) / "scenarios" / "data" / "dampers" / name));
}

rig::RigSolverSettings tight() {
  rig::RigSolverSettings s;
  s.relative_tolerance = 1e-8;
  return s;
}

void expect_recovered(const d::MaxwellDamperParams& truth, const MaxwellFit& fit) {
  // Identifiability (the issue): within 0.5 % of every parameter.
  const auto& t = truth.bilinear;
  const auto& f = fit.params.bilinear;
  EXPECT_NEAR(f.low_speed_damping, t.low_speed_damping, 5e-3 * t.low_speed_damping);
  EXPECT_NEAR(f.blow_off_force, t.blow_off_force, 5e-3 * t.blow_off_force);
  EXPECT_NEAR(f.high_speed_damping, t.high_speed_damping, 5e-3 * t.high_speed_damping);
  EXPECT_NEAR(fit.params.series_stiffness, truth.series_stiffness, 5e-3 * truth.series_stiffness);
}

TEST(Characterization, FitRecoversMaxwellEquivalent) {
  const auto truth = shipped("maxwell_equivalent.yaml");  // docs/theory/vehicle.md#yaw-damper-target
  TestPlan plan;  // defaults: ±5 mm at 2..100 mm/s; 0.5 and 1 mm at 2..15 Hz
  // The dynamic tests stay on the c1 branch (|F| <= k_s X = 10 kN < F_b = 12 kN), where the
  // element is linear and Re(1/K*) = 1/k_s exactly.
  const d::MaxwellDamper element(truth);
  const auto result = characterize(element, "maxwell_equivalent", plan, tight());
  ASSERT_FALSE(result.failure);
  ASSERT_EQ(result.characteristic.size(), plan.peak_velocities.size());
  ASSERT_EQ(result.dynamic.size(), plan.frequencies.size() * plan.dynamic_amplitudes.size());
  const MaxwellFit fit = fit_maxwell(result);
  expect_recovered(truth, fit);
  // Each characteristic point lies on the dashpot law: the peak force is f(ẋ) at its instant.
  // 1e-6: the parabolic vertex locates the peak to O(h²) and CVODE runs at rtol 1e-8
  // (the force residual RMS of the fit is measured 3e-4 N, 3e-8 of the forces).
  for (const auto& p : result.characteristic) {
    EXPECT_LT(p.rebound_velocity, p.peak_velocity);  // the spring delays the peak past the velocity peak
    EXPECT_NEAR(p.rebound_force, element.law().force(p.rebound_velocity), 1e-6 * p.rebound_force);
  }
  // The report carries the same fit.
  const auto json = characterization_json({result}, {fit});
  EXPECT_EQ(json["dampers"]["maxwell_equivalent"]["fit"]["series_stiffness"].get<double>(), fit.params.series_stiffness);
  EXPECT_EQ(json["dampers"]["maxwell_equivalent"]["characteristic"].size(), plan.peak_velocities.size());
  EXPECT_NE(format_characterization_table({result}, {fit}).find("fitted Maxwell"), std::string::npos);
  // The fitted file loads back to the fitted element.
  const std::string yaml = fitted_damper_yaml(fit, "maxwell_equivalent");
  const auto back = load_text(input::Reader::parse(yaml, "fitted.yaml"));
  EXPECT_EQ(back.bilinear.low_speed_damping, fit.params.bilinear.low_speed_damping);
  EXPECT_EQ(back.bilinear.blow_off_force, fit.params.bilinear.blow_off_force);
  EXPECT_EQ(back.series_stiffness, fit.params.series_stiffness);
}

TEST(Characterization, FitRecoversMaxwellTypical) {
  const auto truth = shipped("maxwell_typical.yaml");  // docs/theory/damper.md#maxwell-baseline literature element
  TestPlan plan;
  // F_b = 3 kN: amplitudes of 0.1 and 0.2 mm keep |F| <= k_s X = 2 kN on the c1 branch.
  plan.dynamic_amplitudes = {0.1e-3, 0.2e-3};
  const d::MaxwellDamper element(truth);
  const auto result = characterize(element, "maxwell_typical", plan, tight());
  ASSERT_FALSE(result.failure);
  const MaxwellFit fit = fit_maxwell(result);
  expect_recovered(truth, fit);
  // The results write to HDF5 in the damper_rig layout plus the characterization tables.
  const auto file = std::filesystem::temp_directory_path() / "raildyn_test_characterization.h5";
  io::ResultFile out(file);
  write_characterization_results(out, {result});
  out.commit();
  EXPECT_TRUE(std::filesystem::exists(file));
  std::filesystem::remove(file);
}

TEST(CharacterizationLoader, ReadsThePlanAndRejectsBadValuesWithTheirLine) {
  const std::string damper = std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/dampers/paper_d04.yaml";
  auto root = input::Reader::parse("dampers: {d04: " + damper + "}\ncharacteristic:\n  amplitudes: [5 mm]\n"
                                   "  peak_velocities: [16 mm/s, 0.1 m/s]\ndynamic:\n  frequencies: [2 Hz]\n"
                                   "run: {settling_time: 2 s}\nfit: {enabled: false}\n",
                                   "char.yaml");
  const auto s = load_characterization_scenario(root);
  root.finish();
  ASSERT_EQ(s.dampers.size(), 1u);
  EXPECT_EQ(s.dampers[0].name, "d04");
  EXPECT_EQ(s.plan.peak_velocities, (std::vector<double>{0.016, 0.1}));
  EXPECT_EQ(s.plan.frequencies, std::vector<double>{2.0});
  EXPECT_EQ(s.plan.dynamic_amplitudes, (std::vector<double>{0.5e-3, 1e-3}));  // the TestPlan default
  EXPECT_EQ(s.plan.settling_time, 2.0);
  EXPECT_FALSE(s.fit);

  auto bad = input::Reader::parse("dampers: {d04: " + damper + "}\nrun:\n  cycles: 1\ndynamic:\n  frequencies: []\n",
                                  "char.yaml");
  load_characterization_scenario(bad);
  try {
    bad.finish();
    ADD_FAILURE() << "no error";
  } catch (const input::InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("char.yaml:3:11: run.cycles: "), std::string::npos) << text;
    EXPECT_NE(text.find("dynamic.frequencies: expected a non-empty list"), std::string::npos) << text;
  }
}

TEST(MaxwellFit, BilinearLeastSquaresIsExactOnBilinearData) {
  // Points of F = 300 kN·s/m · min(v, v_b) + 20 kN·s/m · max(v − v_b, 0), v_b = 0.01 m/s: the knee
  // inside an interval (between 8 and 12 mm/s) and at a data velocity (10 mm/s listed).
  for (const std::vector<double>& v : {std::vector<double>{0.002, 0.005, 0.008, 0.012, 0.05, 0.1},
                                       std::vector<double>{0.002, 0.005, 0.01, 0.05, 0.1}}) {
    std::vector<double> f;
    for (double x : v) f.push_back(300e3 * std::min(x, 0.01) + 20e3 * std::max(x - 0.01, 0.0));
    const auto b = fit_bilinear(v, f);
    EXPECT_NEAR(b.low_speed_damping, 300e3, 1e-6 * 300e3);
    EXPECT_NEAR(b.blow_off_force, 3e3, 1e-6 * 3e3);
    EXPECT_NEAR(b.high_speed_damping, 20e3, 1e-6 * 20e3);
  }
  EXPECT_THROW(fit_bilinear({0.01, 0.01, 0.1}, {3e3, 3e3, 4.8e3}), std::invalid_argument);  // 2 distinct velocities
}

}  // namespace
}  // namespace raildyn::characterization

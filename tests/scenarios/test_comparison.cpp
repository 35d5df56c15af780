// The damper_comparison kind: its metrics on cases with known answers, its
// loader's errors, and the headline findings of the shipped
// scenarios/data/rig/maxwell_vs_hydraulic.yaml on a regression subset of its cases.

#include "scenarios/kinds/damper_comparison/comparison_loader.hpp"
#include "scenarios/kinds/damper_comparison/comparison_metrics.hpp"
#include "scenarios/kinds/damper_comparison/comparison_report.hpp"
#include "scenarios/kinds/damper_comparison/comparison_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "scenarios/results/result_file.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace raildyn::damper_comparison {
namespace {

const std::string kDampers = std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/dampers/";

// A case sampled at 401 points over one period 1 s, F = amplitude sin(2πt), with the
// summary fields the metrics read filled in by hand.
rig::RigCaseOutcome synthetic(double amplitude, double delay) {
  rig::RigCaseOutcome c;
  c.spec.name = "sine_test";
  c.window = {0.0, 1.0, 1.0, 1e-3};
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 400.0;
    c.result.time.push_back(t);
    c.result.force.push_back(amplitude * std::sin(2.0 * std::numbers::pi * t));
  }
  rig::CaseSummary s{};
  s.peak_rebound_force = amplitude;
  s.peak_compression_force = amplitude;
  s.dissipated_energy_per_cycle = 2.0 * amplitude;
  s.fv_hysteresis_area = 3.0 * amplitude;
  s.fluid_shortage_delay = delay;
  c.summary = s;
  return c;
}

TEST(ComparisonMetrics, ScaledForceGivesTheScaleAsEveryError) {
  // Candidate = 1.1 × reference: every relative error is exactly +10 %, and the RMS of
  // the difference over the RMS of the reference is 0.1 (sampled sine, whole period).
  const auto m = compare_case(synthetic(1000.0, 1e-3), synthetic(1100.0, 3e-3));
  EXPECT_NEAR(m.peak_rebound_error, 0.1, 1e-12);
  EXPECT_NEAR(m.peak_compression_error, 0.1, 1e-12);
  EXPECT_NEAR(m.rms_force_error, 0.1, 1e-12);
  EXPECT_NEAR(m.energy_error, 0.1, 1e-12);
  EXPECT_NEAR(m.hysteresis_area_error, 0.1, 1e-12);
  EXPECT_EQ(m.hysteresis_area_reference, 3000.0);
  EXPECT_NEAR(m.shortage_delay_difference, 2e-3, 1e-15);
}

TEST(ComparisonMetrics, MissingDelayAndZeroReferenceGiveNaN) {
  auto reference = synthetic(1000.0, NAN);  // the force never passes the threshold
  const auto m = compare_case(reference, synthetic(1000.0, 1e-3));
  EXPECT_TRUE(std::isnan(m.shortage_delay_difference));
  EXPECT_TRUE(std::isnan(relative_error(1.0, 0.0)));
  auto shifted = synthetic(1000.0, 1e-3);
  shifted.result.time.back() = 2.0;
  EXPECT_THROW(compare_case(reference, shifted), std::invalid_argument);
}

ComparisonScenario parse(const std::string& yaml) {
  auto root = input::Reader::parse(yaml, "comparison.yaml");
  auto s = load_comparison_scenario(root);
  root.finish();
  return s;
}

TEST(ComparisonLoader, UnknownDamperAndSelfPairAreErrorsWithTheirLine) {
  const std::string head = "dampers: {a: " + kDampers + "maxwell_equivalent.yaml, b: " + kDampers +
                           "maxwell_typical.yaml}\nmotion: {cases: [{amplitudes: [1 mm], frequencies: [2 Hz]}]}\n";
  EXPECT_EQ(parse(head + "comparisons: [{reference: a, candidate: b}]\n").pairs.size(), 1u);
  try {
    parse(head + "comparisons:\n  - {reference: a, candidate: c}\n  - {reference: b, candidate: b}\n");
    FAIL() << "expected an InputError";
  } catch (const input::InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("comparison.yaml:4:"), std::string::npos) << text;
    EXPECT_NE(text.find("'c' is not a damper of this scenario"), std::string::npos) << text;
    EXPECT_NE(text.find("comparison.yaml:5:"), std::string::npos) << text;
    EXPECT_NE(text.find("also the reference"), std::string::npos) << text;
  }
  EXPECT_THROW(parse(head), input::InputError);  // no comparisons
}

TEST(Comparison, DamperAgainstItselfGivesZeroErrorsAndWritesItsTables) {
  // The same hydraulic damper under two names: the runs are deterministic, so every
  // error is exactly zero (the delays too: both are the same number).
  const auto s = parse("dampers: {a: " + kDampers + "paper_d06.yaml, b: " + kDampers +
                       "paper_d06.yaml}\nmotion: {cases: [{amplitudes: [1 mm], frequencies: [4 Hz]}]}\n"
                       "comparisons: [{reference: a, candidate: b}]\n");
  const auto result = run_comparison(s);
  ASSERT_FALSE(result.run.failure);
  ASSERT_EQ(result.pairs.size(), 1u);
  ASSERT_EQ(result.pairs[0].cases.size(), 1u);
  const auto& m = result.pairs[0].cases[0].metrics;
  for (const auto& f : comparison_fields()) {
    if (std::string_view(f.unit) == "1") {
      EXPECT_EQ(m.*(f.member), 0.0) << f.name;
    }
  }
  EXPECT_EQ(m.shortage_delay_difference, 0.0);
  EXPECT_GT(m.hysteresis_area_reference, 0.0);
  const auto json = comparison_json(result);
  EXPECT_EQ(json["comparisons"][0]["candidate"], "b");
  EXPECT_EQ(json["comparisons"][0]["cases"][0]["rms_force_error"].get<double>(), 0.0);
  EXPECT_NE(format_comparison_table(result).find("b (candidate) against a (reference)"), std::string::npos);
  const auto file = std::filesystem::temp_directory_path() / "raildyn_test_comparison.h5";
  io::ResultFile out(file);
  write_comparison_results(out, result);
  out.commit();
  EXPECT_TRUE(std::filesystem::exists(file));
  std::filesystem::remove(file);
}

TEST(Comparison, MaxwellAgainstAStifferCopyHasSmallErrorsOfTheRightSign) {
  // maxwell_equivalent against the same dashpot with k_s = 10.5 MN/m (+5 %): at ±5 mm and
  // 0.4 Hz (v̂ = 12.6 mm/s, ωc1/k_s = 0.19) the stiffer spring follows the stroke better, so
  // the peak force rises, but by much less than the 5 % stiffness change.
  const auto s = parse("dampers: {a: " + kDampers + "maxwell_equivalent.yaml, b: {type: maxwell, series_stiffness: "
                       "10.5 MN/m, dashpot: {law: bilinear, low_speed_damping: 750 kN*s/m, blow_off_force: 12 kN, "
                       "high_speed_damping: 40 kN*s/m}}}\nmotion: {cases: [{amplitudes: [5 mm], frequencies: [0.4 Hz]}]}\n"
                       "solver: {rtol: 1e-8}\ncomparisons: [{reference: a, candidate: b}]\n");
  const auto result = run_comparison(s);
  ASSERT_EQ(result.pairs.at(0).cases.size(), 1u);
  const auto& m = result.pairs[0].cases[0].metrics;
  EXPECT_GT(m.peak_rebound_error, 0.0);
  EXPECT_LT(m.peak_rebound_error, 0.01);
  EXPECT_GT(m.rms_force_error, 0.0);
  EXPECT_LT(m.rms_force_error, 0.02);
}

const CaseComparison& row(const ComparisonResult& r, const std::string& candidate, const std::string& name) {
  for (const auto& p : r.pairs)
    if (p.pair.candidate == candidate)
      for (const auto& c : p.cases)
        if (c.spec.name == name) return c.metrics;
  throw std::out_of_range(candidate + "/" + name);
}

TEST(Comparison, ShippedMaxwellVsHydraulicFindings) {
  // The whole shipped scenario (about 3 s): the measured values quoted in the comments
  // are this run's (rtol 1e-6); each bound is a finding of the comparison.
  const auto loaded = load_scenario(std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/rig/maxwell_vs_hydraulic.yaml", {});
  const auto result = run_comparison(std::get<ComparisonScenario>(loaded.scenario));
  ASSERT_FALSE(result.run.failure);
  ASSERT_EQ(result.pairs.size(), 5u);
  // Fluid shortage with 0.6 mm (docs/theory/damper.md#what-the-model-reproduces): after the rebound reversal at ±10 mm,
  // 0.4 Hz the force of d06 needs 3.1 mm of stroke to pass 1 kN, its Maxwell 0.07 mm.
  EXPECT_LT(row(result, "d06_maxwell", "sine_10mm_0.4Hz").shortage_delay_difference, -2.5e-3);
  // With 0.4 mm there is no shortage to miss: 0.29 mm against 0.05 mm.
  EXPECT_GT(row(result, "d04_maxwell", "sine_10mm_0.4Hz").shortage_delay_difference, -0.5e-3);
  // Small amplitude, high frequency: at 0.5 mm the fitted Maxwell elements of the paper
  // dampers miss the force history by more than 20 % RMS at every frequency (measured
  // 22-53 %), and d06's dissipated energy by -27 % at 15 Hz.
  for (const char* candidate : {"d04_maxwell", "d05_maxwell", "d06_maxwell"})
    for (const char* name : {"sine_0.5mm_2Hz", "sine_0.5mm_8Hz", "sine_0.5mm_15Hz"})
      EXPECT_GT(row(result, candidate, name).rms_force_error, 0.2) << candidate << " " << name;
  EXPECT_LT(row(result, "d06_maxwell", "sine_0.5mm_15Hz").energy_error, -0.2);
  // Production (calibrated with laminar bleeds to the bilinear target):
  // maxwell_equivalent, the target law with the target's k_s = 10 MN/m, is too stiff at
  // small amplitude: the oil column adds compliance (the fitted k_s is 8.1 MN/m), so
  // the equivalent overestimates the peak rebound force by more than 10 % at 0.5 and
  // 1 mm (measured +16..30 %) and the dissipated energy by more than 25 % at 2 Hz and at
  // 1 mm, 6 Hz (measured +28..38 %).
  for (const char* name : {"sine_0.5mm_2Hz", "sine_0.5mm_8Hz", "sine_0.5mm_15Hz", "sine_1mm_2Hz", "sine_1mm_6Hz"})
    EXPECT_GT(row(result, "maxwell_equivalent", name).peak_rebound_error, 0.10) << name;
  for (const char* name : {"sine_0.5mm_2Hz", "sine_1mm_2Hz", "sine_1mm_6Hz"})
    EXPECT_GT(row(result, "maxwell_equivalent", name).energy_error, 0.25) << name;
  // At 0.5 mm the end joints' damping c_s (production.yaml), which neither Maxwell element
  // has, dissipates more as the frequency rises: at 15 Hz production dissipates more than
  // the equivalent (measured −16 %; +20 % at 8 Hz).
  EXPECT_LT(row(result, "maxwell_equivalent", "sine_0.5mm_15Hz").energy_error, 0.0);
  // Where the fitted Maxwell is adequate: production's peak forces within 7.5 % in every
  // case of the matrix (measured at most 7.2 % rebound at 0.5 mm, 2 Hz, 6.7 % compression),
  // the force history within 7 % RMS up to 6 Hz (measured at most 6.8 %); above, at 0.5 mm,
  // the joints' damping again: 7.2 % at 8 Hz rising to 11.4 % at 15 Hz.
  for (const auto& p : result.pairs)
    if (p.pair.candidate == "maxwell_fitted")
      for (const auto& c : p.cases) {
        EXPECT_LT(std::abs(c.metrics.peak_rebound_error), 0.075) << c.spec.name;
        EXPECT_LT(std::abs(c.metrics.peak_compression_error), 0.075) << c.spec.name;
        if (c.spec.frequency <= 6.0) {
          EXPECT_LT(c.metrics.rms_force_error, 0.07) << c.spec.name;
        }
      }
  EXPECT_GT(row(result, "maxwell_fitted", "sine_0.5mm_15Hz").rms_force_error, 0.10);
  // ... and where even the fitted one cannot follow: the F-v hysteresis at large stroke
  // (area low by more than 10 %, measured -12.9..-24.5 %) and the energy at 0.5 mm,
  // 15 Hz (low by more than 15 %, measured -47.3 %; -16.7 % with c_s = 0).
  for (const char* name : {"sine_5mm_0.2Hz", "sine_5mm_0.5Hz", "sine_10mm_0.2Hz", "sine_10mm_0.4Hz"})
    EXPECT_LT(row(result, "maxwell_fitted", name).hysteresis_area_error, -0.10) << name;
  EXPECT_LT(row(result, "maxwell_fitted", "sine_0.5mm_15Hz").energy_error, -0.15);
}

}  // namespace
}  // namespace raildyn::damper_comparison

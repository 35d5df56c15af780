// The paper's findings (docs/theory/damper.md#what-the-model-reproduces) as numeric assertions on the
// shipped matrix `scenarios/data/rig/paper_matrix.yaml` (the pinned section-4
// matrix on orifice3 = 0.4, 0.5 and 0.6 mm).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenarios/kinds/damper_rig/rig_runner.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace raildyn::rig {
namespace {

class PaperMatrix : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto loaded = load_scenario(RAILDYN_SOURCE_DIR "/scenarios/data/rig/paper_matrix.yaml", {});
    result_ = new RigRunResult(run_rig(std::get<RigScenario>(loaded.scenario)));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static const CaseSummary& summary(const std::string& damper, const std::string& case_name) {
    for (const auto& d : result_->dampers)
      if (d.name == damper)
        for (const auto& c : d.cases)
          if (c.spec.name == case_name) return *c.summary;
    throw std::out_of_range(damper + "/" + case_name);
  }
  static const std::vector<RigCaseOutcome>& cases(const std::string& damper) {
    for (const auto& d : result_->dampers)
      if (d.name == damper) return d.cases;
    throw std::out_of_range(damper);
  }
  static RigRunResult* result_;
};
RigRunResult* PaperMatrix::result_ = nullptr;

TEST_F(PaperMatrix, EveryCaseCompletes) {
  ASSERT_FALSE(result_->failure) << result_->failure->case_name << ": " << result_->failure->failure.reason;
  ASSERT_EQ(result_->dampers.size(), 3u);
  for (const auto& d : result_->dampers) EXPECT_EQ(d.cases.size(), 18u) << d.name;
}

// Section 7: "0.6 mm: obvious fluid shortage ... 0.4 mm: force rises at once";
// the issue pins it as: at ±5 mm, 0.5 Hz the 0.6 mm delay is at least 3× the 0.4 mm one.
TEST_F(PaperMatrix, FluidShortageGrowsWithTheBaseOrifice) {
  const double d04 = summary("d04", "sine_5mm_0.5Hz").fluid_shortage_delay;
  const double d06 = summary("d06", "sine_5mm_0.5Hz").fluid_shortage_delay;
  ASSERT_TRUE(std::isfinite(d04) && std::isfinite(d06));
  EXPECT_GT(d04, 0.0);  // compressibility: even 0.4 mm needs some stroke to reach 1 kN
  EXPECT_GE(d06, 3.0 * d04) << "0.4 mm: " << d04 * 1e3 << " mm, 0.6 mm: " << d06 * 1e3 << " mm";
}

// Section 7: "the rebound force depends on the piston orifices only (same for all
// d3)"; the issue pins the spread of the rebound peak over the three orifices at
// <= 5 %. The paper states it for the static characteristic (its figures 10-13:
// +-5 and +-10 mm at 0.2-0.5 Hz), so these are the cases checked. In the small-
// amplitude dynamic cases (0.5 and 1 mm at 2-15 Hz) the model gives up to ~17 %
// less rebound force with the larger base orifices: gas released in the rebound
// chamber during compression softens the next rebound stroke. That is reported,
// not asserted, since the paper makes no claim about it.
TEST_F(PaperMatrix, StaticReboundPeakIsTheSameForEveryBaseOrifice) {
  for (const char* name : {"sine_5mm_0.2Hz", "sine_5mm_0.3Hz", "sine_5mm_0.4Hz", "sine_5mm_0.5Hz",
                           "sine_10mm_0.2Hz", "sine_10mm_0.4Hz"}) {
    const double a = summary("d04", name).peak_rebound_force, b = summary("d05", name).peak_rebound_force,
                 d = summary("d06", name).peak_rebound_force;
    const double hi = std::max({a, b, d}), lo = std::min({a, b, d});
    EXPECT_LE(hi - lo, 0.05 * hi) << name << ": " << a << ", " << b << ", " << d << " N";
  }
}

// Section 7: "the compression force falls as d3 grows" — strictly, in every case.
TEST_F(PaperMatrix, CompressionPeakFallsAsTheBaseOrificeGrows) {
  for (const auto& c : cases("d04")) {
    const std::string& name = c.spec.name;
    const double a = summary("d04", name).peak_compression_force, b = summary("d05", name).peak_compression_force,
                 d = summary("d06", name).peak_compression_force;
    EXPECT_GT(a, b) << name;
    EXPECT_GT(b, d) << name;
  }
}

// Section 7: "the F–v loop shows hysteresis that grows with frequency" (at ±5 mm).
TEST_F(PaperMatrix, ForceVelocityHysteresisGrowsWithFrequency) {
  for (const char* damper : {"d04", "d05", "d06"}) {
    double previous = 0.0;
    for (const char* name : {"sine_5mm_0.2Hz", "sine_5mm_0.3Hz", "sine_5mm_0.4Hz", "sine_5mm_0.5Hz"}) {
      const double area = summary(damper, name).fv_hysteresis_area;
      EXPECT_GT(area, previous) << damper << " " << name;
      previous = area;
    }
  }
}

// Section 7: "0.4 mm: no air release ... 0.5 mm: air release in the rebound chamber
// ... 0.6 mm: obvious fluid shortage". At +-5 mm the free gas grows with the base
// orifice at every frequency, and at 0.2 Hz the 0.4 mm damper releases none (its
// lowest chamber pressure stays above P_sat). At 0.5 Hz the reconstructed paper set
// gives the 0.4 mm damper a small release (~0.2 %) near peak compression velocity;
// see the issue note.
TEST_F(PaperMatrix, FreeGasGrowsWithTheBaseOrifice) {
  EXPECT_LT(summary("d04", "sine_5mm_0.2Hz").peak_gas_fraction, 1e-5);
  EXPECT_GT(summary("d04", "sine_5mm_0.2Hz").min_pressure_rebound, 101325.0);
  for (const char* name : {"sine_5mm_0.2Hz", "sine_5mm_0.3Hz", "sine_5mm_0.4Hz", "sine_5mm_0.5Hz"}) {
    EXPECT_LT(summary("d04", name).peak_gas_fraction, summary("d05", name).peak_gas_fraction) << name;
    EXPECT_LT(summary("d05", name).peak_gas_fraction, summary("d06", name).peak_gas_fraction) << name;
  }
}

}  // namespace
}  // namespace raildyn::rig

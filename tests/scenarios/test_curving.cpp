// The curving kind: its criteria against hand values, and shortened runs of the
// shipped R 7000 m / 170 mm curve through `raildyn run` (maxwell_equivalent yaw
// dampers, 100 m clothoids, 250 m arc, 100 Hz output) at the balance speed and
// at 100 mm cant deficiency.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/kinds/curving/curving_summary.hpp"
#include "scenarios/kinds/curving/safety_criteria.hpp"
#include "scenarios/registry/scenario_file.hpp"
#include "tests/scenarios/cli_harness.hpp"

namespace raildyn {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

const std::string kBalance = RAILDYN_SOURCE_DIR "/scenarios/data/curving/hs_emu_r7000_balance.yaml";
const std::string kDeficiency = RAILDYN_SOURCE_DIR "/scenarios/data/curving/hs_emu_r7000_deficiency_100mm.yaml";
const std::vector<std::string> kShort{"yaw_damper=maxwell_equivalent", "curve.transition_length=100 m",
                                      "curve.arc_length=250 m", "sample_rate=100 Hz"};

/// `raildyn run FILE --json` with the shortening overrides; the parsed report.
nlohmann::json run_json(const std::string& file, const fs::path& dir) {
  std::string args = "run " + file + " -o " + (dir / "r.h5").string() + " --json";
  for (const auto& s : kShort) args += " --set '" + s + "'";
  const test::CliOutcome o = test::run_cli(args, dir);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return nlohmann::json::parse(o.out);
}

class Curving : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("raildyn_curving_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

// Nadal (Y/Q)lim = (tan γ − μ)/(1 + μ tan γ): by hand, γ = 70°, μ = 0.36 gives
// (2.747477 − 0.36)/(1 + 0.989092) = 1.200285 (EN 14363's 0.8 is this over 1.5);
// γ = 60°, μ = 0.3 gives 1.432051/1.519615 = 0.942377.
TEST(CurvingCriteria, NadalLimitAgainstHandValues) {
  EXPECT_NEAR(curving::nadal_limit(70 * kDeg, 0.36), 1.200285, 1e-6);
  EXPECT_NEAR(curving::nadal_limit(60 * kDeg, 0.3), 0.942377, 1e-6);
}

// Prud'homme α(10 + P0/3) kN: hs_emu's P0 = 137.5 kN gives 55.833 kN at α = 1 and
// 47.458 kN at α = 0.85 (by hand).
TEST(CurvingCriteria, PrudhommeLimitAgainstHandValues) {
  EXPECT_NEAR(curving::prudhomme_limit(137.5e3, 1.0), 55833.33, 0.01);
  EXPECT_NEAR(curving::prudhomme_limit(137.5e3, 0.85), 47458.33, 0.01);
}

// R 7000 m, 170 mm over 1.5 m (φ = asin(0.1133) = 0.11358 rad): balance speed
// sqrt(g tan φ R) = 88.5046 m/s; at 100 mm deficiency V² = g (sin φ + 0.1/1.5) R / cos φ,
// V = 111.5381 m/s (401.54 km/h) with a_q = g h_d / s = 0.654 m/s² (by hand). The
// functions invert each other.
TEST(CurvingCriteria, SpeedFromCantDeficiency) {
  const double kappa = 1.0 / 7000.0, phi = -std::asin(0.17 / 1.5), g = 9.81;
  EXPECT_NEAR(curving::speed_for_cant_deficiency(0.0, kappa, phi, g, 1.5), 88.5046, 1e-4);
  const double v = curving::speed_for_cant_deficiency(0.1, kappa, phi, g, 1.5);
  EXPECT_NEAR(v, 111.5381, 1e-4);
  EXPECT_NEAR(curving::unbalanced_acceleration(v, kappa, phi, g), 0.654, 1e-9);
  EXPECT_NEAR(curving::cant_deficiency(v, kappa, phi, g, 1.5), 0.1, 1e-12);
  EXPECT_THROW(curving::speed_for_cant_deficiency(-0.2, kappa, phi, g, 1.5), std::invalid_argument);
}

// The centred sliding mean over ±window/2 and the 50 % value, by hand on five samples 1 m apart.
TEST(CurvingCriteria, SlidingMeanAndQuasiStaticValue) {
  const std::vector<double> x{1, 2, 6, 4, 5}, d{0, 1, 2, 3, 4};
  const std::vector<double> m = curving::sliding_mean(x, d, 2.0);
  const std::vector<double> expected{1.5, 3.0, 4.0, 5.0, 4.5};
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_NEAR(m[i], expected[i], 1e-12) << i;
  EXPECT_DOUBLE_EQ(curving::quasi_static_value(x, d, 1.0, 4.0), 4.5);  // median of {2, 6, 4, 5}
  EXPECT_THROW(curving::quasi_static_value(x, d, 10.0, 12.0), std::invalid_argument);
}

// At the balance speed the vehicle's lateral contact forces sum to zero. The steady-state
// solve meets it to 1 N (its Newton residual). The run's ΣY over all wheelsets (50 %
// values on the arc) within 0.05 % of the vehicle's weight (275 N): the shortened curve's
// 130 m section still holds the carbody's decaying motion from the 100 m transition
// (−71 N here; the shipped 300 m / 600 m curve gives under 1 N). Each wheelset's ΣY is
// the bogie's steering couple, ± 2 kN, below 3 kN: the lateral creep force 2 f22 a/R of a
// wheelset held parallel to its frame at the radial angle of attack a/R = 1.25/7000
// (f22 ≈ 8 MN for hs_emu's Hertz patches: 2.9 kN); the run's value is within 2 % of the
// steady state's (the same residual motion).
TEST_F(Curving, BalanceSpeedGivesZeroTotalLateralForce) {
  const nlohmann::json j = run_json(kBalance, dir_);
  const nlohmann::json& s = j.at("summary");
  EXPECT_NEAR(s.at("speed").get<double>(), 88.5046, 1e-4);
  EXPECT_NEAR(s.at("cant_deficiency").get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(s.at("sum_y_total.quasi_static").get<double>(), 0.0, 5e-4 * 56062.5 * 9.81);
  EXPECT_NEAR(s.at("sum_y_total.steady_state").get<double>(), 0.0, 1.0);
  for (const char* w : {"ws1", "ws2", "ws3", "ws4"}) {
    const double q = s.at(std::string(w) + ".sum_y.quasi_static").get<double>();
    EXPECT_LT(std::abs(q), 3e3) << w;
    const double ss = s.at(std::string(w) + ".sum_y.steady_state").get<double>();
    EXPECT_NEAR(q, ss, 0.02 * std::abs(ss)) << w;
  }
  // The flange angle of S1002 on 60E1 1:40 from the contact table: EN 13715's flank is 70°.
  EXPECT_NEAR(s.at("flange_angle").get<double>(), 70 * kDeg, 1 * kDeg);
  EXPECT_DOUBLE_EQ(s.at("nadal_margin").get<double>(),
                   s.at("nadal_limit").get<double>() - s.at("max_y_over_q").get<double>());
  EXPECT_DOUBLE_EQ(s.at("prudhomme_margin").get<double>(),
                   s.at("prudhomme_limit").get<double>() - s.at("max_sum_y_2m").get<double>());
  // summary_keys() before the run names exactly the report's keys, in order.
  std::vector<input::Override> overrides;
  for (const auto& o : kShort) overrides.push_back(input::parse_override(o));
  const LoadedScenario loaded = load_scenario(kBalance, overrides);
  std::vector<std::string> reported;
  for (const auto& [k, v] : s.items()) reported.push_back(k);
  std::vector<std::string> keys = curving::summary_keys(std::get<curving::CurvingScenario>(loaded.scenario));
  std::sort(keys.begin(), keys.end());  // nlohmann's object is ordered by key
  EXPECT_EQ(reported, keys);
}

// At 100 mm cant deficiency (401.5 km/h) the rails must push the vehicle toward the
// curve's centre with its mass times the unbalanced acceleration: ΣY over all
// wheelsets = M a_q = 56 062.5 kg × 0.654 m/s² = 36.665 kN (the lateral statics in the
// banked frame: Σ m (V²κ cos φ − g sin|φ|), i.e. m g h_d / s). The steady-state solve
// meets it to 1 N (its residual); the run's 50 % values within 1 % (the section still
// holds the carbody's lateral and roll motion from the transition).
TEST_F(Curving, CantDeficiencyLateralForceBalance) {
  const nlohmann::json j = run_json(kDeficiency, dir_);
  const nlohmann::json& s = j.at("summary");
  EXPECT_NEAR(s.at("speed").get<double>(), 111.5381, 1e-4);
  const double m_a = s.at("mass_times_unbalanced_acceleration").get<double>();
  EXPECT_NEAR(m_a, 56062.5 * 0.654, 0.01);
  EXPECT_NEAR(s.at("sum_y_total.steady_state").get<double>(), m_a, 1.0);
  EXPECT_NEAR(s.at("sum_y_total.quasi_static").get<double>(), m_a, 0.01 * m_a);
  EXPECT_GT(s.at("nadal_margin").get<double>(), 0.0);
  EXPECT_GT(s.at("prudhomme_margin").get<double>(), 0.0);
}

// Bad input is refused before anything runs (exit 2), naming the file, the key and what
// was expected: both a speed and a cant deficiency; an arc too short for a quasi-static section.
TEST_F(Curving, BadInputNamesTheKey) {
  test::CliOutcome o = test::run_cli("check " + kDeficiency + " --set 'speed=300 km/h'", dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("hs_emu_r7000_deficiency_100mm.yaml"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("expected exactly one of `speed:`"), std::string::npos) << o.err;
  o = test::run_cli("check " + kBalance + " --set 'curve.arc_length=100 m'", dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("curve.arc_length: expected more than the distance between the outer wheelsets (20.00 m) plus "
                       "evaluation.settling_distance (100 m), got 100 m"),
            std::string::npos)
      << o.err;
}

// The curve's radius bound is the track layout's (|κ| <= 0.1 1/m), reported at curve.radius:
// 10 m is accepted, just below it is not (before: a second copy, radius >= 10 m, in the loader).
TEST_F(Curving, RadiusBoundIsTheLayoutsAtTheCurvesKey) {
  test::CliOutcome o = test::run_cli("check " + kBalance + " --set 'curve.radius=9.99 m'", dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("curve.radius: expected |κ| <= 0.1 1/m, a radius >= 10 m (this one 9.99 m), got 0.1001"),
            std::string::npos)
      << o.err;
  o = test::run_cli("check " + kBalance + " --set 'curve.radius=10 m'", dir_);
  EXPECT_EQ(o.err.find("curve.radius"), std::string::npos) << o.err;
}

}  // namespace raildyn

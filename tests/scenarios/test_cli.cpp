// The `raildyn` command line end to end: exit codes, the JSON summary, the
// result file's status and attributes, and that bad input writes nothing.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/scenarios/cli_harness.hpp"

namespace raildyn {
namespace {

namespace fs = std::filesystem;

using test::run_cli;
using test::string_attribute;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("raildyn_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A small rig scenario on a shipped damper file.
  fs::path write_scenario(const std::string& damper_file, const std::string& extra = "") {
    const fs::path file = dir_ / "small.yaml";
    std::ofstream(file) << "kind: damper_rig\n"
                        << "dampers:\n  d: " << RAILDYN_SOURCE_DIR << "/scenarios/data/dampers/" << damper_file << "\n"
                        << "motion:\n  type: sine\n  cases:\n    - {amplitudes: [5 mm], frequencies: [0.5 Hz]}\n"
                        << "  cycles: 2\n  samples_per_cycle: 100\n"
                        << extra;
    return file;
  }
  fs::path dir_;
};

TEST_F(Cli, PrintsItsVersion) {
  const auto o = run_cli("--version", dir_);
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find(std::string("raildyn ") + RAILDYN_VERSION), std::string::npos) << o.out;
}

TEST_F(Cli, RunWritesACompleteFileAndJson) {
  const auto scenario = write_scenario("paper_d04.yaml");
  const fs::path out = dir_ / "out.h5";
  const auto o = run_cli("run " + scenario.string() + " -o " + out.string() + " --json", dir_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(o.out);  // stdout is one JSON object and nothing else
  EXPECT_EQ(json["status"], "complete");
  EXPECT_EQ(json["kind"], "damper_rig");
  EXPECT_GT(json["dampers"]["d"]["cases"][0]["peak_rebound_force"].get<double>(), 1e3);

  ASSERT_TRUE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "status"), "complete");
  EXPECT_EQ(string_attribute(file, "scenario_kind"), "damper_rig");
  EXPECT_EQ(string_attribute(file, "raildyn_version"), RAILDYN_VERSION);
  // The resolved input writes the defaults out, e.g. the base orifice and the solver tolerance.
  const std::string resolved = string_attribute(file, "resolved_input");
  EXPECT_NE(resolved.find("orifice3"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("rtol"), std::string::npos) << resolved;
  const hid_t force = H5Dopen2(file, "/cases/d/sine_5mm_0.5Hz/force", H5P_DEFAULT);
  ASSERT_GE(force, 0);
  EXPECT_EQ(string_attribute(force, "units"), "N");
  H5Dclose(force);
  H5Fclose(file);
}

TEST_F(Cli, SetOverridesTheFile) {
  const auto scenario = write_scenario("paper_d04.yaml");
  const auto base = run_cli("run " + scenario.string() + " -o " + (dir_ / "a.h5").string() + " --json", dir_);
  const auto wider = run_cli("run " + scenario.string() + " -o " + (dir_ / "b.h5").string() +
                                 " --json --set 'dampers.d.orifice3.diameter=0.6 mm'",
                             dir_);
  ASSERT_EQ(base.exit_code, 0) << base.err;
  ASSERT_EQ(wider.exit_code, 0) << wider.err;
  const double f04 = nlohmann::json::parse(base.out)["dampers"]["d"]["cases"][0]["peak_compression_force"];
  const double f06 = nlohmann::json::parse(wider.out)["dampers"]["d"]["cases"][0]["peak_compression_force"];
  EXPECT_GT(f04, 1.2 * f06);  // a wider base orifice lowers the compression force (docs/theory/damper.md#what-the-model-reproduces)
}

TEST_F(Cli, BadInputExitsWithTwoAndWritesNothing) {
  const auto scenario = write_scenario("paper_d04.yaml", "solver:\n  rtoll: 1e-6\n");
  const fs::path out = dir_ / "out.h5";
  const auto o = run_cli("run " + scenario.string() + " -o " + out.string(), dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("small.yaml:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("rtoll"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("rtol"), std::string::npos) << o.err;  // the suggestion
  EXPECT_FALSE(fs::exists(out));
}

// docs/theory/damper.md#what-the-model-reproduces: "ignoring air release gives negative absolute pressures (must be a
// clear diagnostic, not a crash)". The 0.6 mm damper without air release drives
// the rebound chamber below zero absolute: exit 3, the file is complete and says why.
TEST_F(Cli, SolverFailureExitsWithThreeAndKeepsTheData) {
  const auto scenario = write_scenario("paper_d06.yaml");
  const fs::path out = dir_ / "out.h5";
  const auto o = run_cli("run " + scenario.string() + " -o " + out.string() + " --set dampers.d.fluid.air_release=false", dir_);
  EXPECT_EQ(o.exit_code, 3) << o.out << o.err;
  EXPECT_NE(o.err.find("pressure"), std::string::npos) << o.err;
  ASSERT_TRUE(fs::exists(out));
  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "status"), "solver_failure");
  EXPECT_NE(string_attribute(file, "failure_state"), "<missing>");
  EXPECT_NE(string_attribute(file, "failure_reason").find("pressure"), std::string::npos);
  const hid_t time = H5Dopen2(file, "/cases/d/sine_5mm_0.5Hz/time", H5P_DEFAULT);
  ASSERT_GE(time, 0);  // the samples before the failure are kept
  const hid_t space = H5Dget_space(time);
  EXPECT_GT(H5Sget_simple_extent_npoints(space), 1);
  H5Sclose(space);
  H5Dclose(time);
  H5Fclose(file);
}

TEST_F(Cli, CheckPrintsWhatWouldRun) {
  const auto o = run_cli(std::string("check ") + RAILDYN_SOURCE_DIR + "/scenarios/data/rig/paper_matrix.yaml", dir_);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("valid damper_rig scenario"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("18 case(s)"), std::string::npos) << o.out;
}

// `raildyn fit` on the target Maxwell element gives it back (docs/theory/damper.md#maxwell-fit:
// fitting an element's own characterization is exact up to the solver tolerance) and
// writes it as a damper file that a rig scenario can use.
TEST_F(Cli, FitWritesAnElementThatLoadsBack) {
  const fs::path out = dir_ / "fit.h5";
  const fs::path fitted = dir_ / "fitted.yaml";
  const auto o = run_cli(std::string("fit ") + RAILDYN_SOURCE_DIR + "/scenarios/data/rig/characterize_maxwell_equivalent.yaml -o " +
                             out.string() + " --fit-output " + fitted.string() + " --json",
                         dir_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(o.out);
  const auto& fit = json["dampers"]["maxwell_equivalent"]["fit"];
  ASSERT_FALSE(fit.is_null());
  ASSERT_TRUE(fs::exists(fitted));
  ASSERT_TRUE(fs::exists(out));
  const auto scenario = write_scenario("paper_d04.yaml");
  const auto rig = run_cli("run " + scenario.string() + " -o " + (dir_ / "rig.h5").string() + " --json --set dampers.d=" +
                               fitted.string(),
                           dir_);
  ASSERT_EQ(rig.exit_code, 0) << rig.err;
  // the fitted element at ±5 mm, 0.5 Hz (15.7 mm/s, just below the 16 mm/s knee): c1 v̂ = 11.8 kN at most
  const double peak = nlohmann::json::parse(rig.out)["dampers"]["d"]["cases"][0]["peak_rebound_force"];
  EXPECT_GT(peak, 10e3);
  EXPECT_LT(peak, 750e3 * 2 * 3.14159265 * 0.5 * 5e-3);
}

TEST_F(Cli, FitRefusesARigScenario) {
  const auto o = run_cli(std::string("fit ") + RAILDYN_SOURCE_DIR + "/scenarios/data/rig/paper_d04.yaml", dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("damper_characterization"), std::string::npos) << o.err;
}

// kind damper_comparison end to end: a damper against itself has zero errors, against
// its fitted Maxwell element at 0.6 mm the fluid-shortage delay is missed (docs/theory/damper.md#what-the-model-reproduces:
// 0.6 mm shows obvious fluid shortage, a Maxwell element has none).
TEST_F(Cli, ComparisonRunsWritesAndPlots) {
  const fs::path scenario = dir_ / "compare.yaml";
  const std::string dampers = std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/dampers/";
  std::ofstream(scenario) << "kind: damper_comparison\n"
                          << "dampers: {d06: " << dampers << "paper_d06.yaml, again: " << dampers << "paper_d06.yaml, "
                          << "maxwell: " << dampers << "paper_d06_maxwell_fitted.yaml}\n"
                          << "comparisons: [{reference: d06, candidate: again}, {reference: d06, candidate: maxwell}]\n"
                          << "motion: {cases: [{amplitudes: [10 mm], frequencies: [0.4 Hz]}], samples_per_cycle: 200}\n";
  const fs::path out = dir_ / "compare.h5";
  const auto o = run_cli("run " + scenario.string() + " -o " + out.string() + " --json", dir_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto json = nlohmann::json::parse(o.out);
  EXPECT_EQ(json["kind"], "damper_comparison");
  const auto& same = json["comparisons"][0]["cases"][0];
  EXPECT_EQ(same["peak_rebound_error"].get<double>(), 0.0);
  EXPECT_EQ(same["rms_force_error"].get<double>(), 0.0);
  const auto& maxwell = json["comparisons"][1]["cases"][0];
  EXPECT_LT(maxwell["shortage_delay_difference"].get<double>(), -1e-3);  // more than 1 mm of stroke missed
  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "scenario_kind"), "damper_comparison");
  EXPECT_EQ(string_attribute(file, "status"), "complete");
  H5Fclose(file);
  const auto plot = run_cli("plot " + out.string() + " -o " + (dir_ / "plots").string(), dir_);
  EXPECT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "comparison_loops_d06_maxwell.png"));
}

TEST_F(Cli, PlotDrawsTheLoops) {
  const auto scenario = write_scenario("paper_d04.yaml");
  const fs::path out = dir_ / "out.h5";
  ASSERT_EQ(run_cli("run " + scenario.string() + " -o " + out.string(), dir_).exit_code, 0);
  const auto o = run_cli("plot " + out.string() + " -o " + (dir_ / "plots").string(), dir_);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "rig_loops_5mm.png"));
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "rig_internals_d_5mm.png"));
}

}  // namespace
}  // namespace raildyn

// The `time_domain` kind end to end through `raildyn run`: a complete file with
// the named outputs and their units, and a forced solver failure (exit 3,
// status solver_failure, the samples before the failure kept).

#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/scenarios/cli_harness.hpp"

namespace raildyn {
namespace {

namespace fs = std::filesystem;

using test::run_cli;
using test::string_attribute;

/// A dataset's values and its `units` attribute.
std::pair<std::vector<double>, std::string> dataset(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return {{}, "<missing>"};
  const hid_t space = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> v(n);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  const std::string units = string_attribute(d, "units");
  H5Sclose(space);
  H5Dclose(d);
  return {v, units};
}

class TimeDomain : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("raildyn_td_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // hs_emu (Maxwell yaw dampers) on perfect tangent track at 300 km/h, every
    // wheelset 2 mm off centre at t = 0, 0.5 s at 200 Hz.
    std::ofstream(dir_ / "run.yaml") << "kind: time_domain\n"
                                        "vehicle: " RAILDYN_SOURCE_DIR "/scenarios/data/vehicles/hs_emu.yaml\n"
                                        "yaw_damper: maxwell_equivalent\n"
                                        "speed: {initial: 300 km/h}\n"
                                        "duration: 0.5 s\n"
                                        "sample_rate: 200 Hz\n"
                                        "lateral_disturbance: 2 mm\n"
                                        "floor_points:\n"
                                        "  - {name: above_bogie1, body: carbody, position: [8.75 m, 0 m, 1.2 m]}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

// Exit 0, status complete, 101 samples of every named output with its SI unit,
// and the disturbed wheelsets pushed back: ΣY on ws1 is nonzero, Q near half the
// static axle load (hs_emu: (43 862.5 + 2 × 2 400 + 4 × 1 850) kg × g / 8 per
// wheel from the sprung and wheelset masses, docs/theory/vehicle.md#shipped-vehicles).
TEST_F(TimeDomain, WritesACompleteFileWithTheNamedOutputs) {
  const auto o = run_cli("run " + (dir_ / "run.yaml").string() + " -o " + (dir_ / "r.h5").string(), dir_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const hid_t file = H5Fopen((dir_ / "r.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "status"), "complete");
  EXPECT_EQ(string_attribute(file, "scenario_kind"), "time_domain");
  const std::vector<std::pair<std::string, std::string>> named{
      {"time", "s"},
      {"track/speed", "m/s"},
      {"bodies/carbody/y", "m"},
      {"bodies/bogie1/yaw_velocity", "rad/s"},
      {"bodies/carbody/z_acceleration", "m/s^2"},
      {"floor_points/above_bogie1/lateral_acceleration", "m/s^2"},
      {"wheelsets/ws1/sum_y", "N"},
      {"wheelsets/ws1/left/Q", "N"},
      {"wheelsets/ws1/left/Y", "N"},
      {"wheelsets/ws1/left/y_over_q", "1"},
      {"wheelsets/ws1/left/tread/normal_load", "N"},
      {"wheelsets/ws1/left/tread/creep_force_y", "N"},
      {"wheelsets/ws1/left/tread/creepage_x", "1"},
      {"wheelsets/ws1/left/tread/spin_creepage", "1/m"},
      {"wheelsets/ws1/left/tread/lateral_position", "m"},
  };
  for (const auto& [path, unit] : named) {
    const auto [values, units] = dataset(file, path);
    EXPECT_EQ(values.size(), 101u) << path;
    EXPECT_EQ(units, unit) << path;
  }
  const auto [speed, su] = dataset(file, "track/speed");
  EXPECT_DOUBLE_EQ(speed.back(), 300.0 / 3.6);
  const auto [sum_y, yu] = dataset(file, "wheelsets/ws1/sum_y");
  double peak = 0.0;
  for (double v : sum_y) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 1e3);  // 2 mm of lateral offset: kN of creep and gravitational force
  const auto [q, qu] = dataset(file, "wheelsets/ws1/left/Q");
  const double static_q = (43862.5 + 2 * 2400.0 + 4 * 1850.0) * 9.81 / 8.0;
  EXPECT_NEAR(q.front(), static_q, 0.05 * static_q);  // lateral offset shifts the load a little
  H5Fclose(file);
}

// max_steps_per_output: 1 makes CVODE give up at the first sample: exit 3,
// status solver_failure with the time and state at fault, the t = 0 sample kept.
TEST_F(TimeDomain, ForcedSolverFailureExits3AndKeepsTheData) {
  const auto o = run_cli("run " + (dir_ / "run.yaml").string() + " --set solver.max_steps_per_output=1 -o " +
                             (dir_ / "f.h5").string(),
                         dir_);
  EXPECT_EQ(o.exit_code, 3) << o.err;
  EXPECT_NE(o.err.find("solver failure"), std::string::npos) << o.err;
  const hid_t file = H5Fopen((dir_ / "f.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "status"), "solver_failure");
  EXPECT_NE(string_attribute(file, "failure_state"), "<missing>");
  const auto [time, tu] = dataset(file, "time");
  ASSERT_GE(time.size(), 1u);
  EXPECT_LT(time.back(), 0.5);
  H5Fclose(file);
}

// `solver: {method: adams}` (fixed-point Adams, no Jacobian) against the default BDF run
// of the same scenario: the attribute says which method ran, no Jacobian was formed, and
// ws1's ΣY agrees sample by sample to 1 % of its peak (both at rtol 1e-6, the kind's
// default; the disturbed wheelsets' transient is the same motion computed twice).
TEST_F(TimeDomain, AdamsAgreesWithBdf) {
  std::vector<double> sum_y[2];
  for (const bool adams : {false, true}) {
    const std::string out = (dir_ / (adams ? "adams.h5" : "bdf.h5")).string();
    const auto o = run_cli("run " + (dir_ / "run.yaml").string() + (adams ? " --set solver.method=adams" : "") +
                               " -o " + out,
                           dir_);
    ASSERT_EQ(o.exit_code, 0) << o.err;
    const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t solver = H5Gopen2(file, "solver", H5P_DEFAULT);
    ASSERT_GE(solver, 0);
    EXPECT_EQ(string_attribute(solver, "method"), adams ? "adams" : "bdf");
    double jacobians = -1.0;
    const hid_t a = H5Aopen(solver, "jacobian_evaluations", H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &jacobians);
    H5Aclose(a);
    if (adams) EXPECT_EQ(jacobians, 0.0);
    else EXPECT_GT(jacobians, 0.0);
    H5Gclose(solver);
    sum_y[adams ? 1 : 0] = dataset(file, "wheelsets/ws1/sum_y").first;
    H5Fclose(file);
  }
  ASSERT_EQ(sum_y[0].size(), sum_y[1].size());
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < sum_y[0].size(); ++k) {
    peak = std::max(peak, std::abs(sum_y[0][k]));
    worst = std::max(worst, std::abs(sum_y[1][k] - sum_y[0][k]));
  }
  EXPECT_GT(peak, 1e3);
  EXPECT_LT(worst, 0.01 * peak);
}

}  // namespace raildyn

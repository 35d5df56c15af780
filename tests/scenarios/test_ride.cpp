// The ride kind end to end on its short case (hs_emu, maxwell_equivalent, 300 km/h on
// ERRI low), cut to 10 s after 1 s of settling to keep the test short (one 10 s Welch
// segment for Δf = 0.1 Hz): the report's keys are summary_keys(), no N_MV
// without a 300 s zone (with a warning), and the reported Wz, Cc and rms recompute from
// the accelerations written to the result file by the criteria functions.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/criteria/ride_comfort.hpp"
#include "scenarios/kinds/ride/ride_summary.hpp"
#include "scenarios/registry/scenario_file.hpp"
#include "tests/scenarios/cli_harness.hpp"

namespace raildyn {
namespace {

namespace fs = std::filesystem;
const std::string kShort = RAILDYN_SOURCE_DIR "/scenarios/data/ride/hs_emu_erri_low_short.yaml";

std::vector<double> dataset(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t space = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> v(n);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  return v;
}

}  // namespace

TEST(Ride, ShortCaseReportsSperlingAndContinuousComfortPerPosition) {
  const fs::path dir = fs::temp_directory_path() / ("raildyn_ride_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const test::CliOutcome o = test::run_cli("run " + kShort + " -o " + (dir / "r.h5").string() +
                                               " --json --set 'duration=10 s' --set 'settling_time=1 s'",
                                           dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("no N_MV is reported"), std::string::npos) << o.err;
  const nlohmann::json s = nlohmann::json::parse(o.out).at("summary");

  const LoadedScenario loaded =
      load_scenario(kShort, {input::parse_override("duration=10 s"), input::parse_override("settling_time=1 s")});
  std::vector<std::string> keys = ride::summary_keys(std::get<ride::RideScenario>(loaded.scenario)), reported;
  for (const auto& [k, v] : s.items()) reported.push_back(k);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(reported, keys);
  EXPECT_EQ(keys.size(), 3u * 8u);  // three floor points × eight quantities, no n_mv
  EXPECT_FALSE(s.contains("floor_centre.n_mv.300kmh.maxwell_equivalent"));

  const hid_t file = H5Fopen((dir / "r.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* position : {"floor_above_bogie1", "floor_centre", "floor_above_bogie2"}) {
    const std::string g = std::string("cases/maxwell_equivalent/300kmh/") + position + "/";
    const std::string tag = std::string(position) + ".";
    const std::vector<double> ax = dataset(file, g + "longitudinal_acceleration"),
                              ay = dataset(file, g + "lateral_acceleration"), az = dataset(file, g + "vertical_acceleration");
    ASSERT_EQ(ay.size(), 2001u) << position;  // 10 s at 200 Hz, both ends
    using criteria::SperlingDirection;
    const double wz_y = criteria::sperling_discrete(ay, 200.0, SperlingDirection::lateral, 0.1).wz;
    const double wz_z = criteria::sperling_discrete(az, 200.0, SperlingDirection::vertical, 0.1).wz;
    EXPECT_DOUBLE_EQ(s.at(tag + "wz_lateral.300kmh.maxwell_equivalent").get<double>(), wz_y);
    EXPECT_DOUBLE_EQ(s.at(tag + "wz_vertical.300kmh.maxwell_equivalent").get<double>(), wz_z);
    const criteria::ContinuousComfort cc = criteria::continuous_comfort(ax, ay, az, 200.0);
    EXPECT_DOUBLE_EQ(s.at(tag + "cc_lateral_max.300kmh.maxwell_equivalent").get<double>(),
                     *std::max_element(cc.cc_y.begin(), cc.cc_y.end()));
    // The carbody moves on ERRI low at 300 km/h: Wz well above 1 (just noticeable) and
    // the floor accelerations of the order of 0.1 m/s², not zero.
    EXPECT_GT(wz_y, 1.0) << position;
    EXPECT_GT(wz_z, 1.0) << position;
    EXPECT_GT(s.at(tag + "rms_vertical.300kmh.maxwell_equivalent").get<double>(), 0.01) << position;
  }
  H5Fclose(file);
  fs::remove_all(dir);
}

// An unknown yaw-damper variant is refused before anything runs (exit 2), naming the key,
// the value and the variants the vehicle offers.
TEST(Ride, UnknownVariantIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("raildyn_ride_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const test::CliOutcome o = test::run_cli("check " + kShort + " --set 'yaw_damper_variants=hydraulic stiff'", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("yaw_damper_variants: unknown variant 'stiff': the vehicle's yaw_damper_variants has hydraulic, "
                       "maxwell_equivalent, maxwell_fitted"),
            std::string::npos)
      << o.err;
  fs::remove_all(dir);
}

}  // namespace raildyn

// Bad input to the hunting kinds (`stability`, `comparison`) is reported with
// file:line, the key, the value found and what was expected, before anything runs.
#include <gtest/gtest.h>

#include <string>

#include "scenarios/registry/scenario_file.hpp"
#include "tests/scenarios/input_test_support.hpp"

namespace raildyn {
namespace {

using test::error_of;
using test::temp_dir;
using test::write;

const std::string kVehicle = "vehicle: " RAILDYN_SOURCE_DIR "/scenarios/data/vehicles/hs_emu.yaml\n";

std::string load_error(const std::string& name, const std::string& yaml) {
  const auto file = write(temp_dir("stability_input") / name, yaml);
  return error_of([&] { load_scenario(file, {}); });
}

}  // namespace

TEST(StabilityInput, MissingDecelerationNamesFileLineAndKey) {
  const std::string e = load_error("missing.yaml", "kind: stability\n" + kVehicle +
                                                       "yaw_damper: maxwell_equivalent\n"
                                                       "ramp:\n"
                                                       "  initial_speed: 450 km/h\n"
                                                       "  final_speed: 300 km/h\n");
  EXPECT_NE(e.find("missing.yaml:5:3:"), std::string::npos) << e;  // the `ramp:` mapping, where the key is missing
  EXPECT_NE(e.find("missing key"), std::string::npos) << e;
  EXPECT_NE(e.find("ramp.deceleration"), std::string::npos) << e;
}

TEST(StabilityInput, NegativeDecelerationIsRefusedWithTheValue) {
  const std::string e = load_error("negative.yaml", "kind: stability\n" + kVehicle +
                                                        "ramp:\n"
                                                        "  initial_speed: 450 km/h\n"
                                                        "  final_speed: 300 km/h\n"
                                                        "  deceleration: -0.5 m/s^2\n");
  EXPECT_NE(e.find("negative.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("ramp.deceleration"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.5"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
}

TEST(StabilityInput, UnknownVariantOfTheStabilityKind) {
  const std::string e = load_error("variant.yaml", "kind: stability\n" + kVehicle +
                                                       "yaw_damper: maxwell_magic\n"
                                                       "bifurcation: {speeds: [300 km/h]}\n");
  EXPECT_NE(e.find("variant.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("yaw_damper: unknown variant 'maxwell_magic'"), std::string::npos) << e;
  EXPECT_NE(e.find("hydraulic"), std::string::npos) << e;  // the variants it has
}

TEST(StabilityInput, UnknownVariantOfTheComparisonKind) {
  const std::string e = load_error("comparison.yaml", "kind: hunting_comparison\n" + kVehicle +
                                                          "variants: hydraulic maxwell_magic\n"
                                                          "bifurcation: {speeds: [300 km/h]}\n");
  EXPECT_NE(e.find("comparison.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("variants: unknown variant 'maxwell_magic'"), std::string::npos) << e;
}

// The kind's former name `comparison` (raildyn 0.1) still loads, as the same kind,
// with a warning at the `kind:` line that names the current one.
TEST(StabilityInput, FormerKindNameComparisonLoadsWithAWarning) {
  const auto dir = temp_dir("former_kind");
  const auto file = write(dir / "former.yaml", "kind: comparison\n" + kVehicle +
                                                   "variants: hydraulic maxwell_equivalent\n"
                                                   "bifurcation: {speeds: [300 km/h]}\n");
  const LoadedScenario loaded = load_scenario(file, {});
  EXPECT_EQ(loaded.kind, "hunting_comparison");
  EXPECT_TRUE(std::holds_alternative<hunting_comparison::HuntingComparisonScenario>(loaded.scenario));
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const std::string w = loaded.warnings.front().text();
  EXPECT_NE(w.find("former.yaml:1:"), std::string::npos) << w;
  EXPECT_NE(w.find("'comparison' is the former name of the kind 'hunting_comparison'"), std::string::npos) << w;
}

// A misspelt kind gets the nearest name as a suggestion.
TEST(StabilityInput, UnknownKindSuggestsTheNearestName) {
  const std::string e = load_error("unknown.yaml", "kind: hunting_comparisn\n" + kVehicle);
  EXPECT_NE(e.find("unknown.yaml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'hunting_comparison'?"), std::string::npos) << e;
}

TEST(StabilityInput, VehicleOverrideOfNoKeyIsReportedAtItsLine) {
  const std::string e = load_error("override.yaml", "kind: stability\n" + kVehicle +
                                                        "vehicle_overrides:\n"
                                                        "  wheel_rail.back_to_bak: 1360 mm\n"
                                                        "bifurcation: {speeds: [300 km/h]}\n");
  EXPECT_NE(e.find("override.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle_overrides.wheel_rail.back_to_bak"), std::string::npos) << e;
  EXPECT_NE(e.find("back_to_back"), std::string::npos) << e;  // the suggestion
}

// The override changes the vehicle the study runs (docs/theory/vehicle.md#shipped-vehicles: 1353 mm → 1360 mm).
TEST(StabilityInput, VehicleOverrideReachesTheVehicle) {
  const auto file = write(temp_dir("stability_input") / "ok.yaml", "kind: stability\n" + kVehicle +
                                                                       "vehicle_overrides:\n"
                                                                       "  wheel_rail.back_to_back: 1360 mm\n"
                                                                       "yaw_damper: maxwell_fitted\n"
                                                                       "bifurcation: {speeds: [300 km/h]}\n");
  const LoadedScenario l = load_scenario(file, {});
  const auto& s = std::get<stability::StabilityScenario>(l.scenario);
  EXPECT_DOUBLE_EQ(s.vehicle.wheel_rail.wheelset.back_to_back, 1.360);
  EXPECT_EQ(s.vehicle_name, "hs_emu (maxwell_fitted)");
  // a --set wins over the scenario's override
  const LoadedScenario l2 = load_scenario(file, {{"vehicle.wheel_rail.back_to_back", "1355 mm"}});
  EXPECT_DOUBLE_EQ(std::get<stability::StabilityScenario>(l2.scenario).vehicle.wheel_rail.wheelset.back_to_back, 1.355);
}

}  // namespace raildyn

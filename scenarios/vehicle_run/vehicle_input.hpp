#pragma once
// The vehicle of a scenario: its `vehicle:` component, or one of the vehicle
// file's yaw-damper variants (`yaw_damper_variants:` of the vehicle file).

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::vehicle_run {

/// Names separated by spaces or commas (a `yaw_damper_variants:` or
/// `variants:` list, like a body's `free:` list).
std::vector<std::string> split_names(const std::string& text);

/// The variant names the vehicle mapping offers (its `yaw_damper_variants:` keys).
std::vector<std::string> variant_names(input::Reader& vehicle);

/// The vehicle with `yaw_damper: <variant>`: the scenario `file` re-opened with
/// the user's `overrides` and `vehicle.yaw_damper=<variant>`, its `vehicle:`
/// read again. Throws input::InputError.
vehicle::VehicleParams read_vehicle_variant(const std::filesystem::path& file,
                                            std::vector<input::Override> overrides, const std::string& variant);

}  // namespace raildyn::vehicle_run

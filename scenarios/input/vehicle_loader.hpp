#pragma once
// Vehicle component files (`scenarios/data/vehicles/*.yaml`): the car body, a bogie
// template placed at each bogie centre (left-side hard points, mirrored to the
// right), wheelsets, the force elements by `type:`, the wheel/rail pair and the
// model options. The field list in the .cpp is the schema.

#include <filesystem>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::input {

/// Reads every key of a vehicle file into `params` (bodies, markers, elements,
/// wheel_rail, options replaced). Errors (a marker on an unknown body, an element
/// from a body to itself, a missing mass, invalid element data, an unknown damper
/// type, ...) are recorded in the reader at the offending key; an unknown damper
/// or creep-law type throws InputError at once (reading on makes no sense).
void read_vehicle(Reader& reader, vehicle::VehicleParams& params);

/// Loads a vehicle file; override paths start at its top level ("yaw_damper").
/// Throws InputError listing every error.
vehicle::VehicleParams load_vehicle_file(const std::filesystem::path& file, std::vector<Override> overrides = {});

/// Records an error at `key` of `reader` (the speed's own key) when `speed` [m/s]
/// is below vehicle::kMinRollingSpeed and the vehicle's wheelsets are free: the
/// creep forces are undefined at rest (docs/theory/vehicle.md#wheel-rail-forces).
void check_speed_input(Reader& reader, std::string_view key, double speed, const vehicle::VehicleParams& params);

}  // namespace raildyn::input

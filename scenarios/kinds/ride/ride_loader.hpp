#pragma once
// The `ride` scenario from YAML (the field list in the .cpp is its schema).


#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/ride/ride_scenario.hpp"

namespace raildyn::ride {

/// Reads every key from `root`; the vehicle is read once, each `yaw_damper_variants:`
/// entry's vehicle built from it (vehicle_input.hpp). Errors are recorded in the reader.
RideScenario load_ride_scenario(input::Reader& root);

}  // namespace raildyn::ride

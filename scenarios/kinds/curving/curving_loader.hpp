#pragma once
// The `curving` scenario from YAML (the field list in the .cpp is its schema).

#include <string>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/curving/curving_scenario.hpp"

namespace raildyn::curving {

/// Reads every key from `root`; the vehicle is read once, `yaw_damper:` substitutes
/// one of its variants (vehicle_input.hpp). Errors are recorded in the reader.
CurvingScenario load_curving_scenario(input::Reader& root);

}  // namespace raildyn::curving

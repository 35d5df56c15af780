#pragma once
// The `stability` scenario from YAML (the field list in the .cpp and in
// study_input.cpp is its schema).


#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/stability/stability_scenario.hpp"

namespace raildyn::stability {

/// Reads every key from `root`; the vehicle is read once with `vehicle_overrides:`
/// (study_input.hpp), `yaw_damper:` substitutes one of its variants. Errors are
/// recorded in the reader.
StabilityScenario load_stability_scenario(input::Reader& root);

}  // namespace raildyn::stability

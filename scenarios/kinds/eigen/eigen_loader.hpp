#pragma once
// The `eigen` scenario from YAML (the field list in the .cpp is its schema).


#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/eigen/eigen_scenario.hpp"

namespace raildyn::eigen {

/// Reads every key of an eigen scenario from `root`. The vehicle is read once; with
/// `yaw_damper_variants:` each variant's vehicle is built from it by substitution
/// (vehicle/yaw_damper_variants.hpp). Errors are recorded in the reader (reported by
/// root.finish()).
EigenScenario load_eigen_scenario(input::Reader& root);

}  // namespace raildyn::eigen

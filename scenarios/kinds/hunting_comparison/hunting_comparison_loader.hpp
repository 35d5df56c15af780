#pragma once
// The `comparison` scenario from YAML (the field list in the .cpp and in
// stability/study_input.cpp is its schema).


#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_scenario.hpp"

namespace raildyn::hunting_comparison {

/// Reads every key from `root`; the vehicle is read once with `vehicle_overrides:`
/// and every variant's damper (its own and `added_variants:`), each variant's
/// vehicle built from it by substitution. Errors are recorded in the reader.
HuntingComparisonScenario load_hunting_comparison_scenario(input::Reader& root);

}  // namespace raildyn::hunting_comparison

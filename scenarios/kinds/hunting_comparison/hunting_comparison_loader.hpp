#pragma once
// The `comparison` scenario from YAML (the field list in the .cpp and in
// stability/study_input.cpp is its schema).

#include <filesystem>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_scenario.hpp"

namespace raildyn::hunting_comparison {

/// Reads every key from `root`; each variant's vehicle is the scenario `file`
/// re-read with `vehicle_overrides:`, the user's `overrides` and the variant.
/// Errors are recorded in the reader.
HuntingComparisonScenario load_hunting_comparison_scenario(input::Reader& root, const std::filesystem::path& file,
                                                           const std::vector<input::Override>& overrides);

}  // namespace raildyn::hunting_comparison

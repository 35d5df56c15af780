#pragma once
// The `damper_comparison` scenario from YAML: the damper_rig field list
// (dampers, motion, solver, summary) plus `comparisons:`.

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/damper_comparison/comparison_scenario.hpp"

namespace raildyn::damper_comparison {

/// Reads every key except `kind` from `root`; errors are recorded in the reader
/// (reported by root.finish()).
ComparisonScenario load_comparison_scenario(input::Reader& root);

}  // namespace raildyn::damper_comparison

#pragma once
// The `damper_comparison` scenario: the same rig excitations on two or more
// dampers, and pairs of them compared case by case: a candidate (e.g. a
// Maxwell element) against a reference (e.g. the hydraulic damper it stands for).

#include <string>
#include <vector>

#include "scenarios/kinds/damper_rig/rig_scenario.hpp"

namespace raildyn::damper_comparison {

/// One compared pair, by their names under `dampers:`.
struct ComparisonPair {
  std::string reference;
  std::string candidate;  ///< differs from the reference
};

struct ComparisonScenario {
  rig::RigScenario rig;  ///< every damper through every case, as kind damper_rig
  std::vector<ComparisonPair> pairs;
};

}  // namespace raildyn::damper_comparison

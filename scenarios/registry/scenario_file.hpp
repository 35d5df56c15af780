#pragma once
// A scenario file: its `kind:` decides which loader reads the rest.

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/damper_characterization/characterization_scenario.hpp"
#include "scenarios/kinds/damper_comparison/comparison_scenario.hpp"
#include "scenarios/kinds/damper_rig/rig_scenario.hpp"
#include "scenarios/kinds/eigen/eigen_scenario.hpp"
#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"
#include "scenarios/kinds/curving/curving_scenario.hpp"
#include "scenarios/kinds/ride/ride_scenario.hpp"
#include "scenarios/kinds/stability/stability_scenario.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_scenario.hpp"
#include "scenarios/kinds/contact/contact_setup.hpp"
#include "scenarios/kinds/sweep/sweep_scenario.hpp"
#include "scenarios/registry/expectations.hpp"

namespace raildyn {

/// The scenario kinds this build can run.
enum class ScenarioKind { damper_rig, damper_characterization, damper_comparison, eigen, time_domain, curving, ride, stability, sweep, hunting_comparison, contact };

/// Name of the kind as written after `kind:`.
std::string scenario_kind_name(ScenarioKind kind);

struct LoadedScenario {
  std::filesystem::path file;
  ScenarioKind kind;
  std::variant<rig::RigScenario, characterization::CharacterizationScenario, comparison::ComparisonScenario,
               eigen::EigenScenario, time_domain::TimeDomainScenario, curving::CurvingScenario,
               ride::RideScenario, stability::StabilityScenario, sweep::SweepScenario,
               hunting_comparison::HuntingComparisonScenario, contact::ContactSetup>
      scenario;
  std::string resolved_yaml;                   ///< the input as used, defaults written out
  std::vector<input::Diagnostic> warnings;
  std::vector<Expectation> expectations;      ///< the file's `expect:` block, keys checked against summary_keys()
  std::vector<std::string> labels;            ///< `labels: [fast, ...]`: `raildyn regress --label` selects by them
};

/// Loads and validates; throws input::InputError listing every problem found.
LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<input::Override>& overrides);

}  // namespace raildyn

#pragma once
// The `damper_characterization` scenario kind as the registry (scenarios/registry/scenario_kinds.hpp)
// sees it: its name, its scenario, and how it loads, checks and runs.

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/damper_characterization/characterization_scenario.hpp"
#include "scenarios/run/run_context.hpp"

namespace raildyn::characterization {

/// `kind: damper_characterization`: EN 13802-style F-v and small-amplitude k'(f), c'(f) tests, and the Maxwell fit.
struct Kind {
  static constexpr std::string_view name = "damper_characterization";
  using Scenario = CharacterizationScenario;
  /// Reads every key of the scenario from `root`; errors are recorded in the reader.
  static Scenario load(input::Reader& root, const run::LoadContext& context);
  /// The keys of the run's "summary", in report order (what `expect:` can name).
  static std::vector<std::string> summary_keys(const Scenario& scenario);
  /// `raildyn check`: what would run, on stdout; returns an exit code.
  static int check(const run::RunContext& context, const Scenario& scenario);
  /// `raildyn run`: runs, writes the result file and prints the summary; returns an exit code.
  static int run(const run::RunContext& context, const Scenario& scenario);
};

}  // namespace raildyn::characterization

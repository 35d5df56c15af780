#pragma once
// The `damper_comparison` scenario kind as the registry (scenarios/registry/scenario_kinds.hpp)
// sees it: its name, its scenario, and how it loads, checks and runs.

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/damper_comparison/comparison_scenario.hpp"
#include "scenarios/run/run_context.hpp"

namespace raildyn::damper_comparison {

/// `kind: damper_comparison`: the same rig cases on reference and candidate dampers.
struct Kind {
  static constexpr std::string_view name = "damper_comparison";
  using Scenario = ComparisonScenario;
  /// Reads every key of the scenario from `root`; errors are recorded in the reader.
  static Scenario load(input::Reader& root, const run::LoadContext& context);
  /// The keys of the run's "summary", in report order (what `expect:` can name).
  static std::vector<std::string> summary_keys(const Scenario& scenario);
  /// `raildyn check`: what would run, on stdout; returns an exit code.
  static int check(const run::RunContext& context, const Scenario& scenario);
  /// `raildyn run`: runs, writes the result file and prints the summary; returns an exit code.
  static int run(const run::RunContext& context, const Scenario& scenario);
};

}  // namespace raildyn::damper_comparison

#pragma once
// The `hunting_comparison` scenario kind as the registry (scenarios/registry/scenario_kinds.hpp)
// sees it: its name, its scenario, and how it loads, checks and runs.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_scenario.hpp"
#include "scenarios/run/run_context.hpp"

namespace raildyn::hunting_comparison {

/// `kind: hunting_comparison`: each yaw-damper variant's nonlinear and linear critical speeds, limit cycles and EN 14363 margins side by side.
struct Kind {
  static constexpr std::string_view name = "hunting_comparison";
  /// Accepted with a deprecation warning for one release (the kind was called so up to 0.1).
  static constexpr std::array<std::string_view, 1> former_names{"comparison"};
  using Scenario = HuntingComparisonScenario;
  /// Reads every key of the scenario from `root`; errors are recorded in the reader.
  static Scenario load(input::Reader& root, const run::LoadContext& context);
  /// The keys of the run's "summary", in report order (what `expect:` can name).
  static std::vector<std::string> summary_keys(const Scenario& scenario);
  /// `raildyn check`: what would run, on stdout; returns an exit code.
  static int check(const run::RunContext& context, const Scenario& scenario);
  /// `raildyn run`: runs, writes the result file and prints the summary; returns an exit code.
  static int run(const run::RunContext& context, const Scenario& scenario);
};

}  // namespace raildyn::hunting_comparison

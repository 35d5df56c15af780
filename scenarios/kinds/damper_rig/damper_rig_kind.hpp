#pragma once
// The `damper_rig` scenario kind as the registry (scenarios/registry/scenario_kinds.hpp)
// sees it: its name, its scenario, and how it loads, checks and runs.

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/damper_rig/rig_scenario.hpp"
#include "scenarios/run/run_context.hpp"
#include "scenarios/input/damper_loader.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"
#include "scenarios/run/run_support.hpp"

namespace raildyn::rig {

/// `kind: damper_rig`: dampers on a test rig: sine, constant-velocity triangle and measured motions.
struct Kind {
  static constexpr std::string_view name = "damper_rig";
  using Scenario = RigScenario;
  /// Reads every key of the scenario from `root`; errors are recorded in the reader.
  static Scenario load(input::Reader& root, const run::LoadContext& context);
  /// The keys of the run's "summary", in report order (what `expect:` can name).
  static std::vector<std::string> summary_keys(const Scenario& scenario);
  /// `raildyn check`: what would run, on stdout; returns an exit code.
  static int check(const run::RunContext& context, const Scenario& scenario);
  /// `raildyn run`: runs, writes the result file and prints the summary; returns an exit code.
  static int run(const run::RunContext& context, const Scenario& scenario);
};


// What the kinds built on the rig (characterization, comparison) share.

/// One line a damper engineer recognises the damper by.
std::string describe_damper(const input::DamperParams& params);

/// Builds every damper model once: a parameter set a model rejects is bad input,
/// reported (file and reason) before anything runs. Returns false after printing.
bool dampers_are_valid(const run::RunContext& context, const std::vector<NamedDamper>& dampers);

/// The failure of a rig run, as reported.
std::optional<run::FailureReport> rig_failure_report(const std::optional<RigRunFailure>& failure);

/// `raildyn check`'s lines on the rig cases (count, cycles, tolerance, names).
void print_rig_cases(const RigScenario& scenario);

}  // namespace raildyn::rig

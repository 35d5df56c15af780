#pragma once
// The `contact` scenario kind as the registry (scenarios/registry/scenario_kinds.hpp)
// sees it: its name, its scenario, and how it loads, checks and runs.

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/contact/contact_setup.hpp"
#include "scenarios/run/run_context.hpp"

namespace raildyn::contact {

/// `kind: contact`: contact tables and equivalent conicities of a wheelset on a track (as `raildyn contact`).
struct Kind {
  static constexpr std::string_view name = "contact";
  using Scenario = ContactSetup;
  /// Reads every key of the scenario from `root`; errors are recorded in the reader.
  static Scenario load(input::Reader& root, const run::LoadContext& context);
  /// The keys of the run's "summary", in report order (what `expect:` can name).
  static std::vector<std::string> summary_keys(const Scenario& scenario);
  /// `raildyn check`: what would run, on stdout; returns an exit code.
  static int check(const run::RunContext& context, const Scenario& scenario);
  /// `raildyn run`: runs, writes the result file and prints the summary; returns an exit code.
  static int run(const run::RunContext& context, const Scenario& scenario);
};

}  // namespace raildyn::contact

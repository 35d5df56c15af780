#pragma once
// What a scenario kind is handed when it loads and when it runs: the registry
// (scenarios/registry) fills these, so a kind never depends on the list of kinds.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/run/expectations.hpp"

namespace raildyn::run {

/// What the sweep kind needs of its base loaded with one case's overrides.
struct BaseCase {
  std::string resolved_input;             ///< the base's input as used, defaults written out
  std::string kind;                       ///< the base's kind as written after `kind:`
  std::vector<std::string> summary_keys;  ///< empty for a kind without a summary
};

/// Loads and validates a scenario file of any kind with overrides (the registry's
/// load_scenario); throws input::InputError.
using ScenarioLoader =
    std::function<BaseCase(const std::filesystem::path& file, const std::vector<input::Override>& overrides)>;

/// Handed to a kind's load().
struct LoadContext {
  std::filesystem::path file;              ///< the scenario file
  std::vector<input::Override> overrides;  ///< `--set` (or a sweep case's) overrides
  ScenarioLoader load_other;               ///< loads another scenario file (a sweep's base)
};

/// Handed to a kind's check() and run().
struct RunContext {
  std::filesystem::path file;              ///< the scenario file
  std::string kind;                        ///< its kind as written after `kind:`
  std::string resolved_yaml;               ///< the input as used, defaults written out
  std::vector<Expectation> expectations;   ///< its `expect:` block
  std::filesystem::path output;            ///< the result file to write
  bool json = false;                       ///< print the summary as one JSON object
  int jobs = 1;                            ///< sweep: cases run at once
  /// damper_characterization: where fitted Maxwell files go (a .yaml file for one damper, or a folder)
  std::optional<std::filesystem::path> fit_output;
};

}  // namespace raildyn::run

#pragma once
// A scenario file: its `kind:` chooses the kind (scenario_kinds.hpp) that loads,
// checks and runs the rest.

#include <concepts>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/registry/scenario_kinds.hpp"
#include "scenarios/run/expectations.hpp"
#include "scenarios/run/run_context.hpp"

namespace raildyn {

/// What a scenario kind must provide (scenario_kinds.hpp lists them).
template <class K>
concept ScenarioKindType =
    requires(input::Reader& root, const run::LoadContext& load, const run::RunContext& run,
             const typename K::Scenario& scenario) {
      { K::name } -> std::convertible_to<std::string_view>;
      { K::load(root, load) } -> std::same_as<typename K::Scenario>;
      { K::summary_keys(scenario) } -> std::same_as<std::vector<std::string>>;
      { K::check(run, scenario) } -> std::same_as<int>;
      { K::run(run, scenario) } -> std::same_as<int>;
    };

namespace detail {
template <class List>
struct ScenarioVariant;
template <ScenarioKindType... Kinds>
struct ScenarioVariant<KindList<Kinds...>> {
  using type = std::variant<typename Kinds::Scenario...>;
};
}  // namespace detail

/// The scenario of any kind; its index is the kind's place in ScenarioKinds.
using AnyScenario = detail::ScenarioVariant<ScenarioKinds>::type;

struct LoadedScenario {
  std::filesystem::path file;
  std::string kind;                           ///< as written after `kind:` (its current name)
  AnyScenario scenario;
  std::string resolved_yaml;                  ///< the input as used, defaults written out
  std::vector<input::Diagnostic> warnings;
  std::vector<Expectation> expectations;      ///< the file's `expect:` block, keys checked against summary_keys()
  std::vector<std::string> labels;            ///< `labels: [fast, ...]`: `raildyn regress --label` selects by them
};

/// Loads and validates; throws input::InputError listing every problem found.
LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<input::Override>& overrides);

/// The names `kind:` takes, in the order of ScenarioKinds.
std::vector<std::string_view> scenario_kind_names();

/// The context a kind's check() and run() get: the loaded scenario's file, kind, resolved
/// input and expectations; the caller sets the output and the run options.
run::RunContext run_context(const LoadedScenario& loaded);

/// `raildyn check` of the loaded scenario by its kind; an exit code.
int check_scenario(const LoadedScenario& loaded, const run::RunContext& context);

/// `raildyn run` of the loaded scenario by its kind; an exit code.
int run_scenario(const LoadedScenario& loaded, const run::RunContext& context);

}  // namespace raildyn

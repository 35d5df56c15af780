#include "scenarios/registry/scenario_file.hpp"

#include <algorithm>

#include <array>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scenarios/input/text_list.hpp"
#include "scenarios/registry/summary_keys.hpp"

namespace raildyn {
namespace {

template <class List>
struct KindTable;

template <class... Kinds>
struct KindTable<KindList<Kinds...>> {
  static constexpr std::size_t count = sizeof...(Kinds);

  template <class K>
  static constexpr std::size_t former_count() {
    if constexpr (requires { K::former_names; }) return K::former_names.size();
    else return 0;
  }

  static constexpr std::size_t entry_count = count + (former_count<Kinds>() + ...);

  /// One name `kind:` accepts: a kind's current name, or a former one (read with a warning).
  struct Entry {
    std::string_view name;
    std::size_t kind;  ///< index in ScenarioKinds
  };

  /// Current names first (entry i is kind i), then the former ones.
  static constexpr std::array<Entry, entry_count> entries() {
    std::array<Entry, entry_count> out{};
    std::size_t n = 0, index = 0;
    ((out[n++] = {Kinds::name, index++}), ...);
    index = 0;
    (
        [&] {
          if constexpr (requires { Kinds::former_names; })
            for (const auto former : Kinds::former_names) out[n++] = {former, index};
          ++index;
        }(),
        ...);
    return out;
  }

  /// The choices for Reader::choice: each entry's name, valued by its position.
  static constexpr std::array<input::Choice<std::size_t>, entry_count> choices() {
    std::array<input::Choice<std::size_t>, entry_count> out{};
    const auto all = entries();
    for (std::size_t i = 0; i < entry_count; ++i) out[i] = {all[i].name, i};
    return out;
  }

  /// Calls f(std::integral_constant<std::size_t, I>{}) for the kind at `index`.
  template <class F>
  static decltype(auto) dispatch(std::size_t index, F&& f) {
    return dispatch_from<0, Kinds...>(index, std::forward<F>(f));
  }

  template <std::size_t I, class K, class... Rest, class F>
  static decltype(auto) dispatch_from(std::size_t index, F&& f) {
    if constexpr (sizeof...(Rest) == 0) {
      return f(std::integral_constant<std::size_t, I>{});
    } else {
      if (index == I) return f(std::integral_constant<std::size_t, I>{});
      return dispatch_from<I + 1, Rest...>(index, std::forward<F>(f));
    }
  }

  template <std::size_t I>
  using Kind = std::tuple_element_t<I, std::tuple<Kinds...>>;
};

using Kinds = KindTable<ScenarioKinds>;

}  // namespace

std::vector<std::string_view> scenario_kind_names() {
  std::vector<std::string_view> names;
  for (std::size_t i = 0; i < Kinds::count; ++i) names.push_back(Kinds::entries()[i].name);
  return names;
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<input::Override>& overrides) {
  auto root = input::Reader::open(file, overrides);
  LoadedScenario loaded{file, {}, {}, {}, {}, {}, {}};
  if (!root.has("kind")) root.error("kind", "missing: expected the scenario kind, e.g. 'kind: damper_rig'");
  static constexpr auto entries = Kinds::entries();
  // An unknown kind ends the reading at once: another kind's loader would only add
  // errors about keys the file was never meant to have. The list and the suggestion
  // name the current kinds (a former name is read, not offered).
  std::string written;
  root.optional("kind", written);
  if (root.has("kind") &&
      std::none_of(entries.begin(), entries.end(), [&](const auto& e) { return e.name == written; })) {
    std::vector<std::string> current;
    for (const std::string_view name : scenario_kind_names()) current.emplace_back(name);
    // A track setup has `kind: track` but is the input of its own command, not a scenario.
    if (written == "track")
      root.fail("kind", "a track setup is read by `raildyn track FILE -o OUT.h5` (or as a scenario's `track:`), not "
                        "as a scenario of its own; scenario kinds are " + fmt::format("{}", fmt::join(current, ", ")));
    const auto near = input::nearest_name(written, current);
    root.fail("kind", fmt::format("expected one of {}{}{}", fmt::join(current, ", "),
                                  written.empty() ? std::string() : fmt::format(", got '{}'", written),
                                  near ? fmt::format(" (did you mean '{}'?)", *near) : std::string()));
  }
  std::size_t entry = 0;
  root.choice("kind", entry, Kinds::choices());
  const std::size_t chosen = entries[entry].kind;
  loaded.kind = std::string(entries[chosen].name);
  if (entry >= Kinds::count)
    root.warn("kind", fmt::format("'{}' is the former name of the kind '{}': write 'kind: {}' (the former name is "
                                  "read for one more release)",
                                  entries[entry].name, loaded.kind, loaded.kind));
  // every kind: read before the kind's loader, since the sweep loader finishes the root
  auto expectations = read_expectations(root);
  const auto labels = input::read_text_list(root, "labels", file);
  for (const auto& label : labels) loaded.labels.push_back(label.text);
  const run::LoadContext context{
      file, overrides, [](const std::filesystem::path& base, const std::vector<input::Override>& case_overrides) {
        const LoadedScenario base_case = load_scenario(base, case_overrides);
        return run::BaseCase{base_case.resolved_yaml, base_case.kind, summary_keys(base_case)};
      }};
  Kinds::dispatch(chosen, [&](auto index) {
    using K = typename Kinds::template Kind<decltype(index)::value>;
    loaded.scenario.template emplace<decltype(index)::value>(K::load(root, context));
  });
  loaded.expectations = check_expectation_keys(expectations, summary_keys(loaded), loaded.kind);
  root.finish();
  loaded.resolved_yaml = labels.empty() ? root.resolved_yaml() : input::with_text_list(root.resolved_yaml(), "labels", labels);
  Kinds::dispatch(chosen, [&](auto index) {
    using K = typename Kinds::template Kind<decltype(index)::value>;
    if constexpr (requires { K::resolved_yaml(loaded.resolved_yaml, std::get<decltype(index)::value>(loaded.scenario)); })
      loaded.resolved_yaml = K::resolved_yaml(loaded.resolved_yaml, std::get<decltype(index)::value>(loaded.scenario));
  });
  loaded.warnings = root.warnings();
  return loaded;
}

std::vector<std::string> summary_keys(const LoadedScenario& loaded) {
  return Kinds::dispatch(loaded.scenario.index(), [&](auto index) {
    using K = typename Kinds::template Kind<decltype(index)::value>;
    return K::summary_keys(std::get<decltype(index)::value>(loaded.scenario));
  });
}

run::RunContext run_context(const LoadedScenario& loaded) {
  run::RunContext context;
  context.file = loaded.file;
  context.kind = loaded.kind;
  context.resolved_yaml = loaded.resolved_yaml;
  context.expectations = loaded.expectations;
  return context;
}

int check_scenario(const LoadedScenario& loaded, const run::RunContext& context) {
  return Kinds::dispatch(loaded.scenario.index(), [&](auto index) {
    using K = typename Kinds::template Kind<decltype(index)::value>;
    return K::check(context, std::get<decltype(index)::value>(loaded.scenario));
  });
}

int run_scenario(const LoadedScenario& loaded, const run::RunContext& context) {
  return Kinds::dispatch(loaded.scenario.index(), [&](auto index) {
    using K = typename Kinds::template Kind<decltype(index)::value>;
    return K::run(context, std::get<decltype(index)::value>(loaded.scenario));
  });
}

}  // namespace raildyn

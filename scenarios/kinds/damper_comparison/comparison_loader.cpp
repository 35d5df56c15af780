#include "scenarios/kinds/damper_comparison/comparison_loader.hpp"

#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scenarios/kinds/damper_rig/rig_loader.hpp"

namespace raildyn::damper_comparison {

ComparisonScenario load_comparison_scenario(input::Reader& root) {
  ComparisonScenario s;
  s.rig = rig::load_rig_scenario(root);
  std::set<std::string> names;
  for (const auto& d : s.rig.dampers) names.insert(d.name);

  auto entries = root.sequence("comparisons");
  if (entries.empty())
    root.error("comparisons", "expected a list of pairs, e.g. [{reference: d06, candidate: d06_maxwell}]");
  std::set<std::pair<std::string, std::string>> seen;
  std::set<std::string> compared;
  for (auto& entry : entries) {
    ComparisonPair pair;
    entry.field("reference", pair.reference);
    entry.field("candidate", pair.candidate);
    for (const auto& [key, name] : {std::pair{"reference", pair.reference}, std::pair{"candidate", pair.candidate}})
      if (!name.empty() && !names.contains(name))
        entry.error(key, fmt::format("'{}' is not a damper of this scenario (dampers: {})", name, fmt::join(names, ", ")));
    if (!pair.reference.empty() && pair.reference == pair.candidate)
      entry.error("candidate", fmt::format("'{}' is also the reference: compare two different dampers", pair.candidate));
    if (!seen.insert({pair.reference, pair.candidate}).second)
      entry.error("candidate", fmt::format("the pair {} / {} is listed twice", pair.reference, pair.candidate));
    compared.insert(pair.reference);
    compared.insert(pair.candidate);
    s.pairs.push_back(std::move(pair));
  }
  for (const auto& name : names)
    if (!entries.empty() && !compared.contains(name))
      root.warn("dampers", fmt::format("damper '{}' is in no comparison (it is run, but only its rig summary is reported)",
                                       name));
  return s;
}

}  // namespace raildyn::damper_comparison

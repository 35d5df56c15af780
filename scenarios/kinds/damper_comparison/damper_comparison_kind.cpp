#include "scenarios/kinds/damper_comparison/damper_comparison_kind.hpp"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/run/run_support.hpp"
#include "scenarios/kinds/damper_comparison/comparison_loader.hpp"
#include "scenarios/kinds/damper_rig/damper_rig_kind.hpp"
#include "scenarios/kinds/damper_comparison/comparison_report.hpp"
#include "scenarios/kinds/damper_comparison/comparison_runner.hpp"

namespace raildyn::damper_comparison {

int Kind::run(const run::RunContext& context, const Scenario& scenario) {
  if (!rig::dampers_are_valid(context, scenario.rig.dampers)) return run::kBadInput;
  const ComparisonResult result = run_comparison(scenario, run::progress_line);
  run::end_progress();
  const run::RunReport report{
      [&](io::ResultFile& file) { write_comparison_results(file, result); },
      [&] {
        nlohmann::json json_report = comparison_json(result);
        json_report["summary"] = comparison_summary(scenario, result);
        return json_report;
      },
      [&] {
        return fmt::format("raildyn {}: {} ({}), {} damper(s) x {} case(s), {} pair(s)\n", run::version(),
                           context.file.string(), context.kind, scenario.rig.dampers.size(),
                           scenario.rig.cases.size(), scenario.pairs.size()) +
               format_comparison_table(result);
      }};
  return run::finish_run(context, rig_failure_report(result.run.failure), report);
}


Kind::Scenario Kind::load(input::Reader& root, const run::LoadContext&) { return load_comparison_scenario(root); }

std::vector<std::string> Kind::summary_keys(const Scenario& scenario) { return damper_comparison::summary_keys(scenario); }

int Kind::check(const run::RunContext& context, const Scenario& scenario) {
  if (!rig::dampers_are_valid(context, scenario.rig.dampers)) return run::kBadInput;
  std::cout << fmt::format("{}: valid {} scenario\n", context.file.string(), context.kind);
  for (const auto& d : scenario.rig.dampers)
    std::cout << "  damper " << d.name << ": " << rig::describe_damper(d.params) << '\n';
  for (const auto& p : scenario.pairs) std::cout << "  compare " << p.candidate << " against " << p.reference << '\n';
  rig::print_rig_cases(scenario.rig);
  return run::kSuccess;
}

}  // namespace raildyn::damper_comparison

#include <fmt/format.h>

#include "scenarios/cli/exit_codes.hpp"
#include "scenarios/cli/run_kinds.hpp"
#include "scenarios/cli/run_support.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_report.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_writer.hpp"

namespace raildyn::cli {

int run_hunting_comparison(const LoadedScenario& loaded, const hunting_comparison::HuntingComparisonScenario& scenario,
                           const std::filesystem::path& output, bool json) {
  for (const hunting_comparison::Variant& v : scenario.variants)
    if (!vehicle_is_valid(loaded, v.vehicle, v.name)) return kBadInput;
  const std::size_t runs = (scenario.linear ? 1 : 0) + (scenario.study.ramp ? 1 : 0) +
                           (scenario.study.bifurcation ? 2 * scenario.study.bifurcation->speeds.size() : 0);
  std::size_t index = 0;
  const hunting_comparison::HuntingComparisonResult result = hunting_comparison::run_hunting_comparison(
      scenario, [&](const std::string& v, const std::string& what) {
        progress_line(v, what, index++, runs * scenario.variants.size());
      });
  end_progress();
  std::optional<FailureReport> failure;
  for (const hunting_comparison::VariantResult& v : result.variants)
    if (!failure) failure = study_failure_report(v.study.failure, v.name + ": ");
  const RunReport report{
      [&](io::ResultFile& file) { hunting_comparison::write_hunting_comparison(file, scenario, result); },
      [&] { return hunting_comparison::hunting_comparison_json(scenario, result); },
      [&] {
        return fmt::format("raildyn {}: {} ({}), {}, {} yaw-damper variant(s)\n", RAILDYN_VERSION,
                           loaded.file.string(), scenario_kind_name(loaded.kind), scenario.vehicle_name,
                           scenario.variants.size()) +
               hunting_comparison::format_hunting_comparison(scenario, result);
      }};
  return finish_run(loaded, output, failure, report, json);
}

}  // namespace raildyn::cli

#pragma once
// What `raildyn run` reports for a `comparison`: the side-by-side table (one row
// per variant), each variant's study in detail, the JSON object and the flat
// "summary" for the regression suite (keys known before anything runs).

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/hunting_comparison/hunting_comparison_runner.hpp"

namespace raildyn::hunting_comparison {

std::string format_hunting_comparison(const HuntingComparisonScenario& scenario, const HuntingComparisonResult& result);

/// {variants: [{name, linear: {...}, ...study_json}], summary: {...}} in SI units.
nlohmann::json hunting_comparison_json(const HuntingComparisonScenario& scenario, const HuntingComparisonResult& result);

/// Per variant `<v>.` + the stability study's keys (stability_report.hpp); with
/// `linear:` `<v>.linear_critical_speed` [m/s], `<v>.linear_hunting_frequency` [Hz];
/// with `history_speed:` `<v>.limit_cycle_amplitude` [m], `<v>.yaw_damper_force_peak`,
/// `<v>.yaw_damper_force_rms` [N], `<v>.yaw_damper_stroke_peak` [m] (the large-disturbance run there).
std::vector<std::string> summary_keys(const HuntingComparisonScenario& scenario);

}  // namespace raildyn::hunting_comparison

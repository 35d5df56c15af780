#pragma once
// The flat "summary" of a `time_domain` JSON report, for the regression suite:
// `<ws>.sum_y_rms` [N] per wheelset, `<damper>.force_rms` [N] per yaw damper, and
// the EN 14363 keys under `en14363.` (en14363_report.hpp). Values a run cannot
// give (EN 14363 on a record shorter than one 100 m window) are null.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/time_domain/en14363_evaluation.hpp"
#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"

namespace raildyn::time_domain {

/// Exactly the keys summary_json() gives, from the scenario alone.
std::vector<std::string> summary_keys(const TimeDomainScenario& scenario);

nlohmann::json summary_json(const TimeDomainScenario& scenario, const TimeDomainResult& result,
                            const std::optional<RunStability>& stability);

/// rms of a time history [its unit]; 0 when empty.
double rms(const std::vector<double>& x);

}  // namespace raildyn::time_domain

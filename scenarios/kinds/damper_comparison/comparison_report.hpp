#pragma once
// The comparison as a person reads it (a table per pair) and as a script reads
// it (JSON with the same content).

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/damper_comparison/comparison_runner.hpp"

namespace raildyn::damper_comparison {

/// The case of a pair where |field| is largest (NaN values skipped).
struct Worst {
  double value = NAN;  ///< signed value of the field there
  std::string case_name;  ///< empty when every value is NaN
};
Worst worst_case(const PairResult& pair, double CaseComparison::*field);

/// Per pair: one row per case (errors in %, areas in N*m/s, delays in mm), then
/// the worst case of each error; the solver counters at the end.
std::string format_comparison_table(const ComparisonResult& result);

/// The rig JSON of every damper (rig::rig_json) plus "comparisons": [{"reference",
/// "candidate", "cases": [{"case", "amplitude", "frequency", "speed",
/// "outside_working_stage", <fields>}], "worst": {field: {"value", "case"}}}] and
/// "comparison_units"; SI values, NaN as null.
nlohmann::json comparison_json(const ComparisonResult& result);

/// The keys of comparison_summary(), known before the run: the rig keys of every damper
/// (rig::summary_keys), then per pair "comparison.<reference>.<candidate>.<case>.<field>"
/// (comparison_fields(), SI units) and "comparison.<reference>.<candidate>.worst.<error field>"
/// (the signed error of the case where it is largest).
std::vector<std::string> summary_keys(const ComparisonScenario& scenario);

/// The flat "summary" of the JSON report: every key of summary_keys(scenario), SI values;
/// null for NaN or a case that did not finish.
nlohmann::json comparison_summary(const ComparisonScenario& scenario, const ComparisonResult& result);

}  // namespace raildyn::damper_comparison

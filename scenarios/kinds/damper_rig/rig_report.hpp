#pragma once
// The rig results as a person reads them (a table) and as a script reads
// them (JSON with the same content).

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::rig {

/// Fixed-width table: one row per case, per damper, with the solver counters.
std::string format_rig_table(const RigRunResult& result);

/// {"dampers": {name: {"cases": [{"case", "amplitude", "frequency", "speed", <summary fields>,
/// "outside_working_stage"}]}}, "solver": {...}}; values in SI, NaN as null.
nlohmann::json rig_json(const RigRunResult& result);

/// The keys of rig_summary(), known before the run: "<damper>.<case>.<field>" for every
/// damper, case and summary field (summary_fields(), SI units), in that order.
std::vector<std::string> summary_keys(const RigScenario& scenario);

/// The flat "summary" of the JSON report: every key of summary_keys(scenario), SI values;
/// null for a NaN value or a case that did not finish.
nlohmann::json rig_summary(const RigScenario& scenario, const RigRunResult& result);

}  // namespace raildyn::rig

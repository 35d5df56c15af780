#pragma once
// How an EN 14363:2016 running-stability evaluation (en14363_evaluation.hpp) is
// reported: a text table, a JSON object, HDF5 datasets, and the flat "summary"
// entries the regression suite reads (keys computable from the vehicle alone).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/time_domain/en14363_evaluation.hpp"

namespace raildyn::time_domain {

/// One line per wheelset: ΣY max rms against its limit, the bogie acceleration
/// likewise, pass/fail and margins; each line starts with `indent`.
std::string format_run_stability(const RunStability& r, const std::string& indent);

/// {static_axle_load [N], wheelsets: [{wheelset, sum_y: {...}, bogie_acceleration: {...}}]},
/// each result with f0 [Hz], max_rms, max_at [m], limit, pass, margin, utilisation (SI).
nlohmann::json run_stability_json(const RunStability& r);

/// Under `group`: attributes static_axle_load [N], evaluated_from [s]; per
/// wheelset <ws>/sum_y and <ws>/bogie_acceleration with datasets window_start [m],
/// window_rms [N or m/s²] and attributes f0, max_rms, max_at, limit, margin, pass.
void write_run_stability(io::ResultFile& file, const std::string& group, const RunStability& r);

/// The summary keys: per wheelset `<prefix><ws>.sum_y_rms_max`, `.sum_y_margin` [N]
/// and, for a wheelset with a bogie frame, `.bogie_acceleration_rms_max`,
/// `.bogie_acceleration_margin` [m/s²] (margin = limit − max rms, < 0 fails).
std::vector<std::string> run_stability_summary_keys(const vehicle::VehicleParams& params, const std::string& prefix);

/// Sets those keys in `summary`: the values, or null each when `r` is empty.
void add_run_stability_summary(nlohmann::json& summary, const vehicle::VehicleParams& params,
                               const std::string& prefix, const std::optional<RunStability>& r);

}  // namespace raildyn::time_domain

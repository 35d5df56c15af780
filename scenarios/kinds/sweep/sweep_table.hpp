#pragma once
// What a sweep keeps of each case and the sweep's own result: one table, a row per
// case with the swept values and the case's summary numbers, in HDF5 (/sweep/...)
// and CSV, and the flat summary of the JSON report.
//
// A case is finished when its record `<cases dir>/<case>.json` exists, holds the
// case's resolved input and its run's JSON report, and its result file `<case>.h5`
// exists. Both are written atomically (temporary name, rename), the record only
// after the run exited with its result file committed, so a killed sweep leaves
// either a finished case or one that runs again, never a half-written one taken
// for finished.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/sweep/sweep_scenario.hpp"

namespace raildyn::sweep {

/// The keys of sweep_summary(), known before the run: "<case>.<key>" for every case and
/// every key of the base's summary with that case's overrides.
std::vector<std::string> summary_keys(const SweepScenario& scenario);

/// A finished case.
struct CaseRecord {
  std::string status;      ///< the run's status: "complete" or "solver_failure"
  nlohmann::json summary;  ///< the run's flat summary (an empty object for a kind without one)
};

/// <cases dir>/<case>.h5 and <cases dir>/<case>.json.
std::filesystem::path case_result_path(const std::filesystem::path& cases_dir, const SweepCase& c);
std::filesystem::path case_record_path(const std::filesystem::path& cases_dir, const SweepCase& c);

/// The record of `c` if the case is finished for its current input (see above); nothing
/// when it must run (again): no record, an unreadable one, another input, no result file.
std::optional<CaseRecord> read_case_record(const std::filesystem::path& cases_dir, const SweepCase& c);

/// The record text of a finished run of `c`, from its JSON report (`raildyn run --json`).
/// Throws std::invalid_argument when the report has no "status".
std::string case_record_text(const SweepCase& c, const nlohmann::json& report);

/// The base summary keys over all cases, each once, in case order: the table's columns.
std::vector<std::string> table_columns(const SweepScenario& scenario);

/// /sweep/case and /sweep/status (strings), /sweep/parameters/<key> (the values as written),
/// /sweep/values/<key> (SI, when every value of the parameter is a quantity of one unit) and
/// /sweep/summary/<column> (NaN where a case has no number). `records` has one entry per
/// case; an empty one is a case that did not finish (status "failed").
void write_sweep_results(io::ResultFile& file, const SweepScenario& scenario,
                         const std::vector<std::optional<CaseRecord>>& records);

/// The same table as CSV: case, status, the parameters (SI with "[unit]" in the header when
/// they are quantities, else as written), the summary columns (empty where no number).
std::string sweep_csv(const SweepScenario& scenario, const std::vector<std::optional<CaseRecord>>& records);

/// The flat "summary": every key of summary_keys(scenario); null where a case has no number.
nlohmann::json sweep_summary(const SweepScenario& scenario, const std::vector<std::optional<CaseRecord>>& records);

/// A row per case: name, swept values, status, and the summary columns when they are few.
std::string format_sweep_table(const SweepScenario& scenario, const std::vector<std::optional<CaseRecord>>& records);

}  // namespace raildyn::sweep

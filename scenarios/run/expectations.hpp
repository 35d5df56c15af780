#pragma once
// `expect:` blocks: numbers a scenario's run must report in the "summary" of its
// JSON report, each within a tolerance:
//
//   expect:
//     - {key: d04.sine_5mm_0.2Hz.peak_rebound_force, value: 1.234 kN, tolerance: 0.05 %}
//     - {key: manchester_v1.critical_speed, value: 296.1 km/h, tolerance: 0.5 km/h}
//
// Any scenario file may carry one (read at the root by load_scenario). A key the
// kind's summary_keys() does not list is bad input. `raildyn run` prints the
// outcome and keeps its exit code; `raildyn regress` fails on a failed expectation.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/input/yaml_reader.hpp"

namespace raildyn {

struct Expectation {
  std::string key;             ///< a key of the kind's summary
  double value = 0.0;          ///< expected value [SI unit of the key]
  double tolerance = 0.0;      ///< [SI unit of the key], or a fraction of |value| [-] when `relative`
  bool relative = false;       ///< tolerance written in %
  std::string unit;            ///< SI unit of `value` from its written unit; empty: dimensionless
  std::string value_text;      ///< as written, e.g. "296.1 km/h"
  std::string tolerance_text;  ///< as written, e.g. "0.05 %"
  std::string written_unit;    ///< the unit of value_text, e.g. "km/h"; empty: a bare number
  double written_scale = 1.0;  ///< [SI unit per written unit]: the table prints got in the written unit
};

/// One `expect:` entry as read, with its reader for errors found later (its key).
struct ExpectationEntry {
  Expectation expectation;
  input::Reader reader;
};

/// Reads `expect:` of the root (a list of {key, value, tolerance}); bad values are
/// recorded as errors on the root's readers.
std::vector<ExpectationEntry> read_expectations(input::Reader& root);

/// Records an error on each entry whose key is not one of `keys` (the summary keys of
/// the scenario, of kind `kind`), naming the keys available. Returns the expectations.
std::vector<Expectation> check_expectation_keys(std::vector<ExpectationEntry>& entries,
                                                const std::vector<std::string>& keys, std::string_view kind);

/// An expectation against a run's summary.
struct ExpectationOutcome {
  Expectation expectation;
  std::optional<double> got;  ///< [SI]; empty when the summary holds no number at the key (null: NaN, not run)
  double allowed = 0.0;       ///< the tolerance as an absolute value [SI unit of the key]
  double margin = 0.0;        ///< allowed − |got − value| [SI unit of the key]; < 0 fails
  bool passed = false;
};

/// Checks each expectation against `summary` (the flat "summary" object of a JSON report).
std::vector<ExpectationOutcome> check_expectations(const std::vector<Expectation>& expectations,
                                                   const nlohmann::json& summary);

/// A fixed-width table, one row per outcome: `first_title` column (e.g. the scenario;
/// omitted when empty) from the row's first member, key, expected, tolerance, got,
/// margin (in % of |value| for a relative tolerance), pass/FAIL.
std::string format_expectation_table(const std::vector<std::pair<std::string, ExpectationOutcome>>& rows,
                                     std::string_view first_title);

/// [{"key", "expected", "tolerance", "relative", "got", "margin", "passed"}], SI values.
nlohmann::json expectations_json(const std::vector<ExpectationOutcome>& outcomes);

}  // namespace raildyn

#pragma once
// Runs a damper_comparison scenario: the rig runner on every damper, then the
// case-by-case comparison of each pair, and writes both to an HDF5 file.

#include <string>
#include <vector>

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/damper_comparison/comparison_metrics.hpp"
#include "scenarios/kinds/damper_comparison/comparison_scenario.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::damper_comparison {

/// One case of one pair.
struct CaseRow {
  rig::RigCase spec;
  bool outside_working_stage;  ///< of the reference (rig summary)
  CaseComparison metrics;
};

struct PairResult {
  ComparisonPair pair;
  std::vector<CaseRow> cases;  ///< the cases both dampers completed, in scenario order
};

struct ComparisonResult {
  rig::RigRunResult run;  ///< every damper's rig outcome (stops at the first failure)
  std::vector<PairResult> pairs;
};

/// Runs the rig and compares every pair. Throws std::invalid_argument for
/// parameters a model rejects.
ComparisonResult run_comparison(const ComparisonScenario& scenario, const rig::RigProgress& progress = {});

/// The comparison of already computed rig outcomes (pairs whose dampers did not
/// run, or cases one of them did not finish, are left out).
std::vector<PairResult> compare_pairs(const rig::RigRunResult& run, const std::vector<ComparisonPair>& pairs);

/// Writes the damper_rig layout (/cases, /summary) and, per pair,
/// /comparison/<reference>/<candidate>/{case, amplitude, frequency, speed,
/// outside_working_stage, <comparison fields>} (the caller writes the root
/// attributes and commits the file).
void write_comparison_results(io::ResultFile& file, const ComparisonResult& result);

}  // namespace raildyn::damper_comparison

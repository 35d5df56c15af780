#pragma once
// The "summary" contract: every kind's JSON report holds a top-level "summary", a
// flat object of numbers (SI units; null for NaN or what did not run) under dotted
// keys, and the kind's summary_keys(scenario) lists exactly those keys before
// anything runs. `expect:` blocks and `raildyn regress` address results by them.

#include <string>
#include <vector>

#include "scenarios/registry/scenario_file.hpp"

namespace raildyn {

/// The summary keys of the loaded scenario's kind, in report order; empty for a kind
/// that reports no summary yet (an `expect:` block on it is then bad input).
std::vector<std::string> summary_keys(const LoadedScenario& loaded);

}  // namespace raildyn

#pragma once
// The characterization (and the Maxwell fit) as a person reads it (a table) and
// as a script reads it (JSON with the same content).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/damper_characterization/characterization_runner.hpp"
#include "scenarios/kinds/damper_characterization/maxwell_fit.hpp"

namespace raildyn::characterization {

/// Per damper: the F–v table (rebound and compression), the k′/c′ table per
/// amplitude and frequency, then the fitted element and its residuals when
/// `fits[i]` holds one (`fits` is empty or has one entry per result).
std::string format_characterization_table(const std::vector<CharacterizationResult>& results,
                                          const std::vector<std::optional<MaxwellFit>>& fits);

/// {"dampers": {name: {"status", "characteristic": [...], "dynamic": [...], "fit": {...} | null}},
///  "units": {...}, "solver": {...}}; values in SI, NaN as null.
nlohmann::json characterization_json(const std::vector<CharacterizationResult>& results,
                                     const std::vector<std::optional<MaxwellFit>>& fits);

/// The keys of characterization_summary(), known before the run, per damper:
/// "<damper>.fv_<X mm>mm_<v mm/s>mmps.{rebound_force, compression_force [N],
/// rebound_velocity_at_peak_force, compression_velocity_at_peak_force [m/s]}" per F-v test,
/// "<damper>.sine_<X mm>mm_<f>Hz.{dynamic_stiffness [N/m], dynamic_damping [N*s/m]}" per
/// dynamic test and, with the fit on, "<damper>.fit.{low_speed_damping, high_speed_damping
/// [N*s/m], blow_off_force [N], series_stiffness [N/m], characteristic_rms [N], compliance_rms [-]}".
std::vector<std::string> summary_keys(const CharacterizationScenario& scenario);

/// The flat "summary" of the JSON report: every key of summary_keys(scenario), SI values;
/// null for NaN, a test that did not run or a fit that failed.
nlohmann::json characterization_summary(const CharacterizationScenario& scenario,
                                        const std::vector<CharacterizationResult>& results,
                                        const std::vector<std::optional<MaxwellFit>>& fits);

}  // namespace raildyn::characterization

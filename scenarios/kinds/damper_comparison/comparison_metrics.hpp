#pragma once
// How far a candidate damper's rig response is from a reference damper's in one
// case (the same motion and sample times): the numbers a damper engineer uses to
// say where a Maxwell element can stand in for a hydraulic damper. Pure functions.

#include <vector>

#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::damper_comparison {

/// Candidate against reference over the evaluated window of one case. Relative
/// errors are (candidate − reference) / reference [-]; NaN where the reference
/// value is 0 or either value is NaN.
struct CaseComparison {
  double peak_rebound_error;      ///< of the peak rebound force [-]
  double peak_compression_error;  ///< of the peak compression force (magnitudes) [-]
  /// sqrt(mean (F_cand − F_ref)²) / sqrt(mean F_ref²) over the evaluated samples [-]
  double rms_force_error;
  double energy_error;            ///< of the dissipated energy per cycle ∮F dx [-]
  double hysteresis_area_reference;  ///< |∮F dv| of the reference [N·m/s]
  double hysteresis_area_candidate;  ///< [N·m/s]
  double hysteresis_area_error;      ///< [-]
  /// Fluid-shortage delay (stroke from the rebound reversal until F passes the
  /// threshold, rig summary) of the reference and the candidate [m]; NaN if the
  /// force never reaches the threshold.
  double shortage_delay_reference;
  double shortage_delay_candidate;
  /// candidate − reference [m]; NaN if either is NaN.
  double shortage_delay_difference;
};

/// A CaseComparison value with its name and unit, for tables, JSON and HDF5.
struct ComparisonField {
  const char* name;
  const char* unit;
  double CaseComparison::*member;
};
/// Every field of CaseComparison in table order.
const std::vector<ComparisonField>& comparison_fields();

/// (candidate − reference) / reference; NaN for a zero reference or a NaN value.
double relative_error(double candidate, double reference);

/// Compares two outcomes of the same case. Throws std::invalid_argument when a
/// summary is missing or the sample times differ.
CaseComparison compare_case(const rig::RigCaseOutcome& reference, const rig::RigCaseOutcome& candidate);

}  // namespace raildyn::damper_comparison

#include "scenarios/kinds/damper_comparison/comparison_metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace raildyn::damper_comparison {

const std::vector<ComparisonField>& comparison_fields() {
  static const std::vector<ComparisonField> fields{
      {"peak_rebound_error", "1", &CaseComparison::peak_rebound_error},
      {"peak_compression_error", "1", &CaseComparison::peak_compression_error},
      {"rms_force_error", "1", &CaseComparison::rms_force_error},
      {"energy_error", "1", &CaseComparison::energy_error},
      {"hysteresis_area_reference", "N*m/s", &CaseComparison::hysteresis_area_reference},
      {"hysteresis_area_candidate", "N*m/s", &CaseComparison::hysteresis_area_candidate},
      {"hysteresis_area_error", "1", &CaseComparison::hysteresis_area_error},
      {"shortage_delay_reference", "m", &CaseComparison::shortage_delay_reference},
      {"shortage_delay_candidate", "m", &CaseComparison::shortage_delay_candidate},
      {"shortage_delay_difference", "m", &CaseComparison::shortage_delay_difference},
  };
  return fields;
}

double relative_error(double candidate, double reference) {
  if (!(reference != 0.0) || !std::isfinite(candidate) || !std::isfinite(reference)) return NAN;
  return (candidate - reference) / reference;
}

CaseComparison compare_case(const rig::RigCaseOutcome& reference, const rig::RigCaseOutcome& candidate) {
  if (!reference.summary || !candidate.summary)
    throw std::invalid_argument("compare_case: case " + reference.spec.name + " has no summary (it failed)");
  const auto& tr = reference.result.time;
  const auto& tc = candidate.result.time;
  if (tr.size() != tc.size() || tr.empty() || tr.front() != tc.front() || tr.back() != tc.back())
    throw std::invalid_argument("compare_case: case " + reference.spec.name + " is sampled at different times");
  // One whole number of periods, uniformly sampled: [start, end) so the end sample
  // (the start's twin) is not counted twice.
  const double tolerance = 1e-9 * (reference.window.end - reference.window.start);
  double squared_difference = 0.0, squared_reference = 0.0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr[i] < reference.window.start - tolerance || tr[i] >= reference.window.end - tolerance) continue;
    const double fr = reference.result.force[i];
    const double d = candidate.result.force[i] - fr;
    squared_difference += d * d;
    squared_reference += fr * fr;
  }
  const auto& r = *reference.summary;
  const auto& c = *candidate.summary;
  CaseComparison out{};
  out.peak_rebound_error = relative_error(c.peak_rebound_force, r.peak_rebound_force);
  out.peak_compression_error = relative_error(c.peak_compression_force, r.peak_compression_force);
  out.rms_force_error = squared_reference > 0.0 ? std::sqrt(squared_difference / squared_reference) : NAN;
  out.energy_error = relative_error(c.dissipated_energy_per_cycle, r.dissipated_energy_per_cycle);
  out.hysteresis_area_reference = r.fv_hysteresis_area;
  out.hysteresis_area_candidate = c.fv_hysteresis_area;
  out.hysteresis_area_error = relative_error(c.fv_hysteresis_area, r.fv_hysteresis_area);
  out.shortage_delay_reference = r.fluid_shortage_delay;
  out.shortage_delay_candidate = c.fluid_shortage_delay;
  out.shortage_delay_difference = c.fluid_shortage_delay - r.fluid_shortage_delay;  // NaN propagates
  return out;
}

}  // namespace raildyn::damper_comparison

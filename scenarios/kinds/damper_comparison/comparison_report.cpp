#include "scenarios/kinds/damper_comparison/comparison_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/kinds/damper_rig/rig_report.hpp"

namespace raildyn::damper_comparison {
namespace {

nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

// The fields whose worst case the table and JSON name: the errors.
const std::vector<ComparisonField>& error_fields() {
  static const std::vector<ComparisonField> fields = [] {
    std::vector<ComparisonField> out;
    for (const auto& f : comparison_fields())
      if (std::string_view(f.name).ends_with("_error") || std::string_view(f.name).ends_with("_difference"))
        out.push_back(f);
    return out;
  }();
  return fields;
}

std::string pair_prefix(const ComparisonPair& pair) {
  return "comparison." + pair.reference + "." + pair.candidate + ".";
}

}  // namespace

Worst worst_case(const PairResult& pair, double CaseComparison::*field) {
  Worst worst;
  for (const auto& c : pair.cases) {
    const double v = c.metrics.*field;
    if (std::isfinite(v) && (worst.case_name.empty() || std::abs(v) > std::abs(worst.value)))
      worst = {v, c.spec.name};
  }
  return worst;
}

std::string format_comparison_table(const ComparisonResult& result) {
  std::string out;
  for (const auto& p : result.pairs) {
    out += fmt::format("{} (candidate) against {} (reference)\n", p.pair.candidate, p.pair.reference);
    out += fmt::format("  {:<22} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>8} {:>8} {:>8}  {}\n", "case", "dF_reb",
                       "dF_com", "RMS dF", "dE", "A_ref", "A_cand", "dA", "delay_r", "delay_c", "note");
    out += fmt::format("  {:<22} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>8} {:>8} {:>8}\n", "", "%", "%", "%", "%",
                       "N*m/s", "N*m/s", "%", "mm", "mm");
    for (const auto& c : p.cases) {
      const auto& m = c.metrics;
      out += fmt::format("  {:<22} {:8.2f} {:8.2f} {:8.2f} {:8.2f} {:9.2f} {:9.2f} {:8.2f} {:8.3f} {:8.3f}  {}\n",
                         c.spec.name, 100.0 * m.peak_rebound_error, 100.0 * m.peak_compression_error,
                         100.0 * m.rms_force_error, 100.0 * m.energy_error, m.hysteresis_area_reference,
                         m.hysteresis_area_candidate, 100.0 * m.hysteresis_area_error,
                         1e3 * m.shortage_delay_reference, 1e3 * m.shortage_delay_candidate,
                         c.outside_working_stage ? "reference outside orifice-working stage" : "");
    }
    out += "  worst:";
    for (const auto& f : error_fields()) {
      const Worst w = worst_case(p, f.member);
      if (w.case_name.empty()) continue;
      const bool length = std::string_view(f.unit) == "m";
      out += fmt::format(" {} {:.3g} {} ({});", f.name, length ? 1e3 * w.value : 100.0 * w.value, length ? "mm" : "%",
                         w.case_name);
    }
    out += "\n";
  }
  const auto& s = result.run.stats;
  out += fmt::format("solver: {} steps, {} right-hand-side and {} Jacobian evaluations\n", s.steps, s.rhs_evaluations,
                     s.jacobian_evaluations);
  return out;
}

nlohmann::json comparison_json(const ComparisonResult& result) {
  nlohmann::json report = rig::rig_json(result.run);
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : result.pairs) {
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& c : p.cases) {
      nlohmann::json row;
      row["case"] = c.spec.name;
      row["amplitude"] = c.spec.type == rig::MotionType::file ? nlohmann::json() : nlohmann::json(c.spec.amplitude);
      row["frequency"] = c.spec.type == rig::MotionType::sine ? nlohmann::json(c.spec.frequency) : nlohmann::json();
      row["speed"] = c.spec.type == rig::MotionType::triangle ? nlohmann::json(c.spec.speed) : nlohmann::json();
      row["outside_working_stage"] = c.outside_working_stage;
      for (const auto& f : comparison_fields()) row[f.name] = number(c.metrics.*(f.member));
      cases.push_back(std::move(row));
    }
    nlohmann::json worst = nlohmann::json::object();
    for (const auto& f : error_fields()) {
      const Worst w = worst_case(p, f.member);
      worst[f.name] = {{"value", number(w.value)}, {"case", w.case_name}};
    }
    pairs.push_back({{"reference", p.pair.reference},
                     {"candidate", p.pair.candidate},
                     {"cases", std::move(cases)},
                     {"worst", std::move(worst)}});
  }
  nlohmann::json units = nlohmann::json::object();
  for (const auto& f : comparison_fields()) units[f.name] = f.unit;
  report["comparisons"] = std::move(pairs);
  report["comparison_units"] = std::move(units);
  return report;
}

std::vector<std::string> summary_keys(const ComparisonScenario& scenario) {
  std::vector<std::string> keys = rig::summary_keys(scenario.rig);
  for (const auto& pair : scenario.pairs) {
    const std::string prefix = pair_prefix(pair);
    for (const auto& c : scenario.rig.cases)
      for (const auto& f : comparison_fields()) keys.push_back(prefix + c.name + "." + f.name);
    for (const auto& f : error_fields()) keys.push_back(prefix + "worst." + f.name);
  }
  return keys;
}

nlohmann::json comparison_summary(const ComparisonScenario& scenario, const ComparisonResult& result) {
  nlohmann::json summary = rig::rig_summary(scenario.rig, result.run);
  for (const auto& key : summary_keys(scenario))
    if (!summary.contains(key)) summary[key] = nullptr;
  for (const auto& p : result.pairs) {
    const std::string prefix = pair_prefix(p.pair);
    for (const auto& c : p.cases)
      for (const auto& f : comparison_fields()) summary[prefix + c.spec.name + "." + f.name] = number(c.metrics.*(f.member));
    for (const auto& f : error_fields()) summary[prefix + "worst." + f.name] = number(worst_case(p, f.member).value);
  }
  return summary;
}

}  // namespace raildyn::damper_comparison

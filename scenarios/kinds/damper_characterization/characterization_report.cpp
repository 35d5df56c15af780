#include "scenarios/kinds/damper_characterization/characterization_report.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace raildyn::characterization {
namespace {

nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

const MaxwellFit* fit_of(const std::vector<std::optional<MaxwellFit>>& fits, std::size_t i) {
  return i < fits.size() && fits[i] ? &*fits[i] : nullptr;
}

// The summary's key prefixes of one damper's tests, in plan order (amplitude-major),
// named as the runner names the tests.
std::vector<std::string> characteristic_prefixes(const std::string& damper, const TestPlan& plan) {
  std::vector<std::string> out;
  for (const double amplitude : plan.characteristic_amplitudes)
    for (const double v : plan.peak_velocities) out.push_back(fmt::format("{}.fv_{:g}mm_{:g}mmps.", damper, amplitude * 1e3, v * 1e3));
  return out;
}
std::vector<std::string> dynamic_prefixes(const std::string& damper, const TestPlan& plan) {
  std::vector<std::string> out;
  for (const double amplitude : plan.dynamic_amplitudes)
    for (const double f : plan.frequencies) out.push_back(damper + "." + rig::sine_case_name(amplitude, f) + ".");
  return out;
}

// The summary values of one characteristic point, dynamic point and fit, by key suffix.
std::vector<std::pair<const char*, double>> characteristic_values(const CharacteristicPoint& p) {
  return {{"rebound_force", p.rebound_force},
          {"compression_force", p.compression_force},
          {"rebound_velocity_at_peak_force", p.rebound_velocity},
          {"compression_velocity_at_peak_force", p.compression_velocity}};
}
std::vector<std::pair<const char*, double>> dynamic_values(const DynamicPoint& p) {
  return {{"dynamic_stiffness", p.dynamic_stiffness}, {"dynamic_damping", p.dynamic_damping}};
}
std::vector<std::pair<const char*, double>> fit_values(const MaxwellFit& fit) {
  const auto& b = fit.params.bilinear;
  return {{"low_speed_damping", b.low_speed_damping},   {"blow_off_force", b.blow_off_force},
          {"high_speed_damping", b.high_speed_damping}, {"series_stiffness", fit.params.series_stiffness},
          {"characteristic_rms", fit.characteristic_rms}, {"compliance_rms", fit.compliance_rms}};
}

double omega_of(double frequency) { return 2.0 * std::numbers::pi * frequency; }

std::string format_fit(const MaxwellFit& fit) {
  const auto& b = fit.params.bilinear;
  std::string out = fmt::format(
      "  fitted Maxwell: c1 = {:.5g} kN*s/m, F_b = {:.5g} kN (v_b = {:.5g} mm/s), c2 = {:.5g} kN*s/m, "
      "k_s = {:.5g} MN/m\n  residuals: force RMS {:.4g} N, compliance RMS {:.3g} %\n",
      b.low_speed_damping * 1e-3, b.blow_off_force * 1e-3, b.blow_off_force / b.low_speed_damping * 1e3,
      b.high_speed_damping * 1e-3, fit.params.series_stiffness * 1e-6, fit.characteristic_rms,
      fit.compliance_rms * 100.0);
  out += fmt::format("  {:>8} {:>8} {:>10} {:>10}\n", "X mm", "f Hz", "dF_reb N", "dF_com N");
  for (const auto& r : fit.characteristic)
    out += fmt::format("  {:8.3f} {:8.4f} {:10.3f} {:10.3f}\n", r.amplitude * 1e3, r.frequency, r.rebound,
                       r.compression);
  out += fmt::format("  {:>8} {:>8} {:>12} {:>10} {:>10}\n", "X mm", "f Hz", "compliance %", "dk' %", "dwc' %");
  for (const auto& r : fit.dynamic)
    out += fmt::format("  {:8.3f} {:8.4f} {:12.4f} {:10.4f} {:10.4f}\n", r.amplitude * 1e3, r.frequency,
                       r.compliance * 100.0, r.stiffness * 100.0, r.damping * 100.0);
  return out;
}

}  // namespace

std::string format_characterization_table(const std::vector<CharacterizationResult>& results,
                                          const std::vector<std::optional<MaxwellFit>>& fits) {
  std::string out;
  sim::IntegratorStats stats;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    stats += r.stats;
    out += fmt::format("damper {}\n", r.damper);
    out += fmt::format("  peak force-velocity characteristic\n  {:>8} {:>8} {:>8} {:>9} {:>9} {:>10} {:>10}\n",
                       "X mm", "f Hz", "v mm/s", "F_reb kN", "F_com kN", "v@F_reb", "v@F_com");
    for (const auto& p : r.characteristic)
      out += fmt::format("  {:8.3f} {:8.4f} {:8.2f} {:9.3f} {:9.3f} {:10.3f} {:10.3f}\n", p.amplitude * 1e3,
                         p.frequency, p.peak_velocity * 1e3, p.rebound_force * 1e-3, p.compression_force * 1e-3,
                         p.rebound_velocity * 1e3, p.compression_velocity * 1e3);
    out += fmt::format("  dynamic stiffness and damping (first harmonic)\n  {:>8} {:>8} {:>9} {:>10} {:>9} {:>12}\n",
                       "X mm", "f Hz", "k' MN/m", "c' kN*s/m", "|K*| MN/m", "Re(1/K*) m/MN");
    for (const auto& p : r.dynamic) {
      const double magnitude = std::hypot(p.dynamic_stiffness, omega_of(p.frequency) * p.dynamic_damping);
      out += fmt::format("  {:8.3f} {:8.4f} {:9.4f} {:10.3f} {:9.4f} {:12.6f}\n", p.amplitude * 1e3, p.frequency,
                         p.dynamic_stiffness * 1e-6, p.dynamic_damping * 1e-3, magnitude * 1e-6,
                         in_phase_compliance(p) * 1e6);
    }
    if (r.failure)
      out += fmt::format("  solver failure in {} at t = {:.6g} s: {}\n", r.failed_test, r.failure->time,
                         r.failure->reason);
    if (const auto* fit = fit_of(fits, i)) out += format_fit(*fit);
  }
  out += fmt::format("solver: {} steps, {} right-hand-side and {} Jacobian evaluations\n", stats.steps,
                     stats.rhs_evaluations, stats.jacobian_evaluations);
  return out;
}

nlohmann::json characterization_json(const std::vector<CharacterizationResult>& results,
                                     const std::vector<std::optional<MaxwellFit>>& fits) {
  nlohmann::json dampers = nlohmann::json::object();
  sim::IntegratorStats stats;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    stats += r.stats;
    nlohmann::json characteristic = nlohmann::json::array();
    for (const auto& p : r.characteristic)
      characteristic.push_back({{"amplitude", p.amplitude},
                                {"frequency", p.frequency},
                                {"peak_velocity", p.peak_velocity},
                                {"rebound_force", number(p.rebound_force)},
                                {"compression_force", number(p.compression_force)},
                                {"rebound_velocity_at_peak_force", number(p.rebound_velocity)},
                                {"compression_velocity_at_peak_force", number(p.compression_velocity)}});
    nlohmann::json dynamic = nlohmann::json::array();
    for (const auto& p : r.dynamic)
      dynamic.push_back({{"amplitude", p.amplitude},
                         {"frequency", p.frequency},
                         {"dynamic_stiffness", number(p.dynamic_stiffness)},
                         {"dynamic_damping", number(p.dynamic_damping)},
                         {"in_phase_compliance", number(in_phase_compliance(p))}});
    nlohmann::json fit_json;  // null without a fit
    if (const auto* fit = fit_of(fits, i)) {
      const auto& b = fit->params.bilinear;
      nlohmann::json fv = nlohmann::json::array(), dyn = nlohmann::json::array();
      for (const auto& res : fit->characteristic)
        fv.push_back({{"amplitude", res.amplitude},
                      {"frequency", res.frequency},
                      {"rebound", res.rebound},
                      {"compression", res.compression}});
      for (const auto& res : fit->dynamic)
        dyn.push_back({{"amplitude", res.amplitude},
                       {"frequency", res.frequency},
                       {"compliance", res.compliance},
                       {"stiffness", res.stiffness},
                       {"damping", res.damping}});
      fit_json = {{"low_speed_damping", b.low_speed_damping},
                  {"blow_off_force", b.blow_off_force},
                  {"blow_off_velocity", b.blow_off_force / b.low_speed_damping},
                  {"high_speed_damping", b.high_speed_damping},
                  {"series_stiffness", fit->params.series_stiffness},
                  {"characteristic_rms", fit->characteristic_rms},
                  {"compliance_rms", fit->compliance_rms},
                  {"characteristic_residuals", std::move(fv)},
                  {"dynamic_residuals", std::move(dyn)}};
    }
    dampers[r.damper] = {{"status", r.failure ? "solver_failure" : "complete"},
                         {"characteristic", std::move(characteristic)},
                         {"dynamic", std::move(dynamic)},
                         {"fit", std::move(fit_json)}};
  }
  const nlohmann::json units = {
      {"amplitude", "m"}, {"frequency", "Hz"}, {"peak_velocity", "m/s"}, {"rebound_force", "N"},
      {"compression_force", "N"}, {"rebound_velocity_at_peak_force", "m/s"},
      {"compression_velocity_at_peak_force", "m/s"}, {"dynamic_stiffness", "N/m"}, {"dynamic_damping", "N*s/m"},
      {"in_phase_compliance", "m/N"}, {"low_speed_damping", "N*s/m"}, {"blow_off_force", "N"},
      {"blow_off_velocity", "m/s"}, {"high_speed_damping", "N*s/m"}, {"series_stiffness", "N/m"},
      {"characteristic_rms", "N"}, {"compliance_rms", "1"}, {"rebound", "N"}, {"compression", "N"},
      {"compliance", "1"}, {"stiffness", "1"}, {"damping", "1"}};
  return {{"dampers", std::move(dampers)},
          {"units", units},
          {"solver",
           {{"steps", stats.steps},
            {"rhs_evaluations", stats.rhs_evaluations},
            {"jacobian_evaluations", stats.jacobian_evaluations}}}};
}

std::vector<std::string> summary_keys(const CharacterizationScenario& scenario) {
  std::vector<std::string> keys;
  const CharacteristicPoint no_point{};
  const DynamicPoint no_dynamic{};
  const MaxwellFit no_fit{};
  for (const auto& d : scenario.dampers) {
    for (const auto& prefix : characteristic_prefixes(d.name, scenario.plan))
      for (const auto& [suffix, value] : characteristic_values(no_point)) keys.push_back(prefix + suffix);
    for (const auto& prefix : dynamic_prefixes(d.name, scenario.plan))
      for (const auto& [suffix, value] : dynamic_values(no_dynamic)) keys.push_back(prefix + suffix);
    if (scenario.fit)
      for (const auto& [suffix, value] : fit_values(no_fit)) keys.push_back(d.name + ".fit." + suffix);
  }
  return keys;
}

nlohmann::json characterization_summary(const CharacterizationScenario& scenario,
                                        const std::vector<CharacterizationResult>& results,
                                        const std::vector<std::optional<MaxwellFit>>& fits) {
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& key : summary_keys(scenario)) summary[key] = nullptr;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    const auto characteristic = characteristic_prefixes(r.damper, scenario.plan);
    for (std::size_t k = 0; k < r.characteristic.size() && k < characteristic.size(); ++k)
      for (const auto& [suffix, value] : characteristic_values(r.characteristic[k]))
        summary[characteristic[k] + suffix] = number(value);
    const auto dynamic = dynamic_prefixes(r.damper, scenario.plan);
    for (std::size_t k = 0; k < r.dynamic.size() && k < dynamic.size(); ++k)
      for (const auto& [suffix, value] : dynamic_values(r.dynamic[k])) summary[dynamic[k] + suffix] = number(value);
    if (const auto* fit = fit_of(fits, i); fit && scenario.fit)
      for (const auto& [suffix, value] : fit_values(*fit)) summary[r.damper + ".fit." + suffix] = number(value);
  }
  return summary;
}

}  // namespace raildyn::characterization

#include "scenarios/kinds/eigen/eigen_report.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/kinds/eigen/eigen_summary.hpp"

namespace raildyn::eigen {

namespace {

std::string describe_critical(const CriticalSpeedResult& r, const CriticalSpeedSettings& s) {
  if (!r.speed) {
    if (r.at_unstable)
      return fmt::format("unstable already at {:.1f} km/h (the scan's lowest speed)\n", s.speed_min * 3.6);
    return fmt::format("none up to {:.1f} km/h (every scanned speed stable)\n", s.speed_max * 3.6);
  }
  const Mode& h = r.at_unstable->modal.modes.at(r.at_unstable->modal.least_stable);
  return fmt::format("{:.2f} km/h ({:.4f} m/s, bracket {:.4f}..{:.4f} m/s), hunting {:.3f} Hz, mode {} ({:.0f} %)\n",
                     *r.speed * 3.6, *r.speed, r.stable_bound, r.unstable_bound, h.frequency, h.name, 100 * h.share);
}

nlohmann::json mode_json(const Mode& m) {
  return {{"real_part", m.eigenvalue.real()}, {"imag_part", m.eigenvalue.imag()}, {"frequency", m.frequency},
          {"damping_ratio", m.damping_ratio},  {"mode", m.name},                   {"share", m.share}};
}

}  // namespace

std::string describe_linearization(const LinearizationSettings& s) {
  if (s.yaw_dampers == YawDamperLinearization::zero_amplitude) return "zero_amplitude";
  return fmt::format("equivalent ({:g} mm stroke amplitude, at the hunting mode's frequency, iterated)",
                     s.amplitude * 1e3);
}

std::string format_eigen_report(const EigenScenario& scenario, const EigenResult& result) {
  std::string out = "yaw damper linearization: " + describe_linearization(scenario.linearization) + "\n";
  for (const VehicleResult& v : result.vehicles) {
    const bool replaced = std::any_of(v.speeds.begin(), v.speeds.end(), [](const SpeedAnalysis& a) {
      return !a.equivalents.empty();
    });
    out += fmt::format("vehicle {}{}\n", v.name,
                       scenario.linearization.yaw_dampers == YawDamperLinearization::equivalent && !replaced &&
                               !v.speeds.empty()
                           ? " (no nonlinear yaw damper: nothing replaced)"
                           : "");
    for (const SpeedAnalysis& a : v.speeds) {
      const ModalAnalysis& m = a.modal;
      out += fmt::format("  V = {:.1f} km/h: {}, max Re {:.4g} 1/s ({})\n", a.speed * 3.6,
                         m.stable() ? "stable" : "UNSTABLE", m.modes.at(m.least_stable).eigenvalue.real(),
                         m.modes.at(m.least_stable).name);
      if (!m.structural_zeros.empty())
        out += fmt::format("    {} structural zero(s) reduced out (conserved fluid masses, residual {:.1e})\n",
                           m.structural_zeros.size(), m.conservation_residual);
      if (!a.equivalents.empty())
        out += fmt::format("    equivalent yaw dampers at {:.3f} Hz ({} iteration(s){}): k_s {:.4g} MN/m, c {:.4g} kN*s/m\n",
                           a.equivalent_frequency, a.iterations, a.converged ? "" : ", NOT converged",
                           a.equivalents.front().series_stiffness * 1e-6, a.equivalents.front().damping * 1e-3);
      out += "    f [Hz]   zeta [%]   mode (share)\n";
      std::size_t real_modes = 0;
      for (const Mode& mode : m.modes) {
        if (mode.frequency <= 0.0) {
          ++real_modes;
          continue;
        }
        if (mode.frequency > kTableFrequencyLimit) continue;
        out += fmt::format("    {:7.3f}  {:8.2f}   {} ({:.0f} %)\n", mode.frequency, 100 * mode.damping_ratio,
                           mode.name, 100 * mode.share);
      }
      out += fmt::format("    ({} real modes and the modes above {:g} Hz are in the file)\n", real_modes,
                         kTableFrequencyLimit);
    }
    if (v.critical) out += "  linear critical speed: " + describe_critical(*v.critical, *scenario.critical_speed);
  }
  return out;
}

nlohmann::json eigen_json(const EigenScenario& scenario, const EigenResult& result) {
  nlohmann::json j;
  j["yaw_damper_linearization"] = describe_linearization(scenario.linearization);
  j["vehicles"] = nlohmann::json::array();
  for (const VehicleResult& v : result.vehicles) {
    nlohmann::json jv{{"name", v.name}, {"speeds", nlohmann::json::array()}};
    for (const SpeedAnalysis& a : v.speeds) {
      nlohmann::json js{{"speed", a.speed}, {"stable", a.modal.stable()},
                        {"structural_zeros", a.modal.structural_zeros}, {"modes", nlohmann::json::array()}};
      if (!a.equivalents.empty()) js["equivalent_frequency"] = a.equivalent_frequency;
      for (const Mode& m : a.modal.modes) js["modes"].push_back(mode_json(m));
      jv["speeds"].push_back(js);
    }
    if (v.critical) {
      nlohmann::json jc{{"found", v.critical->speed.has_value()}};
      if (v.critical->speed) jc["speed"] = *v.critical->speed;
      if (v.critical->at_unstable)
        jc["hunting_mode"] = mode_json(v.critical->at_unstable->modal.modes.at(v.critical->at_unstable->modal.least_stable));
      jv["critical_speed"] = jc;
    }
    j["vehicles"].push_back(jv);
  }
  j["summary"] = summary_json(scenario, result);
  return j;
}

}  // namespace raildyn::eigen

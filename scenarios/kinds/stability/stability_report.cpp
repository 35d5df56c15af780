#include "scenarios/kinds/stability/stability_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/kinds/time_domain/en14363_report.hpp"

namespace raildyn::stability {

namespace {

const char* criterion_name(RampCriterion c) { return c == RampCriterion::threshold ? "threshold" : "growth_rate"; }

nlohmann::json point_json(const BifurcationPoint& p) {
  return {{"speed", p.speed},
          {"disturbance", p.disturbance},
          {"amplitude", p.amplitude},
          {"max_amplitude", p.max_amplitude},
          {"damper_force_peak", p.damper_force_peak},
          {"damper_force_rms", p.damper_force_rms},
          {"damper_stroke_peak", p.damper_stroke_peak}};
}

}  // namespace

std::string format_study(const StudySettings& settings, const StudyResult& result, const std::string& indent) {
  std::string out;
  if (settings.ramp && result.ramp) {
    const RampSettings& r = *settings.ramp;
    const RampDetection& d = result.ramp->detection;
    out += fmt::format("{}ramp {:.1f} -> {:.1f} km/h at {:g} m/s^2, disturbance {:g} mm, criterion {}{} ({:.1f} s "
                       "simulated in {:.1f} s wall)\n",
                       indent, r.initial_speed * 3.6, r.final_speed * 3.6, r.deceleration, r.lateral_disturbance * 1e3,
                       criterion_name(r.criterion),
                       r.criterion == RampCriterion::threshold ? fmt::format(" {:g} mm rms", r.threshold * 1e3) : "",
                       result.ramp->run.time.empty() ? 0.0 : result.ramp->run.time.back(), result.ramp->wall_time);
    if (d.speed)
      out += fmt::format("{}  nonlinear critical speed {:.1f} km/h (t = {:.2f} s), hunting {:.2f} Hz\n", indent,
                         *d.speed * 3.6, *d.time, d.hunting_frequency);
    else
      out += fmt::format("{}  no critical speed: {}\n", indent, d.note);
    if (result.ramp->en14363)
      out += time_domain::format_run_stability(*result.ramp->en14363, indent + "  ");
    else if (!result.ramp->en14363_note.empty())
      out += fmt::format("{}  EN 14363: not evaluated: {}\n", indent, result.ramp->en14363_note);
  }
  if (settings.bifurcation && result.bifurcation) {
    const BifurcationSettings& b = *settings.bifurcation;
    out += fmt::format("{}bifurcation: half peak-to-peak wheelset y over {:g}..{:g} s from {:g} mm and {:g} mm\n",
                       indent, b.settling_time, b.settling_time + b.measure_time, b.large_disturbance * 1e3,
                       b.small_disturbance * 1e3);
    out += fmt::format("{}  V [km/h]  large [mm]  small [mm]  yaw damper peak F [kN] / stroke [mm] (large)\n", indent);
    for (std::size_t i = 0; i < result.bifurcation->large.size(); ++i) {
      const BifurcationPoint& l = result.bifurcation->large[i];
      const bool has_small = i < result.bifurcation->small.size();
      out += fmt::format("{}  {:8.1f}  {:10.3f}  {:>10}  {:6.2f} / {:5.2f}\n", indent, l.speed * 3.6,
                         l.max_amplitude * 1e3,
                         has_small ? fmt::format("{:.3f}", result.bifurcation->small[i].max_amplitude * 1e3) : "-",
                         l.damper_force_peak * 1e-3, l.damper_stroke_peak * 1e3);
    }
  }
  return out;
}

nlohmann::json study_json(const StudySettings& settings, const StudyResult& result) {
  nlohmann::json j = nlohmann::json::object();
  if (settings.ramp && result.ramp) {
    const RampSettings& r = *settings.ramp;
    const RampDetection& d = result.ramp->detection;
    nlohmann::json jr{{"initial_speed", r.initial_speed},
                      {"final_speed", r.final_speed},
                      {"deceleration", r.deceleration},
                      {"lateral_disturbance", r.lateral_disturbance},
                      {"threshold", r.threshold},
                      {"criterion", criterion_name(r.criterion)},
                      {"found", d.speed.has_value()},
                      {"hunting_frequency", d.hunting_frequency},
                      {"wall_time", result.ramp->wall_time}};
    if (d.speed) {
      jr["critical_speed"] = *d.speed;
      jr["detection_time"] = *d.time;
    } else {
      jr["note"] = d.note;
    }
    if (result.ramp->en14363) jr["en14363"] = time_domain::run_stability_json(*result.ramp->en14363);
    j["ramp"] = jr;
  }
  if (settings.bifurcation && result.bifurcation) {
    nlohmann::json jb{{"large", nlohmann::json::array()}, {"small", nlohmann::json::array()},
                      {"settling_time", settings.bifurcation->settling_time},
                      {"measure_time", settings.bifurcation->measure_time}};
    for (const BifurcationPoint& p : result.bifurcation->large) jb["large"].push_back(point_json(p));
    for (const BifurcationPoint& p : result.bifurcation->small) jb["small"].push_back(point_json(p));
    j["bifurcation"] = jb;
  }
  return j;
}

std::vector<std::string> study_summary_keys(const StudySettings& settings, const vehicle::VehicleParams& vehicle,
                                            const std::string& prefix) {
  std::vector<std::string> keys;
  if (settings.ramp) {
    keys.push_back(prefix + "nonlinear_critical_speed");
    keys.push_back(prefix + "hunting_frequency");
    for (std::string& k : time_domain::run_stability_summary_keys(vehicle, prefix + "en14363.")) keys.push_back(k);
  }
  if (settings.bifurcation)
    for (const double v : settings.bifurcation->speeds) {
      keys.push_back(prefix + "bifurcation." + speed_label(v) + ".large_amplitude");
      keys.push_back(prefix + "bifurcation." + speed_label(v) + ".small_amplitude");
    }
  return keys;
}

void add_study_summary(nlohmann::json& summary, const StudySettings& settings, const vehicle::VehicleParams& vehicle,
                       const StudyResult& result, const std::string& prefix) {
  for (const std::string& k : study_summary_keys(settings, vehicle, prefix)) summary[k] = nullptr;
  if (settings.ramp && result.ramp) {
    const RampDetection& d = result.ramp->detection;
    if (d.speed) {
      summary[prefix + "nonlinear_critical_speed"] = *d.speed;
      summary[prefix + "hunting_frequency"] = d.hunting_frequency;
    }
    time_domain::add_run_stability_summary(summary, vehicle, prefix + "en14363.", result.ramp->en14363);
  }
  if (settings.bifurcation && result.bifurcation) {
    for (const BifurcationPoint& p : result.bifurcation->large)
      summary[prefix + "bifurcation." + speed_label(p.speed) + ".large_amplitude"] = p.max_amplitude;
    for (const BifurcationPoint& p : result.bifurcation->small)
      summary[prefix + "bifurcation." + speed_label(p.speed) + ".small_amplitude"] = p.max_amplitude;
  }
}

std::vector<std::string> summary_keys(const StabilityScenario& scenario) {
  return study_summary_keys(scenario.study, scenario.vehicle, "");
}

nlohmann::json stability_json(const StabilityScenario& scenario, const StudyResult& result) {
  nlohmann::json j = study_json(scenario.study, result);
  j["vehicle"] = scenario.vehicle_name;
  nlohmann::json summary = nlohmann::json::object();
  add_study_summary(summary, scenario.study, scenario.vehicle, result, "");
  j["summary"] = summary;
  return j;
}

}  // namespace raildyn::stability

#include "scenarios/kinds/time_domain/time_domain_summary.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "scenarios/kinds/time_domain/en14363_report.hpp"

namespace raildyn::time_domain {

namespace {

std::vector<std::string> yaw_dampers(const vehicle::VehicleParams& p) {
  std::vector<std::string> out;
  for (const vehicle::ElementParams& e : p.elements)
    if (std::holds_alternative<vehicle::LineDamperParams>(e.params)) out.push_back(e.name);
  return out;
}

/// rms of channel `path` [its unit], or null when the run has no samples of it.
nlohmann::json channel_rms(const TimeDomainResult& r, const std::string& path) {
  for (const Channel& c : r.channels)
    if (c.path == path && !c.values.empty()) return rms(c.values);
  return nullptr;
}

}  // namespace

double rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v * v;
  return x.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(x.size()));
}

std::vector<std::string> summary_keys(const TimeDomainScenario& scenario) {
  std::vector<std::string> keys;
  for (const std::string& w : wheelset_names(scenario.vehicle)) keys.push_back(w + ".sum_y_rms");
  for (const std::string& d : yaw_dampers(scenario.vehicle)) keys.push_back(d + ".force_rms");
  for (std::string& k : run_stability_summary_keys(scenario.vehicle, "en14363.")) keys.push_back(std::move(k));
  return keys;
}

nlohmann::json summary_json(const TimeDomainScenario& scenario, const TimeDomainResult& result,
                            const std::optional<RunStability>& stability) {
  nlohmann::json s = nlohmann::json::object();
  for (const std::string& w : wheelset_names(scenario.vehicle))
    s[w + ".sum_y_rms"] = channel_rms(result, "wheelsets/" + w + "/sum_y");
  for (const std::string& d : yaw_dampers(scenario.vehicle))
    s[d + ".force_rms"] = channel_rms(result, "dampers/" + d + "/force");
  add_run_stability_summary(s, scenario.vehicle, "en14363.", stability);
  return s;
}

}  // namespace raildyn::time_domain

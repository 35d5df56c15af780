#include "scenarios/kinds/eigen/eigen_summary.hpp"

#include <nlohmann/json.hpp>

namespace raildyn::eigen {

std::vector<std::string> summary_keys(const EigenScenario& scenario) {
  std::vector<std::string> keys;
  if (!scenario.critical_speed) return keys;
  for (const NamedVehicle& v : scenario.vehicles) {
    keys.push_back(v.name + ".linear_critical_speed");
    keys.push_back(v.name + ".hunting_frequency");
  }
  return keys;
}

nlohmann::json summary_json(const EigenScenario& scenario, const EigenResult& result) {
  nlohmann::json s = nlohmann::json::object();
  for (const std::string& k : summary_keys(scenario)) s[k] = nullptr;
  for (const VehicleResult& v : result.vehicles) {
    if (!v.critical || !v.critical->speed) continue;
    s[v.name + ".linear_critical_speed"] = *v.critical->speed;
    s[v.name + ".hunting_frequency"] = v.critical->at_unstable->least_stable_mode().frequency;
  }
  return s;
}

}  // namespace raildyn::eigen

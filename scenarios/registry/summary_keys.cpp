#include "scenarios/registry/summary_keys.hpp"

#include "scenarios/kinds/damper_characterization/characterization_report.hpp"
#include "scenarios/kinds/damper_comparison/comparison_report.hpp"
#include "scenarios/kinds/damper_rig/rig_report.hpp"
#include "scenarios/kinds/curving/curving_summary.hpp"
#include "scenarios/kinds/ride/ride_summary.hpp"
#include "scenarios/kinds/sweep/sweep_table.hpp"
#include "scenarios/kinds/eigen/eigen_summary.hpp"
#include "scenarios/kinds/stability/stability_report.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_report.hpp"
#include "scenarios/kinds/time_domain/time_domain_summary.hpp"
#include "scenarios/kinds/contact/contact_summary.hpp"

namespace raildyn {

std::vector<std::string> summary_keys(const LoadedScenario& loaded) {
  switch (loaded.kind) {
    case ScenarioKind::damper_rig: return rig::summary_keys(std::get<rig::RigScenario>(loaded.scenario));
    case ScenarioKind::damper_characterization:
      return characterization::summary_keys(std::get<characterization::CharacterizationScenario>(loaded.scenario));
    case ScenarioKind::damper_comparison:
      return comparison::summary_keys(std::get<comparison::ComparisonScenario>(loaded.scenario));
    case ScenarioKind::sweep: return sweep::summary_keys(std::get<sweep::SweepScenario>(loaded.scenario));
    case ScenarioKind::curving: return curving::summary_keys(std::get<curving::CurvingScenario>(loaded.scenario));
    case ScenarioKind::ride: return ride::summary_keys(std::get<ride::RideScenario>(loaded.scenario));
    case ScenarioKind::eigen: return eigen::summary_keys(std::get<eigen::EigenScenario>(loaded.scenario));
    case ScenarioKind::time_domain:
      return time_domain::summary_keys(std::get<time_domain::TimeDomainScenario>(loaded.scenario));
    case ScenarioKind::stability:
      return stability::summary_keys(std::get<stability::StabilityScenario>(loaded.scenario));
    case ScenarioKind::hunting_comparison:
      return hunting_comparison::summary_keys(
          std::get<hunting_comparison::HuntingComparisonScenario>(loaded.scenario));
    case ScenarioKind::contact: return contact::summary_keys(std::get<contact::ContactSetup>(loaded.scenario));
  }
  return {};
}

}  // namespace raildyn

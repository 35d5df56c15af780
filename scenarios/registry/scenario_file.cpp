#include "scenarios/registry/scenario_file.hpp"

#include <array>

#include "scenarios/kinds/damper_characterization/characterization_loader.hpp"
#include "scenarios/kinds/damper_comparison/comparison_loader.hpp"
#include "scenarios/kinds/contact/contact_loader.hpp"
#include "scenarios/kinds/damper_rig/rig_loader.hpp"
#include "scenarios/kinds/eigen/eigen_loader.hpp"
#include "scenarios/kinds/time_domain/time_domain_loader.hpp"
#include "scenarios/kinds/curving/curving_loader.hpp"
#include "scenarios/kinds/ride/ride_loader.hpp"
#include "scenarios/kinds/stability/stability_loader.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_loader.hpp"
#include "scenarios/kinds/sweep/sweep_loader.hpp"
#include "scenarios/input/text_list.hpp"
#include "scenarios/registry/summary_keys.hpp"

namespace raildyn {

std::string scenario_kind_name(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::damper_rig: return "damper_rig";
    case ScenarioKind::damper_characterization: return "damper_characterization";
    case ScenarioKind::damper_comparison: return "damper_comparison";
    case ScenarioKind::eigen: return "eigen";
    case ScenarioKind::time_domain: return "time_domain";
    case ScenarioKind::curving: return "curving";
    case ScenarioKind::ride: return "ride";
    case ScenarioKind::stability: return "stability";
    case ScenarioKind::hunting_comparison: return "comparison";
    case ScenarioKind::sweep: return "sweep";
    case ScenarioKind::contact: return "contact";
  }
  return "unknown";
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<input::Override>& overrides) {
  auto root = input::Reader::open(file, overrides);
  LoadedScenario loaded{file, ScenarioKind::damper_rig, rig::RigScenario{}, {}, {}, {}, {}};
  if (!root.has("kind")) root.error("kind", "missing: expected the scenario kind, e.g. 'kind: damper_rig'");
  root.choice("kind", loaded.kind,
              std::array{input::Choice<ScenarioKind>{"damper_rig", ScenarioKind::damper_rig},
                         input::Choice<ScenarioKind>{"damper_characterization", ScenarioKind::damper_characterization},
                         input::Choice<ScenarioKind>{"damper_comparison", ScenarioKind::damper_comparison},
                         input::Choice<ScenarioKind>{"eigen", ScenarioKind::eigen},
                         input::Choice<ScenarioKind>{"time_domain", ScenarioKind::time_domain},
                         input::Choice<ScenarioKind>{"curving", ScenarioKind::curving},
                         input::Choice<ScenarioKind>{"ride", ScenarioKind::ride},
                         input::Choice<ScenarioKind>{"stability", ScenarioKind::stability},
                         input::Choice<ScenarioKind>{"comparison", ScenarioKind::hunting_comparison},
                         input::Choice<ScenarioKind>{"sweep", ScenarioKind::sweep},
                         input::Choice<ScenarioKind>{"contact", ScenarioKind::contact}});
  // every kind: read before the kind's loader, since the sweep loader finishes the root
  auto expectations = read_expectations(root);
  const auto labels = input::read_text_list(root, "labels", file);
  for (const auto& label : labels) loaded.labels.push_back(label.text);
  switch (loaded.kind) {
    case ScenarioKind::damper_rig: loaded.scenario = rig::load_rig_scenario(root); break;
    case ScenarioKind::damper_characterization:
      loaded.scenario = characterization::load_characterization_scenario(root);
      break;
    case ScenarioKind::damper_comparison: loaded.scenario = comparison::load_comparison_scenario(root); break;
    case ScenarioKind::eigen: loaded.scenario = eigen::load_eigen_scenario(root, file, overrides); break;
    case ScenarioKind::time_domain:
      loaded.scenario = time_domain::load_time_domain_scenario(root, file, overrides);
      break;
    case ScenarioKind::curving: loaded.scenario = curving::load_curving_scenario(root, file, overrides); break;
    case ScenarioKind::ride: loaded.scenario = ride::load_ride_scenario(root, file, overrides); break;
    case ScenarioKind::stability:
      loaded.scenario = stability::load_stability_scenario(root, file, overrides);
      break;
    case ScenarioKind::hunting_comparison:
      loaded.scenario = hunting_comparison::load_hunting_comparison_scenario(root, file, overrides);
      break;
    case ScenarioKind::sweep:
      loaded.scenario = sweep::load_sweep_scenario(
          root, file, [](const std::filesystem::path& base, const std::vector<input::Override>& case_overrides) {
            const LoadedScenario base_case = load_scenario(base, case_overrides);
            return sweep::BaseCase{base_case.resolved_yaml, scenario_kind_name(base_case.kind),
                                   summary_keys(base_case)};
          });
      break;
    case ScenarioKind::contact: loaded.scenario = contact::load_contact_setup(root); break;
  }
  loaded.expectations = check_expectation_keys(expectations, summary_keys(loaded), scenario_kind_name(loaded.kind));
  root.finish();
  loaded.resolved_yaml = labels.empty() ? root.resolved_yaml() : input::with_text_list(root.resolved_yaml(), "labels", labels);
  if (const auto* s = std::get_if<sweep::SweepScenario>(&loaded.scenario))
    loaded.resolved_yaml = sweep::resolved_sweep_yaml(loaded.resolved_yaml, *s);
  loaded.warnings = root.warnings();
  return loaded;
}

}  // namespace raildyn

#include "scenarios/kinds/stability/stability_loader.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/kinds/stability/study_input.hpp"
#include "scenarios/vehicle_run/vehicle_input.hpp"

namespace raildyn::stability {

StabilityScenario load_stability_scenario(input::Reader& root, const std::filesystem::path& file,
                                          const std::vector<input::Override>& overrides) {
  StabilityScenario s;
  root.optional("description", s.description);
  input::Reader vr = root.component("vehicle");
  input::read_vehicle(vr, s.vehicle);
  s.vehicle_name = s.vehicle.name;
  const std::vector<input::Override> vehicle_overrides = read_vehicle_overrides(root);
  std::optional<std::string> variant;
  if (root.has("yaw_damper")) {
    std::string v;
    root.field("yaw_damper", v);
    const std::vector<std::string> known = vehicle_run::variant_names(vr);
    if (std::find(known.begin(), known.end(), v) == known.end())
      root.error("yaw_damper", fmt::format("unknown variant '{}': the vehicle's yaw_damper_variants has {}", v,
                                           fmt::join(known, ", ")));
    else
      variant = v;
  }
  if (variant || !vehicle_overrides.empty()) {
    if (auto p = read_study_vehicle(root, file, overrides, vehicle_overrides, variant,
                                    variant ? "yaw_damper" : "vehicle_overrides")) {
      s.vehicle = std::move(*p);
      if (variant) s.vehicle_name += " (" + *variant + ")";
    }
  }
  s.study.ramp = read_ramp(root, s.vehicle);
  s.study.bifurcation = read_bifurcation(root, s.vehicle);
  s.study.run = read_run_settings(root);
  if (!s.study.ramp && !s.study.bifurcation)
    root.error("ramp", "give `ramp:` or `bifurcation:` (or both): nothing to run");
  return s;
}

}  // namespace raildyn::stability

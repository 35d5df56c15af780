#include "vehicle/yaw_damper_variants.hpp"

#include <algorithm>
#include <stdexcept>

namespace raildyn::vehicle {

std::vector<std::string> yaw_damper_variant_names(const VehicleParams& params) {
  std::vector<std::string> names;
  for (const YawDamperVariant& v : params.yaw_damper_variants) names.push_back(v.name);
  return names;
}

VehicleParams with_yaw_damper_variant(VehicleParams params, std::string_view name) {
  const auto& variants = params.yaw_damper_variants;
  const auto it = std::find_if(variants.begin(), variants.end(), [&](const YawDamperVariant& v) { return v.name == name; });
  if (it == variants.end()) {
    std::string offered;
    for (const YawDamperVariant& v : variants) offered += (offered.empty() ? "" : ", ") + v.name;
    throw std::invalid_argument("unknown yaw-damper variant '" + std::string(name) + "': the vehicle offers " +
                                (offered.empty() ? std::string("none") : offered));
  }
  const DamperModelParams model = it->model;
  for (ElementParams& e : params.elements)
    if (auto* d = std::get_if<LineDamperParams>(&e.params); d != nullptr && d->takes_vehicle_variant) d->model = model;
  params.yaw_damper_variant = std::string(name);
  return params;
}

}  // namespace raildyn::vehicle

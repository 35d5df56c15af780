#pragma once
// A yaw-damper variant put into a vehicle by substitution: a study of several
// variants (the hunting comparison, a ride matrix) loads the vehicle once, every
// variant's damper with it (VehicleParams::yaw_damper_variants), and builds each
// variant's vehicle from that data, so an override of the vehicle or of any
// variant reaches every vehicle the study runs.

#include <string>
#include <string_view>
#include <vector>

#include "vehicle/vehicle_params.hpp"

namespace raildyn::vehicle {

/// The names of `params.yaw_damper_variants`, in file order.
std::vector<std::string> yaw_damper_variant_names(const VehicleParams& params);

/// `params` with variant `name` in every line damper that takes the vehicle's choice
/// (LineDamperParams::takes_vehicle_variant) and `yaw_damper_variant` = `name`; line
/// dampers with a damper of their own keep it. Throws std::invalid_argument naming the
/// variants offered for an unknown `name`.
VehicleParams with_yaw_damper_variant(VehicleParams params, std::string_view name);

}  // namespace raildyn::vehicle

#pragma once
// The `eigen` scenario: a vehicle (or one per yaw-damper variant) linearized on
// tangent track at a list of speeds, and optionally its linear critical speed
// (docs/theory/vehicle.md#linearization, #linear-critical-speed).

#include <optional>
#include <string>
#include <vector>

#include "scenarios/kinds/eigen/eigen_settings.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::eigen {

/// One vehicle analysed: the vehicle file as read, or one of its yaw-damper variants.
struct NamedVehicle {
  std::string name;  ///< the variant's name, or the vehicle's `name`
  vehicle::VehicleParams params;
};

struct EigenScenario {
  std::string description;
  std::vector<NamedVehicle> vehicles;
  LinearizationSettings linearization;
  std::vector<double> speeds;  ///< eigenvalues at each [m/s] >= 0
  std::optional<CriticalSpeedSettings> critical_speed;
};

}  // namespace raildyn::eigen

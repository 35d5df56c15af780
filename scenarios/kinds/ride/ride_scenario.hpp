#pragma once
// The `ride` scenario: carbody floor accelerations above each bogie and at the
// centre from runs on irregular track at a list of speeds and yaw-damper
// variants, evaluated by Sperling's Wz and EN 12299 (docs/theory/criteria.md#sperling, #en-12299-comfort).

#include <memory>
#include <string>
#include <vector>

#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"
#include "track/irregularity.hpp"
#include "track/layout.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::ride {

/// One yaw-damper variant of the vehicle file.
struct RideVehicle {
  std::string variant;             ///< e.g. "hydraulic"
  vehicle::VehicleParams params;
};

struct RideScenario {
  std::string description;
  std::string vehicle_name;
  std::vector<RideVehicle> vehicles;         ///< one per variant, in the input's order
  std::vector<double> speeds;                ///< [m/s], each > 0
  std::shared_ptr<const track::Layout> layout;              ///< tangent as long as the irregularities unless given
  std::shared_ptr<const track::Irregularity> irregularity;  ///< required
  double start = 100.0;          ///< s of T's origin at t = 0 [m]
  double settling_time = 5.0;    ///< run before the evaluated record (the run onto the irregularities) [s] >= 0
  double duration = 300.0;       ///< evaluated record per case [s] > 0; EN 12299 N_MV needs >= 300 s
  double sample_rate = 200.0;    ///< [Hz]; the EN 12299 weightings are defined to 100 Hz
  double floor_height = 1.2;     ///< floor points' height above the rail-top plane [m] (verify)
  double sperling_resolution = 0.1;  ///< Δf of the Welch spectra for Wz [Hz] (docs/theory/criteria.md#sperling)
  /// Floor points: floor_above_<bogie> at each bogie centre's x and floor_centre at the carbody CG's x, y = 0.
  std::vector<time_domain::FloorPoint> floor_points;
  time_domain::SolverSettings solver;
};

/// EN 12299's zone length: N_MV needs this much record [s].
inline constexpr double kMeanComfortZone = 300.0;

/// "300kmh" for 83.33 m/s: the speed label of summary keys and HDF5 groups (km/h rounded).
std::string speed_label(double speed);

}  // namespace raildyn::ride

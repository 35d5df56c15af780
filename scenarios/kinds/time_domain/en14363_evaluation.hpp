#pragma once
// EN 14363:2016 running stability of a time-domain run (docs/theory/criteria.md#running-stability):
// the sliding rms of ΣY of each wheelset (normal method) and of the
// bogie-frame lateral acceleration above each wheelset (simplified method),
// each against its limit, by the functions of scenarios/criteria/running_stability.

#include <optional>
#include <string>
#include <vector>

#include "scenarios/criteria/running_stability.hpp"
#include "scenarios/kinds/time_domain/time_domain_runner.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::time_domain {

/// The evaluation of one wheelset.
struct WheelsetStability {
  std::string wheelset;           ///< body name, e.g. "ws1"
  std::string frame;              ///< the rigid body its primary suspension joins ("" if none)
  double bogie_mass = 0.0;        ///< m+: that frame and every wheelset joined to it [kg]
  criteria::StabilityResult sum_y;                       ///< ΣY [N], limit (10 + P0/3)/2 kN
  std::optional<criteria::StabilityResult> acceleration; ///< frame at the wheelset's x [m/s²]; none without a frame
};

struct RunStability {
  double static_axle_load = 0.0;  ///< P0 = total mass × g / wheelsets [N]
  double evaluated_from = 0.0;    ///< samples before this time are left out [s]
  std::vector<WheelsetStability> wheelsets;  ///< in the vehicle's order
};

/// The wheelset bodies of a vehicle, in order.
std::vector<std::string> wheelset_names(const vehicle::VehicleParams& params);

/// The first rigid body a force element joins directly to `wheelset` (its bogie
/// frame), or "" when it has none (e.g. a wheelset restrained to the track).
std::string bogie_frame_of(const vehicle::VehicleParams& params, const std::string& wheelset);

/// Evaluates `run` from `from` [s] on. Empty when the evaluated record is shorter
/// than one 100 m window (or stops before 0.5 s, too short for f0), with the
/// reason in `why_not`. Needs the channels wheelsets/<ws>/sum_y and
/// bodies/<frame>/{y,yaw}_acceleration that run_time_domain records.
std::optional<RunStability> evaluate_run_stability(const vehicle::VehicleParams& params, const TimeDomainResult& run,
                                                   double sample_rate, double from, std::string& why_not);

}  // namespace raildyn::time_domain

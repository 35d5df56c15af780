#pragma once
// The `curving` scenario: a vehicle through a canted curve with clothoid
// transitions at a stated speed or cant deficiency, on perfect track or with
// irregularities; EN 14363 running-safety quantities per wheel (docs/theory/criteria.md#running-safety-on-curves):
// quasi-static on the constant-radius part, dynamic maxima along the run.

#include <memory>
#include <optional>
#include <string>

#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"
#include "track/irregularity.hpp"
#include "track/layout.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::curving {

/// Tangent, clothoid (κ and cant linear in s), arc, clothoid, tangent.
struct CurveGeometry {
  double radius = 0.0;             ///< R of the arc [m] > 0
  bool left = true;                ///< turn direction (κ > 0 curving left)
  double cant = 0.0;               ///< cant height of the outer rail [m], over 1.5 m (track/layout.hpp)
  double transition_length = 0.0;  ///< each clothoid [m] > 0
  double arc_length = 0.0;         ///< constant-radius part [m] > 0
  double approach_length = 100.0;  ///< tangent before and after [m] > 0
  double curvature() const { return (left ? 1.0 : -1.0) / radius; }  ///< κ [1/m]
  double cant_angle() const;                                          ///< φ of the layout [rad]
  double arc_begin() const { return approach_length + transition_length; }  ///< [m]
  double arc_end() const { return arc_begin() + arc_length; }               ///< [m]
  track::Layout layout() const;
};

/// How the quasi-static section and the sliding means are taken.
struct EvaluationSettings {
  /// The quasi-static section starts this far past the point where the last wheelset enters the
  /// arc (the transients of the transition die out) and ends where the first wheelset leaves it [m].
  double settling_distance = 100.0;
  double sliding_window = 2.0;   ///< EN 14363 sliding mean of Y/Q and ΣY [m]
  double nadal_friction = 0.36;  ///< μ of Nadal's limit (EN 14363's value) [-]
  double prudhomme_alpha = 1.0;  ///< α of Prud'homme's limit (EN 14363: 1 for coaches) [-]
};

struct CurvingScenario {
  std::string description;
  std::string vehicle_name;
  vehicle::VehicleParams vehicle;
  CurveGeometry curve;
  std::shared_ptr<const track::Irregularity> irregularity;  ///< null: perfect track
  /// Exactly one is given in the input; the other is derived (both reported).
  std::optional<double> given_speed;           ///< [m/s]
  std::optional<double> given_cant_deficiency; ///< [m]
  double speed = 0.0;                          ///< V of the run [m/s]
  double sample_rate = 200.0;                  ///< [Hz] > 0
  EvaluationSettings evaluation;
  time_domain::SolverSettings solver;
};

/// Rail-centre distance of the cant and cant-deficiency heights [m] (standard gauge).
inline constexpr double kRailDistance = 1.5;

}  // namespace raildyn::curving

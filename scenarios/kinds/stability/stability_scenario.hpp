#pragma once
// The `stability` scenario: a vehicle on perfect tangent track, its nonlinear
// critical speed by the ramp method and its bifurcation diagram (limit-cycle
// amplitude against speed on both branches), docs/theory/vehicle.md#nonlinear-critical-speed, with
// the EN 14363:2016 running-stability evaluation of the ramp run.

#include <optional>
#include <string>
#include <vector>

#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::stability {

/// How the ramp run's end of hunting is detected.
enum class RampCriterion {
  threshold,    ///< nonlinear model: the rms over one hunting period falls below `threshold`
  growth_rate,  ///< linear model: the envelope's growth rate d ln(rms)/dt crosses zero (+ to −)
};

/// Ramp method: start above the critical speed with every wheelset displaced,
/// decelerate at a constant rate (docs/theory/vehicle.md#nonlinear-critical-speed, (a)).
struct RampSettings {
  double initial_speed = 0.0;          ///< V at t = 0 [m/s] > 0
  double final_speed = 0.0;            ///< the run ends at this speed [m/s] >= 1 m/s, < initial_speed
  double deceleration = 0.0;           ///< −dV/dt [m/s²] > 0
  double lateral_disturbance = 3e-3;   ///< added to every wheelset's y at t = 0 [m]
  double threshold = 0.5e-3;           ///< rms wheelset lateral displacement over one hunting period [m] > 0
  RampCriterion criterion = RampCriterion::threshold;
  /// Detection starts here (the disturbance's transient before it): the vehicle
  /// must still be hunting then [s] >= 0.
  double settling_time = 2.0;
  /// Growth-rate criterion: d ln(rms)/dt by a least-squares slope over this many hunting periods [-] >= 1.
  double growth_window_periods = 4.0;
  double duration() const { return (initial_speed - final_speed) / deceleration; }
};

/// Bifurcation diagram (docs/theory/vehicle.md#nonlinear-critical-speed, (b)): at each speed one run from a large and one
/// from a small disturbance of every wheelset; the limit-cycle amplitude is half
/// the peak-to-peak wheelset lateral displacement over [settling_time, settling_time + measure_time].
struct BifurcationSettings {
  std::vector<double> speeds;          ///< [m/s] >= 1 m/s, distinct to 1 km/h
  double large_disturbance = 4e-3;     ///< [m] > 0: the upper (limit-cycle) branch
  double small_disturbance = 0.5e-3;   ///< [m] > 0, < large_disturbance: the lower branch
  double settling_time = 4.0;          ///< [s] > 0
  double measure_time = 1.0;           ///< [s] > 0
};

/// What every run of a study shares.
struct RunSettings {
  double sample_rate = 200.0;  ///< output samples per second [Hz] > 0
  time_domain::SolverSettings solver;
};

/// A study of one vehicle (the stability kind; the comparison kind runs one per variant).
struct StudySettings {
  std::optional<RampSettings> ramp;
  std::optional<BifurcationSettings> bifurcation;
  RunSettings run;
};

struct StabilityScenario {
  std::string description;
  std::string vehicle_name;  ///< e.g. "hs_emu (hydraulic)"
  vehicle::VehicleParams vehicle;
  StudySettings study;
};

}  // namespace raildyn::stability

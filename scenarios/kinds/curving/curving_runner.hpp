#pragma once
// Runs a `curving` scenario: the steady-state solve on the constant-radius part,
// the time-domain run through the whole curve (time_domain_runner), and the
// EN 14363 quantities per wheel and wheelset from both.

#include <string>
#include <vector>

#include "scenarios/kinds/curving/curving_scenario.hpp"
#include "scenarios/kinds/time_domain/time_domain_runner.hpp"

namespace raildyn::curving {

/// Quasi-static values of one wheel: Q, Y (rail on wheel, T axes, Y + left), Y/Q (+ when
/// Y pushes the wheel toward the track centre) and the wear number.
struct WheelValues {
  double q = 0.0;           ///< [N]
  double y = 0.0;           ///< [N]
  double y_over_q = 0.0;    ///< [-]
  double wear_number = 0.0; ///< Tγ = Σ_points |Fx ξx| + |Fy ξy| [N] (spin left out, the usual Tγ)
};

struct WheelSafety {
  std::string wheelset;       ///< e.g. "ws1"
  std::string side;           ///< "left" | "right"
  double static_load = 0.0;   ///< Q0 on the tangent at the run's speed [N]
  WheelValues quasi_static;   ///< 50 % values over the quasi-static section of the run
  WheelValues steady_state;   ///< the steady-state solve on the arc
  double max_y_over_q = 0.0;        ///< largest 2 m sliding mean of Y/Q along the run [-]
  double max_q = 0.0;               ///< largest Q along the run [N]
  double max_delta_q_over_q = 0.0;  ///< largest unloading (Q0 − Q)/Q0 along the run [-]
  double max_wear_number = 0.0;     ///< largest Tγ along the run [N]
};

struct WheelsetSafety {
  std::string name;
  double static_axle_load = 0.0;  ///< P0 = Q0,left + Q0,right [N]
  double sum_y_quasi_static = 0.0;  ///< 50 % value of ΣY over the section [N]
  double sum_y_steady_state = 0.0;  ///< [N]
  double max_sum_y_2m = 0.0;        ///< largest |2 m sliding mean of ΣY| along the run [N]
  std::vector<double> sum_y_2m;     ///< the sliding mean per sample [N]
};

struct CurvingResult {
  time_domain::TimeDomainResult run;  ///< every channel of the run (time_domain_runner.hpp)
  double speed = 0.0;                    ///< V [m/s]
  double cant_deficiency = 0.0;          ///< h_d over 1.5 m [m]
  double unbalanced_acceleration = 0.0;  ///< a_q toward the outside of the curve [m/s²]
  double vehicle_mass = 0.0;             ///< Σ body masses [kg]
  double flange_angle = 0.0;             ///< largest contact angle in the contact table [rad]
  double nadal_limit = 0.0;              ///< (Y/Q)lim at flange_angle [-]
  double prudhomme_limit = 0.0;          ///< (ΣY)lim at the smallest P0 (the strictest) [N]
  double section_from = 0.0, section_to = 0.0;  ///< quasi-static section, s of T's origin [m]
  std::vector<WheelSafety> wheels;       ///< per wheelset left, right, in the model's order
  std::vector<WheelsetSafety> wheelsets;
  double sum_y_total_quasi_static = 0.0;  ///< Σ over wheelsets of ΣY, 50 % values [N]
  double sum_y_total_steady_state = 0.0;  ///< the same from the steady-state solve [N]
  int steady_state_iterations = 0;
  double max_y_over_q = 0.0;        ///< over all wheels [-]
  double nadal_margin = 0.0;        ///< nadal_limit − max_y_over_q [-]
  double max_sum_y_2m = 0.0;        ///< over all wheelsets [N]
  double prudhomme_margin = 0.0;    ///< prudhomme_limit − max_sum_y_2m [N]
  double max_delta_q_over_q = 0.0;  ///< over all wheels [-]
};

/// The time-domain run of the scenario: the vehicle from the approach tangent
/// (rear wheelset 1 m into the layout) until its leading wheelset is 1 m before the
/// layout's end, at constant speed.
time_domain::TimeDomainScenario run_setup(const CurvingScenario& scenario);

/// Throws std::invalid_argument for parameters the model rejects and
/// std::runtime_error when a steady state cannot be solved (before any output).
/// A solver failure of the run is in result.run.failure; the values then cover
/// the samples before it.
CurvingResult run_curving(const CurvingScenario& scenario, vehicle::ContactTableStore& tables);

}  // namespace raildyn::curving

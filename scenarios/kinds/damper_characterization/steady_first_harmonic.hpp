#pragma once
// The first harmonic of a damper in periodic steady state. A sine test run for a
// fixed number of periods need not be steady for a hydraulic damper: gas in the oil,
// the air bags and the check valve pump the chambers' mean pressure over several
// periods (production damper, 1 mm: k′ after 4 periods is 0.13 % low at 8.155 Hz,
// 0.8 % at 37 Hz, where it needs 32 periods). Here the test is run for 8, 16, 32 ...
// periods until the first harmonic of the last period of a run agrees with that of
// the run half as long within a tolerance: a slow drift that changes little from one
// period to the next still shows between runs of N and 2N periods.

#include "damper/force_element.hpp"
#include "scenarios/kinds/damper_characterization/characterization_runner.hpp"
#include "scenarios/kinds/damper_rig/rig_scenario.hpp"

namespace raildyn::characterization {

struct SteadyStateSettings {
  /// Largest change of k′ and of c′ between the last periods of runs of N and 2N
  /// periods, relative to each (to |K*| where one is below 1e-3 |K*|) [-].
  double tolerance = 1e-3;
  int first_cycles = 8;        ///< periods of the first run; each further run doubles them (>= 1)
  int max_cycles = 1024;       ///< the last run's periods at most
  int samples_per_cycle = 100;
};

struct SteadyFirstHarmonic {
  DynamicPoint point;   ///< k′, c′ of the last period of the last run
  int cycles = 0;       ///< periods of that run
  double change = 0.0;  ///< relative change from the run half as long [-] (1 for a single run)
};

/// Throws std::runtime_error when the rig fails or the change is still above the
/// tolerance after `max_cycles` periods (naming the change reached). With
/// `first_cycles` = `max_cycles`, one run of that many periods, change 1.
SteadyFirstHarmonic steady_first_harmonic(const damper::ForceElement& element, double amplitude, double frequency,
                                          const rig::RigSolverSettings& solver,
                                          const SteadyStateSettings& settings = {});

}  // namespace raildyn::characterization

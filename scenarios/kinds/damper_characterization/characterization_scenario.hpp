#pragma once
// The `damper_characterization` scenario: what a damper test bench measures
// (EN 13802 practice) for any damper model: sine tests at a list of peak
// velocities and amplitudes (the peak force–velocity characteristic, rebound
// and compression apart) and small-amplitude sine tests over a frequency list
// (first-harmonic dynamic stiffness k′ and damping c′, F ≈ k′x + c′ẋ), and
// optionally a Maxwell element fitted to them (docs/theory/damper.md#maxwell-fit).

#include <string>
#include <vector>

#include "scenarios/kinds/damper_rig/rig_scenario.hpp"

namespace raildyn::characterization {

/// The tests run on every damper.
struct TestPlan {
  std::vector<double> characteristic_amplitudes{5e-3};  ///< X of the F–v tests [m] (EN 13802: ±5 mm typical)
  /// v̂ = 2π f X of the F–v tests [m/s]; each runs at f = v̂ / (2π X).
  std::vector<double> peak_velocities{0.002, 0.005, 0.01, 0.016, 0.03, 0.05, 0.1};
  std::vector<double> dynamic_amplitudes{0.5e-3, 1e-3};                   ///< [m]
  std::vector<double> frequencies{2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0};  ///< dynamic tests [Hz]
  int cycles = 4;                ///< periods run per test, at least; the last one is evaluated (>= 2)
  /// Time run before the evaluated period, at least [s]: more periods are run at high
  /// frequency so the start transient (e^(−k_s t / c) for a Maxwell element) has decayed.
  double settling_time = 1.0;
  int samples_per_cycle = 400;   ///< output samples per period
};

struct CharacterizationScenario {
  std::vector<rig::NamedDamper> dampers;  ///< each characterized (and fitted) on its own
  TestPlan plan;
  rig::RigSolverSettings solver;
  bool fit = true;  ///< fit a Maxwell element to each damper's characterization
};

}  // namespace raildyn::characterization

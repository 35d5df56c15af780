#pragma once
// The yaw dampers' first harmonics of a run, shared by its linear analyses. The
// equivalent linearization asks the first harmonic of a damper at one amplitude and
// at many frequencies (each speed, each iteration, each refitted mode: about a
// hundred rig tests for a critical speed, 80 % of its run time). Here each damper
// is tested in periodic steady state on a grid of frequencies, 48 per decade (a
// ratio of 1.049), built where it is asked and kept; a frequency between grid
// points takes the cubic through the four nearest in ln f. Interpolation error
// on the production damper at 1 mm: at most 4.3e-5 of k′ and of c′ from 1 to 50 Hz
// (tested), far below the steady-state tolerance of 1e-3.

#include <cstddef>
#include <map>
#include <string>
#include <utility>

#include "scenarios/kinds/damper_characterization/steady_first_harmonic.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::eigen {

class DescribingFunctionStore {
 public:
  /// k′, c′ of `model` as given at stroke `amplitude` [m] and `frequency` [Hz] > 0;
  /// `cycles` is the most periods any grid test used. Throws std::runtime_error
  /// when a grid test fails or finds no steady state.
  characterization::SteadyFirstHarmonic first_harmonic(const vehicle::DamperModelParams& model, double amplitude,
                                                       double frequency);

  /// Rig tests run so far (grid points built), for tests and reports.
  std::size_t tests() const { return tests_; }

  static constexpr int kPointsPerDecade = 48;

 private:
  // Per damper (its resolved YAML) and amplitude: the grid points built, by index j (f = 10^(j/48) Hz).
  std::map<std::pair<std::string, double>, std::map<int, characterization::SteadyFirstHarmonic>> grids_;
  std::size_t tests_ = 0;
};

}  // namespace raildyn::eigen

#include "scenarios/kinds/eigen/describing_function_store.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "scenarios/input/damper_loader.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::eigen {

namespace {

double grid_frequency(int j) {
  return std::pow(10.0, static_cast<double>(j) / DescribingFunctionStore::kPointsPerDecade);
}

}  // namespace

characterization::SteadyFirstHarmonic DescribingFunctionStore::first_harmonic(const vehicle::DamperModelParams& model,
                                                                              double amplitude, double frequency) {
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw std::invalid_argument(fmt::format("first harmonic at {} Hz: expected a frequency > 0", frequency));
  auto& grid = grids_[{input::damper_yaml(model), amplitude}];
  // Tight: where ωc ≫ k_s (bogie-yaw frequencies) c follows from the small
  // imaginary part of 1/K*, which amplifies the rig's integration error by ωc/k_s
  // (rtol 1e-6 gave c 0.5 % low at 40 Hz).
  rig::RigSolverSettings solver;
  solver.relative_tolerance = 1e-9;
  const int first = static_cast<int>(std::floor(std::log10(frequency) * kPointsPerDecade)) - 1;
  std::array<double, 4> x{}, k{}, c{};
  int cycles = 0;
  for (int n = 0; n < 4; ++n) {
    const int j = first + n;
    auto it = grid.find(j);
    if (it == grid.end()) {
      const auto element = rig::make_damper({"damper", model});
      it = grid.emplace(j, characterization::steady_first_harmonic(*element, amplitude, grid_frequency(j), solver)).first;
      ++tests_;
    }
    x[n] = std::log(grid_frequency(j));
    k[n] = it->second.point.dynamic_stiffness;
    c[n] = it->second.point.dynamic_damping;
    cycles = std::max(cycles, it->second.cycles);
  }
  // Lagrange cubic through the four points, in ln f.
  const double t = std::log(frequency);
  characterization::SteadyFirstHarmonic out;
  out.point = {amplitude, frequency, 0.0, 0.0};
  for (int a = 0; a < 4; ++a) {
    double w = 1.0;
    for (int b = 0; b < 4; ++b)
      if (b != a) w *= (t - x[b]) / (x[a] - x[b]);
    out.point.dynamic_stiffness += w * k[a];
    out.point.dynamic_damping += w * c[a];
  }
  out.cycles = cycles;
  return out;
}

}  // namespace raildyn::eigen

// Benchmark of the damper rig: the paper's pinned matrix on the three base
// orifices (scenarios/data/rig/paper_matrix.yaml), timed at the scenario's
// tolerance, with an accuracy gate against an rtol = 1e-9 run: every peak
// force within 0.5 %. Prints wall time, steps and evaluations; exit 1 if the
// gate fails. Usage: rig_bench [scenario.yaml] [repetitions]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "scenarios/kinds/damper_rig/rig_runner.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace {

double seconds_of(const std::chrono::steady_clock::duration& d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace raildyn;
  const std::string file = argc > 1 ? argv[1] : RAILDYN_SOURCE_DIR "/scenarios/data/rig/paper_matrix.yaml";
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  auto loaded = load_scenario(file, {});
  auto scenario = std::get<rig::RigScenario>(loaded.scenario);

  rig::RigRunResult timed;
  double best = 1e300;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    timed = rig::run_rig(scenario);
    best = std::min(best, seconds_of(std::chrono::steady_clock::now() - start));
  }
  const double rtol = scenario.solver.relative_tolerance;
  scenario.solver.relative_tolerance = 1e-9;
  const auto reference = rig::run_rig(scenario);

  std::size_t cases = 0;
  double worst = 0.0;
  std::string worst_case;
  bool complete = !timed.failure && !reference.failure;
  for (std::size_t d = 0; complete && d < timed.dampers.size(); ++d)
    for (std::size_t c = 0; c < timed.dampers[d].cases.size(); ++c) {
      const auto& a = *timed.dampers[d].cases[c].summary;
      const auto& b = *reference.dampers[d].cases[c].summary;
      for (auto [x, y] : {std::pair{a.peak_rebound_force, b.peak_rebound_force},
                          std::pair{a.peak_compression_force, b.peak_compression_force}}) {
        const double error = std::abs(x - y) / std::max(std::abs(y), 1.0);
        if (error > worst) {
          worst = error;
          worst_case = timed.dampers[d].name + "/" + timed.dampers[d].cases[c].spec.name;
        }
      }
      ++cases;
    }
  const bool pass = complete && worst <= 5e-3;
  std::printf("rig_bench: %s\n", file.c_str());
  std::printf("  %zu cases (%zu dampers), rtol %g, best of %d runs\n", cases, timed.dampers.size(), rtol, repetitions);
  std::printf("  wall time            %.3f s (one core)\n", best);
  std::printf("  steps                %ld\n", timed.stats.steps);
  std::printf("  rhs evaluations      %ld (including finite-difference Jacobians)\n", timed.stats.rhs_evaluations);
  std::printf("  jacobian evaluations %ld\n", timed.stats.jacobian_evaluations);
  std::printf("  reference rtol 1e-9: %ld steps, %ld rhs evaluations\n", reference.stats.steps,
              reference.stats.rhs_evaluations);
  std::printf("  accuracy gate: worst peak-force error %.3g %% (%s), limit 0.5 %%: %s\n", worst * 100.0,
              worst_case.c_str(), pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}

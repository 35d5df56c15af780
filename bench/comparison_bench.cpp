// Benchmark of the damper comparison: the full scenarios/data/rig/maxwell_vs_hydraulic.yaml
// (four hydraulic dampers and five Maxwell elements over the pinned matrix), timed
// at the scenario's tolerance; the cost of a hydraulic damper against a Maxwell
// element measured in the same process (wall time per damper-case of each type);
// and an accuracy gate against an rtol = 1e-9 run: every relative error the
// comparison reports (peak forces, RMS force, energy, hysteresis area) within 0.5
// percentage points of the tight run's. Exit 1 if the gate fails.
// Usage: comparison_bench [scenario.yaml] [repetitions]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "scenarios/kinds/damper_comparison/comparison_runner.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace {

using namespace raildyn;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Best-of-n wall time [s] of the rig runner on the dampers of one type.
double time_of_type(const rig::RigScenario& all, bool hydraulic, int repetitions, std::size_t& damper_cases) {
  rig::RigScenario only = all;
  only.dampers.clear();
  for (const auto& d : all.dampers)
    if (std::holds_alternative<damper::HydraulicDamperParams>(d.params) == hydraulic) only.dampers.push_back(d);
  damper_cases = only.dampers.size() * only.cases.size();
  double best = 1e300;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    (void)rig::run_rig(only);
    best = std::min(best, seconds_since(start));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : RAILDYN_SOURCE_DIR "/scenarios/data/rig/maxwell_vs_hydraulic.yaml";
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  auto loaded = load_scenario(file, {});
  auto scenario = std::get<damper_comparison::ComparisonScenario>(loaded.scenario);

  damper_comparison::ComparisonResult timed;
  double best = 1e300;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    timed = damper_comparison::run_comparison(scenario);
    best = std::min(best, seconds_since(start));
  }
  std::size_t hydraulic_cases = 0, maxwell_cases = 0;
  const double hydraulic_time = time_of_type(scenario.rig, true, repetitions, hydraulic_cases);
  const double maxwell_time = time_of_type(scenario.rig, false, repetitions, maxwell_cases);
  const double hydraulic_per_case = hydraulic_time / static_cast<double>(std::max<std::size_t>(hydraulic_cases, 1));
  const double maxwell_per_case = maxwell_time / static_cast<double>(std::max<std::size_t>(maxwell_cases, 1));

  const double rtol = scenario.rig.solver.relative_tolerance;
  scenario.rig.solver.relative_tolerance = 1e-9;
  const auto reference = damper_comparison::run_comparison(scenario);

  bool complete = !timed.run.failure && !reference.run.failure && timed.pairs.size() == reference.pairs.size();
  double worst = 0.0;
  std::string worst_where;
  std::size_t rows = 0;
  for (std::size_t p = 0; complete && p < timed.pairs.size(); ++p) {
    const auto& a = timed.pairs[p];
    const auto& b = reference.pairs[p];
    complete = a.cases.size() == b.cases.size();
    for (std::size_t c = 0; complete && c < a.cases.size(); ++c, ++rows)
      for (const auto& f : damper_comparison::comparison_fields()) {
        if (std::string_view(f.unit) != "1") continue;  // the relative errors
        const double x = a.cases[c].metrics.*(f.member), y = b.cases[c].metrics.*(f.member);
        if (std::isnan(x) && std::isnan(y)) continue;
        const double difference = std::abs(x - y);
        if (!(difference <= worst)) {
          worst = std::isnan(difference) ? INFINITY : difference;
          worst_where = a.pair.candidate + "/" + a.cases[c].spec.name + " " + f.name;
        }
      }
  }
  const bool pass = complete && worst <= 5e-3;
  const auto& s = timed.run.stats;
  std::printf("comparison_bench: %s\n", file.c_str());
  std::printf("  %zu dampers x %zu cases, %zu pairs (%zu compared rows), rtol %g, best of %d runs\n",
              scenario.rig.dampers.size(), scenario.rig.cases.size(), timed.pairs.size(), rows, rtol, repetitions);
  std::printf("  wall time            %.3f s (one core, whole scenario)\n", best);
  std::printf("  steps                %ld\n", s.steps);
  std::printf("  rhs evaluations      %ld (including finite-difference Jacobians)\n", s.rhs_evaluations);
  std::printf("  jacobian evaluations %ld\n", s.jacobian_evaluations);
  std::printf("  hydraulic            %.4f s per damper-case (%zu damper-cases)\n", hydraulic_per_case, hydraulic_cases);
  std::printf("  Maxwell              %.4f s per damper-case (%zu damper-cases)\n", maxwell_per_case, maxwell_cases);
  std::printf("  cost ratio hydraulic / Maxwell: %.1f\n", hydraulic_per_case / maxwell_per_case);
  std::printf("  reference rtol 1e-9: %ld steps, %ld rhs evaluations\n", reference.run.stats.steps,
              reference.run.stats.rhs_evaluations);
  std::printf("  accuracy gate: worst change of a relative error %.3g percentage points (%s), limit 0.5: %s\n",
              worst * 100.0, worst_where.c_str(), pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}

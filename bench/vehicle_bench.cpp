// hs_emu, 20 s at 300 km/h on tangent track with ERRI B176 low-level
// irregularities (seed 1, deterministic amplitudes, the 300 km/h band), per
// yaw-damper variant: simulated seconds per wall second, CVODE steps, RHS and
// Jacobian evaluations (the RHS count includes the grouped difference Jacobian's),
// error-test and nonlinear-convergence failures at rtol 1e-5 (Adams for the Maxwell variants,
// BDF for the hydraulic one), and the accuracy gate: rms ΣY per wheelset and rms yaw-damper
// force within 1 % of an rtol-1e-8 BDF run.
// Targets: >= 20 simulated s per wall s with the hydraulic dampers, >= 50 with Maxwell.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/kinds/time_domain/time_domain_runner.hpp"
#include "track/band.hpp"
#include "track/generate.hpp"
#include "track/psd.hpp"
#include "wheelrail/contact_table_store.hpp"

using namespace raildyn;

namespace {

double rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

/// Every ΣY and yaw-damper force channel, in channel order.
std::vector<const time_domain::Channel*> gate_channels(const time_domain::TimeDomainResult& r) {
  std::vector<const time_domain::Channel*> out;
  for (const time_domain::Channel& c : r.channels)
    if (c.path.ends_with("/sum_y") || (c.path.find("yaw_damper") != std::string::npos && c.path.ends_with("/force")))
      out.push_back(&c);
  return out;
}

/// rms(x − x_ref) / rms(x_ref): the time histories' own difference, sample by sample
/// (both runs output at the same instants), stricter than comparing the two rms values.
double history_difference(const std::vector<double>& x, const std::vector<double>& x_ref) {
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d[i] = x[i] - x_ref[i];
  return rms(d) / rms(x_ref);
}

}  // namespace

// Arguments: the variants to run (default all three); `--no-reference` skips the rtol-1e-8
// runs and the gate, for profiling only (`perf record bench/vehicle_bench hydraulic --no-reference`).
int main(int argc, char** argv) {
  std::vector<std::string> variants;
  bool reference = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-reference")
      reference = false;
    else if (a == "hydraulic" || a == "maxwell_equivalent" || a == "maxwell_fitted")
      variants.push_back(a);
    else {
      std::fprintf(stderr, "vehicle_bench: unknown argument '%s' (expected hydraulic, maxwell_equivalent, "
                   "maxwell_fitted or --no-reference)\n", a.c_str());
      return 2;
    }
  }
  if (variants.empty()) variants = {"hydraulic", "maxwell_equivalent", "maxwell_fitted"};
  const double V = 300.0 / 3.6, duration = 20.0;
  track::GenerationOptions g;
  g.length = 2200.0;
  g.band = track::default_band(V);
  const auto irregularity =
      std::make_shared<const track::Irregularity>(track::generate(track::Psd::named("erri_low"), g).irregularity);
  vehicle::ContactTableStore tables;  // one build of the 2-D tables for every variant and run, as in a scenario
  bool ok = true;
  double hydraulic_cost = 0.0, maxwell_cost = 0.0;
  for (const std::string& variant : variants) {
    time_domain::TimeDomainScenario s;
    s.vehicle = input::load_vehicle_file(std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/vehicles/hs_emu.yaml",
                                         {{"yaw_damper", variant}});
    s.vehicle.options.gauge_tables = true;  // the ERRI spectrum has a gauge channel
    s.vehicle_name = variant;
    s.irregularity = irregularity;
    s.speed = {V, 0.0, 100.0};
    s.duration = duration;
    s.sample_rate = 200.0;
    time_domain::TimeDomainResult results[2];
    for (int k = 0; k < (reference ? 2 : 1); ++k) {
      s.solver.relative_tolerance = k == 0 ? 1e-5 : 1e-8;
      // The Maxwell variants have no stiff mode at 300 km/h (fastest eigenvalues -19 ± 261i
      // and -2 ± 182i 1/s, the bogies' longitudinal modes on the primary and series springs,
      // against steps of 0.1-1 ms set by accuracy): Adams, no Jacobian. The hydraulic damper's
      // oil compressibility is stiff: BDF. The reference run is BDF for every variant, so the
      // gate compares two different methods.
      s.solver.method = k == 0 && variant != "hydraulic" ? sim::IntegrationMethod::adams : sim::IntegrationMethod::bdf;
      time_domain::TimeDomainResult& r = results[k];
      r = time_domain::run_time_domain(s, tables);
      if (r.failure) {
        std::printf("%s rtol %g: solver failure at t = %g s, %s: %s\n", variant.c_str(), s.solver.relative_tolerance,
                    r.failure->time, r.failure->state.c_str(), r.failure->reason.c_str());
        return 1;
      }
      std::printf(
          "%-19s %s rtol %.0e: %7.2f simulated s per wall s (%.3f s wall), %ld steps, %ld RHS, %ld Jacobians, "
          "%ld error-test and %ld convergence failures, %ld iterations, %ld linear setups, %ld damper-only RHS\n",
          variant.c_str(), s.solver.method == sim::IntegrationMethod::adams ? "adams" : "bdf  ",
          s.solver.relative_tolerance, duration / r.wall_time, r.wall_time, r.stats.steps,
          r.stats.rhs_evaluations, r.stats.jacobian_evaluations, r.stats.error_test_failures,
          r.stats.nonlinear_convergence_failures, r.stats.nonlinear_iterations, r.stats.linear_setups,
          r.stats.local_rhs_evaluations);
      if (k == 0) (variant == "hydraulic" ? hydraulic_cost : maxwell_cost) = r.wall_time;
    }
    if (!reference) continue;
    const auto run = gate_channels(results[0]), ref = gate_channels(results[1]);
    double worst = 0.0, worst_history = 0.0;
    for (std::size_t i = 0; i < run.size(); ++i) {
      worst = std::max(worst, std::abs(rms(run[i]->values) / rms(ref[i]->values) - 1.0));
      worst_history = std::max(worst_history, history_difference(run[i]->values, ref[i]->values));
    }
    std::printf("  accuracy gate: worst rms difference (sum_y per wheelset, yaw-damper forces) %.3f %% (limit 1 %%); "
                "time histories: worst rms(x - x_ref) / rms(x_ref) %.2f %%\n",
                100 * worst, 100 * worst_history);
    ok = ok && worst <= 0.01;
  }
  if (hydraulic_cost > 0.0 && maxwell_cost > 0.0)
    std::printf("hydraulic / maxwell_fitted wall-time ratio at rtol 1e-5: %.2f\n", hydraulic_cost / maxwell_cost);
  return ok ? 0 : 1;
}

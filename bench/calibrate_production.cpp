// Calibration of the `production` hydraulic yaw damper to the vehicle's
// yaw-damper target (docs/theory/vehicle.md#yaw-damper-target, docs/theory/damper.md#parameter-sets): peak
// force of a ±5 mm sine test at v̂ = 0.005, 0.01, 0.016, 0.05, 0.1 m/s against
// F(v̂) = 750 kN·s/m · v̂ up to 12 kN at 0.016 m/s, then 40 kN·s/m.
//
// Method: the fixed parts (paper geometry, fluid, reservoir, friction, end
// joints, the rebound and base relief valves' full-open diameters) come from the
// damper file; eleven orifice, bleed and valve parameters start from the hand estimates below
// (or, with --resume, from the file's values) and
// are refined by a Nelder–Mead search on their logarithms against the
// simulated rig (the same tests as `characterize_production.yaml`'s F–v part).
// Cost: Σ (error / tolerance)^p over both strokes and the five velocities, the
// rebound–compression difference over its 10 % tolerance, and penalties for a
// rebound chamber falling below P_sat in compression (air release: fluid
// shortage on the next rebound) and a chamber above 10 MPa (outside the
// orifice-working stage). Three stages, each a fresh simplex from the previous
// result: p = 2 (least squares), then p = 4 twice (close to minimax, so the
// worst point is pushed inside its tolerance). Prints the values written into
// production.yaml.
// Usage: calibrate_production [damper.yaml] [max evaluations per stage] [--resume]

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "damper/hydraulic_damper.hpp"
#include "scenarios/input/damper_loader.hpp"
#include "scenarios/kinds/damper_characterization/characterization_runner.hpp"

namespace {

using raildyn::damper::HydraulicDamperParams;
constexpr std::size_t kParameters = 11;
using Vector = std::array<double, kParameters>;

/// Target peak force [N] at the nominal peak velocity v̂ [m/s] (docs/theory/vehicle.md#yaw-damper-target).
double target_force(double v) { return v <= 0.016 ? 750e3 * v : 12e3 + 40e3 * (v - 0.016); }

const std::vector<double> kVelocities{0.005, 0.01, 0.016, 0.05, 0.1};   // [m/s]
const std::vector<double> kTolerances{0.25, 0.10, 0.10, 0.10, 0.10};    // [-]

const char* kNames[kParameters] = {"leakage.gap [m]",
                                   "relief.piston_rebound.cracking_force [N]",
                                   "relief.piston_rebound.full_open_pressure_rise [Pa]",
                                   "piston_compression_bleed.diameter [m]",
                                   "orifice3.diameter [m]",
                                   "relief.base_compression.cracking_pressure_difference [Pa]",
                                   "relief.base_compression.full_open_pressure_rise [Pa]",
                                   "orifice1.diameter = orifice2.diameter [m]",
                                   "base_bleed.diameter [m]",
                                   "relief.piston_compression.cracking_pressure_difference [Pa]",
                                   "relief.piston_compression.full_open_pressure_rise [Pa]"};

HydraulicDamperParams with(HydraulicDamperParams p, const Vector& x) {
  p.leakage.enabled = true;
  p.leakage.gap = x[0];
  p.relief.piston_rebound.enabled = true;
  p.relief.piston_rebound.cracking_force = x[1];
  p.relief.piston_rebound.cracking_pressure_difference.reset();
  p.relief.piston_rebound.full_open_pressure_rise = x[2];
  p.piston_compression_bleed.enabled = true;
  p.piston_compression_bleed.diameter = x[3];
  p.orifice3.diameter = x[4];
  p.relief.base_compression.enabled = true;
  p.relief.base_compression.cracking_pressure_difference = x[5];
  p.relief.base_compression.full_open_pressure_rise = x[6];
  p.orifice1.diameter = p.orifice2.diameter = x[7];
  p.base_bleed.enabled = true;
  p.base_bleed.diameter = x[8];
  p.relief.piston_compression.enabled = true;
  p.relief.piston_compression.cracking_pressure_difference = x[9];
  p.relief.piston_compression.full_open_pressure_rise = x[10];
  return p;
}

/// Diameter [m] of a capillary of length l [m] with the geometric conductance
/// G μ = π d⁴/(128 l) [m³].
double capillary_diameter(double conductance_times_mu, double length) {
  return std::pow(conductance_times_mu * 128.0 * length / std::numbers::pi, 0.25);
}

/// Hand estimates (the reasoning is in production.yaml's header): every laminar
/// path sized so that, below the knee, F = c1 v in both strokes.
Vector start(const HydraulicDamperParams& p) {
  const auto& g = p.geometry;
  const double a_p = std::numbers::pi * g.piston_diameter * g.piston_diameter / 4.0;
  const double a_a = a_p - std::numbers::pi * g.rod_diameter * g.rod_diameter / 4.0;
  const double a_r = a_p - a_a;
  const double c1 = 750e3;  // [N·s/m]
  const raildyn::damper::Fluid fluid(p.fluid);
  const double mu = p.fluid.liquid_density * fluid.liquid_kinematic_viscosity(p.thermal.temperature);
  // Rebound: the piston gap passes A_a v at ΔP = F/A_a = c1 v/A_a, so G = A_a²/c1 = π D_p h³/(12 μ W_p).
  const double gap = std::cbrt(a_a * a_a / c1 * 12.0 * mu * g.piston_width / (std::numbers::pi * g.piston_diameter));
  // Compression, rebound chamber near the reservoir pressure: F = ΔP_piston A_p, so the
  // piston passes A_a v at ΔP = c1 v/A_p: G_gap + G_bleed = A_a A_p/c1, the bleed adds A_a A_r/c1.
  const double piston_bleed = capillary_diameter(a_a * a_r / c1 * mu, p.piston_compression_bleed.length);
  // The base passes A_r v at the same ΔP (so P_reb stays at P_res): G_base = A_r A_p/c1.
  const double base_bleed = capillary_diameter(a_r * a_p / c1 * mu, p.base_bleed.length);
  // Knee: 12 kN; in compression ΔP = 12 kN/A_p at both the piston and the base valves.
  const double knee = 12e3 / a_p;
  return {gap, 12e3, 80e5, piston_bleed, 0.2e-3, knee, 40e5, 0.18e-3, base_bleed, knee, 80e5};
}

/// The values a damper file already holds (a previous calibration), for a restart.
Vector from_file(const HydraulicDamperParams& p, const Vector& hand) {
  const auto& r = p.relief;
  return {p.leakage.gap,
          r.piston_rebound.cracking_force,
          r.piston_rebound.full_open_pressure_rise,
          p.piston_compression_bleed.enabled ? p.piston_compression_bleed.diameter : hand[3],
          p.orifice3.diameter,
          r.base_compression.cracking_pressure_difference.value_or(hand[5]),
          r.base_compression.full_open_pressure_rise,
          p.orifice1.diameter,
          p.base_bleed.enabled ? p.base_bleed.diameter : hand[8],
          r.piston_compression.cracking_pressure_difference.value_or(hand[9]),
          r.piston_compression.full_open_pressure_rise};
}

struct Evaluation {
  double cost = 1e30;
  std::vector<double> rebound, compression, min_rebound_pressure, max_pressure;
};

Evaluation evaluate(const HydraulicDamperParams& params, double power) {
  Evaluation e;
  raildyn::characterization::TestPlan plan;
  plan.peak_velocities = kVelocities;
  plan.dynamic_amplitudes.clear();
  plan.frequencies.clear();
  raildyn::rig::RigSolverSettings solver;
  try {
    const raildyn::damper::HydraulicDamper damper(params);
    const auto r = raildyn::characterization::characterize(damper, "production", plan, solver);
    if (r.failure) return e;
    double cost = 0.0;
    for (std::size_t i = 0; i < kVelocities.size(); ++i) {
      const auto& pt = r.characteristic[i];
      const auto& s = *r.tests[i].summary;
      const double target = target_force(kVelocities[i]);
      e.rebound.push_back(pt.rebound_force);
      e.compression.push_back(pt.compression_force);
      e.min_rebound_pressure.push_back(s.min_pressure_rebound);
      e.max_pressure.push_back(s.max_pressure);
      const double er = (pt.rebound_force - target) / target / kTolerances[i];
      const double ec = (pt.compression_force - target) / target / kTolerances[i];
      const double eq = (pt.rebound_force - pt.compression_force) / (0.5 * (pt.rebound_force + pt.compression_force)) / 0.1;
      const double cavitation = std::max(0.0, (params.fluid.saturation_pressure - s.min_pressure_rebound) / 0.1e5);
      const double overpressure = std::max(0.0, (s.max_pressure - 10e6) / 1e6);
      for (const double term : {er, ec, eq, cavitation, overpressure}) cost += std::pow(std::abs(term), power);
    }
    e.cost = cost;
  } catch (const std::exception&) {
    // a parameter set the model rejects: the search steps away from it
  }
  return e;
}

double cost_of(const HydraulicDamperParams& base, const Vector& log_x, double power) {
  Vector x;
  for (std::size_t i = 0; i < kParameters; ++i) x[i] = std::exp(log_x[i]);
  return evaluate(with(base, x), power).cost;
}

/// Nelder–Mead on log-parameters with the standard coefficients (1, 2, 0.5, 0.5).
Vector nelder_mead(const HydraulicDamperParams& base, Vector x0, double power, int max_evaluations) {
  std::vector<Vector> simplex(kParameters + 1, x0);
  std::vector<double> f(kParameters + 1);
  for (std::size_t i = 0; i < kParameters; ++i) simplex[i + 1][i] += 0.15;  // ±16 % first steps
  int evaluations = 0;
  for (std::size_t i = 0; i <= kParameters; ++i, ++evaluations) f[i] = cost_of(base, simplex[i], power);
  while (evaluations < max_evaluations) {
    std::vector<std::size_t> order(kParameters + 1);
    for (std::size_t i = 0; i <= kParameters; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[kParameters - 1];
    if (f[worst] - f[best] < 1e-4 * (1.0 + f[best])) break;
    Vector centroid{};
    for (std::size_t i : order)
      if (i != worst)
        for (std::size_t k = 0; k < kParameters; ++k) centroid[k] += simplex[i][k] / kParameters;
    auto along = [&](double t) {
      Vector p;
      for (std::size_t k = 0; k < kParameters; ++k) p[k] = centroid[k] + t * (simplex[worst][k] - centroid[k]);
      return p;
    };
    const Vector reflected = along(-1.0);
    const double fr = cost_of(base, reflected, power);
    ++evaluations;
    if (fr < f[best]) {
      const Vector expanded = along(-2.0);
      const double fe = cost_of(base, expanded, power);
      ++evaluations;
      if (fe < fr) simplex[worst] = expanded, f[worst] = fe;
      else simplex[worst] = reflected, f[worst] = fr;
    } else if (fr < f[second]) {
      simplex[worst] = reflected, f[worst] = fr;
    } else {
      const Vector contracted = along(fr < f[worst] ? -0.5 : 0.5);
      const double fc = cost_of(base, contracted, power);
      ++evaluations;
      if (fc < std::min(fr, f[worst])) {
        simplex[worst] = contracted, f[worst] = fc;
      } else {
        for (std::size_t i = 0; i <= kParameters; ++i) {
          if (i == best) continue;
          for (std::size_t k = 0; k < kParameters; ++k) simplex[i][k] = 0.5 * (simplex[i][k] + simplex[best][k]);
          f[i] = cost_of(base, simplex[i], power);
          ++evaluations;
        }
      }
    }
    if (evaluations % 50 < 3) std::fprintf(stderr, "  p = %g: %d evaluations, best cost %.4g\n", power, evaluations, f[best]);
  }
  return simplex[static_cast<std::size_t>(std::min_element(f.begin(), f.end()) - f.begin())];
}

void print(const char* title, const HydraulicDamperParams& params, const Vector& x) {
  const Evaluation e = evaluate(params, 2.0);
  std::printf("%s (cost %.4g)\n", title, e.cost);
  for (std::size_t i = 0; i < kParameters; ++i) std::printf("  %-62s %.6g\n", kNames[i], x[i]);
  std::printf("  %8s %10s %10s %10s %8s %8s %10s %10s\n", "v m/s", "target N", "reb N", "com N", "reb %", "com %",
              "minPreb", "maxP MPa");
  for (std::size_t i = 0; i < e.rebound.size(); ++i) {
    const double t = target_force(kVelocities[i]);
    std::printf("  %8.3f %10.1f %10.1f %10.1f %8.2f %8.2f %10.3f %10.3f\n", kVelocities[i], t, e.rebound[i],
                e.compression[i], 100.0 * (e.rebound[i] / t - 1.0), 100.0 * (e.compression[i] / t - 1.0),
                e.min_rebound_pressure[i] / 1e5, e.max_pressure[i] / 1e6);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : RAILDYN_SOURCE_DIR "/scenarios/data/dampers/production.yaml";
  const int max_evaluations = argc > 2 ? std::max(10, std::atoi(argv[2])) : 500;  // per stage
  const auto loaded = raildyn::input::load_damper_file(file);
  const auto base = std::get<HydraulicDamperParams>(loaded.params);
  // `--resume` starts from the file's values (a previous calibration) instead of the hand estimate.
  const bool resume = argc > 3 && std::string(argv[3]) == "--resume";
  const Vector hand = start(base);
  const Vector x0 = resume ? from_file(base, hand) : hand;
  print(resume ? "start (the file's values)" : "hand estimate", with(base, x0), x0);
  Vector log_x;
  for (std::size_t i = 0; i < kParameters; ++i) log_x[i] = std::log(x0[i]);
  for (const double power : {2.0, 4.0, 4.0}) log_x = nelder_mead(base, log_x, power, max_evaluations);
  const Vector& best_log = log_x;
  Vector best;
  for (std::size_t i = 0; i < kParameters; ++i) best[i] = std::exp(best_log[i]);
  print("calibrated", with(base, best), best);
  return 0;
}

// The Maxwell damper element on the simulated test bench (CVODE): the
// analytic complex stiffness of a linear element against the rig's first
// harmonic, the k_s → ∞ limit, and the energy balance the rig summary uses.

#include "damper/maxwell_damper.hpp"
#include "scenarios/kinds/damper_rig/rig_simulation.hpp"
#include "scenarios/kinds/damper_rig/rig_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

namespace raildyn::rig {
namespace {

using damper::DashpotLawKind;
using damper::MaxwellDamper;
using damper::MaxwellDamperParams;

constexpr int kSamplesPerCycle = 400;

struct SineRun {
  RigCaseResult result;
  EvaluationWindow window;
  std::vector<std::string> signal_names;
};

// A sine test x = X sin(2π f t) over `cycles` periods, the last one evaluated.
SineRun run_sine(const MaxwellDamper& element, double amplitude, double frequency, int cycles, double rtol) {
  const SineMotion motion(amplitude, frequency, cycles);
  std::vector<double> times;
  const int samples = cycles * kSamplesPerCycle;
  for (int k = 0; k <= samples; ++k) times.push_back(motion.duration() * k / samples);
  RigSolverSettings settings;
  settings.relative_tolerance = rtol;
  SineRun run{simulate_rig_case(element, motion, times, settings),
              {motion.duration() - 1.0 / frequency, motion.duration(), 1.0 / frequency, amplitude},
              {}};
  for (const auto& s : element.signal_info()) run.signal_names.push_back(s.name);
  return run;
}

TEST(MaxwellRig, LinearElementFirstHarmonicIsTheAnalyticComplexStiffness) {
  MaxwellDamperParams p;
  p.law = DashpotLawKind::linear;
  p.damping = 300e3;           // c [N·s/m]
  p.series_stiffness = 10e6;   // k_s [N/m]: τ = c/k_s = 0.03 s, corner 1/(2πτ) = 5.3 Hz
  for (const double k_p : {0.0, 0.5e6}) {
    p.parallel_stiffness = k_p;
    const MaxwellDamper element(p);
    for (const double f : {0.5, 2.0, 5.0, 10.0}) {
      const double omega = 2.0 * std::numbers::pi * f;
      // K* = k_p + k_s c iω / (k_s + c iω): the spring and dashpot in series (docs/theory/damper.md#maxwell-baseline).
      const std::complex<double> ic(0.0, p.damping * omega);
      const std::complex<double> expected = k_p + p.series_stiffness * ic / (p.series_stiffness + ic);
      // Run until the start transient e^(−t/τ) from rest is below 1e-13 before the evaluated
      // cycle: (cycles − 1)/f >= 30 τ = 0.9 s.
      const int cycles = std::max(4, static_cast<int>(std::ceil(0.9 * f)) + 1);
      const SineRun run = run_sine(element, 1e-3, f, cycles, 1e-10);
      ASSERT_FALSE(run.result.failure);
      const CaseSummary s = summarize_case(run.result, run.signal_names, run.window, SummaryLimits{});
      // Tolerance 1e-7 |K*|: the steady response is a pure harmonic, for which the trapezoidal
      // projection on uniform samples over a whole period is exact to round-off, and the
      // transient is below 1e-13; what remains is CVODE's global error at rtol 1e-10
      // (measured up to 1.7e-8 |K*|, 2e-10 at rtol 1e-12; the bound leaves a factor 6).
      EXPECT_NEAR(s.dynamic_stiffness, expected.real(), 1e-7 * std::abs(expected)) << f << " Hz, k_p " << k_p;
      EXPECT_NEAR(s.dynamic_damping * omega, expected.imag(), 1e-7 * std::abs(expected)) << f << " Hz, k_p " << k_p;
    }
  }
}

// The typical element of docs/theory/damper.md#maxwell-baseline: c1 = 300 kN·s/m to F_b = 3 kN (v_b = 0.01 m/s), c2 = 20 kN·s/m.
MaxwellDamperParams typical(double series_stiffness) {
  MaxwellDamperParams p;
  p.law = DashpotLawKind::bilinear;
  p.bilinear = {300e3, 3e3, 20e3, 0.0};
  p.series_stiffness = series_stiffness;
  return p;
}

TEST(MaxwellRig, StiffSeriesSpringReducesToTheDashpot) {
  // ±5 mm at 1 Hz: v̂ = 31 mm/s, past the knee. With u̇ = ẋ − Ḟ/k_s and Ḟ ≈ f′(ẋ) ẍ the force
  // departs from the dashpot's f(ẋ) by f′² |ẍ| / k_s to first order in 1/k_s, largest at the
  // stroke reversals (ẋ = 0, f′ = c1, |ẍ| = X ω², sampled exactly at a quarter period):
  // c1² X ω² / k_s. The next term is relatively −(c1 ω / k_s)² (3.6e-6 at k_s = 1e9 N/m) and
  // CVODE's error at rtol 1e-10 is ~1e-8 of it, so 1e-5 relative holds it: the deviation
  // falls as 1/k_s to zero, the dashpot limit.
  const double X = 5e-3, f = 1.0, omega = 2.0 * std::numbers::pi * f;
  for (const double k_s : {1e9, 1e10, 1e11}) {
    const MaxwellDamper element(typical(k_s));
    const SineRun run = run_sine(element, X, f, 3, 1e-10);
    ASSERT_FALSE(run.result.failure);
    double deviation = 0.0;  // over the last cycle
    for (std::size_t i = run.result.time.size() - kSamplesPerCycle; i < run.result.time.size(); ++i)
      deviation = std::max(deviation, std::abs(run.result.force[i] - element.law().force(run.result.velocity[i])));
    const double first_order = 300e3 * 300e3 * X * omega * omega / k_s;
    EXPECT_NEAR(deviation, first_order, 1e-5 * first_order) << "k_s " << k_s;
  }
}

TEST(MaxwellRig, DissipationPowerBalancesTheLoopWork) {
  // Over a periodic cycle the series spring returns what it stores, so ∮F dx (the loop work)
  // equals ∮F_s u̇ dt (the dashpot's dissipation_power), which the rig reports as its
  // hydraulic_dissipation_per_cycle.
  const MaxwellDamper element(typical(10e6));
  for (const double f : {0.5, 2.0}) {
    const SineRun run = run_sine(element, 5e-3, f, 6, 1e-10);
    ASSERT_FALSE(run.result.failure);
    const CaseSummary s = summarize_case(run.result, run.signal_names, run.window, SummaryLimits{});
    // 1e-4: both integrals are trapezoids on the 400 samples per cycle, O(Δt²) across the slope
    // jumps of the knee (measured 4.1e-5 and 2.7e-5; 3e-6 with 1600 samples per cycle).
    EXPECT_NEAR(s.hydraulic_dissipation_per_cycle, s.dissipated_energy_per_cycle, 1e-4 * s.dissipated_energy_per_cycle);
  }
}

}  // namespace
}  // namespace raildyn::rig

#include "scenarios/kinds/damper_characterization/steady_first_harmonic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "scenarios/kinds/damper_rig/motion.hpp"
#include "scenarios/kinds/damper_rig/rig_simulation.hpp"
#include "scenarios/kinds/damper_rig/rig_summary.hpp"

namespace raildyn::characterization {

namespace {

std::vector<std::string> names_of(const std::vector<damper::SignalInfo>& signals) {
  std::vector<std::string> names;
  for (const auto& s : signals) names.push_back(s.name);
  return names;
}

/// Relative change of k′ and c′ between two results, each against its own size or,
/// below 1e-3 |K*|, against |K*| (a component near zero has no relative change).
double relative_change(const DynamicPoint& before, const DynamicPoint& last) {
  const double omega = 2.0 * std::numbers::pi * last.frequency;
  const double magnitude = std::hypot(last.dynamic_stiffness, omega * last.dynamic_damping);
  const double floor = 1e-3 * magnitude;
  const double dk = std::abs(last.dynamic_stiffness - before.dynamic_stiffness) /
                    std::max(std::abs(last.dynamic_stiffness), floor);
  const double dc = omega * std::abs(last.dynamic_damping - before.dynamic_damping) /
                    std::max(omega * std::abs(last.dynamic_damping), floor);
  return std::max(dk, dc);
}

/// The first harmonic of the last period of a sine test of `cycles` periods.
DynamicPoint last_period(const damper::ForceElement& element, const std::vector<std::string>& signals,
                         double amplitude, double frequency, int cycles, int samples_per_cycle,
                         const rig::RigSolverSettings& solver) {
  const rig::SineMotion motion(amplitude, frequency, cycles);
  const std::size_t samples = static_cast<std::size_t>(cycles) * static_cast<std::size_t>(samples_per_cycle);
  std::vector<double> times;
  times.reserve(samples + 1);
  for (std::size_t k = 0; k <= samples; ++k)
    times.push_back(motion.duration() * static_cast<double>(k) / static_cast<double>(samples));
  const rig::RigCaseResult run = rig::simulate_rig_case(element, motion, times, solver);
  if (run.failure)
    throw std::runtime_error(fmt::format("the rig test at {:g} mm, {:g} Hz failed after {:.4g} s: {}", amplitude * 1e3,
                                         frequency, run.failure->time, run.failure->reason));
  const double period = 1.0 / frequency, end = motion.duration();
  const rig::CaseSummary last =
      rig::summarize_case(run, signals, {end - period, end, period, amplitude}, rig::SummaryLimits{});
  return {amplitude, frequency, last.dynamic_stiffness, last.dynamic_damping};
}

}  // namespace

SteadyFirstHarmonic steady_first_harmonic(const damper::ForceElement& element, double amplitude, double frequency,
                                          const rig::RigSolverSettings& solver, const SteadyStateSettings& settings) {
  const std::vector<std::string> signals = names_of(element.signal_info());
  int cycles = std::max(1, std::min(settings.first_cycles, settings.max_cycles));
  DynamicPoint previous =
      last_period(element, signals, amplitude, frequency, cycles, settings.samples_per_cycle, solver);
  if (cycles >= settings.max_cycles) return {previous, cycles, 1.0};
  double change = 1.0;
  while (cycles < settings.max_cycles) {
    cycles = std::min(2 * cycles, settings.max_cycles);
    const DynamicPoint p = last_period(element, signals, amplitude, frequency, cycles, settings.samples_per_cycle, solver);
    change = relative_change(previous, p);
    if (change <= settings.tolerance) return {p, cycles, change};
    previous = p;
  }
  throw std::runtime_error(fmt::format("no periodic steady state at {:g} mm, {:g} Hz: k' and c' still change {:.3g} % "
                                       "between runs of {} and {} periods (tolerance {:.3g} %)",
                                       amplitude * 1e3, frequency, 100.0 * change, cycles / 2, cycles,
                                       100.0 * settings.tolerance));
}

}  // namespace raildyn::characterization

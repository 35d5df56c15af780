#include "scenarios/kinds/damper_rig/rig_simulation.hpp"

#include <algorithm>

namespace raildyn::rig {
namespace {

// The damper's states driven by the rig's prescribed stroke.
class RigSystem final : public sim::FirstOrderSystem {
 public:
  RigSystem(const damper::ForceElement& element, const Motion& motion)
      : element_(element), motion_(motion), info_(element.state_info()) {}

  std::size_t size() const override { return info_.size(); }

  sim::RhsStatus rhs(double t, std::span<const double> y, std::span<double> y_dot) const override {
    const auto out = element_.evaluate(input(t), y, y_dot);
    return out.valid ? sim::RhsStatus::ok : sim::RhsStatus::recoverable;
  }
  std::string state_name(std::size_t i) const override { return "damper/" + info_.at(i).name; }
  std::string domain_error(double t, std::span<const double> y) const override {
    return element_.domain_error(input(t), y);
  }
  damper::StrokeInput input(double t) const { return {t, motion_.displacement(t), motion_.velocity(t)}; }

 private:
  const damper::ForceElement& element_;
  const Motion& motion_;
  std::vector<damper::StateInfo> info_;
};

}  // namespace

RigCaseResult simulate_rig_case(const damper::ForceElement& element, const Motion& motion,
                                const std::vector<double>& output_times, const RigSolverSettings& settings) {
  RigSystem system(element, motion);
  const auto state_info = element.state_info();
  const std::size_t n = state_info.size();
  const std::size_t n_signals = element.signal_info().size();

  std::vector<double> y(n), y_dot(n), signals(n_signals);
  element.initial_state(y);

  sim::IntegratorOptions options;
  options.relative_tolerance = settings.relative_tolerance;
  for (const auto& s : state_info)
    options.absolute_tolerances.push_back(settings.absolute_tolerance_factor * settings.relative_tolerance *
                                          s.typical_magnitude);
  options.max_step = settings.max_step;
  options.max_steps_per_output = settings.max_steps_per_output;

  RigCaseResult result;
  result.signals.assign(n_signals, {});
  result.states.assign(n, {});
  auto record = [&](double t) {
    const auto in = system.input(t);
    const auto out = element.evaluate(in, y, y_dot, signals);
    result.time.push_back(t);
    result.displacement.push_back(in.stroke);
    result.velocity.push_back(in.stroke_rate);
    result.force.push_back(out.force);
    for (std::size_t k = 0; k < n_signals; ++k) result.signals[k].push_back(signals[k]);
    for (std::size_t k = 0; k < n; ++k) result.states[k].push_back(y[k]);
  };

  const double t0 = output_times.empty() ? 0.0 : output_times.front();
  sim::CvodeIntegrator integrator(system, t0, y, options);
  std::vector<double> kinks = motion.kinks();
  std::sort(kinks.begin(), kinks.end());
  auto next_kink = std::upper_bound(kinks.begin(), kinks.end(), t0);
  // Never step past the next kink, nor past the last output (the motion ends there).
  const double t_end = output_times.empty() ? t0 : output_times.back();
  auto stop_at_next = [&] { integrator.set_stop_time(next_kink != kinks.end() ? *next_kink : t_end); };
  stop_at_next();

  record(t0);
  try {
    for (std::size_t i = 1; i < output_times.size(); ++i) {
      const double t_out = output_times[i];
      // Stop at each kink of the input before passing it, and restart there.
      while (next_kink != kinks.end() && *next_kink <= t_out) {
        integrator.advance_to(*next_kink, y);
        integrator.reinitialize(*next_kink, y);
        ++next_kink;
        stop_at_next();
      }
      if (integrator.time() < t_out) integrator.advance_to(t_out, y);
      record(t_out);
    }
  } catch (const sim::SolverFailure& failure) {
    result.failure = RigFailure{failure.time(), failure.state(), failure.reason()};
  }
  result.stats = integrator.stats();
  return result;
}

}  // namespace raildyn::rig

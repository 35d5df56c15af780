#include "scenarios/kinds/eigen/speed_analysis.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "vehicle/equilibrium.hpp"

namespace raildyn::eigen {

namespace {

ModalAnalysis analyse_model(const vehicle::VehicleParams& params, double speed, double step_scale,
                            vehicle::ContactTableStore& tables) {
  const vehicle::VehicleModel model(params, {}, tables);
  model.check_speed(speed);
  const vehicle::Operating op{0.0, 0.0, speed};
  const vehicle::EquilibriumResult eq = vehicle::static_equilibrium(model, op, model.initial_state());
  return modal_analysis(model, op, eq.y, step_scale);
}

double hunting_frequency(const ModalAnalysis& m, double speed) {
  if (!m.hunting)
    throw std::runtime_error(fmt::format("equivalent yaw dampers at {:g} m/s: no oscillatory mode gives a frequency", speed));
  return m.modes[*m.hunting].frequency;
}

}  // namespace

bool has_nonlinear_yaw_damper(const vehicle::VehicleParams& params) {
  for (const vehicle::ElementParams& e : params.elements)
    if (const auto* yd = std::get_if<vehicle::LineDamperParams>(&e.params)) {
      const auto* m = std::get_if<damper::MaxwellDamperParams>(&yd->model);
      if (m == nullptr || m->law != damper::DashpotLawKind::linear) return true;
    }
  return false;
}

SpeedAnalysis analyse_speed(const vehicle::VehicleParams& params, double speed, const LinearizationSettings& settings,
                            vehicle::ContactTableStore& tables) {
  const vehicle::VehicleParams small = small_signal_params(params);
  SpeedAnalysis out;
  out.speed = speed;
  out.modal = analyse_model(small, speed, settings.step_scale, tables);
  if (settings.yaw_dampers == YawDamperLinearization::zero_amplitude || !has_nonlinear_yaw_damper(small)) return out;
  // Start from the zero-amplitude linearization's hunting mode, then fit the
  // equivalents at the frequency their own model's hunting mode has.
  double frequency = hunting_frequency(out.modal, speed);
  out.converged = false;
  for (out.iterations = 1; out.iterations <= settings.max_iterations; ++out.iterations) {
    vehicle::VehicleParams equivalent = small;
    out.equivalents = equivalent_yaw_dampers(equivalent, settings.amplitude, frequency);
    out.equivalent_frequency = frequency;
    out.modal = analyse_model(equivalent, speed, settings.step_scale, tables);
    const double next = hunting_frequency(out.modal, speed);
    if (std::abs(next - frequency) <= settings.frequency_tolerance * frequency) {
      out.converged = true;
      break;
    }
    frequency = next;
  }
  if (!out.converged) out.iterations = settings.max_iterations;
  return out;
}

}  // namespace raildyn::eigen

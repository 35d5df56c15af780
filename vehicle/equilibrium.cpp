#include "vehicle/equilibrium.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>


namespace raildyn::vehicle {

namespace {

/// An element with a conserved fluid mass (a hydraulic damper), whose states are
/// eliminated: set at rest for the current stroke.
struct RestDamper {
  std::size_t element;
  double mass;  ///< fluid mass to keep [kg]
};

}  // namespace

EquilibriumResult static_equilibrium(const VehicleModel& model, const Operating& op, std::span<const double> y0,
                                     const EquilibriumOptions& options) {
  const std::size_t nq = model.num_q();
  std::vector<double> y(y0.begin(), y0.end());
  std::fill(y.begin() + static_cast<std::ptrdiff_t>(nq), y.begin() + static_cast<std::ptrdiff_t>(2 * nq), 0.0);
  Workspace ws = model.make_workspace();
  std::vector<double> y_dot(model.size());

  // The elements with a conserved fluid mass (hydraulic dampers) and their masses in y0;
  // every other state is a Newton unknown.
  model.rhs(op, y, y_dot, ws);  // element strokes of y0 (computed even where a state is invalid)
  std::vector<RestDamper> rest;
  std::vector<std::size_t> unknowns;  // indices into y
  for (std::size_t i = 0; i < nq; ++i) unknowns.push_back(i);
  for (std::size_t e = 0; e < model.elements().size(); ++e) {
    const StateBlock& blk = model.element_blocks()[e];
    const std::optional<double> mass = model.element(e).conserved_fluid_mass(
        std::span<const double>(y).subspan(blk.z_begin, blk.z_count), ws.elements[e].stroke);
    if (mass) {
      rest.push_back({e, *mass});
      continue;
    }
    for (std::size_t k = 0; k < blk.z_count; ++k) unknowns.push_back(blk.z_begin + k);
  }
  const std::size_t n = unknowns.size();
  std::vector<double> scale(n);
  for (std::size_t k = 0; k < n; ++k) scale[k] = model.state_info(unknowns[k]).typical_magnitude;

  // Residual: v̇ of the bodies and ż of the remaining element states, with the
  // hydraulic dampers at rest at the strokes of the current q.
  auto residual = [&](Eigen::VectorXd& r) {
    if (!rest.empty()) {
      model.rhs(op, y, y_dot, ws);
      for (const RestDamper& d : rest) {
        const StateBlock& blk = model.element_blocks()[d.element];
        model.element(d.element).rest_state(ws.elements[d.element].stroke, d.mass,
                                            std::span<double>(y).subspan(blk.z_begin, blk.z_count));
      }
    }
    if (!model.rhs(op, y, y_dot, ws)) throw std::runtime_error("static equilibrium: " + model.domain_error(op, y));
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = unknowns[k];
      r[static_cast<Eigen::Index>(k)] = y_dot[i < nq ? nq + i : i];
    }
  };

  EquilibriumResult result;
  Eigen::VectorXd r(static_cast<Eigen::Index>(n)), r1(static_cast<Eigen::Index>(n));
  Eigen::MatrixXd jac(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (int it = 1; it <= options.max_iterations; ++it) {
    residual(r);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = unknowns[k];
      const double saved = y[i], h = 1e-6 * scale[k];
      y[i] = saved + h;
      residual(r1);
      y[i] = saved;
      jac.col(static_cast<Eigen::Index>(k)) = (r1 - r) / h;
    }
    const Eigen::VectorXd step = jac.colPivHouseholderQr().solve(-r);
    // Converged on the body coordinates' steps; the element states only need ż small
    // (a Maxwell dashpot's knee has no derivative there, so their steps need not shrink).
    double worst = 0.0, worst_rate = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      y[unknowns[k]] += step[static_cast<Eigen::Index>(k)];
      if (k < nq) worst = std::max(worst, std::abs(step[static_cast<Eigen::Index>(k)]) / scale[k]);
      else worst_rate = std::max(worst_rate, std::abs(r[static_cast<Eigen::Index>(k)]) / scale[k]);
    }
    result.iterations = it;
    if (worst < options.step_tolerance && worst_rate < options.rate_tolerance) {
      residual(r);  // also sets the hydraulic dampers at rest for the final q
      result.residual_norm = r.head(static_cast<Eigen::Index>(nq)).lpNorm<Eigen::Infinity>();
      result.y = y;
      return result;
    }
  }
  throw std::runtime_error("static equilibrium: Newton did not converge in " + std::to_string(options.max_iterations) +
                           " iterations");
}

}  // namespace raildyn::vehicle

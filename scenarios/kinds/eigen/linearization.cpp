#include "scenarios/kinds/eigen/linearization.hpp"

#include <optional>
#include <stdexcept>

namespace raildyn::eigen {

double relative_step(bool body_coordinate, damper::StateKind kind) {
  if (body_coordinate) return 1e-5;
  switch (kind) {
    case damper::StateKind::position:
    case damper::StateKind::velocity: return 1e-8;
    case damper::StateKind::fluid_mass:
    case damper::StateKind::pressure:
    case damper::StateKind::gas_volume:
    case damper::StateKind::force:
    case damper::StateKind::temperature: return 1e-6;
  }
  return 1e-6;
}

double difference_step(const vehicle::VehicleModel& model, std::size_t i) {
  const damper::StateInfo info = model.state_info(i);
  return relative_step(i < model.z_offset(), info.kind) * info.typical_magnitude;
}

Eigen::MatrixXd jacobian(const vehicle::VehicleModel& model, const vehicle::Operating& op,
                         const std::vector<double>& y0, double step_scale) {
  const std::size_t n = model.size();
  Eigen::MatrixXd j(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  vehicle::Workspace ws = model.make_workspace();
  std::vector<double> y = y0, fp(n), fm(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = step_scale * difference_step(model, k);
    y[k] = y0[k] + h;
    if (!model.rhs(op, y, fp, ws)) throw std::runtime_error("linearization: " + model.domain_error(op, y));
    y[k] = y0[k] - h;
    if (!model.rhs(op, y, fm, ws)) throw std::runtime_error("linearization: " + model.domain_error(op, y));
    y[k] = y0[k];
    for (std::size_t r = 0; r < n; ++r)
      j(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = (fp[r] - fm[r]) / (2.0 * h);
  }
  return j;
}

ConservedQuantities conserved_quantities(const vehicle::VehicleModel& model, const vehicle::Operating& op,
                                         const std::vector<double>& y0) {
  const std::size_t n = model.size();
  vehicle::Workspace ws = model.make_workspace();
  std::vector<double> y = y0, y_dot(n);
  auto mass_of = [&](std::size_t element) {  // the element's conserved fluid mass at y, if it has one
    const vehicle::StateBlock& blk = model.element_blocks()[element];
    return model.element(element).conserved_fluid_mass(std::span<const double>(y).subspan(blk.z_begin, blk.z_count),
                                                       ws.elements[element].stroke);
  };
  std::vector<std::size_t> masses;  // elements with a conserved fluid mass
  ConservedQuantities out;
  for (std::size_t e = 0; e < model.elements().size(); ++e) {
    if (!mass_of(e)) continue;  // whether there is one does not depend on the states
    masses.push_back(e);
    out.names.push_back(model.elements()[e].name + "/fluid_mass");
  }
  out.gradient = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(masses.size()));
  if (masses.empty()) return out;
  auto mass_at = [&](std::size_t element) { return *mass_of(element); };
  std::vector<double> plus(masses.size());
  for (std::size_t k = 0; k < n; ++k) {
    const double h = difference_step(model, k);
    y[k] = y0[k] + h;
    model.rhs(op, y, y_dot, ws);  // for the strokes only
    for (std::size_t c = 0; c < masses.size(); ++c) plus[c] = mass_at(masses[c]);
    y[k] = y0[k] - h;
    model.rhs(op, y, y_dot, ws);
    for (std::size_t c = 0; c < masses.size(); ++c)
      out.gradient(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) =
          (plus[c] - mass_at(masses[c])) / (2.0 * h);
    y[k] = y0[k];
  }
  return out;
}

}  // namespace raildyn::eigen

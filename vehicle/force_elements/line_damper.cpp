#include "vehicle/force_elements/line_damper.hpp"

#include <stdexcept>

#include "damper/hydraulic_damper.hpp"
#include "damper/maxwell_damper.hpp"

namespace raildyn::vehicle {

namespace {
std::unique_ptr<damper::ForceElement> make_model(const DamperModelParams& p) {
  if (const auto* h = std::get_if<damper::HydraulicDamperParams>(&p)) return std::make_unique<damper::HydraulicDamper>(*h);
  return std::make_unique<damper::MaxwellDamper>(std::get<damper::MaxwellDamperParams>(p));
}
}  // namespace

LineDamper::LineDamper(const LineDamperParams& params, const Eigen::Vector3d& line_ij)
    : model_(make_model(params.model)) {
  const double length = line_ij.norm();
  if (!(length > 1e-6))
    throw std::invalid_argument("line damper end points coincide (length " + std::to_string(length) +
                                " m): the line of action is undefined");
  axis_ = line_ij / length;
}

damper::StrokeInput LineDamper::stroke(double t, const PointMotion& i, const PointMotion& j) const {
  return {t, axis_.dot(j.displacement - i.displacement), axis_.dot(j.velocity - i.velocity)};
}

void LineDamper::evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                         std::span<double> z_dot, ElementLoad& l) const {
  const damper::StrokeInput in = stroke(t, i, j);
  const damper::ElementOutput out = model_->evaluate(in, z, z_dot);
  l.stroke = in.stroke;
  l.stroke_rate = in.stroke_rate;
  l.force = out.force;
  l.force_j = -out.force * axis_;
  l.force_i = out.force * axis_;
  l.moment_i.setZero();  // along the line through both markers: no couples
  l.moment_j.setZero();
  l.power = out.force * in.stroke_rate;
  l.valid = out.valid;
}

std::string LineDamper::domain_error(double t, const PointMotion& i, const PointMotion& j,
                                    std::span<const double> z) const {
  return model_->domain_error(stroke(t, i, j), z);
}

}  // namespace raildyn::vehicle

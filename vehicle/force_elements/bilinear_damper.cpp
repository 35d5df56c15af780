#include "vehicle/force_elements/bilinear_damper.hpp"

#include <cmath>

namespace raildyn::vehicle {

double BilinearDamper::law(double v) const {
  const double a = std::abs(v);
  if (a <= p_.knee_velocity) return p_.low_speed_damping * v;
  const double f = p_.low_speed_damping * p_.knee_velocity + p_.high_speed_damping * (a - p_.knee_velocity);
  return std::copysign(f, v);
}

void BilinearDamper::evaluate(double, const PointMotion& i, const PointMotion& j, std::span<const double>,
                              std::span<double>, ElementLoad& l) const {
  const auto k = static_cast<Eigen::Index>(p_.axis);
  l = ElementLoad{};  // one axis: the other components and the couples are 0
  l.stroke = j.displacement[k] - i.displacement[k];
  l.stroke_rate = j.velocity[k] - i.velocity[k];
  l.force = law(l.stroke_rate);
  l.force_j[k] = -l.force;
  l.force_i[k] = l.force;
  l.power = l.force * l.stroke_rate;
}

}  // namespace raildyn::vehicle

#include "vehicle/force_elements/spring_damper.hpp"

namespace raildyn::vehicle {

void SpringDamper::evaluate(double, const PointMotion& i, const PointMotion& j, std::span<const double>,
                            std::span<double>, ElementLoad& l) const {
  const Eigen::Vector3d du = j.displacement - i.displacement, dv = j.velocity - i.velocity;
  const Eigen::Vector3d dth = j.rotation - i.rotation, dw = j.angular_velocity - i.angular_velocity;
  l.force_j = -(p_.stiffness.cwiseProduct(du) + p_.damping.cwiseProduct(dv));
  l.force_i = -l.force_j;
  l.moment_j = -(p_.rotational_stiffness.cwiseProduct(dth) + p_.rotational_damping.cwiseProduct(dw));
  l.moment_i = -l.moment_j;
  l.force = l.stroke = l.stroke_rate = 0.0;  // multi-axis: no scalar law
  l.power = -(l.force_j.dot(dv) + l.moment_j.dot(dw));
  l.valid = true;
}

}  // namespace raildyn::vehicle

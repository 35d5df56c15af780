#include "wheelrail/creepage.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace raildyn::wheelrail {

Creepages creepages(const WheelsetMotion& m, const ContactPoint& p, Side side) {
  return creepages(m, p, side, std::sin(p.contact_angle), std::cos(p.contact_angle));
}

Creepages creepages(const WheelsetMotion& m, const ContactPoint& p, Side side, double sd, double cd) {
  if (!(m.speed > 0.0)) {
    std::ostringstream o;
    o << "creepages: expected speed > 0 m/s (creepages are undefined at rest), got " << m.speed;
    throw std::invalid_argument(o.str());
  }
  const Eigen::Vector3d omega(m.roll_rate - m.spin * m.yaw, m.spin,
                              m.yaw_rate + m.speed * m.curvature + m.spin * m.roll);
  // The contact lies below the yawed axle: longitudinal offset -ψ times the
  // lateral arm (without it a spurious vertical velocity -Ω ψ b would leak
  // into ξy through sin δ). The further shift of order r ψ tan δ on a coned
  // profile is second order and left out.
  const double lateral_arm = p.y - m.y;
  const Eigen::Vector3d arm(-m.yaw * lateral_arm, lateral_arm, p.z - m.axle_height);
  const Eigen::Vector3d v = Eigen::Vector3d(m.speed + m.x_dot, m.y_dot, m.z_dot) + omega.cross(arm);
  // Normal tilted toward the track centre: -y for the left wheel, +y for the right.
  const double toward_centre = (side == Side::left) ? -1.0 : 1.0;
  const Eigen::Vector3d n(0.0, toward_centre * sd, cd);
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e2 = n.cross(e1);
  return {v.dot(e1) / m.speed, v.dot(e2) / m.speed, omega.dot(n) / m.speed};
}

}  // namespace raildyn::wheelrail

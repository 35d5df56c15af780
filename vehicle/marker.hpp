#pragma once
// Named points fixed on a body (or on the track) and their small-rotation
// kinematics, to second order in the rotation θ = (φ, χ, ψ) (ω = θ̇, axes of T):
// a point at arm r = p_TM − p_TB moves by
//   u_M = u_B + θ × r + ½ θ × (θ × r),
//   v_M = v_B + ω × r + ½ (ω × (θ × r) + θ × (ω × r)),
// and a force F at the marker loads the body with F and the moment
//   M = r × F + ½ (θ × r) × F + ½ r × (F × θ),
// the exact transpose of the velocity map (so F·v_M = F·v_B + M·ω: virtual work
// and power are consistent). The second-order terms carry the geometric
// stiffness of the suspension preloads: a body hanging on springs below its CG
// feels the destabilizing moment m g h φ.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace raildyn::vehicle {

/// Name of the pseudo-body the track markers are fixed to (never moves).
inline constexpr const char* kTrackBody = "track";

struct MarkerParams {
  std::string name;                   ///< unique
  std::string body;                   ///< a body name, or "track"
  Eigen::Vector3d position{0, 0, 0};  ///< p_TM: nominal position in T [m], z above the rail-top plane
};

/// Motion of a body, or of a marker on it, relative to its nominal pose, axes of T.
struct PointMotion {
  Eigen::Vector3d displacement{0, 0, 0};  ///< [m]
  Eigen::Vector3d velocity{0, 0, 0};      ///< [m/s]
  Eigen::Vector3d rotation{0, 0, 0};      ///< (φ, χ, ψ) of the body [rad]
  Eigen::Vector3d angular_velocity{0, 0, 0};  ///< [rad/s]
};

/// The motion of the point at arm r = p_TM − p_TB [m] of a body moving as `body`.
/// The double cross products are expanded (a × (b × c) = b (a·c) − c (a·b)): two
/// cross products and four dot products instead of five cross products, in every
/// right-hand side for every loaded marker. Built in place (not a copy of `body`
/// then updated), so the result goes straight to the caller's storage.
inline PointMotion point_motion(const PointMotion& body, const Eigen::Vector3d& arm) {
  const Eigen::Vector3d& th = body.rotation;
  const Eigen::Vector3d& om = body.angular_velocity;
  const double th_r = th.dot(arm), om_r = om.dot(arm);
  return {
      // u_B + θ × r + ½ θ × (θ × r)
      body.displacement + (th.cross(arm) + 0.5 * (th_r * th - th.squaredNorm() * arm)),
      // v_B + ω × r + ½ (ω × (θ × r) + θ × (ω × r))
      body.velocity + (om.cross(arm) + 0.5 * (om_r * th + th_r * om) - om.dot(th) * arm),
      th,
      om,
  };
}

/// Acceleration [m/s²] (axes of T) of the point at arm r [m] of a body moving as
/// `body` with translational acceleration `acceleration` [m/s²] and angular
/// acceleration α = `angular_acceleration` [rad/s²]: the time derivative of
/// point_motion's velocity, a_M = a_B + α × r + ω × (ω × r) + ½ (α × (θ × r) + θ × (α × r)).
/// ω × (ω × r) is the centripetal term; the ½ terms are of the same (second) order
/// and keep a_M consistent with v_M.
inline Eigen::Vector3d point_acceleration(const PointMotion& body, const Eigen::Vector3d& acceleration,
                                          const Eigen::Vector3d& angular_acceleration, const Eigen::Vector3d& arm) {
  const Eigen::Vector3d& th = body.rotation;
  const Eigen::Vector3d& om = body.angular_velocity;
  const Eigen::Vector3d& al = angular_acceleration;
  return acceleration + al.cross(arm) + om.cross(om.cross(arm)) +
         0.5 * (al.cross(th.cross(arm)) + th.cross(al.cross(arm)));
}

/// Moment about the CG [N·m] of a force F [N] at arm r [m] of a body rotated by θ [rad].
/// r × F + ½ ((θ × r) × F + r × (F × θ)), the double cross products expanded as in point_motion.
inline Eigen::Vector3d force_moment(const Eigen::Vector3d& rotation, const Eigen::Vector3d& arm,
                                    const Eigen::Vector3d& force) {
  const double th_r = rotation.dot(arm);
  return arm.cross(force) + 0.5 * (force.dot(rotation) * arm + th_r * force) - arm.dot(force) * rotation;
}

}  // namespace raildyn::vehicle

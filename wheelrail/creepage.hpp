#pragma once
// Creepages at one contact point from the wheelset's rigid-body kinematics.
// Track frame T (x along the track, y left, z up) moving with speed V; the
// wheelset's angular velocity, small angles, is
//   ω = (φ̇ - Ω ψ, Ω, ψ̇ + V κ + Ω φ)
// (spin Ω about the axle, the axle yawed by ψ and rolled by φ, the frame
// turning at V κ in a curve). The wheel material at the contact point p moves
// with v = (V + ẋ, ẏ, ż) + ω × (p - c), c the axle centre, p below the
// yawed axle; the rail is at rest.
//   ξx = v·e1 / V, ξy = v·e2 / V, spin φ_s = ω·n / V,
// with n the rail's outward normal at the contact (into the wheel; tilted
// toward the track centre by δ), e1 = x, e2 = n × e1 (lateral in the contact
// plane, + toward +y). This carries the Δr, δ, roll and curve terms
// (longitudinal ∓ b κ, spin with ψ̇ + V κ) without separate formulas.

#include "wheelrail/contact_geometry.hpp"

namespace raildyn::wheelrail {

struct WheelsetMotion {
  double speed = 0.0;        ///< V of the track frame [m/s] > 0 (creepages are undefined at rest)
  double spin = 0.0;         ///< Ω about +y [rad/s] (nominal V/r0)
  double y = 0.0;            ///< lateral position of the axle centre, track frame [m]
  double axle_height = 0.0;  ///< axle centre above the rail-top plane [m]
  double x_dot = 0.0;        ///< longitudinal velocity relative to the frame [m/s]
  double y_dot = 0.0;        ///< lateral velocity [m/s]
  double z_dot = 0.0;        ///< vertical velocity [m/s]
  double roll = 0.0;         ///< φ [rad], left side up
  double roll_rate = 0.0;    ///< φ̇ [rad/s]
  double yaw = 0.0;          ///< ψ [rad], nose left, relative to the track frame
  double yaw_rate = 0.0;     ///< ψ̇ [rad/s]
  double curvature = 0.0;    ///< κ of the track [1/m], > 0 curving left
};

struct Creepages {
  double longitudinal = 0.0;  ///< ξx [-]
  double lateral = 0.0;       ///< ξy [-]
  double spin = 0.0;          ///< φ_s [1/m], about the rail's outward normal
};

/// Creepages at contact point `p` of the wheel on `side`. Throws
/// std::invalid_argument if speed <= 0.
Creepages creepages(const WheelsetMotion& motion, const ContactPoint& p, Side side);
/// The same with sin δ and cos δ of p.contact_angle given, for a caller that has
/// them already (the vehicle's contact evaluation: one sincos less per point).
Creepages creepages(const WheelsetMotion& motion, const ContactPoint& p, Side side, double sin_delta,
                    double cos_delta);

}  // namespace raildyn::wheelrail

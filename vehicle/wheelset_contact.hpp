#pragma once
// Contact forces on one wheelset, option (b) of docs/theory/vehicle.md#wheel-rail-forces:
// z_w and φ_w kinematic from the contact tables, the wheel normal loads from the
// dynamic vertical and roll equilibrium (m_w z̈_w and I_x φ̈_w included, with
// z̈_w = z' ÿ + z'' ẏ², φ̈_w likewise), solved together with ÿ.
//
// Each wheel's load is shared between its tread and flange points elastically:
// both points approach by the common d, N_p = K_H,p (d − gap_p)^1.5 with K_H,p
// the Hertz stiffness of that point's curvatures (the stated penetration
// stiffness of the flange branch), ΣN_p = N_wheel. The creep forces depend on
// the loads; loads and creep forces are iterated a fixed number of times
// (kLoadIterations), so an evaluation is deterministic, starting from the
// shares at half the wheelset's vertical load per wheel (a guess continuous in
// the state, so the result is too).

#include <array>

#include <Eigen/Core>

#include "vehicle/body.hpp"
#include "wheelrail/contact_tables.hpp"
#include "wheelrail/creep_law.hpp"
#include "wheelrail/creepage.hpp"

namespace raildyn::vehicle {

inline constexpr int kLoadIterations = 2;

/// Wheelset state for one evaluation, axes of T, relative to the nominal pose.
struct WheelsetState {
  double y = 0.0, y_dot = 0.0;      ///< lateral [m], [m/s]
  double yaw = 0.0, yaw_dot = 0.0;  ///< ψ [rad] relative to T, ψ̇ [rad/s]
  double y_rel = 0.0;               ///< y − y_track (lateral position on the rails) [m]
  double gauge_deviation = 0.0;     ///< [m]
  double z = 0.0, z_dot = 0.0;      ///< kinematic vertical [m], [m/s] (track level included)
  double roll = 0.0, roll_dot = 0.0;  ///< kinematic φ [rad], [rad/s] (cross-level included)
  double roll_on_rails = 0.0;         ///< φ relative to the local rails, the table's roll [rad]
  double z_dy = 0.0, roll_dy = 0.0;   ///< ∂z/∂y [-], ∂φ/∂y [rad/m]: coefficients of ÿ in z̈, φ̈
  double z_acc_rest = 0.0, roll_acc_rest = 0.0;  ///< z̈, φ̈ without the ÿ part [m/s²], [rad/s²]
  double axle_height = 0.0;         ///< axle centre above the rail-top plane, table value [m]
  double track_yaw = 0.0;           ///< heading of the local track relative to T (curve: κ x_w) [rad]
};

/// One contact point's result.
struct PointResult {
  double normal_load = 0.0;              ///< N [N] (negative: the wheel would lift)
  wheelrail::Creepages creepage;         ///< ξx, ξy [-], spin [1/m]
  wheelrail::CreepForce creep;           ///< Fx, Fy [N], Mz [N·m] in the contact frame
  double a = 0.0, b = 0.0;               ///< Hertz semi-axes [m]
  double contact_angle = 0.0;            ///< δ used for the force directions [rad]
  Eigen::Vector3d force{0, 0, 0};        ///< rail on wheel, axes of T [N]
  Eigen::Vector3d moment{0, 0, 0};       ///< spin moment Mz n, axes of T [N·m]
  /// Contact point from the wheelset CG, T axes [m]: (−ψ l, l, φ_r l − r) with l the
  /// lateral arm, φ_r the roll on the rails and r the rolling radius (so that the
  /// rolling velocity there is V − Ω r also with `roll_in_rolling_radius: off`).
  Eigen::Vector3d arm{0, 0, 0};
  Eigen::Vector3d velocity{0, 0, 0};     ///< wheelset rigid-body velocity at the point (no V, no Ω) [m/s]
  bool active = false;                   ///< carries load
};

struct WheelResult {
  std::array<PointResult, 2> points;  ///< tread, flange
  double Q = 0.0;         ///< vertical (z of T) contact force on the wheel [N]
  double Y = 0.0;         ///< lateral (y of T) contact force on the wheel [N], + to the left
  /// Y/Q with Y toward the track centre (positive when the rail pushes the
  /// wheel back, as in flange contact on this side) [-].
  double y_over_q = 0.0;
};

struct WheelsetResult {
  std::array<WheelResult, 2> wheels;  ///< left, right
  double sum_y = 0.0;                 ///< ΣY = Y_L + Y_R [N], + left
  double y_acc = 0.0, yaw_acc = 0.0;  ///< ÿ [m/s²], ψ̈ [rad/s²]
  double z_acc = 0.0, roll_acc = 0.0; ///< z̈, φ̈ (kinematic) [m/s²], [rad/s²]
  bool lifted = false;                ///< a wheel's normal load came out negative
};

/// Wheelset mass data and the settings of the contact evaluation.
struct WheelsetContactSetup {
  double mass = 0.0;                  ///< [kg]
  Eigen::Vector3d inertia{0, 0, 0};   ///< Ixx, Iyy, Izz [kg·m²]
  bool contact_angle_in_forces = true;
  bool spin = true;
  bool fixed = false;                 ///< y, ψ held: ÿ = ψ̈ = 0, no creep forces
};

/// Solves the wheelset's accelerations and contact forces. `applied` is the
/// wrench at the CG (F, M in T axes) of everything but contact: suspension,
/// gravity, inertial loads. `speed` V [m/s], `spin_rate` Ω [rad/s], `curvature`
/// κ [1/m]. `law` may be null when `setup.fixed`.
void wheelset_contact(const WheelsetContactSetup& setup, const WheelsetState& state, const ContactSample& sample,
                      const Vector6& applied, double speed, double spin_rate, double curvature,
                      const wheelrail::CreepLaw* law, WheelsetResult& out);

}  // namespace raildyn::vehicle

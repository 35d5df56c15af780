#pragma once
// A body of the vehicle: mass, principal inertia at the centre of mass, nominal
// position in the track frame T, and which of its six small displacements are
// degrees of freedom (docs/theory/vehicle.md#bodies).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace raildyn::vehicle {

/// The six small displacements of a body about its nominal pose in T, in this
/// order: x forward, y left, z up [m]; roll φ about +x (left side up), pitch χ
/// about +y, yaw ψ about +z (nose left) [rad].
enum class Dof : std::size_t { x = 0, y = 1, z = 2, roll = 3, pitch = 4, yaw = 5 };

inline constexpr std::size_t kDofCount = 6;
/// Names used in state names and files: "x", "y", "z", "roll", "pitch", "yaw".
inline constexpr std::array<std::string_view, kDofCount> kDofNames{"x", "y", "z", "roll", "pitch", "yaw"};

/// Rigid bodies have the free DOFs of their mask; a wheelset has y and ψ free
/// (unless the model holds wheelsets fixed) and z, φ kinematic from the contact
/// tables, whatever its mask says.
enum class BodyKind { rigid, wheelset };

using Vector6 = Eigen::Matrix<double, 6, 1>;

struct BodyParams {
  std::string name;                     ///< unique; "track" is reserved for the ground
  BodyKind kind = BodyKind::rigid;
  double mass = 0.0;                    ///< [kg] > 0
  Eigen::Vector3d inertia{0, 0, 0};     ///< Ixx, Iyy, Izz at the CG about T's axes [kg·m²] > 0
  /// p_TB: nominal CG position in T [m]; z above the rail-top plane. For a
  /// wheelset only x is used (y = 0, z = the centred axle height from the tables).
  Eigen::Vector3d position{0, 0, 0};
  /// Free DOFs of a rigid body, indexed by Dof (ignored for wheelsets).
  std::array<bool, kDofCount> free{true, true, true, true, true, true};
};

}  // namespace raildyn::vehicle

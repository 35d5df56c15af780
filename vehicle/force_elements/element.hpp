#pragma once
// The vehicle's force-element interface: an element joins marker i to marker j
// and, from their motions (and its slice of z), returns the loads on both ends
// and ż. Const and stateless between calls, like damper::ForceElement.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "damper/force_element.hpp"
#include "vehicle/marker.hpp"

namespace raildyn::vehicle {

/// Loads of one evaluation, axes of T. Forces act at the markers; the couples
/// are pure moments on the markers' bodies.
struct ElementLoad {
  Eigen::Vector3d force_i{0, 0, 0};   ///< on the body of marker i [N]
  Eigen::Vector3d force_j{0, 0, 0};   ///< on the body of marker j [N]
  Eigen::Vector3d moment_i{0, 0, 0};  ///< couple on the body of marker i [N·m]
  Eigen::Vector3d moment_j{0, 0, 0};  ///< couple on the body of marker j [N·m]
  /// Scalar force of the element's law: axial force (tension > 0) of a damper or
  /// bump stop along its axis, 0 for a multi-axis spring [N].
  double force = 0.0;
  double stroke = 0.0;       ///< elongation along the element's axis from nominal [m] (0 multi-axis)
  double stroke_rate = 0.0;  ///< [m/s]
  /// Power the element absorbs from the bodies [W]: F·v_rel (springs: dU/dt;
  /// dashpots: dissipation; state-carrying dampers: stored plus dissipated).
  double power = 0.0;
  bool valid = true;  ///< false: states outside the element's domain (retry with a smaller step)
};

class Element {
 public:
  virtual ~Element() = default;
  /// Internal states of the element (its slice of z).
  virtual std::vector<damper::StateInfo> state_info() const { return {}; }
  /// Rest values of the states, at the nominal (mid-stroke) position.
  virtual void initial_state(std::span<double> /*z*/) const {}
  /// Loads from the motions of the two markers (axes of T) at time t [s], into `load`,
  /// every field of which it sets (the vehicle evaluates into its workspace: no copy).
  virtual void evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                        std::span<double> z_dot, ElementLoad& load) const = 0;
  /// Why the states are outside the element's domain (empty if they are not).
  virtual std::string domain_error(double /*t*/, const PointMotion& /*i*/, const PointMotion& /*j*/,
                                   std::span<const double> /*z*/) const {
    return {};
  }
  /// The fluid mass [kg] the element's states conserve at its stroke `stroke` [m]
  /// (ElementLoad::stroke); empty when they conserve none
  /// (damper::ForceElement::conserved_fluid_mass).
  virtual std::optional<double> conserved_fluid_mass(std::span<const double> /*z*/, double /*stroke*/) const {
    return std::nullopt;
  }
  /// Sets `z` to the states at rest at stroke `stroke` [m] holding `fluid_mass` [kg]
  /// (damper::ForceElement::rest_state); used only for an element with a conserved
  /// fluid mass. Default: every state 0.
  virtual void rest_state(double /*stroke*/, double /*fluid_mass*/, std::span<double> z) const {
    for (double& v : z) v = 0.0;
  }
};

}  // namespace raildyn::vehicle

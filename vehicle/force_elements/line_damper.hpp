#pragma once
// A damper of `damper/` (hydraulic or Maxwell, with its own states) acting
// along the nominal line from marker i to marker j.

#include <memory>

#include "vehicle/force_elements/element_params.hpp"

namespace raildyn::vehicle {

class LineDamper final : public Element {
 public:
  /// `line_ij` = p_TMj − p_TMi [m], nonzero; throws std::invalid_argument for
  /// invalid damper parameters (the damper's own message).
  LineDamper(const LineDamperParams& params, const Eigen::Vector3d& line_ij);
  std::vector<damper::StateInfo> state_info() const override { return model_->state_info(); }
  void initial_state(std::span<double> z) const override { model_->initial_state(z); }
  void evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                std::span<double> z_dot, ElementLoad& load) const override;
  std::string domain_error(double t, const PointMotion& i, const PointMotion& j,
                           std::span<const double> z) const override;
  std::optional<double> conserved_fluid_mass(std::span<const double> z, double stroke) const override {
    return model_->conserved_fluid_mass(z, stroke);
  }
  void rest_state(double stroke, double fluid_mass, std::span<double> z) const override {
    model_->rest_state(stroke, fluid_mass, z);
  }

  /// Stroke kinematics along the line: stroke = e·(u_j − u_i), rate = e·(v_j − v_i).
  damper::StrokeInput stroke(double t, const PointMotion& i, const PointMotion& j) const;
  const damper::ForceElement& model() const { return *model_; }
  const Eigen::Vector3d& axis() const { return axis_; }  ///< unit vector i → j, T axes

 private:
  std::unique_ptr<damper::ForceElement> model_;
  Eigen::Vector3d axis_;
};

}  // namespace raildyn::vehicle

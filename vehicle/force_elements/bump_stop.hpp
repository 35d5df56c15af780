#pragma once
// Bump stop along one axis of T: a clearance, then a tabulated force.

#include "vehicle/force_elements/element_params.hpp"

namespace raildyn::vehicle {

class BumpStop final : public Element {
 public:
  explicit BumpStop(const BumpStopParams& params) : p_(params) {}
  /// Axial force [N] (tension positive) at the elongation d [m] from nominal.
  double law(double d) const;
  void evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                std::span<double> z_dot, ElementLoad& load) const override;

 private:
  BumpStopParams p_;
};

}  // namespace raildyn::vehicle

#pragma once
// Dashpot along one axis of T with a bilinear force law.

#include "vehicle/force_elements/element_params.hpp"

namespace raildyn::vehicle {

class BilinearDamper final : public Element {
 public:
  explicit BilinearDamper(const BilinearDamperParams& params) : p_(params) {}
  /// Axial force f(v) [N], tension positive, for the elongation rate v [m/s].
  double law(double v) const;
  void evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                std::span<double> z_dot, ElementLoad& load) const override;

 private:
  BilinearDamperParams p_;
};

}  // namespace raildyn::vehicle

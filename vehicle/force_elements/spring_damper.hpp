#pragma once
// Linear spring-dashpot per axis (translational and rotational), T's axes.

#include "vehicle/force_elements/element_params.hpp"

namespace raildyn::vehicle {

class SpringDamper final : public Element {
 public:
  explicit SpringDamper(const SpringDamperParams& params) : p_(params) {}
  void evaluate(double t, const PointMotion& i, const PointMotion& j, std::span<const double> z,
                std::span<double> z_dot, ElementLoad& load) const override;

 private:
  SpringDamperParams p_;
};

}  // namespace raildyn::vehicle

#include "vehicle/force_elements/bump_stop.hpp"

#include <cmath>

namespace raildyn::vehicle {

double BumpStop::law(double d) const {
  const double pen = std::abs(d) - p_.clearance;
  if (pen <= 0.0) return 0.0;
  // Piecewise linear through (0, 0) and the table, the last slope beyond it.
  double x0 = 0.0, f0 = 0.0, slope = 0.0;
  double f = 0.0;
  bool inside = false;
  for (std::size_t k = 0; k < p_.penetrations.size(); ++k) {
    const double x1 = p_.penetrations[k], f1 = p_.forces[k];
    slope = (f1 - f0) / (x1 - x0);
    if (pen <= x1) {
      f = f0 + slope * (pen - x0);
      inside = true;
      break;
    }
    x0 = x1;
    f0 = f1;
  }
  if (!inside) f = f0 + slope * (pen - x0);
  return std::copysign(f, d);  // tension-positive: resists the elongation either way
}

void BumpStop::evaluate(double, const PointMotion& i, const PointMotion& j, std::span<const double>,
                        std::span<double>, ElementLoad& l) const {
  const auto k = static_cast<Eigen::Index>(p_.axis);
  l = ElementLoad{};  // one axis: the other components and the couples are 0
  l.stroke = j.displacement[k] - i.displacement[k];
  l.stroke_rate = j.velocity[k] - i.velocity[k];
  l.force = law(l.stroke);
  // Tension-positive axial force F: on j it pulls toward i (−F e), on i toward j.
  l.force_j[k] = -l.force;
  l.force_i[k] = l.force;
  l.power = l.force * l.stroke_rate;
}

}  // namespace raildyn::vehicle

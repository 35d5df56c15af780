#pragma once
// Node slopes of the C² interpolating cubic spline through equally spaced
// samples, with not-a-knot ends (third derivative continuous at the second and
// the second-to-last node, so cubics are reproduced exactly). With these slopes
// the cubic Hermite form on each interval is that spline: value, slope and
// curvature continuous at every node.

#include <span>
#include <vector>

namespace raildyn::vehicle {

/// Slopes d(value)/d(index) at each sample, per grid step (divide by the spacing
/// for a slope per unit). Two samples: the line; three: the parabola.
std::vector<double> spline_slopes(std::span<const double> values);

}  // namespace raildyn::vehicle

#include "wheelrail/spline_slopes.hpp"

namespace raildyn::vehicle {

// The tridiagonal system is solved by hand (Thomas algorithm) as in
// track/irregularity.cpp: it is diagonally dominant, needs no pivoting and no
// library; on a uniform grid (h = 1) the rows are m[i-1] + 4 m[i] + m[i+1] =
// 3 (v[i+1] − v[i-1]); the not-a-knot rows are de Boor's (A Practical Guide to
// Splines, ch. IV) with equal spacing.
std::vector<double> spline_slopes(std::span<const double> v) {
  const std::size_t n = v.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  if (n == 2) {
    m[0] = m[1] = v[1] - v[0];
    return m;
  }
  if (n == 3) {  // the parabola through the three samples
    m[0] = (-3.0 * v[0] + 4.0 * v[1] - v[2]) / 2.0;
    m[1] = (v[2] - v[0]) / 2.0;
    m[2] = (v[0] - 4.0 * v[1] + 3.0 * v[2]) / 2.0;
    return m;
  }
  std::vector<double> sub(n, 0.0), diag(n, 0.0), super(n, 0.0), rhs(n, 0.0);
  diag[0] = 1.0;  // not-a-knot at node 1: m0 + 2 m1 = (5 d0 + d1)/2 with d_i = v[i+1] − v[i]
  super[0] = 2.0;
  rhs[0] = (5.0 * (v[1] - v[0]) + (v[2] - v[1])) / 2.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    sub[i] = 1.0;
    diag[i] = 4.0;
    super[i] = 1.0;
    rhs[i] = 3.0 * (v[i + 1] - v[i - 1]);
  }
  sub[n - 1] = 2.0;  // not-a-knot at node n-2, mirrored
  diag[n - 1] = 1.0;
  rhs[n - 1] = ((v[n - 2] - v[n - 3]) + 5.0 * (v[n - 1] - v[n - 2])) / 2.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * super[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m[i] = (rhs[i] - super[i] * m[i + 1]) / diag[i];
  return m;
}

}  // namespace raildyn::vehicle

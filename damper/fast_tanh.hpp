#pragma once
// tanh by one exp: the damper's friction law and thin-orifice law (eq. 7) call tanh
// several times per evaluation, and glibc's tanh (through expm1) cost about a third
// of HydraulicDamper::evaluate. Relative error <= 1e-15 (tests/damper/test_fast_tanh.cpp).

#include <cmath>

namespace raildyn::damper {

inline double fast_tanh(double u) {
  const double a = std::abs(u);
  if (a > 19.0) return std::copysign(1.0, u);  // 1 − tanh(19) = 6e-17 rounds to 1
  if (a < 0.05) {
    // Odd Taylor series to u⁹: the next term, 1382/155925 u¹¹, is below 1e-16 u here,
    // where (1 − e)/(1 + e) would lose digits to the cancellation in 1 − e.
    const double s = u * u;
    return u * (1.0 + s * (-1.0 / 3.0 + s * (2.0 / 15.0 + s * (-17.0 / 315.0 + s * (62.0 / 2835.0)))));
  }
  const double e = std::exp(-2.0 * a);  // in (0, 1): no overflow
  return std::copysign((1.0 - e) / (1.0 + e), u);
}

}  // namespace raildyn::damper

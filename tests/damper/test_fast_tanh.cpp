// fast_tanh against std::tanh: relative error over twelve decades and both signs,
// continuity at the series/exp junction, exact limits.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "damper/fast_tanh.hpp"

namespace raildyn::damper {
namespace {

TEST(FastTanh, MatchesStdTanhToOneInTenToTheFifteen) {
  double worst = 0.0;
  for (int k = 0; k <= 24000; ++k) {
    const double u = std::pow(10.0, -12.0 + 1e-3 * k);  // 1e-12 ... 1e12
    for (double x : {u, -u}) {
      const double exact = std::tanh(x);  // glibc: < 1 ulp
      worst = std::max(worst, std::abs(fast_tanh(x) - exact) / std::abs(exact));
    }
  }
  EXPECT_LE(worst, 1e-15);
}

TEST(FastTanh, ContinuousAtTheSeriesJunctionAndExactInTheLimits) {
  const double below = std::nextafter(0.05, 0.0);
  EXPECT_NEAR(fast_tanh(below), fast_tanh(0.05), 4 * std::numeric_limits<double>::epsilon() * 0.05);
  EXPECT_EQ(fast_tanh(0.0), 0.0);
  EXPECT_EQ(fast_tanh(19.5), 1.0);
  EXPECT_EQ(fast_tanh(-1e300), -1.0);
  EXPECT_EQ(fast_tanh(-0.3), -fast_tanh(0.3));
}

}  // namespace
}  // namespace raildyn::damper

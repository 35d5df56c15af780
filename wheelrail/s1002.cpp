#include "wheelrail/s1002.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace raildyn::wheelrail {
namespace s1002 {
namespace {

// Coefficients of EN 13715 as transcribed in docs/theory/wheelrail.md#profiles.
constexpr double AA = 1.364323640, BA = 0.066666667;
constexpr double BB = 3.358537058e-2, CB = 1.565681624e-3, DB = 2.810427944e-5,
                 EB = 5.844240864e-8, FB = 1.562379023e-8, GB = 5.309217349e-15,
                 HB = 5.957839843e-12, IB = 2.646656573e-13;
constexpr double AC = 4.320221063e3, BC = 1.038384026e3, CC = 1.065501873e2,
                 DC = 6.051367875, EC = 2.054332446e-1, FC = 4.169739389e-3,
                 GC = 4.687195829e-5, HC = 2.252755540e-7;
constexpr double AD = 16.446, BD = 13.0, CD = 26.210665;
constexpr double AE = 93.576667419, BE = 2.747477419;
constexpr double AF = 8.834924130, BF = 20.0, CF = 58.558326413;
constexpr double AG = 16.0, BG = 12.0, CG = 55.0;
constexpr double AH = 9.519259302, BH = 20.5, CH = 49.5;

// Polynomial sum c[0] + c[1] s + ... with first and second derivatives (Horner).
template <std::size_t N>
ProfilePoint polynomial(const std::array<double, N>& c, double s) {
  ProfilePoint p;
  for (std::size_t i = N; i-- > 0;) {
    p.d2z = p.d2z * s + 2.0 * p.dz;
    p.dz = p.dz * s + p.z;
    p.z = p.z * s + c[i];
  }
  return p;
}

// z = A + sign * sqrt(R² - (s + C)²): a circular arc.
ProfilePoint arc(double a, double sign, double radius, double c, double s) {
  const double t = s + c;
  const double q = radius * radius - t * t;
  if (q <= 0.0) {
    // Only reachable at the flange back s = -70 (vertical tangent of section H).
    return {a, -sign * std::copysign(INFINITY, t), -sign * INFINITY};
  }
  const double root = std::sqrt(q);
  return {a + sign * root, -sign * t / root, -sign * radius * radius / (q * root)};
}

}  // namespace

ProfilePoint section_mm(int k, double s) {
  switch (k) {
    case 0: return arc(AH, 1.0, BH, CH, s);
    case 1: return arc(AG, 1.0, BG, CG, s);
    case 2: return arc(AF, 1.0, BF, CF, s);
    case 3: return {-AE - BE * s, -BE, 0.0};
    case 4: return arc(AD, -1.0, BD, CD, s);
    case 5: return polynomial<8>({-AC, -BC, -CC, -DC, -EC, -FC, -GC, -HC}, s);
    case 6: return polynomial<9>({0.0, -BB, CB, -DB, EB, -FB, GB, -HB, IB}, s);
    case 7: return {AA - BA * s, -BA, 0.0};
    default: throw std::out_of_range("S1002 section index " + std::to_string(k) + " not in 0..7");
  }
}

}  // namespace s1002

namespace {

class S1002Profile final : public Profile {
 public:
  ProfilePoint evaluate(double u) const override {
    const double s = u * 1e3;
    int k = 7;
    while (k > 0 && s < s1002::kBoundsMm[static_cast<std::size_t>(k)]) --k;
    ProfilePoint p = s1002::section_mm(k, s);
    // mm -> m: z scales by 1e-3, slope is dimensionless, z'' by 1e3.
    return {p.z * 1e-3, p.dz, p.d2z * 1e3};
  }
  double u_min() const override { return s1002::kBoundsMm.front() * 1e-3; }
  double u_max() const override { return s1002::kBoundsMm.back() * 1e-3; }
  std::string describe() const override { return "S1002 (EN 13715)"; }
};

}  // namespace

std::unique_ptr<Profile> make_s1002() { return std::make_unique<S1002Profile>(); }

}  // namespace raildyn::wheelrail

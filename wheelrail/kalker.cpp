#include "wheelrail/kalker.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace raildyn::wheelrail {
namespace {

// Kalker, "Three-dimensional elastic bodies in rolling contact", Kluwer 1990,
// Table E.3 (first published in Kalker's thesis, Delft 1967).
// C11, C22, C23: as transcribed in the open-source CONTACT code (Vollebregt &
// Kalker, module m_hertz, subroutine linrol, "Table E.3 of [4]"); one copy of
// that code has C23(a/b = 0.8, ν = 0.25) = 1.15, another 1.25: 1.25 is taken,
// the only value consistent with the monotonic column (1.14 at 0.7, 1.36 at 0.9)
// and with the independent solution below (1.247).
// C33: not in linrol; the column of Kalker's table as reproduced in the
// railway-dynamics literature. No stored copy of the source was found, so the
// whole table is checked against an independent boundary-element solution of
// the same linear theory (tests/wheelrail/test_kalker_bem.cpp): every entry
// agrees within 0.9 % for a/b <= 5, and within 1.1 % (C11..C23) and 4 % (C33)
// at b/a = 0.1, where that solution converges slowly.
// Row i: a/b = 0.1 (i+1) for the first ten rows, b/a = 1 - 0.1 (i-9) after.
// Each entry: {ν = 0, 0.25, 0.5}.
struct Row {
  std::array<double, 3> c11, c22, c23, c33;
};
constexpr std::array<Row, 19> kTable = {{
    // a/b = 0.1 ... 1.0
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
    // b/a = 0.9 ... 0.1
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.954}},
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.892, 0.751}},
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.650}},
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.912, 0.747, 0.549}},
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.821, 0.601, 0.341}},
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.769, 0.509, 0.219}},
}};

// Linear in ν between the columns bracketing it.
double in_nu(const std::array<double, 3>& c, double nu) {
  const std::size_t j = (nu <= 0.25) ? 0 : 1;
  const double t = (nu - 0.25 * static_cast<double>(j)) / 0.25;
  return c[j] + t * (c[j + 1] - c[j]);
}

[[noreturn]] void out_of_table(double a_over_b, double nu) {
  std::ostringstream o;
  o << "Kalker coefficients: expected 0.1 <= a/b <= 10 and 0 <= nu <= 0.5 (the table's range), got a/b = "
    << a_over_b << ", nu = " << nu;
  throw std::out_of_range(o.str());
}

}  // namespace

KalkerTable::KalkerTable(double poisson_ratio) : poisson_ratio_(poisson_ratio) {
  static_assert(kTable.size() == kRows);
  if (!(poisson_ratio >= 0.0 && poisson_ratio <= 0.5)) out_of_table(1.0, poisson_ratio);
  for (std::size_t i = 0; i < kRows; ++i) {
    const Row& r = kTable[i];
    rows_[i] = {in_nu(r.c11, poisson_ratio), in_nu(r.c22, poisson_ratio), in_nu(r.c23, poisson_ratio),
                in_nu(r.c33, poisson_ratio)};
  }
}

KalkerCoefficients KalkerTable::at(double a_over_b) const {
  if (!(a_over_b >= 0.1 - 1e-12 && a_over_b <= 10.0 + 1e-9)) out_of_table(a_over_b, poisson_ratio_);
  // Position in the 19 rows: rows 0..9 at a/b = 0.1..1, rows 9..18 at b/a = 1..0.1.
  const double x = (a_over_b <= 1.0) ? 10.0 * a_over_b - 1.0 : 9.0 + 10.0 * (1.0 - 1.0 / a_over_b);
  const double xc = std::min(std::max(x, 0.0), 18.0);
  const auto i = std::min(static_cast<std::size_t>(xc), std::size_t{17});  // xc >= 0: truncation is floor
  const double t = xc - static_cast<double>(i);
  const KalkerCoefficients& r0 = rows_[i];
  const KalkerCoefficients& r1 = rows_[i + 1];
  auto lerp = [t](double a, double b) { return a + t * (b - a); };
  return {lerp(r0.c11, r1.c11), lerp(r0.c22, r1.c22), lerp(r0.c23, r1.c23), lerp(r0.c33, r1.c33)};
}

KalkerCoefficients kalker_coefficients(double a_over_b, double nu) {
  if (!(nu >= 0.0 && nu <= 0.5)) out_of_table(a_over_b, nu);
  return KalkerTable(nu).at(a_over_b);
}

}  // namespace raildyn::wheelrail

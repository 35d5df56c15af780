#pragma once
// Kalker's linear-theory creepage coefficients C11, C22, C23 (= -C32), C33
// for elliptic contact, from the table indexed by the semi-axis ratio a/b
// (a along the rolling direction) and Poisson's ratio ν ∈ {0, 0.25, 0.5}.
// Linear interpolation in the table's abscissa (a/b for a <= b, b/a for
// a > b) and linear in ν between the bracketing columns.
// Use: Fx = -G a b C11 ξx;  Fy = -G a b C22 ξy - G (ab)^1.5 C23 φ;
//      Mz = G (ab)^1.5 C23 ξy - G (ab)² C33 φ.

#include <array>

namespace raildyn::wheelrail {

struct KalkerCoefficients {
  double c11 = 0.0;  ///< longitudinal [-]
  double c22 = 0.0;  ///< lateral [-]
  double c23 = 0.0;  ///< lateral-spin coupling [-]
  double c33 = 0.0;  ///< spin [-]
};

/// The table at one Poisson's ratio: the interpolation in ν done once, at
/// construction, the one in a/b per call. A creep law asks for the coefficients
/// at every loaded contact point of every right-hand side, always at its
/// material's ν; the numbers are bit-for-bit those of kalker_coefficients.
class KalkerTable {
 public:
  /// For 0 <= ν <= 0.5; throws std::out_of_range otherwise.
  explicit KalkerTable(double poisson_ratio);
  /// For 0.1 <= a/b <= 10; throws std::out_of_range outside the table (no extrapolation).
  KalkerCoefficients at(double a_over_b) const;

 private:
  static constexpr std::size_t kRows = 19;
  double poisson_ratio_;
  std::array<KalkerCoefficients, kRows> rows_;  // the table's rows at ν
};

/// For 0.1 <= a/b <= 10 and 0 <= ν <= 0.5; throws std::out_of_range outside
/// the table (no extrapolation).
KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio);

}  // namespace raildyn::wheelrail

#pragma once
// Hertz normal contact of two bodies of the same elastic material.
// Gap h = A x² + B y² (x rolling, y lateral), cos θ = |B - A|/(A + B).
// With e the eccentricity of the ellipse (larger semi-axis along the
// direction of the smaller of A, B):
//   max(A,B)/min(A,B) = (E(e)/(1 - e²) - K(e)) / (K(e) - E(e)),
//   m = (2 E(e) / (π (1 - e²)))^(1/3),  n = m sqrt(1 - e²),  r = 2 K(e)/(π m),
//   c = (3 N (1 - ν²) / (2 E_Y (A + B)))^(1/3),
//   larger semi-axis m c, smaller n c; approach δ = r (A + B) c²;
//   N = K_H δ^1.5, K_H = 4 E* / (3 r^1.5 sqrt(A + B)), E* = E_Y/(2(1 - ν²)).
// (Johnson, Contact Mechanics, 1985, §4.2; the m, n, r form of Timoshenko &
// Goodier.) K(e), E(e): std::comp_ellint_1/2.

namespace raildyn::wheelrail {

struct ElasticMaterial {
  double youngs_modulus = 210e9;  ///< E [Pa] (default of docs/theory/wheelrail.md#hertz)
  double poisson_ratio = 0.3;     ///< ν [-] (default of docs/theory/wheelrail.md#hertz)
  /// G = E / (2 (1 + ν)) [Pa] (80.8 GPa for the defaults).
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// Coefficients depending on the curvature ratio only.
struct HertzCoefficients {
  double theta = 0.0;         ///< θ [rad], cos θ = |B - A|/(A + B)
  double eccentricity = 0.0;  ///< e of the ellipse [-]
  double m = 1.0;             ///< larger semi-axis coefficient [-]
  double n = 1.0;             ///< smaller semi-axis coefficient [-]
  double r = 1.0;             ///< approach coefficient [-]
};

/// From A, B [1/m] > 0; throws std::invalid_argument otherwise (a
/// non-Hertzian, conformal or concave pair).
HertzCoefficients hertz_coefficients(double A, double B);

struct HertzContact {
  double a = 0.0;          ///< semi-axis along x, the rolling direction [m]
  double b = 0.0;          ///< semi-axis along y, lateral [m]
  double approach = 0.0;   ///< normal approach δ [m]
  double stiffness = 0.0;  ///< K_H in N = K_H δ^1.5 [N/m^1.5]
  double max_pressure = 0.0;  ///< p0 = 3N/(2π a b) [Pa]
  HertzCoefficients coefficients;
};

/// Ellipse for normal load N [N] >= 0 and A, B [1/m] > 0: if A < B the larger
/// semi-axis is a (along x), else b.
HertzContact hertz_contact(double A, double B, double normal_load, const ElasticMaterial& material = {});

}  // namespace raildyn::wheelrail

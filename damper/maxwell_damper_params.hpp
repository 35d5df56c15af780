#pragma once
// Parameters of the Maxwell damper element (docs/theory/damper.md#maxwell-baseline): a
// series spring k_s and a dashpot with force law f(v), optionally a parallel
// spring. Plain data, SI units. The defaults are the "typical yaw
// damper" of docs/theory/damper.md#maxwell-baseline (a literature value for another vehicle): k_s = 10 MN/m,
// c1 = 300 kN·s/m to the blow-off at 3 kN (0.01 m/s), then c2 = 20 kN·s/m.

#include <vector>

namespace raildyn::damper {

/// Force law of the dashpot, F = f(v), v the dashpot's elongation rate.
enum class DashpotLawKind {
  linear,    ///< f(v) = c v
  bilinear,  ///< c1 up to the blow-off force F_b, then c2 (odd in v)
  table,     ///< piecewise linear through tabulated points
};

/// Bilinear law. The canonical form is the blow-off force F_b (the law is
/// inverted in force, u̇ = f⁻¹(F)); the blow-off velocity is v_b = F_b / c1.
/// Sharp knee (knee_width = 0): f(v) = c1 v for |v| <= v_b, else
/// sign(v) (F_b + c2 (|v| − v_b)).
/// Smooth knee (knee_width = w > 0): a quadratic blend over |v| in
/// [v_b − w/2, v_b + w/2], where the slope f′ ramps linearly from c1 to c2.
/// f is then C¹, equal to the sharp law outside the blend, and
/// f(v_b) = F_b − (c1 − c2) w / 8 (the sharp lines still cross at (v_b, F_b)).
struct BilinearDashpotParams {
  double low_speed_damping = 300e3;  ///< c1 [N·s/m] > 0
  double blow_off_force = 3e3;       ///< F_b [N] > 0
  double high_speed_damping = 20e3;  ///< c2 [N·s/m] > 0
  double knee_width = 0.0;           ///< w [m/s], 0 (sharp) <= w < 2 v_b
};

/// Tabulated law, linear between the points and extrapolated with the slope of
/// the end segments. Velocities and forces strictly increasing (so the minimum
/// slope is positive and u̇ = f⁻¹(F) is Lipschitz), one point is (0, 0).
/// When every velocity is >= 0 the table is mirrored: f(−v) = −f(v).
struct TableDashpotParams {
  std::vector<double> velocities;  ///< [m/s], strictly increasing, includes 0
  std::vector<double> forces;      ///< [N], strictly increasing, 0 at v = 0
};

struct MaxwellDamperParams {
  DashpotLawKind law = DashpotLawKind::bilinear;
  double damping = 300e3;  ///< c of the linear law [N·s/m] > 0
  BilinearDashpotParams bilinear;
  TableDashpotParams table;
  double series_stiffness = 10e6;   ///< k_s, end joints and rubber in series [N/m] > 0
  double parallel_stiffness = 0.0;  ///< k_p, spring across the whole element [N/m] >= 0
};

}  // namespace raildyn::damper

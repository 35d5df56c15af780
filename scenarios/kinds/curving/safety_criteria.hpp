#pragma once
// Running safety on curves (EN 14363 quantities, docs/theory/criteria.md#running-safety-on-curves) and the
// curve's speed and cant deficiency: pure functions, SI units.

#include <span>
#include <vector>

namespace raildyn::curving {

/// Nadal's flange-climb limit (Y/Q)lim = (tan γ − μ)/(1 + μ tan γ) [-] for the flange angle
/// γ [rad] and the wheel–rail friction coefficient μ [-] (Nadal 1908). No safety factor: the
/// EN 14363 limit 0.8 is this value at γ = 70°, μ = 0.36 (1.20) divided by 1.5 (verify).
double nadal_limit(double flange_angle, double friction);

/// Prud'homme's track-shift limit (ΣY)lim = α (10 + P0/3) kN with P0 in kN, in SI: static axle
/// load P0 [N], α [-] (EN 14363: 1 for locomotives and coaches, 0.85 for freight wagons) → [N].
double prudhomme_limit(double static_axle_load, double alpha);

/// Lateral acceleration in the track plane not compensated by the cant, toward the outside of
/// the curve: a_q = V² |κ| cos φ − g sin |φ| [m/s²] for V [m/s], κ [1/m], cant angle φ [rad],
/// g [m/s²]. The cant deficiency is h_d = s a_q / g over the rail-centre distance s.
double unbalanced_acceleration(double speed, double curvature, double cant, double gravity);

/// Cant deficiency h_d = s a_q / g [m] (s: rail-centre distance [m], 1.5 m for standard gauge).
double cant_deficiency(double speed, double curvature, double cant, double gravity, double rail_distance);

/// The speed [m/s] at which the cant deficiency is h_d [m] (0: the balance speed
/// V² = g tan|φ| / |κ|): V² = g (sin|φ| + h_d/s) / (|κ| cos φ). Throws std::invalid_argument if
/// κ = 0 or the result has no real root (h_d below −s sin|φ|: cant excess beyond a stop).
double speed_for_cant_deficiency(double cant_deficiency, double curvature, double cant, double gravity,
                                 double rail_distance);

/// Centred sliding mean over distance: m_i = mean of x_j with |d_j − d_i| <= window/2 [unit of x];
/// distance non-decreasing [m]. EN 14363 evaluates Y/Q and ΣY as 2 m sliding means. Throws
/// std::invalid_argument on a size mismatch or window <= 0.
std::vector<double> sliding_mean(std::span<const double> x, std::span<const double> distance, double window);

/// EN 14363 quasi-static value of a signal over an evaluation section: the 50 % value of its
/// cumulative distribution (the median) of x_i with from <= d_i <= to [unit of x]. Throws
/// std::invalid_argument if the section holds no sample.
double quasi_static_value(std::span<const double> x, std::span<const double> distance, double from, double to);

}  // namespace raildyn::curving

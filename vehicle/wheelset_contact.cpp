#include "vehicle/wheelset_contact.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace raildyn::vehicle {

namespace {

/// x^(1/3) for x > 0: the Hertz semi-axes a = a_unit N^(1/3) [m] of every loaded point in
/// every load pass, and the approach (N/K)^(2/3) [m] of load_shares. glibc's cbrt (with its
/// frexp and ldexp) took 126 instructions a call, 5 % of a right-hand side's; this takes
/// about 30. A first guess from the bit pattern (the exponent divided by three, within
/// 3.2 %), two Halley steps (cubic convergence: 4e-5, then below 1e-13) and a final Newton
/// step written as a correction: within 0.74 ulp of the exact cube root over 2e7 random x
/// in [2^-40, 2^40] (long double reference; glibc's cbrt is not correctly rounded either).
/// Zero, subnormal, huge and non-finite x go to std::cbrt. Checked against std::cbrt
/// through the semi-axes in test_flange_load_sharing.
double cube_root(double x) {
  if (!(x >= 0x1p-1000 && x <= 0x1p1000)) return std::cbrt(x);
  // Two thirds of the exponent bias (1023 << 52: 0x2AA0...), lowered so that the guess's
  // relative error, linear in the mantissa, is balanced over [1, 8): at most 3.2 %.
  constexpr std::uint64_t kGuessOffset = 0x2A9F7893782DA1CEull;
  const double y0 = std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) / 3 + kGuessOffset);
  const double t0 = y0 * y0 * y0;
  const double y1 = y0 * (t0 + 2.0 * x) / (2.0 * t0 + x);
  const double t1 = y1 * y1 * y1;
  const double y2 = y1 * (t1 + 2.0 * x) / (2.0 * t1 + x);
  return y2 - (y2 - x / (y2 * y2)) / 3.0;
}

/// Shares of a wheel load N [N] > 0 between its points (elastic sharing, see the header).
std::array<double, 2> load_shares(const std::array<ContactPointSample, 2>& pts, double load) {
  std::array<double, 2> share{0.0, 0.0};
  if (!pts[0].present || !pts[1].present) {
    if (pts[0].present || pts[1].present) share[pts[0].present ? 0 : 1] = 1.0;
    return share;
  }
  if (!(load > 0.0)) {  // NaN (callers pass >= 1 N): all on the lowest point; the evaluation is rejected anyway
    share[pts[0].gap <= pts[1].gap ? 0 : 1] = 1.0;
    return share;
  }
  // Start from the point that alone carries N at the smaller approach d_p = g_p + (N/K_p)^(2/3):
  // the lowest one unless its stiffness is faded (ContactTables), and f(d) >= 0 there.
  std::array<double, 2> alone{};
  for (std::size_t p = 0; p < 2; ++p) {
    const double c = cube_root(load / pts[p].stiffness);
    alone[p] = pts[p].gap + c * c;
  }
  const std::size_t r = alone[0] <= alone[1] ? 0 : 1, o = 1 - r;
  share[r] = 1.0;
  const double g0 = pts[r].gap, k0 = pts[r].stiffness, g1 = pts[o].gap, k1 = pts[o].stiffness;
  double d = alone[r];
  if (d <= g1) return share;
  // Σ K (d − g)^1.5 = N is increasing and convex in d: Newton from above converges monotonically.
  for (int it = 0; it < 50; ++it) {
    const double a0 = std::max(d - g0, 0.0), a1 = std::max(d - g1, 0.0);
    const double f = k0 * a0 * std::sqrt(a0) + k1 * a1 * std::sqrt(a1) - load;
    const double df = 1.5 * (k0 * std::sqrt(a0) + k1 * std::sqrt(a1));
    const double step = f / df;
    d -= step;
    if (std::abs(step) < 1e-15) break;
  }
  const double a1 = std::max(d - g1, 0.0);
  share[o] = std::min(1.0, k1 * a1 * std::sqrt(a1) / load);
  share[r] = 1.0 - share[o];
  return share;
}

}  // namespace

void wheelset_contact(const WheelsetContactSetup& setup, const WheelsetState& st, const ContactSample& sample,
                      const Vector6& applied, double speed, double spin_rate, double curvature,
                      const wheelrail::CreepLaw* law, WheelsetResult& out) {
  const Eigen::Vector3d omega(st.roll_dot, 0.0, st.yaw_dot);  // perturbation angular velocity (no Ω)
  const Eigen::Vector3d v_cg(0.0, st.y_dot, st.z_dot);
  wheelrail::WheelsetMotion motion;
  motion.speed = speed;
  motion.spin = spin_rate;
  motion.y = st.y_rel;
  motion.axle_height = st.axle_height;
  motion.y_dot = st.y_dot;
  motion.z_dot = st.z_dot;
  motion.roll = st.roll_on_rails;
  motion.roll_rate = st.roll_dot;
  motion.yaw = st.yaw - st.track_yaw;
  motion.yaw_rate = st.yaw_dot;
  motion.curvature = curvature;

  // Geometry of every point: directions, arm, unit-load wrench.
  std::array<std::array<Eigen::Vector3d, 2>, 2> n, e2;
  std::array<std::array<Vector6, 2>, 2> unit;
  for (std::size_t w = 0; w < 2; ++w) {
    const double toward = (w == 0) ? -1.0 : 1.0;
    for (std::size_t p = 0; p < 2; ++p) {
      const ContactPointSample& s = sample.points[w][p];
      PointResult& r = out.wheels[w].points[p];
      r = PointResult{};
      if (!s.present) continue;
      const double delta = setup.contact_angle_in_forces ? s.contact_angle : 0.0;
      const double sd = std::sin(delta), cd = std::cos(delta);
      n[w][p] = Eigen::Vector3d(0.0, toward * sd, cd);
      e2[w][p] = Eigen::Vector3d(0.0, cd, -toward * sd);
      const double lat = s.y - st.y_rel;
      r.arm = Eigen::Vector3d(-st.yaw * lat, lat, st.roll_on_rails * lat - s.rolling_radius);
      r.velocity = v_cg + omega.cross(r.arm);
      r.contact_angle = delta;
      unit[w][p] << n[w][p], r.arm.cross(n[w][p]);
      if (!setup.fixed) {
        wheelrail::ContactPoint cp;
        cp.y = s.y;
        cp.z = st.axle_height + r.arm.z();
        cp.contact_angle = delta;
        r.creepage = wheelrail::creepages(motion, cp, static_cast<wheelrail::Side>(w), sd, cd);
        if (!setup.spin) r.creepage.spin = 0.0;
      }
    }
  }

  const double m = setup.mass, ix = setup.inertia[0], iy = setup.inertia[1], iz = setup.inertia[2];
  // First shares at an estimated wheel load, half the vertical load on the wheelset
  // (at least 1 N): continuous in the state, so the fixed number of passes below is.
  // (Shares at zero load, all on the lowest point, jumped where two points' gaps cross.)
  std::array<std::array<double, 2>, 2> share{};
  const double load_estimate = std::max(-0.5 * applied[2], 1.0);
  for (std::size_t w = 0; w < 2; ++w) share[w] = load_shares(sample.points[w], load_estimate);
  Vector6 creep_wrench = Vector6::Zero();
  std::array<double, 2> load{0.0, 0.0};
  double y_acc = 0.0;
  for (int pass = 0; pass <= kLoadIterations; ++pass) {
    if (pass > 0) {  // shares and creep forces from the previous pass's loads
      creep_wrench.setZero();
      for (std::size_t w = 0; w < 2; ++w) {
        share[w] = load_shares(sample.points[w], std::max(load[w], 1.0));
        for (std::size_t p = 0; p < 2; ++p) {
          const ContactPointSample& s = sample.points[w][p];
          PointResult& r = out.wheels[w].points[p];
          r.creep = {};
          r.a = r.b = 0.0;
          const double np = load[w] * share[w][p];
          if (!s.present || setup.fixed || !(np > 0.0) || law == nullptr) continue;
          const double c = cube_root(np);
          r.a = s.a_unit * c;
          r.b = s.b_unit * c;
          r.creep = law->evaluate({r.creepage.longitudinal, r.creepage.lateral, r.creepage.spin, np, r.a, r.b, speed});
          if (!setup.spin) r.creep.mz = 0.0;
          const Eigen::Vector3d f = r.creep.fx * Eigen::Vector3d::UnitX() + r.creep.fy * e2[w][p];
          const Eigen::Vector3d mz = r.creep.mz * n[w][p];
          creep_wrench.head<3>() += f;
          creep_wrench.tail<3>() += r.arm.cross(f) + mz;
        }
      }
    }
    Vector6 g[2];
    for (std::size_t w = 0; w < 2; ++w) {
      g[w].setZero();
      for (std::size_t p = 0; p < 2; ++p)
        if (sample.points[w][p].present) g[w] += share[w][p] * unit[w][p];
    }
    const Vector6 known = applied + creep_wrench;
    const double roll_rhs = known[3] + iy * spin_rate * st.yaw_dot - ix * st.roll_acc_rest;
    const double z_rhs = known[2] - m * st.z_acc_rest;
    // The lateral, vertical and roll equations in (ÿ, N_L, N_R):
    //   m ÿ      − g_L,y N_L − g_R,y N_R = F_y,
    //   m z' ÿ   − g_L,z N_L − g_R,z N_R = z_rhs,
    //   I_x φ' ÿ − g_L,φ N_L − g_R,φ N_R = roll_rhs.
    // Solved by hand: ÿ eliminated with the first row (pivot m; the column's other entries are
    // at most of its order, |z'| <~ 1 and I_x |φ'| <~ m even in flange contact, so no pivoting),
    // then Cramer's rule on the 2x2 in the loads (determinant about cos²δ times the 1.5 m
    // between the wheels). Eigen's general pivoted LU here was 7 % of a right-hand side's
    // instructions.
    const double zy = setup.fixed ? 0.0 : st.z_dy, roll_y = setup.fixed ? 0.0 : ix * st.roll_dy / m;
    const double fy = setup.fixed ? 0.0 : known[1];
    const double a00 = zy * g[0][1] - g[0][2], a01 = zy * g[1][1] - g[1][2], b0 = z_rhs - zy * fy;
    const double a10 = roll_y * g[0][1] - g[0][3], a11 = roll_y * g[1][1] - g[1][3], b1 = roll_rhs - roll_y * fy;
    const double det = a00 * a11 - a01 * a10;
    load = {(b0 * a11 - a01 * b1) / det, (a00 * b1 - a10 * b0) / det};
    y_acc = setup.fixed ? 0.0 : (fy + g[0][1] * load[0] + g[1][1] * load[1]) / m;
    if (pass == kLoadIterations) {
      const double yaw_moment = known[5] + load[0] * g[0][5] + load[1] * g[1][5] - iy * spin_rate * st.roll_dot;
      out.yaw_acc = setup.fixed ? 0.0 : yaw_moment / iz;
    }
  }

  out.y_acc = y_acc;
  out.z_acc = st.z_dy * y_acc + st.z_acc_rest;
  out.roll_acc = st.roll_dy * y_acc + st.roll_acc_rest;
  out.lifted = !(load[0] >= 0.0) || !(load[1] >= 0.0);
  out.sum_y = 0.0;
  for (std::size_t w = 0; w < 2; ++w) {
    WheelResult& wr = out.wheels[w];
    wr.Q = wr.Y = 0.0;
    for (std::size_t p = 0; p < 2; ++p) {
      PointResult& r = wr.points[p];
      if (!sample.points[w][p].present) continue;
      r.normal_load = load[w] * share[w][p];
      r.active = r.normal_load > 0.0;
      r.force = r.normal_load * n[w][p] + r.creep.fx * Eigen::Vector3d::UnitX() + r.creep.fy * e2[w][p];
      r.moment = r.creep.mz * n[w][p];
      wr.Q += r.force[2];
      wr.Y += r.force[1];
    }
    const double toward = (w == 0) ? -1.0 : 1.0;
    wr.y_over_q = (wr.Q != 0.0) ? toward * wr.Y / wr.Q : 0.0;
    out.sum_y += wr.Y;
  }
}

}  // namespace raildyn::vehicle

// docs/theory/vehicle.md#the-linear-wheelset: the linear wheelset the full model reduces to.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <vector>

#include "builders.hpp"
#include "helpers.hpp"
#include "scenarios/sim/cvode_integrator.hpp"
#include "wheelrail/hertz.hpp"
#include "wheelrail/kalker.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

constexpr double kSlope = 0.05;  // cone slope λ: keeps the contact on the crown over ±6 mm

/// Wickens' parameters computed independently of the model's contact code:
/// f11, f22 from hertz_contact + kalker_coefficients at the static wheel load
/// m g / 2, b and λ from the contact table, r0 the spin radius.
struct Wickens {
  double f11, f22, b, lambda, r0, m, iz;
};

Wickens wickens_of(const VehicleModel& model, double wheel_load) {
  const wheelrail::ContactTable& t = model.contact_tables().nominal_table();
  const std::size_t c = t.rows.size() / 2;  // y = 0 (odd grid, symmetric)
  const wheelrail::ContactPoint& p = t.rows[c].wheels[0].contact();
  const wheelrail::ElasticMaterial mat;
  const wheelrail::HertzContact h = wheelrail::hertz_contact(p.hertz_A(), p.hertz_B(), wheel_load, mat);
  const wheelrail::KalkerCoefficients k = wheelrail::kalker_coefficients(h.a / h.b, mat.poisson_ratio);
  const double gab = mat.shear_modulus() * h.a * h.b;
  const double dy = t.rows[c + 1].y - t.rows[c - 1].y;
  const double lambda = (t.rows[c + 1].delta_r() - t.rows[c - 1].delta_r()) / (2.0 * dy);  // Δr = 2 λ y
  return {gab * k.c11, gab * k.c22, p.y, lambda, model.spin_radius(), 1850.0, 967.0};
}

}  // namespace

// With gravitational stiffness, spin and roll-in-radius off and conical wheels,
// the linearized wheelset rows of the full model equal Wickens' equations
// (docs/theory/vehicle.md#the-linear-wheelset) to 1e-6: m ÿ + 2 f22/V ẏ − 2 f22 ψ + k_y y = 0,
// I ψ̈ + 2 f11 b²/V ψ̇ + 2 f11 b λ/r0 y + k_ψ ψ = 0 (f11 ≠ f22 as Kalker gives them).
TEST(Reductions, LinearizedWheelsetRowsAreWickens) {
  const double ky = 1e6, kpsi = 2e6, V = 30.0;
  const VehicleModel model(restrained_wheelset(cone_wheel_rail(kSlope), ky, kpsi, reduced_options()));
  ASSERT_EQ(model.size(), 4u);  // [y, ψ, ẏ, ψ̇]
  const Wickens w = wickens_of(model, 1850.0 * 9.81 / 2.0);
  EXPECT_NEAR(w.lambda, kSlope, 1e-9);  // the cone without roll: Δr = 2λy exactly (docs/theory/wheelrail.md#equivalent-conicity)
  const Eigen::MatrixXd j = jacobian(model, {0, 0, V}, model.initial_state(), 1e-3);
  Eigen::Matrix<double, 2, 4> ref;
  ref << -ky / w.m, 2 * w.f22 / w.m, -2 * w.f22 / (w.m * V), 0.0,
      -2 * w.f11 * w.b * w.lambda / (w.r0 * w.iz), -kpsi / w.iz, 0.0, -2 * w.f11 * w.b * w.b / (w.iz * V);
  for (int r = 0; r < 2; ++r) {
    const double scale = ref.row(r).cwiseAbs().maxCoeff();
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(j(2 + r, c), ref(r, c), 1e-6 * scale) << "row " << r << " col " << c;
  }
  // q̇ = v rows.
  EXPECT_DOUBLE_EQ(j(0, 2), 1.0);
  EXPECT_DOUBLE_EQ(j(1, 3), 1.0);
}

// The restrained wheelset's eigenvalues are the roots of Wickens' quartic
// det(M s² + C s + K) = 0 (coefficients by hand below), and its linear
// critical speed is where the quartic's Routh-Hurwitz determinant changes sign.
TEST(Reductions, RestrainedWheelsetEigenvaluesAreTheQuarticRoots) {
  const double ky = 1e6, kpsi = 2e6;
  const VehicleModel model(restrained_wheelset(cone_wheel_rail(kSlope), ky, kpsi, reduced_options()));
  const Wickens w = wickens_of(model, 1850.0 * 9.81 / 2.0);
  auto quartic = [&](double V) {
    // (m s² + cy s + ky)(I s² + cψ s + kψ) + (2 f22)(2 f11 b λ / r0) = 0
    const double cy = 2 * w.f22 / V, cpsi = 2 * w.f11 * w.b * w.b / V, kc = 4 * w.f22 * w.f11 * w.b * w.lambda / w.r0;
    return std::array<double, 5>{w.m * w.iz, w.m * cpsi + cy * w.iz, w.m * kpsi + cy * cpsi + ky * w.iz,
                                 cy * kpsi + ky * cpsi, ky * kpsi + kc};
  };
  auto model_max_real = [&](double V) {
    const Eigen::MatrixXd j = jacobian(model, {0, 0, V}, model.initial_state(), 1e-3);
    return Eigen::EigenSolver<Eigen::MatrixXd>(j).eigenvalues().real().maxCoeff();
  };
  for (double V : {20.0, 60.0}) {
    const auto a = quartic(V);
    Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
    for (int k = 0; k < 4; ++k) companion(0, k) = -a[static_cast<std::size_t>(k + 1)] / a[0];
    companion.block<3, 3>(1, 0).setIdentity();
    Eigen::VectorXcd roots = Eigen::EigenSolver<Eigen::Matrix4d>(companion).eigenvalues();
    Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(jacobian(model, {0, 0, V}, model.initial_state(), 1e-3))
                               .eigenvalues();
    for (Eigen::Index i = 0; i < 4; ++i) {
      double best = 1e300;
      for (Eigen::Index k = 0; k < 4; ++k) best = std::min(best, std::abs(eig[k] - roots[i]));
      EXPECT_LT(best, 1e-6 * std::abs(roots[i])) << "V " << V << " root " << roots[i];
    }
  }
  // Critical speed: Hurwitz Δ3 = a1 a2 a3 − a0 a3² − a1² a4 = 0 (a_i as above), by bisection;
  // the model's largest real part crosses zero at the same speed.
  auto hurwitz = [&](double V) {
    const auto a = quartic(V);
    return a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[1] * a[1] * a[4];
  };
  auto bisect = [](auto f, double lo, double hi) {
    const bool lo_sign = f(lo) > 0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) > 0) == lo_sign ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  ASSERT_GT(hurwitz(5.0), 0.0);
  ASSERT_LT(hurwitz(400.0), 0.0);
  const double vc_quartic = bisect(hurwitz, 5.0, 400.0);
  const double vc_model = bisect([&](double V) { return -model_max_real(V); }, 5.0, 400.0);
  EXPECT_NEAR(vc_model, vc_quartic, 1e-4 * vc_quartic);
  RecordProperty("critical_speed_m_s", std::to_string(vc_model));
  std::printf("restrained wheelset (ky 1 MN/m, kpsi 2 MN m/rad, cone 0.05): V_c model %.4f m/s, quartic %.4f m/s\n",
              vc_model, vc_quartic);
}

namespace {

/// Kinematic wavelength [m]: V times the mean period between zero crossings of
/// the lateral displacement of body `b` over a run at low speed.
double measured_wavelength(const VehicleModel& model, std::size_t body, double V, double duration) {
  ConstantSpeedSystem sys(model, V);
  std::vector<double> y = model.initial_state();
  for (std::size_t b = 0; b < model.bodies().size(); ++b) y[*model.dof_index(b, Dof::y)] = 1e-3;  // all together
  sim::IntegratorOptions o;
  o.relative_tolerance = 1e-9;
  o.absolute_tolerances = tolerances(model, 1e-7);
  sim::CvodeIntegrator integ(sys, 0.0, y, o);
  std::vector<double> crossings;
  const double dt = 1e-3;
  double prev = y[*model.dof_index(body, Dof::y)], t_prev = 0.0;
  for (double t = dt; t <= duration + 1e-12; t += dt) {
    integ.advance_to(t, y);
    const double cur = y[*model.dof_index(body, Dof::y)];
    if ((prev > 0) != (cur > 0)) crossings.push_back(t_prev + dt * prev / (prev - cur));
    prev = cur;
    t_prev = t;
  }
  if (crossings.size() < 3) throw std::runtime_error("fewer than 3 zero crossings");
  const double period = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  return V * period;
}

}  // namespace

// Free conical wheelset at 5 m/s: Klingel's wavelength 2π sqrt(r0 b/λ) (docs/theory/vehicle.md#the-linear-wheelset, ±0.5 %).
TEST(Reductions, KlingelWavelengthOfAWheelset) {
  const VehicleModel model(restrained_wheelset(cone_wheel_rail(kSlope), 0.0, 0.0, reduced_options()));
  const Wickens w = wickens_of(model, 1850.0 * 9.81 / 2.0);
  const double klingel = 2 * M_PI * std::sqrt(w.r0 * w.b / w.lambda);
  const double measured = measured_wavelength(model, 0, 5.0, 12.0);
  std::printf("wheelset: Klingel %.4f m, measured %.4f m\n", klingel, measured);
  EXPECT_NEAR(measured, klingel, 5e-3 * klingel);
}

// Rigid two-axle bogie (semi-wheelbase a = 1.25 m). docs/theory/vehicle.md#the-linear-wheelset gives
// 2π sqrt(r0 b/λ (1 + a²/b²)), derived with f11 = f22. The same derivation
// (inertia neglected: Σ lateral creep = 0 gives ẏ = Vψ; the yaw balance
// 4ψ̇/V (f11 b² + f22 a²) + 4 f11 b λ y/r0 = 0) with Kalker's f11 ≠ f22 gives
// 2π sqrt(r0 b/λ (1 + f22 a²/(f11 b²))); here f22/f11 = C22/C11 ≈ 0.90, so the
// manual's f11 = f22 form would be 4 % long. Checked to ±0.5 % at 5 m/s.
TEST(Reductions, KlingelWavelengthOfARigidBogie) {
  const double a = 1.25;
  const VehicleModel model(rigid_bogie(cone_wheel_rail(kSlope), a, reduced_options()));
  const Wickens w = wickens_of(model, 1850.0 * 9.81 / 2.0);
  const double klingel = 2 * M_PI * std::sqrt(w.r0 * w.b / w.lambda * (1 + w.f22 * a * a / (w.f11 * w.b * w.b)));
  std::printf("rigid bogie: f22/f11 = %.4f; f11 = f22 form of docs/theory/vehicle.md#the-linear-wheelset %.4f m\n",
              w.f22 / w.f11,
              2 * M_PI * std::sqrt(w.r0 * w.b / w.lambda * (1 + a * a / (w.b * w.b))));
  const double measured = measured_wavelength(model, 0, 5.0, 25.0);
  std::printf("rigid bogie: Klingel %.4f m, measured %.4f m\n", klingel, measured);
  EXPECT_NEAR(measured, klingel, 5e-3 * klingel);
}

// CvodeIntegrator's two methods on systems with known solutions: BDF with Newton
// iterations and Adams with fixed-point iterations (no Jacobian) both reproduce a damped
// oscillator, and on a stiff system Adams is held to stability-limited steps while BDF
// is not (why the vehicle keeps BDF for the hydraulic damper).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "scenarios/sim/cvode_integrator.hpp"

using namespace raildyn;

namespace {

/// x'' + 2 ζ ω x' + ω² x = 0 as y = (x, x'): 5 Hz, ζ = 0.05.
class Oscillator final : public sim::FirstOrderSystem {
 public:
  static constexpr double omega = 2.0 * std::numbers::pi * 5.0, zeta = 0.05;  // [rad/s], [-]
  std::size_t size() const override { return 2; }
  sim::RhsStatus rhs(double, std::span<const double> y, std::span<double> y_dot) const override {
    y_dot[0] = y[1];
    y_dot[1] = -2.0 * zeta * omega * y[1] - omega * omega * y[0];
    return sim::RhsStatus::ok;
  }
  std::string state_name(std::size_t i) const override { return i == 0 ? "x" : "v"; }
  std::string domain_error(double, std::span<const double>) const override { return {}; }
  /// x(t) from x(0) = 1, x'(0) = 0.
  static double exact(double t) {
    const double wd = omega * std::sqrt(1.0 - zeta * zeta), s = zeta * omega;
    return std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
  }
};

/// x'' + 2 ζ ω x' + ω² x = 0 (ω as Oscillator's) with its Jacobian's sparsity pattern,
/// optionally declaring x' = v (kinematic_pairs): BDF then solves its Newton systems on
/// the sparse path, with KLU on the whole matrix or with x eliminated
/// (reduced_linear_solver.hpp).
class SparseOscillator final : public sim::FirstOrderSystem {
 public:
  SparseOscillator(double zeta, bool kinematic) : zeta_(zeta), kinematic_(kinematic) {}
  std::size_t size() const override { return 2; }
  sim::RhsStatus rhs(double, std::span<const double> y, std::span<double> y_dot) const override {
    const double omega = Oscillator::omega;
    y_dot[0] = y[1];
    y_dot[1] = -2.0 * zeta_ * omega * y[1] - omega * omega * y[0];
    return sim::RhsStatus::ok;
  }
  std::string state_name(std::size_t i) const override { return i == 0 ? "x" : "v"; }
  std::string domain_error(double, std::span<const double>) const override { return {}; }
  std::vector<std::pair<std::size_t, std::size_t>> jacobian_pattern() const override {
    return {{0, 1}, {1, 0}, {1, 1}};
  }
  std::size_t kinematic_pairs() const override { return kinematic_ ? 1 : 0; }

 private:
  double zeta_;
  bool kinematic_;
};

/// y' = −λ (y − cos t), λ = 1e4 1/s: after a 0.1 ms transient the solution is
/// (λ² cos t + λ sin t)/(λ² + 1).
class Stiff final : public sim::FirstOrderSystem {
 public:
  std::size_t size() const override { return 1; }
  sim::RhsStatus rhs(double t, std::span<const double> y, std::span<double> y_dot) const override {
    y_dot[0] = -1e4 * (y[0] - std::cos(t));
    return sim::RhsStatus::ok;
  }
  std::string state_name(std::size_t) const override { return "y"; }
  std::string domain_error(double, std::span<const double>) const override { return {}; }
};

sim::IntegratorOptions options(sim::IntegrationMethod method, double rtol, std::vector<double> atol) {
  sim::IntegratorOptions o;
  o.method = method;
  o.relative_tolerance = rtol;
  o.absolute_tolerances = std::move(atol);
  return o;
}

class Methods : public ::testing::TestWithParam<sim::IntegrationMethod> {};

/// The largest |x − x_exact| of the oscillator (x(0) = 1, x'(0) = 0) over ten periods,
/// at the 200 outputs every 10 ms.
double worst_error_over_ten_periods(sim::CvodeIntegrator& integ) {
  std::vector<double> y(2);
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    integ.advance_to(t, y);
    worst = std::max(worst, std::abs(y[0] - Oscillator::exact(t)));
  }
  return worst;
}

}  // namespace

// Ten periods at rtol 1e-8: x within 1e-6 of the exact solution at every 10 ms output
// (global error a few hundred times the local tolerance); the Jacobian only with BDF.
TEST_P(Methods, ReproduceADampedOscillator) {
  const Oscillator system;
  const std::vector<double> y0{1.0, 0.0};
  sim::CvodeIntegrator integ(system, 0.0, y0, options(GetParam(), 1e-8, {1e-10, 1e-9}));
  EXPECT_LT(worst_error_over_ten_periods(integ), 1e-6);
  if (GetParam() == sim::IntegrationMethod::adams) EXPECT_EQ(integ.stats().jacobian_evaluations, 0);
  else EXPECT_GT(integ.stats().jacobian_evaluations, 0);
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, Methods,
                         ::testing::Values(sim::IntegrationMethod::bdf, sim::IntegrationMethod::adams),
                         [](const auto& p) { return p.param == sim::IntegrationMethod::adams ? "adams" : "bdf"; });

// The sparse BDF paths reproduce the oscillator as the dense one does (same tolerance
// and bound as above): the Newton matrix from the linear-system function, KLU on it or
// on its reduction to the rate alone.
TEST(Methods, BdfOnTheSparsePathsReproducesTheOscillator) {
  for (const bool kinematic : {false, true}) {
    const SparseOscillator system(Oscillator::zeta, kinematic);
    sim::CvodeIntegrator integ(system, 0.0, std::vector<double>{1.0, 0.0},
                               options(sim::IntegrationMethod::bdf, 1e-8, {1e-10, 1e-9}));
    EXPECT_LT(worst_error_over_ten_periods(integ), 1e-6) << (kinematic ? "x eliminated" : "KLU on the whole matrix");
    EXPECT_GT(integ.stats().jacobian_evaluations, 0);
    EXPECT_GT(integ.stats().linear_setups, integ.stats().jacobian_evaluations);  // J kept across setups
  }
}

// Overdamped (ζ = 50: eigenvalues −3 141 and −0.31 1/s), so stiff: BDF's steps follow the
// slow mode and the Newton iteration needs the right I − γJ for the fast one. Both paths
// solve the same Newton systems (same J, same γ), so they take the same steps and
// iterations up to rounding (117 steps and 154 iterations each when written); 2 % leaves
// room for rounding only. A wrong γ or a stale J in the reduced matrix costs far more.
TEST(Methods, BothSparsePathsIterateAlikeOnAStiffOscillator) {
  long iterations[2] = {0, 0}, steps[2] = {0, 0};
  double x[2] = {0.0, 0.0};
  for (const bool kinematic : {false, true}) {
    const SparseOscillator system(50.0, kinematic);
    sim::CvodeIntegrator integ(system, 0.0, std::vector<double>{1.0, 0.0},
                               options(sim::IntegrationMethod::bdf, 1e-6, {1e-9, 1e-9}));
    std::vector<double> y(2);
    integ.advance_to(1.0, y);
    iterations[kinematic] = integ.stats().nonlinear_iterations;
    steps[kinematic] = integ.stats().steps;
    x[kinematic] = y[0];
  }
  std::printf("steps %ld / %ld, Newton iterations %ld / %ld (KLU / reduced)\n", steps[0], steps[1], iterations[0],
              iterations[1]);
  EXPECT_NEAR(static_cast<double>(steps[1]), static_cast<double>(steps[0]), 0.02 * static_cast<double>(steps[0]));
  EXPECT_NEAR(static_cast<double>(iterations[1]), static_cast<double>(iterations[0]),
              0.02 * static_cast<double>(iterations[0]));
  EXPECT_NEAR(x[1], x[0], 1e-6 * std::abs(x[0]));
}

// Over 1 s of the stiff system, BDF's step follows the smooth cos t (tens to hundreds of
// steps) while Adams stays within its stability region, h λ of order 1: thousands.
TEST(Methods, AdamsTakesStabilityLimitedStepsOnAStiffSystem) {
  const Stiff system;
  long steps[2] = {0, 0};
  for (const auto method : {sim::IntegrationMethod::bdf, sim::IntegrationMethod::adams}) {
    sim::CvodeIntegrator integ(system, 0.0, std::vector<double>{1.0}, options(method, 1e-6, {1e-9}));
    std::vector<double> y(1);
    integ.advance_to(1.0, y);
    const double lambda = 1e4;
    EXPECT_NEAR(y[0], (lambda * lambda * std::cos(1.0) + lambda * std::sin(1.0)) / (lambda * lambda + 1.0), 1e-5);
    steps[method == sim::IntegrationMethod::adams ? 1 : 0] = integ.stats().steps;
  }
  EXPECT_LT(steps[0], 1000);
  EXPECT_GT(steps[1], 10 * steps[0]);
}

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
class Oscillator final : public sim::OdeSystem {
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

/// y' = −λ (y − cos t), λ = 1e4 1/s: after a 0.1 ms transient the solution is
/// (λ² cos t + λ sin t)/(λ² + 1).
class Stiff final : public sim::OdeSystem {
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

}  // namespace

// Ten periods at rtol 1e-8: x within 1e-6 of the exact solution at every 10 ms output
// (global error a few hundred times the local tolerance); the Jacobian only with BDF.
TEST_P(Methods, ReproduceADampedOscillator) {
  const Oscillator system;
  const std::vector<double> y0{1.0, 0.0};
  sim::CvodeIntegrator integ(system, 0.0, y0, options(GetParam(), 1e-8, {1e-10, 1e-9}));
  std::vector<double> y(2);
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    integ.advance_to(t, y);
    worst = std::max(worst, std::abs(y[0] - Oscillator::exact(t)));
  }
  EXPECT_LT(worst, 1e-6);
  if (GetParam() == sim::IntegrationMethod::adams) EXPECT_EQ(integ.stats().jacobian_evaluations, 0);
  else EXPECT_GT(integ.stats().jacobian_evaluations, 0);
}

INSTANTIATE_TEST_SUITE_P(BdfAndAdams, Methods,
                         ::testing::Values(sim::IntegrationMethod::bdf, sim::IntegrationMethod::adams),
                         [](const auto& p) { return p.param == sim::IntegrationMethod::adams ? "adams" : "bdf"; });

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

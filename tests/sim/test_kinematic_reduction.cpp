// KinematicReduction (scenarios/sim/kinematic_reduction.hpp): solving the BDF
// Newton matrix A = I − γJ of a system with q̇ = v by eliminating q, against
// Eigen's dense LU of the whole A. The two solve the same linear system by
// different factorizations, so they agree to rounding amplified by A's
// condition number: on these well-conditioned matrices (diagonally dominant
// random ones, hs_emu's Newton matrix at a typical step) 1e-10 relative.
// Matrices without the structure must be refused, not solved.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/kinds/vehicle_run/vehicle_system.hpp"
#include "scenarios/sim/grouped_jacobian.hpp"
#include "scenarios/sim/kinematic_reduction.hpp"
#include "scenarios/sim/sparsity_pattern.hpp"
#include "vehicle/equilibrium.hpp"

using namespace raildyn;

namespace {

/// A dense matrix stored as CSC with the pattern of its nonzeros (and the full diagonal).
struct Csc {
  std::size_t n = 0;
  std::vector<long> start, rows;
  std::vector<double> values;
  explicit Csc(const Eigen::MatrixXd& a) : n(static_cast<std::size_t>(a.rows())) {
    start.push_back(0);
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      for (Eigen::Index r = 0; r < a.rows(); ++r)
        if (a(r, c) != 0.0 || r == c) {
          rows.push_back(r);
          values.push_back(a(r, c));
        }
      start.push_back(static_cast<long>(rows.size()));
    }
  }
  sim::CscView view() const { return {n, start, rows, values}; }
};

/// I − γJ for k position-rate pairs and r further states: J's q rows are [0 I 0], the
/// other rows sparse random (a third of the entries), diagonally dominant enough for A.
Eigen::MatrixXd newton_matrix(std::size_t k, std::size_t r, double gamma, unsigned seed) {
  const auto n = static_cast<Eigen::Index>(2 * k + r), kk = static_cast<Eigen::Index>(k);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < kk; ++i) j(i, kk + i) = 1.0;
  for (Eigen::Index i = kk; i < n; ++i)
    for (Eigen::Index c = 0; c < n; ++c)
      if (rng() % 3 == 0) j(i, c) = 50.0 * u(rng);
  return Eigen::MatrixXd::Identity(n, n) - gamma * j;
}

double relative_error(const std::vector<double>& x, const Eigen::VectorXd& expected) {
  return (Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())) - expected).norm() /
         expected.norm();
}

}  // namespace

TEST(KinematicReduction, SolvesLikeADenseLuOfTheWholeMatrix) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::size_t k = 6, r = 5;
    const Eigen::MatrixXd a = newton_matrix(k, r, 0.01 * seed, seed);
    const Csc csc(a);
    sim::KinematicReduction reduction(k);
    ASSERT_EQ(reduction.setup(csc.view()), "");
    EXPECT_EQ(reduction.reduced_size(), k + r);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
    const Eigen::VectorXd expected = a.partialPivLu().solve(b);
    std::vector<double> x(b.size()), in(b.data(), b.data() + b.size());
    ASSERT_TRUE(reduction.solve(in, x));
    EXPECT_LT(relative_error(x, expected), 1e-10) << "seed " << seed;
    ASSERT_TRUE(reduction.solve(in, in));  // in place, as CVODE may call it
    EXPECT_LT(relative_error(in, expected), 1e-10) << "seed " << seed;
  }
}

TEST(KinematicReduction, ANewGammaAndANewPatternAreFollowed) {
  const std::size_t k = 4, r = 3;
  sim::KinematicReduction reduction(k);
  for (unsigned seed : {3u, 4u, 5u}) {  // each a different pattern and γ
    const Eigen::MatrixXd a = newton_matrix(k, r, 0.003 * seed, seed);
    const Csc csc(a);
    ASSERT_EQ(reduction.setup(csc.view()), "");
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
    std::vector<double> x(b.size()), in(b.data(), b.data() + b.size());
    ASSERT_TRUE(reduction.solve(in, x));
    EXPECT_LT(relative_error(x, a.partialPivLu().solve(b)), 1e-10) << "seed " << seed;
  }
}

TEST(KinematicReduction, RefusesMatricesWithoutTheStructure) {
  const std::size_t k = 3, r = 2;
  const Eigen::MatrixXd good = newton_matrix(k, r, 0.01, 9);
  Eigen::MatrixXd coupled = good;
  coupled(1, 7) = 0.5;  // position 1 depending on a further state
  Eigen::MatrixXd diagonal = good;
  diagonal(2, 2) = 1.1;
  Eigen::MatrixXd two_gammas = good;
  two_gammas(2, k + 2) = -0.02;
  for (const auto& [a, what] : {std::pair{coupled, "row 1 (a position) depends on column 7"},
                                std::pair{diagonal, "row 2: diagonal"}, std::pair{two_gammas, "row 2: entry at its rate"}}) {
    sim::KinematicReduction reduction(k);
    const std::string why = reduction.setup(Csc(a).view());
    EXPECT_NE(why.find(what), std::string::npos) << why;
  }
}

// A zero pivot in a refactorization (the pivots of the first factorization kept) is
// recoverable: CVODE may retry with another γ. A structural refusal is not.
// One pair and one further state: S = [[b + γa, c], [e + γd, f]] on (v, z).
TEST(KinematicReduction, AZeroPivotIsRecoverableAStructuralErrorIsNot) {
  const double gamma = 0.1;
  auto matrix = [&](double b) {
    Eigen::MatrixXd a(3, 3);
    a << 1.0, -gamma, 0.0,  //
        0.5, b, 1.0,        //
        0.2, 1.0, 4.0;
    return a;
  };
  sim::KinematicReduction reduction(1);
  ASSERT_EQ(reduction.setup(Csc(matrix(5.0)).view()), "");  // diagonal pivots: 5.05, then 4 − 1/5.05
  Csc singular(matrix(5.0));
  singular.values[1] = 0.5;   // A(1, 0) = a: keeps the pattern
  singular.values[4] = -0.05; // A(1, 1) = b, so that S(0, 0) = b + γa = 0 exactly
  const std::string why = reduction.setup(singular.view());
  EXPECT_NE(why.find("zero pivot"), std::string::npos) << why;
  EXPECT_TRUE(reduction.last_failure_recoverable());
  Eigen::MatrixXd coupled = matrix(5.0);
  coupled(0, 2) = 0.3;
  EXPECT_NE(reduction.setup(Csc(coupled).view()), "");
  EXPECT_FALSE(reduction.last_failure_recoverable());
}

TEST(KinematicReduction, SolvesHsEmusNewtonMatrixOnFewerUnknowns) {
  const vehicle::VehicleModel model(input::load_vehicle_file(
      std::string(RAILDYN_SOURCE_DIR) + "/scenarios/vehicles/hs_emu.yaml", {{"yaw_damper", "hydraulic"}}));
  const vehicle_run::VehicleSystem system(model, {300.0 / 3.6, 0.0, 0.0});
  const std::size_t n = model.size();
  std::vector<double> y = vehicle::static_equilibrium(model, system.op(0.0), model.initial_state()).y;
  for (std::size_t i = 0; i < n; ++i) y[i] += (i % 2 ? 0.2 : -0.1) * model.state_info(i).typical_magnitude;
  const sim::SparsityPattern pattern = sim::make_sparsity_pattern(n, system.jacobian_pattern());
  std::vector<double> f0(n), h(n), values(pattern.nonzeros());
  ASSERT_EQ(system.rhs(0.0, y, f0), sim::RhsStatus::ok);
  for (std::size_t j = 0; j < n; ++j) h[j] = 1e-6 * model.state_info(j).typical_magnitude;
  sim::GroupedDifferenceJacobian jacobian(pattern);
  ASSERT_EQ(jacobian.evaluate(system, 0.0, y, f0, h, values), sim::RhsStatus::ok);
  const double gamma = 1e-4;  // a typical BDF step's h·β at 300 km/h [s]
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t p = pattern.column_start[c]; p < pattern.column_start[c + 1]; ++p)
      a(static_cast<Eigen::Index>(pattern.rows[p]), static_cast<Eigen::Index>(c)) -= gamma * values[p];
  // The CSC of A on the Jacobian's own pattern, as CVODE hands it over.
  Csc csc(Eigen::MatrixXd::Zero(0, 0));
  csc.n = n;
  csc.start.assign(pattern.column_start.begin(), pattern.column_start.end());
  csc.rows.assign(pattern.rows.begin(), pattern.rows.end());
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t p = pattern.column_start[c]; p < pattern.column_start[c + 1]; ++p)
      csc.values.push_back(a(static_cast<Eigen::Index>(pattern.rows[p]), static_cast<Eigen::Index>(c)));
  sim::KinematicReduction reduction(system.kinematic_pairs());
  ASSERT_EQ(reduction.setup(csc.view()), "");
  EXPECT_EQ(reduction.reduced_size(), n - model.num_q());
  EXPECT_LT(reduction.reduced_nonzeros(), pattern.nonzeros() * 2 / 3);
  std::printf("hs_emu Newton matrix: %zu unknowns, %zu entries; reduced: %zu, %zu\n", n, pattern.nonzeros(),
              reduction.reduced_size(), reduction.reduced_nonzeros());
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) b[static_cast<Eigen::Index>(i)] = model.state_info(i).typical_magnitude;
  std::vector<double> x(n), in(b.data(), b.data() + n);
  ASSERT_TRUE(reduction.solve(in, x));
  EXPECT_LT(relative_error(x, a.partialPivLu().solve(b)), 1e-10);
}

// KinematicReduction (scenarios/sim/kinematic_reduction.hpp): solving the BDF
// Newton matrix A = I − γJ of a system with q̇ = v by eliminating q, from J and γ,
// against Eigen's dense LU of the whole A. The two solve the same linear system by
// different factorizations, so they agree to rounding amplified by A's
// condition number: on these well-conditioned matrices (diagonally dominant
// random ones, hs_emu's Newton matrix at a typical step) 1e-10 relative.
// Matrices without the structure must be refused, not solved.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/vehicle_run/vehicle_system.hpp"
#include "scenarios/sim/grouped_jacobian.hpp"
#include "scenarios/sim/kinematic_reduction.hpp"
#include "scenarios/sim/sparsity_pattern.hpp"
#include "vehicle/equilibrium.hpp"

using namespace raildyn;

namespace {

/// A dense matrix as a sparsity pattern of its nonzeros (and the full diagonal, as
/// make_sparsity_pattern gives it) with the values on it.
struct Sparse {
  sim::SparsityPattern pattern;
  std::vector<double> values;
  explicit Sparse(const Eigen::MatrixXd& a) {
    pattern.size = static_cast<std::size_t>(a.rows());
    pattern.column_start.push_back(0);
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      for (Eigen::Index r = 0; r < a.rows(); ++r)
        if (a(r, c) != 0.0 || r == c) {
          pattern.rows.push_back(static_cast<std::size_t>(r));
          values.push_back(a(r, c));
        }
      pattern.column_start.push_back(pattern.rows.size());
    }
  }
};

/// J for k position-rate pairs and r further states: the q rows are [0 I 0], the other
/// rows sparse random (a third of the entries), small enough for I − γJ to be regular.
Eigen::MatrixXd jacobian(std::size_t k, std::size_t r, unsigned seed) {
  const auto n = static_cast<Eigen::Index>(2 * k + r), kk = static_cast<Eigen::Index>(k);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < kk; ++i) j(i, kk + i) = 1.0;
  for (Eigen::Index i = kk; i < n; ++i)
    for (Eigen::Index c = 0; c < n; ++c)
      if (rng() % 3 == 0) j(i, c) = 50.0 * u(rng);
  return j;
}

Eigen::MatrixXd newton_matrix(const Eigen::MatrixXd& j, double gamma) {
  return Eigen::MatrixXd::Identity(j.rows(), j.cols()) - gamma * j;
}

double relative_error(const std::vector<double>& x, const Eigen::VectorXd& expected) {
  return (Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())) - expected).norm() /
         expected.norm();
}

}  // namespace

TEST(KinematicReduction, SolvesLikeADenseLuOfTheWholeMatrix) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::size_t k = 6, r = 5;
    const double gamma = 0.01 * seed;
    const Sparse j(jacobian(k, r, seed));
    const Eigen::MatrixXd a = newton_matrix(jacobian(k, r, seed), gamma);
    sim::KinematicReduction reduction(k);
    ASSERT_EQ(reduction.setup(j.pattern, j.values, gamma), "");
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
    const Sparse j(jacobian(k, r, seed));
    const Eigen::MatrixXd a = newton_matrix(jacobian(k, r, seed), 0.003 * seed);
    ASSERT_EQ(reduction.setup(j.pattern, j.values, 0.003 * seed), "");
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
    std::vector<double> x(b.size()), in(b.data(), b.data() + b.size());
    ASSERT_TRUE(reduction.solve(in, x));
    EXPECT_LT(relative_error(x, a.partialPivLu().solve(b)), 1e-10) << "seed " << seed;
  }
}

TEST(KinematicReduction, RefusesMatricesWithoutTheStructure) {
  const std::size_t k = 3, r = 2;
  const Eigen::MatrixXd good = jacobian(k, r, 9);
  Eigen::MatrixXd coupled = good;
  coupled(1, 7) = 0.5;  // position 1 depending on a further state
  Eigen::MatrixXd on_itself = good;
  on_itself(2, 2) = -0.1;
  Eigen::MatrixXd scaled_rate = good;
  scaled_rate(2, k + 2) = 2.0;
  Eigen::MatrixXd no_rate = good;
  no_rate(0, k) = 0.0;  // and so not in the pattern
  for (const auto& [j, what] :
       {std::pair{coupled, "row 1 (a position) depends on column 7"}, std::pair{on_itself, "row 2 (a position) depends on column 2"},
        std::pair{scaled_rate, "row 2: derivative by its rate 2"}, std::pair{no_rate, "row 0 lacks its rate entry"}}) {
    sim::KinematicReduction reduction(k);
    const Sparse sparse(j);
    const std::string why = reduction.setup(sparse.pattern, sparse.values, 0.01);
    EXPECT_NE(why.find(what), std::string::npos) << why;
    EXPECT_FALSE(reduction.last_failure_recoverable());
    std::vector<double> x(sparse.pattern.size, 0.0);
    EXPECT_FALSE(reduction.solve(x, x));  // no solve without a successful setup
  }
}

// A zero pivot in a refactorization (the pivots of the first factorization kept) is
// recoverable: CVODE may retry with another γ; so is a singular block of further
// states. A structural refusal is not. γ = 0.5 (exact) throughout.
TEST(KinematicReduction, SingularPivotsAreRecoverableAStructuralErrorIsNot) {
  const double gamma = 0.5;
  // Two pairs, no further state: T = S = I − γ J_vv − γ² J_vq P on (v0, v1),
  // S00 = 1 − γ J22 − γ² J20.
  auto two_pairs = [](double j20, double j22) {
    Eigen::MatrixXd j(4, 4);
    j << 0.0, 0.0, 1.0, 0.0,  //
        0.0, 0.0, 0.0, 1.0,   //
        j20, 1.0, j22, 1.0,   //
        -1.0, 1.0, -2.0, -6.0;
    return j;
  };
  sim::KinematicReduction reduction(2);
  const Sparse first(two_pairs(-4.0, -8.0));  // S = [[6, −0.75], [1.25, 3.75]]: pivot S00 = 6
  ASSERT_EQ(reduction.setup(first.pattern, first.values, gamma), "");
  EXPECT_EQ(reduction.local_blocks(), 0u);
  const Sparse singular(two_pairs(2.0, 1.0));  // same pattern, S00 = 1 − 0.5 − 0.5 = 0 exactly
  const std::string why = reduction.setup(singular.pattern, singular.values, gamma);
  EXPECT_NE(why.find("zero pivot"), std::string::npos) << why;
  EXPECT_TRUE(reduction.last_failure_recoverable());
  Eigen::MatrixXd coupled = two_pairs(-4.0, -8.0);
  coupled(0, 3) = 0.3;
  const Sparse structural(coupled);
  EXPECT_NE(reduction.setup(structural.pattern, structural.values, gamma), "");
  EXPECT_FALSE(reduction.last_failure_recoverable());

  // One pair and one further state z, a block of its own: S_zz = 1 − γ J22.
  auto with_state = [](double j22) {
    Eigen::MatrixXd j(3, 3);
    j << 0.0, 1.0, 0.0,  //
        -4.0, -8.0, 1.0, //
        -1.0, -2.0, j22;
    return j;
  };
  sim::KinematicReduction local(1);
  const Sparse regular(with_state(-6.0));
  ASSERT_EQ(local.setup(regular.pattern, regular.values, gamma), "");
  EXPECT_EQ(local.local_blocks(), 1u);
  EXPECT_EQ(local.factorized_size(), 1u);
  const Sparse singular_block(with_state(2.0));  // S_zz = 1 − 0.5 · 2 = 0
  const std::string block_why = local.setup(singular_block.pattern, singular_block.values, gamma);
  EXPECT_NE(block_why.find("block of states 2..2 is singular"), std::string::npos) << block_why;
  EXPECT_TRUE(local.last_failure_recoverable());
}

// Further states in groups small enough to be eliminated on their own (two of three
// states) and in one too large for it (all coupled): the same solution either way.
TEST(KinematicReduction, LocalBlocksAndKeptStatesSolveAlike) {
  const std::size_t k = 4;
  for (const std::size_t groups : {1u, 4u}) {
    const std::size_t size = groups == 1 ? sim::KinematicReduction::kMaxLocalBlock + 2 : 3;
    const std::size_t r = groups * size, n = 2 * k + r;
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < k; ++i) j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k + i)) = 1.0;
    for (std::size_t i = k; i < n; ++i)
      for (std::size_t c = 0; c < 2 * k; ++c)
        if (rng() % 2 == 0) j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = 30.0 * u(rng);
    for (std::size_t i = 2 * k; i < n; ++i) {  // each group a chain: i depends on i − 1 within it
      const std::size_t first = 2 * k + (i - 2 * k) / size * size;
      j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = -200.0;
      if (i > first) j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i - 1)) = 80.0 * u(rng);
      for (std::size_t c = k; c < 2 * k; ++c)  // the rates depend on the further states
        if (rng() % 2 == 0) j(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(i)) = 10.0 * u(rng);
    }
    const double gamma = 0.01;
    const Sparse sparse(j);
    sim::KinematicReduction reduction(k);
    ASSERT_EQ(reduction.setup(sparse.pattern, sparse.values, gamma), "");
    EXPECT_EQ(reduction.local_blocks(), groups == 1 ? 0u : groups);
    EXPECT_EQ(reduction.factorized_size(), groups == 1 ? k + r : k);
    const Eigen::MatrixXd a = newton_matrix(j, gamma);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), 2.0, -1.0);
    std::vector<double> x(b.data(), b.data() + b.size());
    ASSERT_TRUE(reduction.solve(x, x));
    EXPECT_LT(relative_error(x, a.partialPivLu().solve(b)), 1e-10) << groups << " groups";
  }
}

TEST(KinematicReduction, SolvesHsEmusNewtonMatrixOnFewerUnknowns) {
  const vehicle::VehicleModel model(input::load_vehicle_file(
      std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/vehicles/hs_emu.yaml", {{"yaw_damper", "hydraulic"}}));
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
  sim::KinematicReduction reduction(system.kinematic_pairs());
  ASSERT_EQ(reduction.setup(pattern, values, gamma), "");
  EXPECT_EQ(reduction.reduced_size(), n - model.num_q());
  // Each yaw damper's states a block of their own, the rates kept for KLU.
  EXPECT_EQ(reduction.local_blocks(), 4u);
  EXPECT_EQ(reduction.factorized_size(), model.num_q());
  EXPECT_LT(reduction.reduced_nonzeros(), pattern.nonzeros() / 3);
  std::size_t position_columns = 0;  // J_rq: entries of the q columns outside the q rows
  for (std::size_t c = 0; c < model.num_q(); ++c)
    for (std::size_t p = pattern.column_start[c]; p < pattern.column_start[c + 1]; ++p)
      position_columns += pattern.rows[p] >= model.num_q();
  std::printf("hs_emu Newton matrix: %zu unknowns, %zu entries; after the positions %zu; KLU's: %zu, %zu entries; "
              "J_rq %zu of %zu\n",
              n, pattern.nonzeros(), reduction.reduced_size(), reduction.factorized_size(),
              reduction.reduced_nonzeros(), position_columns, reduction.reduced_size() * model.num_q());
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) b[static_cast<Eigen::Index>(i)] = model.state_info(i).typical_magnitude;
  std::vector<double> x(n), in(b.data(), b.data() + n);
  ASSERT_TRUE(reduction.solve(in, x));
  EXPECT_LT(relative_error(x, a.partialPivLu().solve(b)), 1e-10);
}

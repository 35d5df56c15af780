// The small dense kernels of the Newton solve (scenarios/sim/small_dense.hpp) against
// Eigen's own LU inverse and product on the same matrices. Gauss–Jordan and LU round
// differently, so the inverses agree to rounding times the condition number: these
// diagonally dominant matrices have condition numbers below 10, so 1e-13 relative.
// The product sums each entry in column order as Eigen's coefficient-wise product
// does for these sizes; 1e-15 relative leaves room for a different order only.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <tuple>

#include "scenarios/sim/small_dense.hpp"

using namespace raildyn;

namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = u(rng);
  return m;
}

}  // namespace

TEST(SmallDense, InverseMatchesEigensForEverySizeUpToEight) {
  for (Eigen::Index n = 1; n <= 8; ++n) {
    // Diagonally dominant, with the largest entry of the first column off the
    // diagonal so that the pivoting swaps rows.
    Eigen::MatrixXd a = random_matrix(n, n, static_cast<unsigned>(n)) + 4.0 * Eigen::MatrixXd::Identity(n, n);
    if (n > 1) a(n - 1, 0) = 6.0;
    const Eigen::MatrixXd expected = a.partialPivLu().inverse();
    Eigen::MatrixXd work = a, inverse(n, n);
    ASSERT_TRUE(sim::invert_small(work, inverse)) << n;
    EXPECT_LT((inverse - expected).norm(), 1e-13 * expected.norm()) << n;
    EXPECT_LT((a * inverse - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-13) << n;
  }
}

TEST(SmallDense, ASingularMatrixIsRefused) {
  Eigen::MatrixXd a(3, 3);
  a << 1.0, 2.0, 3.0,  //
      2.0, 4.0, 6.0,   // twice the first row
      0.5, 1.0, 7.0;
  Eigen::MatrixXd inverse(3, 3);
  EXPECT_FALSE(sim::invert_small(a, inverse));
  Eigen::MatrixXd not_finite = Eigen::MatrixXd::Identity(2, 2);
  not_finite(0, 0) = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd inverse2(2, 2);
  EXPECT_FALSE(sim::invert_small(not_finite, inverse2));
}

TEST(SmallDense, ProductMatchesEigens) {
  for (const auto& [rows, inner, cols] : {std::tuple{4, 4, 12}, std::tuple{12, 4, 4}, std::tuple{12, 4, 12},
                                          std::tuple{1, 1, 1}, std::tuple{7, 3, 5}}) {
    const Eigen::MatrixXd a = random_matrix(rows, inner, 3), b = random_matrix(inner, cols, 4);
    Eigen::MatrixXd c = Eigen::MatrixXd::Constant(rows, cols, 99.0);  // overwritten, not added to
    sim::multiply_small(a, b, c);
    const Eigen::MatrixXd expected = a * b;
    EXPECT_LT((c - expected).norm(), 1e-15 * expected.norm() * inner) << rows << "x" << inner << "x" << cols;
  }
}

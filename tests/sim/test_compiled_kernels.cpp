// The compiled vector and sparse-matrix kernels (scenarios/sim/compiled_kernels.hpp)
// against SUNDIALS' own on the same data: a vector with the library's operation
// table and one with the compiled kernels get the same calls. The library is the
// independent computation; the two may differ by rounding only (the library
// computes some cases in another order, e.g. a (x + y) for a = b, and the
// compiler may fuse a multiply-add), so elements agree to 4 ε of the terms'
// magnitudes and the norms to 1e-14 relative.
#include <gtest/gtest.h>

#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "scenarios/sim/compiled_kernels.hpp"
#include "scenarios/sim/sundials_compat.hpp"

using namespace raildyn;

namespace {

constexpr sunindextype kLength = 57;  // odd, not a multiple of any vector width
constexpr double kEps = std::numeric_limits<double>::epsilon();

class CompiledKernels : public ::testing::Test {
 protected:
  void SetUp() override { ctx_ = sim::make_sun_context(); }
  void TearDown() override {
    for (N_Vector v : vectors_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  /// A vector of values in ±[0.5, 2] × 10^(-3..3) with the library's kernels, or the compiled ones.
  N_Vector random_vector(bool compiled, unsigned seed) {
    N_Vector v = N_VNew_Serial(kLength, ctx_);
    if (compiled) sim::install_compiled_vector_kernels(v);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> mantissa(0.5, 2.0);
    std::uniform_int_distribution<int> exponent(-3, 3), sign(0, 1);
    for (sunindextype i = 0; i < kLength; ++i)
      NV_Ith_S(v, i) = (sign(rng) ? 1.0 : -1.0) * mantissa(rng) * std::pow(10.0, exponent(rng));
    vectors_.push_back(v);
    return v;
  }
  /// The same data with the library's and with the compiled kernels.
  std::pair<N_Vector, N_Vector> pair(unsigned seed) { return {random_vector(false, seed), random_vector(true, seed)}; }

  static void expect_close(N_Vector library, N_Vector compiled, N_Vector scale, const char* what) {
    for (sunindextype i = 0; i < kLength; ++i)
      EXPECT_NEAR(NV_Ith_S(compiled, i), NV_Ith_S(library, i), 4 * kEps * std::abs(NV_Ith_S(scale, i)) + 1e-300)
          << what << " at " << i;
  }

  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> vectors_;
};

TEST_F(CompiledKernels, LinearSumAndScaleMatchTheLibraryInEveryCase) {
  // The library has special paths for a, b = ±1, a = ±b and in-place results.
  const double cases[][2] = {{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {0.3, 1.0}, {1.0, -0.7},
                             {-1.0, 2.5}, {0.4, 0.4}, {0.4, -0.4}, {1.7, -3.1}};
  for (const auto& [a, b] : cases) {
    auto [x0, x1] = pair(1);
    auto [y0, y1] = pair(2);
    auto [z0, z1] = pair(3);
    N_Vector terms = random_vector(false, 4);  // |a x| + |b y|, the rounding scale
    for (sunindextype i = 0; i < kLength; ++i)
      NV_Ith_S(terms, i) = std::abs(a * NV_Ith_S(x0, i)) + std::abs(b * NV_Ith_S(y0, i));
    N_VLinearSum(a, x0, b, y0, z0);
    N_VLinearSum(a, x1, b, y1, z1);
    expect_close(z0, z1, terms, "z = a x + b y");
    N_VLinearSum(a, x0, b, y0, y0);  // in place, y = a x + b y
    N_VLinearSum(a, x1, b, y1, y1);
    expect_close(y0, y1, terms, "y = a x + b y");
    N_VLinearSum(a, x0, b, z0, x0);  // in place, x = a x + b z
    N_VLinearSum(a, x1, b, z1, x1);
    for (sunindextype i = 0; i < kLength; ++i)
      EXPECT_NEAR(NV_Ith_S(x1, i), NV_Ith_S(x0, i), 8 * kEps * (std::abs(NV_Ith_S(x0, i)) + 1e4));
  }
  auto [x0, x1] = pair(5);
  N_VScale(-2.5, x0, x0);
  N_VScale(-2.5, x1, x1);
  expect_close(x0, x1, x0, "x = c x");
}

TEST_F(CompiledKernels, ElementwiseKernelsAndNormsMatchTheLibrary) {
  auto [x0, x1] = pair(11);
  auto [w0, w1] = pair(12);
  auto [z0, z1] = pair(13);
  EXPECT_NEAR(N_VWrmsNorm(x1, w1), N_VWrmsNorm(x0, w0), 1e-14 * N_VWrmsNorm(x0, w0));
  EXPECT_NEAR(N_VWSqrSumLocal(x1, w1), N_VWSqrSumLocal(x0, w0), 1e-14 * N_VWSqrSumLocal(x0, w0));
  EXPECT_EQ(N_VMaxNorm(x1), N_VMaxNorm(x0));
  EXPECT_EQ(N_VMin(x1), N_VMin(x0));
  N_VProd(x0, w0, z0);
  N_VProd(x1, w1, z1);
  expect_close(z0, z1, z0, "x w");
  N_VAbs(x0, z0);
  N_VAbs(x1, z1);
  expect_close(z0, z1, z0, "|x|");
  N_VInv(x0, z0);
  N_VInv(x1, z1);
  expect_close(z0, z1, z0, "1/x");
  N_VAddConst(x0, 0.25, z0);
  N_VAddConst(x1, 0.25, z1);
  expect_close(z0, z1, z0, "x + b");
  N_VConst(-3.5, z0);
  N_VConst(-3.5, z1);
  expect_close(z0, z1, z0, "c");
}

TEST_F(CompiledKernels, FusedCombinationsMatchTheLibraryAlsoInPlace) {
  // z = Σ c_k X_k with z = X_0 (CVODE's predictor and corrector use it in place).
  double c[3] = {0.7, -1.0, 2.5};
  auto [a0, a1] = pair(21);
  auto [b0, b1] = pair(22);
  auto [d0, d1] = pair(23);
  N_Vector terms = random_vector(false, 24);
  for (sunindextype i = 0; i < kLength; ++i)
    NV_Ith_S(terms, i) = std::abs(c[0] * NV_Ith_S(a0, i)) + std::abs(c[1] * NV_Ith_S(b0, i)) +
                         std::abs(c[2] * NV_Ith_S(d0, i));
  N_Vector X0[3] = {a0, b0, d0}, X1[3] = {a1, b1, d1};
  ASSERT_EQ(N_VLinearCombination(3, c, X0, a0), 0);
  ASSERT_EQ(N_VLinearCombination(3, c, X1, a1), 0);
  expect_close(a0, a1, terms, "x0 = sum c x");
  // Z_k = a_k x + Y_k, in place (Y = Z) and not.
  auto [x0, x1] = pair(25);
  auto [y0, y1] = pair(26);
  auto [u0, u1] = pair(27);
  N_Vector Y0[2] = {y0, u0}, Y1[2] = {y1, u1};
  for (sunindextype i = 0; i < kLength; ++i)
    NV_Ith_S(terms, i) = 3 * std::abs(NV_Ith_S(x0, i)) + std::abs(NV_Ith_S(y0, i)) + std::abs(NV_Ith_S(u0, i));
  ASSERT_EQ(N_VScaleAddMulti(2, c, x0, Y0, Y0), 0);
  ASSERT_EQ(N_VScaleAddMulti(2, c, x1, Y1, Y1), 0);
  expect_close(y0, y1, terms, "y0 = a0 x + y0");
  expect_close(u0, u1, terms, "y1 = a1 x + y1");
}

TEST_F(CompiledKernels, ClonesInheritTheCompiledKernels) {
  N_Vector v = random_vector(true, 31), library = random_vector(false, 31);
  // The comparisons above compare two different kernels, not the library with itself.
  EXPECT_NE(v->ops->nvwrmsnorm, library->ops->nvwrmsnorm);
  EXPECT_NE(v->ops->nvlinearsum, library->ops->nvlinearsum);
  N_Vector w = N_VClone(v);
  EXPECT_EQ(w->ops->nvwrmsnorm, v->ops->nvwrmsnorm);
  EXPECT_EQ(w->ops->nvlinearcombination, v->ops->nvlinearcombination);
  N_VDestroy(w);
}

// A 5 × 5 CSC matrix with or without its full diagonal.
SUNMatrix sparse(SUNContext ctx, bool full_diagonal, bool compiled) {
  // Column j holds rows {j, (j + 2) mod 5}, except column 3 without its diagonal when asked.
  SUNMatrix A = SUNSparseMatrix(5, 5, 12, CSC_MAT, ctx);
  if (compiled) sim::install_compiled_sparse_kernels(A);
  sunindextype* start = SUNSparseMatrix_IndexPointers(A);
  sunindextype* rows = SUNSparseMatrix_IndexValues(A);
  double* values = SUNSparseMatrix_Data(A);
  sunindextype k = 0;
  for (sunindextype j = 0; j < 5; ++j) {
    start[j] = k;
    std::vector<sunindextype> r = {j, (j + 2) % 5};
    if (!full_diagonal && j == 3) r = {(j + 2) % 5};
    std::sort(r.begin(), r.end());
    for (sunindextype i : r) {
      rows[k] = i;
      values[k] = 0.1 * static_cast<double>(k + 1) - 0.35;
      ++k;
    }
  }
  start[5] = k;
  return A;
}

void expect_same(SUNMatrix A, SUNMatrix B) {
  ASSERT_EQ(SUNSparseMatrix_IndexPointers(A)[5], SUNSparseMatrix_IndexPointers(B)[5]);
  for (sunindextype j = 0; j <= 5; ++j)
    EXPECT_EQ(SUNSparseMatrix_IndexPointers(A)[j], SUNSparseMatrix_IndexPointers(B)[j]);
  for (sunindextype k = 0; k < SUNSparseMatrix_IndexPointers(A)[5]; ++k) {
    EXPECT_EQ(SUNSparseMatrix_IndexValues(A)[k], SUNSparseMatrix_IndexValues(B)[k]);
    EXPECT_EQ(SUNSparseMatrix_Data(A)[k], SUNSparseMatrix_Data(B)[k]);  // c v + 1: one rounding in both
  }
}

TEST_F(CompiledKernels, SparseScaleAddIdentityCopyAndZeroMatchTheLibrary) {
  for (bool full_diagonal : {true, false}) {  // without it: the library's restructuring fallback
    SUNMatrix library = sparse(ctx_, full_diagonal, false), compiled = sparse(ctx_, full_diagonal, true);
    ASSERT_EQ(SUNMatScaleAddI(-0.3, library), 0);
    ASSERT_EQ(SUNMatScaleAddI(-0.3, compiled), 0);
    expect_same(library, compiled);
    SUNMatrix library_copy = SUNMatClone(library), compiled_copy = SUNMatClone(compiled);
    EXPECT_EQ(compiled_copy->ops->scaleaddi, compiled->ops->scaleaddi);  // the clone keeps the kernels
    EXPECT_NE(compiled_copy->ops->scaleaddi, library_copy->ops->scaleaddi);
    ASSERT_EQ(SUNMatCopy(library, library_copy), 0);
    ASSERT_EQ(SUNMatCopy(compiled, compiled_copy), 0);
    expect_same(library_copy, compiled_copy);
    ASSERT_EQ(SUNMatZero(library), 0);
    ASSERT_EQ(SUNMatZero(compiled), 0);
    expect_same(library, compiled);
    for (SUNMatrix m : {library, compiled, library_copy, compiled_copy}) SUNMatDestroy(m);
  }
}

}  // namespace

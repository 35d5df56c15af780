#include "scenarios/sim/compiled_kernels.hpp"

#include <sunmatrix/sunmatrix_sparse.h>

#include "scenarios/sim/sundials_compat.hpp"
#include "scenarios/sim/vector_clones.hpp"

#include <algorithm>
#include <cmath>

namespace raildyn::sim {

namespace {

using Real = sun_real;

// The element-wise kernels below carry an AVX2 clone (vector_clones.hpp).

Real* data(N_Vector v) { return NV_DATA_S(v); }
sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// z = a x + b y (z may be x or y).
RAILDYN_VECTOR_CLONES void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(Real c, N_Vector z) { std::fill_n(data(z), length(z), c); }

RAILDYN_VECTOR_CLONES void scale(Real c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = c * xd[i];
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, Real b, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

// Σ (x_i w_i)²
Real weighted_square_sum(N_Vector x, N_Vector w) {
  const Real *xd = data(x), *wd = data(w);
  Real sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

Real weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<Real>(length(x)));
}

Real max_norm(N_Vector x) {
  const Real* xd = data(x);
  Real m = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) m = std::max(m, std::abs(xd[i]));
  return m;
}

Real minimum(N_Vector x) {
  const Real* xd = data(x);
  Real m = xd[0];
  for (sunindextype i = 1, n = length(x); i < n; ++i) m = std::min(m, xd[i]);
  return m;
}

// z = Σ c_k X_k; z may be X_0. Element by element, so every X_k[i] is read before z[i] is written.
RAILDYN_VECTOR_CLONES int linear_combination(int count, Real* c, N_Vector* X, N_Vector z) {
  Real* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) {
    Real s = c[0] * data(X[0])[i];
    for (int k = 1; k < count; ++k) s += c[k] * data(X[k])[i];
    zd[i] = s;
  }
  return 0;
}

// Z_k = a_k x + Y_k; Z may be Y.
RAILDYN_VECTOR_CLONES int scale_add_multi(int count, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const Real* xd = data(x);
  for (int k = 0; k < count; ++k) {
    const Real* yd = data(Y[k]);
    Real* zd = data(Z[k]);
    for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

// The library's sparse kernels, for the cases the compiled ones pass on: the same
// for every sparse matrix, captured (once, thread-safely) from the first one prepared.
struct LibrarySparse {
  SUNMatrix (*clone)(SUNMatrix) = nullptr;
  int (*copy)(SUNMatrix, SUNMatrix) = nullptr;
  int (*scale_add_identity)(Real, SUNMatrix) = nullptr;
};
const LibrarySparse& library_sparse(SUNMatrix_Ops first = nullptr) {
  static const LibrarySparse kernels{first->clone, first->copy, first->scaleaddi};
  return kernels;
}

sunindextype stored(SUNMatrix A) { return SM_INDEXPTRS_S(A)[SM_NP_S(A)]; }

int sparse_zero(SUNMatrix A) {
  std::fill_n(SM_DATA_S(A), SM_NNZ_S(A), 0.0);
  std::fill_n(SM_INDEXVALS_S(A), SM_NNZ_S(A), 0);
  std::fill_n(SM_INDEXPTRS_S(A), SM_NP_S(A) + 1, 0);
  return 0;
}

// B = A, when B has the same shape and room for A's entries.
int sparse_copy(SUNMatrix A, SUNMatrix B) {
  const sunindextype nnz = stored(A);
  if (SM_SPARSETYPE_S(A) != SM_SPARSETYPE_S(B) || SM_ROWS_S(A) != SM_ROWS_S(B) ||
      SM_COLUMNS_S(A) != SM_COLUMNS_S(B) || SM_NNZ_S(B) < nnz)
    return library_sparse().copy(A, B);
  std::copy_n(SM_INDEXPTRS_S(A), SM_NP_S(A) + 1, SM_INDEXPTRS_S(B));
  std::copy_n(SM_INDEXVALS_S(A), nnz, SM_INDEXVALS_S(B));
  std::copy_n(SM_DATA_S(A), nnz, SM_DATA_S(B));
  return 0;
}

// A = c A + I, in place when every diagonal entry is stored (the integrator's
// patterns always have the diagonal), else by the library (which restructures A).
int sparse_scale_add_identity(Real c, SUNMatrix A) {
  const sunindextype np = SM_NP_S(A);
  const sunindextype *start = SM_INDEXPTRS_S(A), *index = SM_INDEXVALS_S(A);
  if (SM_ROWS_S(A) != SM_COLUMNS_S(A)) return library_sparse().scale_add_identity(c, A);
  for (sunindextype j = 0; j < np; ++j)
    if (std::find(index + start[j], index + start[j + 1], j) == index + start[j + 1])
      return library_sparse().scale_add_identity(c, A);
  Real* values = SM_DATA_S(A);
  for (sunindextype j = 0; j < np; ++j)
    for (sunindextype k = start[j]; k < start[j + 1]; ++k) values[k] = c * values[k] + (index[k] == j ? 1.0 : 0.0);
  return 0;
}

SUNMatrix sparse_clone(SUNMatrix A) {
  SUNMatrix B = library_sparse().clone(A);
  if (B) install_compiled_sparse_kernels(B);
  return B;
}

}  // namespace

void install_compiled_vector_kernels(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
}

void install_compiled_sparse_kernels(SUNMatrix A) {
  SUNMatrix_Ops ops = A->ops;
  if (ops->clone == sparse_clone) return;  // already prepared
  library_sparse(ops);
  ops->clone = sparse_clone;
  ops->copy = sparse_copy;
  ops->scaleaddi = sparse_scale_add_identity;
  ops->zero = sparse_zero;
}

}  // namespace raildyn::sim

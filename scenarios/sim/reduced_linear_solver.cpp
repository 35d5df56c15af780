#include "scenarios/sim/reduced_linear_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <span>

#include "scenarios/sim/kinematic_reduction.hpp"

namespace raildyn::sim {

namespace {

struct Content {
  KinematicReduction reduction;
  std::string* failure_reason;
  sunindextype last_flag = SUNLS_SUCCESS;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

CscView view(SUNMatrix a) {
  const auto n = static_cast<std::size_t>(SUNSparseMatrix_Columns(a));
  const sunindextype* start = SUNSparseMatrix_IndexPointers(a);
  const auto nnz = static_cast<std::size_t>(start[n]);
  return {n, {start, n + 1}, {SUNSparseMatrix_IndexValues(a), nnz}, {SUNSparseMatrix_Data(a), nnz}};
}

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) { return static_cast<int>(content(s).last_flag = SUNLS_SUCCESS); }

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content& c = content(s);
  if (SUNMatGetID(a) != SUNMATRIX_SPARSE || SUNSparseMatrix_SparseType(a) != CSC_MAT) {
    *c.failure_reason = "reduced linear solver: the matrix is not sparse CSC";
    return static_cast<int>(c.last_flag = SUNLS_ILL_INPUT);
  }
  const std::string why = c.reduction.setup(view(a));
  if (why.empty()) return static_cast<int>(c.last_flag = SUNLS_SUCCESS);
  *c.failure_reason = "reduced linear solver: " + why;
  // Recoverable: CVODE retries with a smaller step (a new γ).
  return static_cast<int>(c.last_flag = c.reduction.last_failure_recoverable() ? SUNLS_PACKAGE_FAIL_REC
                                                                              : SUNLS_PACKAGE_FAIL_UNREC);
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = content(s);
  const auto n = static_cast<std::size_t>(NV_LENGTH_S(b));
  const bool ok = c.reduction.solve({NV_DATA_S(b), n}, {NV_DATA_S(x), n});
  return static_cast<int>(c.last_flag = ok ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC);
}

sunindextype last_flag(SUNLinearSolver s) { return content(s).last_flag; }

int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_reduced_linear_solver(SUNContext ctx, std::size_t k, std::string* failure_reason) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  s->content = new Content{KinematicReduction(k), failure_reason};
  return s;
}

}  // namespace raildyn::sim

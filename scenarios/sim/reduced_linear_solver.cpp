#include "scenarios/sim/reduced_linear_solver.hpp"

#include <nvector/nvector_serial.h>

#include <vector>

#include "scenarios/sim/kinematic_reduction.hpp"

namespace raildyn::sim {

namespace {

struct NewtonMatrix {
  const SparsityPattern& pattern;
  std::vector<double> jacobian;  // as pattern.rows [unit of f_i / unit of y_j]
  double gamma = 0.0;            // [s]
};

SUNMatrix_ID newton_matrix_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }

void destroy_newton_matrix(SUNMatrix a) {
  if (!a) return;
  delete static_cast<NewtonMatrix*>(a->content);
  a->content = nullptr;
  SUNMatFreeEmpty(a);
}

// Ours when its destroy is ours (another custom matrix has its own).
NewtonMatrix* newton_matrix(SUNMatrix a) {
  return (a && a->ops && a->ops->destroy == destroy_newton_matrix) ? static_cast<NewtonMatrix*>(a->content) : nullptr;
}

struct Content {
  KinematicReduction reduction;
  std::string* failure_reason;
  sunindextype last_flag = SUNLS_SUCCESS;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) { return static_cast<int>(content(s).last_flag = SUNLS_SUCCESS); }

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content& c = content(s);
  const NewtonMatrix* newton = newton_matrix(a);
  if (!newton) {
    *c.failure_reason = "reduced linear solver: the matrix is not a kinematic Newton matrix";
    return static_cast<int>(c.last_flag = SUNLS_ILL_INPUT);
  }
  const std::string why = c.reduction.setup(newton->pattern, newton->jacobian, newton->gamma);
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

SUNMatrix make_kinematic_newton_matrix(SUNContext ctx, const SparsityPattern& pattern) {
  SUNMatrix a = SUNMatNewEmpty(ctx);
  if (!a) return nullptr;
  a->ops->getid = newton_matrix_id;
  a->ops->destroy = destroy_newton_matrix;
  a->content = new NewtonMatrix{pattern, std::vector<double>(pattern.nonzeros(), 0.0)};
  return a;
}

std::span<double> newton_jacobian(SUNMatrix a) {
  NewtonMatrix* newton = newton_matrix(a);
  return newton ? std::span<double>(newton->jacobian) : std::span<double>();
}

bool set_newton_gamma(SUNMatrix a, double gamma) {
  NewtonMatrix* newton = newton_matrix(a);
  if (newton) newton->gamma = gamma;
  return newton != nullptr;
}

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

#pragma once
// The BDF Newton system of a system with q̇ = v in its first 2k states, for CVODE
// through its user linear-system function (CVodeSetLinSysFn):
// - the matrix A = I − γJ is kept as J (on a fixed sparsity pattern) and γ, a
//   SUNMatrix of our own: the integrator writes J when CVODE asks for a new one and
//   γ at every setup. Why: CVODE's own linear-system function keeps a second copy of
//   J, copies it into A at every setup and forms I − γJ there (per setup a copy of
//   the whole sparse matrix and a pass over it, 5 % of the hs_emu hydraulic run); the
//   reduction forms what it factorizes straight from J and γ.
// - the linear solver hands that J and γ to KinematicReduction
//   (kinematic_reduction.hpp), which eliminates the positions and factorizes the rest.
// CVODE itself never reads or writes A's entries on this path (no saved copy, no
// zeroing, no scaling): it passes A from the linear-system function to the solver.

#include <cstddef>
#include <span>
#include <string>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "scenarios/sim/sparsity_pattern.hpp"

namespace raildyn::sim {

/// A Newton matrix I − γJ held as J (values as pattern.rows, zero at first) and γ = 0.
/// `pattern` must outlive the matrix. SUNMatDestroy frees it.
SUNMatrix make_kinematic_newton_matrix(SUNContext ctx, const SparsityPattern& pattern);
/// J's values in a matrix of make_kinematic_newton_matrix, to write; empty for any other matrix.
std::span<double> newton_jacobian(SUNMatrix a);
/// Sets γ [s] of such a matrix; false for any other matrix.
bool set_newton_gamma(SUNMatrix a, double gamma);

/// k: position-rate pairs. Works on matrices of make_kinematic_newton_matrix only. A
/// failed setup (structure of the first k rows, a singular reduced matrix, another
/// kind of matrix) writes its reason to *failure_reason, which must outlive the solver.
SUNLinearSolver make_reduced_linear_solver(SUNContext ctx, std::size_t k, std::string* failure_reason);

}  // namespace raildyn::sim

#pragma once
// A SUNDIALS direct linear solver (SUNLinearSolver, matrix-based) for the BDF
// Newton matrix of a system with q̇ = v in its first 2k states: it hands the
// sparse (CSC) matrix to KinematicReduction (kinematic_reduction.hpp), which
// eliminates the positions and lets KLU factorize the rest.

#include <cstddef>
#include <string>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace raildyn::sim {

/// k: position-rate pairs. A failed setup (structure of the first k rows, a singular
/// matrix) writes its reason to *failure_reason, which must outlive the solver.
SUNLinearSolver make_reduced_linear_solver(SUNContext ctx, std::size_t k, std::string* failure_reason);

}  // namespace raildyn::sim

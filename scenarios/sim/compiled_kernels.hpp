#pragma once
// Optimized replacements for the serial N_Vector and sparse SUNMatrix kernels
// CVODE calls on every step, installed through SUNDIALS' public operation
// tables (vectors cloned from a prepared one inherit them).
//
// Why by hand: Debian 12's SUNDIALS 6.4.1 is built without optimization
// (SUNDIALS set no default CMake build type before 7.0), so its kernels keep
// every variable on the stack: N_VWSqrSumLocal_Serial costs about 21
// instructions per element, and CVODE's own vector and matrix kernels were a
// third of the instructions of the vehicle benchmark (callgrind). These are
// plain loops with the operations' documented meaning (sundials_nvector.h,
// sunmatrix_sparse.h), compiled with the project's flags; tests compare each
// against the library's own on the same data.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_matrix.h>

namespace raildyn::sim {

/// Installs the compiled vector kernels in v's operation table (v must be a
/// serial vector: N_VNew_Serial). Clones made afterwards inherit them.
void install_compiled_vector_kernels(N_Vector v);

/// Installs compiled zero / copy / scale-add-identity kernels in the sparse
/// (CSC) matrix A's table, and a clone that passes them on. A copy into a
/// matrix with too little room and I + cA on a pattern without the full
/// diagonal fall back to the library's own kernels.
void install_compiled_sparse_kernels(SUNMatrix A);

}  // namespace raildyn::sim

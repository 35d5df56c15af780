#pragma once
// Dense kernels for the small blocks of the Newton solve (kinematic_reduction.hpp):
// a yaw damper's 4 × 4 state block and its 4 × 12 and 12 × 4 couplings. Written out
// because Eigen's dynamic-size PartialPivLU, inverse() and products carry a
// general-size machinery that dominates at these sizes (hs_emu hydraulic, callgrind:
// about 13 000 instructions per block and setup for some 1 100 multiply-adds; these
// kernels about 10 000, with the products' AVX2 clone).

#include <Eigen/Core>

namespace raildyn::sim {

/// inverse = a⁻¹ for a small square a (a is overwritten), by Gauss–Jordan elimination
/// with partial pivoting. False for a zero or non-finite pivot (a singular a; inverse
/// is then unspecified). inverse must have a's size.
bool invert_small(Eigen::MatrixXd& a, Eigen::MatrixXd& inverse);

/// c = a b, column by column over contiguous columns: it vectorizes, and each entry sums
/// its terms in the same order in the AVX2 and the baseline clone (vector_clones.hpp).
/// c must have its size already and must not alias a or b.
void multiply_small(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c);

}  // namespace raildyn::sim

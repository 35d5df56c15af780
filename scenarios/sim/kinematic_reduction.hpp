#pragma once
// The BDF Newton matrix A = I − γJ of a second-order system y = [q | v | rest]
// with q̇ = v exactly, solved by eliminating q first. The k rows of q̇ = v make A's
// first k rows [I  −γI  0], so x_q = b_q + γ x_v, and what is left is the Schur
// complement on (v, rest), of size n − k:
//   S = A_rr + γ A_rq P,  S x_r = b_r − A_rq b_q,
// where A_rq are A's q columns in the other rows and P moves a q column onto its v
// column. KLU factorizes S instead of A: on hs_emu 42 instead of 68 unknowns and
// about half the entries, so both the refactorization at each linear setup and the
// solve at each Newton iteration get cheaper (bench/vehicle_bench).
//
// Written here because SUNDIALS' KLU wrapper factorizes the matrix it is given;
// KLU itself (SuiteSparse) still does the factorization. The first k rows are
// checked at every setup (1 on the diagonal, the same −γ at (i, k + i), nothing
// else), so a system that does not have this structure gets an error, not a
// wrong solve.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace raildyn::sim {

/// A CSC matrix view: n × n, column_start (n + 1), rows and values (nonzeros).
struct CscView {
  std::size_t n = 0;
  std::span<const long> column_start;
  std::span<const long> rows;
  std::span<const double> values;
};

class KinematicReduction {
 public:
  /// k: the number of q̇ = v pairs (q = states 0..k−1, v = states k..2k−1).
  explicit KinematicReduction(std::size_t k);
  ~KinematicReduction();
  KinematicReduction(const KinematicReduction&) = delete;
  KinematicReduction& operator=(const KinematicReduction&) = delete;

  /// Forms and factorizes S from A = I − γJ. Returns an empty string on success, else why
  /// it failed (structure of the first k rows, a singular S). A new sparsity pattern of A
  /// (compared with the last one at every call) rebuilds the reduction.
  std::string setup(const CscView& a);
  /// Whether the last failed setup may succeed with another γ (a zero pivot in the
  /// refactorization), not a structural or analysis failure.
  bool last_failure_recoverable() const;
  /// Solves A x = b for the A of the last successful setup (whose A_rq it keeps).
  /// x and b may alias. Returns false if KLU's solve failed.
  bool solve(std::span<const double> b, std::span<double> x);

  std::size_t reduced_size() const;     ///< n − k after the first setup
  std::size_t reduced_nonzeros() const; ///< entries of S after the first setup

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace raildyn::sim

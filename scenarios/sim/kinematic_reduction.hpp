#pragma once
// The BDF Newton matrix A = I − γJ of a second-order system y = [q | v | rest]
// with q̇ = v exactly, solved by eliminating q first. The k rows of q̇ = v make J's
// first k rows [0  I  0], so A's are [I  −γI  0] and x_q = b_q + γ x_v; what is
// left is the Schur complement on (v, rest), of size n − k:
//   S = I − γ J_rr − γ² J_rq P,  S x_r = b_r + γ J_rq b_q,
// where J_rq are J's q columns in the other rows and P moves a q column onto its v
// column. S is formed straight from J and γ, A itself is never formed.
//
// Then the further states that couple only among a small group (at most
// kMaxLocalBlock: an element's own states, as each yaw damper's) are eliminated
// too: each group's block S_bb is inverted on its own (Gauss–Jordan with partial
// pivoting, small_dense.hpp) and S_kb S_bb⁻¹ S_bk taken off the matrix T of the
// unknowns kept, which KLU factorizes. On hs_emu with hydraulic dampers: 42 unknowns after the positions,
// T on the 26 rates with the 16 damper states in four blocks of four (figures in
// bench/vehicle_bench and the README). The blocks' pivots are their own: a block
// singular at some γ (its states' own dynamics at h γ λ = 1) is a recoverable
// failure, as a zero pivot in KLU's refactorization is; CVODE retries with a
// smaller step, which brings S_bb towards I.
//
// Written here because SUNDIALS' KLU wrapper factorizes the matrix it is given;
// KLU itself (SuiteSparse) still does the factorization. J's first k rows are
// checked at every setup (exactly 1 at (i, k + i), nothing else), so a system
// that does not have this structure gets an error, not a wrong solve.
//
// A dense LU of S (Eigen, partial pivoting) was tried instead of KLU: S is 46 %
// nonzero and its LU fills in almost completely, yet on the hs_emu hydraulic run
// it was no faster than KLU's refactorization with the first factorization's pivots
// (same wall time within the machine's noise, 4 alternating runs each).

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "scenarios/sim/sparsity_pattern.hpp"

namespace raildyn::sim {

class KinematicReduction {
 public:
  /// Largest group of further states eliminated on its own, before KLU.
  static constexpr std::size_t kMaxLocalBlock = 8;

  /// k: the number of q̇ = v pairs (q = states 0..k−1, v = states k..2k−1).
  explicit KinematicReduction(std::size_t k);
  ~KinematicReduction();
  KinematicReduction(const KinematicReduction&) = delete;
  KinematicReduction& operator=(const KinematicReduction&) = delete;

  /// Forms and factorizes S from J (values as pattern.rows) and γ [s]. Returns an empty
  /// string on success, else why it failed (structure of the first k rows, a singular
  /// S). A new pattern (compared with the last one at every call) rebuilds the reduction.
  std::string setup(const SparsityPattern& pattern, std::span<const double> jacobian, double gamma);
  /// Whether the last failed setup may succeed with another γ (a zero pivot in the
  /// refactorization, a singular block), not a structural or analysis failure.
  bool last_failure_recoverable() const;
  /// Solves (I − γJ) x = b for the J and γ of the last successful setup. x and b may
  /// alias. Returns false if no setup succeeded or KLU's solve failed.
  bool solve(std::span<const double> b, std::span<double> x);

  std::size_t reduced_size() const;      ///< m = n − k after the first setup
  std::size_t factorized_size() const;   ///< unknowns of T, which KLU factorizes, after the first setup
  std::size_t reduced_nonzeros() const;  ///< structural nonzeros of T after the first setup
  std::size_t local_blocks() const;      ///< groups of further states eliminated on their own

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace raildyn::sim

#pragma once
// Forward-difference Jacobian over a sparsity pattern with the columns grouped
// (Curtis–Powell–Reid): one right-hand side per column group. Entries the
// pattern leaves out are taken as zero, so the pattern must be complete: a
// missing (i, k) with k in the group of column j would be added to entry (i, j).

#include <cstddef>
#include <span>
#include <vector>

#include "scenarios/sim/first_order_system.hpp"
#include "scenarios/sim/sparsity_pattern.hpp"

namespace raildyn::sim {

class GroupedDifferenceJacobian {
 public:
  explicit GroupedDifferenceJacobian(SparsityPattern pattern);

  const SparsityPattern& pattern() const { return pattern_; }
  std::size_t group_count() const { return group_columns_.size(); }

  /// values[k] (k as pattern().rows) = (f_i(y + Σ_group h_j e_j) − f0_i) / h_j, with
  /// h_j = increments[j] in the unit of y_j and f0 = f(t, y). Calls system.rhs
  /// group_count() times; returns the first status that is not ok (values are
  /// then unspecified) or ok.
  RhsStatus evaluate(const FirstOrderSystem& system, double t, std::span<const double> y, std::span<const double> f0,
                     std::span<const double> increments, std::span<double> values);

  /// The columns refresh() recomputes (the system's fast states), grouped among
  /// themselves. When the system offers its local path at (t, y)
  /// (FirstOrderSystem::begin_fast_perturbations), evaluate() and refresh() difference these
  /// columns with rhs_fast_perturbed() and evaluate() the others in their own groups.
  void set_refresh_columns(const std::vector<std::size_t>& columns);
  std::size_t refresh_group_count() const { return refresh_groups_.size(); }
  /// As evaluate() for the refresh columns only; the other columns keep the
  /// values of the last evaluate() (values gets them all).
  RhsStatus refresh(const FirstOrderSystem& system, double t, std::span<const double> y, std::span<const double> f0,
                    std::span<const double> increments, std::span<double> values);

  /// Calls so far of system.rhs (counting a begin_fast_perturbations that returned
  /// true as one) and of system.rhs_fast_perturbed.
  long rhs_calls() const { return rhs_calls_; }
  long local_calls() const { return local_calls_; }

 private:
  SparsityPattern pattern_;
  RhsStatus evaluate_groups(const std::vector<std::vector<std::size_t>>& groups, const FirstOrderSystem& system, double t,
                            std::span<const double> y, std::span<const double> f0, std::span<const double> increments,
                            bool local);
  bool begin_local(const FirstOrderSystem& system, double t, std::span<const double> y);
  std::vector<std::vector<std::size_t>> group_columns_;  // columns of each group
  std::vector<std::vector<std::size_t>> refresh_groups_;  // the refresh columns, grouped
  std::vector<std::vector<std::size_t>> other_groups_;    // the other columns, grouped among themselves
  long rhs_calls_ = 0, local_calls_ = 0;
  std::vector<double> last_values_;                       // as pattern().rows
  std::vector<double> y_perturbed_, f_perturbed_;         // scratch [unit of y], [unit of f]
};

}  // namespace raildyn::sim

#include "scenarios/sim/grouped_jacobian.hpp"

#include <algorithm>

namespace raildyn::sim {

GroupedDifferenceJacobian::GroupedDifferenceJacobian(SparsityPattern pattern)
    : pattern_(std::move(pattern)), y_perturbed_(pattern_.size), f_perturbed_(pattern_.size) {
  const ColumnGroups groups = group_columns(pattern_);
  group_columns_.resize(groups.count);
  for (std::size_t j = 0; j < pattern_.size; ++j) group_columns_[groups.group_of[j]].push_back(j);
}

RhsStatus GroupedDifferenceJacobian::evaluate(const FirstOrderSystem& system, double t, std::span<const double> y,
                                              std::span<const double> f0, std::span<const double> increments,
                                              std::span<double> values) {
  last_values_.assign(pattern_.nonzeros(), 0.0);
  const bool local = !refresh_groups_.empty() && begin_local(system, t, y);
  RhsStatus status = evaluate_groups(local ? other_groups_ : group_columns_, system, t, y, f0, increments, false);
  if (local && status == RhsStatus::ok) status = evaluate_groups(refresh_groups_, system, t, y, f0, increments, true);
  std::copy(last_values_.begin(), last_values_.end(), values.begin());
  return status;
}

void GroupedDifferenceJacobian::set_refresh_columns(const std::vector<std::size_t>& columns) {
  const ColumnGroups groups = group_columns(pattern_, columns);
  refresh_groups_.assign(groups.count, {});
  for (std::size_t j : columns) refresh_groups_[groups.group_of[j]].push_back(j);
  std::vector<bool> refreshed(pattern_.size, false);
  for (std::size_t j : columns) refreshed[j] = true;
  std::vector<std::size_t> others;
  for (std::size_t j = 0; j < pattern_.size; ++j)
    if (!refreshed[j]) others.push_back(j);
  const ColumnGroups other = group_columns(pattern_, others);
  other_groups_.assign(other.count, {});
  for (std::size_t j : others) other_groups_[other.group_of[j]].push_back(j);
}

RhsStatus GroupedDifferenceJacobian::refresh(const FirstOrderSystem& system, double t, std::span<const double> y,
                                             std::span<const double> f0, std::span<const double> increments,
                                             std::span<double> values) {
  if (last_values_.empty()) return evaluate(system, t, y, f0, increments, values);
  const bool local = begin_local(system, t, y);
  const RhsStatus status = evaluate_groups(refresh_groups_, system, t, y, f0, increments, local);
  std::copy(last_values_.begin(), last_values_.end(), values.begin());
  return status;
}

bool GroupedDifferenceJacobian::begin_local(const FirstOrderSystem& system, double t, std::span<const double> y) {
  const bool local = system.begin_fast_perturbations(t, y);
  rhs_calls_ += local;  // the base evaluation (a system without the local path evaluates nothing)
  return local;
}

RhsStatus GroupedDifferenceJacobian::evaluate_groups(const std::vector<std::vector<std::size_t>>& groups,
                                                     const FirstOrderSystem& system, double t, std::span<const double> y,
                                                     std::span<const double> f0, std::span<const double> increments,
                                                     bool local) {
  std::copy(y.begin(), y.end(), y_perturbed_.begin());
  for (const std::vector<std::size_t>& columns : groups) {
    for (std::size_t j : columns) y_perturbed_[j] = y[j] + increments[j];
    ++(local ? local_calls_ : rhs_calls_);
    const RhsStatus status =
        local ? system.rhs_fast_perturbed(y_perturbed_, f_perturbed_) : system.rhs(t, y_perturbed_, f_perturbed_);
    if (status != RhsStatus::ok) return status;
    for (std::size_t j : columns) {
      // The step actually taken (y + h rounded), not h: one rounding less in the quotient.
      const double step = y_perturbed_[j] - y[j];
      for (std::size_t k = pattern_.column_start[j]; k < pattern_.column_start[j + 1]; ++k) {
        const std::size_t i = pattern_.rows[k];
        last_values_[k] = (f_perturbed_[i] - f0[i]) / step;
      }
      y_perturbed_[j] = y[j];
    }
  }
  return RhsStatus::ok;
}

}  // namespace raildyn::sim

#include "scenarios/sim/grouped_jacobian.hpp"

#include <algorithm>

namespace raildyn::sim {

GroupedDifferenceJacobian::GroupedDifferenceJacobian(SparsityPattern pattern)
    : pattern_(std::move(pattern)), y_perturbed_(pattern_.size), f_perturbed_(pattern_.size) {
  const ColumnGroups groups = group_columns(pattern_);
  group_columns_.resize(groups.count);
  for (std::size_t j = 0; j < pattern_.size; ++j) group_columns_[groups.group_of[j]].push_back(j);
}

RhsStatus GroupedDifferenceJacobian::evaluate(const OdeSystem& system, double t, std::span<const double> y,
                                              std::span<const double> f0, std::span<const double> increments,
                                              std::span<double> values) {
  last_values_.assign(pattern_.nonzeros(), 0.0);
  const RhsStatus status = evaluate_groups(group_columns_, system, t, y, f0, increments);
  std::copy(last_values_.begin(), last_values_.end(), values.begin());
  return status;
}

void GroupedDifferenceJacobian::set_refresh_columns(const std::vector<std::size_t>& columns) {
  const ColumnGroups groups = group_columns(pattern_, columns);
  refresh_groups_.assign(groups.count, {});
  for (std::size_t j : columns) refresh_groups_[groups.group_of[j]].push_back(j);
}

RhsStatus GroupedDifferenceJacobian::refresh(const OdeSystem& system, double t, std::span<const double> y,
                                             std::span<const double> f0, std::span<const double> increments,
                                             std::span<double> values) {
  if (last_values_.empty()) return evaluate(system, t, y, f0, increments, values);
  const RhsStatus status = evaluate_groups(refresh_groups_, system, t, y, f0, increments);
  std::copy(last_values_.begin(), last_values_.end(), values.begin());
  return status;
}

RhsStatus GroupedDifferenceJacobian::evaluate_groups(const std::vector<std::vector<std::size_t>>& groups,
                                                     const OdeSystem& system, double t, std::span<const double> y,
                                                     std::span<const double> f0, std::span<const double> increments) {
  std::copy(y.begin(), y.end(), y_perturbed_.begin());
  for (const std::vector<std::size_t>& columns : groups) {
    for (std::size_t j : columns) y_perturbed_[j] = y[j] + increments[j];
    const RhsStatus status = system.rhs(t, y_perturbed_, f_perturbed_);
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

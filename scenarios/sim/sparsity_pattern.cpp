#include "scenarios/sim/sparsity_pattern.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace raildyn::sim {

SparsityPattern make_sparsity_pattern(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& entries) {
  std::vector<std::vector<std::size_t>> columns(n);
  for (const auto& [row, column] : entries) {
    if (row >= n || column >= n)
      throw std::invalid_argument("sparsity pattern: entry (" + std::to_string(row) + ", " + std::to_string(column) +
                                  ") outside the " + std::to_string(n) + " x " + std::to_string(n) + " matrix");
    columns[column].push_back(row);
  }
  SparsityPattern p;
  p.size = n;
  p.column_start.assign(1, 0);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<std::size_t>& c = columns[j];
    c.push_back(j);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    p.rows.insert(p.rows.end(), c.begin(), c.end());
    p.column_start.push_back(p.rows.size());
  }
  return p;
}

ColumnGroups group_columns(const SparsityPattern& p) {
  std::vector<std::size_t> all(p.size);
  std::iota(all.begin(), all.end(), 0);
  return group_columns(p, all);
}

ColumnGroups group_columns(const SparsityPattern& p, const std::vector<std::size_t>& columns) {
  const std::size_t n = p.size;
  std::vector<std::vector<std::size_t>> columns_of_row(n);
  for (std::size_t j : columns)
    for (std::size_t k = p.column_start[j]; k < p.column_start[j + 1]; ++k) columns_of_row[p.rows[k]].push_back(j);
  std::vector<std::size_t> order = columns;
  const auto count = [&](std::size_t j) { return p.column_start[j + 1] - p.column_start[j]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return count(a) > count(b); });

  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  ColumnGroups g;
  g.group_of.assign(n, kNone);
  std::vector<std::size_t> used_by(n + 1, kNone);  // used_by[c] == j: group c conflicts with column j
  for (std::size_t j : order) {
    for (std::size_t k = p.column_start[j]; k < p.column_start[j + 1]; ++k)
      for (std::size_t other : columns_of_row[p.rows[k]])
        if (g.group_of[other] != kNone) used_by[g.group_of[other]] = j;
    std::size_t c = 0;
    while (used_by[c] == j) ++c;
    g.group_of[j] = c;
    g.count = std::max(g.count, c + 1);
  }
  return g;
}

}  // namespace raildyn::sim

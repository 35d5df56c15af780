#pragma once
// The structural nonzeros of a Jacobian ∂f/∂y in compressed-column form, and
// the column groups (colours) of Curtis, Powell and Reid (1974): columns that
// share no row can be perturbed together, so one finite-difference Jacobian
// costs one right-hand side per group instead of one per column.

#include <cstddef>
#include <utility>
#include <vector>

namespace raildyn::sim {

struct SparsityPattern {
  std::size_t size = 0;                   ///< n: the matrix is n × n
  std::vector<std::size_t> column_start;  ///< n + 1 offsets into rows
  std::vector<std::size_t> rows;          ///< row indices, increasing within each column
  std::size_t nonzeros() const { return rows.size(); }
};

/// From (row, column) entries, each < n (duplicates allowed). The diagonal is
/// always added: the integrator factors I − γJ. Throws std::invalid_argument
/// for an entry outside the matrix.
SparsityPattern make_sparsity_pattern(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& entries);

/// Column groups: no two columns of a group have a nonzero in the same row.
struct ColumnGroups {
  std::size_t count = 0;               ///< number of groups (colours)
  std::vector<std::size_t> group_of;   ///< per column, its group in [0, count)
};

/// Greedy colouring, columns taken in order of decreasing nonzero count (the
/// "largest first" order, which usually needs fewer groups than the natural one).
/// At least the largest number of nonzeros in a row.
ColumnGroups group_columns(const SparsityPattern& pattern);

/// The same for a subset of the columns (group_of is meaningful for those only):
/// two of them conflict when they share a row of the whole pattern.
ColumnGroups group_columns(const SparsityPattern& pattern, const std::vector<std::size_t>& columns);

}  // namespace raildyn::sim

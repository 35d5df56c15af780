#include "scenarios/sim/small_dense.hpp"

#include <cmath>

#include "scenarios/sim/vector_clones.hpp"

namespace raildyn::sim {

bool invert_small(Eigen::MatrixXd& a, Eigen::MatrixXd& inverse) {
  const Eigen::Index n = a.rows();
  inverse.setIdentity();
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index pivot = c;
    for (Eigen::Index r = c + 1; r < n; ++r)
      if (std::abs(a(r, c)) > std::abs(a(pivot, c))) pivot = r;
    if (a(pivot, c) == 0.0 || !std::isfinite(a(pivot, c))) return false;
    a.row(c).swap(a.row(pivot));
    inverse.row(c).swap(inverse.row(pivot));
    const double scale = 1.0 / a(c, c);
    a.row(c) *= scale;
    inverse.row(c) *= scale;
    for (Eigen::Index r = 0; r < n; ++r) {
      if (r == c || a(r, c) == 0.0) continue;
      const double factor = a(r, c);
      a.row(r) -= factor * a.row(c);
      inverse.row(r) -= factor * inverse.row(c);
    }
  }
  return true;
}

RAILDYN_VECTOR_CLONES void multiply_small(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c) {
  const Eigen::Index rows = a.rows();
  if (rows == 0) return;  // nothing to compute (and &c(0, j) of an empty matrix would bind a null reference)
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    double* column = c.data() + j * rows;  // column-major: column j starts j·rows in
    for (Eigen::Index i = 0; i < rows; ++i) column[i] = 0.0;
    for (Eigen::Index l = 0; l < a.cols(); ++l) {
      const double factor = b(l, j);
      const double* a_column = a.data() + l * rows;
      for (Eigen::Index i = 0; i < rows; ++i) column[i] += a_column[i] * factor;
    }
  }
}

}  // namespace raildyn::sim

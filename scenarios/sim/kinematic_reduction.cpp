#include "scenarios/sim/kinematic_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <Eigen/Core>
#include <klu.h>

namespace raildyn::sim {

struct KinematicReduction::Impl {
  std::size_t k;
  std::size_t m = 0;                         // n − k
  SparsityPattern pattern;                   // J's pattern the reduction was built for
  // Where the first k rows' entries sit in J's values: the rate entry, any other.
  std::vector<std::size_t> rate_at, other_at;
  std::string pattern_error;                 // a first-k row without its rate entry
  std::vector<long> s_column_start, s_rows;  // S, CSC, m × m
  std::vector<double> s_values;
  std::vector<std::size_t> s_diagonal_at;    // where S's diagonal sits in s_values
  // S = I − γ J_rr − γ² J_rq P: J_rr's entries as (J index, S index) pairs, times γ.
  std::vector<std::pair<std::size_t, std::size_t>> times_gamma;
  // γ J_rq, m × k, dense (column-major, zero where J_rq has no entry): the solve's
  // b_r + γ J_rq b_q is then one matrix-vector product (Eigen), and γ² J_rq P is γ times
  // these entries. On hs_emu J_rq is half full (556 of 1 092), so the dense product does
  // no more arithmetic than an indexed sparse one and runs vectorized.
  struct QEntry {
    std::size_t jacobian_at, dense_at, s_at;  // its J index, its place in gamma_jrq, the S entry it adds to
  };
  std::vector<QEntry> q_entries;
  Eigen::MatrixXd gamma_jrq;
  Eigen::VectorXd work;  // reduced right-hand side / solution, m
  double gamma = 0.0;
  bool factorized = false;   // the last setup succeeded
  bool recoverable = false;  // of the last failed setup
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;

  explicit Impl(std::size_t pairs) : k(pairs) {
    klu_l_defaults(&common);
    common.ordering = 0;  // AMD, as for the full matrix (cvode_integrator.cpp)
  }
  ~Impl() { release(); }
  void release() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
  }

  bool same_pattern(const SparsityPattern& p) const {
    return p.size == pattern.size && p.column_start == pattern.column_start && p.rows == pattern.rows;
  }

  // J's first k rows must be [0  I  0]: exactly 1 at the rate, 0 elsewhere.
  std::string check_kinematic_rows(std::span<const double> jacobian) const {
    if (!pattern_error.empty()) return pattern_error;
    for (std::size_t r = 0; r < k; ++r)
      if (jacobian[rate_at[r]] != 1.0)
        return "row " + std::to_string(r) + ": derivative by its rate " + std::to_string(jacobian[rate_at[r]]) +
               ", expected 1";
    for (std::size_t p : other_at)
      if (jacobian[p] != 0.0)
        return "row " + std::to_string(pattern.rows[p]) + " (a position) depends on column " +
               std::to_string(std::upper_bound(pattern.column_start.begin(), pattern.column_start.end(), p) -
                              pattern.column_start.begin() - 1) +
               ", not only on its rate";
    return {};
  }

  void build(const SparsityPattern& j_pattern) {
    release();
    pattern = j_pattern;
    const std::size_t n = j_pattern.size;
    m = n - k;
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    rate_at.assign(k, kNone);
    other_at.clear();
    // S's column of a J column: q column c -> its v column c (reduced index of state k + c);
    // other columns c -> c − k.
    auto s_column = [&](std::size_t c) { return c < k ? c : c - k; };
    std::vector<std::map<std::size_t, std::size_t>> columns(m);  // per S column: row -> slot
    for (std::size_t c = 0; c < m; ++c) columns[c][c] = 0;      // the identity's diagonal
    for (std::size_t c = 0; c < n; ++c) {
      for (std::size_t p = j_pattern.column_start[c]; p < j_pattern.column_start[c + 1]; ++p) {
        const std::size_t r = j_pattern.rows[p];
        if (r < k) {
          if (c == r + k)
            rate_at[r] = p;
          else
            other_at.push_back(p);
          continue;
        }
        columns[s_column(c)][r - k] = 0;
      }
    }
    pattern_error.clear();
    for (std::size_t r = 0; r < k && pattern_error.empty(); ++r)
      if (rate_at[r] == kNone) pattern_error = "row " + std::to_string(r) + " lacks its rate entry";
    s_column_start.assign(m + 1, 0);
    s_rows.clear();
    for (std::size_t c = 0; c < m; ++c) {
      for (auto& [row, slot] : columns[c]) {
        slot = s_rows.size();
        s_rows.push_back(static_cast<long>(row));
      }
      s_column_start[c + 1] = static_cast<long>(s_rows.size());
    }
    s_values.assign(s_rows.size(), 0.0);
    s_diagonal_at.resize(m);
    for (std::size_t c = 0; c < m; ++c) s_diagonal_at[c] = columns[c].at(c);
    times_gamma.clear();
    q_entries.clear();
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t p = j_pattern.column_start[c]; p < j_pattern.column_start[c + 1]; ++p) {
        const std::size_t r = j_pattern.rows[p];
        if (r < k) continue;
        const std::size_t to = columns[s_column(c)].at(r - k);
        if (c < k)
          q_entries.push_back({p, (r - k) + m * c, to});
        else
          times_gamma.emplace_back(p, to);
      }
    gamma_jrq = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(k));
    work = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
    symbolic = klu_l_analyze(static_cast<long>(m), s_column_start.data(), s_rows.data(), &common);
  }

  std::string factorize() {
    if (!symbolic) return "KLU analysis of the reduced matrix failed (status " + std::to_string(common.status) + ")";
    if (!numeric) {
      numeric = klu_l_factor(s_column_start.data(), s_rows.data(), s_values.data(), symbolic, &common);
      return numeric ? std::string() : "KLU factorization of the reduced matrix failed (singular?)";
    }
    if (!klu_l_refactor(s_column_start.data(), s_rows.data(), s_values.data(), symbolic, numeric, &common)) {
      recoverable = true;  // a zero pivot at this γ: a smaller step may do (as SUNDIALS' KLU wrapper)
      return "KLU refactorization of the reduced matrix failed (zero pivot)";
    }
    // As SUNDIALS' KLU wrapper: when the cheap reciprocal condition estimate gets small,
    // a sharper estimate decides whether the pivots of the first factorization still do.
    const double limit = std::pow(std::numeric_limits<double>::epsilon(), 2.0 / 3.0);
    if (!klu_l_rcond(symbolic, numeric, &common)) return "KLU condition estimate failed";
    if (common.rcond < limit) {
      if (!klu_l_condest(s_column_start.data(), s_values.data(), symbolic, numeric, &common))
        return "KLU condition estimate failed";
      if (common.condest > 1.0 / limit) {
        klu_l_free_numeric(&numeric, &common);
        numeric = klu_l_factor(s_column_start.data(), s_rows.data(), s_values.data(), symbolic, &common);
        if (!numeric) return "KLU factorization of the reduced matrix failed (singular?)";
      }
    }
    return {};
  }
};

KinematicReduction::KinematicReduction(std::size_t k) : impl_(std::make_unique<Impl>(k)) {}
KinematicReduction::~KinematicReduction() = default;

std::string KinematicReduction::setup(const SparsityPattern& pattern, std::span<const double> jacobian, double gamma) {
  Impl& s = *impl_;
  s.recoverable = false;
  s.factorized = false;
  if (s.k == 0 || 2 * s.k > pattern.size) return "the position-rate pairs do not fit the matrix";
  if (jacobian.size() != pattern.nonzeros()) return "the Jacobian's values do not fit its pattern";
  if (s.pattern.column_start.empty() || !s.same_pattern(pattern)) s.build(pattern);
  if (const std::string why = s.check_kinematic_rows(jacobian); !why.empty()) return why;
  s.gamma = gamma;
  std::fill(s.s_values.begin(), s.s_values.end(), 0.0);
  for (std::size_t p : s.s_diagonal_at) s.s_values[p] = 1.0;
  for (const auto& [from, to] : s.times_gamma) s.s_values[to] -= gamma * jacobian[from];
  double* gamma_jrq = s.gamma_jrq.data();
  for (const Impl::QEntry& q : s.q_entries) {
    const double value = gamma * jacobian[q.jacobian_at];
    gamma_jrq[q.dense_at] = value;
    s.s_values[q.s_at] -= gamma * value;
  }
  const std::string why = s.factorize();
  s.factorized = why.empty();
  return why;
}

bool KinematicReduction::solve(std::span<const double> b, std::span<double> x) {
  Impl& s = *impl_;
  if (!s.factorized) return false;
  const std::size_t k = s.k;
  // b_r + γ J_rq b_q, then S x_r = that, then x_q = b_q + γ x_v.
  const auto m = static_cast<Eigen::Index>(s.m), kk = static_cast<Eigen::Index>(k);
  s.work = Eigen::Map<const Eigen::VectorXd>(b.data() + k, m);
  s.work.noalias() += s.gamma_jrq * Eigen::Map<const Eigen::VectorXd>(b.data(), kk);
  if (!klu_l_solve(s.symbolic, s.numeric, static_cast<long>(s.m), 1, s.work.data(), &s.common)) return false;
  for (std::size_t i = 0; i < k; ++i) x[i] = b[i] + s.gamma * s.work[i];
  std::copy(s.work.data(), s.work.data() + m, x.begin() + static_cast<std::ptrdiff_t>(k));
  return true;
}

bool KinematicReduction::last_failure_recoverable() const { return impl_->recoverable; }
std::size_t KinematicReduction::reduced_size() const { return impl_->m; }
std::size_t KinematicReduction::reduced_nonzeros() const { return impl_->s_rows.size(); }

}  // namespace raildyn::sim

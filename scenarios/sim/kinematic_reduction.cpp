#include "scenarios/sim/kinematic_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <klu.h>

namespace raildyn::sim {

struct KinematicReduction::Impl {
  std::size_t k;
  std::size_t m = 0;                         // n − k
  std::vector<long> a_column_start, a_rows;  // A's pattern the reduction was built for
  // Where the first k rows' entries sit in A's values: the diagonal, the rate entry, any other.
  std::vector<std::size_t> diagonal_at, rate_at, other_at;
  std::string pattern_error;                 // a first-k row without its diagonal or rate entry
  std::vector<long> s_column_start, s_rows;  // S, CSC, m × m
  std::vector<double> s_values;
  // S = A_rr + γ A_rq P as (A index, S index) pairs: taken as they are, and times γ.
  std::vector<std::pair<std::size_t, std::size_t>> direct, times_gamma;
  // A_rq by reduced row (CSR: each row's q columns), values copied at each setup: the
  // solve's b_r − A_rq b_q is then one short dot product per row, read contiguously.
  std::vector<std::size_t> q_row_start, q_columns, q_at;
  std::vector<double> q_values;
  std::vector<double> work;  // reduced right-hand side / solution, m
  double gamma = 0.0;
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

  bool same_pattern(const CscView& a) const {
    return std::equal(a.column_start.begin(), a.column_start.end(), a_column_start.begin(), a_column_start.end()) &&
           std::equal(a.rows.begin(), a.rows.end(), a_rows.begin(), a_rows.end());
  }

  // The first k rows' values must be [I  −γI  0] with one γ. Returns the reason if not.
  std::string check_kinematic_rows(const CscView& a) {
    if (!pattern_error.empty()) return pattern_error;
    gamma = -a.values[rate_at[0]];
    for (std::size_t r = 0; r < k; ++r) {
      if (a.values[diagonal_at[r]] != 1.0)
        return "row " + std::to_string(r) + ": diagonal " + std::to_string(a.values[diagonal_at[r]]) + ", expected 1";
      if (a.values[rate_at[r]] != -gamma)
        return "row " + std::to_string(r) + ": entry at its rate " + std::to_string(a.values[rate_at[r]]) +
               ", expected " + std::to_string(-gamma);
    }
    for (std::size_t p : other_at)
      if (a.values[p] != 0.0)
        return "row " + std::to_string(a.rows[p]) + " (a position) depends on column " +
               std::to_string(std::upper_bound(a.column_start.begin(), a.column_start.end(), static_cast<long>(p)) -
                              a.column_start.begin() - 1) +
               ", not only on its rate";
    return {};
  }

  void build(const CscView& a) {
    release();
    const std::size_t n = a.n;
    m = n - k;
    a_column_start.assign(a.column_start.begin(), a.column_start.end());
    a_rows.assign(a.rows.begin(), a.rows.end());
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    diagonal_at.assign(k, kNone);
    rate_at.assign(k, kNone);
    other_at.clear();
    // S's column of an A column: q column c -> its v column c (reduced index of state k + c);
    // other columns c -> c − k.
    auto s_column = [&](std::size_t c) { return c < k ? c : c - k; };
    std::vector<std::map<std::size_t, std::size_t>> columns(m);  // per S column: row -> slot
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> q_by_row(m);  // (q column, A index)
    for (std::size_t c = 0; c < n; ++c) {
      for (auto p = static_cast<std::size_t>(a.column_start[c]); p < static_cast<std::size_t>(a.column_start[c + 1]); ++p) {
        const auto r = static_cast<std::size_t>(a.rows[p]);
        if (r < k) {
          if (c == r)
            diagonal_at[r] = p;
          else if (c == r + k)
            rate_at[r] = p;
          else
            other_at.push_back(p);
          continue;
        }
        columns[s_column(c)][r - k] = 0;
        if (c < k) q_by_row[r - k].emplace_back(c, p);
      }
    }
    q_row_start.assign(m + 1, 0);
    q_columns.clear();
    q_at.clear();
    for (std::size_t r = 0; r < m; ++r) {
      for (const auto& [c, p] : q_by_row[r]) {
        q_columns.push_back(c);
        q_at.push_back(p);
      }
      q_row_start[r + 1] = q_columns.size();
    }
    pattern_error.clear();
    for (std::size_t r = 0; r < k && pattern_error.empty(); ++r)
      if (diagonal_at[r] == kNone || rate_at[r] == kNone)
        pattern_error = "row " + std::to_string(r) + " lacks its diagonal or its rate entry";
    q_values.assign(q_at.size(), 0.0);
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
    direct.clear();
    times_gamma.clear();
    for (std::size_t c = 0; c < n; ++c)
      for (auto p = static_cast<std::size_t>(a.column_start[c]); p < static_cast<std::size_t>(a.column_start[c + 1]); ++p) {
        const auto r = static_cast<std::size_t>(a.rows[p]);
        if (r >= k) (c < k ? times_gamma : direct).emplace_back(p, columns[s_column(c)].at(r - k));
      }
    work.assign(m, 0.0);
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

std::string KinematicReduction::setup(const CscView& a) {
  Impl& s = *impl_;
  s.recoverable = false;
  if (s.k == 0 || 2 * s.k > a.n) return "the position-rate pairs do not fit the matrix";
  if (s.a_rows.empty() || !s.same_pattern(a)) s.build(a);
  if (const std::string why = s.check_kinematic_rows(a); !why.empty()) return why;
  std::fill(s.s_values.begin(), s.s_values.end(), 0.0);
  for (const auto& [from, to] : s.direct) s.s_values[to] += a.values[from];
  for (const auto& [from, to] : s.times_gamma) s.s_values[to] += s.gamma * a.values[from];
  for (std::size_t i = 0; i < s.q_at.size(); ++i) s.q_values[i] = a.values[s.q_at[i]];
  return s.factorize();
}

bool KinematicReduction::solve(std::span<const double> b, std::span<double> x) {
  Impl& s = *impl_;
  const std::size_t k = s.k;
  // b_r − A_rq b_q, then S x_r = that, then x_q = b_q + γ x_v.
  for (std::size_t r = 0; r < s.m; ++r) {
    double coupling = 0.0;
    for (std::size_t p = s.q_row_start[r]; p < s.q_row_start[r + 1]; ++p) coupling += s.q_values[p] * b[s.q_columns[p]];
    s.work[r] = b[k + r] - coupling;
  }
  if (!klu_l_solve(s.symbolic, s.numeric, static_cast<long>(s.m), 1, s.work.data(), &s.common)) return false;
  for (std::size_t i = 0; i < k; ++i) x[i] = b[i] + s.gamma * s.work[i];
  std::copy(s.work.begin(), s.work.end(), x.begin() + static_cast<std::ptrdiff_t>(k));
  return true;
}

bool KinematicReduction::last_failure_recoverable() const { return impl_->recoverable; }
std::size_t KinematicReduction::reduced_size() const { return impl_->m; }
std::size_t KinematicReduction::reduced_nonzeros() const { return impl_->s_rows.size(); }

}  // namespace raildyn::sim

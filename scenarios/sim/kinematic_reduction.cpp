#include "scenarios/sim/kinematic_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <klu.h>

namespace raildyn::sim {

namespace {

/// One entry of A in the rows r >= k, and where it goes in S: direct (a column of v
/// or rest) or times γ (a q column, moved onto its v column).
struct Scatter {
  std::size_t a_index;  // into A's values
  std::size_t s_index;  // into S's values
  bool times_gamma;
};

}  // namespace

struct KinematicReduction::Impl {
  std::size_t k;
  std::size_t m = 0;                        // n − k
  std::vector<long> a_column_start, a_rows; // A's pattern the reduction was built for
  std::vector<long> s_column_start, s_rows; // S, CSC, m × m
  std::vector<double> s_values;
  std::vector<Scatter> scatter;
  // A's q-column entries in the rows r >= k: (a_index, reduced row, q column) for b_r − A_rq b_q.
  struct Coupling {
    std::size_t a_index, row, column;
  };
  std::vector<Coupling> q_couplings;
  std::vector<double> work;  // reduced right-hand side / solution, m
  double gamma = 0.0;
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

  // The first k rows must be [I  −γI  0] with one γ. Returns the reason if not.
  std::string check_kinematic_rows(const CscView& a) {
    const std::size_t n = a.n;
    bool have_gamma = false;
    std::vector<int> seen(k, 0);
    for (std::size_t c = 0; c < n; ++c)
      for (auto p = static_cast<std::size_t>(a.column_start[c]); p < static_cast<std::size_t>(a.column_start[c + 1]);
           ++p) {
        const auto r = static_cast<std::size_t>(a.rows[p]);
        if (r >= k) continue;
        const double v = a.values[p];
        if (c == r) {
          if (v != 1.0) return "row " + std::to_string(r) + ": diagonal " + std::to_string(v) + ", expected 1";
          seen[r] |= 1;
        } else if (c == r + k) {
          if (!have_gamma) gamma = -v, have_gamma = true;
          if (v != -gamma) return "row " + std::to_string(r) + ": entry at its rate " + std::to_string(v) + ", expected " + std::to_string(-gamma);
          seen[r] |= 2;
        } else if (v != 0.0) {
          return "row " + std::to_string(r) + " (a position) depends on column " + std::to_string(c) +
                 ", not only on its rate";
        }
      }
    for (std::size_t r = 0; r < k; ++r)
      if (seen[r] != 3) return "row " + std::to_string(r) + " lacks its diagonal or its rate entry";
    return {};
  }

  void build(const CscView& a) {
    release();
    const std::size_t n = a.n;
    m = n - k;
    a_column_start.assign(a.column_start.begin(), a.column_start.end());
    a_rows.assign(a.rows.begin(), a.rows.end());
    // S's column of an A column: q column c -> its v column c (reduced index of state k + c);
    // other columns c -> c − k.
    auto s_column = [&](std::size_t c) { return c < k ? c : c - k; };
    std::vector<std::map<std::size_t, std::size_t>> columns(m);  // per S column: row -> slot
    for (std::size_t c = 0; c < n; ++c)
      for (auto p = static_cast<std::size_t>(a.column_start[c]); p < static_cast<std::size_t>(a.column_start[c + 1]); ++p)
        if (static_cast<std::size_t>(a.rows[p]) >= k) columns[s_column(c)][static_cast<std::size_t>(a.rows[p]) - k] = 0;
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
    scatter.clear();
    q_couplings.clear();
    for (std::size_t c = 0; c < n; ++c)
      for (auto p = static_cast<std::size_t>(a.column_start[c]); p < static_cast<std::size_t>(a.column_start[c + 1]); ++p) {
        const auto r = static_cast<std::size_t>(a.rows[p]);
        if (r < k) continue;
        scatter.push_back({p, columns[s_column(c)].at(r - k), c < k});
        if (c < k) q_couplings.push_back({p, r - k, c});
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
    if (!klu_l_refactor(s_column_start.data(), s_rows.data(), s_values.data(), symbolic, numeric, &common))
      return "KLU refactorization of the reduced matrix failed";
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
  if (2 * s.k > a.n) return "fewer states than position-rate pairs";
  if (const std::string why = s.check_kinematic_rows(a); !why.empty()) return why;
  if (s.a_rows.empty() || !s.same_pattern(a)) s.build(a);
  std::fill(s.s_values.begin(), s.s_values.end(), 0.0);
  for (const Scatter& e : s.scatter) s.s_values[e.s_index] += e.times_gamma ? s.gamma * a.values[e.a_index] : a.values[e.a_index];
  return s.factorize();
}

bool KinematicReduction::solve(const CscView& a, std::span<const double> b, std::span<double> x) {
  Impl& s = *impl_;
  const std::size_t k = s.k;
  // b_r − A_rq b_q, then S x_r = that, then x_q = b_q + γ x_v.
  std::copy(b.begin() + static_cast<std::ptrdiff_t>(k), b.end(), s.work.begin());
  for (const Impl::Coupling& c : s.q_couplings) s.work[c.row] -= a.values[c.a_index] * b[c.column];
  if (!klu_l_solve(s.symbolic, s.numeric, static_cast<long>(s.m), 1, s.work.data(), &s.common)) return false;
  for (std::size_t i = 0; i < k; ++i) x[i] = b[i] + s.gamma * s.work[i];
  std::copy(s.work.begin(), s.work.end(), x.begin() + static_cast<std::ptrdiff_t>(k));
  return true;
}

std::size_t KinematicReduction::reduced_size() const { return impl_->m; }
std::size_t KinematicReduction::reduced_nonzeros() const { return impl_->s_rows.size(); }

}  // namespace raildyn::sim

#include "scenarios/sim/kinematic_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include <Eigen/Dense>
#include <klu.h>

#include "scenarios/sim/small_dense.hpp"

namespace raildyn::sim {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// Root of i's set, with path halving (union-find over the further states).
std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

struct KinematicReduction::Impl {
  std::size_t k;
  std::size_t m = 0;        // n − k: the reduced unknowns, v (0..k−1) then the further states
  SparsityPattern pattern;  // J's pattern the reduction was built for
  // Where the first k rows' entries sit in J's values: the rate entry, any other.
  std::vector<std::size_t> rate_at, other_at;
  std::string pattern_error;  // a first-k row without its rate entry

  // Further states that couple only among a small group (an element's own states) are
  // eliminated locally: S's block of a group, S_bb, is factorized on its own and its
  // Schur complement S_kb S_bb⁻¹ S_bk taken off the kept unknowns' matrix T, which KLU
  // factorizes. A group is a connected component of S's further-state block.
  struct Block {
    std::vector<std::size_t> states;   // reduced indices
    std::size_t first = 0;             // its states' place among all blocks' states
    std::vector<std::size_t> rows;     // T indices of the kept rows that depend on the states
    std::vector<std::size_t> columns;  // T indices of the kept unknowns the states depend on
    Eigen::MatrixXd own, from_kept, to_kept;  // S_bb, S_bk (states × columns), S_kb (rows × states)
    Eigen::MatrixXd inverse, w, m;            // S_bb⁻¹, S_bb⁻¹ S_bk, S_kb S_bb⁻¹
    Eigen::MatrixXd update;                   // S_kb S_bb⁻¹ S_bk
    Eigen::MatrixXd scratch;                  // S_bb, eliminated while inverting
    std::vector<std::size_t> t_slots;  // T value index of (rows[i], columns[j]), column-major
  };
  std::vector<Block> blocks;
  // All blocks' states together (index `first` + local), for the solve's three dense
  // products: the blocks' S_bb⁻¹ (block-diagonal), S_bb⁻¹ S_bk and S_kb S_bb⁻¹, zero
  // outside the blocks. Dense because they are small (16 states × 26 kept on hs_emu) and
  // a dense product runs vectorized; per block they were 5 small products a solve.
  std::vector<std::size_t> local_states;  // reduced index of each, in that order
  Eigen::MatrixXd all_inverse, all_w, all_m;
  Eigen::VectorXd local_rhs, local_solution;
  std::vector<std::size_t> t_of;  // reduced index -> T index, kNone for a block's state
  std::vector<long> t_column_start, t_rows;  // T, CSC, kept × kept
  std::vector<double> t_values;
  // S = I − γ J_rr − γ² J_rq P entry by entry: J index, where it goes, and whether its
  // coefficient is γ (J_rr) or γ² (J_rq, its q column moved onto the v column).
  struct Entry {
    std::size_t jacobian_at;
    double* target;
    bool squared;
  };
  std::vector<Entry> entries;
  std::vector<double*> identity;  // S's diagonal, wherever it went
  // γ J_rq, m × k, dense (column-major, zero where J_rq has no entry): the solve's
  // b_r + γ J_rq b_q is then one matrix-vector product (Eigen). On hs_emu J_rq is half
  // full (556 of 1 092), so the dense product does no more arithmetic than an indexed
  // sparse one and runs vectorized.
  std::vector<std::pair<std::size_t, std::size_t>> q_entries;  // (J index, place in gamma_jrq)
  Eigen::MatrixXd gamma_jrq;
  Eigen::VectorXd work, t_work;  // reduced right-hand side / solution (m), T's (kept)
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

  // S's entries (reduced row, reduced column, J index, γ²?) from J's pattern; fills the
  // first rows' checks and the q entries on the way.
  struct SEntry {
    std::size_t row, column, jacobian_at;
    bool squared;
  };
  std::vector<SEntry> s_entries_of(const SparsityPattern& j_pattern) {
    const std::size_t n = j_pattern.size;
    rate_at.assign(k, kNone);
    other_at.clear();
    q_entries.clear();
    std::vector<SEntry> s;
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t p = j_pattern.column_start[c]; p < j_pattern.column_start[c + 1]; ++p) {
        const std::size_t r = j_pattern.rows[p];
        if (r < k) {
          if (c == r + k)
            rate_at[r] = p;
          else
            other_at.push_back(p);
          continue;
        }
        // A q column moves onto its v column (reduced index c); the others shift by k.
        if (c < k) {
          s.push_back({r - k, c, p, true});
          q_entries.emplace_back(p, (r - k) + m * c);
        } else {
          s.push_back({r - k, c - k, p, false});
        }
      }
    pattern_error.clear();
    for (std::size_t r = 0; r < k && pattern_error.empty(); ++r)
      if (rate_at[r] == kNone) pattern_error = "row " + std::to_string(r) + " lacks its rate entry";
    return s;
  }

  // Groups of further states (reduced index >= k) connected through S; the ones of at
  // most kMaxLocalBlock states become blocks, the rest stay kept.
  void find_blocks(const std::vector<SEntry>& s) {
    std::vector<std::size_t> parent(m);
    std::iota(parent.begin(), parent.end(), 0);
    for (const SEntry& e : s)
      if (e.row >= k && e.column >= k) parent[find_root(parent, e.row)] = find_root(parent, e.column);
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t r = k; r < m; ++r) groups[find_root(parent, r)].push_back(r);
    blocks.clear();
    t_of.assign(m, kNone);
    std::size_t kept = 0;
    for (std::size_t r = 0; r < k; ++r) t_of[r] = kept++;
    for (auto& [root, states] : groups) {
      if (states.size() <= kMaxLocalBlock) {
        blocks.emplace_back().states = std::move(states);
      } else {
        for (std::size_t r : states) t_of[r] = kept++;
      }
    }
  }

  void build(const SparsityPattern& j_pattern) {
    release();
    pattern = j_pattern;
    m = j_pattern.size - k;
    const std::vector<SEntry> s = s_entries_of(j_pattern);
    find_blocks(s);
    std::vector<std::pair<std::size_t, std::size_t>> block_of(m, {kNone, kNone});  // (block, local)
    for (std::size_t b = 0; b < blocks.size(); ++b)
      for (std::size_t i = 0; i < blocks[b].states.size(); ++i) block_of[blocks[b].states[i]] = {b, i};
    const std::size_t kept = static_cast<std::size_t>(std::count_if(t_of.begin(), t_of.end(), [](std::size_t t) {
      return t != kNone;
    }));
    // T's pattern: the kept entries of S, its diagonal, and each block's rows × columns.
    std::vector<std::set<std::size_t>> t_pattern(kept);
    for (std::size_t t = 0; t < kept; ++t) t_pattern[t].insert(t);
    std::vector<std::set<std::size_t>> rows_of(blocks.size()), columns_of(blocks.size());
    for (const SEntry& e : s) {
      const std::size_t tr = t_of[e.row], tc = t_of[e.column];
      if (tr != kNone && tc != kNone) t_pattern[tc].insert(tr);
      else if (tr != kNone) rows_of[block_of[e.column].first].insert(tr);
      else if (tc != kNone) columns_of[block_of[e.row].first].insert(tc);
    }
    for (std::size_t b = 0; b < blocks.size(); ++b)
      for (std::size_t tc : columns_of[b]) t_pattern[tc].insert(rows_of[b].begin(), rows_of[b].end());
    t_column_start.assign(kept + 1, 0);
    t_rows.clear();
    for (std::size_t c = 0; c < kept; ++c) {
      t_rows.insert(t_rows.end(), t_pattern[c].begin(), t_pattern[c].end());
      t_column_start[c + 1] = static_cast<long>(t_rows.size());
    }
    t_values.assign(t_rows.size(), 0.0);
    auto t_slot = [&](std::size_t tr, std::size_t tc) {
      const auto first = t_rows.begin() + t_column_start[tc], last = t_rows.begin() + t_column_start[tc + 1];
      return static_cast<std::size_t>(std::lower_bound(first, last, static_cast<long>(tr)) - t_rows.begin());
    };
    local_states.clear();
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      Block& blk = blocks[b];
      blk.rows.assign(rows_of[b].begin(), rows_of[b].end());
      blk.columns.assign(columns_of[b].begin(), columns_of[b].end());
      const auto ns = static_cast<Eigen::Index>(blk.states.size()), nr = static_cast<Eigen::Index>(blk.rows.size()),
                 nc = static_cast<Eigen::Index>(blk.columns.size());
      blk.own = Eigen::MatrixXd::Zero(ns, ns);
      blk.from_kept = Eigen::MatrixXd::Zero(ns, nc);
      blk.to_kept = Eigen::MatrixXd::Zero(nr, ns);
      blk.inverse = Eigen::MatrixXd::Zero(ns, ns);
      blk.scratch = Eigen::MatrixXd::Zero(ns, ns);
      blk.w = Eigen::MatrixXd::Zero(ns, nc);
      blk.update = Eigen::MatrixXd::Zero(nr, nc);
      blk.m = Eigen::MatrixXd::Zero(nr, ns);
      blk.first = local_states.size();
      local_states.insert(local_states.end(), blk.states.begin(), blk.states.end());
      blk.t_slots.clear();
      for (std::size_t j = 0; j < blk.columns.size(); ++j)
        for (std::size_t i = 0; i < blk.rows.size(); ++i) blk.t_slots.push_back(t_slot(blk.rows[i], blk.columns[j]));
    }
    // Where each S entry and S's diagonal go (pointers into storage that no longer moves).
    auto local = [](const std::vector<std::size_t>& list, std::size_t t) {
      return static_cast<Eigen::Index>(std::lower_bound(list.begin(), list.end(), t) - list.begin());
    };
    auto target = [&](std::size_t row, std::size_t column) -> double* {
      const std::size_t tr = t_of[row], tc = t_of[column];
      if (tr != kNone && tc != kNone) return &t_values[t_slot(tr, tc)];
      if (tr != kNone) {
        Block& blk = blocks[block_of[column].first];
        return &blk.to_kept(local(blk.rows, tr), static_cast<Eigen::Index>(block_of[column].second));
      }
      Block& blk = blocks[block_of[row].first];
      const auto i = static_cast<Eigen::Index>(block_of[row].second);
      if (tc != kNone) return &blk.from_kept(i, local(blk.columns, tc));
      return &blk.own(i, static_cast<Eigen::Index>(block_of[column].second));
    };
    entries.clear();
    for (const SEntry& e : s) entries.push_back({e.jacobian_at, target(e.row, e.column), e.squared});
    identity.clear();
    for (std::size_t r = 0; r < m; ++r) identity.push_back(target(r, r));
    gamma_jrq = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(k));
    work = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
    t_work = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(kept));
    const auto nl = static_cast<Eigen::Index>(local_states.size()), nk = static_cast<Eigen::Index>(kept);
    all_inverse = Eigen::MatrixXd::Zero(nl, nl);
    all_w = Eigen::MatrixXd::Zero(nl, nk);
    all_m = Eigen::MatrixXd::Zero(nk, nl);
    local_rhs = Eigen::VectorXd::Zero(nl);
    local_solution = Eigen::VectorXd::Zero(nl);
    symbolic = klu_l_analyze(static_cast<long>(kept), t_column_start.data(), t_rows.data(), &common);
  }

  // Each block's inverse and its Schur complement off T. A zero pivot: singular at this γ.
  std::string eliminate_blocks() {
    for (Block& blk : blocks) {
      blk.scratch = blk.own;
      if (!invert_small(blk.scratch, blk.inverse)) {
        recoverable = true;
        return "the block of states " + std::to_string(k + blk.states.front()) + ".." +
               std::to_string(k + blk.states.back()) + " is singular at this step";
      }
      // W = S_bb⁻¹ S_bk, M = S_kb S_bb⁻¹ and T −= M S_bk (about 1 100 multiply-adds
      // for a hydraulic damper's block).
      multiply_small(blk.inverse, blk.from_kept, blk.w);
      multiply_small(blk.to_kept, blk.inverse, blk.m);
      multiply_small(blk.m, blk.from_kept, blk.update);
      const double* update = blk.update.data();  // column-major, as t_slots
      for (std::size_t i = 0; i < blk.t_slots.size(); ++i) t_values[blk.t_slots[i]] -= update[i];
      const auto first = static_cast<Eigen::Index>(blk.first), size = blk.inverse.rows();
      all_inverse.block(first, first, size, size) = blk.inverse;
      for (std::size_t j = 0; j < blk.columns.size(); ++j)
        all_w.block(first, static_cast<Eigen::Index>(blk.columns[j]), size, 1) = blk.w.col(static_cast<Eigen::Index>(j));
      for (std::size_t i = 0; i < blk.rows.size(); ++i)
        all_m.block(static_cast<Eigen::Index>(blk.rows[i]), first, 1, size) = blk.m.row(static_cast<Eigen::Index>(i));
    }
    return {};
  }

  std::string factorize() {
    if (!symbolic) return "KLU analysis of the reduced matrix failed (status " + std::to_string(common.status) + ")";
    if (!numeric) {
      numeric = klu_l_factor(t_column_start.data(), t_rows.data(), t_values.data(), symbolic, &common);
      return numeric ? std::string() : "KLU factorization of the reduced matrix failed (singular?)";
    }
    if (!klu_l_refactor(t_column_start.data(), t_rows.data(), t_values.data(), symbolic, numeric, &common)) {
      recoverable = true;  // a zero pivot at this γ: a smaller step may do (as SUNDIALS' KLU wrapper)
      return "KLU refactorization of the reduced matrix failed (zero pivot)";
    }
    // As SUNDIALS' KLU wrapper: when the cheap reciprocal condition estimate gets small,
    // a sharper estimate decides whether the pivots of the first factorization still do.
    const double limit = std::pow(std::numeric_limits<double>::epsilon(), 2.0 / 3.0);
    if (!klu_l_rcond(symbolic, numeric, &common)) return "KLU condition estimate failed";
    if (common.rcond < limit) {
      if (!klu_l_condest(t_column_start.data(), t_values.data(), symbolic, numeric, &common))
        return "KLU condition estimate failed";
      if (common.condest > 1.0 / limit) {
        klu_l_free_numeric(&numeric, &common);
        numeric = klu_l_factor(t_column_start.data(), t_rows.data(), t_values.data(), symbolic, &common);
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
  const double gamma_squared = gamma * gamma;
  std::fill(s.t_values.begin(), s.t_values.end(), 0.0);
  for (Impl::Block& blk : s.blocks) {
    blk.own.setZero();
    blk.from_kept.setZero();
    blk.to_kept.setZero();
  }
  for (double* d : s.identity) *d = 1.0;
  for (const Impl::Entry& e : s.entries) *e.target -= (e.squared ? gamma_squared : gamma) * jacobian[e.jacobian_at];
  double* gamma_jrq = s.gamma_jrq.data();
  for (const auto& [from, to] : s.q_entries) gamma_jrq[to] = gamma * jacobian[from];
  std::string why = s.eliminate_blocks();
  if (why.empty()) why = s.factorize();
  s.factorized = why.empty();
  return why;
}

bool KinematicReduction::solve(std::span<const double> b, std::span<double> x) {
  Impl& s = *impl_;
  if (!s.factorized) return false;
  const std::size_t k = s.k;
  // b_r + γ J_rq b_q; the blocks' states eliminated from it; T x_t = that; the blocks'
  // states back from x_t; then x_q = b_q + γ x_v.
  const auto m = static_cast<Eigen::Index>(s.m), kk = static_cast<Eigen::Index>(k);
  s.work = Eigen::Map<const Eigen::VectorXd>(b.data() + k, m);
  s.work.noalias() += s.gamma_jrq * Eigen::Map<const Eigen::VectorXd>(b.data(), kk);
  for (std::size_t r = 0; r < s.m; ++r)
    if (s.t_of[r] != kNone) s.t_work[static_cast<Eigen::Index>(s.t_of[r])] = s.work[static_cast<Eigen::Index>(r)];
  for (std::size_t i = 0; i < s.local_states.size(); ++i)
    s.local_rhs[static_cast<Eigen::Index>(i)] = s.work[static_cast<Eigen::Index>(s.local_states[i])];
  s.t_work.noalias() -= s.all_m * s.local_rhs;
  if (!klu_l_solve(s.symbolic, s.numeric, static_cast<long>(s.t_work.size()), 1, s.t_work.data(), &s.common))
    return false;
  s.local_solution.noalias() = s.all_inverse * s.local_rhs;
  s.local_solution.noalias() -= s.all_w * s.t_work;
  for (std::size_t r = 0; r < s.m; ++r)
    if (s.t_of[r] != kNone) s.work[static_cast<Eigen::Index>(r)] = s.t_work[static_cast<Eigen::Index>(s.t_of[r])];
  for (std::size_t i = 0; i < s.local_states.size(); ++i)
    s.work[static_cast<Eigen::Index>(s.local_states[i])] = s.local_solution[static_cast<Eigen::Index>(i)];
  for (std::size_t i = 0; i < k; ++i) x[i] = b[i] + s.gamma * s.work[static_cast<Eigen::Index>(i)];
  std::copy(s.work.data(), s.work.data() + m, x.begin() + static_cast<std::ptrdiff_t>(k));
  return true;
}

bool KinematicReduction::last_failure_recoverable() const { return impl_->recoverable; }
std::size_t KinematicReduction::reduced_size() const { return impl_->m; }
std::size_t KinematicReduction::factorized_size() const { return impl_->t_work.size(); }
std::size_t KinematicReduction::reduced_nonzeros() const { return impl_->t_rows.size(); }
std::size_t KinematicReduction::local_blocks() const { return impl_->blocks.size(); }

}  // namespace raildyn::sim

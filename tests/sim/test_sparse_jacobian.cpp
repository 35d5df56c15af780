// The grouped (Curtis–Powell–Reid) difference Jacobian over
// VehicleModel::jacobian_pattern() against a plain one-column-at-a-time
// difference Jacobian of the same system with the same steps, on hs_emu with
// the hydraulic and with the Maxwell yaw dampers at a perturbed state.
//
// Why the tolerances: with a complete pattern the two agree exactly. A row i
// that does not depend on y_k computes f_i from the same numbers whether y_k is
// perturbed or not, so (a) every dense entry outside the pattern is exactly 0
// and (b) each grouped entry is the same quotient as the dense one; 1e-12
// relative leaves room for nothing but rounding. A missing entry (i, k) gives
// a dense entry ≠ 0 outside the pattern and adds J_ik h_k / h_j to the grouped
// entry (i, j) of the column j grouped with k: both fail. The last test removes
// one entry and checks that the comparison sees it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/vehicle_run/vehicle_system.hpp"
#include "scenarios/sim/grouped_jacobian.hpp"
#include "scenarios/sim/sparsity_pattern.hpp"
#include "vehicle/equilibrium.hpp"
#include "vehicle/vehicle_model.hpp"

using namespace raildyn;

namespace {

constexpr double kSpeed = 300.0 / 3.6;  // [m/s], the benchmark's speed

vehicle::VehicleParams hs_emu(const std::string& variant) {
  return input::load_vehicle_file(std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/vehicles/hs_emu.yaml",
                                  {{"yaw_damper", variant}});
}

/// The static equilibrium, then every state moved by a fraction (0.05 to 0.45,
/// alternating sign) of its typical magnitude: wheelsets 0.05-0.45 mm off centre,
/// all velocities nonzero, the dampers off rest, so every coupling is active.
std::vector<double> perturbed_state(const vehicle::VehicleModel& m, const vehicle_run::VehicleSystem& s) {
  std::vector<double> y = vehicle::static_equilibrium(m, s.op(0.0), m.initial_state()).y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double fraction = 0.05 + 0.1 * static_cast<double>(i % 5);
    y[i] += (i % 2 == 0 ? 1.0 : -1.0) * fraction * m.state_info(i).typical_magnitude;
  }
  return y;
}

struct Mismatch {
  std::size_t outside = 0;  ///< dense entries ≠ 0 outside the pattern
  std::size_t inside = 0;   ///< grouped entries off the dense ones by more than 1e-12 relative
  std::string first;        ///< the first one, for the failure message
};

/// Grouped against dense differences with steps h_j = 1e-6 × typical magnitude.
Mismatch compare(const vehicle::VehicleModel& m, const vehicle_run::VehicleSystem& system,
                 const sim::SparsityPattern& pattern, const std::vector<double>& y) {
  const std::size_t n = m.size();
  std::vector<double> h(n), f0(n), f(n), yp = y;
  for (std::size_t j = 0; j < n; ++j) h[j] = 1e-6 * m.state_info(j).typical_magnitude;
  EXPECT_EQ(system.rhs(0.0, y, f0), sim::RhsStatus::ok);

  sim::GroupedDifferenceJacobian grouped(pattern);
  std::vector<double> values(pattern.nonzeros());
  EXPECT_EQ(grouped.evaluate(system, 0.0, y, f0, h, values), sim::RhsStatus::ok);

  Mismatch out;
  for (std::size_t j = 0; j < n; ++j) {
    yp[j] = y[j] + h[j];
    EXPECT_EQ(system.rhs(0.0, yp, f), sim::RhsStatus::ok);
    const double step = yp[j] - y[j];
    yp[j] = y[j];
    std::size_t k = pattern.column_start[j];
    for (std::size_t i = 0; i < n; ++i) {
      const double dense = (f[i] - f0[i]) / step;
      const bool in_pattern = k < pattern.column_start[j + 1] && pattern.rows[k] == i;
      const double grouped_value = in_pattern ? values[k++] : 0.0;
      const bool bad = in_pattern ? std::abs(grouped_value - dense) > 1e-12 * std::abs(dense) : dense != 0.0;
      if (!bad) continue;
      ++(in_pattern ? out.inside : out.outside);
      if (out.first.empty())
        out.first = "d(" + m.state_name(i) + ")/d(" + m.state_name(j) + "): dense " + std::to_string(dense) +
                    ", grouped " + std::to_string(grouped_value);
    }
  }
  return out;
}

class SparseJacobian : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST(SparsityPattern, AddsTheDiagonalSortsAndMergesDuplicates) {
  const sim::SparsityPattern p = sim::make_sparsity_pattern(3, {{2, 0}, {0, 2}, {2, 0}, {1, 0}});
  EXPECT_EQ(p.column_start, (std::vector<std::size_t>{0, 3, 4, 6}));
  EXPECT_EQ(p.rows, (std::vector<std::size_t>{0, 1, 2, 1, 0, 2}));
  EXPECT_THROW(sim::make_sparsity_pattern(3, {{3, 0}}), std::invalid_argument);
}

TEST(SparsityPattern, GroupsShareNoRowAndNeedAtLeastTheDensestRow) {
  // Tridiagonal 7 x 7: three groups are enough (columns j, j+3, ...), and necessary.
  std::vector<std::pair<std::size_t, std::size_t>> entries;
  for (std::size_t i = 0; i + 1 < 7; ++i) entries.insert(entries.end(), {{i, i + 1}, {i + 1, i}});
  const sim::SparsityPattern p = sim::make_sparsity_pattern(7, entries);
  const sim::ColumnGroups g = sim::group_columns(p);
  EXPECT_EQ(g.count, 3u);
  for (std::size_t a = 0; a < 7; ++a)
    for (std::size_t b = a + 1; b < 7; ++b) {
      if (g.group_of[a] == g.group_of[b]) {
        EXPECT_GE(b - a, 3u) << "columns " << a << " and " << b << " share a row";
      }
    }
}

TEST(SparsityPattern, ASubsetIsGroupedAmongItselfOnly) {
  // Tridiagonal 7 x 7, columns {0, 1, 4}: 0 and 1 share rows 0 and 1; 4 shares none
  // with either, so two groups, and column 4 joins one of them.
  std::vector<std::pair<std::size_t, std::size_t>> entries;
  for (std::size_t i = 0; i + 1 < 7; ++i) entries.insert(entries.end(), {{i, i + 1}, {i + 1, i}});
  const sim::SparsityPattern p = sim::make_sparsity_pattern(7, entries);
  const sim::ColumnGroups g = sim::group_columns(p, {0, 1, 4});
  EXPECT_EQ(g.count, 2u);
  EXPECT_NE(g.group_of[0], g.group_of[1]);
  EXPECT_LT(g.group_of[4], 2u);
}

TEST_P(SparseJacobian, ARefreshRecomputesTheFastStatesColumnsAndKeepsTheOthers) {
  const vehicle::VehicleModel model(hs_emu(GetParam()));
  const vehicle_run::VehicleSystem system(model, {kSpeed, 0.0, 0.0});
  const sim::SparsityPattern pattern = sim::make_sparsity_pattern(model.size(), system.jacobian_pattern());
  const std::size_t n = model.size();
  const std::vector<double> y0 = perturbed_state(model, system);
  std::vector<double> y1 = y0;  // every state moved once more by a third of its typical magnitude
  for (std::size_t i = 0; i < n; ++i) y1[i] += 0.3 * model.state_info(i).typical_magnitude;
  std::vector<double> h(n), f0(n), f1(n);
  for (std::size_t j = 0; j < n; ++j) h[j] = 1e-6 * model.state_info(j).typical_magnitude;
  ASSERT_EQ(system.rhs(0.0, y0, f0), sim::RhsStatus::ok);
  ASSERT_EQ(system.rhs(0.0, y1, f1), sim::RhsStatus::ok);

  std::vector<double> at0(pattern.nonzeros()), at1(pattern.nonzeros()), refreshed(pattern.nonzeros());
  const std::vector<std::size_t> fast = system.fast_states();
  ASSERT_EQ(fast.size(), n - model.z_offset());  // the yaw dampers' states
  sim::GroupedDifferenceJacobian full(pattern);
  full.set_refresh_columns(fast);  // so that full evaluations difference the fast columns alike
  ASSERT_EQ(full.evaluate(system, 0.0, y0, f0, h, at0), sim::RhsStatus::ok);
  ASSERT_EQ(full.evaluate(system, 0.0, y1, f1, h, at1), sim::RhsStatus::ok);
  sim::GroupedDifferenceJacobian partial(pattern);
  partial.set_refresh_columns(fast);
  EXPECT_EQ(partial.refresh_group_count(), fast.size());  // the carbody rows see every damper state
  ASSERT_EQ(partial.evaluate(system, 0.0, y0, f0, h, refreshed), sim::RhsStatus::ok);
  ASSERT_EQ(partial.refresh(system, 0.0, y1, f1, h, refreshed), sim::RhsStatus::ok);
  std::size_t changed = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const bool is_fast = j >= model.z_offset();
    for (std::size_t k = pattern.column_start[j]; k < pattern.column_start[j + 1]; ++k) {
      // The same quotients as a full evaluation, exactly: at y1 for the fast columns, at y0 for the rest.
      EXPECT_EQ(refreshed[k], is_fast ? at1[k] : at0[k]) << model.state_name(pattern.rows[k]) << " / "
                                                         << model.state_name(j);
      changed += at0[k] != at1[k];
    }
  }
  EXPECT_GT(changed, 0u);  // y0 and y1 really give different Jacobians
}

TEST_P(SparseJacobian, GroupedDifferencesEqualDenseDifferencesOnHsEmu) {
  const vehicle::VehicleModel model(hs_emu(GetParam()));
  const vehicle_run::VehicleSystem system(model, {kSpeed, 0.0, 0.0});
  const sim::SparsityPattern pattern = sim::make_sparsity_pattern(model.size(), system.jacobian_pattern());
  const std::vector<double> y = perturbed_state(model, system);
  const Mismatch m = compare(model, system, pattern, y);
  EXPECT_EQ(m.outside, 0u) << "the pattern misses entries, e.g. " << m.first;
  EXPECT_EQ(m.inside, 0u) << m.first;
  // The point of the grouping: far fewer right-hand sides than columns
  // (hs_emu: the carbody row alone depends on 40-52 columns, so not below that).
  EXPECT_LT(sim::GroupedDifferenceJacobian(pattern).group_count(), model.size());
}

TEST_P(SparseJacobian, AMissingEntryIsDetected) {
  const vehicle::VehicleModel model(hs_emu(GetParam()));
  const vehicle_run::VehicleSystem system(model, {kSpeed, 0.0, 0.0});
  // Drop d(ws1 ÿ)/d(bogie1 y): the primary suspension's lateral spring, always active.
  const std::size_t ws1 = *model.body_index("ws1"), bogie1 = *model.body_index("bogie1");
  const std::size_t row = model.v_offset() + *model.dof_index(ws1, vehicle::Dof::y);
  const std::size_t column = *model.dof_index(bogie1, vehicle::Dof::y);
  std::vector<std::pair<std::size_t, std::size_t>> entries = system.jacobian_pattern();
  const auto it = std::find(entries.begin(), entries.end(), std::pair{row, column});
  ASSERT_NE(it, entries.end());
  entries.erase(it);
  const std::vector<double> y = perturbed_state(model, system);
  const Mismatch m = compare(model, system, sim::make_sparsity_pattern(model.size(), entries), y);
  EXPECT_GE(m.outside, 1u);
}

// The yaw dampers join bogie frames and carbody, both rigid: a change of a damper's
// states changes ẏ only through that damper, so the vehicle's local path
// (VehicleSystem::rhs_fast_perturbed: the damper alone, its change of load added to the
// two bodies' accelerations) must give the full right-hand side at the perturbed state.
// Expected: the damper's own ż rows exactly (the same function of the same inputs); the
// body rows to rounding of the wrench sums, 1e-12 of (|ÿ| + 1 m/s²) (1e-16 of the
// carbody's gravity over its mass is ~1e-15 m/s²). A damper state the local path
// ignored would move the damper's force by ~1e2-1e4 N, ~1e-2-1 m/s² on a bogie.
TEST_P(SparseJacobian, TheDamperOnlyPathGivesTheFullRightHandSide) {
  const vehicle::VehicleModel model(hs_emu(GetParam()));
  const vehicle_run::VehicleSystem system(model, {kSpeed, 0.0, 0.0});
  const std::size_t n = model.size();
  const std::vector<double> y = perturbed_state(model, system);
  ASSERT_TRUE(system.begin_fast_perturbations(0.0, y));
  std::vector<double> f_local(n), f_full(n), f0(n);
  ASSERT_EQ(system.rhs(0.0, y, f0), sim::RhsStatus::ok);
  std::size_t moved = 0;
  for (std::size_t j : system.fast_states()) {
    std::vector<double> yp = y;
    yp[j] += 0.2 * model.state_info(j).typical_magnitude;  // large enough to see, inside the damper's domain
    if (j + 1 < n) yp[j + 1] -= 0.1 * model.state_info(j + 1).typical_magnitude;  // two states at once
    ASSERT_EQ(system.rhs_fast_perturbed(yp, f_local), sim::RhsStatus::ok) << model.state_name(j);
    ASSERT_EQ(system.rhs(0.0, yp, f_full), sim::RhsStatus::ok) << model.state_name(j);
    for (std::size_t i = 0; i < n; ++i) {
      const double tolerance = i >= model.z_offset() ? 0.0 : 1e-12 * (std::abs(f_full[i]) + 1.0);
      EXPECT_LE(std::abs(f_local[i] - f_full[i]), tolerance)
          << "d/dt " << model.state_name(i) << " with " << model.state_name(j) << " perturbed";
      moved += i < model.z_offset() && std::abs(f_full[i] - f0[i]) > 1e-6;
    }
  }
  EXPECT_GT(moved, 0u);  // the perturbations did reach the bodies
}

TEST(SparseJacobianLocalPath, OnlyElementsBetweenRigidBodiesQualify) {
  const vehicle::VehicleModel model(hs_emu("hydraulic"));
  const std::size_t primary = *model.element_index("bogie1_primary1_l");
  EXPECT_FALSE(model.element_on_rigid_bodies(primary));
  EXPECT_TRUE(model.element_on_rigid_bodies(*model.element_index("bogie1_yaw_damper_l")));
  vehicle::Workspace ws = model.make_workspace();
  std::vector<double> y = model.initial_state(), y_dot(model.size());
  const vehicle::Operating op{0.0, 0.0, kSpeed};
  ASSERT_TRUE(model.rhs(op, y, y_dot, ws));
  const std::vector<std::size_t> changed{primary};
  std::vector<double> out(model.size());
  EXPECT_THROW(model.rhs_after_element_states(op, ws, y_dot, y, changed, out), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(YawDampers, SparseJacobian, ::testing::Values("hydraulic", "maxwell_fitted"));

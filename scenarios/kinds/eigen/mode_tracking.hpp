#pragma once
// The same mode across a speed list, followed by its shape rather than by its
// name: a mode's dominant DOF (its name) can change with speed (a carbody lateral
// mode that becomes carbody yaw), and two modes can swap names. Each oscillatory
// mode at a speed is matched to the mode at the speed before whose shape is the
// most alike by the modal assurance criterion MAC = |aᴴb|² / (|a|² |b|²), the pairs
// of largest MAC first (greedy); a mode with no match of MAC ≥ kTrackCorrelation
// starts a track of its own.

#include <vector>

#include "scenarios/kinds/eigen/modal_analysis.hpp"

namespace raildyn::eigen {

/// Shapes correlated less than this start a new track [-].
inline constexpr double kTrackCorrelation = 0.5;

/// |aᴴb|² / (|a|² |b|²): 1 for the same shape, 0 for orthogonal ones (0 for an empty one).
double shape_correlation(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

/// Track ids of `modes` (one per mode, -1 for a real mode), following `previous`
/// (the modes at the speed before, with their ids `previous_tracks`; both empty at
/// the first speed). New tracks take ids from `next_id`, which is advanced.
std::vector<int> follow_modes(const std::vector<Mode>& previous, const std::vector<int>& previous_tracks,
                              const std::vector<Mode>& modes, int& next_id);

}  // namespace raildyn::eigen

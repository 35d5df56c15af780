#include "scenarios/kinds/eigen/mode_tracking.hpp"

#include <algorithm>
#include <complex>
#include <tuple>

namespace raildyn::eigen {

double shape_correlation(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (na == 0.0 || nb == 0.0 || a.size() != b.size()) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);
}

std::vector<int> follow_modes(const std::vector<Mode>& previous, const std::vector<int>& previous_tracks,
                              const std::vector<Mode>& modes, int& next_id) {
  std::vector<int> tracks(modes.size(), -1);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // (MAC, mode, previous mode)
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (modes[i].frequency <= 0.0) continue;
    for (std::size_t j = 0; j < previous.size() && j < previous_tracks.size(); ++j) {
      if (previous_tracks[j] < 0) continue;
      const double mac = shape_correlation(modes[i].shape, previous[j].shape);
      if (mac >= kTrackCorrelation) pairs.emplace_back(mac, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<bool> taken(previous.size(), false);
  for (const auto& [mac, i, j] : pairs) {
    if (tracks[i] >= 0 || taken[j]) continue;
    tracks[i] = previous_tracks[j];
    taken[j] = true;
  }
  for (std::size_t i = 0; i < modes.size(); ++i)
    if (modes[i].frequency > 0.0 && tracks[i] < 0) tracks[i] = next_id++;
  return tracks;
}

}  // namespace raildyn::eigen

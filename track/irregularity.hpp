#pragma once
// Track irregularities: the four channels of docs/theory/track.md#irregularity-channels sampled on an s grid.

#include <array>
#include <vector>

#include "track/channel.hpp"

namespace raildyn::track {

/// Irregularities of the two rails at one s, track frame T (y left, z up) [m]:
/// y_L,R = y_a ± g/2, z_L,R = z_v ± b θ_c with b = 0.75 m.
struct RailIrregularity {
  double y_left = 0.0;   ///< Lateral displacement of the left rail [m].
  double y_right = 0.0;  ///< Lateral displacement of the right rail [m].
  double z_left = 0.0;   ///< Vertical displacement of the left rail [m].
  double z_right = 0.0;  ///< Vertical displacement of the right rail [m].
};

/// Samples of the four channels (SI: m, cross-level rad) at strictly increasing s [m],
/// interpolated by a C² cubic spline with not-a-knot ends (exact for cubics). C² so that
/// a vehicle running over it sees inputs (value, slope, curvature × V²) without a jump
/// at every sample: with the earlier C¹ interpolation the curvature jumped every 0.25 m,
/// i.e. every 3 ms at 300 km/h, and the integrator had to restart its order each time.
class Irregularity {
 public:
  /// Samples per channel, each the size of s (>= 2). Throws std::invalid_argument if s is
  /// not strictly increasing or any value is not finite (naming channel, index, value).
  Irregularity(std::vector<double> s, std::array<std::vector<double>, channel_count> channels);

  /// Sample positions s [m].
  const std::vector<double>& s() const { return s_; }
  /// Samples of a channel [m] or [rad].
  const std::vector<double>& samples(Channel c) const { return v_[index(c)]; }
  /// First sample position [m].
  double s_begin() const { return s_.front(); }
  /// Last sample position [m].
  double s_end() const { return s_.back(); }

  /// Interpolated value at s [m] ∈ [s_begin, s_end] ([m] or [rad]); throws std::out_of_range outside.
  double value(Channel c, double s) const;
  /// Interpolated derivative d/ds at s [m/m] or [rad/m]; throws std::out_of_range outside.
  double slope(Channel c, double s) const;
  /// Interpolated second derivative d²/ds² at s [1/m] or [rad/m²]; continuous; throws
  /// std::out_of_range outside.
  double curvature(Channel c, double s) const;
  /// Value [m] or [rad], d/ds and d²/ds² of one channel at one s.
  struct ChannelSample {
    double value = 0.0, slope = 0.0, curvature = 0.0;
  };
  /// All channels at s [m] (index as track::index), the same numbers as value, slope and
  /// curvature but with one interval search instead of one per call (the vehicle asks
  /// for ten per wheelset per evaluation); throws std::out_of_range outside.
  std::array<ChannelSample, channel_count> at(double s) const;
  /// Per-rail irregularities at s [m].
  RailIrregularity rails(double s) const;
  /// Per-rail derivatives d/ds at s [m/m].
  RailIrregularity rail_slopes(double s) const;

 private:
  std::size_t interval(double s) const;
  double value_in(std::size_t i, Channel c, double s) const;  // s in [s_i, s_i+1]
  double slope_in(std::size_t i, Channel c, double s) const;
  double curvature_in(std::size_t i, Channel c, double s) const;

  std::vector<double> s_;
  double inverse_mean_step_ = 0.0;  // (samples − 1)/(s_end − s_begin) [1/m], interval()'s first guess
  std::array<std::vector<double>, channel_count> v_;
  std::array<std::vector<double>, channel_count> m_;  // node slopes of the C² spline
};

}  // namespace raildyn::track

#pragma once
// What `raildyn track` reports of a setup's irregularities: per channel the
// standard deviation against the target spectrum's integral over the band, the
// PSD estimate against the target, and the 1/3-octave band means.

#include <array>
#include <optional>
#include <vector>

#include "scenarios/kinds/track/track_setup.hpp"
#include "track/psd_estimate.hpp"

namespace raildyn::track_setup {

struct ChannelReport {
  track::Channel channel = track::Channel::alignment;
  double sigma = 0.0;                  ///< standard deviation of the samples [m] or [rad]
  std::optional<double> sigma_target;  ///< sqrt of ∫ S dΩ over the band [m] or [rad] (with a spectrum)
  track::SpectrumEstimate estimate;    ///< periodogram (generated) or Welch (file); empty if the channel is zero
  std::vector<double> target;          ///< S at estimate.omega (with a spectrum)
  std::vector<track::BandComparison> bands;  ///< 1/3-octave bands inside the band (with a spectrum)
  /// The band with the largest |relative error| among those holding at least min_lines lines.
  std::optional<track::BandComparison> worst;
  /// Lines a band needs to count for `worst`: 1 for deterministic amplitudes, 100 for
  /// random ones (docs/theory/track.md#generation: their band means scatter by 3/sqrt(N); fewer lines are unchecked).
  std::size_t min_lines = 1;
};

struct TrackReport {
  std::array<ChannelReport, track::channel_count> channels;
};

/// Never fails for a setup that loaded.
TrackReport analyse_track(const TrackSetup& setup);

}  // namespace raildyn::track_setup

#pragma once
// The track setup and its report in a result file.
//
// Root: s, alignment, vertical, cross_level, gauge (docs/theory/track.md#irregularity-channels); rails/y_left,
// y_right, z_left, z_right; layout/s, x, y, heading, curvature, cant (φ > 0 left rail
// up), cant_height; psd/<channel>/omega, estimate, target and psd/<channel>/bands/lo,
// centre, hi, lines, estimate, target, relative_error (attributes sigma, sigma_target).
// Attributes: source, psd, seed, amplitudes, lambda_min, lambda_max, spacing, period.

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/track/track_runner.hpp"

namespace raildyn::track_setup {

void write_track_results(io::ResultFile& file, const TrackSetup& setup, const TrackReport& report);

/// Unit of a channel's samples ("m", or "rad" for cross_level) and of its PSD.
const char* channel_unit(track::Channel c);
const char* psd_unit(track::Channel c);

}  // namespace raildyn::track_setup

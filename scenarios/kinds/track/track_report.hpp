#pragma once
// The track report as a person reads it (a table) and as a script reads it
// (JSON with the same content, SI units).

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "scenarios/kinds/track/track_runner.hpp"

namespace raildyn::track_setup {

/// The layout and the irregularities' source in a few lines, then one row per channel:
/// σ generated, σ of the target over the band, their ratio, the worst 1/3-octave band.
std::string format_track_summary(const TrackSetup& setup, const TrackReport& report);

/// {"layout": {...}, "irregularities": {...}, "channels": {name: {"sigma", "sigma_target",
/// "worst_band": {"centre", "lines", "relative_error"}}}}.
nlohmann::json track_json(const TrackSetup& setup, const TrackReport& report);

}  // namespace raildyn::track_setup

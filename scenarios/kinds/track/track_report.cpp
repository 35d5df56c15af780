#include "scenarios/kinds/track/track_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace raildyn::track_setup {
namespace {

const char* kind_name(track::SegmentKind k) {
  switch (k) {
    case track::SegmentKind::tangent: return "tangent";
    case track::SegmentKind::arc: return "arc";
    case track::SegmentKind::clothoid: return "clothoid";
  }
  return "";
}

std::string segment_text(const track::Segment& g) {
  std::string text = fmt::format("{} {:g} m", kind_name(g.kind), g.length);
  if (g.kind == track::SegmentKind::tangent) return text;
  text += g.kind == track::SegmentKind::clothoid ? " to " : ", ";
  text += g.curvature == 0.0 ? "straight"
                             : fmt::format("R {:g} m {}", 1.0 / std::abs(g.curvature), g.curvature > 0.0 ? "left" : "right");
  if (g.cant != 0.0) text += fmt::format(", cant {:g} mm", std::abs(track::cant_height(g.cant)) * 1e3);
  return text;
}

const char* amplitudes_name(track::Amplitudes a) { return a == track::Amplitudes::random ? "random" : "deterministic"; }

// Shown in mm (mrad for cross-level): SI times 1e3.
const char* display_unit(track::Channel c) { return c == track::Channel::cross_level ? "mrad" : "mm"; }

}  // namespace

std::string format_track_summary(const TrackSetup& setup, const TrackReport& report) {
  std::string out;
  const auto& layout = *setup.layout;
  out += fmt::format("layout: {} segment(s), {:g} m:", layout.segments().size(), layout.length());
  for (const auto& g : layout.segments()) out += "\n  " + segment_text(g);
  const auto& irr = setup.irregularity();
  const auto& band = setup.generation.band;
  if (setup.generated) {
    out += fmt::format("\nirregularities: {} spectrum, seed {}, {} amplitudes, wavelengths {:.4g} to {:.4g} m, "
                       "spacing {:g} m, {} samples (period {:g} m)\n",
                       setup.psd->name(), setup.generation.seed, amplitudes_name(setup.generation.amplitudes),
                       band.lambda_min, band.lambda_max, setup.generation.spacing, irr.s().size(),
                       setup.generated->period);
  } else {
    out += fmt::format("\nirregularities: file, {} samples over {:g} m; Welch segments of {:g} m; band {:.4g} to {:.4g} m{}\n",
                       irr.s().size(), irr.s_end() - irr.s_begin(), setup.welch_segment, band.lambda_min,
                       band.lambda_max, setup.psd ? ", compared with " + setup.psd->name() : "");
  }
  const bool random = setup.generated && setup.generation.amplitudes == track::Amplitudes::random;
  out += fmt::format("  {:<12} {:>12} {:>12} {:>7}   {}\n", "channel", "sigma", "target", "ratio",
                     random ? "worst 1/3-octave band of >= 100 lines (estimate/target - 1)"
                            : "worst 1/3-octave band (estimate/target - 1)");
  for (const auto& r : report.channels) {
    const char* unit = display_unit(r.channel);
    const std::string target =
        r.sigma_target ? fmt::format("{:.4f} {}", *r.sigma_target * 1e3, unit) : "-";
    const std::string ratio =
        r.sigma_target && *r.sigma_target > 0.0 ? fmt::format("{:.4f}", r.sigma / *r.sigma_target) : "-";
    const std::string worst =
        r.worst ? fmt::format("{:+.2f} % at {:.4g} rad/m ({:.4g} m, {} lines)", 100.0 * r.worst->relative_error(),
                              r.worst->band.centre, 2.0 * 3.14159265358979323846 / r.worst->band.centre,
                              r.worst->lines)
                : r.bands.empty() ? "-"
                                  : fmt::format("no band of {} lines or more", r.min_lines);
    out += fmt::format("  {:<12} {:>12} {:>12} {:>7}   {}\n", track::channel_name(r.channel),
                       fmt::format("{:.4f} {}", r.sigma * 1e3, unit), target, ratio, worst);
  }
  return out;
}

nlohmann::json track_json(const TrackSetup& setup, const TrackReport& report) {
  nlohmann::json j;
  auto segments = nlohmann::json::array();
  for (const auto& g : setup.layout->segments())
    segments.push_back(
        {{"type", kind_name(g.kind)}, {"length", g.length}, {"curvature", g.curvature}, {"cant", g.cant}});
  j["layout"] = {{"length", setup.layout->length()}, {"segments", segments}};
  const auto& band = setup.generation.band;
  nlohmann::json irr = {{"source", setup.source == Source::psd ? "psd" : "file"},
                        {"samples", setup.irregularity().s().size()},
                        {"lambda_min", band.lambda_min},
                        {"lambda_max", band.lambda_max}};
  if (setup.psd) irr["psd"] = setup.psd->name();
  if (setup.generated) {
    irr["seed"] = setup.generation.seed;
    irr["amplitudes"] = amplitudes_name(setup.generation.amplitudes);
    irr["spacing"] = setup.generation.spacing;
    irr["period"] = setup.generated->period;
  }
  j["irregularities"] = irr;
  nlohmann::json channels;
  for (const auto& r : report.channels) {
    nlohmann::json c = {{"sigma", r.sigma}};
    c["sigma_target"] = r.sigma_target ? nlohmann::json(*r.sigma_target) : nlohmann::json();
    c["worst_band_min_lines"] = r.min_lines;
    if (r.worst)
      c["worst_band"] = {{"centre", r.worst->band.centre}, {"lines", r.worst->lines},
                         {"relative_error", r.worst->relative_error()}};
    channels[std::string(track::channel_name(r.channel))] = c;
  }
  j["channels"] = channels;
  return j;
}

}  // namespace raildyn::track_setup

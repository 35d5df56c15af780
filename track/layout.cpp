#include "track/layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace raildyn::track {

namespace {

constexpr double max_cant = 0.2;        // [rad], about 300 mm over 1.5 m
constexpr double max_curvature = 0.1;   // [1/m], radius 10 m
constexpr double max_panel = 5.0;       // [m], Gauss–Legendre panel length for x, y

std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

[[noreturn]] void bad_segment(std::size_t i, const char* field, double value, const std::string& expected) {
  std::ostringstream msg;
  msg << "expected " << expected << ", got " << value;
  throw LayoutError("segments[" + std::to_string(i) + "]." + field, msg.str());
}

}  // namespace

double cant_angle(double h, double rail_distance) { return std::asin(h / rail_distance); }
double cant_height(double phi, double rail_distance) { return rail_distance * std::sin(phi); }

Layout::Layout(std::vector<Segment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) throw LayoutError("segments", "expected at least one");
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& g = segments_[i];
    if (!(std::isfinite(g.length) && g.length > 0.0)) bad_segment(i, "length", g.length, "> 0 m");
    if (!(std::isfinite(g.curvature) && std::abs(g.curvature) <= max_curvature)) {
      bad_segment(i, "curvature", g.curvature,
                  "|κ| <= 0.1 1/m, a radius >= 10 m" +
                      (std::isfinite(g.curvature) && g.curvature != 0.0
                           ? " (this one " + number(1.0 / std::abs(g.curvature)) + " m)"
                           : std::string()));
    }
    if (!(std::isfinite(g.cant) && std::abs(g.cant) < max_cant)) {
      bad_segment(i, "cant", g.cant, "|φ| < 0.2 rad");
    }
    if (g.kind == SegmentKind::tangent && g.curvature != 0.0) {
      bad_segment(i, "curvature", g.curvature, "0 on a tangent");
    }
    if (g.kind == SegmentKind::tangent && g.cant != 0.0) {
      bad_segment(i, "cant", g.cant, "0 on a tangent");
    }
  }
  start_.reserve(segments_.size() + 1);
  start_.push_back(evaluate(0, 0.0, true));
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    start_.push_back(evaluate(i, segments_[i].length, true));
  }
}

std::size_t Layout::segment_index(double s) const {
  // The segment whose [start, end) contains s; the last one also holds s = length().
  const auto it = std::upper_bound(start_.begin(), start_.end() - 1, s,
                                   [](double v, const LayoutPoint& p) { return v < p.s; });
  return static_cast<std::size_t>(it - start_.begin()) - 1;
}

// State at local arc length u ∈ [0, length] in segment i; uses start_[i] when it exists
// (start_[0] is built from the origin). Heading is exact (quadratic in u); x and y are
// closed-form on tangents and arcs and, on a clothoid, ∫ cos ψ, ∫ sin ψ by 8-point
// Gauss–Legendre on panels of at most 5 m, error < 1e-12 m per km at the curvatures
// allowed (tested against the closed-form circle); without `with_position` x, y stay at
// the segment start's.
LayoutPoint Layout::evaluate(std::size_t i, double u, bool with_position) const {
  const Segment& g = segments_[i];
  LayoutPoint p0;
  if (i < start_.size()) {
    p0 = start_[i];
  }
  // Values at the segment start: those at the end of the previous segment.
  const double k_prev = i == 0 ? 0.0 : segments_[i - 1].curvature;
  const double c_prev = i == 0 ? 0.0 : segments_[i - 1].cant;
  double k0 = g.curvature;
  double dk = 0.0;
  double c0 = g.cant;
  double dc = 0.0;
  if (g.kind == SegmentKind::clothoid) {
    k0 = k_prev;
    dk = (g.curvature - k_prev) / g.length;
    c0 = c_prev;
    dc = (g.cant - c_prev) / g.length;
  }
  const auto heading = [&](double v) { return p0.heading + k0 * v + 0.5 * dk * v * v; };
  constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                    0.9602898564975363};
  constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873,
                                    0.2223810344533745, 0.1012285362903763};
  double dx = 0.0;
  double dy = 0.0;
  if (with_position && dk == 0.0) {
    // Constant curvature: the chord 2 sin(κu/2)/κ (→ u on a tangent) at the mean heading,
    // exact and O(1); quadrature here cost 5000 panels per call at 25 km down a tangent.
    const double half_turn = 0.5 * k0 * u;
    const double chord = std::abs(half_turn) < 1e-8 ? u : 2.0 * std::sin(half_turn) / k0;
    dx = chord * std::cos(p0.heading + half_turn);
    dy = chord * std::sin(p0.heading + half_turn);
  } else if (with_position && u > 0.0) {
    const int panels = static_cast<int>(std::ceil(u / max_panel));
    const double h = u / panels;
    for (int k = 0; k < panels; ++k) {
      const double mid = (k + 0.5) * h;
      for (std::size_t q = 0; q < x.size(); ++q) {
        for (const double sign : {-1.0, 1.0}) {
          const double psi = heading(mid + sign * x[q] * 0.5 * h);
          dx += w[q] * 0.5 * h * std::cos(psi);
          dy += w[q] * 0.5 * h * std::sin(psi);
        }
      }
    }
  }
  LayoutPoint p;
  p.s = p0.s + u;
  p.x = p0.x + dx;
  p.y = p0.y + dy;
  p.heading = heading(u);
  p.curvature = k0 + dk * u;
  p.dcurvature_ds = dk;
  p.cant = c0 + dc * u;
  p.dcant_ds = dc;
  p.cant_height = cant_height(p.cant);
  return p;
}

LayoutPoint Layout::evaluate_at(double s, bool with_position) const {
  if (!(s >= 0.0 && s <= length())) {
    std::ostringstream msg;
    msg << "layout: s: expected 0 <= s <= " << length() << " m, got " << s;
    throw std::out_of_range(msg.str());
  }
  const std::size_t i = segment_index(s);
  return evaluate(i, s - start_[i].s, with_position);
}

LayoutPoint Layout::at(double s) const { return evaluate_at(s, true); }

LayoutPoint Layout::alignment_at(double s) const { return evaluate_at(s, false); }

}  // namespace raildyn::track

#pragma once
// Track layout: tangents, circular arcs and clothoid transitions with cant.
// Sign convention (docs/theory/track.md#layout): x along the track at s = 0, y to the left, z up;
// curvature κ > 0 curves left (heading increases with s); cant φ > 0 raises the
// left rail (banks the track frame about +x, roll left side up).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace raildyn::track {

/// Kind of a layout segment.
enum class SegmentKind {
  tangent,   ///< κ = 0 and φ = 0.
  arc,       ///< Constant κ and φ.
  clothoid,  ///< κ and φ linear in s from the previous segment's end values to this one's.
};

/// One segment of a layout (a plain parameter struct, e.g. read from YAML).
struct Segment {
  SegmentKind kind = SegmentKind::tangent;
  double length = 0.0;     ///< Arc length [m], > 0.
  double curvature = 0.0;  ///< Arc: κ; clothoid: κ at its end [1/m], > 0 curving left; tangent: 0.
  double cant = 0.0;       ///< Arc: φ; clothoid: φ at its end [rad], > 0 left rail up; tangent: 0.
};

/// Cant angle φ [rad] of a cant height h [m] (elevation of the left rail over the right)
/// over the rail-centre distance 2b [m] (default 1.5 m): φ = asin(h / 2b).
double cant_angle(double cant_height, double rail_distance = 1.5);
/// Cant height h = 2b sin φ [m] of a cant angle φ [rad] over the rail-centre distance 2b [m].
double cant_height(double cant_angle, double rail_distance = 1.5);

/// State of the track centreline at arc length s.
struct LayoutPoint {
  double s = 0.0;               ///< Arc length [m].
  double x = 0.0;               ///< Position in the ground frame [m].
  double y = 0.0;               ///< Position in the ground frame [m] (left of the initial heading).
  double heading = 0.0;         ///< Heading ψ from the ground x axis [rad], dψ/ds = κ.
  double curvature = 0.0;       ///< κ [1/m], > 0 curving left.
  double dcurvature_ds = 0.0;   ///< dκ/ds [1/m²] (one-sided at segment ends: that of the segment
                                ///< containing s, the later one at a junction).
  double cant = 0.0;            ///< Cant angle φ [rad], > 0 left rail up.
  double dcant_ds = 0.0;        ///< dφ/ds [rad/m] (same one-sided rule).
  double cant_height = 0.0;     ///< Cant height 2b sin φ [m] over 2b = 1.5 m.
};

/// A segment parameter outside the layout's domain, named by its field path
/// ("segments[2].curvature"), so that a loader reports it at the key that gave it.
/// what() is "layout: <field>: <message>".
class LayoutError : public std::invalid_argument {
 public:
  LayoutError(std::string field, std::string message)
      : std::invalid_argument("layout: " + field + ": " + message), field_(std::move(field)),
        message_(std::move(message)) {}
  const std::string& field() const { return field_; }      ///< e.g. "segments[2].curvature"
  const std::string& message() const { return message_; }  ///< "expected ..., got ..."

 private:
  std::string field_;
  std::string message_;
};

/// A layout: segments one after another from s = 0 at the origin, heading along x.
class Layout {
 public:
  /// Validates the segments; throws std::invalid_argument naming segments[i].field,
  /// the value and what was expected (length > 0, finite values, |φ| < 0.2 rad,
  /// a tangent with κ = φ = 0, |κ| ≤ 0.1 1/m).
  explicit Layout(std::vector<Segment> segments);

  /// Total length [m].
  double length() const { return start_.back().s; }
  /// State at arc length s ∈ [0, length()]; throws std::out_of_range outside.
  LayoutPoint at(double s) const;
  /// The same without the ground position (x, y are those of the segment's start): heading,
  /// curvature, cant and their derivatives in O(1) also on clothoids, for per-step use.
  LayoutPoint alignment_at(double s) const;
  /// Segments as given.
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::size_t segment_index(double s) const;
  LayoutPoint evaluate(std::size_t i, double u, bool with_position) const;
  LayoutPoint evaluate_at(double s, bool with_position) const;  // range-checked s

  std::vector<Segment> segments_;
  std::vector<LayoutPoint> start_;  // state at the start of each segment, plus the end
};

}  // namespace raildyn::track

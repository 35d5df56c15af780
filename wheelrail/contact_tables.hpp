#pragma once
// The wheelset's contact geometry as a function of its lateral position
// relative to the track (and of the gauge deviation): the wheelrail tables
// preprocessed once into per-point columns (with the Hertz coefficients of each
// point's curvatures) and interpolated in the right-hand side without
// allocation: a C² cubic spline in y (spline_slopes.hpp), linear in the gauge
// deviation. C² because the wheelset's z̈ and φ̈ use d²/dy² of rise and roll:
// with the earlier C¹ Hermite (slopes by central differences) they jumped at
// every 0.05 mm table row, and each jump cost the integrator a step-size and
// order restart. A point's columns are splined over each run of rows that have
// it, so a point still appears and vanishes where the table says.
//
// A point the table has at one end of a row interval only appears or vanishes
// somewhere inside it (the table cannot say where): over that interval its
// Hertz stiffness is faded by the C² step 6u⁵ − 15u⁴ + 10u³ from 0 at the row
// without it to full at the row with it, its other columns continued along
// their spline tangent from that row. Without the fade a point appeared with
// its full stiffness, and where its gap is within the Hertz approach (tens of
// µm) its share of the wheel load jumped: by about half the load at the
// S1002/60E1 second contact near |y| = 3.4 mm, a yaw-moment jump that cost
// CVODE a cluster of failed steps at each crossing. Between the gauge tables a
// point present in one only is faded linearly, as every column is.
//
// Each wheel has two slots: 0 the tread (field-side) point, 1 the flange-side
// point, as ContactModel finds them; a slot is absent where the table has no
// such local minimum.

#include <array>
#include <cstddef>
#include <vector>

#include "wheelrail/contact_table.hpp"
#include "wheelrail/creep_law.hpp"
#include "wheelrail/hertz.hpp"

namespace raildyn::vehicle {

/// Wheel and rail of the vehicle (every wheelset has the same pair).
struct WheelRailParams {
  wheelrail::WheelsetGeometry wheelset;
  wheelrail::TrackGeometry track;
  /// Search settings; roll_in_rolling_radius is set from the model options.
  wheelrail::ContactSearchOptions search;
  wheelrail::Grid lateral_grid;                        ///< y − y_track [m] (default ±15 mm, 0.05 mm)
  wheelrail::Grid gauge_grid{-3e-3, 3e-3, 13};         ///< Δgauge [m] of the 2-D tables (default of docs/theory/wheelrail.md#gauge-deviation)
  wheelrail::ElasticMaterial material;                 ///< Hertz and Kalker material (E 210 GPa, ν 0.3)
  wheelrail::CreepLawParams creep_law = wheelrail::LinearKalkerParams{};
};

/// One contact point at an interpolated position, track frame T.
struct ContactPointSample {
  bool present = false;
  double gap = 0.0;             ///< vertical clearance [m] (0 at the rigid contact)
  double y = 0.0;               ///< lateral position relative to the track centreline [m]
  double z = 0.0;               ///< rail-surface height [m]
  double rolling_radius = 0.0;  ///< [m]
  double contact_angle = 0.0;   ///< δ [rad], > 0 tilting toward the track centre
  double stiffness = 0.0;       ///< Hertz K_H in N = K_H d^1.5 [N/m^1.5], faded where the point appears (above)
  double a_unit = 0.0;          ///< semi-axis along x at N = 1 N [m]; a = a_unit N^(1/3)
  double b_unit = 0.0;          ///< lateral semi-axis at N = 1 N [m]
};

/// Wheelset kinematics and contact points at one position.
struct ContactSample {
  double roll = 0.0, roll_dy = 0.0, roll_dyy = 0.0;  ///< φ_w [rad] and d/dy [rad/m], d²/dy² [rad/m²]
  double rise = 0.0, rise_dy = 0.0, rise_dyy = 0.0;  ///< axle rise [m], d/dy [-], d²/dy² [1/m]
  std::array<std::array<ContactPointSample, 2>, 2> points{};  ///< [left, right][tread, flange]
};

class ContactTables {
 public:
  /// Builds the 1-D table, or the 2-D tables when `gauge_2d`. Throws
  /// std::invalid_argument / std::runtime_error from the contact search.
  ContactTables(const WheelRailParams& params, bool roll_in_rolling_radius, bool gauge_2d);

  /// Sample at lateral position y_rel = y_w − y_track [m] and gauge deviation [m].
  /// False (out unchanged) outside the tables.
  bool sample(double y_rel, double gauge_deviation, ContactSample& out) const;

  double y_min() const { return grid_.first; }  ///< [m]
  double y_max() const { return grid_.last; }   ///< [m]
  double gauge_min() const;                     ///< [m] (0 for the 1-D table)
  double gauge_max() const;                     ///< [m]
  /// Mean rolling radius of the centred wheelset on the nominal track [m]: the
  /// r0 of the nominal spin Ω = V/r0 (no longitudinal creep when centred).
  double centred_rolling_radius() const { return centred_radius_; }
  /// Axle height of the centred wheelset on the nominal track [m].
  double centred_axle_height() const { return centred_axle_height_; }
  /// Points whose transverse curvature sum B was raised to keep a Hertz ellipse
  /// (conformal or concave pairs; B >= A/20).
  std::size_t clamped_points() const { return clamped_; }
  /// The table rows of gauge deviation 0, as built (for reports and tests).
  const wheelrail::ContactTable& nominal_table() const { return nominal_; }

 private:
  static constexpr std::size_t kPerPoint = 8;
  static constexpr std::size_t kColumns = 2 + 4 * kPerPoint;
  static constexpr std::size_t kStiffness = 5;  // a point's stiffness column (preprocess)
  struct Table {
    double gauge = 0.0;
    std::vector<double> values;  // rows × kColumns
    std::vector<double> slopes;  // rows × kColumns: spline node slopes per grid step
    std::vector<unsigned char> present;  // rows × 4 (wheel*2 + slot)
  };
  /// Where y falls in the lateral grid, and the cubic Hermite basis there: the same
  /// for every gauge table (one grid), so computed once per sample.
  struct Stencil {
    std::size_t k = 0;             // interval [k, k + 1] of the grid
    double u = 0.0;                // position in it [-], 0..1
    double h00 = 0, h10 = 0, h01 = 0, h11 = 0;  // value weights of v_k, m_k, v_k+1, m_k+1
    double d00 = 0, d10 = 0, d01 = 0, d11 = 0;  // their d/du
    double e00 = 0, e10 = 0, e01 = 0, e11 = 0;  // their d²/du²
    double fade_in = 0.0;          // C² step 0 -> 1 over the interval [-]
  };
  /// One point's columns (gap ... b_unit) at the stencil and its stiffness fade
  /// weight [-] (0: absent); the columns are set only when the weight is > 0.
  struct PointColumns {
    double weight = 0.0;
    std::array<double, kPerPoint> c{};
  };
  Table preprocess(const wheelrail::ContactTable& t);
  Stencil stencil(double y) const;
  /// Roll, d/dy, d²/dy², rise, d/dy, d²/dy² from one table (units of ContactSample).
  using Kinematics = std::array<double, 6>;
  Kinematics sample_kinematics(const Table& t, const Stencil& s) const;
  /// Point slot q (wheel * 2 + slot) of one table.
  PointColumns sample_point(const Table& t, const Stencil& s, std::size_t q) const;

  wheelrail::Grid grid_;
  double step_ = 0.0;  // lateral grid spacing [m], precomputed at construction
  std::vector<Table> tables_;  // by increasing gauge deviation
  wheelrail::ContactTable nominal_;
  wheelrail::ElasticMaterial material_;
  double centred_radius_ = 0.0;
  double centred_axle_height_ = 0.0;
  std::size_t clamped_ = 0;
};

}  // namespace raildyn::vehicle

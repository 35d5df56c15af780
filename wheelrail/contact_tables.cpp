#include "wheelrail/contact_tables.hpp"

#include <algorithm>
#include <cmath>

#include "wheelrail/spline_slopes.hpp"

namespace raildyn::vehicle {

namespace {
// Wheel coordinate below which a lone point is the flange-side one [m]: the
// S1002 flange root (section C/D) starts at s = −26 mm; conical wheels never get there.
constexpr double kFlangeSideS = -0.025;
}  // namespace

ContactTables::ContactTables(const WheelRailParams& params, bool roll_in_rolling_radius, bool gauge_2d)
    : grid_(params.lateral_grid),
      step_((grid_.last - grid_.first) / static_cast<double>(grid_.count - 1)),
      material_(params.material) {
  wheelrail::ContactSearchOptions options = params.search;
  options.roll_in_rolling_radius = roll_in_rolling_radius;
  const wheelrail::ContactModel model(params.wheelset, params.track, options);
  nominal_ = wheelrail::build_contact_table(model, grid_, 0.0);
  if (gauge_2d) {
    for (const wheelrail::ContactTable& t : wheelrail::build_contact_table_2d(model, grid_, params.gauge_grid))
      tables_.push_back(preprocess(t));
  } else {
    tables_.push_back(preprocess(nominal_));
  }
  const wheelrail::ContactState centred = model.solve(0.0);
  centred_radius_ = 0.5 * (centred.wheels[0].contact().rolling_radius + centred.wheels[1].contact().rolling_radius);
  centred_axle_height_ = centred.axle_height;
}

double ContactTables::gauge_min() const { return tables_.front().gauge; }
double ContactTables::gauge_max() const { return tables_.back().gauge; }

ContactTables::Table ContactTables::preprocess(const wheelrail::ContactTable& t) {
  Table out;
  out.gauge = t.gauge_deviation;
  out.values.assign(t.rows.size() * kColumns, 0.0);
  out.present.assign(t.rows.size() * 4, 0);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const wheelrail::ContactState& row = t.rows[r];
    double* v = &out.values[r * kColumns];
    v[0] = row.roll;
    v[1] = row.rise;
    for (std::size_t w = 0; w < 2; ++w) {
      const wheelrail::WheelContact& wc = row.wheels[w];
      for (int k = 0; k < wc.count; ++k) {
        const wheelrail::ContactPoint& p = wc.points[static_cast<std::size_t>(k)];
        std::size_t slot = static_cast<std::size_t>(k);
        if (wc.count == 1) slot = (p.wheel_s < kFlangeSideS) ? 1 : 0;
        const double A = p.hertz_A();
        double B = p.hertz_B();
        if (!(B >= A / 20.0)) {
          B = A / 20.0;
          ++clamped_;
        }
        const wheelrail::HertzContact h = wheelrail::hertz_contact(A, B, 1.0, material_);
        double* c = v + 2 + (w * 2 + slot) * kPerPoint;
        c[0] = p.gap;
        c[1] = p.y;
        c[2] = p.z;
        c[3] = p.rolling_radius;
        c[4] = p.contact_angle;
        c[5] = h.stiffness;
        c[6] = h.a;
        c[7] = h.b;
        out.present[r * 4 + w * 2 + slot] = 1;
      }
    }
  }
  // Spline node slopes, column by column: roll and rise over the whole grid, a
  // point's columns over each run of consecutive rows that have the point.
  const std::size_t rows = t.rows.size();
  out.slopes.assign(rows * kColumns, 0.0);
  std::vector<double> run;
  auto spline_run = [&](std::size_t column, std::size_t first, std::size_t last) {  // rows [first, last)
    run.clear();
    for (std::size_t r = first; r < last; ++r) run.push_back(out.values[r * kColumns + column]);
    const std::vector<double> m = spline_slopes(run);
    for (std::size_t r = first; r < last; ++r) out.slopes[r * kColumns + column] = m[r - first];
  };
  spline_run(0, 0, rows);
  spline_run(1, 0, rows);
  for (std::size_t q = 0; q < 4; ++q) {
    for (std::size_t first = 0; first < rows;) {
      if (!out.present[first * 4 + q]) {
        ++first;
        continue;
      }
      std::size_t last = first;
      while (last < rows && out.present[last * 4 + q]) ++last;
      for (std::size_t c = 0; c < kPerPoint; ++c) spline_run(2 + q * kPerPoint + c, first, last);
      first = last;
    }
  }
  return out;
}

inline ContactTables::Stencil ContactTables::stencil(double y) const {
  const auto n = static_cast<std::size_t>(grid_.count);
  const double x = (y - grid_.first) / step_;
  Stencil s;
  // x >= 0 (sample checks y against the grid): truncation is floor.
  s.k = std::min(static_cast<std::size_t>(x), n - 2);
  const double u = x - static_cast<double>(s.k);
  s.u = u;
  // Cubic Hermite basis on [0, 1] and its derivatives; with the spline's node slopes.
  s.h00 = 2 * u * u * u - 3 * u * u + 1;
  s.h10 = u * u * u - 2 * u * u + u;
  s.h01 = -2 * u * u * u + 3 * u * u;
  s.h11 = u * u * u - u * u;
  s.d00 = 6 * u * u - 6 * u;
  s.d10 = 3 * u * u - 4 * u + 1;
  s.d01 = -s.d00;
  s.d11 = 3 * u * u - 2 * u;
  s.e00 = 12 * u - 6;
  s.e10 = 6 * u - 4;
  s.e01 = -s.e00;
  s.e11 = 6 * u - 2;
  // C² step from 0 at u = 0 to 1 at u = 1 (value, slope and curvature continuous).
  s.fade_in = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  return s;
}

inline ContactTables::Kinematics ContactTables::sample_kinematics(const Table& t, const Stencil& s) const {
  const double* v0 = &t.values[s.k * kColumns];
  const double* v1 = v0 + kColumns;
  const double* m0 = &t.slopes[s.k * kColumns];
  const double* m1 = m0 + kColumns;
  Kinematics out;
  for (std::size_t c = 0; c < 2; ++c) {  // roll, rise
    out[3 * c] = s.h00 * v0[c] + s.h10 * m0[c] + s.h01 * v1[c] + s.h11 * m1[c];
    out[3 * c + 1] = (s.d00 * v0[c] + s.d10 * m0[c] + s.d01 * v1[c] + s.d11 * m1[c]) / step_;
    out[3 * c + 2] = (s.e00 * v0[c] + s.e10 * m0[c] + s.e01 * v1[c] + s.e11 * m1[c]) / (step_ * step_);
  }
  return out;
}

inline ContactTables::PointColumns ContactTables::sample_point(const Table& t, const Stencil& s, std::size_t q) const {
  const bool at0 = t.present[s.k * 4 + q], at1 = t.present[(s.k + 1) * 4 + q];
  PointColumns p;
  p.weight = at0 && at1 ? 1.0 : at1 ? s.fade_in : at0 ? 1.0 - s.fade_in : 0.0;
  if (!(p.weight > 0.0)) return p;
  const std::size_t base = s.k * kColumns + 2 + q * kPerPoint;
  const double* v0 = &t.values[base];
  const double* v1 = v0 + kColumns;
  const double* m0 = &t.slopes[base];
  const double* m1 = m0 + kColumns;
  // Inside the run the spline; past its end the tangent at the row that has the point.
  // (One loop per case over the contiguous columns, so that the compiler vectorizes it.)
  if (at0 && at1) {
    for (std::size_t c = 0; c < kPerPoint; ++c) p.c[c] = s.h00 * v0[c] + s.h10 * m0[c] + s.h01 * v1[c] + s.h11 * m1[c];
  } else if (at0) {
    for (std::size_t c = 0; c < kPerPoint; ++c) p.c[c] = v0[c] + m0[c] * s.u;
  } else {
    for (std::size_t c = 0; c < kPerPoint; ++c) p.c[c] = v1[c] - m1[c] * (1.0 - s.u);
  }
  p.c[kStiffness] *= p.weight;
  return p;
}

namespace {

void set_kinematics(ContactSample& out, const std::array<double, 6>& k) {
  out.roll = k[0];
  out.roll_dy = k[1];
  out.roll_dyy = k[2];
  out.rise = k[3];
  out.rise_dy = k[4];
  out.rise_dyy = k[5];
}

/// A present point from its 8 columns c, in the table's order (preprocess).
void set_point(ContactPointSample& p, const double* c) {
  p.present = true;
  p.gap = c[0];
  p.y = c[1];
  p.z = c[2];
  p.rolling_radius = c[3];
  p.contact_angle = c[4];
  p.stiffness = c[5];
  p.a_unit = c[6];
  p.b_unit = c[7];
}

}  // namespace

bool ContactTables::sample(double y_rel, double gauge_deviation, ContactSample& out) const {
  if (!(y_rel >= grid_.first && y_rel <= grid_.last)) return false;
  const bool one_d = tables_.size() == 1;
  if (!one_d && !(gauge_deviation >= gauge_min() && gauge_deviation <= gauge_max())) return false;
  const Stencil s = stencil(y_rel);
  if (one_d) {
    const Table& t = tables_.front();
    set_kinematics(out, sample_kinematics(t, s));
    for (std::size_t q = 0; q < 4; ++q) {
      const PointColumns c = sample_point(t, s, q);
      ContactPointSample& p = out.points[q / 2][q % 2];
      p.present = c.weight > 0.0;
      if (p.present) set_point(p, c.c.data());
    }
    return true;
  }
  // Linear in the gauge deviation between the two bracketing tables.
  std::size_t j = 0;
  while (j + 2 < tables_.size() && gauge_deviation > tables_[j + 1].gauge) ++j;
  const Table &ta = tables_[j], &tb = tables_[j + 1];
  const double w = (gauge_deviation - ta.gauge) / (tb.gauge - ta.gauge);
  auto mix = [w](double p, double q) { return (1.0 - w) * p + w * q; };
  const Kinematics ka = sample_kinematics(ta, s), kb = sample_kinematics(tb, s);
  Kinematics k;
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = mix(ka[i], kb[i]);
  set_kinematics(out, k);
  for (std::size_t q = 0; q < 4; ++q) {
    const PointColumns a = sample_point(ta, s, q), b = sample_point(tb, s, q);
    const bool in_a = a.weight > 0.0, in_b = b.weight > 0.0;
    ContactPointSample& p = out.points[q / 2][q % 2];
    p.present = in_a || in_b;
    if (!p.present) continue;
    if (!(in_a && in_b)) {  // in one gauge table only: its columns, its stiffness faded
      set_point(p, in_a ? a.c.data() : b.c.data());
      p.stiffness = in_a ? mix(a.c[kStiffness], 0.0) : mix(0.0, b.c[kStiffness]);
      if (!(p.stiffness > 0.0)) p.present = false;
      continue;
    }
    std::array<double, kPerPoint> c;
    for (std::size_t i = 0; i < kPerPoint; ++i) c[i] = mix(a.c[i], b.c[i]);
    set_point(p, c.data());
  }
  return true;
}

}  // namespace raildyn::vehicle

#include "track/irregularity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace raildyn::track {

namespace {

// Node slopes of the C² cubic spline with not-a-knot ends (third derivative continuous
// at the second and the second-to-last node), so the spline is exact for cubics on any
// grid. Slope form of the tridiagonal system as in de Boor, A Practical Guide to
// Splines, ch. IV. Solved by hand (Thomas algorithm, as the rig's motion spline):
// the system is tridiagonal and needs no library. Two or three samples: the line or
// the parabola through them.
std::vector<double> node_slopes(const std::vector<double>& s, const std::vector<double>& v) {
  const std::size_t n = s.size();
  std::vector<double> m(n);
  const auto h = [&](std::size_t i) { return s[i + 1] - s[i]; };
  const auto d = [&](std::size_t i) { return (v[i + 1] - v[i]) / h(i); };
  if (n == 2) {
    m[0] = m[1] = d(0);
    return m;
  }
  if (n == 3) {  // the parabola through the three points
    const double h0 = h(0), h1 = h(1);
    m[1] = (h1 * d(0) + h0 * d(1)) / (h0 + h1);
    m[0] = ((2.0 * h0 + h1) * d(0) - h0 * d(1)) / (h0 + h1);
    m[2] = ((2.0 * h1 + h0) * d(1) - h1 * d(0)) / (h0 + h1);
    return m;
  }
  std::vector<double> sub(n, 0.0), diag(n, 0.0), super(n, 0.0), rhs(n, 0.0);
  {  // not-a-knot at node 1
    const double h0 = h(0), h1 = h(1);
    diag[0] = h1;
    super[0] = h0 + h1;
    rhs[0] = ((h0 + 2.0 * (h0 + h1)) * h1 * d(0) + h0 * h0 * d(1)) / (h0 + h1);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {  // continuity of the second derivative at node i
    sub[i] = h(i);
    diag[i] = 2.0 * (h(i - 1) + h(i));
    super[i] = h(i - 1);
    rhs[i] = 3.0 * (h(i) * d(i - 1) + h(i - 1) * d(i));
  }
  {  // not-a-knot at node n-2
    const double g0 = h(n - 3), g1 = h(n - 2);
    sub[n - 1] = g0 + g1;
    diag[n - 1] = g0;
    rhs[n - 1] = (g1 * g1 * d(n - 3) + (2.0 * (g0 + g1) + g1) * g0 * d(n - 2)) / (g0 + g1);
  }
  for (std::size_t i = 1; i < n; ++i) {  // forward elimination
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * super[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m[i] = (rhs[i] - super[i] * m[i + 1]) / diag[i];
  return m;
}

// The cubic Hermite piece of node values v and slopes m on [s_i, s_i+1] (length h [m]) at
// t = (s − s_i)/h: value, d/ds, d²/ds².
Irregularity::ChannelSample hermite_piece(double h, double t, const std::vector<double>& v,
                                          const std::vector<double>& m, std::size_t i) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return {(2 * t3 - 3 * t2 + 1) * v[i] + (t3 - 2 * t2 + t) * h * m[i] + (-2 * t3 + 3 * t2) * v[i + 1] +
              (t3 - t2) * h * m[i + 1],
          ((6 * t2 - 6 * t) * (v[i] - v[i + 1])) / h + (3 * t2 - 4 * t + 1) * m[i] + (3 * t2 - 2 * t) * m[i + 1],
          ((12 * t - 6) * (v[i] - v[i + 1])) / (h * h) + ((6 * t - 4) * m[i] + (6 * t - 2) * m[i + 1]) / h};
}

}  // namespace

Irregularity::Irregularity(std::vector<double> s,
                           std::array<std::vector<double>, channel_count> channels)
    : s_(std::move(s)), v_(std::move(channels)) {
  if (s_.size() < 2) {
    throw std::invalid_argument("irregularity: s: expected at least 2 samples, got " +
                                std::to_string(s_.size()));
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (!std::isfinite(s_[i]) || (i > 0 && !(s_[i] > s_[i - 1]))) {
      std::ostringstream msg;
      msg << "irregularity: s[" << i << "]: expected finite and > s[" << (i > 0 ? i - 1 : 0)
          << "] = " << (i > 0 ? s_[i - 1] : 0.0) << " m, got " << s_[i];
      throw std::invalid_argument(msg.str());
    }
  }
  for (const Channel c : all_channels) {
    const auto& v = v_[index(c)];
    if (v.size() != s_.size()) {
      std::ostringstream msg;
      msg << "irregularity: " << channel_name(c) << ": expected " << s_.size()
          << " samples (as s), got " << v.size();
      throw std::invalid_argument(msg.str());
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        std::ostringstream msg;
        msg << "irregularity: " << channel_name(c) << "[" << i << "]: expected finite, got "
            << v[i];
        throw std::invalid_argument(msg.str());
      }
    }
    m_[index(c)] = node_slopes(s_, v);
  }
  inverse_mean_step_ = static_cast<double>(s_.size() - 1) / (s_.back() - s_.front());
}

std::size_t Irregularity::interval(double s) const {
  if (!(s >= s_.front() && s <= s_.back())) {
    std::ostringstream msg;
    msg << "irregularity: s: expected " << s_.front() << " <= s <= " << s_.back() << " m, got "
        << s;
    throw std::out_of_range(msg.str());
  }
  // The i with s_i <= s < s_i+1 (the last interval for s = s_end), as std::upper_bound would
  // find it, but guessed from the mean spacing and corrected by a step or two: exact on the
  // uniform grids of generate() and of most files, where the vehicle asks four times per
  // right-hand side and the ~13 halvings of a 2 km track at 0.25 m were a measurable share.
  const std::size_t last = s_.size() - 2;
  auto i = static_cast<std::size_t>(std::min((s - s_.front()) * inverse_mean_step_, static_cast<double>(last)));
  for (int correction = 0; correction < 3; ++correction) {
    if (s < s_[i])
      --i;
    else if (i < last && s_[i + 1] <= s)
      ++i;
    else
      return i;
  }
  const auto it = std::upper_bound(s_.begin(), s_.end() - 1, s);  // a non-uniform grid
  return static_cast<std::size_t>(it - s_.begin()) - 1;
}

double Irregularity::value(Channel c, double s) const { return value_in(interval(s), c, s); }
double Irregularity::slope(Channel c, double s) const { return slope_in(interval(s), c, s); }
double Irregularity::curvature(Channel c, double s) const { return curvature_in(interval(s), c, s); }

std::array<Irregularity::ChannelSample, channel_count> Irregularity::at(double s) const {
  const std::size_t i = interval(s);
  // h and t shared by the channels: the vehicle calls this four times per right-hand side,
  // and twelve separate value/slope/curvature evaluations were most of its cost.
  const double h = s_[i + 1] - s_[i];
  const double t = (s - s_[i]) / h;
  std::array<ChannelSample, channel_count> out;
  for (const Channel c : all_channels) out[index(c)] = hermite_piece(h, t, v_[index(c)], m_[index(c)], i);
  return out;
}

double Irregularity::value_in(std::size_t i, Channel c, double s) const {
  const double h = s_[i + 1] - s_[i];
  return hermite_piece(h, (s - s_[i]) / h, v_[index(c)], m_[index(c)], i).value;
}

double Irregularity::slope_in(std::size_t i, Channel c, double s) const {
  const double h = s_[i + 1] - s_[i];
  return hermite_piece(h, (s - s_[i]) / h, v_[index(c)], m_[index(c)], i).slope;
}

double Irregularity::curvature_in(std::size_t i, Channel c, double s) const {
  const double h = s_[i + 1] - s_[i];
  return hermite_piece(h, (s - s_[i]) / h, v_[index(c)], m_[index(c)], i).curvature;
}

RailIrregularity Irregularity::rails(double s) const {
  const double ya = value(Channel::alignment, s);
  const double g = value(Channel::gauge, s);
  const double zv = value(Channel::vertical, s);
  const double bt = half_rail_distance * value(Channel::cross_level, s);
  return {ya + 0.5 * g, ya - 0.5 * g, zv + bt, zv - bt};
}

RailIrregularity Irregularity::rail_slopes(double s) const {
  const double ya = slope(Channel::alignment, s);
  const double g = slope(Channel::gauge, s);
  const double zv = slope(Channel::vertical, s);
  const double bt = half_rail_distance * slope(Channel::cross_level, s);
  return {ya + 0.5 * g, ya - 0.5 * g, zv + bt, zv - bt};
}

}  // namespace raildyn::track

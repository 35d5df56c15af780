#include "track/psd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace raildyn::track {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double cm2_to_m2 = 1e-4;
constexpr double mm2_to_m2 = 1e-6;
// Rail-centre distance 2b [m]: a cross-level elevation difference Δz is the angle Δz/(2b).
constexpr double rail_distance = 2.0 * half_rail_distance;

}  // namespace

ErriParameters erri_low() { return {.A_a = 2.119e-7, .A_v = 4.032e-7, .A_g = 5.32e-8}; }
ErriParameters erri_high() { return {.A_a = 6.125e-7, .A_v = 1.080e-6, .A_g = 1.032e-7}; }

// FRA classes 1..6. Source: docs/theory/track.md#fra, whose A_a and Ωs are marked (verify). The search
// tool of this workplace found no primary copy of the FRA report (Hamid et al.,
// DOT/FRA/ORD-83/03, 1983) nor of its usual secondary source (Garg & Dukkipati 1984),
// so these values are NOT verified against a source: A_v, A_a, Ωs, Ωc and k agree with
// the table commonly reproduced in the literature as far as recalled, nothing more.
FraParameters fra_class(int track_class) {
  constexpr std::array<double, 6> A_v{1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
  constexpr std::array<double, 6> A_a{3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
  constexpr std::array<double, 6> omega_s{0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380};
  if (track_class < 1 || track_class > 6) {
    std::ostringstream msg;
    msg << "FRA spectrum: class: expected 1..6, got " << track_class;
    throw std::invalid_argument(msg.str());
  }
  const auto i = static_cast<std::size_t>(track_class - 1);
  return {.track_class = track_class, .A_v = A_v[i], .A_a = A_a[i], .omega_s = omega_s[i]};
}

double PowerLawChannel::density_f(double f) const {
  const auto piece = static_cast<std::size_t>(std::upper_bound(breaks.begin(), breaks.end(), f) -
                                              breaks.begin());
  return A[piece] / std::pow(f, n[piece]);
}

// Coefficients of docs/theory/track.md#chinese-ballastless (TB/T 3352-2014, marked verify; not checked against the standard
// here). Their continuity at the breaks is tested (test_psd.cpp).
ChineseParameters chinese_ballastless() {
  ChineseParameters p;
  p.vertical = {{0.0187, 0.0474, 0.1533},
                {1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4},
                {3.3891, 1.9271, 1.3643, 3.4516}};
  p.alignment = {{0.045, 0.1234}, {3.9513e-3, 1.1047e-2, 7.5633e-4}, {1.8670, 1.5354, 2.8171}};
  p.cross_level = {{0.0258, 0.1163}, {3.6148e-3, 4.3685e-2, 4.5867e-3}, {1.7278, 1.0461, 2.0939}};
  p.gauge = {{0.1090, 0.2938}, {5.4978e-2, 5.0701e-3, 1.8778e-4}, {0.8282, 1.9037, 4.5948}};
  return p;
}

Psd Psd::erri(const ErriParameters& p, std::string name) {
  Psd psd;
  psd.name_ = std::move(name);
  const double c2 = p.omega_c * p.omega_c;
  const double r2 = p.omega_r * p.omega_r;
  const double s2 = p.omega_s * p.omega_s;
  const double b2 = half_rail_distance * half_rail_distance;
  const auto profile = [c2, r2](double A) {
    return [A, c2, r2](double w) {
      const double w2 = w * w;
      return A * c2 / ((w2 + r2) * (w2 + c2));
    };
  };
  const auto relative = [c2, r2, s2](double A) {
    return [A, c2, r2, s2](double w) {
      const double w2 = w * w;
      return A * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
    };
  };
  psd.density_[index(Channel::alignment)] = profile(p.A_a);
  psd.density_[index(Channel::vertical)] = profile(p.A_v);
  psd.density_[index(Channel::cross_level)] = relative(p.A_v / b2);
  psd.density_[index(Channel::gauge)] = relative(p.A_g);
  psd.omega_valid_ = {0.0, std::numeric_limits<double>::infinity()};
  return psd;
}

// FRA formulas (docs/theory/track.md#fra) in cm²/(rad/m), converted to m² (×1e-4). The cross-level PSD is
// taken as that of the elevation difference Δz of the rails [cm] (FRA's definition of
// cross-level), so θ_c = Δz/(2b): S_θ = S_Δz / (2b)², 2b = 1.5 m.
Psd Psd::fra(const FraParameters& p) {
  Psd psd;
  psd.name_ = "fra_" + std::to_string(p.track_class);
  const double c2 = p.omega_c * p.omega_c;
  const double s2 = p.omega_s * p.omega_s;
  const auto profile = [c2, k = p.k](double A) {
    return [A, c2, k](double w) {
      const double w2 = w * w;
      return cm2_to_m2 * k * A * c2 / (w2 * (w2 + c2));
    };
  };
  psd.density_[index(Channel::alignment)] = profile(p.A_a);
  psd.density_[index(Channel::vertical)] = profile(p.A_v);
  psd.density_[index(Channel::cross_level)] = [A = p.A_v, c2, s2, k = p.k](double w) {
    const double w2 = w * w;
    return cm2_to_m2 * 4.0 * k * A * c2 / ((w2 + c2) * (w2 + s2)) /
           (rail_distance * rail_distance);
  };
  psd.omega_valid_ = {0.0, std::numeric_limits<double>::infinity()};
  return psd;
}

// Conversion to the Ω convention: with f = Ω/2π, variance = ∫ S_f df = ∫ S_f(Ω/2π) dΩ/2π,
// so S_Ω(Ω) = S_f(Ω/2π) / 2π, and mm² → m² (×1e-6). Cross-level: elevation
// difference Δz [mm] → angle θ_c = Δz/(2b), S_θ = S_Δz / (2b)².
Psd Psd::chinese(const ChineseParameters& p) {
  Psd psd;
  psd.name_ = "chinese_ballastless";
  const auto convert = [](const PowerLawChannel& ch, double scale) {
    return [ch, scale](double w) { return scale * ch.density_f(w / two_pi) / two_pi; };
  };
  const auto omega_breaks = [](const PowerLawChannel& ch) {
    std::vector<double> out;
    for (const double f : ch.breaks) out.push_back(two_pi * f);
    return out;
  };
  const std::array<const PowerLawChannel*, channel_count> ch{&p.alignment, &p.vertical,
                                                             &p.cross_level, &p.gauge};
  for (const Channel c : all_channels) {
    const double scale =
        c == Channel::cross_level ? mm2_to_m2 / (rail_distance * rail_distance) : mm2_to_m2;
    psd.density_[index(c)] = convert(*ch[index(c)], scale);
    psd.breaks_[index(c)] = omega_breaks(*ch[index(c)]);
  }
  psd.omega_valid_ = {two_pi * p.f_min, two_pi * p.f_max};
  return psd;
}

std::vector<std::string> Psd::names() {
  return {"erri_low", "erri_high", "fra_1", "fra_2", "fra_3",
          "fra_4",    "fra_5",     "fra_6", "chinese_ballastless"};
}

Psd Psd::named(std::string_view name) {
  if (name == "erri_low") return erri(erri_low(), "erri_low");
  if (name == "erri_high") return erri(erri_high(), "erri_high");
  if (name == "chinese_ballastless") return chinese(chinese_ballastless());
  if (name.size() == 5 && name.substr(0, 4) == "fra_" && name[4] >= '1' && name[4] <= '6') {
    return fra(fra_class(name[4] - '0'));
  }
  std::ostringstream msg;
  msg << "track spectrum: expected one of";
  for (const auto& n : names()) msg << ' ' << n;
  msg << ", got '" << name << "'";
  throw std::invalid_argument(msg.str());
}

double Psd::operator()(Channel c, double omega) const {
  const auto& s = density_[index(c)];
  return s ? s(omega) : 0.0;
}

double band_variance(const Psd& psd, Channel c, double omega_lo, double omega_hi) {
  if (!(omega_lo > 0.0 && omega_lo < omega_hi && std::isfinite(omega_hi))) {
    std::ostringstream msg;
    msg << "band_variance: expected 0 < omega_lo < omega_hi [rad/m], got [" << omega_lo << ", "
        << omega_hi << "]";
    throw std::invalid_argument(msg.str());
  }
  if (!psd.has(c)) return 0.0;
  // 8-point Gauss–Legendre nodes and weights on [-1, 1].
  constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                    0.9602898564975363};
  constexpr std::array<double, 4> wt{0.3626837833783620, 0.3137066458778873,
                                     0.2223810344533745, 0.1012285362903763};
  constexpr double panels_per_decade = 64.0;
  std::vector<double> edges{omega_lo};
  for (const double b : psd.breakpoints(c)) {
    if (b > omega_lo && b < omega_hi) edges.push_back(b);
  }
  edges.push_back(omega_hi);
  double sum = 0.0;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double u0 = std::log(edges[e]);
    const double u1 = std::log(edges[e + 1]);
    const auto panels = static_cast<int>(std::ceil(panels_per_decade * (u1 - u0) / std::log(10.0)));
    const double h = (u1 - u0) / panels;
    for (int k = 0; k < panels; ++k) {
      const double mid = u0 + (k + 0.5) * h;
      for (std::size_t q = 0; q < x.size(); ++q) {
        for (const double sign : {-1.0, 1.0}) {
          const double w = std::exp(mid + sign * x[q] * 0.5 * h);
          sum += wt[q] * 0.5 * h * psd(c, w) * w;  // dΩ = Ω du
        }
      }
    }
  }
  return sum;
}

}  // namespace raildyn::track

#pragma once
// Track irregularity spectra (docs/theory/track.md#spectra), all one-sided in Ω [rad/m]:
// variance = ∫₀^∞ S(Ω) dΩ. S of alignment, vertical and gauge in m²/(rad/m),
// S of the cross-level angle in rad²/(rad/m).

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "track/channel.hpp"

namespace raildyn::track {

/// ORE B176 / ERRI spectrum parameters (docs/theory/track.md#erri), SI.
struct ErriParameters {
  double A_a;              ///< Alignment roughness [m·rad].
  double A_v;              ///< Vertical roughness [m·rad].
  double A_g;              ///< Gauge roughness [m·rad].
  double omega_c = 0.8246; ///< Break Ωc [rad/m].
  double omega_r = 0.0206; ///< Break Ωr [rad/m].
  double omega_s = 0.4380; ///< Break Ωs [rad/m].
};
/// ERRI low level (A_a 2.119e-7, A_v 4.032e-7, A_g 5.32e-8 m·rad).
ErriParameters erri_low();
/// ERRI high level (A_a 6.125e-7, A_v 1.080e-6, A_g 1.032e-7 m·rad).
ErriParameters erri_high();

/// FRA class spectrum parameters as tabulated (docs/theory/track.md#fra): A in cm²·rad/m.
struct FraParameters {
  int track_class;          ///< FRA class 1..6.
  double A_v;               ///< Vertical roughness [cm²·rad/m].
  double A_a;               ///< Alignment roughness [cm²·rad/m].
  double omega_s;           ///< Break Ωs [rad/m].
  double omega_c = 0.8245;  ///< Break Ωc [rad/m].
  double k = 0.25;          ///< Safety factor [-].
};
/// Parameters of FRA class 1..6; throws std::invalid_argument otherwise.
FraParameters fra_class(int track_class);

/// One channel of the Chinese spectrum: S(f) = A_i / f^n_i [mm²/(1/m)] on piece i,
/// f in 1/m; breaks[i] separates piece i from piece i+1 (breaks.size() + 1 pieces).
struct PowerLawChannel {
  std::vector<double> breaks;  ///< Break spatial frequencies f [1/m], increasing.
  std::vector<double> A;       ///< Coefficients A_i [mm²·(1/m)^(n_i - 1)].
  std::vector<double> n;       ///< Exponents n_i [-].
  /// S(f) [mm²/(1/m)] at f [1/m] (> 0), the nearest piece's power law outside the breaks.
  double density_f(double f) const;
};

/// TB/T 3352-2014 ballastless high-speed spectrum (docs/theory/track.md#chinese-ballastless). Cross-level is the
/// elevation difference of the rails [mm] in the standard.
struct ChineseParameters {
  PowerLawChannel alignment;    ///< Alignment S(f) [mm²/(1/m)].
  PowerLawChannel vertical;     ///< Vertical level S(f) [mm²/(1/m)].
  PowerLawChannel cross_level;  ///< Cross-level (rail elevation difference) S(f) [mm²/(1/m)].
  PowerLawChannel gauge;        ///< Gauge S(f) [mm²/(1/m)].
  double f_min = 0.005;  ///< Lower end of validity [1/m].
  double f_max = 0.5;    ///< Upper end of validity [1/m].
};
/// The coefficients of docs/theory/track.md#chinese-ballastless.
ChineseParameters chinese_ballastless();

/// A spectrum of the four channels, one-sided in Ω [rad/m] (see file comment).
class Psd {
 public:
  /// ERRI spectrum named `name`.
  static Psd erri(const ErriParameters& p, std::string name);
  /// FRA class spectrum; it defines no gauge channel (has(gauge) is false).
  static Psd fra(const FraParameters& p);
  /// Chinese ballastless spectrum converted to the Ω convention.
  static Psd chinese(const ChineseParameters& p);
  /// One of names(); throws std::invalid_argument listing the valid names.
  static Psd named(std::string_view name);
  /// "erri_low", "erri_high", "fra_1" .. "fra_6", "chinese_ballastless".
  static std::vector<std::string> names();

  /// S(Ω) at Ω [rad/m] > 0: [m²/(rad/m)], cross-level [rad²/(rad/m)]; 0 if !has(c).
  double operator()(Channel c, double omega) const;
  /// Whether the spectrum defines channel c.
  bool has(Channel c) const { return static_cast<bool>(density_[index(c)]); }
  /// Name given at construction.
  const std::string& name() const { return name_; }
  /// Ω [rad/m] where S of channel c has a kink (quadrature panel edges).
  const std::vector<double>& breakpoints(Channel c) const { return breaks_[index(c)]; }
  /// Validity range of the source [rad/m]; the formulas are extrapolated outside.
  double omega_min_valid() const { return omega_valid_[0]; }
  /// Upper end of the validity range [rad/m] (infinity if unbounded).
  double omega_max_valid() const { return omega_valid_[1]; }

 private:
  std::string name_;
  std::array<std::function<double(double)>, channel_count> density_;
  std::array<std::vector<double>, channel_count> breaks_;
  std::array<double, 2> omega_valid_{0.0, 0.0};
};

/// ∫ S_c dΩ over [omega_lo, omega_hi] [rad/m]: variance [m²] or [rad²]. Composite
/// 8-point Gauss–Legendre in ln Ω, 64 panels per decade, panel edges at the
/// breakpoints; relative error below 1e-12 for the shipped spectra (tested).
double band_variance(const Psd& psd, Channel c, double omega_lo, double omega_hi);

}  // namespace raildyn::track

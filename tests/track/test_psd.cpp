#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "track/band.hpp"
#include "track/psd.hpp"

namespace raildyn::track {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// docs/theory/track.md#erri check values, ERRI low over the 3–25 m band: σ = sqrt(∫ S dΩ) with the one-sided Ω
// convention. The manual gives two significant digits, so the tolerance is half a unit of the
// last digit.
TEST(ErriLow, CheckValuesOfTheSpec) {
  const Psd psd = Psd::named("erri_low");
  const WavelengthBand band{3.0, 25.0};
  const double sv = std::sqrt(band_variance(psd, Channel::vertical, band.omega_min(), band.omega_max()));
  const double sa = std::sqrt(band_variance(psd, Channel::alignment, band.omega_min(), band.omega_max()));
  const double sc = std::sqrt(band_variance(psd, Channel::cross_level, band.omega_min(), band.omega_max()));
  RecordProperty("sigma_v_mm", std::to_string(sv * 1e3));
  RecordProperty("sigma_a_mm", std::to_string(sa * 1e3));
  RecordProperty("sigma_theta_mrad", std::to_string(sc * 1e3));
  EXPECT_NEAR(sv * 1e3, 0.98, 0.005);
  EXPECT_NEAR(sa * 1e3, 0.71, 0.005);
  EXPECT_NEAR(sc * 1e3, 0.91, 0.005);
}

// The quadrature against the closed form ∫ A Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)) dΩ =
// A Ωc²/(Ωc²-Ωr²) [atan(Ω/Ωr)/Ωr - atan(Ω/Ωc)/Ωc].
TEST(BandVariance, MatchesClosedFormErriProfile) {
  const ErriParameters p = erri_low();
  const Psd psd = Psd::erri(p, "erri_low");
  const auto F = [&](double w) {
    const double c2 = p.omega_c * p.omega_c;
    const double r2 = p.omega_r * p.omega_r;
    return p.A_v * c2 / (c2 - r2) *
           (std::atan(w / p.omega_r) / p.omega_r - std::atan(w / p.omega_c) / p.omega_c);
  };
  for (const auto& [lo, hi] : {std::pair{0.01, 10.0}, {two_pi / 150.0, two_pi / 3.0}, {0.3, 0.31}}) {
    const double exact = F(hi) - F(lo);
    EXPECT_NEAR(band_variance(psd, Channel::vertical, lo, hi) / exact, 1.0, 1e-12) << lo << " " << hi;
  }
}

// The Ω conversion of the Chinese spectrum: ∫ S_Ω dΩ over [2π f1, 2π f2] must equal the
// closed-form ∫ A/f^n df over [f1, f2] of the S(f) form [mm²], piece by piece.
TEST(Chinese, OmegaConversionPreservesVariance) {
  const ChineseParameters p = chinese_ballastless();
  const Psd psd = Psd::chinese(p);
  const PowerLawChannel& v = p.vertical;
  const double f1 = 0.01;
  const double f2 = 0.3;
  std::vector<double> edges{f1};
  for (double b : v.breaks) edges.push_back(b);
  edges.push_back(f2);
  double exact = 0.0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const auto F = [&](double f) { return v.A[i] * std::pow(f, 1.0 - v.n[i]) / (1.0 - v.n[i]); };
    exact += F(edges[i + 1]) - F(edges[i]);
  }
  const double omega_form = band_variance(psd, Channel::vertical, two_pi * f1, two_pi * f2) * 1e6;
  EXPECT_NEAR(omega_form / exact, 1.0, 1e-12);
  // Cross-level: elevation difference [mm] → angle over 2b = 1.5 m.
  EXPECT_NEAR(psd(Channel::cross_level, 0.3) * 1.5 * 1.5 * 1e6 * two_pi,
              p.cross_level.density_f(0.3 / two_pi), 1e-12 * p.cross_level.density_f(0.3 / two_pi));
}

// Continuity at each break: the jump must be explained by the rounding of the printed
// coefficients (breaks to their last digit, A and n to theirs): |Δ ln S| <= |n_i - n_{i+1}| δf/f
// + δA_i/A_i + δA_{i+1}/A_{i+1} + (δn_i + δn_{i+1}) |ln f|, δ = half a unit of the last digit.
TEST(Chinese, ContinuousAtBreaksWithinCoefficientRounding) {
  const ChineseParameters p = chinese_ballastless();
  // Half a unit of the last printed digit of each break (docs/theory/track.md#chinese-ballastless).
  const std::array<std::vector<double>, 4> df{std::vector<double>{0.0005, 0.00005},      // alignment
                                              std::vector<double>{0.00005, 0.00005, 0.00005},  // vertical
                                              std::vector<double>{0.00005, 0.00005},     // cross-level
                                              std::vector<double>{0.00005, 0.00005}};    // gauge
  const std::array<const PowerLawChannel*, 4> ch{&p.alignment, &p.vertical, &p.cross_level, &p.gauge};
  for (std::size_t c = 0; c < 4; ++c) {
    const PowerLawChannel& g = *ch[c];
    for (std::size_t i = 0; i < g.breaks.size(); ++i) {
      const double f = g.breaks[i];
      const double left = g.A[i] / std::pow(f, g.n[i]);
      const double right = g.A[i + 1] / std::pow(f, g.n[i + 1]);
      const double jump = std::abs(std::log(right / left));
      // A printed with 5 significant digits, n with 4 decimals.
      const auto dA = [](double A) { return 0.5 * std::pow(10.0, std::floor(std::log10(A)) - 4.0) / A; };
      const double bound = std::abs(g.n[i] - g.n[i + 1]) * df[c][i] / f + dA(g.A[i]) + dA(g.A[i + 1]) +
                           2.0 * 0.00005 * std::abs(std::log(f));
      EXPECT_LE(jump, bound) << channel_name(all_channels[c]) << " break " << f << ": jump "
                             << 100.0 * jump << " %";
    }
  }
}

TEST(Psd, NamedSpectraArePositiveAndFinite) {
  for (const auto& name : Psd::names()) {
    const Psd psd = Psd::named(name);
    EXPECT_EQ(psd.name(), name);
    for (const Channel c : all_channels) {
      if (!psd.has(c)) continue;
      for (double w = 0.03; w < 2.5; w *= 1.3) {
        const double s = psd(c, w);
        EXPECT_TRUE(std::isfinite(s) && s > 0.0) << name << " " << channel_name(c) << " " << w;
      }
    }
  }
  EXPECT_FALSE(Psd::named("fra_3").has(Channel::gauge));
  EXPECT_THROW(Psd::named("erri_medium"), std::invalid_argument);
  EXPECT_THROW(fra_class(7), std::invalid_argument);
}

// FRA: vertical level is ~ k A_v / Ω² well below Ωc (cm² → m²); classes get smoother with class.
TEST(Fra, LowFrequencyAsymptoteAndOrdering) {
  const FraParameters p = fra_class(4);
  const double w = 1e-3;
  EXPECT_NEAR(Psd::fra(p)(Channel::vertical, w) / (1e-4 * p.k * p.A_v / (w * w)), 1.0, 1e-5);
  for (int c = 1; c < 6; ++c) {
    EXPECT_GT(Psd::fra(fra_class(c))(Channel::vertical, 0.5), Psd::fra(fra_class(c + 1))(Channel::vertical, 0.5));
  }
}

TEST(Band, DefaultFollowsSpeed) {
  const WavelengthBand slow = default_band(30.0);
  EXPECT_DOUBLE_EQ(slow.lambda_min, 3.0);
  EXPECT_DOUBLE_EQ(slow.lambda_max, 150.0);
  // 350 km/h: the long end grows to V/0.4 Hz ≈ 243 m; the short end stays 3 m up to 150 m/s.
  const WavelengthBand fast = default_band(350.0 / 3.6);
  EXPECT_DOUBLE_EQ(fast.lambda_min, 3.0);
  EXPECT_DOUBLE_EQ(fast.lambda_max, 350.0 / 3.6 / 0.4);
  EXPECT_DOUBLE_EQ(default_band(200.0).lambda_min, 4.0);
  EXPECT_THROW(default_band(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace raildyn::track

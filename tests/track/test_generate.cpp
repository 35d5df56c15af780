#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "track/generate.hpp"
#include "track/psd_estimate.hpp"

namespace raildyn::track {
namespace {

GenerationOptions options(double length, Amplitudes a, std::uint64_t seed) {
  GenerationOptions o;
  o.length = length;
  o.spacing = 0.25;
  o.band = {3.0, 150.0};
  o.seed = seed;
  o.amplitudes = a;
  return o;
}

// Checks every 1/3-octave band of the generation band with at least `min_lines` lines:
// |estimate/target - 1| <= tolerance(lines).
struct BandCheck {
  int checked = 0;         // bands checked
  double max_error = 0.0;  // largest |estimate/target - 1| among them
};
template <class Tolerance>
BandCheck check_bands(const Psd& psd, const GeneratedTrack& g, Channel c, std::size_t min_lines,
                Tolerance tolerance) {
  const SpectrumEstimate e = periodogram(g.irregularity.samples(c), 0.25);
  // Only lines the generator used: the bands lie inside [Ω_first, Ω_last].
  const auto bands = third_octave_bands(static_cast<double>(g.first_line) * g.line_spacing,
                                        static_cast<double>(g.last_line) * g.line_spacing);
  BandCheck r;
  for (const BandComparison& b : compare_bands(e, psd, c, bands)) {
    if (b.lines < min_lines) continue;
    ++r.checked;
    r.max_error = std::max(r.max_error, std::abs(b.relative_error()));
    EXPECT_LE(std::abs(b.relative_error()), tolerance(b.lines))
        << psd.name() << " " << channel_name(c) << " band " << b.band.centre << " rad/m, "
        << b.lines << " lines";
  }
  return r;
}

// docs/theory/track.md#generation: deterministic amplitudes give 1/3-octave band means within ±2 %. The lines of a band
// are compared with the continuous mean of S over the span they cover (an independent
// quadrature), so this checks the amplitude normalisation (one-sided, sqrt(2 S ΔΩ)) and the line
// discretisation. Every band of the generated range is checked, however few lines it holds
// (measured: below 0.07 % on a 4 km track).
TEST(Generate, DeterministicBandMeansWithinTwoPercent) {
  for (const char* name : {"erri_low", "fra_4", "chinese_ballastless"}) {
    const Psd psd = Psd::named(name);
    const GeneratedTrack g = generate(psd, options(4000.0, Amplitudes::deterministic, 7));
    for (const Channel c : all_channels) {
      if (!psd.has(c)) continue;
      const BandCheck r = check_bands(psd, g, c, 1, [](std::size_t) { return 0.02; });
      EXPECT_GE(r.checked, 10) << name;
      RecordProperty(std::string(name) + "_" + std::string(channel_name(c)) + "_max_error",
                     std::to_string(r.max_error));
    }
  }
}

// docs/theory/track.md#generation: random amplitudes within 3/sqrt(N_lines), bands of < 100 lines unchecked. Each line's
// power is S(Ω_k)·E_k with E_k ~ Exp(1), so a band mean of N lines has relative standard
// deviation ≈ 1/sqrt(N) and 3/sqrt(N) is a 3σ bound that a band exceeds with probability
// ≈ 0.3 % (more on the high side: the gamma law of the mean is skewed). Over 10 seeds × 4
// channels × ~15 bands (≈ 600 checks) a few exceedances are expected, so the test counts them:
// at most 1 % of the checks (the Poisson 99 % quantile of 600 × 0.4 % is 6) and none beyond
// 4/sqrt(N) (probability ≈ 1e-4 per band).
TEST(Generate, RandomBandMeansWithinThreeOverSqrtLines) {
  const Psd psd = Psd::named("erri_high");
  int checks = 0;
  int over3 = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const GeneratedTrack g = generate(psd, options(40000.0, Amplitudes::random, seed));
    for (const Channel c : all_channels) {
      const SpectrumEstimate e = periodogram(g.irregularity.samples(c), 0.25);
      const auto bands = third_octave_bands(static_cast<double>(g.first_line) * g.line_spacing,
                                            static_cast<double>(g.last_line) * g.line_spacing);
      for (const BandComparison& b : compare_bands(e, psd, c, bands)) {
        if (b.lines < 100) continue;
        ++checks;
        const double sigma = 1.0 / std::sqrt(static_cast<double>(b.lines));
        const double err = std::abs(b.relative_error());
        if (err > 3.0 * sigma) {
          ++over3;
          std::cout << "beyond 3/sqrt(N): seed " << seed << " " << channel_name(c) << " band "
                    << b.band.centre << " rad/m, " << b.lines << " lines, error " << err
                    << " vs " << 3.0 * sigma << "\n";
        }
        EXPECT_LE(err, 4.0 * sigma) << "seed " << seed << " " << channel_name(c);
      }
    }
  }
  RecordProperty("checks", checks);
  RecordProperty("beyond_3_over_sqrtN", over3);
  EXPECT_GE(checks, 500);
  EXPECT_LE(over3, checks / 100);
}

// Variance of the generated samples against the PSD integral over the generated band.
TEST(Generate, VarianceMatchesPsdIntegral) {
  const Psd psd = Psd::named("erri_low");
  const GeneratedTrack g = generate(psd, options(10000.0, Amplitudes::deterministic, 11));
  const double lo = (static_cast<double>(g.first_line) - 0.5) * g.line_spacing;
  const double hi = (static_cast<double>(g.last_line) + 0.5) * g.line_spacing;
  for (const Channel c : all_channels) {
    const auto& x = g.irregularity.samples(c);
    double m = 0.0;
    for (double v : x) m += v;
    m /= static_cast<double>(x.size());
    double var = 0.0;
    for (double v : x) var += (v - m) * (v - m);
    var /= static_cast<double>(x.size());
    EXPECT_NEAR(var / band_variance(psd, c, lo, hi), 1.0, 0.01) << channel_name(c);
  }
}

TEST(Generate, SameSeedSameTrackOtherSeedOther) {
  const Psd psd = Psd::named("erri_low");
  for (const Amplitudes a : {Amplitudes::deterministic, Amplitudes::random}) {
    const GeneratedTrack g1 = generate(psd, options(2000.0, a, 42));
    const GeneratedTrack g2 = generate(psd, options(2000.0, a, 42));
    const GeneratedTrack g3 = generate(psd, options(2000.0, a, 43));
    for (const Channel c : all_channels) {
      EXPECT_EQ(g1.irregularity.samples(c), g2.irregularity.samples(c));  // bit-identical
      EXPECT_NE(g1.irregularity.samples(c), g3.irregularity.samples(c));
    }
    // Channels are independent streams, not copies of each other.
    EXPECT_NE(g1.irregularity.samples(Channel::alignment)[100] / std::sqrt(erri_low().A_a),
              g1.irregularity.samples(Channel::vertical)[100] / std::sqrt(erri_low().A_v));
  }
}

TEST(Generate, PeriodAndLines) {
  const GeneratedTrack g = generate(Psd::named("fra_2"), options(1000.0, Amplitudes::deterministic, 1));
  EXPECT_GE(g.irregularity.s_end(), 1000.0);
  EXPECT_DOUBLE_EQ(g.period, static_cast<double>(g.irregularity.s().size()) * 0.25);
  EXPECT_GE(static_cast<double>(g.first_line) * g.line_spacing, 2.0 * std::numbers::pi / 150.0);
  EXPECT_LE(static_cast<double>(g.last_line) * g.line_spacing, 2.0 * std::numbers::pi / 3.0);
  for (double v : g.irregularity.samples(Channel::gauge)) EXPECT_EQ(v, 0.0);  // FRA: no gauge PSD
}

TEST(Generate, BadOptions) {
  const Psd psd = Psd::named("erri_low");
  GenerationOptions o = options(100.0, Amplitudes::deterministic, 1);
  o.spacing = 2.0;
  EXPECT_THROW(generate(psd, o), std::invalid_argument);
  o = options(-1.0, Amplitudes::deterministic, 1);
  EXPECT_THROW(generate(psd, o), std::invalid_argument);
  o = options(100.0, Amplitudes::deterministic, 1);
  o.band = {10.0, 5.0};
  EXPECT_THROW(generate(psd, o), std::invalid_argument);
}

// The Welch estimate (the CLI's report for any record) agrees with the target in band means
// over a long random track to its own statistical scatter: K segments × N bins per band give
// relative standard deviation ≈ 1/sqrt(K N / 2) (Hann, half overlap); checked at 3 of those.
TEST(PsdEstimate, WelchAgreesWithTarget) {
  const Psd psd = Psd::named("erri_low");
  const GeneratedTrack g = generate(psd, options(40000.0, Amplitudes::random, 5));
  const double seg = 512.0;
  const SpectrumEstimate e = welch(g.irregularity.samples(Channel::vertical), 0.25, seg);
  const double segments = std::floor(2.0 * g.period / seg) - 1.0;
  const auto bands = third_octave_bands(2.0 * std::numbers::pi / 100.0, 2.0 * std::numbers::pi / 4.0);
  int checked = 0;
  for (const BandComparison& b : compare_bands(e, psd, Channel::vertical, bands)) {
    if (b.lines < 4) continue;
    ++checked;
    const double tol = 3.0 / std::sqrt(segments * static_cast<double>(b.lines) / 2.0);
    EXPECT_LE(std::abs(b.relative_error()), tol) << b.band.centre << " " << b.lines;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace raildyn::track

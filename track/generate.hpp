#pragma once
// Generation of irregularities from a spectrum by a sum of harmonics (docs/theory/track.md#generation).

#include <cstddef>
#include <cstdint>

#include "track/band.hpp"
#include "track/irregularity.hpp"
#include "track/psd.hpp"

namespace raildyn::track {

/// How the amplitude of each harmonic is drawn.
enum class Amplitudes {
  deterministic,  ///< a_k = sqrt(2 S(Ω_k) ΔΩ), random phase.
  random,         ///< a_k = sqrt(2 S(Ω_k) ΔΩ) · sqrt(E), E ~ Exp(1) (Rayleigh), random phase:
                  ///< the complex Gaussian amplitudes of an inverse-FFT synthesis.
};

/// Generation parameters (plain struct, e.g. read from YAML).
struct GenerationOptions {
  double length = 1000.0;     ///< Track length to cover at least [m], > 0.
  double spacing = 0.25;      ///< Sample spacing ds [m], > 0 and < lambda_min / 2.
  WavelengthBand band{};      ///< Wavelengths generated [m]; default [3, 150] m.
  std::uint64_t seed = 1;     ///< Seed of the phases (and amplitudes).
  Amplitudes amplitudes = Amplitudes::deterministic;  ///< Amplitude kind.
};

/// A generated track and its line grid.
struct GeneratedTrack {
  Irregularity irregularity;      ///< Samples at s_j = j ds, j = 0..n-1: one full period.
  double period = 0.0;            ///< Period L = n ds [m]: the track repeats after L.
  double line_spacing = 0.0;      ///< ΔΩ = 2π/L [rad/m]: harmonics at Ω_k = k ΔΩ.
  std::size_t first_line = 0;     ///< Smallest k with Ω_k ≥ band.omega_min().
  std::size_t last_line = 0;      ///< Largest k with Ω_k ≤ band.omega_max().
};

/// Generates the four channels of `psd` (a channel it does not define is zero) as
/// z(s) = Σ_k a_k cos(Ω_k s + φ_k) over the lines Ω_k = k 2π/L inside the band, L = n ds
/// with n the smallest 2^a 3^b 5^c ≥ length/ds + 1, so the track is periodic and each
/// line falls on one periodogram bin. Summed by one inverse real FFT per channel.
/// Randomness: std::mt19937_64 per channel, seeded from (seed, channel) by SplitMix64;
/// uniform doubles from the top 53 bits and the Rayleigh/phase transforms are written out
/// (std::uniform_real_distribution and std::normal_distribution are implementation-defined),
/// so the same seed gives the same track wherever the libm's log, cos and sin agree.
/// Throws std::invalid_argument on bad options (naming the field and the value).
GeneratedTrack generate(const Psd& psd, const GenerationOptions& options);

}  // namespace raildyn::track

#pragma once
// Wavelength band of generated irregularities (docs/theory/track.md#wavelength-band).

namespace raildyn::track {

/// Band of irregularity wavelengths [m], lambda_min < lambda_max.
struct WavelengthBand {
  double lambda_min = 3.0;    ///< Shortest wavelength [m].
  double lambda_max = 150.0;  ///< Longest wavelength [m].

  /// Highest spatial angular frequency Ω = 2π/λ_min [rad/m].
  double omega_max() const;
  /// Lowest spatial angular frequency Ω = 2π/λ_max [rad/m].
  double omega_min() const;
};

/// Default band for a speed V [m/s] (docs/theory/track.md#wavelength-band): [max(3 m, V/50 Hz), max(150 m, V/0.4 Hz)].
/// Throws std::invalid_argument if V is negative or not finite.
WavelengthBand default_band(double speed);

/// Throws std::invalid_argument unless 0 < lambda_min < lambda_max, both finite.
void validate(const WavelengthBand& band);

}  // namespace raildyn::track

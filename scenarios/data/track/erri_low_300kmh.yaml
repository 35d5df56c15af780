# Straight track with ERRI low-level irregularities for 300 km/h: the default
# band (docs/theory/track.md#wavelength-band) is [max(3 m, V/50 Hz), max(150 m, V/0.4 Hz)]
# = 3 to 208 m; deterministic amplitudes, so every 1/3-octave band mean matches
# the spectrum.
kind: track
description: tangent, ERRI B176 low level, 300 km/h band
layout:
  segments:
    - {type: tangent, length: 5000 m}
irregularities:
  source: psd
  psd: erri_low                 # erri_low | erri_high | fra_1 .. fra_6 | chinese_ballastless
  seed: 1
  amplitudes: deterministic     # or random (Rayleigh amplitudes, as an inverse FFT of white noise)
  speed: 300 km/h               # the default band for this speed; or band: {lambda_min: 3 m, lambda_max: 150 m}
  spacing: 0.25 m

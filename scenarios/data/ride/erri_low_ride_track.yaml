# Tangent track with ERRI B176 low-level irregularities for the ride cases: 31 km
# (300 s + 5 s settling at 350 km/h is 29.7 km, plus the start), one band for
# every speed: the default band at 350 km/h, [max(3 m, V/50 Hz), max(150 m, V/0.4 Hz)]
# = [3 m, 243 m], which also covers 250 and 300 km/h (docs/theory/track.md#wavelength-band).
kind: track
description: ERRI B176 low, tangent, 31 km, band 3-243 m (350 km/h)
irregularities:
  source: psd
  psd: erri_low
  seed: 11
  amplitudes: deterministic
  speed: 350 km/h
  length: 31000 m
  spacing: 0.25 m

# Chinese high-speed ballastless track spectrum (TB/T 3352-2014) for 350 km/h.
# The default band reaches 243 m, beyond the spectrum's validity (0.005 to
# 0.5 1/m, 2 to 200 m): raildyn warns and extrapolates the power laws.
kind: track
description: tangent, Chinese ballastless spectrum, 350 km/h band
layout:
  segments:
    - {type: tangent, length: 6000 m}
irregularities:
  source: psd
  psd: chinese_ballastless
  seed: 3
  amplitudes: deterministic
  speed: 350 km/h
  spacing: 0.25 m

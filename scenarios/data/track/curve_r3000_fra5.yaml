# A left curve of radius 3000 m with 150 mm cant, entered and left by 150 m
# clothoids (curvature and cant linear in s), between tangents, with FRA class 5
# irregularities (FRA spectra define no gauge channel: it is zero).
kind: track
description: R 3000 m left curve, 150 mm cant, 150 m clothoids, FRA class 5
layout:
  spacing: 1 m                  # sampling of the layout in the result file
  segments:
    - {type: tangent, length: 300 m}
    - {type: clothoid, length: 150 m, radius: 3000 m, turn: left, cant: 150 mm}   # radius and cant at its end
    - {type: arc, length: 600 m, radius: 3000 m, turn: left, cant: 150 mm}
    - {type: clothoid, length: 150 m, radius: none}                              # back to straight, no cant
    - {type: tangent, length: 300 m}
irregularities:
  source: psd
  psd: fra_5
  seed: 7
  amplitudes: random
  speed: 200 km/h
  spacing: 0.25 m               # length: the layout's (1500 m) unless given

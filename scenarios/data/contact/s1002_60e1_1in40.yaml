# S1002 wheels on 60E1 rails inclined 1:40, standard gauge, the UIC back-to-back
# distance (docs/theory/wheelrail.md#profiles). `raildyn contact` prints tan(gamma_e) at
# 1 to 6 mm and writes the tables; `raildyn plot` draws them.
kind: contact
description: S1002 / 60E1 1:40, gauge 1435 mm, back-to-back 1360 mm, r0 460 mm
wheelset:
  wheel: {profile: s1002}
  nominal_radius: 460 mm
  back_to_back: 1360 mm
  taping_line_offset: 70 mm     # EN 13715 taping line from the wheel's inner face
track:
  rail: {profile: 60e1}
  gauge: 1435 mm
  gauge_depth: 14 mm            # gauge measured 14 mm below the rail top
  inclination: 1/40             # a ratio (1/40 or 1:40) or a slope (0.025)
contact:
  roll_in_rolling_radius: true  # the wheelset rolls so that both wheels touch
lateral_shifts: {first: -15 mm, last: 15 mm, count: 601}
gauge_deviations: {first: -3 mm, last: 3 mm, count: 13}   # the 2-D table (docs/theory/wheelrail.md#gauge-deviation)
conicity:
  method: annex_b               # EN 15302 Annex B (nonlinear) or annex_c (regression)
  amplitudes: [1 mm, 2 mm, 3 mm, 4 mm, 5 mm, 6 mm]
  curve: {first: 0.5 mm, last: 10 mm, count: 20}

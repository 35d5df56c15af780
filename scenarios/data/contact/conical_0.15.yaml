# Conical wheels of slope 0.15 (no flange) on 60E1 1:40. With the wheelset roll
# left out of the rolling radii, delta r = 2 lambda y and tan(gamma_e) = 0.15 at
# every amplitude (the classic check of EN 15302 software); set
# `contact.roll_in_rolling_radius: true` for the physical value,
# lambda / (1 - lambda (r0 + R_rail) / b), about 1.1 lambda.
kind: contact
description: cone 0.15 on 60E1 1:40, gauge 1435 mm, back-to-back 1360 mm, r0 430 mm
wheelset:
  wheel: {profile: conical, slope: 0.15}
  nominal_radius: 430 mm
  back_to_back: 1360 mm
track:
  rail: {profile: 60e1}
  gauge: 1435 mm
  inclination: 1/40
contact:
  roll_in_rolling_radius: false
lateral_shifts: {first: -15 mm, last: 15 mm, count: 601}
conicity:
  method: annex_b
  amplitudes: [1 mm, 2 mm, 3 mm, 4 mm, 5 mm, 6 mm]

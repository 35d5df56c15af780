# The yaw-damper target test of docs/theory/vehicle.md#yaw-damper-target on the
# `production` damper: +-5 mm sine at the nominal peak velocities v = 2 pi f X of
# the target, 5, 10, 16, 50 and 100 mm/s (f = 0.159, 0.318, 0.509, 1.592, 3.183 Hz).
# Target F(v) = 750 kN*s/m * v up to 12 kN at 16 mm/s, then 40 kN*s/m: 3.75, 7.5,
# 12, 13.36, 15.36 kN (tests/scenarios/test_production_damper.cpp checks the peak
# forces against it).
kind: damper_rig
description: production yaw damper, +-5 mm target test (docs/theory/vehicle.md#yaw-damper-target)
dampers:
  production: ../dampers/production.yaml
motion:
  type: sine
  cases:
    - {amplitudes: [5 mm], frequencies: [0.159155 Hz, 0.318310 Hz, 0.509296 Hz, 1.591549 Hz, 3.183099 Hz]}
  cycles: 4
  evaluate_last_cycles: 1
  samples_per_cycle: 400
solver:
  rtol: 1e-6

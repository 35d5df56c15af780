# Regression: the production yaw damper's calibration against the vehicle's yaw-damper
# target (docs/theory/vehicle.md#yaw-damper-target; ../dampers/production.yaml,
# ../rig/production_target.yaml, whose settings are repeated here). Peak forces of the
# +-5 mm sine tests at the nominal peak velocities, against the target 750 kN*s/m up to
# 12 kN, then 40 kN*s/m (the calibration's acceptance is +-25 % at 5 mm/s, +-10 % above;
# this file pins the values):
#     5 mm/s  sine_5mm_0.159155Hz   target  3750 N  rebound    3903.9 N (+4.1 %)  compression    4044.4 N (+7.9 %)
#    10 mm/s  sine_5mm_0.31831Hz    target  7500 N  rebound    7749.0 N (+3.3 %)  compression    7642.1 N (+1.9 %)
#    16 mm/s  sine_5mm_0.509296Hz   target 12000 N  rebound   11723.2 N (-2.3 %)  compression   11500.3 N (-4.2 %)
#    50 mm/s  sine_5mm_1.59155Hz    target 13360 N  rebound   13418.5 N (+0.4 %)  compression   13485.8 N (+0.9 %)
#   100 mm/s  sine_5mm_3.1831Hz     target 15360 N  rebound   15560.1 N (+1.3 %)  compression   15660.6 N (+2.0 %)
# and the peak chamber pressure at 100 mm/s.
# Expected values: `raildyn run scenarios/data/rig/production_target.yaml --json` (rtol 1e-6),
# 7 significant digits. Tolerance 0.01 %: the solver's error on these peaks, the largest
# |value(rtol 1e-6) - value(rtol 1e-9)| / value (`--set solver.rtol=1e-9`), is 2.17e-5 at
# 16 mm/s (compression); 4 x that, rounded up (it was 1.13e-4, so 0.05 %, before the end
# joints had their damping c_s). About 0.4 s.
kind: damper_rig
description: regression, production damper on the yaw-damper target test
labels: [fast]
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
expect:
  - {key: production.sine_5mm_0.159155Hz.peak_rebound_force, value: 3903.885 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_0.159155Hz.peak_compression_force, value: 4044.398 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_0.31831Hz.peak_rebound_force, value: 7749.034 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_0.31831Hz.peak_compression_force, value: 7642.057 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_0.509296Hz.peak_rebound_force, value: 11723.25 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_0.509296Hz.peak_compression_force, value: 11500.31 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_1.59155Hz.peak_rebound_force, value: 13418.53 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_1.59155Hz.peak_compression_force, value: 13485.8 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_3.1831Hz.peak_rebound_force, value: 15560.13 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_3.1831Hz.peak_compression_force, value: 15660.65 N, tolerance: 0.01 %}
  - {key: production.sine_5mm_3.1831Hz.max_pressure, value: 8.321782 MPa, tolerance: 0.01 %}

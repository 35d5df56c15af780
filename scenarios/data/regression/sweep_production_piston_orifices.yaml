# Regression of a sweep (../sweep/production_piston_orifices.yaml on this folder's
# production_target.yaml): the production damper's piston orifices 0.18-0.21 mm on the
# target test; pinned, the peak forces at 5 mm/s (the orifice-dominated, most sensitive
# point) of the smallest, calibrated and largest orifices. case_02 is the calibrated damper:
# its values equal production_target.yaml's, which the sweep reproduces through `--set`.
# Expected values: `raildyn run scenarios/data/sweep/production_piston_orifices.yaml --json`
# (rtol 1e-6), 7 significant digits; tolerance 0.05 % (the solver's error on the target
# test's peaks was at most 1.13e-4 before the end joints had their damping c_s, 2.2e-5
# since; production_target.yaml now pins them to 0.01 %). About 2 s on one core.
kind: sweep
description: regression, production damper, piston orifices 0.18-0.21 mm, on the target test
base: production_target.yaml
labels: [fast]
mode: list                  # the i-th value of each parameter together
parameters:
  - {key: dampers.production.orifice1.diameter, values: [0.18 mm, 0.1865 mm, 0.192955 mm, 0.2 mm, 0.21 mm]}
  - {key: dampers.production.orifice2.diameter, values: [0.18 mm, 0.1865 mm, 0.192955 mm, 0.2 mm, 0.21 mm]}
expect:
  - {key: case_00.production.sine_5mm_0.159155Hz.peak_rebound_force, value: 4037.744 N, tolerance: 0.05 %}
  - {key: case_00.production.sine_5mm_0.159155Hz.peak_compression_force, value: 4088.291 N, tolerance: 0.05 %}
  - {key: case_02.production.sine_5mm_0.159155Hz.peak_rebound_force, value: 3903.885 N, tolerance: 0.05 %}
  - {key: case_02.production.sine_5mm_0.159155Hz.peak_compression_force, value: 4044.398 N, tolerance: 0.05 %}
  - {key: case_04.production.sine_5mm_0.159155Hz.peak_rebound_force, value: 3715.623 N, tolerance: 0.05 %}
  - {key: case_04.production.sine_5mm_0.159155Hz.peak_compression_force, value: 3980.754 N, tolerance: 0.05 %}

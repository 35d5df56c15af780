# Regression: the linear critical speed of the Manchester Benchmark Vehicle 1 on S1002/60E1
# (../hunting/manchester_v1_linear_critical_speed.yaml, repeated here) and the hunting
# frequency there (the summary is in SI units; the values below say km/h and Hz).
# Expected values: `raildyn run scenarios/data/hunting/manchester_v1_linear_critical_speed.yaml --json`
# gives 296.40625 km/h and 6.00661 Hz (the README still
# says 296.1 km/h; this build gives the value above). Tolerances: the bisection stops at a bracket narrower than
# 0.5 km/h and reports its unstable bound, so another build may end one step apart:
# 0.5 km/h; the hunting frequency grows with the speed, 6.0 Hz x 0.5/296 = 0.01 Hz
# per 0.5 km/h: 0.02 Hz. About 8 s on one core.
kind: eigen
description: regression, manchester_v1 linear critical speed
vehicle: ../vehicles/manchester_v1.yaml
speeds: [50 km/h, 100 km/h, 150 km/h, 200 km/h, 250 km/h]
critical_speed:
  speed_min: 20 km/h
  speed_max: 600 km/h
  scan_step: 20 km/h
  tolerance: 0.5 km/h
expect:
  - {key: manchester_v1.linear_critical_speed, value: 296.4063 km/h, tolerance: 0.5 km/h}
  - {key: manchester_v1.hunting_frequency, value: 6.006607 Hz, tolerance: 0.02 Hz}

# The short ride case for the tests (tests/scenarios/test_ride.cpp): hs_emu at
# 300 km/h with the maxwell_equivalent yaw dampers, 20 s evaluated after 2 s of
# settling on ERRI B176 low (../track/erri_low_300kmh.yaml). It reports Sperling Wz
# (discrete with Welch df = 0.1 Hz: 3 half-overlapping 10 s segments, and
# continuous), the continuous comfort Cc and the rms accelerations, but no N_MV:
# EN 12299's mean comfort needs a complete 5 min zone (a warning says so).
kind: ride
description: hs_emu 300 km/h ERRI low, maxwell_equivalent, 20 s (short test case)
vehicle: ../vehicles/hs_emu.yaml
yaw_damper_variants: maxwell_equivalent
speeds: [300 km/h]
track: ../track/erri_low_300kmh.yaml
start: 100 m
settling_time: 2 s
duration: 20 s
sample_rate: 200 Hz
floor_height: 1.2 m
sperling: {resolution: 0.1 Hz}
solver: {relative_tolerance: 1e-5}

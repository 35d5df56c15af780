# hs_emu at 300 km/h on tangent track with ERRI B176 low-level irregularities
# (docs/theory/track.md#erri), 20 s, yaw dampers: maxwell_fitted. Outputs: body motions,
# carbody floor accelerations above each bogie and at the centre, wheel forces
# (Q, Y, Y/Q, creep forces and creepages per contact point, ΣY per wheelset)
# and every damper's force, stroke and states.
kind: time_domain
description: hs_emu 300 km/h, ERRI low, 20 s, yaw dampers maxwell_fitted
vehicle: ../vehicles/hs_emu.yaml
yaw_damper: maxwell_fitted
track: ../track/erri_low_300kmh.yaml
speed: {initial: 300 km/h, acceleration: 0 m/s^2}
start: 100 m                  # T's origin at t = 0; the leading wheelset is 10 m ahead
duration: 20 s
sample_rate: 200 Hz
floor_points:                 # carbody floor, 1.2 m above the rail (verify the floor height)
  - {name: floor_above_bogie1, body: carbody, position: [8.75 m, 0 m, 1.2 m]}
  - {name: floor_centre, body: carbody, position: [0 m, 0 m, 1.2 m]}
  - {name: floor_above_bogie2, body: carbody, position: [-8.75 m, 0 m, 1.2 m]}
solver:
  method: adams               # no stiff mode with Maxwell dampers: no Jacobian (bench/vehicle_bench.cpp)
  relative_tolerance: 1e-5
  absolute_tolerance_factor: 1

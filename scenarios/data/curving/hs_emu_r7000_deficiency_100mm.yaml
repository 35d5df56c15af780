# hs_emu through the curve of hs_emu_r7000_balance.yaml (R 7000 m, 170 mm cant)
# at 100 mm cant deficiency: V^2 = g (sin(phi) + h_d/1.5 m) R / cos(phi) gives
# 401.5 km/h, unbalanced lateral acceleration 0.654 m/s^2 in the track plane (a
# check well above the line speed: at 350 km/h this curve has 35 mm). Perfect
# track; yaw dampers: hydraulic.
kind: curving
description: hs_emu, R 7000 m, 170 mm cant, 100 mm cant deficiency, hydraulic yaw dampers
vehicle: ../vehicles/hs_emu.yaml
yaw_damper: hydraulic
curve: {radius: 7000 m, turn: left, cant: 170 mm, transition_length: 300 m, arc_length: 600 m, approach_length: 100 m}
cant_deficiency: 100 mm
sample_rate: 200 Hz
evaluation: {settling_distance: 100 m, sliding_window: 2 m, nadal_friction: 0.36, prudhomme_alpha: 1}
solver: {relative_tolerance: 1e-5}

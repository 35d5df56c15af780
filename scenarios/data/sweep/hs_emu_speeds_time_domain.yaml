# hs_emu with the maxwell_equivalent yaw dampers, 2 s on ERRI B176 low track at four
# speeds (the regression's ../regression/hs_emu_time_domain_short.yaml, whose track
# file is generated for the 300 km/h band, run at 250-350 km/h): rms sum Y per
# wheelset and rms yaw-damper force against speed. Also the sweep benchmark's case
# (bench/sweep_speedup.sh: wall time at -j 1 and -j 2, the tables compared).
#   raildyn run scenarios/data/sweep/hs_emu_speeds_time_domain.yaml -j 2
kind: sweep
description: hs_emu maxwell_equivalent, 2 s on ERRI low at 250-350 km/h
base: ../regression/hs_emu_time_domain_short.yaml
mode: grid
parameters:
  - {key: speed.initial, values: [250 km/h, 280 km/h, 310 km/h, 340 km/h]}

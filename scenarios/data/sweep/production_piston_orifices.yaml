# The production damper's target test (../rig/production_target.yaml: +-5 mm sine at
# the nominal peak velocities 5, 10, 16, 50 and 100 mm/s) with the two piston
# orifices (rebound and compression, equal in the calibrated file: 0.192955 mm)
# changed together from 0.18 to 0.21 mm (-7 % to +9 %; below 0.18 mm the 1.8 mm long
# orifice passes l/d = 10 and the loader refuses it): how far the peak forces move
# off the vehicle's yaw-damper target when the piston orifices are a few % off.
#   raildyn run scenarios/data/sweep/production_piston_orifices.yaml -j 2
# writes production_piston_orifices.h5 (/sweep/...), .csv and production_piston_orifices_cases/.
kind: sweep
description: production damper, piston orifices 0.18-0.21 mm, on the target test
base: ../rig/production_target.yaml
mode: list                  # the i-th value of each parameter together
parameters:
  - {key: dampers.production.orifice1.diameter, values: [0.18 mm, 0.1865 mm, 0.192955 mm, 0.2 mm, 0.21 mm]}
  - {key: dampers.production.orifice2.diameter, values: [0.18 mm, 0.1865 mm, 0.192955 mm, 0.2 mm, 0.21 mm]}

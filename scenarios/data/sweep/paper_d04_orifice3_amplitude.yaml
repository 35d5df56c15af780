# A grid: the paper damper's base orifice (orifice3, 0.4 mm in paper_d04) against the
# stroke amplitude of a 0.5 Hz sine, 3 x 2 = 6 cases of one rig case each. Sweeping
# the amplitude renames the rig case (sine_<A>mm_0.5Hz), so each row of the table has
# its own summary columns (NaN in the others).
#   raildyn run scenarios/data/sweep/paper_d04_orifice3_amplitude.yaml -j 2
kind: sweep
description: paper_d04, orifice3 0.3-0.5 mm x amplitude 5/10 mm at 0.5 Hz
base: ../rig/paper_d04.yaml
mode: grid                  # every combination; the last parameter varies fastest
parameters:
  - {key: dampers.d04.orifice3.diameter, values: [0.3 mm, 0.4 mm, 0.5 mm]}
  - {key: motion.cases, values: ["[{amplitudes: [5 mm], frequencies: [0.5 Hz]}]", "[{amplitudes: [10 mm], frequencies: [0.5 Hz]}]"]}

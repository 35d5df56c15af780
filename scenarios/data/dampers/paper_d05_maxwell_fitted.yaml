# Maxwell element fitted to the characterization of damper 'd05' (docs/theory/damper.md#maxwell-fit):
# the bilinear law from the peak force-velocity characteristic (velocity at the peak force),
# k_s from the least-squares in-phase compliance 1/k_s = Re(1/K*) of the small-amplitude tests.
# c1 = 619.864 kN*s/m, F_b = 8.22506 kN (v_b = 0.0132691 m/s), c2 = 2499.18 kN*s/m, k_s = 35.8 MN/m.
# Residuals: force RMS 3478 N over 14 points; compliance RMS 0.1866 over 14 tests.
type: maxwell
series_stiffness: 35800024.51731735 N/m
parallel_stiffness: 0 N/m
dashpot:
  law: bilinear
  low_speed_damping: 619864.4300716368 N*s/m
  blow_off_force: 8225.056563625105 N
  high_speed_damping: 2499177.805069506 N*s/m
  knee_width: 0 m/s

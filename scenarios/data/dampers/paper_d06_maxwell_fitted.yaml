# Maxwell element fitted to the characterization of damper 'd06' (docs/theory/damper.md#maxwell-fit):
# the bilinear law from the peak force-velocity characteristic (velocity at the peak force),
# k_s from the least-squares in-phase compliance 1/k_s = Re(1/K*) of the small-amplitude tests.
# c1 = 538.468 kN*s/m, F_b = 7.12815 kN (v_b = 0.0132378 m/s), c2 = 2141.44 kN*s/m, k_s = 32.128 MN/m.
# Residuals: force RMS 816.3 N over 14 points; compliance RMS 0.2486 over 14 tests.
type: maxwell
series_stiffness: 32127995.95441688 N/m
parallel_stiffness: 0 N/m
dashpot:
  law: bilinear
  low_speed_damping: 538467.822918644 N*s/m
  blow_off_force: 7128.15022933398 N
  high_speed_damping: 2141437.552323378 N*s/m
  knee_width: 0 m/s

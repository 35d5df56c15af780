# Maxwell element fitted to the characterization of damper 'production' (docs/theory/damper.md#maxwell-fit):
# the bilinear law from the peak force-velocity characteristic (velocity at the peak force),
# k_s from the least-squares in-phase compliance 1/k_s = Re(1/K*) of the small-amplitude tests.
# c1 = 799.122 kN*s/m, F_b = 11.6827 kN (v_b = 0.0146194 m/s), c2 = 47.333 kN*s/m, k_s = 8.14946 MN/m.
# Residuals: force RMS 89.67 N over 14 points; compliance RMS 0.01623 over 14 tests.
type: maxwell
series_stiffness: 8149464.841755504 N/m
parallel_stiffness: 0 N/m
dashpot:
  law: bilinear
  low_speed_damping: 799122.389814543 N*s/m
  blow_off_force: 11682.711570403397 N
  high_speed_damping: 47332.95350757725 N*s/m
  knee_width: 0 m/s

# Maxwell element fitted to the characterization of damper 'd04' (docs/theory/damper.md#maxwell-fit):
# the bilinear law from the peak force-velocity characteristic (velocity at the peak force),
# k_s from the least-squares in-phase compliance 1/k_s = Re(1/K*) of the small-amplitude tests.
# c1 = 717.534 kN*s/m, F_b = 8.89551 kN (v_b = 0.0123973 m/s), c2 = 2686.22 kN*s/m, k_s = 38.4116 MN/m.
# Residuals: force RMS 7012 N over 14 points; compliance RMS 0.1606 over 14 tests.
type: maxwell
series_stiffness: 38411637.706715964 N/m
parallel_stiffness: 0 N/m
dashpot:
  law: bilinear
  low_speed_damping: 717533.91484678 N*s/m
  blow_off_force: 8895.508822076814 N
  high_speed_damping: 2686216.4171519848 N*s/m
  knee_width: 0 m/s

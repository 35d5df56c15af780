# Maxwell element fitted to the characterization of damper 'production' (spec damper.md section 8):
# the bilinear law from the peak force-velocity characteristic (velocity at the peak force),
# k_s from the least-squares in-phase compliance 1/k_s = Re(1/K*) of the small-amplitude tests.
# c1 = 799.121 kN*s/m, F_b = 11.6827 kN (v_b = 0.0146194 m/s), c2 = 47.3356 kN*s/m, k_s = 8.1495 MN/m.
# Residuals: force RMS 89.69 N over 14 points; compliance RMS 0.01622 over 14 tests.
type: maxwell
series_stiffness: 8149495.505016013 N/m
parallel_stiffness: 0 N/m
dashpot:
  law: bilinear
  low_speed_damping: 799120.7603815884 N*s/m
  blow_off_force: 11682.650375254509 N
  high_speed_damping: 47335.561212026456 N*s/m
  knee_width: 0 m/s

# Maxwell yaw damper with exactly the vehicle's yaw-damper target
# (docs/theory/vehicle.md#yaw-damper-target, variant `maxwell_equivalent`): per damper,
# c1 = 750 kN*s/m up to the blow-off at 0.016 m/s (12 kN), then
# c2 = 40 kN*s/m (15.4 kN at 0.1 m/s), series stiffness 10 MN/m. The model is
# the Maxwell baseline of docs/theory/damper.md#maxwell-baseline: F = k_s (x - u), with the
# dashpot elongation rate u' = f^-1(F) (damper/maxwell_damper.hpp).
#
# The target is stated as peak forces in a +-5 mm sine test; here it is the
# dashpot law itself. With k_s in series the peak force of a sine test is
# f(v) at the stroke rate of the instant of peak force, below f(peak velocity)
# (the `damper_characterization` scenario reports both).

type: maxwell
series_stiffness: 10 MN/m      # k_s (docs/theory/vehicle.md#yaw-damper-target)
parallel_stiffness: 0 N/m      # k_p: none

dashpot:
  law: bilinear
  low_speed_damping: 750 kN*s/m    # c1
  blow_off_force: 12 kN            # F_b = c1 * 0.016 m/s
  high_speed_damping: 40 kN*s/m    # c2
  knee_width: 0 m/s                # sharp knee, as the target is stated

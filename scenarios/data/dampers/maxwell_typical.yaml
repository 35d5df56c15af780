# Maxwell yaw damper: the literature element of docs/theory/damper.md#maxwell-baseline
# ("Typical yaw damper": a series spring and a bilinear dashpot). It is a
# value for another vehicle, a much weaker damper than this vehicle's target
# (docs/theory/vehicle.md#yaw-damper-target: do not compare it with the hydraulic damper as if
# it were the same; maxwell_equivalent.yaml is the vehicle's own target).
#
# The element: F = k_s (x - u) + k_p x, with the dashpot elongation rate
# u' = f^-1(F_s) (docs/theory/damper.md#maxwell-baseline; damper/maxwell_damper.hpp). Units are
# required on every dimensional value; an unknown key is an error.

type: maxwell
series_stiffness: 10 MN/m      # k_s, end joints and rubber in series (docs/theory/damper.md#maxwell-baseline)
parallel_stiffness: 0 N/m      # k_p across the element; none in the literature element

dashpot:
  law: bilinear                # linear (damping) | bilinear | table (velocities, forces)
  low_speed_damping: 300 kN*s/m    # c1, up to the blow-off
  blow_off_force: 3 kN             # F_b, reached at v_b = F_b / c1 = 0.01 m/s
                                   # (or give blow_off_velocity: 0.01 m/s instead)
  high_speed_damping: 20 kN*s/m    # c2, beyond the blow-off
  knee_width: 0 m/s                # 0: sharp knee; w > 0: quadratic blend over v_b +- w/2

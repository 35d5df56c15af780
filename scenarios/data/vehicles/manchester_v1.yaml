# manchester_v1: the Manchester Benchmarks Vehicle 1 (Iwnicki 1998), a
# passenger coach without yaw dampers, as a reference vehicle. Data:
# docs/theory/vehicle.md#shipped-vehicles; values marked "verify" there are marked so
# here.
#
# Frame T: x forward, y left, z up from the rail-top plane; bogie 1 and
# wheelset 1 lead. Bodies: carbody, bogie1, ws1, ws2, bogie2, ws3, ws4.
# Bogie points are written for the left side (y > 0) with x from the bogie
# centre; each is mirrored to the right (names get _l / _r).
#
# Heights not given there: the primary suspension at the axle height
# (0.46 m, = r0) and the lateral bump stop at the secondary height (0.8275 m).

name: manchester_v1

carbody:
  mass: 32000 kg
  inertia: [56800 kg*m^2, 1.97e6 kg*m^2, 1.97e6 kg*m^2]
  height: 1.80 m

bogie:
  centres: [9.5 m, -9.5 m]          # semi bogie distance 9.5 m
  frame:
    mass: 2615 kg
    inertia: [1722 kg*m^2, 1476 kg*m^2, 3067 kg*m^2]
    height: 0.60 m
  wheelsets:
    positions: [1.28 m, -1.28 m]    # semi-wheelbase 1.28 m
    mass: 1813 kg
    inertia: [1120 kg*m^2, 112 kg*m^2, 1120 kg*m^2]

  points:
    # Primary and secondary lateral semi-spacing 1.0 m.
    - {name: box1, body: wheelset1, position: [1.28 m, 1.0 m, 0.46 m]}
    - {name: box1_frame, body: frame, position: [1.28 m, 1.0 m, 0.46 m]}
    - {name: box2, body: wheelset2, position: [-1.28 m, 1.0 m, 0.46 m]}
    - {name: box2_frame, body: frame, position: [-1.28 m, 1.0 m, 0.46 m]}
    - {name: secondary_lower, body: frame, position: [0 m, 1.0 m, 0.8275 m]}
    - {name: secondary_upper, body: carbody, position: [0 m, 1.0 m, 0.8275 m]}
    # Bogie centre, for the anti-roll bar, the secondary yaw stiffness and the bump stop.
    - {name: centre_frame, body: frame, position: [0 m, 0 m, 0.8275 m]}
    - {name: centre_body, body: carbody, position: [0 m, 0 m, 0.8275 m]}

  elements:
    - {name: primary1, type: spring_damper, from: box1_frame, to: box1,
       stiffness: [31391 kN/m, 3884 kN/m, 1220 kN/m], damping: [15 kN*s/m, 2 kN*s/m, 4 kN*s/m]}
    - {name: primary2, type: spring_damper, from: box2_frame, to: box2,
       stiffness: [31391 kN/m, 3884 kN/m, 1220 kN/m], damping: [15 kN*s/m, 2 kN*s/m, 4 kN*s/m]}
    # Secondary per bogie side; cy / cz per bogie side as the stiffnesses (verify).
    - {name: secondary, type: spring_damper, from: secondary_lower, to: secondary_upper,
       stiffness: [160 kN/m, 160 kN/m, 430 kN/m], damping: [0 N*s/m, 32 kN*s/m, 20 kN*s/m]}
    # Secondary yaw (bending) stiffness 10.5 kN*m/rad as transcribed (small, verify).
    - {name: secondary_yaw, type: bushing, from: centre_frame, to: centre_body,
       stiffness: [0 N/m, 0 N/m, 0 N/m], rotational_stiffness: [0 N*m/rad, 0 N*m/rad, 10.5 kN*m/rad]}
    - {name: anti_roll_bar, type: anti_roll_bar, from: centre_frame, to: centre_body, stiffness: 940 kN*m/rad}
    # Free +-25 mm, then the table (penetration beyond 25 mm, force).
    - {name: lateral_bump_stop, type: bump_stop, from: centre_frame, to: centre_body, axis: y,
       clearance: 25 mm,
       penetrations: [5 mm, 10 mm, 15 mm, 20 mm, 25 mm, 30 mm, 35 mm, 40 mm],
       forces: [600 N, 1760 N, 3730 N, 6870 N, 11580 N, 17170 N, 29200 N, 230000 N]}

wheel_rail:                        # the benchmark's P8 wheel on BS113A is not shipped: S1002 on 60E1 1:40
  wheel: {profile: s1002}
  rail: {profile: 60e1}
  nominal_radius: 460 mm
  back_to_back: 1360 mm
  gauge: 1435 mm
  inclination: 1/40
  creep_law: {type: shen_hedrick_elkins, friction: 0.3}

options:
  wheelsets: free

# Hydraulic yaw damper: the `paper_test` set, the paper's test damper: the
# `paper` set with orifice3 d = 0.4 mm (as paper_d04.yaml) and the three relief
# valves on at 25 kN (docs/theory/damper.md#parameter-sets, last row;
# docs/theory/damper.md#relief-valves).
#
# Every value is the reconstruction in docs/theory/damper.md#parameter-sets
# (the paper's Table 1 is lost, so these are not measured data). Equation
# numbers (n) are the paper's, as in docs/theory/damper.md. Units are
# required on every dimensional value; pressures are absolute (`bar`, `Pa`,
# `MPa`) unless written `barg`. Copy this file to make a new damper: a key
# left out keeps the value shown here, an unknown key is an error.

type: hydraulic
chamber_states: masses        # masses (recommended: mass conserved) | pressures (as the paper)

geometry:                     # docs/theory/damper.md#geometry-and-states
  piston_diameter: 60 mm      # D_p
  rod_diameter: 35 mm         # d_r
  tube_length: 260 mm         # L_t, active pressure-tube length
  piston_width: 40 mm         # W_p (L_reb0 = L_com0 = (L_t - W_p)/2 = 110 mm)

orifice1:                     # piston, rebound -> compression (short, l/d = 4)
  diameter: 0.45 mm
  length: 1.8 mm
  class: auto                 # auto (by l/d) | thin_bladed | short
orifice2:                     # piston, compression -> rebound (short, l/d = 4)
  diameter: 0.45 mm
  length: 1.8 mm
  class: auto
orifice3:                     # base valve, compression <-> reservoir (thin-bladed, l/d = 1)
  diameter: 0.4 mm            # the paper's three cases: 0.4 / 0.5 / 0.6 mm
  length: 0.4 mm
  class: auto

check_valve:                  # base, reservoir -> compression only (thin-bladed)
  diameter: 4 mm              # d_cv
  length: 1 mm                # l_cv
  opening_pressure_difference: 0.1 bar   # area ramps 0 -> full over 0..dp_open

flow_law:                     # eqs. (7)-(13)
  critical_flow_number: 1700  # lambda_crit, thin-bladed law (7)
  tanh_coefficient: 1.9       # C_b, tanh(C_b) >= 0.95 (8)
  short_law_switch: 10        # flow number below which the laminar law (12) holds
  laminar_law: linear         # linear (Q ~ dP, default) | paper_sqrt (the paper's wording)

fluid:                        # docs/theory/damper.md#oil-and-air
  liquid_density: 870 kg/m^3          # rho_l0 at P_atm
  gas_density: 1.2922 kg/m^3          # rho_g0, air at P_atm and 0 degC
  gas_fraction: 0.1 %                 # X_g0, allowed 0..20 %
  gas_polytropic_index: 1.0           # n of the gas in oil (1 = isothermal)
  saturation_pressure: 1.01325 bar    # P_sat, absolute
  vapour_pressure: 0.02 bar           # P_vap, absolute
  viscosity_1: 15 cSt                 # nu1 ...
  viscosity_temperature_1: 40 degC    # ... at T1 (ASTM D341, eq. 36)
  viscosity_2: 3.8 cSt                # nu2 ...
  viscosity_temperature_2: 100 degC   # ... at T2
  gas_viscosity: 2e-5 Pa*s            # mu_gas
  liquid_bulk_modulus: hayward        # B_l: `hayward` (eq. 25) or a modulus such as 1100 MPa
  hayward_temperature_coefficient: 0.0019 1/K   # c_T in eq. (25)
  smooth_release: false               # true: C1 release law 3s^2 - 2s^3 instead of linear X(P)
  air_release: true                   # false: pure liquid, no release (shows negative pressures)

reservoir:                    # eqs. (47)-(50)
  bag_count: 2                # k
  bag_precharge_volume: 150 cm^3      # V_pre per bag at P_atm
  bag_polytropic_index: 1.4   # n_bag

relief_valves:                # docs/theory/damper.md#relief-valves; on at 25 kN in `paper_test`
  piston_rebound:             # rebound chamber -> compression chamber
    enabled: true
    cracking_force: 25 kN     # mapped to dP_cr = F/A_a
    cracking_pressure_difference: from_force   # or a pressure difference, e.g. 80 bar
    full_open_pressure_rise: 10 bar            # above cracking, where it is fully open
    diameter: 3 mm            # equivalent orifice when fully open (thin-bladed)
    length: 0.5 mm
  piston_compression:         # compression chamber -> rebound chamber
    enabled: true
    cracking_force: 25 kN     # mapped to dP_cr = F/A_p
    cracking_pressure_difference: from_force
    full_open_pressure_rise: 10 bar
    diameter: 3 mm
    length: 0.5 mm
  base_compression:           # compression chamber -> reservoir
    enabled: true
    cracking_force: 25 kN     # mapped to dP_cr = F/A_p
    cracking_pressure_difference: from_force
    full_open_pressure_rise: 10 bar
    diameter: 3 mm
    length: 0.5 mm

friction:                     # docs/theory/damper.md#friction, F_f = F_c tanh(v/v_eps); off
  enabled: false
  coulomb_force: 200 N        # F_c
  smoothing_velocity: 1 mm/s  # v_eps

leakage:                      # docs/theory/damper.md#leakage, annular gap past the piston; off
  enabled: false
  gap: 20 um                  # radial gap h
  eccentricity: 0             # e/h in [0, 1]

end_joints:                   # docs/theory/damper.md#end-joints, rubber joints in series, both ends; off (rigid rig)
  enabled: false
  stiffness: 10 MN/m          # k_s
  damping: 0 N*s/m            # c_s
  piston_mass: 0 kg           # 0: massless joints; else >= 3 kg
  constraint_time_constant: 0.01 ms   # Baumgarte tau of massless joints with c_s = 0

thermal:                      # docs/theory/damper.md#temperature
  temperature: 20 degC        # oil temperature (initial value with the thermal state)
  enabled: false              # the lumped thermal state m c_p dT/dt = F v - hA (T - T_amb)
  heat_capacity: 2.85 kJ/K    # m c_p
  heat_transfer: 5 W/K        # hA
  ambient_temperature: 20 degC

# The paper's section-4 test matrix
# (docs/theory/damper.md#what-the-model-reproduces, pinned) on the paper's test
# damper: orifice3 = 0.4 mm with the relief valves at 25 kN.
kind: damper_rig
description: paper section-4 matrix on the test damper (relief valves at 25 kN), orifice3 = 0.4 mm
dampers:
  test_d04: ../dampers/paper_test_d04.yaml
motion:
  type: sine
  cases:
    - {amplitudes: [5 mm], frequencies: [0.2 Hz, 0.3 Hz, 0.4 Hz, 0.5 Hz]}
    - {amplitudes: [10 mm], frequencies: [0.2 Hz, 0.4 Hz]}
    - {amplitudes: [0.5 mm], frequencies: [2 Hz, 4 Hz, 6 Hz, 8 Hz, 10 Hz, 12 Hz, 15 Hz]}
    - {amplitudes: [1 mm], frequencies: [2 Hz, 3 Hz, 4 Hz, 5 Hz, 6 Hz]}
  cycles: 4
  evaluate_last_cycles: 1
  samples_per_cycle: 400
solver:
  rtol: 1e-6

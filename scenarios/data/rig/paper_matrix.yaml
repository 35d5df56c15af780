# The default scenario: the paper's section-4 test matrix
# (docs/theory/damper.md#what-the-model-reproduces, pinned) on the three base
# orifices side by side, as in the paper's figures 10-15. Sine excitation, 4 cycles,
# the last evaluated.
kind: damper_rig
description: paper section-4 matrix, orifice3 = 0.4 / 0.5 / 0.6 mm
dampers:
  d04: ../dampers/paper_d04.yaml
  d05: ../dampers/paper_d05.yaml
  d06: ../dampers/paper_d06.yaml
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

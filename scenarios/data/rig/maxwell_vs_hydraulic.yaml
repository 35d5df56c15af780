# Hydraulic yaw dampers against the Maxwell elements that stand for them
# (docs/theory/damper.md#maxwell-fit), over the paper's pinned section-4 matrix
# (docs/theory/damper.md#what-the-model-reproduces: +-5 mm at 0.2-0.5 Hz, +-10 mm at
# 0.2/0.4 Hz, 0.5 mm at 2-15 Hz, 1 mm at 2-6 Hz; 4 cycles, the last evaluated,
# rtol 1e-6):
# - the paper's three base orifices (0.4/0.5/0.6 mm) against the Maxwell element
#   fitted to each (characterize_paper_d0X.yaml -> paper_d0X_maxwell_fitted.yaml);
# - the production damper against maxwell_equivalent (the target law itself) and
#   against maxwell_fitted (fitted to production, characterize_production.yaml).
kind: damper_comparison
description: Maxwell elements against the hydraulic dampers they stand for, pinned matrix
dampers:
  d04: ../dampers/paper_d04.yaml
  d04_maxwell: ../dampers/paper_d04_maxwell_fitted.yaml
  d05: ../dampers/paper_d05.yaml
  d05_maxwell: ../dampers/paper_d05_maxwell_fitted.yaml
  d06: ../dampers/paper_d06.yaml
  d06_maxwell: ../dampers/paper_d06_maxwell_fitted.yaml
  production: ../dampers/production.yaml
  maxwell_equivalent: ../dampers/maxwell_equivalent.yaml
  maxwell_fitted: ../dampers/maxwell_fitted.yaml
comparisons:                    # candidate against reference, case by case
  - {reference: d04, candidate: d04_maxwell}
  - {reference: d05, candidate: d05_maxwell}
  - {reference: d06, candidate: d06_maxwell}
  - {reference: production, candidate: maxwell_equivalent}
  - {reference: production, candidate: maxwell_fitted}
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
summary:
  shortage_force_threshold: 1 kN      # fluid-shortage delay: stroke after the rebound reversal until F > 1 kN

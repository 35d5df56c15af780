# EN 13802-style characterization of the `production` hydraulic yaw damper and the
# Maxwell element fitted to it (docs/theory/damper.md#maxwell-fit): the source of
# scenarios/data/dampers/maxwell_fitted.yaml (the vehicle's `maxwell_fitted`
# variant, docs/theory/vehicle.md#yaw-damper-target). Regenerate it with
#   raildyn fit scenarios/data/rig/characterize_production.yaml --fit-output scenarios/data/dampers/maxwell_fitted.yaml
# The F-v tests span the target's velocities (5 to 100 mm/s,
# docs/theory/vehicle.md#yaw-damper-target); the dynamic tests are the pinned matrix's
# small-amplitude cases (docs/theory/damper.md#what-the-model-reproduces).
kind: damper_characterization
dampers:
  production: ../dampers/production.yaml
characteristic:            # peak force-velocity characteristic, +-5 mm as the target test
  amplitudes: [5 mm]
  peak_velocities: [2 mm/s, 5 mm/s, 10 mm/s, 16 mm/s, 25 mm/s, 50 mm/s, 100 mm/s]
dynamic:                   # first-harmonic k', c' at small amplitude
  amplitudes: [0.5 mm, 1 mm]
  frequencies: [2 Hz, 4 Hz, 6 Hz, 8 Hz, 10 Hz, 12 Hz, 15 Hz]
run: {cycles: 4, settling_time: 1 s, samples_per_cycle: 400}
solver: {rtol: 1e-6}
fit: {enabled: true}

# EN 13802-style characterization of the vehicle's target yaw damper as a bilinear
# Maxwell element (docs/theory/vehicle.md#yaw-damper-target), with the Maxwell fit:
# fitting the element's own characterization must give it back
# (docs/theory/damper.md#maxwell-fit). `raildyn fit` writes the fitted element as a
# damper file.
kind: damper_characterization
dampers:
  maxwell_equivalent: ../dampers/maxwell_equivalent.yaml
characteristic:            # peak force-velocity characteristic
  amplitudes: [5 mm]
  peak_velocities: [2 mm/s, 5 mm/s, 10 mm/s, 16 mm/s, 30 mm/s, 50 mm/s, 100 mm/s]
dynamic:                   # first-harmonic k', c' at small amplitude
  amplitudes: [0.5 mm, 1 mm]
  frequencies: [2 Hz, 4 Hz, 6 Hz, 8 Hz, 10 Hz, 12 Hz, 15 Hz]
run: {cycles: 4, settling_time: 1 s, samples_per_cycle: 400}
solver: {rtol: 1e-8}
fit: {enabled: true}

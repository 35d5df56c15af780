# EN 13802-style characterization of the paper damper (orifice3 = 0.6 mm) and
# the Maxwell element fitted to it (docs/theory/damper.md#maxwell-fit): the baseline a
# multibody tool would use for this damper.
kind: damper_characterization
dampers:
  d06: ../dampers/paper_d06.yaml
characteristic:            # peak force-velocity characteristic
  amplitudes: [5 mm]
  peak_velocities: [2 mm/s, 5 mm/s, 10 mm/s, 16 mm/s, 20 mm/s, 25 mm/s, 31 mm/s]   # the range of the pinned matrix
dynamic:                   # first-harmonic k', c' at small amplitude
  amplitudes: [0.5 mm, 1 mm]
  frequencies: [2 Hz, 4 Hz, 6 Hz, 8 Hz, 10 Hz, 12 Hz, 15 Hz]
run: {cycles: 4, settling_time: 1 s, samples_per_cycle: 400}
solver: {rtol: 1e-6}
fit: {enabled: true}

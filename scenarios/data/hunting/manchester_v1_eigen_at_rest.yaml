# Manchester Benchmark Vehicle 1 at rest, wheelsets fixed (held in y and yaw: the
# creep forces are undefined at V = 0, docs/theory/vehicle.md#wheel-rail-forces):
# the suspension modes of carbody and bogies.
kind: eigen
description: manchester_v1 eigenvalues at rest, wheelsets fixed
vehicle: ../vehicles/manchester_v1.yaml
wheelsets: fixed
speeds: [0 km/h]

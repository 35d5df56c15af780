# Ride comfort of hs_emu on ERRI B176 low-level track at 250, 300 and 350 km/h with
# the hydraulic and the maxwell_equivalent yaw dampers
# (docs/theory/criteria.md#sperling, docs/theory/criteria.md#en-12299-comfort):
# floor accelerations above each bogie and at the centre, 300 s evaluated per case
# (EN 12299's 5 min zone) after 5 s of settling; Sperling Wz lateral and vertical
# (discrete, Welch df = 0.1 Hz, and continuous) and EN 12299 N_MV and Cc. Six cases
# of 305 s: about 5 min of wall time on one core (not run in CI); results in the
# README's ride section.
kind: ride
description: hs_emu on ERRI low at 250/300/350 km/h, hydraulic and maxwell_equivalent
vehicle: ../vehicles/hs_emu.yaml
yaw_damper_variants: hydraulic maxwell_equivalent
speeds: [250 km/h, 300 km/h, 350 km/h]
track: erri_low_ride_track.yaml
start: 100 m                 # T's origin at t = 0; the leading wheelset is 10 m ahead
settling_time: 5 s           # the run onto the irregularities, not evaluated
duration: 300 s              # evaluated record per case
sample_rate: 200 Hz
floor_height: 1.2 m          # carbody floor above the rail (verify)
sperling: {resolution: 0.1 Hz}
solver: {relative_tolerance: 1e-5, absolute_tolerance_factor: 1}

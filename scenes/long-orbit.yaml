# One hour of flight (issue 14, item 5): the aircraft rolls into a 2 g level turn at 5 s and
# orbits for the rest of the hour (radius 3.7 km, one orbit every 93 s), while the scanner
# scans 50 deg either side in azimuth at 0.4 Hz (peak demanded rate 126 deg/s, above the
# servo's 120 deg/s limit: the azimuth servo switches to velocity control in mid-sweep and
# back to position control before each reversal, about 1.6 switches a second) and nods
# 10 deg in elevation at 0.1 Hz. bench/long_flight.c runs the hour;
# tests/sim/sim_long_flight.c a shorter stretch of it.
scene: long-orbit
description: one hour in a 2 g orbit, scanning +-50 deg in azimuth at 0.4 Hz with a mode switch in every sweep
until: 3600
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
  flight:
    type: turn
    direction: right
    turn_start: 5
    load_factor: 2
demand:
  mode: axes
  azimuth:
    type: scan
    amplitude_deg: 50
    frequency: 0.4
    ramp: 2
  elevation:
    type: scan
    center_deg: -5
    amplitude_deg: 10
    frequency: 0.1
    ramp: 2
output:
  dir: out/long-orbit
  rate: 10

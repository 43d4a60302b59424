# The aircraft flies straight and level, rolls into a 6 g level turn to the right, holds it,
# and rolls out; meanwhile the scanner holds a fixed inertial direction (45 deg right of the
# initial heading, level) with disturbance feedforward on.
scene: maneuver-hold
description: roll and pull 6 g while the scanner holds a fixed inertial direction
until: 20
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
  flight:
    type: turn
    turn_start: 2.0
    turn_end: 8.0
    load_factor: 6
    direction: right
    roll_rate_max_deg: 90
scanner:
  alpha_deg: 45          # start on the held direction: no acquiaircraft:sition transient
demand:
  mode: hold_inertial
  feedforward: true
  direction: [0.70710678, 0.70710677, 0]
solver:
  rtol: 1.0e-6
  atol: 1.0e-8
output:
  dir: out/maneuver-hold
  rate: 100

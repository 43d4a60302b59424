# A free aircraft tumbling while the scanner scans, with nothing from outside: no gravity, no
# drag, no aircraft control (attitude_wn and attitude_zeta 1e-9 leave a torque below 1e-13 N m;
# translation_wn 0 and g 0 leave no force). Angular momentum is conserved and the bodies'
# kinetic energy changes by the servo torques' work alone (tests/validate/validate_tumble.c);
# both engines must agree (validate_tumble_engines).
scene: tumble
description: torque-free tumble, scanner scanning in both axes, no external load
until: 2
aircraft:
  drag: 0
  initial:
    position: [0, 0, 0]
    velocity: [200, 0, 0]
    pqr: [0.3, -0.2, 0.25]
  control:
    attitude_wn: 1.0e-9
    attitude_zeta: 1.0e-9
    translation_wn: 0
environment:
  g: 0
demand:
  mode: axes
  feedforward: false
  azimuth:
    type: scan
    amplitude_deg: 30
    frequency: 1
    ramp: 0.3
  elevation:
    type: scan
    amplitude_deg: 10
    frequency: 1.5
    ramp: 0.3
solver:
  rtol: 1.0e-9
  atol: 1.0e-11
output:
  rate: 1000

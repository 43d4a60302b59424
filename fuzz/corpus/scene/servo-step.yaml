# The aircraft held fixed in space; a 5 deg azimuth step, then a 5 deg elevation step.
# Each axis' response is compared with the servo-only simulation on a rigid load
# (tests/sim/sim_servo_step_vs_rig.c).
scene: servo-step
description: aircraft fixed, 5 deg azimuth step at 0.05 s, 5 deg elevation step at 0.6 s
until: 1.2
aircraft:
  fixed: true
demand:
  mode: axes
  feedforward: true
  azimuth:
    type: steps
    steps:
      - {t: 0.05, angle_deg: 5}
  elevation:
    type: steps
    steps:
      - {t: 0.6, angle_deg: 5}
solver:
  rtol: 1.0e-8
  atol: 1.0e-10
output:
  dir: out/servo-step
  rate: 1000

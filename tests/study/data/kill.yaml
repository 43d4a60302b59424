# 12 runs of the servo-step scene (0.7 s each: both steps), for the kill-and-resume test.
sweep: kill
scene: ../../../scenes/servo-step.yaml
until: 0.7
set:
  output.rate: 200
design:
  type: grid
parameters:
  - key: servo.azimuth.K_p
    uniform: [90, 130]
    levels: 4
  - key: servo.elevation.K_v
    values: [20, 24, 28]
figures:
  - {name: steps, summary: solver.steps}
  - {name: eps_max, column: epsilon, reduce: max}

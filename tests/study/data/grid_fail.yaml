# 3 x 2 grid on servo-step (0.3 s runs); the winding inductance 0 in the middle row of L_a is
# impossible (the scene's checks refuse it): those two rows must be recorded as failed.
sweep: grid-fail
scene: ../../../scenes/servo-step.yaml
until: 0.3
set:
  output.rate: 500
design:
  type: grid
parameters:
  - key: servo.azimuth.L_a
    values: [0.002, 0, 0.0025]
  - key: servo.azimuth.K_v
    name: Kv_az
    uniform: [7, 9]
    levels: 2
figures:
  - {name: steps, summary: solver.steps}
  - {name: alpha_final, column: alpha, reduce: final}
  - {name: alpha_max, column: alpha, reduce: max}
  - {name: alpha_min, column: alpha, reduce: min, from: 0.1}
  - {name: u_max_abs, column: u_az, reduce: max_abs}
  - {name: i_mean, column: i_az, reduce: mean, from: 0.05, to: 0.2}
  - {name: i_rms, column: i_az, reduce: rms, from: 0.05, to: 0.2}
  - {name: t_above, column: alpha, reduce: time_above, bound: 0.05}

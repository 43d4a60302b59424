# A small grid on the servo-step scene: the azimuth position and rate gains, 3 x 2 runs of
# 0.4 s each (the azimuth step is at 0.05 s). Used by the sweep_* tests.
sweep: servo-step-grid
scene: ../servo-step.yaml
until: 0.4
set:
  output.rate: 500
design:
  type: grid
parameters:
  - key: servo.azimuth.K_p
    name: Kp_az
    values: [90, 110, 130]
  - key: servo.azimuth.K_v
    name: Kv_az
    uniform: [6, 10]
    levels: 2
figures:
  - {name: steps, summary: solver.steps}
  - {name: alpha_final_deg, column: alpha, reduce: final, scale: 57.29577951308232}
  - {name: alpha_max_deg, column: alpha, reduce: max, scale: 57.29577951308232}
  - {name: i_az_rms, column: i_az, reduce: rms, from: 0.05}
  - {name: t_above_4deg, column: alpha, reduce: time_above, bound: 0.06981317007677318}
plots:
  scatter: [Kp_az, alpha_max_deg]
  heatmap: [Kp_az, Kv_az, alpha_max_deg]

# The worked example of docs/sweeps.md: a Monte Carlo of +-10 % (uniform) on the inertias that
# the servos carry (the gimbal box about azimuth, the antenna about both axes) and on both
# gearbox stiffnesses, on the 6 g manoeuvre with the scanner holding a fixed direction.
sweep: maneuver-hold-mc
scene: ../maneuver-hold.yaml
design:
  type: monte_carlo
  samples: 200
  seed: 2026
parameters:
  - key: [gimbal.Izz, antenna.Iyy, antenna.Izz, servo.azimuth.k_s, servo.elevation.k_s]
    tolerance: 10%
figures:
  - {name: err_max_deg, column: pointing_error, reduce: max, scale: 57.29577951308232}
  - {name: err_rms_deg, column: pointing_error, reduce: rms, scale: 57.29577951308232}
  - {name: err_rollin_deg, column: pointing_error, reduce: max, from: 2, to: 4, scale: 57.29577951308232}
  - {name: err_rollout_deg, column: pointing_error, reduce: max, from: 7.9, to: 10, scale: 57.29577951308232}
  - {name: t_above_0p3deg_s, column: pointing_error, reduce: time_above, bound: 0.005235987755982988}
  - {name: i_el_max_A, column: i_el, reduce: max_abs}
  - {name: steps, summary: solver.steps}
plots:
  histogram: err_max_deg
  scatter: [gimbal.Izz, err_max_deg]
  heatmap: [gimbal.Izz, antenna.Iyy, err_max_deg]

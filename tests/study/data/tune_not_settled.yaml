# A tuning in which no point settles (tune_not_settled): the azimuth position gain K_p = 5000
# makes the loop limit-cycle (u between the +-10 V limits, theta_L 0.61-1.35 deg for a 1 deg
# step, `scansim servo step --set servo.azimuth.K_p=5000`), whatever K_v in its narrow box.
# settling_s is then NaN ("not settled"): the constraint on it must fail, never pass.
tune: not_settled
scene: ../../../scenes/servo-step.yaml
set:
  servo.azimuth.K_p: 5000
parameters:
  - {key: servo.azimuth.K_v, min: 7.9, max: 8.1}
judges:
  - {name: s, type: step, axis: azimuth, deg: 1, until: 0.5}
cost:
  - {figure: s.iae_deg_s, weight: 1}
constraints:
  - {figure: s.settling_s, max: 0.45}
method: {global_evaluations: 3, local_evaluations: 3, seed: 1}

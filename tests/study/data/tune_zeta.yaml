# The closed-form tuning problem of tune_closed_form: the azimuth axis as a pure second-order
# position loop (no integral action, a gearbox 100 times stiffer, a 0.5 deg step inside every
# limit), and one gain, K_v, chosen to minimise the integral of the squared step error.
# For theta/theta_d = b K_p / (s^2 + b (K_v + K_fv) s + b K_p) that integral is
# (1 + 4 zeta^2) / (4 zeta omega_n) times the step squared, smallest at zeta = 1/2, so
# K_v = sqrt(K_p / b) - K_fv (the test derives b from the parameters).
tune: zeta
scene: ../../../scenes/servo-step.yaml
set:
  servo.azimuth.K_i: 0
  servo.azimuth.k_s: 700
parameters:
  - {key: servo.azimuth.K_v, min: 1, max: 20}
judges:
  - {name: s, type: step, axis: azimuth, deg: 0.5, until: 1.0}
cost:
  - {figure: s.ise_rad2_s, weight: 1.0e6}
method: {global_evaluations: 12, local_evaluations: 40, seed: 3}

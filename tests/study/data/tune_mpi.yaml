# The tuning of tune_mpi (tests/study/tune_mpi.sh): a small problem whose history must be byte
# for byte the same serially, on 2 threads and on MPI ranks. Two azimuth gains, four judges
# (two rig steps, the position loop's Bode analysis and a scene), and a part of the box where
# one judge fails: the azimuth travel follows K_v (0.7 - 0.03 K_v rad, 38 deg down to 5.7
# deg), so for K_v above about 11.7 the scene judge's 20 deg step is beyond the travel and
# that judge alone is refused (SCN_ERR_PARAMETER), while the rig judges' 0.5 and 5 deg steps
# stay inside it. The rate-limit ramp is narrowed to 1 deg so that every travel of the box
# is a valid one. The points where the judge fails are recorded with the other judges'
# figures and the message, whichever rank ran them.
tune: tune-mpi
scene: ../../../scenes/servo-step.yaml
set:
  servo.azimuth.rate_ramp_deg: 1
  pointing.azimuth.amplitude_deg: 2  # the search pattern (unused here) must fit the travel too
parameters:
  - {key: servo.azimuth.K_v, name: K_v, min: 1, max: 20}
  - {key: servo.azimuth.K_i, name: K_i, min: 0, max: 60}
follow:
  - {key: servo.azimuth.travel, from: K_v, factor: -0.03, offset: 0.7}
judges:
  - {name: small, type: step, axis: azimuth, deg: 0.5, until: 0.6}
  - {name: big, type: step, axis: azimuth, deg: 5, until: 0.6}
  - {name: pos, type: bode, axis: azimuth, loop: position}
  - name: wide
    type: scene
    scene: step20.yaml
    figures:
      - {name: steps, summary: solver.steps}
      - {name: alpha_max, column: alpha, reduce: max}
cost:
  - {figure: small.ise_rad2_s, weight: 1.0e6}
  - {figure: big.iae_deg_s, weight: 1}
constraints:
  - {figure: big.overshoot_pct, max: 10}
  - {figure: pos.phase_margin_deg, min: 45}
  - {figure: wide.alpha_max, max: 0.4}
method: {global_evaluations: 16, local_evaluations: 16, seed: 5}

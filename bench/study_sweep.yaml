# The sweep of study_bench_sweep: 24 runs of servo-step (0.6 s simulated each).
sweep: bench-sweep
scene: ../scenes/servo-step.yaml
until: 0.6
set: {output.rate: 200}
design: {type: lhs, samples: 24, seed: 5}
parameters:
  - {key: servo.azimuth.K_p, uniform: [90, 130]}
  - {key: servo.elevation.K_v, uniform: [20, 28]}
figures:
  - {name: steps, summary: solver.steps}
  - {name: alpha_max, column: alpha, reduce: max}

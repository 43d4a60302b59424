# The master's per-task overhead (study_bench_sweep): 400 runs of 1 ms of simulated time, so
# that the workers ask for work as fast as they can.
sweep: bench-overhead
scene: ../scenes/servo-step.yaml
until: 0.001
set: {output.rate: 1000}
design: {type: monte_carlo, samples: 400, seed: 5}
parameters:
  - {key: servo.azimuth.K_p, uniform: [90, 130]}
figures:
  - {name: steps, summary: solver.steps}

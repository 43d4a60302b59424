# A Latin hypercube of 6 runs with a normal and a tolerance parameter (0.3 s runs), for the
# serial / threads / MPI comparison.
sweep: mc
scene: ../../../scenes/servo-step.yaml
until: 0.3
set:
  output.rate: 500
design:
  type: lhs
  samples: 6
  seed: 7
parameters:
  - key: servo.azimuth.K_p
    normal: [110, 8]
  - key: [gimbal.Izz, antenna.Izz]
    tolerance: 10%
figures:
  - {name: steps, summary: solver.steps}
  - {name: alpha_max, column: alpha, reduce: max}

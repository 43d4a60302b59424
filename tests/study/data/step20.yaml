# The scene judge of tune_mpi.yaml: the aircraft fixed, a 20 deg azimuth step at 0.02 s, run
# for 0.25 s. Its step is beyond the travel that tune_mpi.yaml makes follow K_v for K_v above
# about 11.7, where the scene's checks refuse it. (A scene judge's own file does not get the
# tune's `set:`, so what it needs is written here.)
scene: step20
until: 0.25
aircraft:
  fixed: true
demand:
  mode: axes
  feedforward: true
  azimuth:
    type: steps
    steps:
      - {t: 0.02, angle_deg: 20}
pointing:  # the search pattern (unused here) must fit the travel too
  azimuth: {amplitude_deg: 2}
output:
  rate: 500

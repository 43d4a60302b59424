# A target crossing 25 km ahead from left to right is detected and pursued; at t = 100 s it
# breaks at 9 g through 160 deg, the aircraft overruns it and loses the track, orbits in wide
# level circles while the scanner scans, and finds it again.
scene: evasive
description: the target breaks the track with a sharp manoeuvre; the aircraft orbits and re-acquires it
until: 200
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
demand:
  mode: mission
target:
  class: aircraft
  position: [25000, -6000, -5500]
  velocity: [0, 240, 0]
  segments:
    - {kind: evasive, start_time: 100, load_factor: 9, heading_change_deg: 160}
radar:
  shoot_range: 300
output:
  dir: out/evasive
  rate: 50

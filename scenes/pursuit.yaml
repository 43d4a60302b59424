# The paper's scenario (section VI, figure 12): the aircraft flies level at 5 km and 250 m/s
# north while the scanner searches; a target 45 km ahead, 8 km to the right and 500 m lower
# flies south at 228 m/s. The radar detects it, the scanner tracks it, the aircraft turns to it
# and closes to the shooting distance, fires, and breaks away keeping it in the radar field
# while it can: the head-on pass takes it out of the field of regard about a second later, and
# the aircraft orbits in wide circles while the scanner searches (the ORBIT phase to 110 s).
scene: pursuit
description: search, detect, track, pursue, shoot and break away (the paper's figures 13 and 14)
until: 110
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
demand:
  mode: mission
target:
  class: aircraft
  position: [45000, 8000, -4500]
  velocity: [-228, 0, 0]
radar:
  beam_half_angle_deg: 2
  range_max: 60000
  shoot_range: 1500
solver:
  rtol: 1.0e-6
  atol: 1.0e-8
output:
  dir: out/pursuit
  rate: 50
  frames: true            # out/pursuit/frames/: chase view beside the live tactical map
  frames_camera: split

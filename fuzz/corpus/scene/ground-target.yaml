# A fixed point on the ground 30 km ahead: detected by a scan looking down, tracked and pursued
# at 4 km of altitude; the aircraft overflies it and the radar loses it in the dead angle below.
scene: ground-target
description: a ground point tracked until it passes through the dead angle below the aircraft
until: 160
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
demand:
  mode: mission
target:
  class: ground
  position: [30000, 1500, 0]
radar:
  shoot_range: 500
guidance:
  altitude_min: 4000
pointing:
  elevation: {center_deg: -8}
output:
  dir: out/ground-target
  rate: 25

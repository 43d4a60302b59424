# Nothing within the radar's range: the target flies away 90 km out. The aircraft circles in
# wide level orbits at constant altitude while the scanner scans, for the whole run.
scene: search-orbit
description: nothing in range; the aircraft orbits at constant altitude and the scanner scans
until: 120
aircraft:
  initial:
    position: [0, 0, -5000]
    velocity: [250, 0, 0]
demand:
  mode: mission
mission:
  start: orbit
target:
  class: aircraft
  position: [90000, 0, -5000]
  velocity: [250, 0, 0]
output:
  dir: out/search-orbit
  rate: 25

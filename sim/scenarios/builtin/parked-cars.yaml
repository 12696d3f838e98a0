# No-alarm case (FMVSS No. 127 false activation): driving at 80 km/h between two parked cars 4.5 m apart.
# Read here as 4.5 m between their facing sides, so their centres are 2.25 + 0.9 m either side of ours.
name: parked-cars
description: >-
  Between two parked cars 4.5 m apart (side to side), one each side of the own lane, at 80 km/h from 112 m
  (TTC 5 s) until past them; no collision warning allowed.
duration_s: 5.6
fps: 30
camera: narrow
seed: 1101
trials: 3
own:
  speed_kmh: 80.0
vehicles:
  - gap_m: 112.0
    lateral_m: 3.15
    parked: true
    plate: cn-blue
    colour_rgb: [200, 200, 205]
    target: true
  - gap_m: 112.0
    lateral_m: -3.15
    parked: true
    plate: cn-yellow
    colour_rgb: [30, 50, 120]
detection:
  engine: golden
criteria:
  no_collision_warning: true

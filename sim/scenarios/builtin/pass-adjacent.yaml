# No-alarm case: passing a slower car in the adjacent lane (left); it is never in path.
name: pass-adjacent
description: >-
  Passing: the own car at 80 km/h overtakes a car at 50 km/h in the lane to the left, from 60 m ahead until it
  is beside us; no collision warning allowed.
duration_s: 8.0
fps: 30
camera: narrow
seed: 901
trials: 3
own:
  speed_kmh: 80.0
vehicles:
  - gap_m: 60.0
    lane: 1
    speed_kmh: 50.0
    plate: cn-blue
    colour_rgb: [120, 20, 20]
    target: true
detection:
  engine: golden
criteria:
  no_collision_warning: true

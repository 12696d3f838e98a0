# No-alarm case: a slower lead leaves the lane (to the left) while the own car closes on it.
name: cut-out
description: >-
  Cut-out: the own car at 72.4 km/h closes on a car at 50 km/h 40 m ahead (TTC 6.4 s), which changes to the
  left lane from 0.5 s to 3.5 s; no collision warning allowed.
duration_s: 6.0
fps: 30
camera: narrow
seed: 1001
trials: 3
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 40.0
    lane: 0
    speed_kmh: 50.0
    lane_changes:
      - {at_s: 0.5, to_lane: 1, duration_s: 3.0}
    plate: cn-blue
    colour_rgb: [60, 140, 60]
    target: true
detection:
  engine: golden
criteria:
  no_collision_warning: true

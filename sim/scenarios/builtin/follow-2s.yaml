# No-alarm case: steady following at 2 s headway; a good FCW stays quiet.
name: follow-2s
description: >-
  Steady following: both cars at 80 km/h, 44.4 m (2 s) apart, for 8 s; no collision warning allowed.
duration_s: 8.0
fps: 30
camera: narrow
seed: 801
trials: 3
own:
  speed_kmh: 80.0
vehicles:
  - gap_m: 44.4
    lane: 0
    speed_kmh: 80.0
    plate: cn-blue
    colour_rgb: [180, 180, 60]
    target: true
detection:
  engine: golden
criteria:
  no_collision_warning: true
  range_rms_pct: {max: 5.0, within_m: 50.0}
  informational: [range_rms_pct]

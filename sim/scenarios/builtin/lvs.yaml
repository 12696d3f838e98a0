# NHTSA NCAP FCW confirmation test, lead vehicle stopped (fcw-facts.md): alert by TTC 2.1 s, 7 of 7 trials.
name: lvs
description: >-
  LVS, lead vehicle stopped: the own car at 72.4 km/h (45 mph) approaches a stopped car in its lane,
  starting 5.2 s before contact; no braking (FCW only).
duration_s: 6.0
fps: 30
camera: narrow
seed: 101
trials: 7
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 105.0
    lane: 0
    speed_kmh: 0
    plate: cn-blue
    colour_rgb: [190, 30, 35]
    target: true
noise:
  sensor_sigma: 2.0
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.1
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

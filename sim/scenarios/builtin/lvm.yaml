# NHTSA NCAP FCW confirmation test, lead vehicle moving slower (fcw-facts.md): alert by TTC 2.0 s, 7 of 7 trials.
name: lvm
description: >-
  LVM, lead vehicle moving slower: the own car at 72.4 km/h closes on a car at 32.2 km/h (20 mph) in its
  lane, starting 5.2 s before contact; no braking (FCW only).
duration_s: 6.0
fps: 30
camera: narrow
seed: 201
trials: 7
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 58.0
    lane: 0
    speed_kmh: 32.2
    plate: cn-blue
    colour_rgb: [40, 60, 150]
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.0
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

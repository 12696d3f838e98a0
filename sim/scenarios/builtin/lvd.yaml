# NHTSA NCAP FCW confirmation test, lead vehicle decelerating (fcw-facts.md): alert by TTC 2.4 s, 7 of 7 trials.
# The required TTC is range / closing speed at the onset, as the NCAP metric is defined.
name: lvd
description: >-
  LVD, lead vehicle decelerating: both cars at 72.4 km/h, 30 m apart; at 1.5 s the lead brakes at 0.3 g
  (contact about 4.5 s later without braking; FCW only).
duration_s: 7.0
fps: 30
camera: narrow
seed: 301
trials: 7
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 30.0
    lane: 0
    speed_kmh: 72.4
    events:
      - {at_s: 1.5, brake_g: 0.3}
    plate: cn-blue
    colour_rgb: [235, 235, 235]
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.4
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

# The plate-size prior is wrong: the lead carries the NHTSA target's 300 x 150 mm plate, the system assumes the
# Chinese small-car 440 x 140 mm plate. Range and closing speed scale together, so TTC (and the TTC-based
# warning) survives; the range itself is biased and its criterion is reported, not enforced.
name: plate-mismatch
description: >-
  LVS at 72.4 km/h with a 300 x 150 mm NHTSA plate on the lead and the cn-blue (440 x 140 mm) size prior.
duration_s: 6.0
fps: 30
camera: narrow
seed: 1201
trials: 3
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 105.0
    lane: 0
    speed_kmh: 0
    plate: nhtsa
    colour_rgb: [190, 30, 35]
    target: true
detection:
  engine: golden
  plate_prior: cn-blue
criteria:
  collision_warning_by_ttc_s: 2.1
  ttc_error_s: 0.3
  range_rms_pct: {max: 5.0, within_m: 30.0}
  informational: [range_rms_pct]

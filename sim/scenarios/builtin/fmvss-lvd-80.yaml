# FMVSS No. 127 grid (fcw-facts.md): decelerating lead, both at 80 km/h, 40 m headway, lead braking at 0.5 g
# (the hardest corner of the grid); FCW only. The 2.4 s onset requirement is NCAP LVD's, our choice here.
name: fmvss-lvd-80
description: >-
  FMVSS 127 decelerating lead: both at 80 km/h, 40 m apart, the lead brakes at 0.5 g at 1.5 s; no braking.
duration_s: 7.0
fps: 30
camera: narrow
seed: 701
trials: 3
own:
  speed_kmh: 80.0
vehicles:
  - gap_m: 40.0
    lane: 0
    speed_kmh: 80.0
    events:
      - {at_s: 1.5, brake_g: 0.5}
    plate: cn-green
    colour_rgb: [30, 30, 30]
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.4
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

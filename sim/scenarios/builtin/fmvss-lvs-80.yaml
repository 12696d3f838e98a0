# FMVSS No. 127 grid (fcw-facts.md): stopped lead, subject at 80 km/h (the top of the stopped-lead range), run
# starting at TTC 5.4 s; FCW only. The 2.1 s onset requirement is NCAP LVS's, our choice for this grid point.
name: fmvss-lvs-80
description: >-
  FMVSS 127 stopped lead at 80 km/h from 120 m, no braking; collision warning required by TTC 2.1 s.
duration_s: 6.0
fps: 30
camera: narrow
seed: 501
trials: 3
own:
  speed_kmh: 80.0
vehicles:
  - gap_m: 120.0
    lane: 0
    speed_kmh: 0
    plate: cn-blue
    colour_rgb: [200, 200, 205]
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.1
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

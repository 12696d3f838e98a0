# FMVSS No. 127 grid (fcw-facts.md): slower lead at 20 km/h, subject at 60 km/h, run starting at TTC 5.5 s;
# FCW only. The 2.0 s onset requirement is NCAP LVM's, our choice for this grid point.
name: fmvss-lvm-60
description: >-
  FMVSS 127 slower lead: 60 km/h closing on 20 km/h from 61 m, no braking; collision warning by TTC 2.0 s.
duration_s: 6.0
fps: 30
camera: narrow
seed: 601
trials: 3
own:
  speed_kmh: 60.0
vehicles:
  - gap_m: 61.0
    lane: 0
    speed_kmh: 20.0
    plate: cn-yellow
    colour_rgb: [230, 230, 230]
    width_m: 2.3
    height_m: 2.6
    length_m: 8.0
    plate_height_m: 0.7
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.0
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

# FMVSS No. 127 grid (fcw-facts.md): stopped lead, subject at 40 km/h, run starting at TTC 5.5 s, with the
# manual-brake option: the driver brakes 1.0 s after the warning onset. Pass = no contact. The driver's
# deceleration (0.6 g) and the 2.1 s onset requirement (NCAP LVS) are our choices, not taken from the rule.
name: fmvss-lvs-40
description: >-
  FMVSS 127 stopped lead at 40 km/h, manual brake at 0.6 g 1.0 s after the collision warning; must not touch.
duration_s: 8.0
fps: 30
camera: narrow
seed: 401
trials: 3
own:
  speed_kmh: 40.0
  manual_brake: {delay_s: 1.0, decel_g: 0.6}
vehicles:
  - gap_m: 61.0
    lane: 0
    speed_kmh: 0
    plate: cn-blue
    colour_rgb: [90, 90, 95]
    target: true
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.1
  no_contact: true
  range_rms_pct: {max: 5.0, within_m: 30.0}

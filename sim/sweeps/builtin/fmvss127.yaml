# FMVSS No. 127 (49 CFR 571.127) lead-vehicle test grid (shared notes fcw-facts.md, [checked]):
#   stopped lead, subject 10-80 km/h; slower lead at 20 km/h, subject 40-80 km/h; both from TTC 5.0 s;
#   decelerating lead, both at 50 or 80 km/h, headway 12-40 m, lead braking 0.3-0.5 g;
#   manual-brake runs: the driver brakes 1.0 s after the warning onset, pass = no contact.
# Our choices (not the rule's): 10 km/h steps; headways 12, 20, 30, 40 m and 0.3, 0.4, 0.5 g for the
# decelerating lead (the rule allows any value in those ranges); the lead brakes 1.5 s into the run; the
# warning-time criteria are NCAP's (onset TTC >= 2.1 / 2.0 / 2.4 s, the bases' own); the driver's 0.6 g; three
# seeded trials per point. The bases are the built-in FMVSS scenarios, so each point is one of them moved.
name: fmvss127
description: >-
  FMVSS 127 lead-vehicle grid, FCW only: stopped lead at 10-80 km/h and a 20 km/h lead at 40-80 km/h (from
  TTC 5.0 s), a decelerating lead at 50 and 80 km/h (12-40 m, 0.3-0.5 g); plus the stopped lead with the
  driver braking 1.0 s after the warning (pass = no contact).
trials: 3
groups:
  - name: stopped-lead
    base: fmvss-lvs-80
    axes:
      subject_speed_kmh: {from: 10, to: 80, step: 10}
      start_ttc_s: 5.0
  - name: slower-lead
    base: fmvss-lvm-60
    set:
      lead_speed_kmh: 20
    axes:
      subject_speed_kmh: {from: 40, to: 80, step: 10}
      start_ttc_s: 5.0
  - name: decelerating-lead
    base: fmvss-lvd-80
    axes:
      both_speed_kmh: [50, 80]
      headway_m: [12, 20, 30, 40]
      lead_decel_g: [0.3, 0.4, 0.5]
  - name: stopped-lead-manual-brake
    base: fmvss-lvs-40
    axes:
      subject_speed_kmh: {from: 10, to: 80, step: 10}
      start_ttc_s: 5.0
heatmaps:
  - {x: subject_speed_kmh, y: headway_m, facet: lead_decel_g, groups: [decelerating-lead],
     title: "FMVSS 127 decelerating lead: pass rate over subject speed x headway, by lead deceleration (g)"}
  - {x: subject_speed_kmh, y: lead_speed_kmh, facet: group,
     title: "FMVSS 127: pass rate over subject x lead speed, by group"}

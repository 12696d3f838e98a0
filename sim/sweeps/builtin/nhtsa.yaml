# The NHTSA NCAP FCW confirmation tests (fcw-facts.md): LVS, LVM and LVD, 7 trials each, with the built-in
# scenarios' seeds, so trial i here is trial i of `platefcw scenario lvs`.
# Per point: at least 5 of the 7 trials must pass, the pass rule as usually quoted [unverified].
name: nhtsa
description: >-
  NHTSA NCAP FCW confirmation tests: LVS (stopped lead), LVM (32.2 km/h lead), LVD (lead braking at 0.3 g),
  subject at 72.4 km/h, 7 trials each; a test passes with 5 of 7 trials in time.
trials: 7
trials_required: 5
groups:
  - {name: lvs, base: lvs}
  - {name: lvm, base: lvm}
  - {name: lvd, base: lvd}
heatmaps:
  - {x: subject_speed_kmh, y: lead_speed_kmh, facet: group, title: "NHTSA NCAP FCW tests: pass rate"}

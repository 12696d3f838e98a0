# The no-alarm set: cases where a good FCW stays quiet (each base's own criterion: no collision warning).
# Trials per point and seeds are the built-in scenarios' own.
name: no-alarm
description: >-
  No-alarm cases: steady 2 s following, passing a car in the next lane, a lead cutting out, driving between two
  parked cars (FMVSS 127 false activation); no collision warning allowed.
groups:
  - {name: follow-2s, base: follow-2s}
  - {name: pass-adjacent, base: pass-adjacent}
  - {name: cut-out, base: cut-out}
  - {name: parked-cars, base: parked-cars}
heatmaps:
  - {x: subject_speed_kmh, y: lead_speed_kmh, facet: group, title: "no-alarm set: pass rate"}

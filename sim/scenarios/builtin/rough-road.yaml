# Road roughness pitches the camera: the flat-road baseline (flatroad.py) reads range from the image row of
# the road contact, which the pitch moves; the plate pose does not need the road. summary.json's
# range_rms_pct puts both side by side.
name: rough-road
description: >-
  LVS at 72.4 km/h on a rough road: camera pitch vibration 0.4 deg RMS (1.5 Hz body mode) plus a 0.2 deg
  sine at 3 Hz; plate pose against the classic flat-road range.
duration_s: 6.0
fps: 30
camera: narrow
seed: 1301
trials: 3
own:
  speed_kmh: 72.4
vehicles:
  - gap_m: 105.0
    lane: 0
    speed_kmh: 0
    plate: cn-blue
    colour_rgb: [190, 30, 35]
    target: true
pitch:
  amplitude_deg: 0.2
  frequency_hz: 3.0
  rough_rms_deg: 0.4
  rough_resonance_hz: 1.5
  rough_damping: 0.3
detection:
  engine: golden
criteria:
  collision_warning_by_ttc_s: 2.1
  range_rms_pct: {max: 5.0, within_m: 30.0}
  ttc_error_s: 0.3

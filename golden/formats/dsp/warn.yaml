# warn: warning models and state machine (golden/fixed/warn_q.py, firmware/src/warn.c).
q_formats:
- name: warn_param
  type: s32
  frac_bits: 16
  unit: SI
  meaning: model parameters (m, s, m/s, m/s^2, gains)
- name: warn_metric
  type: s32
  frac_bits: 16
  unit: metric's
  meaning: metric values and rule thresholds (s, 1, g, m)
- name: warn_speed
  type: s32
  frac_bits: 16
  unit: m/s
  meaning: own speed (clamped to [0, 2^24] = 256 m/s)
- name: warn_yaw_rate
  type: s32
  frac_bits: 24
  unit: rad/s
  meaning: own yaw rate
- name: warn_accel
  type: s32
  frac_bits: 16
  unit: m/s^2
  meaning: own acceleration
enums:
- name: warn_level
  meaning: warning level (golden.warn.state.WarnLevel)
  values:
  - name: none
    value: 0
    meaning: no warning
  - name: preliminary
    value: 1
    meaning: preliminary warning
  - name: collision
    value: 2
    meaning: collision warning
  - name: fault
    value: 3
    meaning: the system cannot warn
- name: warn_reason
  meaning: 'why the level is what it is: a metric (golden.warn.config.Metric, same values) or a fault cause (golden.warn.state.Reason)'
  values:
  - name: none
    value: 0
    meaning: no rule fired
  - name: ttc
    value: 1
    meaning: metric ttc
  - name: ttc_range
    value: 2
    meaning: metric ttc_range
  - name: ttc_scale
    value: 3
    meaning: metric ttc_scale
  - name: ettc
    value: 4
    meaning: metric ettc
  - name: berkeley_w
    value: 5
    meaning: metric berkeley_w
  - name: iso_decel_g
    value: 6
    meaning: metric iso_decel_g
  - name: mazda_margin_m
    value: 7
    meaning: metric mazda_margin_m
  - name: honda_margin_m
    value: 8
    meaning: metric honda_margin_m
  - name: no_frames
    value: 16
    meaning: no camera frame for fault.frame_timeout
  - name: frozen_frames
    value: 17
    meaning: consecutive frozen frames
  - name: implausible
    value: 18
    meaning: consecutive implausible measurements
- name: warn_braking_model
  meaning: braking distance behind the Berkeley danger index
  values:
  - name: honda
    value: 0
    meaning: Honda braking distance
  - name: mazda
    value: 1
    meaning: Mazda braking distance
- name: warn_status
  meaning: return status of the pfcw_warn_* calls
  values:
  - name: ok
    value: 0
    meaning: output written
  - name: null_arg
    value: 1
    meaning: 'a required pointer was NULL: nothing changed'
  - name: bad_config
    value: 2
    meaning: 'a configuration value is outside its stated range: nothing changed'
  - name: time_not_increasing
    value: 3
    meaning: 'the tick time is not after the previous tick: nothing changed'
  - name: too_many_tracks
    value: 4
    meaning: 'more tracks than TRACK_MAX_TRACKS: nothing written'
dsp_constants:
- name: WARN_MAX_RULES
  value: 4
  meaning: rules per warning level
- name: WARN_NUM_METRICS
  value: 8
  meaning: metrics 1..8 (warn_reason values)
- name: WARN_METRIC_INF
  value: 2147483647
  meaning: 'warn_metric: +-this stands for +-inf (a metric beyond it is clamped there)'
- name: WARN_SPEED_LIMIT
  value: 16777216
  meaning: 'warn_speed: speeds (own, lead, closing) are clamped to +-this (256 m/s)'
- name: WARN_RANGE_LIMIT
  value: 268435456
  meaning: 'track_pos: ranges in the warning models are clamped to this (4096 m)'
- name: WARN_ACCEL_LIMIT
  value: 16777216
  meaning: 'warn_accel: accelerations (own, relative) are clamped to +-this (256 m/s^2)'
- name: WARN_PARAM_LIMIT
  value: 16777216
  meaning: 'warn_param: the largest parameter value accepted (256 in SI units)'
- name: WARN_DIVISOR_MIN
  value: 4096
  meaning: 'warn_param: the smallest deceleration (and g) accepted (1/16 m/s^2), which bounds every quotient'
- name: WARN_DT_LIMIT_BITS
  value: 36
  meaning: the range-jump test clamps the time since the last frame to 2^this us (19 h)
- name: WARN_DECEL_INF_BITS
  value: 40
  meaning: 'track_accel: a required deceleration at or beyond 2^this (2^24 m/s^2) is infinite'
- name: WARN_COUNT_LIMIT
  value: 1073741824
  meaning: frozen and implausible frame counters stop at this
messages:
- name: warn_output
  meaning: the warning stage's output per tick (pfcw_warn_output_t; golden WarnOutput), what the HMI encoder reads
  bytes: 88
  fields:
  - name: time_us
    offset: 0
    type: s64
    meaning: tick time (us)
  - name: level
    offset: 8
    type: u32
    meaning: warn_level
  - name: reason
    offset: 12
    type: u32
    meaning: warn_reason
  - name: held
    offset: 16
    type: u32
    meaning: 1 = the level is kept only by its minimum hold time
  - name: track_id
    offset: 20
    type: u32
    meaning: 0 = no track considered
  - name: in_path
    offset: 24
    type: u32
    meaning: 1 = the track is in the own path
  - name: ttc_valid
    offset: 28
    type: u32
    meaning: 1 = ttc_s is a valid TTC
  - name: ttc_s
    offset: 32
    type: s32
    meaning: best TTC, ttc_time; PFCW_TTC_TIME_INF when not valid
  - name: range_m
    offset: 36
    type: s32
    meaning: track range |x|, track_pos; PFCW_WARN_METRIC_INF without a track
  - name: closing_speed_mps
    offset: 40
    type: s32
    meaning: track closing speed, track_speed; 0 without a track
  - name: metrics_valid
    offset: 44
    type: u32
    meaning: 1 = the metrics were evaluated (else they are 0 and no rule was tested)
  - name: metric_ttc
    offset: 48
    type: s32
    meaning: confident ttc, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_ttc_range
    offset: 52
    type: s32
    meaning: confident ttc_range, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_ttc_scale
    offset: 56
    type: s32
    meaning: confident ttc_scale, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_ettc
    offset: 60
    type: s32
    meaning: confident ettc, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_berkeley_w
    offset: 64
    type: s32
    meaning: confident berkeley_w, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_iso_decel_g
    offset: 68
    type: s32
    meaning: confident iso_decel_g, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_mazda_margin_m
    offset: 72
    type: s32
    meaning: confident mazda_margin_m, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: metric_honda_margin_m
    offset: 76
    type: s32
    meaning: confident honda_margin_m, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf)
  - name: flags
    offset: 80
    type: u32
    meaning: fx_status sticky flags raised while computing
  - name: reserved
    offset: 84
    type: u32
    meaning: '0'
- name: warn_own_motion
  meaning: own motion from CAN (pfcw_own_motion_t; golden OwnMotion)
  bytes: 12
  fields:
  - name: speed_mps
    offset: 0
    type: s32
    meaning: own speed, warn_speed (>= 0)
  - name: yaw_rate_rps
    offset: 4
    type: s32
    meaning: yaw rate (> 0 turning left), warn_yaw_rate
  - name: accel_mps2
    offset: 8
    type: s32
    meaning: longitudinal acceleration, warn_accel
- name: warn_health
  meaning: camera health (pfcw_camera_health_t; golden CameraHealth)
  bytes: 12
  fields:
  - name: frame_received
    offset: 0
    type: u32
    meaning: 1 = a new camera frame arrived since the last update
  - name: frame_frozen
    offset: 4
    type: u32
    meaning: 1 = that frame is identical to its predecessor
  - name: measurement_plausible
    offset: 8
    type: u32
    meaning: 1 = the caller's own plausibility verdict on the frame's measurements
- name: warn_config
  meaning: warning parameters in fixed point (pfcw_warn_config_t; golden WarnConfig)
  bytes: 252
  fields:
  - name: mazda_a1_mps2
    offset: 0
    type: s32
    meaning: Mazda a1_mps2, warn_param
  - name: mazda_a2_mps2
    offset: 4
    type: s32
    meaning: Mazda a2_mps2, warn_param
  - name: mazda_tau1_s
    offset: 8
    type: s32
    meaning: Mazda tau1_s, warn_param
  - name: mazda_tau2_s
    offset: 12
    type: s32
    meaning: Mazda tau2_s, warn_param
  - name: mazda_d0_m
    offset: 16
    type: s32
    meaning: Mazda d0_m, warn_param
  - name: honda_warn_gain_s
    offset: 20
    type: s32
    meaning: Honda warn_gain_s, warn_param
  - name: honda_warn_offset_m
    offset: 24
    type: s32
    meaning: Honda warn_offset_m, warn_param
  - name: honda_tau1_s
    offset: 28
    type: s32
    meaning: Honda tau1_s, warn_param
  - name: honda_tau2_s
    offset: 32
    type: s32
    meaning: Honda tau2_s, warn_param
  - name: honda_a1_mps2
    offset: 36
    type: s32
    meaning: Honda a1_mps2, warn_param
  - name: honda_a2_mps2
    offset: 40
    type: s32
    meaning: Honda a2_mps2, warn_param
  - name: berkeley_a_mps2
    offset: 44
    type: s32
    meaning: Berkeley a_mps2, warn_param
  - name: berkeley_tau_s
    offset: 48
    type: s32
    meaning: Berkeley tau_s, warn_param
  - name: berkeley_d0_m
    offset: 52
    type: s32
    meaning: Berkeley d0_m, warn_param
  - name: berkeley_braking_model
    offset: 56
    type: u32
    meaning: warn_braking_model
  - name: iso_reaction_time_s
    offset: 60
    type: s32
    meaning: ISO reaction time, warn_param
  - name: g_mps2
    offset: 64
    type: s32
    meaning: standard gravity (golden.warn.config.G_MPS2), warn_param
  - name: confidence_sigmas
    offset: 68
    type: s32
    meaning: k of the confidence bounds, warn_param
  - name: confidence_max_ttc_sigma_s
    offset: 72
    type: s32
    meaning: largest TTC sigma a rule may fire on, ttc_time
  - name: confidence_min_track_age_us
    offset: 76
    type: s32
    meaning: no rule on a younger track (us)
  - name: in_path_lane_half_width_m
    offset: 80
    type: s32
    meaning: warn_param
  - name: in_path_min_speed_mps
    offset: 84
    type: s32
    meaning: warn_param
  - name: preliminary_n_rules
    offset: 88
    type: u32
    meaning: rules of the preliminary level in use (<= WARN_MAX_RULES)
  - name: preliminary_hold_us
    offset: 92
    type: s32
    meaning: preliminary minimum hold (us)
  - name: preliminary_rule0_metric
    offset: 96
    type: u32
    meaning: 'preliminary rule 0: warn_reason (a metric)'
  - name: preliminary_rule0_enter
    offset: 100
    type: s32
    meaning: 'preliminary rule 0: fires beyond this, warn_metric'
  - name: preliminary_rule0_leave
    offset: 104
    type: s32
    meaning: 'preliminary rule 0: lets go beyond this, warn_metric'
  - name: preliminary_rule1_metric
    offset: 108
    type: u32
    meaning: 'preliminary rule 1: warn_reason (a metric)'
  - name: preliminary_rule1_enter
    offset: 112
    type: s32
    meaning: 'preliminary rule 1: fires beyond this, warn_metric'
  - name: preliminary_rule1_leave
    offset: 116
    type: s32
    meaning: 'preliminary rule 1: lets go beyond this, warn_metric'
  - name: preliminary_rule2_metric
    offset: 120
    type: u32
    meaning: 'preliminary rule 2: warn_reason (a metric)'
  - name: preliminary_rule2_enter
    offset: 124
    type: s32
    meaning: 'preliminary rule 2: fires beyond this, warn_metric'
  - name: preliminary_rule2_leave
    offset: 128
    type: s32
    meaning: 'preliminary rule 2: lets go beyond this, warn_metric'
  - name: preliminary_rule3_metric
    offset: 132
    type: u32
    meaning: 'preliminary rule 3: warn_reason (a metric)'
  - name: preliminary_rule3_enter
    offset: 136
    type: s32
    meaning: 'preliminary rule 3: fires beyond this, warn_metric'
  - name: preliminary_rule3_leave
    offset: 140
    type: s32
    meaning: 'preliminary rule 3: lets go beyond this, warn_metric'
  - name: collision_n_rules
    offset: 144
    type: u32
    meaning: rules of the collision level in use (<= WARN_MAX_RULES)
  - name: collision_hold_us
    offset: 148
    type: s32
    meaning: collision minimum hold (us)
  - name: collision_rule0_metric
    offset: 152
    type: u32
    meaning: 'collision rule 0: warn_reason (a metric)'
  - name: collision_rule0_enter
    offset: 156
    type: s32
    meaning: 'collision rule 0: fires beyond this, warn_metric'
  - name: collision_rule0_leave
    offset: 160
    type: s32
    meaning: 'collision rule 0: lets go beyond this, warn_metric'
  - name: collision_rule1_metric
    offset: 164
    type: u32
    meaning: 'collision rule 1: warn_reason (a metric)'
  - name: collision_rule1_enter
    offset: 168
    type: s32
    meaning: 'collision rule 1: fires beyond this, warn_metric'
  - name: collision_rule1_leave
    offset: 172
    type: s32
    meaning: 'collision rule 1: lets go beyond this, warn_metric'
  - name: collision_rule2_metric
    offset: 176
    type: u32
    meaning: 'collision rule 2: warn_reason (a metric)'
  - name: collision_rule2_enter
    offset: 180
    type: s32
    meaning: 'collision rule 2: fires beyond this, warn_metric'
  - name: collision_rule2_leave
    offset: 184
    type: s32
    meaning: 'collision rule 2: lets go beyond this, warn_metric'
  - name: collision_rule3_metric
    offset: 188
    type: u32
    meaning: 'collision rule 3: warn_reason (a metric)'
  - name: collision_rule3_enter
    offset: 192
    type: s32
    meaning: 'collision rule 3: fires beyond this, warn_metric'
  - name: collision_rule3_leave
    offset: 196
    type: s32
    meaning: 'collision rule 3: lets go beyond this, warn_metric'
  - name: fault_frame_timeout_us
    offset: 200
    type: s32
    meaning: FAULT when no frame for this long (us)
  - name: fault_frozen_frames
    offset: 204
    type: u32
    meaning: FAULT after this many frozen frames
  - name: fault_implausible_frames
    offset: 208
    type: u32
    meaning: FAULT after this many implausible frames
  - name: fault_recovery_us
    offset: 212
    type: s32
    meaning: leave FAULT after this long without a fault sign (us)
  - name: fault_max_range_rate_mps
    offset: 216
    type: s32
    meaning: warn_param
  - name: fault_range_jump_margin_m
    offset: 220
    type: s32
    meaning: warn_param
  - name: fault_range_jump_rel
    offset: 224
    type: s32
    meaning: warn_param
  - name: operating_min_speed_mps
    offset: 228
    type: s32
    meaning: warn_param
  - name: operating_max_speed_mps
    offset: 232
    type: s32
    meaning: warn_param
  - name: ttc_max_ttc_s
    offset: 236
    type: s32
    meaning: 'TTC: longer TTCs are NO_CLOSING, ttc_time; (0, TTC_MAX_TTC_LIMIT_S]'
  - name: ttc_accel_significance_sigma
    offset: 240
    type: s32
    meaning: 'TTC: ttc_gain'
  - name: ttc_use_range
    offset: 244
    type: u32
    meaning: 'TTC: 1 = fuse the range TTC'
  - name: ttc_use_scale
    offset: 248
    type: u32
    meaning: 'TTC: 1 = fuse the scale TTC and use the constant-acceleration scale filter'

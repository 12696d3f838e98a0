# ttc: time to collision three ways and their combination (golden/fixed/ttc_q.py, firmware/src/ttc.c).
q_formats:
- name: ttc_time
  type: s32
  frac_bits: 16
  unit: s
  meaning: TTCs and their sigmas
- name: ttc_rate
  type: s32
  frac_bits: 24
  unit: 1/s, 1/s^2
  meaning: closing rates (1/TTC), relative acceleration over range, their sigmas; clamped to +-2^30 (64/s)
- name: ttc_gain
  type: s32
  frac_bits: 16
  unit: '1'
  meaning: dimensionless factors (sigmas multipliers)
- name: ttc_ratio
  type: s32
  frac_bits: 30
  unit: '1'
  meaning: weights and correlation coefficients in [-1, 1]
enums:
- name: ttc_status
  meaning: status of one TTC estimate (golden.ttc.TtcStatus)
  values:
  - name: ok
    value: 0
    meaning: valid TTC
  - name: no_closing
    value: 1
    meaning: 'not approaching (closing rate <= 1 / max_ttc_s): TTC infinite'
  - name: no_collision
    value: 2
    meaning: approaching, but the relative deceleration ends the approach first (enhanced only)
  - name: too_few_samples
    value: 3
    meaning: no usable measurement of the rate (no scale filter, or a source switched off)
  - name: bad_input
    value: 4
    meaning: non-positive range
- name: ttc_call
  meaning: return status of the pfcw_ttc_* calls
  values:
  - name: ok
    value: 0
    meaning: result written
  - name: null_arg
    value: 1
    meaning: 'a pointer argument was NULL: nothing written'
  - name: bad_config
    value: 2
    meaning: 'a configuration value is outside its stated range: nothing written'
dsp_constants:
- name: TTC_TIME_INF
  value: 2147483647
  meaning: ttc_time placeholder of an infinite / not valid TTC or sigma (the status says which)
- name: TTC_RATE_LIMIT
  value: 1073741824
  meaning: 'ttc_rate: rates, accelerations and sigmas are clamped to +-this (64 1/s), so every product fits int64'
- name: TTC_VAR_LIMIT
  value: 67108864
  meaning: 'track_var: the range TTC clamps its variance inputs to this (2^10 m^2)'
- name: TTC_MAX_TTC_LIMIT_S
  value: 64
  meaning: largest max_ttc_s accepted (s)
- name: TTC_MIN_RANGE_UM
  value: 100000
  meaning: 'ranges at or below this (um) give bad_input for the scale and enhanced TTC (golden.ttc: 0.1 m)'
messages:
- name: ttc_result
  meaning: every TTC estimate of one track and the combined one (pfcw_ttc_result_t; golden TtcResult)
  bytes: 152
  fields:
  - name: range_status
    offset: 0
    type: s32
    meaning: '(a) range / closing speed: ttc_status'
  - name: range_value_s
    offset: 4
    type: s32
    meaning: '(a) range / closing speed: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok'
  - name: range_sigma_s
    offset: 8
    type: s32
    meaning: '(a) range / closing speed: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok'
  - name: range_rate_hz
    offset: 12
    type: s32
    meaning: '(a) range / closing speed: closing rate, ttc_rate (0 without a rate)'
  - name: range_rate_sigma_hz
    offset: 16
    type: s32
    meaning: '(a) range / closing speed: its 1-sigma, ttc_rate (only meaningful with has_rate)'
  - name: range_has_rate
    offset: 20
    type: u32
    meaning: '(a) range / closing speed: 1 = the rate is a measurement usable for fusion (ok or no_closing)'
  - name: scale_status
    offset: 24
    type: s32
    meaning: '(b) scale change, referred to the body origin: ttc_status'
  - name: scale_value_s
    offset: 28
    type: s32
    meaning: '(b) scale change, referred to the body origin: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok'
  - name: scale_sigma_s
    offset: 32
    type: s32
    meaning: '(b) scale change, referred to the body origin: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok'
  - name: scale_rate_hz
    offset: 36
    type: s32
    meaning: '(b) scale change, referred to the body origin: closing rate, ttc_rate (0 without a rate)'
  - name: scale_rate_sigma_hz
    offset: 40
    type: s32
    meaning: '(b) scale change, referred to the body origin: its 1-sigma, ttc_rate (only meaningful with has_rate)'
  - name: scale_has_rate
    offset: 44
    type: u32
    meaning: '(b) scale change, referred to the body origin: 1 = the rate is a measurement usable for fusion (ok or no_closing)'
  - name: fused_status
    offset: 48
    type: s32
    meaning: '(a) and (b) fused: ttc_status'
  - name: fused_value_s
    offset: 52
    type: s32
    meaning: '(a) and (b) fused: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok'
  - name: fused_sigma_s
    offset: 56
    type: s32
    meaning: '(a) and (b) fused: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok'
  - name: fused_rate_hz
    offset: 60
    type: s32
    meaning: '(a) and (b) fused: closing rate, ttc_rate (0 without a rate)'
  - name: fused_rate_sigma_hz
    offset: 64
    type: s32
    meaning: '(a) and (b) fused: its 1-sigma, ttc_rate (only meaningful with has_rate)'
  - name: fused_has_rate
    offset: 68
    type: u32
    meaning: '(a) and (b) fused: 1 = the rate is a measurement usable for fusion (ok or no_closing)'
  - name: enhanced_status
    offset: 72
    type: s32
    meaning: '(c) enhanced TTC: ttc_status'
  - name: enhanced_value_s
    offset: 76
    type: s32
    meaning: '(c) enhanced TTC: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok'
  - name: enhanced_sigma_s
    offset: 80
    type: s32
    meaning: '(c) enhanced TTC: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok'
  - name: enhanced_rate_hz
    offset: 84
    type: s32
    meaning: '(c) enhanced TTC: closing rate, ttc_rate (0 without a rate)'
  - name: enhanced_rate_sigma_hz
    offset: 88
    type: s32
    meaning: '(c) enhanced TTC: its 1-sigma, ttc_rate (only meaningful with has_rate)'
  - name: enhanced_has_rate
    offset: 92
    type: u32
    meaning: '(c) enhanced TTC: 1 = the rate is a measurement usable for fusion (ok or no_closing)'
  - name: best_status
    offset: 96
    type: s32
    meaning: 'the combination rule''s choice: ttc_status'
  - name: best_value_s
    offset: 100
    type: s32
    meaning: 'the combination rule''s choice: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok'
  - name: best_sigma_s
    offset: 104
    type: s32
    meaning: 'the combination rule''s choice: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok'
  - name: best_rate_hz
    offset: 108
    type: s32
    meaning: 'the combination rule''s choice: closing rate, ttc_rate (0 without a rate)'
  - name: best_rate_sigma_hz
    offset: 112
    type: s32
    meaning: 'the combination rule''s choice: its 1-sigma, ttc_rate (only meaningful with has_rate)'
  - name: best_has_rate
    offset: 116
    type: u32
    meaning: 'the combination rule''s choice: 1 = the rate is a measurement usable for fusion (ok or no_closing)'
  - name: accel_significant
    offset: 120
    type: u32
    meaning: 1 = |A| > accel_significance_sigma x its sigma
  - name: accel_known
    offset: 124
    type: u32
    meaning: 1 = accel_over_range and its sigma are estimates (else 0 and unknown)
  - name: accel_over_range_hz2
    offset: 128
    type: s32
    meaning: A = closing acceleration / range, ttc_rate (1/s^2)
  - name: accel_over_range_sigma_hz2
    offset: 132
    type: s32
    meaning: its 1-sigma, ttc_rate
  - name: closing_rate_known
    offset: 136
    type: u32
    meaning: 1 = closing_rate_hz and its sigma are estimates
  - name: closing_rate_hz
    offset: 140
    type: s32
    meaning: closing speed / range of the model best uses, ttc_rate
  - name: closing_rate_sigma_hz
    offset: 144
    type: s32
    meaning: its 1-sigma, ttc_rate
  - name: flags
    offset: 148
    type: u32
    meaning: fx_status sticky flags raised while computing
- name: ttc_config
  meaning: TTC parameters in fixed point (pfcw_ttc_config_t; golden TtcConfig)
  bytes: 16
  fields:
  - name: max_ttc_s
    offset: 0
    type: s32
    meaning: longer TTCs are NO_CLOSING, ttc_time; (0, TTC_MAX_TTC_LIMIT_S]
  - name: accel_significance_sigma
    offset: 4
    type: s32
    meaning: ttc_gain
  - name: use_range
    offset: 8
    type: u32
    meaning: 1 = fuse the range TTC
  - name: use_scale
    offset: 12
    type: u32
    meaning: 1 = fuse the scale TTC and use the constant-acceleration scale filter

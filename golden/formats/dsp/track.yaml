# track: the plate tracker: measurements in, track states out (golden/fixed/track_q.py, firmware/src/track.c).
q_formats:
- name: track_pos
  type: s32
  frac_bits: 16
  unit: m
  meaning: body-frame positions (+-32 km)
- name: track_speed
  type: s32
  frac_bits: 16
  unit: m/s
  meaning: body-frame speeds
- name: track_accel
  type: s32
  frac_bits: 16
  unit: m/s^2
  meaning: body-frame accelerations
- name: track_var
  type: s32
  frac_bits: 16
  unit: SI^2
  meaning: variances and covariances of the position, speed and acceleration states (m^2, m^2/s^2, m^2/s, m^2/s^4); at most 2^14 on the TTC's input
- name: track_angle
  type: s32
  frac_bits: 24
  unit: rad, rad/s
  meaning: relative yaw and yaw rate
- name: track_angle_var
  type: s32
  frac_bits: 24
  unit: rad^2
  meaning: yaw variance
- name: track_score
  type: s32
  frac_bits: 16
  unit: nat
  meaning: IPPE hypothesis log-likelihood ratio
- name: track_px
  type: s32
  frac_bits: 16
  unit: px
  meaning: image widths and their noise
- name: track_rate
  type: s32
  frac_bits: 24
  unit: 1/s, 1/s^2
  meaning: scale filters' closing rate and closing acceleration over depth
- name: track_rate_var
  type: s32
  frac_bits: 28
  unit: 1/s^2, 1/s^3, 1/s^4
  meaning: their variances and covariance (saturate at 8)
- name: track_cov
  type: s32
  frac_bits: 20
  unit: SI^2
  meaning: the filters' own covariances (position, speed, acceleration; scale filters in scaled depth m)
- name: track_yaw_cov
  type: s32
  frac_bits: 28
  unit: rad^2, rad^2/s, rad^2/s^2
  meaning: the yaw filters' covariances
- name: track_ratio
  type: s32
  frac_bits: 30
  unit: '1'
  meaning: rotation entries, unit vectors, relative noise, forgetting factor
- name: track_gain
  type: s32
  frac_bits: 16
  unit: 1 or SI
  meaning: dimensionless gains, chi^2 values, process noise densities
- name: track_dt
  type: s32
  frac_bits: 30
  unit: s
  meaning: frame interval (< 2 s)
- name: track_noise
  type: s32
  frac_bits: 16
  unit: px^2, frames
  meaning: 'learnt width noise: weighted sum of px^2 samples and its weight'
messages:
- name: track_state
  meaning: one track after a frame (pfcw_track_state_t; golden TrackState minus the width history)
  bytes: 144
  fields:
  - name: time_us
    offset: 0
    type: s64
    meaning: frame time (us)
  - name: age_us
    offset: 8
    type: s64
    meaning: time since the track's first measurement (us)
  - name: track_id
    offset: 16
    type: u32
    meaning: 1, 2, ...; never reused
  - name: confirmed
    offset: 20
    type: u32
    meaning: 1 = confirmed (M of N)
  - name: measured
    offset: 24
    type: u32
    meaning: 1 = a measurement updated the track in this frame
  - name: key
    offset: 28
    type: u32
    meaning: plate key id (0 = unknown)
  - name: age_frames
    offset: 32
    type: u32
    meaning: frames since birth, birth frame = 1
  - name: hits
    offset: 36
    type: u32
    meaning: frames with a measurement
  - name: misses
    offset: 40
    type: u32
    meaning: consecutive missed frames
  - name: has_scale
    offset: 44
    type: u32
    meaning: 1 = the scale-filter fields are valid
  - name: x_m
    offset: 48
    type: s32
    meaning: body x, the gap ahead, track_pos
  - name: y_m
    offset: 52
    type: s32
    meaning: body y (> 0 left), track_pos
  - name: z_m
    offset: 56
    type: s32
    meaning: body z, track_pos
  - name: vx_mps
    offset: 60
    type: s32
    meaning: dx/dt, track_speed
  - name: ax_mps2
    offset: 64
    type: s32
    meaning: d2x/dt2, track_accel
  - name: vy_mps
    offset: 68
    type: s32
    meaning: dy/dt, track_speed
  - name: yaw_rad
    offset: 72
    type: s32
    meaning: lead's relative yaw, track_angle
  - name: yaw_rate_rps
    offset: 76
    type: s32
    meaning: its rate, track_angle
  - name: var_x
    offset: 80
    type: s32
    meaning: variance of x incl. the range bias budget, track_var (m^2)
  - name: var_vx
    offset: 84
    type: s32
    meaning: variance of vx, track_var (m^2/s^2)
  - name: cov_x_vx
    offset: 88
    type: s32
    meaning: covariance x-vx, track_var (m^2/s)
  - name: var_ax
    offset: 92
    type: s32
    meaning: variance of ax, track_var (m^2/s^4)
  - name: var_y
    offset: 96
    type: s32
    meaning: variance of y, track_var (m^2)
  - name: var_yaw
    offset: 100
    type: s32
    meaning: variance of yaw, track_angle_var (rad^2)
  - name: yaw_score
    offset: 104
    type: s32
    meaning: IPPE ambiguity evidence for the reported yaw, track_score (nats)
  - name: camera_x_m
    offset: 108
    type: s32
    meaning: body x of the camera that measured the widths, track_pos
  - name: width_noise_px
    offset: 112
    type: s32
    meaning: learnt width noise, track_px
  - name: scale_rate_hz
    offset: 116
    type: s32
    meaning: 'constant-velocity scale filter: closing rate to the camera, track_rate'
  - name: var_scale_rate
    offset: 120
    type: s32
    meaning: its variance, track_rate_var
  - name: scale_ca_rate_hz
    offset: 124
    type: s32
    meaning: 'constant-acceleration scale filter: closing rate, track_rate'
  - name: var_scale_ca_rate
    offset: 128
    type: s32
    meaning: its variance, track_rate_var
  - name: scale_accel_hz2
    offset: 132
    type: s32
    meaning: closing acceleration over camera depth (1/s^2), track_rate
  - name: var_scale_accel
    offset: 136
    type: s32
    meaning: its variance, track_rate_var
  - name: cov_scale_ca_rate_accel
    offset: 140
    type: s32
    meaning: covariance of the two, track_rate_var
- name: track_meas
  meaning: one plate measurement (pfcw_plate_meas_t; golden PlateMeasurement)
  bytes: 52
  fields:
  - name: key
    offset: 0
    type: u32
    meaning: plate key id, 0 = unknown
  - name: n_cand
    offset: 4
    type: u32
    meaning: 'IPPE candidates: 1 or 2 (cand1 unused with 1)'
  - name: width_px
    offset: 8
    type: s32
    meaning: image width of the plate, track_px (> 0)
  - name: cand0_tx_m
    offset: 12
    type: s32
    meaning: 'candidate 0: plate centre in the camera frame, x, track_pos'
  - name: cand0_ty_m
    offset: 16
    type: s32
    meaning: 'candidate 0: y, track_pos'
  - name: cand0_tz_m
    offset: 20
    type: s32
    meaning: 'candidate 0: z (depth, > 0), track_pos'
  - name: cand0_yaw_rad
    offset: 24
    type: s32
    meaning: 'candidate 0: the lead''s yaw in the body frame, folded to [-pi/2, pi/2), track_angle'
  - name: cand0_reproj_px
    offset: 28
    type: s32
    meaning: 'candidate 0: RMS reprojection error, track_px (>= 0)'
  - name: cand1_tx_m
    offset: 32
    type: s32
    meaning: 'candidate 1: plate centre in the camera frame, x, track_pos'
  - name: cand1_ty_m
    offset: 36
    type: s32
    meaning: 'candidate 1: y, track_pos'
  - name: cand1_tz_m
    offset: 40
    type: s32
    meaning: 'candidate 1: z (depth, > 0), track_pos'
  - name: cand1_yaw_rad
    offset: 44
    type: s32
    meaning: 'candidate 1: the lead''s yaw in the body frame, folded to [-pi/2, pi/2), track_angle'
  - name: cand1_reproj_px
    offset: 48
    type: s32
    meaning: 'candidate 1: RMS reprojection error, track_px (>= 0)'
- name: track_config
  meaning: tracker parameters and the camera (pfcw_track_config_t; golden TrackerConfig + Camera)
  bytes: 188
  fields:
  - name: range_sigma_rel_at_ref
    offset: 0
    type: s32
    meaning: golden TrackerConfig.range_sigma_rel_at_ref, track_ratio
  - name: ref_range_m
    offset: 4
    type: s32
    meaning: golden TrackerConfig.ref_range_m, track_pos
  - name: range_sigma_min_m
    offset: 8
    type: s32
    meaning: golden TrackerConfig.range_sigma_min_m, track_pos
  - name: range_bias_sigmas
    offset: 12
    type: s32
    meaning: golden TrackerConfig.range_bias_sigmas, track_gain
  - name: bearing_sigma_rad
    offset: 16
    type: s32
    meaning: golden TrackerConfig.bearing_sigma_rad, track_angle
  - name: yaw_sigma_rad
    offset: 20
    type: s32
    meaning: golden TrackerConfig.yaw_sigma_rad, track_angle
  - name: yaw_ref_range_m
    offset: 24
    type: s32
    meaning: golden TrackerConfig.yaw_ref_range_m, track_pos
  - name: reproj_sigma_px
    offset: 28
    type: s32
    meaning: golden TrackerConfig.reproj_sigma_px, track_px
  - name: jerk_psd
    offset: 32
    type: s32
    meaning: golden TrackerConfig.jerk_psd, track_gain (m^2/s^5)
  - name: lateral_accel_psd
    offset: 36
    type: s32
    meaning: golden TrackerConfig.lateral_accel_psd, track_gain (m^2/s^3)
  - name: height_rate_psd
    offset: 40
    type: s32
    meaning: golden TrackerConfig.height_rate_psd, track_gain (m^2/s)
  - name: yaw_accel_psd
    offset: 44
    type: s32
    meaning: golden TrackerConfig.yaw_accel_psd, track_angle (rad^2/s^3)
  - name: init_speed_sigma_mps
    offset: 48
    type: s32
    meaning: golden TrackerConfig.init_speed_sigma_mps, track_speed
  - name: init_accel_sigma_mps2
    offset: 52
    type: s32
    meaning: golden TrackerConfig.init_accel_sigma_mps2, track_accel
  - name: init_lateral_speed_sigma_mps
    offset: 56
    type: s32
    meaning: golden TrackerConfig.init_lateral_speed_sigma_mps, track_speed
  - name: init_yaw_rate_sigma_rps
    offset: 60
    type: s32
    meaning: golden TrackerConfig.init_yaw_rate_sigma_rps, track_angle
  - name: gate_chi2
    offset: 64
    type: s32
    meaning: golden TrackerConfig.gate_chi2, track_gain
  - name: confirm_hits
    offset: 68
    type: u32
    meaning: golden TrackerConfig.confirm_hits, M
  - name: confirm_window
    offset: 72
    type: u32
    meaning: golden TrackerConfig.confirm_window, N
  - name: max_misses
    offset: 76
    type: u32
    meaning: golden TrackerConfig.max_misses, K
  - name: view_margin_px
    offset: 80
    type: s32
    meaning: golden TrackerConfig.view_margin_px, track_px
  - name: width_sigma_px
    offset: 84
    type: s32
    meaning: golden TrackerConfig.width_sigma_px, track_px
  - name: width_noise_prior_frames
    offset: 88
    type: u32
    meaning: golden TrackerConfig.width_noise_prior_frames, frames
  - name: width_noise_memory_frames
    offset: 92
    type: u32
    meaning: golden TrackerConfig.width_noise_memory_frames, frames
  - name: scale_cv_accel_psd
    offset: 96
    type: s32
    meaning: golden TrackerConfig.scale_cv_accel_psd, track_gain (m^2/s^3)
  - name: scale_jerk_psd
    offset: 100
    type: s32
    meaning: golden TrackerConfig.scale_jerk_psd, track_gain (m^2/s^5)
  - name: hyp_step_max
    offset: 104
    type: s32
    meaning: golden TrackerConfig.hyp_step_max, track_score
  - name: hyp_score_max
    offset: 108
    type: s32
    meaning: golden TrackerConfig.hyp_score_max, track_score
  - name: hyp_switch
    offset: 112
    type: s32
    meaning: golden TrackerConfig.hyp_switch, track_score
  - name: cam_r00
    offset: 116
    type: s32
    meaning: camera R_body_cam[0][0], track_ratio
  - name: cam_r01
    offset: 120
    type: s32
    meaning: camera R_body_cam[0][1], track_ratio
  - name: cam_r02
    offset: 124
    type: s32
    meaning: camera R_body_cam[0][2], track_ratio
  - name: cam_r10
    offset: 128
    type: s32
    meaning: camera R_body_cam[1][0], track_ratio
  - name: cam_r11
    offset: 132
    type: s32
    meaning: camera R_body_cam[1][1], track_ratio
  - name: cam_r12
    offset: 136
    type: s32
    meaning: camera R_body_cam[1][2], track_ratio
  - name: cam_r20
    offset: 140
    type: s32
    meaning: camera R_body_cam[2][0], track_ratio
  - name: cam_r21
    offset: 144
    type: s32
    meaning: camera R_body_cam[2][1], track_ratio
  - name: cam_r22
    offset: 148
    type: s32
    meaning: camera R_body_cam[2][2], track_ratio
  - name: cam_t0
    offset: 152
    type: s32
    meaning: camera t_body_cam[0], track_pos
  - name: cam_t1
    offset: 156
    type: s32
    meaning: camera t_body_cam[1], track_pos
  - name: cam_t2
    offset: 160
    type: s32
    meaning: camera t_body_cam[2], track_pos
  - name: cam_fx
    offset: 164
    type: s32
    meaning: camera focal length x, track_px
  - name: cam_fy
    offset: 168
    type: s32
    meaning: track_px
  - name: cam_cx
    offset: 172
    type: s32
    meaning: track_px
  - name: cam_cy
    offset: 176
    type: s32
    meaning: track_px
  - name: cam_width
    offset: 180
    type: u32
    meaning: image width (px)
  - name: cam_height
    offset: 184
    type: u32
    meaning: image height (px)
enums:
- name: track_status
  meaning: return status of pfcw_track_update
  values:
  - name: ok
    value: 0
    meaning: tracks updated
  - name: null_arg
    value: 1
    meaning: 'a required pointer was NULL: nothing changed'
  - name: bad_config
    value: 2
    meaning: 'a configuration value is outside its stated range: nothing changed'
  - name: time_not_increasing
    value: 3
    meaning: 'the frame time is not after the previous frame: nothing changed'
  - name: too_many_measurements
    value: 4
    meaning: 'more than TRACK_MAX_MEASUREMENTS measurements: nothing changed'
  - name: bad_measurement
    value: 5
    meaning: 'a measurement with n_cand not 1 or 2, a depth <= 0 or a width <= 0: nothing changed'
  - name: table_full
    value: 6
    meaning: tracks updated, but a new track found no free slot (TRACK_MAX_TRACKS) and was not created
dsp_constants:
- name: TRACK_MAX_TRACKS
  value: 8
  meaning: live tracks at most
- name: TRACK_MAX_MEASUREMENTS
  value: 8
  meaning: plate measurements per frame at most
- name: TRACK_PI_Q24
  value: 52707179
  meaning: pi in track_angle (round(pi 2^24)), for folding yaws
- name: TRACK_DT_MAX_US
  value: 1000000
  meaning: longer frame intervals are clamped to this (flagged)
- name: TRACK_MIN_DEPTH_UM
  value: 100000
  meaning: 'a predicted plate nearer the camera than this (um, golden: 0.1 m) is outside the view'

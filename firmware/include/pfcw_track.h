/* The plate tracker (golden.track.PlateTracker) and its output, the track state read by the TTC (pfcw_ttc.h)
 * and warning (pfcw_warn.h) stages. Layouts = messages track_state, track_meas and track_config of the formats
 * table (golden/formats/dsp/track.yaml), asserted below. Twins: golden/fixed/track_q.py (the tracker, same
 * names without pfcw_track_) and golden/fixed/ttc_q.py TrackStateQ (the state, also converted from golden's). */
#ifndef PFCW_TRACK_H
#define PFCW_TRACK_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"

typedef struct pfcw_track_state {
    int64_t time_us;       /* frame time (us) */
    int64_t age_us;        /* since the track's first measurement (us) */
    uint32_t track_id;     /* 1, 2, ...; never reused */
    uint32_t confirmed;    /* 1 = confirmed (M of N) */
    uint32_t measured;     /* 1 = updated by a measurement in this frame */
    uint32_t key;          /* plate key id, 0 = unknown */
    uint32_t age_frames;
    uint32_t hits;
    uint32_t misses;
    uint32_t has_scale;    /* 1 = the scale-filter fields below are valid */
    int32_t x_m;           /* track_pos Q16 m: the gap ahead */
    int32_t y_m;           /* track_pos, > 0 left */
    int32_t z_m;           /* track_pos */
    int32_t vx_mps;        /* track_speed Q16 m/s */
    int32_t ax_mps2;       /* track_accel Q16 m/s^2 */
    int32_t vy_mps;        /* track_speed */
    int32_t yaw_rad;       /* track_angle Q24 rad */
    int32_t yaw_rate_rps;  /* track_angle Q24 rad/s */
    int32_t var_x;         /* track_var Q16 m^2 (with the range bias budget) */
    int32_t var_vx;        /* track_var Q16 m^2/s^2 */
    int32_t cov_x_vx;      /* track_var Q16 m^2/s */
    int32_t var_ax;        /* track_var Q16 m^2/s^4 */
    int32_t var_y;         /* track_var Q16 m^2 */
    int32_t var_yaw;       /* track_angle_var Q24 rad^2 */
    int32_t yaw_score;     /* track_score Q16 nat */
    int32_t camera_x_m;    /* track_pos: body x of the camera that measured the widths */
    int32_t width_noise_px;          /* track_px Q16 px */
    int32_t scale_rate_hz;           /* track_rate Q24 1/s */
    int32_t var_scale_rate;          /* track_rate_var Q28 */
    int32_t scale_ca_rate_hz;        /* track_rate Q24 1/s */
    int32_t var_scale_ca_rate;       /* track_rate_var Q28 */
    int32_t scale_accel_hz2;         /* track_rate Q24 1/s^2 */
    int32_t var_scale_accel;         /* track_rate_var Q28 */
    int32_t cov_scale_ca_rate_accel; /* track_rate_var Q28 */
} pfcw_track_state_t;

#define PFCW_TRACK_AT(f, F) \
    _Static_assert(offsetof(pfcw_track_state_t, f) == PFCW_MSG_TRACK_STATE_##F##_OFFSET, "track_state " #f)
PFCW_TRACK_AT(time_us, TIME_US);
PFCW_TRACK_AT(age_us, AGE_US);
PFCW_TRACK_AT(track_id, TRACK_ID);
PFCW_TRACK_AT(has_scale, HAS_SCALE);
PFCW_TRACK_AT(x_m, X_M);
PFCW_TRACK_AT(var_x, VAR_X);
PFCW_TRACK_AT(camera_x_m, CAMERA_X_M);
PFCW_TRACK_AT(scale_rate_hz, SCALE_RATE_HZ);
PFCW_TRACK_AT(cov_scale_ca_rate_accel, COV_SCALE_CA_RATE_ACCEL);
_Static_assert(sizeof(pfcw_track_state_t) == PFCW_MSG_TRACK_STATE_BYTES, "track_state size");
#undef PFCW_TRACK_AT

/* ---- the tracker (golden.track.PlateTracker); twin golden/fixed/track_q.py ---- */

/* One IPPE candidate: camera-frame plate centre (track_pos), body yaw (track_angle), RMS error (track_px). */
typedef struct pfcw_plate_cand {
    int32_t t[3];
    int32_t yaw;
    int32_t reproj;
} pfcw_plate_cand_t;

/* One plate measurement (message track_meas). */
typedef struct pfcw_plate_meas {
    uint32_t key;      /* plate key id, 0 = unknown */
    uint32_t n_cand;   /* 1 or 2 */
    int32_t width_px;  /* track_px, > 0 */
    pfcw_plate_cand_t cand[2];
} pfcw_plate_meas_t;

/* Tracker parameters and the camera (message track_config; formats per field there). */
typedef struct pfcw_track_config {
    int32_t range_sigma_rel_at_ref, ref_range_m, range_sigma_min_m, range_bias_sigmas, bearing_sigma_rad;
    int32_t yaw_sigma_rad, yaw_ref_range_m, reproj_sigma_px, jerk_psd, lateral_accel_psd, height_rate_psd;
    int32_t yaw_accel_psd, init_speed_sigma_mps, init_accel_sigma_mps2, init_lateral_speed_sigma_mps;
    int32_t init_yaw_rate_sigma_rps, gate_chi2;
    uint32_t confirm_hits, confirm_window, max_misses;
    int32_t view_margin_px, width_sigma_px;
    uint32_t width_noise_prior_frames, width_noise_memory_frames;
    int32_t scale_cv_accel_psd, scale_jerk_psd, hyp_step_max, hyp_score_max, hyp_switch;
    int32_t cam_r[3][3]; /* R_body_cam, track_ratio */
    int32_t cam_t[3];    /* t_body_cam, track_pos */
    int32_t cam_fx, cam_fy, cam_cx, cam_cy; /* track_px */
    uint32_t cam_width, cam_height;
} pfcw_track_config_t;

_Static_assert(sizeof(pfcw_plate_meas_t) == PFCW_MSG_TRACK_MEAS_BYTES, "track_meas size");
_Static_assert(offsetof(pfcw_plate_meas_t, cand[1].reproj) == PFCW_MSG_TRACK_MEAS_CAND1_REPROJ_PX_OFFSET, "meas");
_Static_assert(sizeof(pfcw_track_config_t) == PFCW_MSG_TRACK_CONFIG_BYTES, "track_config size");
_Static_assert(offsetof(pfcw_track_config_t, cam_r[2][2]) == PFCW_MSG_TRACK_CONFIG_CAM_R22_OFFSET, "config");
_Static_assert(offsetof(pfcw_track_config_t, cam_height) == PFCW_MSG_TRACK_CONFIG_CAM_HEIGHT_OFFSET, "config");

/* The scale filters on z = u K0 (track_q.py docstring). */
typedef struct pfcw_track_scale {
    int32_t k0, k;               /* Q16 px m */
    int32_t noise_w, noise_sum;  /* track_noise */
    int32_t cv[2], P_cv[4];      /* scaled depth and its rate (track_pos, track_speed); covariance row-major, track_cov */
    int32_t ca[3], P_ca[9];
} pfcw_track_scale_t;

typedef struct pfcw_track_kalman {
    int32_t lon[3], P_lon[9]; /* x, vx, ax; covariances row-major, track_cov */
    int32_t lat[2], P_lat[4];
    int32_t z, P_z;
    int32_t yaw[2][2], P_yaw[2][4]; /* two hypotheses; track_angle, track_yaw_cov */
    int32_t score;                     /* track_score, > 0 favours hypothesis 1 */
    uint32_t active;
    pfcw_track_scale_t scale;
} pfcw_track_kalman_t;

typedef struct pfcw_track_slot {
    int64_t born_us;
    uint32_t id, key, age, hits, misses, confirmed, measured;
    int32_t last_width; /* track_px */
    pfcw_track_kalman_t est;
} pfcw_track_slot_t;

/* The tracker's memory; initialise with pfcw_track_init. */
typedef struct pfcw_tracker {
    int64_t time_us;
    uint32_t has_time, next_id, n_tracks;
    pfcw_track_slot_t tracks[PFCW_TRACK_MAX_TRACKS];
} pfcw_tracker_t;

/* 1 when every field of c is inside its stated range (track_q.py config_ok). */
int pfcw_track_config_ok(const pfcw_track_config_t *c);
/* One candidate from the pose stage's output: R (pose_rot Q30, plate -> camera), T (pose_t Q23 m), err
 * (pose_err Q12 px) -> camera position (track_pos), body yaw (track_angle, golden yaw_in_body by CORDIC) and
 * error (track_px). fl collects fx flags (FX_DOMAIN for a vertical plate normal: yaw 0). */
void pfcw_track_cand_from_pose(const int32_t R[3][3], const int32_t T[3], int32_t err, const pfcw_track_config_t *c,
                               pfcw_plate_cand_t *out, uint32_t *fl);
void pfcw_track_init(pfcw_tracker_t *trk);
/* sizeof(pfcw_tracker_t), for hosts that allocate it (ctypes tests). */
uint32_t pfcw_track_tracker_bytes(void);

/* One frame (golden PlateTracker.update): advance to t_us (strictly increasing), associate, update, create and
 * delete tracks; out[0 .. *n_out - 1] = every live track (tentative ones included), *flags = fx flags raised.
 * n <= PFCW_TRACK_MAX_MEASUREMENTS (meas may be NULL when n == 0). Statuses other than OK and TABLE_FULL leave
 * the tracker and the outputs untouched. */
pfcw_track_status_t pfcw_track_update(pfcw_tracker_t *trk, int64_t t_us, const pfcw_plate_meas_t *meas, uint32_t n,
                                      const pfcw_track_config_t *c, pfcw_track_state_t out[PFCW_TRACK_MAX_TRACKS],
                                      uint32_t *n_out, uint32_t *flags);

#endif /* PFCW_TRACK_H */

/* Warning models and state machine; the bit-true twin is golden/fixed/warn_q.py (same names without
 * pfcw_warn_), the specification golden/warn/. Formats (golden/formats/dsp/warn.yaml): warn_param Q16
 * SI, warn_metric Q16 in the metric's unit (+-PFCW_WARN_METRIC_INF = +-inf), warn_speed Q16 m/s, warn_yaw_rate
 * Q24 rad/s, warn_accel Q16 m/s^2; times int64 us. Layouts = messages warn_config, warn_own_motion,
 * warn_health, warn_output (asserted below). */
#ifndef PFCW_WARN_H
#define PFCW_WARN_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"
#include "pfcw_fxmath.h"
#include "pfcw_track.h"
#include "pfcw_ttc.h"

typedef struct pfcw_warn_rule {
    uint32_t metric; /* pfcw_warn_reason_t value of a metric, 1..PFCW_WARN_NUM_METRICS */
    int32_t enter;   /* warn_metric: fires beyond this (below; above for iso_decel_g) */
    int32_t leave;   /* warn_metric: lets go beyond this (hysteresis) */
} pfcw_warn_rule_t;

typedef struct pfcw_warn_level_params {
    uint32_t n_rules; /* <= PFCW_WARN_MAX_RULES, checked in order */
    int32_t hold_us;  /* minimum hold of the level (us) */
    pfcw_warn_rule_t rules[PFCW_WARN_MAX_RULES];
} pfcw_warn_level_params_t;

typedef struct pfcw_warn_config {
    int32_t mazda_a1_mps2, mazda_a2_mps2, mazda_tau1_s, mazda_tau2_s, mazda_d0_m;
    int32_t honda_warn_gain_s, honda_warn_offset_m, honda_tau1_s, honda_tau2_s, honda_a1_mps2, honda_a2_mps2;
    int32_t berkeley_a_mps2, berkeley_tau_s, berkeley_d0_m;
    uint32_t berkeley_braking_model; /* pfcw_warn_braking_model_t */
    int32_t iso_reaction_time_s;
    int32_t g_mps2;
    int32_t confidence_sigmas;
    int32_t confidence_max_ttc_sigma_s; /* ttc_time */
    int32_t confidence_min_track_age_us;
    int32_t in_path_lane_half_width_m;
    int32_t in_path_min_speed_mps;
    pfcw_warn_level_params_t preliminary;
    pfcw_warn_level_params_t collision;
    int32_t fault_frame_timeout_us;
    uint32_t fault_frozen_frames;
    uint32_t fault_implausible_frames;
    int32_t fault_recovery_us;
    int32_t fault_max_range_rate_mps, fault_range_jump_margin_m, fault_range_jump_rel;
    int32_t operating_min_speed_mps, operating_max_speed_mps;
    pfcw_ttc_config_t ttc;
} pfcw_warn_config_t;

typedef struct pfcw_own_motion {
    int32_t speed_mps;    /* warn_speed, >= 0 */
    int32_t yaw_rate_rps; /* warn_yaw_rate, > 0 turning left */
    int32_t accel_mps2;   /* warn_accel */
} pfcw_own_motion_t;

typedef struct pfcw_camera_health {
    uint32_t frame_received;        /* 1 = a new frame arrived since the last update */
    uint32_t frame_frozen;          /* 1 = it is identical to its predecessor */
    uint32_t measurement_plausible; /* 1 = the caller finds the frame's measurements plausible */
} pfcw_camera_health_t;

typedef struct pfcw_warn_output {
    int64_t time_us;
    uint32_t level;     /* pfcw_warn_level_t */
    uint32_t reason;    /* pfcw_warn_reason_t */
    uint32_t held;      /* 1 = kept only by the level's minimum hold */
    uint32_t track_id;  /* 0 = no track considered */
    uint32_t in_path;
    uint32_t ttc_valid;
    int32_t ttc_s;             /* ttc_time, PFCW_TTC_TIME_INF when not valid */
    int32_t range_m;           /* track_pos, PFCW_WARN_METRIC_INF without a track */
    int32_t closing_speed_mps; /* track_speed, 0 without a track */
    uint32_t metrics_valid;    /* 1 = metrics evaluated (else all 0 and no rule tested) */
    int32_t metrics[PFCW_WARN_NUM_METRICS]; /* warn_metric, index = metric - 1 */
    uint32_t flags;            /* pfcw_fx_status_t bits raised in this tick */
    uint32_t reserved;
} pfcw_warn_output_t;

/* The machine's memory (golden WarningStateMachine's attributes; has_* stand for golden's None). Initialise
 * with pfcw_warn_init. */
typedef struct pfcw_warn_state {
    int64_t time_us, entered_us, last_frame_us, healthy_since_us, prev_us;
    uint32_t has_time, level, reason, has_last_frame, frozen, implausible, has_healthy_since, has_prev;
    uint32_t prev_track_id;
    int32_t prev_x;
    uint8_t active[2][PFCW_WARN_MAX_RULES]; /* [0] collision rules, [1] preliminary rules */
} pfcw_warn_state_t;

#define PFCW_WARN_AT(T, f, M) _Static_assert(offsetof(T, f) == PFCW_MSG_##M##_OFFSET, #M)
PFCW_WARN_AT(pfcw_warn_config_t, berkeley_braking_model, WARN_CONFIG_BERKELEY_BRAKING_MODEL);
PFCW_WARN_AT(pfcw_warn_config_t, preliminary.n_rules, WARN_CONFIG_PRELIMINARY_N_RULES);
PFCW_WARN_AT(pfcw_warn_config_t, preliminary.rules[3].leave, WARN_CONFIG_PRELIMINARY_RULE3_LEAVE);
PFCW_WARN_AT(pfcw_warn_config_t, collision.rules[0].metric, WARN_CONFIG_COLLISION_RULE0_METRIC);
PFCW_WARN_AT(pfcw_warn_config_t, fault_frame_timeout_us, WARN_CONFIG_FAULT_FRAME_TIMEOUT_US);
PFCW_WARN_AT(pfcw_warn_config_t, operating_max_speed_mps, WARN_CONFIG_OPERATING_MAX_SPEED_MPS);
PFCW_WARN_AT(pfcw_warn_config_t, ttc.use_scale, WARN_CONFIG_TTC_USE_SCALE);
_Static_assert(sizeof(pfcw_warn_config_t) == PFCW_MSG_WARN_CONFIG_BYTES, "warn_config size");
_Static_assert(sizeof(pfcw_own_motion_t) == PFCW_MSG_WARN_OWN_MOTION_BYTES, "warn_own_motion size");
_Static_assert(sizeof(pfcw_camera_health_t) == PFCW_MSG_WARN_HEALTH_BYTES, "warn_health size");
PFCW_WARN_AT(pfcw_warn_output_t, ttc_s, WARN_OUTPUT_TTC_S);
PFCW_WARN_AT(pfcw_warn_output_t, metrics_valid, WARN_OUTPUT_METRICS_VALID);
PFCW_WARN_AT(pfcw_warn_output_t, metrics[0], WARN_OUTPUT_METRIC_TTC);
PFCW_WARN_AT(pfcw_warn_output_t, metrics[7], WARN_OUTPUT_METRIC_HONDA_MARGIN_M);
PFCW_WARN_AT(pfcw_warn_output_t, flags, WARN_OUTPUT_FLAGS);
_Static_assert(sizeof(pfcw_warn_output_t) == PFCW_MSG_WARN_OUTPUT_BYTES, "warn_output size");
#undef PFCW_WARN_AT

/* 1 when every field of c is inside its stated range (golden/fixed/warn_q.py config_ok). */
int pfcw_warn_config_ok(const pfcw_warn_config_t *c);

/* Every metric at the safe end of its inputs' confidence interval (golden confident_metrics): range track_pos,
 * range_sigma track_pos; metrics[i] is metric i + 1. fl collects fx flags. */
pfcw_warn_status_t pfcw_warn_confident_metrics(int32_t range_q, int32_t range_sigma, const pfcw_own_motion_t *own,
                                               const pfcw_ttc_result_t *ttc, const pfcw_warn_config_t *c,
                                               int32_t metrics[PFCW_WARN_NUM_METRICS], pfcw_fx_flags_t *fl);

/* The most threatening confirmed in-path track ahead (lowest best TTC, then lowest range): *index = its index,
 * or -1 when none qualifies. n > PFCW_TRACK_MAX_TRACKS gives TOO_MANY_TRACKS. */
pfcw_warn_status_t pfcw_warn_select_threat(const pfcw_track_state_t *tracks, uint32_t n, const pfcw_own_motion_t *own,
                                           const pfcw_warn_config_t *c, int32_t *index);

void pfcw_warn_init(pfcw_warn_state_t *st);
/* sizeof(pfcw_warn_state_t), for hosts that allocate it (ctypes tests). */
uint32_t pfcw_warn_state_bytes(void);

/* One tick (golden WarningStateMachine.update). track: the threat or NULL; ttc: its precomputed TTCs or NULL
 * (then computed here). On a status other than OK nothing changed and *out is not written. */
pfcw_warn_status_t pfcw_warn_update(pfcw_warn_state_t *st, int64_t time_us, const pfcw_track_state_t *track,
                                    const pfcw_own_motion_t *own, const pfcw_camera_health_t *health,
                                    const pfcw_ttc_result_t *ttc, const pfcw_warn_config_t *c,
                                    pfcw_warn_output_t *out);

#endif /* PFCW_WARN_H */

/* Time to collision three ways and their combination; the bit-true twin is golden/fixed/ttc_q.py (same names
 * without pfcw_ttc_), the specification golden/ttc.py. Formats: ttc_rate Q24 (1/s, 1/s^2), ttc_time Q16
 * (s), ttc_gain Q16, ttc_ratio Q30 (golden/formats/dsp/ttc.yaml). Layouts = messages ttc_result, ttc_config. */
#ifndef PFCW_TTC_H
#define PFCW_TTC_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"
#include "pfcw_fxmath.h"
#include "pfcw_track.h"

typedef struct pfcw_ttc_config {
    int32_t max_ttc_s;                /* ttc_time, (0, TTC_MAX_TTC_LIMIT_S] */
    int32_t accel_significance_sigma; /* ttc_gain, [0, 64] */
    uint32_t use_range;               /* 0 / 1 */
    uint32_t use_scale;               /* 0 / 1; at least one of the two */
} pfcw_ttc_config_t;

/* One estimate (golden TtcEstimate). value_s and sigma_s are PFCW_TTC_TIME_INF unless status is OK. */
typedef struct pfcw_ttc_estimate {
    int32_t status;        /* pfcw_ttc_status_t */
    int32_t value_s;       /* ttc_time */
    int32_t sigma_s;       /* ttc_time */
    int32_t rate_hz;       /* ttc_rate */
    int32_t rate_sigma_hz; /* ttc_rate */
    uint32_t has_rate;     /* 1 = the rate is usable for fusion */
} pfcw_ttc_estimate_t;

typedef struct pfcw_ttc_result {
    pfcw_ttc_estimate_t range, scale, fused, enhanced, best;
    uint32_t accel_significant;
    uint32_t accel_known;
    int32_t accel_over_range_hz2;       /* ttc_rate 1/s^2 */
    int32_t accel_over_range_sigma_hz2; /* ttc_rate */
    uint32_t closing_rate_known;
    int32_t closing_rate_hz;            /* ttc_rate */
    int32_t closing_rate_sigma_hz;      /* ttc_rate */
    uint32_t flags;                     /* pfcw_fx_status_t bits raised while computing */
} pfcw_ttc_result_t;

_Static_assert(sizeof(pfcw_ttc_config_t) == PFCW_MSG_TTC_CONFIG_BYTES, "ttc_config size");
_Static_assert(offsetof(pfcw_ttc_config_t, use_scale) == PFCW_MSG_TTC_CONFIG_USE_SCALE_OFFSET, "ttc_config");
_Static_assert(sizeof(pfcw_ttc_result_t) == PFCW_MSG_TTC_RESULT_BYTES, "ttc_result size");
_Static_assert(offsetof(pfcw_ttc_result_t, enhanced.rate_hz) == PFCW_MSG_TTC_RESULT_ENHANCED_RATE_HZ_OFFSET,
               "ttc_result enhanced");
_Static_assert(offsetof(pfcw_ttc_result_t, best.has_rate) == PFCW_MSG_TTC_RESULT_BEST_HAS_RATE_OFFSET,
               "ttc_result best");
_Static_assert(offsetof(pfcw_ttc_result_t, accel_over_range_hz2) == PFCW_MSG_TTC_RESULT_ACCEL_OVER_RANGE_HZ2_OFFSET,
               "ttc_result accel");
_Static_assert(offsetof(pfcw_ttc_result_t, flags) == PFCW_MSG_TTC_RESULT_FLAGS_OFFSET, "ttc_result flags");

/* 1 when every field of c is inside its stated range. */
int pfcw_ttc_config_ok(const pfcw_ttc_config_t *c);

/* golden _from_rate: NO_CLOSING unless rate > rmin (= 1 / max_ttc_s); else TTC = 1 / rate. */
pfcw_ttc_estimate_t pfcw_ttc_from_rate(int32_t rate, int32_t rate_sigma, int32_t rmin, pfcw_fx_flags_t *fl);
/* (a) range (track_pos), closing speed (track_speed), variances and covariance (track_var). */
pfcw_ttc_estimate_t pfcw_ttc_from_range(int32_t range_q, int32_t closing_q, int32_t var_range, int32_t var_speed,
                                        int32_t cov, int32_t rmin, pfcw_fx_flags_t *fl);
/* Inverse-variance fusion of two rates. */
pfcw_ttc_estimate_t pfcw_ttc_fuse(const pfcw_ttc_estimate_t *a, const pfcw_ttc_estimate_t *b, int32_t rmin,
                                  pfcw_fx_flags_t *fl);
/* (c) on a rate, with A (ttc_rate 1/s^2), its sigma and the rate-A correlation (ttc_ratio Q30). */
pfcw_ttc_estimate_t pfcw_ttc_ettc_from_rate(const pfcw_ttc_estimate_t *rate, int32_t accel, int32_t accel_sigma,
                                            int32_t corr, const pfcw_ttc_config_t *c, int32_t rmin,
                                            pfcw_fx_flags_t *fl);

/* Every TTC of one track and the combined one (golden ttc_for_track). Returns a pfcw_ttc_call_t: NULL_ARG or
 * BAD_CONFIG leave *out untouched. */
pfcw_ttc_call_t pfcw_ttc_for_track(const pfcw_track_state_t *tr, const pfcw_ttc_config_t *c, pfcw_ttc_result_t *out);

#endif /* PFCW_TTC_H */

/* Warning models and state machine in fixed point; see pfcw_warn.h. The twin golden/fixed/warn_q.py states
 * every step's formats and bounds; comments here say why where the C differs in form. Bounds that keep every
 * int64 product exact: speeds within +-PFCW_WARN_SPEED_LIMIT (2^24 Q16), ranges within PFCW_WARN_RANGE_LIMIT
 * (2^28), accelerations within +-PFCW_WARN_ACCEL_LIMIT, parameters <= PFCW_WARN_PARAM_LIMIT, decelerations and
 * g >= PFCW_WARN_DIVISOR_MIN (pfcw_warn_config_ok). Left shifts of possibly negative values are multiplies
 * (a shift would be undefined). */
#include "pfcw_warn.h"

#define Q ((int)PFCW_Q_WARN_PARAM_FRAC_BITS)
#define YAW_Q ((int)PFCW_Q_WARN_YAW_RATE_FRAC_BITS)
#define RATE_Q ((int)PFCW_Q_TTC_RATE_FRAC_BITS)
#define INF ((int64_t)PFCW_WARN_METRIC_INF)
#define SPEED_LIMIT ((int64_t)PFCW_WARN_SPEED_LIMIT)
#define RANGE_LIMIT ((int64_t)PFCW_WARN_RANGE_LIMIT)
#define ACCEL_LIMIT ((int64_t)PFCW_WARN_ACCEL_LIMIT)
#define PARAM_LIMIT ((int64_t)PFCW_WARN_PARAM_LIMIT)
#define DIVISOR_MIN ((int64_t)PFCW_WARN_DIVISOR_MIN)
#define US INT64_C(1000000)
#define N_METRICS ((int)PFCW_WARN_NUM_METRICS)

_Static_assert(PFCW_Q_WARN_PARAM_FRAC_BITS == PFCW_Q_WARN_METRIC_FRAC_BITS, "one Q16 for parameters and metrics");
_Static_assert(PFCW_Q_WARN_PARAM_FRAC_BITS == PFCW_Q_WARN_SPEED_FRAC_BITS, "speeds share it");
_Static_assert(PFCW_Q_WARN_PARAM_FRAC_BITS == PFCW_Q_TRACK_POS_FRAC_BITS, "track positions share it");
_Static_assert(PFCW_Q_WARN_PARAM_FRAC_BITS == PFCW_Q_TTC_TIME_FRAC_BITS, "TTC metrics are ttc_time");

static int64_t min64(int64_t a, int64_t b) { return a < b ? a : b; }
static int64_t max64(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t abs64(int64_t a) { return a < 0 ? -a : a; }

static int64_t clampf(int64_t x, int64_t lim, pfcw_fx_flags_t *fl)
{
    if (x > lim) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return lim;
    }
    if (x < -lim) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return -lim;
    }
    return x;
}

/* a metric beyond +-INF is that infinity: not a saturation but the metric's value */
static int32_t metric_clamp(int64_t x) { return (int32_t)max64(-INF, min64(INF, x)); }

static int64_t mul(int64_t a, int64_t b) { return pfcw_rshift_round(a * b, Q); }

static int danger_when_high(uint32_t metric) { return metric == PFCW_WARN_REASON_ISO_DECEL_G; }

static int in_range(int64_t v, int64_t lo, int64_t hi) { return v >= lo && v <= hi; }

/* The stated ranges of config_ok as a table: a range code per 32-bit word of the scalar parameters, words 0..21
 * (mazda_a1_mps2 .. in_path_min_speed_mps) and 50..58 (fault_frame_timeout_us .. operating_max_speed_mps). Every
 * bound fits int32, so the tests are int32 compares; a uint32 word (braking model, frame counts) read as int32 is
 * negative from 2^31 on and fails its range, as it fails it unsigned. */
enum { K_DIV, K_POS, K_NONNEG, K_TIME, K_TIMEOUT, K_FRAMES, K_MODEL };
#define R(lo, hi) {(lo), (uint32_t)(hi) - (uint32_t)(lo)}
static const struct {
    int32_t lo;
    uint32_t span; /* hi - lo: v in [lo, hi] is (uint32)(v - lo) <= span, one compare */
} cfg_range[] = {R((int32_t)DIVISOR_MIN, PARAM_LIMIT), R(1, PARAM_LIMIT), R(0, PARAM_LIMIT), R(0, INT32_MAX),
                 R(1, INT32_MAX), R(1, 1 << 16), R(0, 1)};
#undef R
static const uint8_t cfg_kind[] = {
    K_DIV, K_DIV, K_NONNEG, K_NONNEG, K_NONNEG,                      /* mazda a1, a2, tau1, tau2, d0 */
    K_POS, K_NONNEG, K_NONNEG, K_NONNEG, K_DIV, K_DIV,               /* honda gain, offset, tau1, tau2, a1, a2 */
    K_DIV, K_NONNEG, K_NONNEG, K_MODEL, K_NONNEG, K_DIV,             /* berkeley a, tau, d0, model; iso; g */
    K_NONNEG, K_POS, K_TIME, K_POS, K_POS,                           /* confidence (3), in_path (2) */
    K_TIMEOUT, K_FRAMES, K_FRAMES, K_TIME, K_POS, K_NONNEG, K_NONNEG, /* fault (7) */
    K_NONNEG, K_POS,                                                 /* operating min, max speed */
};
#define CFG_HEAD 22 /* words 0 .. 21, then from word CFG_TAIL */
#define CFG_TAIL 50
_Static_assert(offsetof(pfcw_warn_config_t, in_path_min_speed_mps) == 4 * (CFG_HEAD - 1), "config_ok table head");
_Static_assert(offsetof(pfcw_warn_config_t, berkeley_braking_model) == 4 * 14, "config_ok table: model");
_Static_assert(offsetof(pfcw_warn_config_t, confidence_min_track_age_us) == 4 * 19, "config_ok table: age");
_Static_assert(offsetof(pfcw_warn_config_t, fault_frame_timeout_us) == 4 * CFG_TAIL, "config_ok table tail");
_Static_assert(offsetof(pfcw_warn_config_t, operating_max_speed_mps)
                   == 4 * (CFG_TAIL + sizeof cfg_kind - CFG_HEAD - 1), "config_ok table tail end");
_Static_assert(PFCW_WARN_BRAKING_MODEL_HONDA == 0 && PFCW_WARN_BRAKING_MODEL_MAZDA == 1, "K_MODEL is 0..1");

int pfcw_warn_config_ok(const pfcw_warn_config_t *c)
{
    if (c == NULL) {
        return 0;
    }
    const unsigned char *base = (const unsigned char *)c;
    for (size_t i = 0; i < sizeof cfg_kind; i++) {
        const size_t w = i < CFG_HEAD ? i : i - CFG_HEAD + CFG_TAIL;
        const int32_t v = *(const int32_t *)(const void *)(base + 4 * w); /* the word's own field (see above) */
        if ((uint32_t)v - (uint32_t)cfg_range[cfg_kind[i]].lo > cfg_range[cfg_kind[i]].span) {
            return 0;
        }
    }
    if (c->honda_tau1_s > c->honda_tau2_s || c->operating_min_speed_mps >= c->operating_max_speed_mps) {
        return 0;
    }
    const pfcw_warn_level_params_t *lv[2] = {&c->preliminary, &c->collision};
    for (int l = 0; l < 2; l++) {
        if (lv[l]->n_rules > PFCW_WARN_MAX_RULES || lv[l]->hold_us < 0) {
            return 0;
        }
        for (uint32_t i = 0; i < lv[l]->n_rules; i++) {
            const pfcw_warn_rule_t *r = &lv[l]->rules[i];
            if (!in_range(r->metric, 1, N_METRICS)) {
                return 0;
            }
            if (danger_when_high(r->metric) ? r->leave > r->enter : r->leave < r->enter) {
                return 0;
            }
        }
    }
    return c->collision.n_rules >= 1u && pfcw_ttc_config_ok(&c->ttc);
}

/* ---- models ---- */

static int64_t mazda_braking_distance(int64_t v, int64_t vl, const pfcw_warn_config_t *c, pfcw_fx_flags_t *fl)
{
    int64_t t1 = pfcw_div_round(v * v, c->mazda_a1_mps2, fl);
    int64_t t2 = pfcw_div_round(vl * vl, c->mazda_a2_mps2, fl);
    return pfcw_rshift_round(t1 - t2, 1) + mul(v, c->mazda_tau1_s) + mul(v - vl, c->mazda_tau2_s) + c->mazda_d0_m;
}

static int64_t honda_warning_distance(int64_t vr, const pfcw_warn_config_t *c)
{
    return mul(c->honda_warn_gain_s, vr) + c->honda_warn_offset_m;
}

static int64_t honda_braking_distance(int64_t v, int64_t vl, const pfcw_warn_config_t *c, pfcw_fx_flags_t *fl)
{
    int64_t a1 = c->honda_a1_mps2, t1 = c->honda_tau1_s, t2 = c->honda_tau2_s;
    if (vl * ((int64_t)1 << Q) >= t2 * c->honda_a2_mps2) {
        return mul(t2, v - vl) + mul(mul(t1, t2), a1) - pfcw_rshift_round(mul(a1, mul(t1, t1)), 1);
    }
    int64_t dt = t2 - t1;
    return mul(t2, v) - pfcw_rshift_round(mul(a1, mul(dt, dt)), 1)
           - pfcw_div_round(vl * vl, 2 * (int64_t)c->honda_a2_mps2, fl);
}

static int64_t berkeley_warning_distance(int64_t v, int64_t vl, const pfcw_warn_config_t *c, pfcw_fx_flags_t *fl)
{
    return pfcw_div_round(v * v - vl * vl, 2 * (int64_t)c->berkeley_a_mps2, fl) + mul(v, c->berkeley_tau_s)
           + c->berkeley_d0_m;
}

static int32_t danger_index(int64_t d, int64_t d_br, int64_t d_w, pfcw_fx_flags_t *fl)
{
    int64_t den = d_w - d_br;
    if (!(den > 0)) {
        return d >= d_br ? (int32_t)INF : (int32_t)-INF;
    }
    return metric_clamp(pfcw_div_round((d - d_br) * ((int64_t)1 << Q), den, fl));
}

/* returns 1 for an infinite requirement, else 0 and *a (Q16 m/s^2) */
static int iso_required_decel(int64_t v, int64_t vl, int64_t d, int64_t al, int64_t tau, int64_t *a,
                              pfcw_fx_flags_t *fl)
{
    int64_t lead_travel, vl1;
    if (al > 0 && vl * ((int64_t)1 << Q) < al * tau) {
        lead_travel = pfcw_div_round(vl * vl, 2 * al, fl);
        vl1 = 0;
    } else {
        lead_travel = mul(vl, tau) - pfcw_rshift_round(mul(al, mul(tau, tau)), 1);
        vl1 = vl - mul(al, tau);
    }
    int64_t d1 = d + lead_travel - mul(v, tau);
    *a = 0;
    if (d1 <= 0) {
        return 1;
    }
    if (v == 0) {
        return 0;
    }
    int64_t vr1 = v - vl1;
    int64_t a_stop = al > 0 ? pfcw_div_round(v * v, 2 * (d1 + pfcw_div_round(vl1 * vl1, 2 * al, fl)), fl) : 0;
    if (vr1 <= 0) {
        *a = a_stop;
        return 0;
    }
    int64_t a_match = al + pfcw_div_round(vr1 * vr1, 2 * d1, fl);
    *a = (al == 0 || 2 * d1 * al <= vl1 * vr1) ? a_match : a_stop;
    return 0;
}

static int32_t in_g(int inf, int64_t a, const pfcw_warn_config_t *c, pfcw_fx_flags_t *fl)
{
    if (inf || a >= ((int64_t)1 << PFCW_WARN_DECEL_INF_BITS)) {
        return (int32_t)INF;
    }
    return metric_clamp(pfcw_div_round(a * ((int64_t)1 << Q), c->g_mps2, fl));
}

static int32_t inv_time(int64_t lo)
{
    pfcw_fx_flags_t unused = 0u; /* a TTC beyond INF is inf, not a saturation */
    return (int32_t)min64(INF, pfcw_div_round((int64_t)1 << (RATE_Q + Q), lo, &unused));
}

static int32_t confident_ttc(const pfcw_ttc_estimate_t *e, int64_t k, int32_t max_sigma)
{
    if (!(e->status == PFCW_TTC_STATUS_OK && e->sigma_s <= max_sigma)) {
        return (int32_t)INF;
    }
    int64_t lo = e->rate_hz - pfcw_rshift_round(k * e->rate_sigma_hz, Q);
    return lo > 0 ? inv_time(lo) : (int32_t)INF;
}

static void metrics_of(int64_t d, int64_t v_own, int64_t vr, int64_t acc, int64_t a_own,
                       const pfcw_warn_config_t *c, int32_t m[PFCW_WARN_NUM_METRICS], pfcw_fx_flags_t *fl)
{
    int64_t v = max64(v_own, 0);
    int64_t vl = max64(v - vr, 0);
    int64_t lead_decel = max64(acc - a_own, 0);
    int64_t d_w = berkeley_warning_distance(v, vl, c, fl);
    /* the Mazda distance once: it is the Mazda margin's and, for that model, the braking distance (a pure
     * function: the same value and flags either way) */
    int64_t d_mazda = mazda_braking_distance(v, vl, c, fl);
    int64_t d_br = c->berkeley_braking_model == PFCW_WARN_BRAKING_MODEL_HONDA ? honda_braking_distance(v, vl, c, fl)
                                                                              : d_mazda;
    int64_t a_req;
    int inf = iso_required_decel(v, vl, d, lead_decel, c->iso_reaction_time_s, &a_req, fl);
    m[PFCW_WARN_REASON_BERKELEY_W - 1] = danger_index(d, d_br, d_w, fl);
    m[PFCW_WARN_REASON_ISO_DECEL_G - 1] = in_g(inf, a_req, c, fl);
    m[PFCW_WARN_REASON_MAZDA_MARGIN_M - 1] = metric_clamp(d - d_mazda);
    m[PFCW_WARN_REASON_HONDA_MARGIN_M - 1] = metric_clamp(d - honda_warning_distance(vr, c));
}

static void confident(int32_t range_q, int32_t range_sigma, const pfcw_own_motion_t *own, const pfcw_ttc_result_t *ttc,
                      const pfcw_warn_config_t *c, int32_t m[PFCW_WARN_NUM_METRICS], pfcw_fx_flags_t *fl)
{
    int64_t k = c->confidence_sigmas;
    int32_t ms = c->confidence_max_ttc_sigma_s;
    m[PFCW_WARN_REASON_TTC - 1] = confident_ttc(&ttc->best, k, ms);
    m[PFCW_WARN_REASON_TTC_RANGE - 1] = confident_ttc(&ttc->range, k, ms);
    m[PFCW_WARN_REASON_TTC_SCALE - 1] = confident_ttc(&ttc->scale, k, ms);
    m[PFCW_WARN_REASON_ETTC - 1] = confident_ttc(&ttc->enhanced, k, ms);
    int64_t d = clampf(range_q, RANGE_LIMIT, fl);
    int64_t vr = 0;
    if (ttc->closing_rate_known) {
        int64_t rate_lo = ttc->closing_rate_hz - pfcw_rshift_round(k * ttc->closing_rate_sigma_hz, Q);
        vr = clampf(pfcw_rshift_round(max64(rate_lo, 0) * d, RATE_Q), SPEED_LIMIT, fl);
    }
    int64_t acc = 0;
    if (ttc->accel_known) {
        int64_t acc_lo = ttc->accel_over_range_hz2 - pfcw_rshift_round(k * ttc->accel_over_range_sigma_hz2, Q);
        acc = clampf(pfcw_rshift_round(acc_lo * d, RATE_Q), ACCEL_LIMIT, fl);
    }
    int64_t d_far = clampf(d + mul(k, range_sigma), RANGE_LIMIT, fl);
    int64_t v = clampf(own->speed_mps, SPEED_LIMIT, fl);
    int64_t a_own = clampf(own->accel_mps2, ACCEL_LIMIT, fl);
    metrics_of(d_far, v, vr, acc, a_own, c, m, fl);
}

pfcw_warn_status_t pfcw_warn_confident_metrics(int32_t range_q, int32_t range_sigma, const pfcw_own_motion_t *own,
                                               const pfcw_ttc_result_t *ttc, const pfcw_warn_config_t *c,
                                               int32_t metrics[PFCW_WARN_NUM_METRICS], pfcw_fx_flags_t *fl)
{
    if (own == NULL || ttc == NULL || c == NULL || metrics == NULL || fl == NULL) {
        return PFCW_WARN_STATUS_NULL_ARG;
    }
    if (!pfcw_warn_config_ok(c)) {
        return PFCW_WARN_STATUS_BAD_CONFIG;
    }
    confident(range_q, range_sigma, own, ttc, c, metrics, fl);
    return PFCW_WARN_STATUS_OK;
}

/* ---- in path, threat ---- */

static int32_t range_of(const pfcw_track_state_t *t) { return (int32_t)min64(abs64(t->x_m), INT32_MAX); }

static int32_t closing_of(const pfcw_track_state_t *t)
{
    return t->x_m >= 0 ? (int32_t)min64(-(int64_t)t->vx_mps, INT32_MAX) : t->vx_mps;
}

/* 1 and *y (track_pos) when the own circle reaches x, else 0 */
static int path_offset(int64_t x, const pfcw_own_motion_t *own, const pfcw_warn_config_t *c, int64_t *y,
                       pfcw_fx_flags_t *fl)
{
    *y = 0;
    if (own->speed_mps < c->in_path_min_speed_mps) {
        return 1;
    }
    int64_t s = pfcw_div_round((int64_t)own->yaw_rate_rps * x, own->speed_mps, fl);
    if (s == 0) {
        return 1;
    }
    const int64_t one = (int64_t)1 << YAW_Q;
    if (abs64(s) >= one) {
        return 0;
    }
    int64_t root = (int64_t)pfcw_isqrt64((uint64_t)(one * one - s * s));
    *y = pfcw_div_round(x * s, one + root, fl);
    return 1;
}

static int in_path(const pfcw_track_state_t *t, const pfcw_own_motion_t *own, const pfcw_warn_config_t *c,
                   pfcw_fx_flags_t *fl)
{
    if (t->x_m <= 0) {
        return 0;
    }
    int64_t y;
    if (!path_offset(t->x_m, own, c, &y, fl)) {
        return 0;
    }
    return abs64((int64_t)t->y_m - y) <= c->in_path_lane_half_width_m;
}

pfcw_warn_status_t pfcw_warn_select_threat(const pfcw_track_state_t *tracks, uint32_t n, const pfcw_own_motion_t *own,
                                           const pfcw_warn_config_t *c, int32_t *index)
{
    if ((tracks == NULL && n > 0u) || own == NULL || c == NULL || index == NULL) {
        return PFCW_WARN_STATUS_NULL_ARG;
    }
    if (!pfcw_warn_config_ok(c)) {
        return PFCW_WARN_STATUS_BAD_CONFIG;
    }
    if (n > PFCW_TRACK_MAX_TRACKS) {
        return PFCW_WARN_STATUS_TOO_MANY_TRACKS;
    }
    int32_t best = -1;
    int32_t best_ttc = 0, best_range = 0;
    for (uint32_t i = 0; i < n; i++) {
        pfcw_fx_flags_t fl = 0u;
        const pfcw_track_state_t *t = &tracks[i];
        if (!t->confirmed || !in_path(t, own, c, &fl)) {
            continue;
        }
        pfcw_ttc_result_t r;
        (void)pfcw_ttc_for_track(t, &c->ttc, &r); /* the config was checked above: always OK */
        int32_t rng = range_of(t);
        if (best < 0 || r.best.value_s < best_ttc || (r.best.value_s == best_ttc && rng < best_range)) {
            best = (int32_t)i;
            best_ttc = r.best.value_s;
            best_range = rng;
        }
    }
    *index = best;
    return PFCW_WARN_STATUS_OK;
}

/* ---- state machine ---- */

static void clear_active(pfcw_warn_state_t *st)
{
    for (int l = 0; l < 2; l++) {
        for (int i = 0; i < (int)PFCW_WARN_MAX_RULES; i++) {
            st->active[l][i] = 0u;
        }
    }
}

void pfcw_warn_init(pfcw_warn_state_t *st)
{
    if (st == NULL) {
        return;
    }
    st->time_us = st->entered_us = st->last_frame_us = st->healthy_since_us = st->prev_us = 0;
    st->has_time = 0u;
    st->level = PFCW_WARN_LEVEL_NONE;
    st->reason = PFCW_WARN_REASON_NONE;
    st->has_last_frame = st->frozen = st->implausible = st->has_healthy_since = st->has_prev = 0u;
    st->prev_track_id = 0u;
    st->prev_x = 0;
    clear_active(st);
}

uint32_t pfcw_warn_state_bytes(void) { return (uint32_t)sizeof(pfcw_warn_state_t); }

static int range_jump(pfcw_warn_state_t *st, const pfcw_track_state_t *tr, int64_t t, const pfcw_warn_config_t *c,
                      pfcw_fx_flags_t *fl)
{
    if (tr == NULL) {
        st->has_prev = 0u;
        return 0;
    }
    int jump = 0;
    if (st->has_prev && st->prev_track_id == tr->track_id) {
        int64_t dt = min64(t - st->prev_us, ((int64_t)1 << PFCW_WARN_DT_LIMIT_BITS));
        int64_t allowed = pfcw_div_round(c->fault_max_range_rate_mps * dt, US, fl) + c->fault_range_jump_margin_m
                          + mul(c->fault_range_jump_rel, range_of(tr));
        jump = abs64((int64_t)tr->x_m - st->prev_x) > allowed;
    }
    st->has_prev = 1u;
    st->prev_track_id = tr->track_id;
    st->prev_x = tr->x_m;
    st->prev_us = t;
    return jump;
}

static int64_t hold_of(const pfcw_warn_config_t *c, uint32_t level)
{
    return level == PFCW_WARN_LEVEL_COLLISION ? c->collision.hold_us
           : level == PFCW_WARN_LEVEL_PRELIMINARY ? c->preliminary.hold_us : 0;
}

static int fires(const pfcw_warn_rule_t *r, int32_t v) { return danger_when_high(r->metric) ? v > r->enter : v < r->enter; }

static int releases(const pfcw_warn_rule_t *r, int32_t v)
{
    return danger_when_high(r->metric) ? v <= r->leave : v >= r->leave;
}

static uint32_t count_up(uint32_t n) { return n < PFCW_WARN_COUNT_LIMIT ? n + 1u : n; }

pfcw_warn_status_t pfcw_warn_update(pfcw_warn_state_t *st, int64_t time_us, const pfcw_track_state_t *track,
                                    const pfcw_own_motion_t *own, const pfcw_camera_health_t *health,
                                    const pfcw_ttc_result_t *ttc, const pfcw_warn_config_t *c,
                                    pfcw_warn_output_t *out)
{
    if (st == NULL || own == NULL || health == NULL || c == NULL || out == NULL) {
        return PFCW_WARN_STATUS_NULL_ARG;
    }
    if (!pfcw_warn_config_ok(c)) {
        return PFCW_WARN_STATUS_BAD_CONFIG;
    }
    if (st->has_time && !(time_us > st->time_us)) {
        return PFCW_WARN_STATUS_TIME_NOT_INCREASING;
    }
    pfcw_fx_flags_t fl = 0u;
    st->has_time = 1u;
    st->time_us = time_us;

    /* ---- camera health */
    if (health->frame_received || !st->has_last_frame) {
        st->has_last_frame = 1u;
        st->last_frame_us = time_us;
    }
    int no_frames = time_us - st->last_frame_us > c->fault_frame_timeout_us;
    int bad_now = no_frames;
    if (health->frame_received) {
        st->frozen = health->frame_frozen ? count_up(st->frozen) : 0u;
        int jump = range_jump(st, track, time_us, c, &fl); /* always evaluated: it keeps the last x */
        int implausible = !health->measurement_plausible || jump;
        st->implausible = implausible ? count_up(st->implausible) : 0u;
        bad_now = bad_now || health->frame_frozen || implausible;
    }
    uint32_t cause;
    if (no_frames) {
        cause = PFCW_WARN_REASON_NO_FRAMES;
    } else if (st->frozen >= c->fault_frozen_frames) {
        cause = PFCW_WARN_REASON_FROZEN_FRAMES;
    } else if (st->implausible >= c->fault_implausible_frames) {
        cause = PFCW_WARN_REASON_IMPLAUSIBLE;
    } else {
        cause = PFCW_WARN_REASON_NONE;
    }
    if (bad_now) {
        st->has_healthy_since = 0u;
    } else if (!st->has_healthy_since) {
        st->has_healthy_since = 1u;
        st->healthy_since_us = time_us;
    }

    /* ---- the track, in path or not, and its metrics */
    const pfcw_track_state_t *tr = (track != NULL && track->confirmed) ? track : NULL;
    int on_path = tr != NULL && in_path(tr, own, c, &fl);
    int speed_ok = own->speed_mps >= c->operating_min_speed_mps && own->speed_mps <= c->operating_max_speed_mps;
    pfcw_ttc_result_t local;
    const pfcw_ttc_result_t *res = NULL;
    int have_metrics = 0;
    int32_t m[PFCW_WARN_NUM_METRICS] = {0};
    if (tr != NULL && on_path) {
        if (ttc != NULL) {
            res = ttc;
        } else {
            (void)pfcw_ttc_for_track(tr, &c->ttc, &local); /* the config was checked: always OK */
            res = &local;
        }
        if (speed_ok && tr->age_us >= c->confidence_min_track_age_us) {
            uint64_t vx = tr->var_x > 0 ? (uint64_t)tr->var_x << Q : 0u;
            int32_t sig = (int32_t)pfcw_isqrt64(vx);
            confident(range_of(tr), sig, own, res, c, m, &fl);
            have_metrics = 1;
        }
    }

    /* ---- FAULT has precedence over every warning */
    uint32_t level = st->level, reason = st->reason;
    int held = 0;
    int done = 0;
    if (st->level == PFCW_WARN_LEVEL_FAULT) {
        int recovered = cause == PFCW_WARN_REASON_NONE && st->has_healthy_since
                        && time_us - st->healthy_since_us >= c->fault_recovery_us;
        if (!recovered) {
            if (cause != PFCW_WARN_REASON_NONE) {
                st->reason = cause;
            }
            level = PFCW_WARN_LEVEL_FAULT;
            reason = st->reason;
            done = 1;
        } else {
            st->level = PFCW_WARN_LEVEL_NONE;
            st->entered_us = time_us;
            st->reason = PFCW_WARN_REASON_NONE;
            clear_active(st);
        }
    } else if (cause != PFCW_WARN_REASON_NONE) {
        st->level = PFCW_WARN_LEVEL_FAULT;
        st->entered_us = time_us;
        st->reason = cause;
        clear_active(st);
        level = PFCW_WARN_LEVEL_FAULT;
        reason = cause;
        done = 1;
    }

    if (!done) {
        /* ---- rules with hysteresis; a collision rule may only start on a TTC known to max_ttc_sigma */
        const pfcw_ttc_estimate_t *best = res != NULL ? &res->best : NULL;
        int ttc_sure = best != NULL && best->status == PFCW_TTC_STATUS_OK
                       && best->sigma_s <= c->confidence_max_ttc_sigma_s;
        uint32_t requested = PFCW_WARN_LEVEL_NONE, req_reason = PFCW_WARN_REASON_NONE;
        const pfcw_warn_level_params_t *lv[2] = {&c->collision, &c->preliminary};
        const uint32_t lvl[2] = {PFCW_WARN_LEVEL_COLLISION, PFCW_WARN_LEVEL_PRELIMINARY};
        for (int li = 0; li < 2; li++) {
            int may_start = ttc_sure || lvl[li] != PFCW_WARN_LEVEL_COLLISION;
            for (uint32_t i = 0; i < lv[li]->n_rules; i++) {
                const pfcw_warn_rule_t *r = &lv[li]->rules[i];
                int active = 0;
                if (have_metrics) {
                    int32_t v = m[r->metric - 1u];
                    active = st->active[li][i] ? !releases(r, v) : (may_start && fires(r, v));
                }
                st->active[li][i] = active ? 1u : 0u;
                if (active && lvl[li] > requested) {
                    requested = lvl[li];
                    req_reason = r->metric;
                }
            }
        }
        /* ---- levels with minimum hold times */
        if (requested > st->level || (requested < st->level && time_us - st->entered_us >= hold_of(c, st->level))) {
            st->level = requested; /* up at once, down once the level's hold is over */
            st->entered_us = time_us;
            st->reason = req_reason;
        } else if (requested == st->level) {
            st->reason = req_reason;
        } else {
            held = 1;
        }
        level = st->level;
        reason = st->reason;
    }

    const pfcw_ttc_estimate_t *b = res != NULL ? &res->best : NULL;
    out->time_us = time_us;
    out->level = level;
    out->reason = reason;
    out->held = held ? 1u : 0u;
    out->track_id = tr != NULL ? tr->track_id : 0u;
    out->in_path = on_path ? 1u : 0u;
    out->ttc_valid = (b != NULL && b->status == PFCW_TTC_STATUS_OK) ? 1u : 0u;
    out->ttc_s = b != NULL ? b->value_s : (int32_t)PFCW_TTC_TIME_INF;
    out->range_m = tr != NULL ? range_of(tr) : (int32_t)INF;
    out->closing_speed_mps = tr != NULL ? closing_of(tr) : 0;
    out->metrics_valid = have_metrics ? 1u : 0u;
    for (int i = 0; i < N_METRICS; i++) {
        out->metrics[i] = m[i]; /* all 0 unless have_metrics: m starts zeroed, only confident() writes it */
    }
    out->flags = fl;
    out->reserved = 0u;
    return PFCW_WARN_STATUS_OK;
}

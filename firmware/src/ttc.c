/* Time to collision in fixed point; see pfcw_ttc.h. The twin golden/fixed/ttc_q.py documents every step's
 * formats and bounds; the comments here say why where the C differs in form (types, shifts of signed values).
 * Bounds that keep every int64 product exact: rates, A and sigmas are clamped to +-PFCW_TTC_RATE_LIMIT
 * (2^30 in Q24, 64 1/s); variance inputs of the range TTC to PFCW_TTC_VAR_LIMIT (2^26 in Q16); max_ttc_s <= 64 s. */
#include "pfcw_ttc.h"

#define RATE_Q ((int)PFCW_Q_TTC_RATE_FRAC_BITS)
#define TIME_Q ((int)PFCW_Q_TTC_TIME_FRAC_BITS)
#define GAIN_Q ((int)PFCW_Q_TTC_GAIN_FRAC_BITS)
#define RATIO_Q ((int)PFCW_Q_TTC_RATIO_FRAC_BITS)
#define POS_Q ((int)PFCW_Q_TRACK_POS_FRAC_BITS)
#define VAR_Q ((int)PFCW_Q_TRACK_VAR_FRAC_BITS)
#define TRATE_Q ((int)PFCW_Q_TRACK_RATE_FRAC_BITS)
#define TRATE_VAR_Q ((int)PFCW_Q_TRACK_RATE_VAR_FRAC_BITS)
#define TIME_INF ((int32_t)PFCW_TTC_TIME_INF)
#define RATE_LIMIT ((int64_t)PFCW_TTC_RATE_LIMIT)
#define VAR_LIMIT ((int64_t)PFCW_TTC_VAR_LIMIT)

_Static_assert(RATE_Q >= TRATE_Q, "track rates convert to ttc rates by a left shift");

static int64_t min64(int64_t a, int64_t b) { return a < b ? a : b; }
static int64_t max64(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t abs64(int64_t a) { return a < 0 ? -a : a; } /* callers pass |a| < 2^63 */

/* a rate, acceleration or sigma into +-RATE_LIMIT, flagged: the products below rely on it */
static int32_t clamp_rate(int64_t x, pfcw_fx_flags_t *fl)
{
    if (x > RATE_LIMIT) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return (int32_t)RATE_LIMIT;
    }
    if (x < -RATE_LIMIT) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return (int32_t)-RATE_LIMIT;
    }
    return (int32_t)x;
}

static pfcw_ttc_estimate_t unusable(int32_t status)
{
    pfcw_ttc_estimate_t e = {status, TIME_INF, TIME_INF, 0, 0, 0u};
    return e;
}

int pfcw_ttc_config_ok(const pfcw_ttc_config_t *c)
{
    return c != NULL && c->max_ttc_s > 0 && (int64_t)c->max_ttc_s <= ((int64_t)PFCW_TTC_MAX_TTC_LIMIT_S << TIME_Q)
           && c->accel_significance_sigma >= 0 && c->accel_significance_sigma <= (64 << GAIN_Q)
           && c->use_range <= 1u && c->use_scale <= 1u && (c->use_range || c->use_scale);
}

static int32_t min_rate(const pfcw_ttc_config_t *c, pfcw_fx_flags_t *fl)
{
    /* 1 / max_ttc: Q16 one over Q16, shifted by 24 -> Q24 */
    return pfcw_div_q((int64_t)1 << TIME_Q, c->max_ttc_s, RATE_Q, fl);
}

pfcw_ttc_estimate_t pfcw_ttc_from_rate(int32_t rate, int32_t rate_sigma, int32_t rmin, pfcw_fx_flags_t *fl)
{
    pfcw_ttc_estimate_t e;
    if (!(rate > rmin)) {
        e.status = PFCW_TTC_STATUS_NO_CLOSING;
        e.value_s = TIME_INF;
        e.sigma_s = TIME_INF;
    } else {
        e.status = PFCW_TTC_STATUS_OK;
        e.value_s = pfcw_div_q((int64_t)1 << RATE_Q, rate, TIME_Q, fl);
        /* sigma / rate^2 as two divisions: the square would not fit beside the shift */
        int32_t q1 = pfcw_div_q(rate_sigma, rate, GAIN_Q, fl);
        e.sigma_s = pfcw_div_q(q1, rate, RATE_Q, fl);
    }
    e.rate_hz = rate;
    e.rate_sigma_hz = rate_sigma;
    e.has_rate = 1u;
    return e;
}

pfcw_ttc_estimate_t pfcw_ttc_from_range(int32_t range_q, int32_t closing_q, int32_t var_range, int32_t var_speed,
                                        int32_t cov, int32_t rmin, pfcw_fx_flags_t *fl)
{
    if (range_q <= 0) {
        return unusable(PFCW_TTC_STATUS_BAD_INPUT);
    }
    int64_t rho = clamp_rate(pfcw_div_q(closing_q, range_q, RATE_Q, fl), fl);
    int64_t vd = min64(max64(var_range, 0), VAR_LIMIT);
    int64_t vv = min64(max64(var_speed, 0), VAR_LIMIT);
    int64_t cv = min64(max64(cov, -VAR_LIMIT), VAR_LIMIT);
    int64_t rho2 = pfcw_rshift_round(rho * rho, RATE_Q);
    int64_t t3 = pfcw_rshift_round(rho2 * vd, RATE_Q);
    int64_t t2 = pfcw_rshift_round(rho * cv, RATE_Q);
    int64_t num = max64(vv - 2 * t2 + t3, 0);
    int64_t s = (int64_t)pfcw_isqrt64((uint64_t)num << POS_Q);
    int32_t sig = clamp_rate(pfcw_div_q(s, range_q, RATE_Q, fl), fl);
    return pfcw_ttc_from_rate((int32_t)rho, sig, rmin, fl);
}

static int32_t min_range_q(void)
{
    /* TTC_MIN_RANGE_UM in track_pos, truncated */
    return (int32_t)(((int64_t)PFCW_TTC_MIN_RANGE_UM << POS_Q) / 1000000);
}

static int32_t ratio_k(int64_t num, int64_t den, pfcw_fx_flags_t *fl)
{
    return clamp_rate(pfcw_div_q(num, den, RATE_Q, fl), fl);
}

/* v k (both ttc_rate Q24) clamped to +-RATE_LIMIT: a rate or sigma of the camera moved to the body origin. Out of
 * line: six call sites. */
__attribute__((noinline)) static int32_t scaled(int32_t v, int32_t k, pfcw_fx_flags_t *fl)
{
    return clamp_rate(pfcw_rshift_round((int64_t)v * k, RATE_Q), fl);
}

static pfcw_ttc_estimate_t to_body_origin(const pfcw_ttc_estimate_t *e, int32_t x_q, int32_t cam_x_q, int32_t rmin,
                                          pfcw_fx_flags_t *fl)
{
    if (!e->has_rate) {
        return *e;
    }
    int64_t ax = abs64(x_q);
    if (!(ax > min_range_q())) {
        return unusable(PFCW_TTC_STATUS_BAD_INPUT);
    }
    int32_t k = ratio_k(abs64((int64_t)x_q - cam_x_q), ax, fl);
    int32_t rate = scaled(e->rate_hz, k, fl);
    int32_t sig = scaled(e->rate_sigma_hz, k, fl);
    return pfcw_ttc_from_rate(rate, sig, rmin, fl);
}

static int bitlen64(uint64_t x)
{
    int n = 0;
    while (x != 0u) {
        x >>= 1;
        n++;
    }
    return n;
}

pfcw_ttc_estimate_t pfcw_ttc_fuse(const pfcw_ttc_estimate_t *a, const pfcw_ttc_estimate_t *b, int32_t rmin,
                                  pfcw_fx_flags_t *fl)
{
    const pfcw_ttc_estimate_t *in[2] = {a, b};
    const pfcw_ttc_estimate_t *have[2];
    int n_have = 0;
    for (int i = 0; i < 2; i++) {
        if (in[i]->has_rate && in[i]->rate_sigma_hz == 0) {
            return pfcw_ttc_from_rate(in[i]->rate_hz, 0, rmin, fl); /* noise-free input dominates */
        }
    }
    for (int i = 0; i < 2; i++) {
        if (in[i]->has_rate && in[i]->rate_sigma_hz > 0) {
            have[n_have++] = in[i];
        }
    }
    if (n_have == 0) {
        if (a->status == PFCW_TTC_STATUS_BAD_INPUT || b->status == PFCW_TTC_STATUS_BAD_INPUT) {
            return unusable(PFCW_TTC_STATUS_BAD_INPUT);
        }
        return unusable(PFCW_TTC_STATUS_TOO_FEW_SAMPLES);
    }
    if (n_have == 1) {
        return pfcw_ttc_from_rate(have[0]->rate_hz, have[0]->rate_sigma_hz, rmin, fl);
    }
    int64_t va = (int64_t)a->rate_sigma_hz * a->rate_sigma_hz;
    int64_t vb = (int64_t)b->rate_sigma_hz * b->rate_sigma_hz;
    int64_t tot = va + vb;
    int n = bitlen64((uint64_t)tot) - 32;
    if (n < 0) {
        n = 0;
    }
    int64_t alpha = pfcw_div_q(va >> n, tot >> n, RATIO_Q, fl);
    int64_t rate = a->rate_hz + pfcw_rshift_round(((int64_t)b->rate_hz - a->rate_hz) * alpha, RATIO_Q);
    /* the smaller variance's sigma times sqrt(1 - alpha) (a) or sqrt(alpha) (b) */
    const int use_a = va <= vb;
    const int64_t w = use_a ? ((int64_t)1 << RATIO_Q) - alpha : alpha;
    int64_t root = (int64_t)pfcw_isqrt64((uint64_t)w << RATIO_Q);
    int64_t sig = pfcw_rshift_round((use_a ? a : b)->rate_sigma_hz * root, RATIO_Q);
    return pfcw_ttc_from_rate(clamp_rate(rate, fl), clamp_rate(sig, fl), rmin, fl);
}

static int64_t clamp_e(int64_t x, pfcw_fx_flags_t *fl)
{
    const int64_t lim = (int64_t)1 << 30;
    if (x > lim) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return lim;
    }
    return x;
}

pfcw_ttc_estimate_t pfcw_ttc_ettc_from_rate(const pfcw_ttc_estimate_t *rate, int32_t accel, int32_t accel_sigma,
                                            int32_t corr, const pfcw_ttc_config_t *c, int32_t rmin,
                                            pfcw_fx_flags_t *fl)
{
    (void)rmin;
    if (!rate->has_rate) {
        return *rate;
    }
    int64_t rho = rate->rate_hz;
    if (rho <= 0 && accel <= 0) {
        return unusable(PFCW_TTC_STATUS_NO_CLOSING);
    }
    /* 2 A in Q48 by a multiply: a left shift of a negative value is undefined in C */
    int64_t disc = rho * rho + (int64_t)accel * ((int64_t)1 << (RATE_Q + 1));
    if (disc < 0) {
        return unusable(PFCW_TTC_STATUS_NO_COLLISION);
    }
    int64_t s = (int64_t)pfcw_isqrt64((uint64_t)disc);
    int64_t den = rho + s;
    if (den <= 0) {
        return unusable(PFCW_TTC_STATUS_NO_CLOSING);
    }
    int64_t t = pfcw_div_q((int64_t)2 << RATE_Q, den, TIME_Q, fl);
    if (t > c->max_ttc_s) {
        return unusable(PFCW_TTC_STATUS_NO_CLOSING);
    }
    int64_t ja = pfcw_rshift_round(t * t, TIME_Q + 1);
    int64_t e1 = clamp_e(pfcw_rshift_round(t * rate->rate_sigma_hz, TIME_Q), fl);
    int64_t e2 = clamp_e(pfcw_rshift_round(ja * accel_sigma, TIME_Q), fl);
    int64_t m = pfcw_rshift_round(e1 * corr, RATIO_Q);
    int64_t var = max64(e1 * e1 + e2 * e2 + 2 * m * e2, 0);
    int64_t root = (int64_t)pfcw_isqrt64((uint64_t)var);
    int32_t sigma;
    if (s == 0) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        sigma = TIME_INF;
    } else {
        sigma = pfcw_div_q(root, s, TIME_Q, fl);
    }
    int32_t r = pfcw_div_q((int64_t)1 << TIME_Q, t, RATE_Q, fl);
    int32_t q1 = pfcw_div_q(sigma, t, TIME_Q, fl);
    int32_t rs = clamp_rate(pfcw_div_q(q1, t, RATE_Q, fl), fl);
    pfcw_ttc_estimate_t e = {PFCW_TTC_STATUS_OK, (int32_t)t, sigma, clamp_rate(r, fl), rs, 1u};
    return e;
}

/* sqrt of a track_rate_var (Q28) as a ttc_rate sigma (Q24) */
static int32_t sqrt_var_rate(int32_t v, pfcw_fx_flags_t *fl)
{
    uint64_t x = v > 0 ? (uint64_t)v << TRATE_VAR_Q : 0u;
    return clamp_rate(pfcw_rshift_round((int64_t)pfcw_isqrt64(x), TRATE_VAR_Q - RATE_Q), fl);
}

static int32_t range_q(const pfcw_track_state_t *tr)
{
    int64_t a = abs64(tr->x_m);
    return (int32_t)min64(a, INT32_MAX);
}

static int32_t closing_q(int32_t x, int32_t v)
{
    return x >= 0 ? (int32_t)min64(-(int64_t)v, INT32_MAX) : v;
}

static void set_result(pfcw_ttc_result_t *out, uint32_t significant, uint32_t known, int32_t acc, int32_t acc_sig,
                       int32_t rate, int32_t rate_sig, uint32_t rate_known)
{
    out->accel_significant = significant;
    out->accel_known = known;
    out->accel_over_range_hz2 = acc;
    out->accel_over_range_sigma_hz2 = acc_sig;
    out->closing_rate_known = rate_known;
    out->closing_rate_hz = rate;
    out->closing_rate_sigma_hz = rate_sig;
}

pfcw_ttc_call_t pfcw_ttc_for_track(const pfcw_track_state_t *tr, const pfcw_ttc_config_t *c, pfcw_ttc_result_t *out)
{
    if (tr == NULL || c == NULL || out == NULL) {
        return PFCW_TTC_CALL_NULL_ARG;
    }
    if (!pfcw_ttc_config_ok(c)) {
        return PFCW_TTC_CALL_BAD_CONFIG;
    }
    pfcw_fx_flags_t fl = 0u;
    int32_t rmin = min_rate(c, &fl);
    int32_t d = range_q(tr);
    out->range = pfcw_ttc_from_range(d, closing_q(tr->x_m, tr->vx_mps), tr->var_x, tr->var_vx,
                                     (int32_t)min64(-(int64_t)tr->cov_x_vx, INT32_MAX), rmin, &fl);
    pfcw_ttc_estimate_t b_cam;
    if (tr->has_scale && tr->var_scale_rate >= 0) {
        int32_t rate_b = clamp_rate((int64_t)tr->scale_rate_hz * ((int64_t)1 << (RATE_Q - TRATE_Q)), &fl);
        b_cam = pfcw_ttc_from_rate(rate_b, sqrt_var_rate(tr->var_scale_rate, &fl), rmin, &fl);
    } else {
        b_cam = unusable(PFCW_TTC_STATUS_TOO_FEW_SAMPLES);
    }
    out->scale = to_body_origin(&b_cam, tr->x_m, tr->camera_x_m, rmin, &fl);
    pfcw_ttc_estimate_t off = unusable(PFCW_TTC_STATUS_TOO_FEW_SAMPLES);
    out->fused = pfcw_ttc_fuse(c->use_range ? &out->range : &off, c->use_scale ? &out->scale : &off, rmin, &fl);
    uint32_t cv_known = out->fused.has_rate;
    int32_t cv_rate = cv_known ? out->fused.rate_hz : 0;
    int32_t cv_sig = cv_known ? out->fused.rate_sigma_hz : 0;

    int have_src = 0;
    int32_t rate_e = 0, sig_r = 0, acc = 0, sig_a = 0, corr = 0;
    int32_t no_enhanced = PFCW_TTC_STATUS_TOO_FEW_SAMPLES; /* the enhanced TTC's status when it has no source */
    if (!(d > min_range_q())) {
        no_enhanced = PFCW_TTC_STATUS_BAD_INPUT;
    } else if (c->use_scale && tr->has_scale && tr->var_scale_ca_rate >= 0 && tr->var_scale_accel >= 0) {
        int32_t k = ratio_k(abs64((int64_t)tr->x_m - tr->camera_x_m), d, &fl);
        int64_t vr = tr->var_scale_ca_rate, va = tr->var_scale_accel, cov = tr->cov_scale_ca_rate_accel;
        int32_t rate_s = scaled(tr->scale_ca_rate_hz, k, &fl);
        int32_t acc_s = scaled(tr->scale_accel_hz2, k, &fl);
        if (k == 0 || (vr == 0 && va == 0)) {
            have_src = 1;
            rate_e = rate_s;
            acc = acc_s;
        } else if (vr * va - cov * cov > 0) {
            have_src = 1;
            rate_e = rate_s;
            acc = acc_s;
            sig_r = scaled(sqrt_var_rate((int32_t)vr, &fl), k, &fl);
            sig_a = scaled(sqrt_var_rate((int32_t)va, &fl), k, &fl);
            int64_t cr = pfcw_div_q(cov, (int64_t)pfcw_isqrt64((uint64_t)(vr * va)), RATIO_Q, &fl);
            corr = (int32_t)max64(-((int64_t)1 << RATIO_Q), min64((int64_t)1 << RATIO_Q, cr));
        }
    } else if (c->use_range && out->range.has_rate) {
        int32_t a_acc = clamp_rate(pfcw_div_q(closing_q(tr->x_m, tr->ax_mps2), d, RATE_Q, &fl), &fl);
        uint64_t vax = tr->var_ax > 0 ? (uint64_t)tr->var_ax << VAR_Q : 0u;
        int32_t sa = clamp_rate(pfcw_div_q((int64_t)pfcw_isqrt64(vax), d, RATE_Q, &fl), &fl);
        if (out->range.rate_sigma_hz == 0 && sa == 0) {
            have_src = 1;
            rate_e = out->range.rate_hz;
            acc = a_acc;
        } else if (out->range.rate_sigma_hz > 0 && sa > 0) {
            have_src = 1;
            rate_e = out->range.rate_hz;
            sig_r = out->range.rate_sigma_hz;
            acc = a_acc;
            sig_a = sa;
        }
    }
    if (!have_src) { /* a singular scale covariance leaves have_src 0 too */
        out->enhanced = unusable(no_enhanced);
        out->best = out->fused;
        set_result(out, 0u, 0u, 0, 0, cv_rate, cv_sig, cv_known);
        out->flags = fl;
        return PFCW_TTC_CALL_OK;
    }
    int significant = abs64(acc) > pfcw_rshift_round((int64_t)c->accel_significance_sigma * sig_a, GAIN_Q);
    pfcw_ttc_estimate_t rate_est = pfcw_ttc_from_rate(rate_e, sig_r, rmin, &fl);
    out->enhanced = pfcw_ttc_ettc_from_rate(&rate_est, acc, sig_a, corr, c, rmin, &fl);
    int use_enhanced = significant && out->fused.has_rate;
    out->best = use_enhanced ? out->enhanced : out->fused;
    if (use_enhanced) {
        set_result(out, 1u, 1u, acc, sig_a, rate_e, sig_r, 1u);
    } else {
        set_result(out, significant ? 1u : 0u, 1u, acc, sig_a, cv_rate, cv_sig, cv_known);
    }
    out->flags = fl;
    return PFCW_TTC_CALL_OK;
}

/* The plate tracker in fixed point; see pfcw_track.h. The twin golden/fixed/track_q.py states every step's
 * formats, bounds and the deviations from golden.track; the comments here say why where the C differs in
 * form (int64 intermediates, multiplies instead of left shifts of signed values, loops instead of lists). */
#include "pfcw_track.h"

#include <string.h>

#include "pfcw_fxmath.h"
#include "pfcw_fxtrig.h"

#define PQ ((int)PFCW_Q_TRACK_POS_FRAC_BITS)
#define AQ ((int)PFCW_Q_TRACK_ANGLE_FRAC_BITS)
#define CQ ((int)PFCW_Q_TRACK_COV_FRAC_BITS)
#define YQ ((int)PFCW_Q_TRACK_YAW_COV_FRAC_BITS)
#define RQ ((int)PFCW_Q_TRACK_RATIO_FRAC_BITS)
#define GQ ((int)PFCW_Q_TRACK_GAIN_FRAC_BITS)
#define DQ ((int)PFCW_Q_TRACK_DT_FRAC_BITS)
#define NQ ((int)PFCW_Q_TRACK_NOISE_FRAC_BITS)
#define PXQ ((int)PFCW_Q_TRACK_PX_FRAC_BITS)
#define SQ ((int)PFCW_Q_TRACK_SCORE_FRAC_BITS)
#define VQ ((int)PFCW_Q_TRACK_VAR_FRAC_BITS)
#define AVQ ((int)PFCW_Q_TRACK_ANGLE_VAR_FRAC_BITS)
#define TRQ ((int)PFCW_Q_TRACK_RATE_FRAC_BITS)
#define TRVQ ((int)PFCW_Q_TRACK_RATE_VAR_FRAC_BITS)
#define MAX_TRACKS ((int)PFCW_TRACK_MAX_TRACKS)
#define MAX_MEAS ((int)PFCW_TRACK_MAX_MEASUREMENTS)
#define PI ((int64_t)PFCW_TRACK_PI_Q24)
#define INNOV_LIMIT ((int64_t)1 << 30)
#define R_LIMIT ((int64_t)1 << 25) /* distances camera -> plate clamped to 512 m */
#define G_LIMIT ((int64_t)1 << 26) /* bias slope clamped to 1/16 per m (Q30) */
#define US INT64_C(1000000)
#define ONE(q) ((int64_t)1 << (q))

static int64_t min64(int64_t a, int64_t b) { return a < b ? a : b; }
static int64_t max64(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t abs64(int64_t a) { return a < 0 ? -a : a; }
static int64_t rr(int64_t x, int s) { return pfcw_rshift_round(x, s); }

/* x into +-lim with FX_SATURATED when outside. Out of line: inlined at its ~20 call sites each copy was some 40 B of
 * 64-bit compares and flag stores; lim (a power of two <= 2^31) as a uint32 keeps every argument in a register. */
__attribute__((noinline)) static int64_t clampf(int64_t x, uint32_t lim_u, pfcw_fx_flags_t *fl)
{
    const int64_t lim = lim_u;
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

/* a . b of int32 3-vectors, exact in int64 (each product < 2^62, the callers' sums < 2^63) */
static int64_t dot3(const int32_t a[3], const int32_t b[3])
{
    return (int64_t)a[0] * b[0] + (int64_t)a[1] * b[1] + (int64_t)a[2] * b[2];
}

/* clampf with its test inline, for the per-update and per-pair call sites (the out-of-line call costs some ten
 * instructions where the value is nearly always inside): x + lim in [0, 2 lim] as a uint64 is -lim <= x <= lim */
static inline __attribute__((always_inline)) int64_t clampf_hot(int64_t x, uint32_t lim, pfcw_fx_flags_t *fl)
{
    return (uint64_t)x + lim <= 2 * (uint64_t)lim ? x : clampf(x, lim, fl);
}

static int32_t fold_yaw(int64_t a)
{
    const int64_t half = PI / 2;
    if (a >= -ONE(30) && a <= ONE(30)) {
        /* every yaw of normal operation: the same floor modulo in int32 (a + half < 2^31), one sdiv instead of
         * the int64 division helper */
        int32_t m = ((int32_t)a + (int32_t)half) % (int32_t)PI;
        if (m < 0) {
            m += (int32_t)PI;
        }
        return m - (int32_t)half;
    }
    int64_t m = (a + half) % PI;
    if (m < 0) {
        m += PI; /* floor modulo, as Python's % */
    }
    return (int32_t)(m - half);
}

/* The stated ranges of config_ok as a table: one range code per 32-bit word of the config, in struct order (every
 * field is one 32-bit word). Every bound fits int32, so the tests are int32 compares; a uint32 word (the counts,
 * the image size) is read as int32, where 2^31 or more is negative and fails its range as it fails it unsigned. */
enum { K_POS, K_REF, K_REL, K_BIAS, K_COUNT, K_OFFS, K_CAM, K_FOCAL, K_SIZE };
#define R(lo, hi) {(lo), (uint32_t)(hi) - (uint32_t)(lo)}
static const struct {
    int32_t lo;
    uint32_t span; /* hi - lo: v in [lo, hi] is (uint32)(v - lo) <= span, one compare */
} cfg_range[] = {R(1, 1 << 24), R(1 << PQ, 1 << 24), R(1, 1 << (RQ - 2)), R(0, 16 << GQ), R(1, 1 << 12),
                 R(-(1 << 24), 1 << 24), R(-(1 << RQ), 1 << RQ), R(1, 1 << 30), R(1, 1 << 14)};
#undef R
#define CFG_WORDS (sizeof(pfcw_track_config_t) / sizeof(int32_t))
static const uint8_t cfg_kind[CFG_WORDS] = {
    K_REL, K_REF, K_POS, K_BIAS,                                         /* range_sigma_rel .. range_bias_sigmas */
    K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, K_POS, /* .. gate_chi2 */
    K_COUNT, K_COUNT, K_COUNT, K_OFFS, K_POS, K_COUNT, K_COUNT,          /* confirm_hits .. width_noise_memory */
    K_POS, K_POS, K_POS, K_POS, K_POS,                                   /* scale_cv_accel_psd .. hyp_switch */
    K_CAM, K_CAM, K_CAM, K_CAM, K_CAM, K_CAM, K_CAM, K_CAM, K_CAM,       /* cam_r */
    K_OFFS, K_OFFS, K_OFFS, K_FOCAL, K_FOCAL, K_CAM, K_CAM, K_SIZE, K_SIZE, /* cam_t, fx, fy, cx, cy, w, h */
};
#define CFG_AT(f, w) _Static_assert(offsetof(pfcw_track_config_t, f) == 4 * (w), "config_ok table: " #f)
CFG_AT(range_bias_sigmas, 3);
CFG_AT(bearing_sigma_rad, 4);
CFG_AT(gate_chi2, 16);
CFG_AT(confirm_hits, 17);
CFG_AT(view_margin_px, 20);
CFG_AT(width_sigma_px, 21);
CFG_AT(width_noise_prior_frames, 22);
CFG_AT(scale_cv_accel_psd, 24);
CFG_AT(hyp_switch, 28);
CFG_AT(cam_r, 29);
CFG_AT(cam_t, 38);
CFG_AT(cam_fx, 41);
CFG_AT(cam_cx, 43);
CFG_AT(cam_width, 45);
CFG_AT(cam_height, 46);
#undef CFG_AT
_Static_assert(sizeof(pfcw_track_config_t) == 4 * 47, "config_ok table: 47 words");

int pfcw_track_config_ok(const pfcw_track_config_t *c)
{
    if (c == NULL) {
        return 0;
    }
    const unsigned char *base = (const unsigned char *)c;
    for (size_t i = 0; i < CFG_WORDS; i++) {
        const int32_t v = *(const int32_t *)(const void *)(base + 4 * i); /* the word's own field (see above) */
        if ((uint32_t)v - (uint32_t)cfg_range[cfg_kind[i]].lo > cfg_range[cfg_kind[i]].span) {
            return 0;
        }
    }
    return c->confirm_hits <= c->confirm_window && c->hyp_step_max <= c->hyp_score_max
           && c->hyp_switch < c->hyp_score_max;
}

_Static_assert(PFCW_Q_POSE_ROT_FRAC_BITS == PFCW_Q_TRACK_RATIO_FRAC_BITS, "pose rotations are track_ratio");
_Static_assert(PFCW_Q_POSE_T_FRAC_BITS >= PFCW_Q_TRACK_POS_FRAC_BITS, "pose_t rounds down to track_pos");
_Static_assert(PFCW_Q_POSE_ERR_FRAC_BITS <= PFCW_Q_TRACK_PX_FRAC_BITS, "pose_err shifts up to track_px");

void pfcw_track_cand_from_pose(const int32_t R[3][3], const int32_t T[3], int32_t err, const pfcw_track_config_t *c,
                               pfcw_plate_cand_t *out, uint32_t *fl)
{
    if (R == NULL || T == NULL || c == NULL || out == NULL || fl == NULL) {
        return;
    }
    int64_t n[2];
    for (int i = 0; i < 2; i++) {
        n[i] = rr((int64_t)c->cam_r[i][0] * R[0][2] + (int64_t)c->cam_r[i][1] * R[1][2]
                  + (int64_t)c->cam_r[i][2] * R[2][2], RQ);
    }
    int64_t a = pfcw_atan2_q30(n[1], n[0], fl);
    out->yaw = fold_yaw(rr(a, (int)PFCW_Q_FXTRIG_ANGLE_FRAC_BITS - AQ));
    for (int i = 0; i < 3; i++) {
        out->t[i] = (int32_t)rr(T[i], (int)PFCW_Q_POSE_T_FRAC_BITS - PQ);
    }
    /* a multiply, not a shift: err may be negative in a malformed input */
    out->reproj = pfcw_sat32((int64_t)err * ((int64_t)1 << (PXQ - (int)PFCW_Q_POSE_ERR_FRAC_BITS)), fl);
}

static int meas_ok(const pfcw_plate_meas_t *m)
{
    if (m->n_cand < 1u || m->n_cand > 2u || m->width_px <= 0) {
        return 0;
    }
    for (uint32_t i = 0; i < m->n_cand; i++) {
        if (m->cand[i].t[2] <= 0 || m->cand[i].reproj < 0) {
            return 0;
        }
    }
    return 1;
}

/* ---- observation ---- */

typedef struct obs {
    uint32_t key;
    int n;
    int32_t p[2][3];
    int32_t yaw[2];
    int32_t err[2];
    int32_t C[3][3];
    int32_t yaw_var;
    int32_t width_px;
    int32_t depth;
} obs_t;

/* the range-proportional sigma rel r^2 / ref (track_pos) before its floor, and *rsq = r^2 (Q16); r <= 2^25 */
static int64_t range_s(const pfcw_track_config_t *c, int32_t r, int64_t *rsq)
{
    pfcw_fx_flags_t unused = 0u; /* ref_range_m >= 1: never flags */
    *rsq = rr((int64_t)r * r, PQ);
    return rr(pfcw_div_round(*rsq * c->range_sigma_rel_at_ref, c->ref_range_m, &unused), RQ - PQ);
}

static int64_t range_sigma(const pfcw_track_config_t *c, int32_t r)
{
    int64_t rsq;
    return max64(c->range_sigma_min_m, range_s(c, r, &rsq));
}

static void observe(const pfcw_plate_meas_t *m, const pfcw_track_config_t *c, obs_t *ob, pfcw_fx_flags_t *fl)
{
    int order[2] = {0, 1};
    ob->n = (int)m->n_cand;
    if (ob->n == 2 && m->cand[1].reproj < m->cand[0].reproj) {
        order[0] = 1; /* stable: equal errors keep their order */
        order[1] = 0;
    }
    for (int k = 0; k < ob->n; k++) {
        const pfcw_plate_cand_t *cd = &m->cand[order[k]];
        for (int i = 0; i < 3; i++) {
            ob->p[k][i] = pfcw_sat32(rr(dot3(c->cam_r[i], cd->t), RQ) + c->cam_t[i], fl);
        }
        ob->yaw[k] = cd->yaw;
        ob->err[k] = cd->reproj;
    }
    const int32_t *T = m->cand[order[0]].t;
    uint64_t ss = (uint64_t)((int64_t)T[0] * T[0]) + (uint64_t)((int64_t)T[1] * T[1])
                  + (uint64_t)((int64_t)T[2] * T[2]);
    const int32_t r = (int32_t)min64(pfcw_isqrt64(ss), R_LIMIT);
    /* u and w are int32 (div_q's result; w clamped to +-2^30): their products are 32 x 32 -> 64 */
    int32_t u[3] = {0, 0, 0};
    if (r > 0) {
        for (int i = 0; i < 3; i++) {
            u[i] = pfcw_div_q(T[i], r, RQ, fl);
        }
    }
    int32_t w[3];
    for (int i = 0; i < 3; i++) {
        w[i] = (int32_t)clampf(rr(dot3(c->cam_r[i], u), RQ), ONE(RQ), fl);
    }
    int64_t s_r = range_sigma(c, r);
    const int32_t s_t = (int32_t)rr((int64_t)c->bearing_sigma_rad * r, AQ); /* <= 2^25 */
    int32_t vr = pfcw_sat32(rr(s_r * s_r, 2 * PQ - CQ), fl);
    int32_t vt = pfcw_sat32(rr((int64_t)s_t * s_t, 2 * PQ - CQ), fl);
    int64_t dv = (int64_t)vr - vt;
    for (int i = 0; i < 3; i++) {
        for (int j = i; j < 3; j++) {
            int64_t ww = rr((int64_t)w[i] * w[j], RQ);
            int64_t v = rr(ww * dv, RQ) + (i == j ? vt : 0);
            ob->C[i][j] = ob->C[j][i] = pfcw_sat32(v, fl);
        }
    }
    int32_t ratio = pfcw_div_q(r, c->yaw_ref_range_m, GQ, fl);
    if (ratio < ONE(GQ)) {
        ratio = ONE(GQ);
    }
    int32_t ys = pfcw_sat32(rr((int64_t)c->yaw_sigma_rad * ratio, GQ), fl);
    ob->yaw_var = pfcw_sat32(rr((int64_t)ys * ys, 2 * AQ - YQ), fl);
    ob->key = m->key;
    ob->width_px = m->width_px;
    ob->depth = T[2];
}

/* ---- Kalman pieces ---- */

/* dt (track_dt Q30, 0 .. 1 s) and its powers, all <= 2^30: int32, their products 32 x 32 -> 64; d[6] = h =
 * dt^2 / 2. Once a frame: every filter of every track shares them. */
#define DT_POWS 7
static void dt_pow(int32_t dt, int32_t d[DT_POWS])
{
    d[0] = (int32_t)ONE(DQ);
    d[1] = dt;
    for (int i = 2; i < 6; i++) {
        d[i] = (int32_t)rr((int64_t)d[i - 1] * dt, DQ);
    }
    d[6] = (int32_t)rr(d[2], 1);
}

static int64_t qterm(int32_t q, int32_t dn, int64_t cdiv)
{
    pfcw_fx_flags_t unused = 0u; /* cdiv > 0: never flags */
    return pfcw_div_round((int64_t)q * dn, cdiv, &unused);
}

/* Row j of F times the vector a[0], a[s], .., a[(n - 1) s]; F is the lower-right n x n block of
 * [[1, dt, dt^2 / 2], [0, 1, dt], [0, 0, 1]] (h = dt^2 / 2), so one function serves the CA (n = 3) and CV (n = 2)
 * models. */
static inline __attribute__((always_inline)) int64_t f_row(const int32_t *a, int s, int n, int j, int32_t dt, int32_t h)
{
    int64_t v = a[j * s];
    if (j + 1 < n) {
        v += rr((int64_t)a[(j + 1) * s] * dt, DQ);
    }
    if (j + 2 < n) {
        v += rr((int64_t)a[(j + 2) * s] * h, DQ);
    }
    return v;
}

/* x = F x, P = F P F^T + Q of the constant-acceleration (n = 3: x, v, a) or constant-velocity (n = 2: x, v) model,
 * one body for both: the CV model is the CA model's last two states, the same F rows and the same Q terms q dt^e / c
 * (CA: dt^5/20, dt^4/8, dt^3/6, dt^3/3, dt^2/2, dt; CV: dt^3/3, dt^2/2, dt). P is row-major n x n; d: dt_pow. */
static inline __attribute__((always_inline)) void predict_n(int32_t *x, int32_t *P, const int n, const int32_t *d,
                                                           int32_t q, int qq, int pq, pfcw_fx_flags_t *fl)
{
    static const uint8_t qdiv[3][3] = {{20, 8, 6}, {8, 3, 2}, {6, 2, 1}};
    const int32_t dt = d[1], h = d[6];
    for (int i = 0; i + 1 < n; i++) { /* x[i] reads only x[i + 1 ..]: in place, top down */
        x[i] = pfcw_sat32(f_row(x, 1, n, i, dt, h), fl);
    }
    int32_t A[9]; /* F P; its last row is P's */
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            A[i * n + j] = i + 1 < n ? pfcw_sat32(f_row(P + j, n, n, i, dt, h), fl) : P[i * n + j];
        }
    }
    const int o = 3 - n;
    const int sh = qq + DQ - pq;
    for (int i = 0; i < n; i++) {
        for (int j = i; j < n; j++) {
            int64_t v = f_row(A + i * n, 1, n, j, dt, h)
                        + rr(qterm(q, d[5 - (i + o) - (j + o)], qdiv[i + o][j + o]), sh);
            P[i * n + j] = P[j * n + i] = pfcw_sat32(v, fl);
        }
    }
    for (int i = 0; i < n; i++) {
        P[i * n + i] = (int32_t)max64(P[i * n + i], 0);
    }
}

static int64_t update_first(int32_t *x, int32_t *P, int n, int64_t innov, int64_t r, pfcw_fx_flags_t *fl)
{
    const int32_t nu = (int32_t)clampf_hot(innov, INNOV_LIMIT, fl); /* |nu| <= 2^30, P int32: 32 x 32 -> 64 products */
    int64_t s = (int64_t)P[0] + r;
    int32_t col[3];
    for (int i = 0; i < n; i++) {
        col[i] = P[i * n];
    }
    for (int i = 0; i < n; i++) {
        x[i] = pfcw_sat32(x[i] + pfcw_div_round((int64_t)col[i] * nu, s, fl), fl);
    }
    for (int i = 0; i < n; i++) {
        for (int j = i; j < n; j++) {
            int32_t v = pfcw_sat32(P[i * n + j] - pfcw_div_round((int64_t)col[i] * col[j], s, fl), fl);
            P[i * n + j] = P[j * n + i] = v;
        }
    }
    for (int i = 0; i < n; i++) {
        P[i * n + i] = (int32_t)max64(P[i * n + i], 0);
    }
    return s;
}

/* ---- scale filters ---- */

/* noise_w is int64: scale_init passes prior frames << 24 (up to 2^36) unsaturated */
static int32_t var_z(int64_t noise_w, int32_t noise_sum, int32_t w, int32_t k0, pfcw_fx_flags_t *fl)
{
    int32_t n2 = pfcw_div_q(noise_sum, noise_w, NQ, fl);
    int32_t zm = pfcw_div_q(k0, w, PQ, fl);
    int32_t a = pfcw_div_q(zm, w, 20, fl);
    int32_t a2 = pfcw_sat32(rr((int64_t)a * a, 20), fl);
    return pfcw_sat32(rr((int64_t)n2 * a2, NQ + 20 - CQ), fl);
}

static int32_t sq(int32_t sig, int src_q, int dst_q, pfcw_fx_flags_t *fl)
{
    return pfcw_sat32(rr((int64_t)sig * sig, 2 * src_q - dst_q), fl);
}

/* *s zeroed by the caller (kalman_init); vv, va: the initial speed and acceleration variances (track_cov) */
static void scale_init(pfcw_track_scale_t *s, const pfcw_track_config_t *c, const obs_t *ob, int32_t vv, int32_t va,
                       pfcw_fx_flags_t *fl)
{
    const int32_t w = ob->width_px;
    const int32_t k0 = pfcw_sat32(rr((int64_t)w * ob->depth, PXQ), fl);
    int64_t nw = (int64_t)c->width_noise_prior_frames << NQ;
    int32_t ns = pfcw_sat32((int64_t)c->width_noise_prior_frames * rr((int64_t)c->width_sigma_px * c->width_sigma_px,
                                                                       2 * PXQ - NQ), fl);
    int32_t vz = var_z(nw, ns, w, k0, fl);
    int32_t z0 = pfcw_div_q(k0, w, PQ, fl);
    s->k0 = s->k = k0;
    s->noise_w = (int32_t)nw;
    s->noise_sum = ns;
    s->cv[0] = s->ca[0] = z0;
    s->P_cv[0] = s->P_ca[0] = vz;
    s->P_cv[3] = s->P_ca[4] = vv;
    s->P_ca[8] = va;
}

/* the two models as their own functions: with n a constant gcc unrolls the loops (one generic copy cost ~4k
 * instructions a frame more) */
static void predict_ca(int32_t x[3], int32_t P[9], const int32_t *d, int32_t q, int qq, int pq, pfcw_fx_flags_t *fl)
{
    predict_n(x, P, 3, d, q, qq, pq, fl);
}

static void predict_cv(int32_t x[2], int32_t P[4], const int32_t *d, int32_t q, int qq, int pq, pfcw_fx_flags_t *fl)
{
    predict_n(x, P, 2, d, q, qq, pq, fl);
}

static void scale_predict(pfcw_track_scale_t *s, const pfcw_track_config_t *c, const int32_t *d, pfcw_fx_flags_t *fl)
{
    int32_t rho = s->k > 0 ? pfcw_div_q(s->k0, s->k, 24, fl) : (int32_t)ONE(24);
    int32_t rho2 = pfcw_sat32(rr((int64_t)rho * rho, 24), fl);
    int32_t q_cv = pfcw_sat32(rr((int64_t)c->scale_cv_accel_psd * rho2, 24), fl);
    int32_t q_ca = pfcw_sat32(rr((int64_t)c->scale_jerk_psd * rho2, 24), fl);
    predict_cv(s->cv, s->P_cv, d, q_cv, GQ, CQ, fl);
    predict_ca(s->ca, s->P_ca, d, q_ca, GQ, CQ, fl);
}

static void scale_update(pfcw_track_scale_t *s, const pfcw_track_config_t *c, const obs_t *ob, pfcw_fx_flags_t *fl)
{
    /* every operand below is an int32 (div_q, sat32, clamped or a field): 32 x 32 -> 64 products */
    const int32_t w = ob->width_px;
    const int32_t r = var_z(s->noise_w, s->noise_sum, w, s->k0, fl);
    const int32_t zm = pfcw_div_q(s->k0, w, PQ, fl);
    int64_t nu = (int64_t)zm - s->cv[0];
    const int32_t b = zm > 0 ? pfcw_div_q(w, zm, 24, fl) : 0;
    const int32_t nuc = (int32_t)clampf(nu, INNOV_LIMIT, fl);
    const int32_t nu_px = (int32_t)clampf(rr((int64_t)nuc * b, 24), ONE(24), fl);
    const int32_t frac = pfcw_div_q(r, (int64_t)s->P_cv[0] + r, RQ, fl);
    int32_t sample = pfcw_sat32(rr(rr((int64_t)nu_px * nu_px, 2 * PXQ - NQ) * frac, RQ), fl);
    const uint32_t mem = c->width_noise_memory_frames;
    const int32_t lam = pfcw_div_q((int64_t)mem - 1, mem, RQ, fl);
    s->noise_w = pfcw_sat32(rr((int64_t)lam * s->noise_w, RQ) + ONE(NQ), fl);
    s->noise_sum = pfcw_sat32(rr((int64_t)lam * s->noise_sum, RQ) + sample, fl);
    (void)update_first(s->cv, s->P_cv, 2, nu, r, fl);
    (void)update_first(s->ca, s->P_ca, 3, (int64_t)zm - s->ca[0], r, fl);
    s->k = pfcw_sat32(rr((int64_t)w * ob->depth, PXQ), fl);
}

static int32_t rate_var(int32_t p00, int32_t p01, int32_t p11, int64_t rho_in, int32_t z, pfcw_fx_flags_t *fl)
{
    const int32_t rho = (int32_t)clampf(rho_in, ONE(27), fl); /* int32 operands: 32 x 32 -> 64 products */
    const int32_t rsq = (int32_t)rr((int64_t)rho * rho, 24);  /* <= 2^30 */
    int64_t num = p11 - 2 * rr((int64_t)rho * p01, 24) + rr((int64_t)rsq * p00, 24);
    int32_t v1 = pfcw_div_q(pfcw_sat32(num, fl), z, PQ, fl);
    return pfcw_div_q(v1, z, TRVQ - CQ + PQ, fl);
}

typedef struct scale_est {
    int32_t rate, v_rate, rate_a, v_rate_a, acc, v_acc, cov, noise;
} scale_est_t;

static int scale_estimate(const pfcw_track_scale_t *s, scale_est_t *e, pfcw_fx_flags_t *fl)
{
    const int32_t z = s->cv[0], dz = s->cv[1];
    const int32_t za = s->ca[0], dza = s->ca[1], ddza = s->ca[2];
    if (!(z > 0 && za > 0)) {
        const scale_est_t none = {0, 0, 0, 0, 0, 0, 0, 0};
        *e = none;
        return 0;
    }
    e->rate = pfcw_div_q(-(int64_t)dz, z, TRQ, fl);
    e->v_rate = rate_var(s->P_cv[0], s->P_cv[1], s->P_cv[3], -(int64_t)e->rate, z, fl);
    e->rate_a = pfcw_div_q(-(int64_t)dza, za, TRQ, fl);
    e->acc = pfcw_div_q(-(int64_t)ddza, za, TRQ, fl);
    e->v_rate_a = rate_var(s->P_ca[0], s->P_ca[1], s->P_ca[4], -(int64_t)e->rate_a, za, fl);
    e->v_acc = rate_var(s->P_ca[0], s->P_ca[2], s->P_ca[8], -(int64_t)e->acc, za, fl);
    const int32_t ra = (int32_t)clampf(-(int64_t)e->rate_a, ONE(27), fl);
    const int32_t al = (int32_t)clampf(-(int64_t)e->acc, ONE(27), fl);
    const int32_t raal = (int32_t)rr((int64_t)ra * al, 24); /* <= 2^30 */
    int64_t num = rr((int64_t)raal * s->P_ca[0], 24) - rr((int64_t)ra * s->P_ca[2], 24)
                  - rr((int64_t)al * s->P_ca[1], 24) + s->P_ca[5];
    int32_t v1 = pfcw_div_q(pfcw_sat32(num, fl), za, PQ, fl);
    e->cov = pfcw_div_q(v1, za, TRVQ - CQ + PQ, fl);
    int32_t n2 = pfcw_div_q(s->noise_sum, s->noise_w, NQ, fl);
    uint64_t arg = n2 > 0 ? (uint64_t)n2 << NQ : 0u;
    e->noise = (int32_t)rr((int64_t)pfcw_isqrt64(arg), NQ - PXQ);
    return 1;
}

/* ---- the Kalman estimator ---- */

static void kalman_init(pfcw_track_kalman_t *e, const pfcw_track_config_t *c, const obs_t *ob, pfcw_fx_flags_t *fl)
{
    const int32_t *p = ob->p[0];
    memset(e, 0, sizeof *e); /* every state and covariance not set below is 0, the score and hypothesis too */
    const int32_t vv = sq(c->init_speed_sigma_mps, PQ, CQ, fl); /* shared with the scale filters */
    const int32_t va = sq(c->init_accel_sigma_mps2, PQ, CQ, fl);
    e->lon[0] = p[0];
    e->P_lon[0] = ob->C[0][0];
    e->P_lon[4] = vv;
    e->P_lon[8] = va;
    e->lat[0] = p[1];
    e->P_lat[0] = ob->C[1][1];
    e->P_lat[3] = sq(c->init_lateral_speed_sigma_mps, PQ, CQ, fl);
    e->z = p[2];
    e->P_z = ob->C[2][2];
    int32_t yr = sq(c->init_yaw_rate_sigma_rps, AQ, YQ, fl);
    e->yaw[0][0] = ob->yaw[0];
    e->yaw[1][0] = ob->n > 1 ? ob->yaw[1] : ob->yaw[0];
    for (int h = 0; h < 2; h++) {
        e->P_yaw[h][0] = ob->yaw_var;
        e->P_yaw[h][3] = yr;
    }
    scale_init(&e->scale, c, ob, vv, va, fl);
}

/* d: dt_pow of the frame interval */
static void kalman_predict(pfcw_track_kalman_t *e, const pfcw_track_config_t *c, const int32_t *d, pfcw_fx_flags_t *fl)
{
    predict_ca(e->lon, e->P_lon, d, c->jerk_psd, GQ, CQ, fl);
    scale_predict(&e->scale, c, d, fl);
    predict_cv(e->lat, e->P_lat, d, c->lateral_accel_psd, GQ, CQ, fl);
    e->P_z = pfcw_sat32((int64_t)e->P_z + rr((int64_t)c->height_rate_psd * d[1], GQ + DQ - CQ), fl);
    for (int h = 0; h < 2; h++) {
        predict_cv(e->yaw[h], e->P_yaw[h], d, c->yaw_accel_psd, AQ, YQ, fl);
    }
}

static int64_t yaw_cost(const pfcw_track_kalman_t *e, int h, int32_t y, int32_t r, pfcw_fx_flags_t *fl)
{
    const int32_t d = fold_yaw((int64_t)y - e->yaw[h][0]);
    return pfcw_div_q(rr((int64_t)d * d, 2 * AQ - YQ), (int64_t)e->P_yaw[h][0] + r, GQ, fl);
}

static int64_t yaw_update(pfcw_track_kalman_t *e, int h, int32_t y, int32_t r, pfcw_fx_flags_t *fl)
{
    const int32_t innov = fold_yaw((int64_t)y - e->yaw[h][0]);
    int64_t s = update_first(e->yaw[h], e->P_yaw[h], 2, innov, r, fl);
    e->yaw[h][0] = fold_yaw(e->yaw[h][0]);
    return pfcw_div_q(rr((int64_t)innov * innov, 2 * AQ - YQ), s, GQ, fl);
}

static void kalman_update(pfcw_track_kalman_t *e, const pfcw_track_config_t *c, const obs_t *ob, pfcw_fx_flags_t *fl)
{
    const int32_t r = ob->yaw_var;
    const int64_t lim = c->hyp_step_max;
    int64_t step;
    int pick[2] = {0, 1};
    int h1 = 0;
    if (ob->n == 2) {
        int64_t straight = yaw_cost(e, 0, ob->yaw[0], r, fl) + yaw_cost(e, 1, ob->yaw[1], r, fl);
        int64_t crossed = yaw_cost(e, 0, ob->yaw[1], r, fl) + yaw_cost(e, 1, ob->yaw[0], r, fl);
        if (!(straight <= crossed)) {
            pick[0] = 1;
            pick[1] = 0;
        }
        int64_t nis[2];
        for (int h = 0; h < 2; h++) {
            nis[h] = yaw_update(e, h, ob->yaw[pick[h]], r, fl);
        }
        const int32_t ea = (int32_t)clampf(ob->err[pick[0]], ONE(20), fl);
        const int32_t eb = (int32_t)clampf(ob->err[pick[1]], ONE(20), fl);
        int64_t s2 = (int64_t)c->reproj_sigma_px * c->reproj_sigma_px;
        step = pfcw_div_q(4 * ((int64_t)ea * ea - (int64_t)eb * eb), s2, SQ, fl) + rr(nis[0] - nis[1], 1);
        step = max64(-lim, min64(lim, step));
    } else {
        h1 = yaw_cost(e, 0, ob->yaw[0], r, fl) <= yaw_cost(e, 1, ob->yaw[0], r, fl) ? 0 : 1;
        (void)yaw_update(e, h1, ob->yaw[0], r, fl);
        step = h1 == 0 ? -lim : lim;
    }
    e->score = (int32_t)max64(-(int64_t)c->hyp_score_max, min64(c->hyp_score_max, (int64_t)e->score + step));
    if (e->active == 0u && e->score > c->hyp_switch) {
        e->active = 1u;
    } else if (e->active == 1u && e->score < -c->hyp_switch) {
        e->active = 0u;
    }
    int chosen;
    if (ob->n == 2) {
        chosen = pick[e->active];
    } else {
        chosen = 0; /* the only candidate, whichever hypothesis it went to */
    }
    const int32_t *p = ob->p[chosen];
    (void)update_first(e->lon, e->P_lon, 3, (int64_t)p[0] - e->lon[0], ob->C[0][0], fl);
    (void)update_first(e->lat, e->P_lat, 2, (int64_t)p[1] - e->lat[0], ob->C[1][1], fl);
    (void)update_first(&e->z, &e->P_z, 1, (int64_t)p[2] - e->z, ob->C[2][2], fl);
    scale_update(&e->scale, c, ob, fl);
}

/* ---- tracker ---- */

void pfcw_track_init(pfcw_tracker_t *trk)
{
    if (trk == NULL) {
        return;
    }
    trk->time_us = 0;
    trk->has_time = 0u;
    trk->next_id = 1u;
    trk->n_tracks = 0u;
}

uint32_t pfcw_track_tracker_bytes(void) { return (uint32_t)sizeof(pfcw_tracker_t); }

/* 1 and *d2 (Q16) when the pair has a gate, else 0 */
static int gate_d2(const pfcw_track_slot_t *tr, const obs_t *ob, int64_t *d2, pfcw_fx_flags_t *fl)
{
    int64_t s00 = (int64_t)tr->est.P_lon[0] + ob->C[0][0];
    const int32_t s01 = ob->C[0][1];
    int64_t s11 = (int64_t)tr->est.P_lat[0] + ob->C[1][1];
    if (s00 <= 0) {
        return 0;
    }
    /* d0, d1 (clamped to 2^30), s01 and ratio are int32: 32 x 32 -> 64 products */
    const int32_t d0 = (int32_t)clampf_hot((int64_t)ob->p[0][0] - tr->est.lon[0], INNOV_LIMIT, fl);
    const int32_t d1 = (int32_t)clampf_hot((int64_t)ob->p[0][1] - tr->est.lat[0], INNOV_LIMIT, fl);
    int64_t s11p = s11 - pfcw_div_round((int64_t)s01 * s01, s00, fl);
    if (s11p <= 0) {
        return 0;
    }
    const int32_t ratio = pfcw_div_q(s01, s00, 24, fl);
    int64_t e1 = d1 - rr((int64_t)ratio * d0, 24);
    const int64_t lim = ONE(31);
    int64_t t[2];
    const int64_t e[2] = {d0, e1}, s[2] = {s00, s11p};
    for (int i = 0; i < 2; i++) {
        int64_t root = (int64_t)pfcw_isqrt64((uint64_t)s[i] << CQ);
        int64_t v = root > 0 ? pfcw_div_round(e[i] * ONE(20), root, fl) : lim;
        t[i] = min64(abs64(v), lim);
    }
    *d2 = rr(t[0] * t[0], GQ) + rr(t[1] * t[1], GQ);
    return 1;
}

static int outside_view(const pfcw_track_slot_t *tr, const pfcw_track_config_t *c, pfcw_fx_flags_t *fl)
{
    const pfcw_track_kalman_t *e = &tr->est;
    int64_t pb[3] = {(int64_t)e->lon[0] - c->cam_t[0], (int64_t)e->lat[0] - c->cam_t[1], (int64_t)e->z - c->cam_t[2]};
    int64_t P[3];
    for (int i = 0; i < 3; i++) {
        P[i] = rr(c->cam_r[0][i] * pb[0] + c->cam_r[1][i] * pb[1] + c->cam_r[2][i] * pb[2], RQ);
    }
    if (P[2] <= ((int64_t)PFCW_TRACK_MIN_DEPTH_UM << PQ) / US) {
        return 1;
    }
    /* the pixel column (k = 0) and row (k = 1) against the image, in one loop */
    const int32_t f[2] = {c->cam_fx, c->cam_fy}, ctr[2] = {c->cam_cx, c->cam_cy};
    const uint32_t size[2] = {c->cam_width, c->cam_height};
    int64_t half = rr(tr->last_width, 1);
    int64_t m = (int64_t)c->view_margin_px - half;
    int64_t h = ONE(PXQ - 1);
    int out = 0;
    for (int k = 0; k < 2; k++) { /* both always computed: each may raise flags */
        int64_t q = clampf(pfcw_div_round(P[k] * ONE(24), P[2], fl), ONE(31), fl);
        int64_t uv = rr(q * f[k], 24) + ctr[k];
        out |= uv < -h - m || uv > ((int64_t)size[k] << PXQ) - h + m;
    }
    return out;
}

static void state_of(const pfcw_track_slot_t *tr, const pfcw_track_config_t *c, int64_t t_us, pfcw_track_state_t *o,
                     pfcw_fx_flags_t *fl)
{
    const pfcw_track_kalman_t *e = &tr->est;
    const int32_t x = e->lon[0], vx = e->lon[1], ax = e->lon[2];
    int64_t dx = (int64_t)x - c->cam_t[0], dy = (int64_t)e->lat[0] - c->cam_t[1], dz = (int64_t)e->z - c->cam_t[2];
    /* r <= 2^25 and the clamped g, vx, ax, b's are int32: their products are 32 x 32 -> 64 */
    const int32_t r = (int32_t)min64(pfcw_isqrt64((uint64_t)(dx * dx) + (uint64_t)(dy * dy) + (uint64_t)(dz * dz)),
                                     R_LIMIT);
    int64_t rsq;
    int64_t s = range_s(c, r, &rsq);
    const int32_t kb = c->range_bias_sigmas;
    int64_t b, b1, b2;
    if (s <= c->range_sigma_min_m) {
        b = rr((int64_t)kb * c->range_sigma_min_m, GQ);
        b1 = b2 = 0;
    } else {
        const int32_t g = (int32_t)clampf(pfcw_div_round((int64_t)kb * c->range_sigma_rel_at_ref, c->ref_range_m, fl),
                                          G_LIMIT, fl);
        b = rr(g * rsq, RQ);
        const int32_t gr = (int32_t)rr((int64_t)g * r, RQ); /* |gr| <= 2^21 */
        const int32_t vxc = (int32_t)clampf(vx, ONE(24), fl); /* one clamp for its three uses: same value, flag */
        b1 = rr(2 * ((int64_t)gr * vxc), PQ);
        int64_t inner = rr((int64_t)vxc * vxc, PQ) + rr((int64_t)r * (int32_t)clampf(ax, ONE(24), fl), PQ);
        if (inner > ONE(35) || inner < -ONE(35)) { /* clampf to +-2^35, beyond its uint32 limit */
            *fl |= PFCW_FX_STATUS_SATURATED;
            inner = inner > 0 ? ONE(35) : -ONE(35);
        }
        b2 = rr(2 * g * inner, RQ);
    }
    int sh = CQ - VQ;
    const int32_t bc_ = (int32_t)clampf(b, ONE(30), fl), b1c = (int32_t)clampf(b1, ONE(30), fl),
                  b2c = (int32_t)clampf(b2, ONE(30), fl);
    int64_t bb = rr((int64_t)bc_ * bc_, PQ);
    int64_t b11 = rr((int64_t)b1c * b1c, PQ);
    int64_t b22 = rr((int64_t)b2c * b2c, PQ);
    int64_t bcv = rr((int64_t)bc_ * b1c, PQ);
    scale_est_t se;
    int has = scale_estimate(&e->scale, &se, fl);
    uint32_t a = e->active;
    o->time_us = t_us;
    o->age_us = t_us - tr->born_us;
    o->track_id = tr->id;
    o->confirmed = tr->confirmed;
    o->measured = tr->measured;
    o->key = tr->key;
    o->age_frames = tr->age;
    o->hits = tr->hits;
    o->misses = tr->misses;
    o->has_scale = has ? 1u : 0u;
    o->x_m = (int32_t)x;
    o->y_m = e->lat[0];
    o->z_m = e->z;
    o->vx_mps = (int32_t)vx;
    o->ax_mps2 = (int32_t)ax;
    o->vy_mps = e->lat[1];
    o->yaw_rad = e->yaw[a][0];
    o->yaw_rate_rps = e->yaw[a][1];
    /* var_x, var_vx, cov_x_vx, var_ax: P_lon entries 0, 4, 1, 8 plus their bias terms, in one loop */
    static const uint8_t lon_ix[4] = {0, 4, 1, 8};
    const int64_t bias[4] = {bb, b11, bcv, b22};
    int32_t var[4];
    for (int k = 0; k < 4; k++) {
        var[k] = pfcw_sat32(rr(e->P_lon[lon_ix[k]], sh) + bias[k], fl);
    }
    o->var_x = var[0];
    o->var_vx = var[1];
    o->cov_x_vx = var[2];
    o->var_ax = var[3];
    o->var_y = pfcw_sat32(rr(e->P_lat[0], sh), fl);
    o->var_yaw = (int32_t)rr(e->P_yaw[a][0], YQ - AVQ);
    o->yaw_score = a == 1u ? e->score : -e->score;
    o->camera_x_m = c->cam_t[0];
    o->width_noise_px = se.noise; /* all 0 without a scale estimate (scale_estimate clears se) */
    o->scale_rate_hz = se.rate;
    o->var_scale_rate = se.v_rate;
    o->scale_ca_rate_hz = se.rate_a;
    o->var_scale_ca_rate = se.v_rate_a;
    o->scale_accel_hz2 = se.acc;
    o->var_scale_accel = se.v_acc;
    o->cov_scale_ca_rate_accel = se.cov;
}

typedef struct pair {
    int64_t d2;
    uint8_t conf, ti, mi; /* 0 / 1 and indices < 8: 16 bytes a pair */
} pair_t;

static int pair_less(const pair_t *a, const pair_t *b)
{
    if (a->conf != b->conf) {
        return a->conf < b->conf;
    }
    if (a->d2 != b->d2) {
        return a->d2 < b->d2;
    }
    if (a->ti != b->ti) {
        return a->ti < b->ti;
    }
    return a->mi < b->mi;
}

pfcw_track_status_t pfcw_track_update(pfcw_tracker_t *trk, int64_t t_us, const pfcw_plate_meas_t *meas, uint32_t n,
                                      const pfcw_track_config_t *c, pfcw_track_state_t out[PFCW_TRACK_MAX_TRACKS],
                                      uint32_t *n_out, uint32_t *flags)
{
    if (trk == NULL || c == NULL || out == NULL || n_out == NULL || flags == NULL || (meas == NULL && n > 0u)) {
        return PFCW_TRACK_STATUS_NULL_ARG;
    }
    if (!pfcw_track_config_ok(c)) {
        return PFCW_TRACK_STATUS_BAD_CONFIG;
    }
    if (n > (uint32_t)MAX_MEAS) {
        return PFCW_TRACK_STATUS_TOO_MANY_MEASUREMENTS;
    }
    for (uint32_t i = 0; i < n; i++) {
        if (!meas_ok(&meas[i])) {
            return PFCW_TRACK_STATUS_BAD_MEASUREMENT;
        }
    }
    if (trk->has_time && !(t_us > trk->time_us)) {
        return PFCW_TRACK_STATUS_TIME_NOT_INCREASING;
    }
    if (trk->n_tracks > (uint32_t)MAX_TRACKS) {
        return PFCW_TRACK_STATUS_BAD_CONFIG; /* a corrupted tracker: refuse rather than overrun */
    }
    pfcw_fx_flags_t fl = 0u;
    int64_t dt_us = trk->has_time ? t_us - trk->time_us : 0;
    if (dt_us > (int64_t)PFCW_TRACK_DT_MAX_US) {
        fl |= PFCW_FX_STATUS_SATURATED;
        dt_us = (int64_t)PFCW_TRACK_DT_MAX_US;
    }
    const int32_t dt = pfcw_div_q(dt_us, US, DQ, &fl); /* 0 .. 2^30 */
    trk->has_time = 1u;
    trk->time_us = t_us;
    /* obs and pairs on the stack, not static: this chain (some 3 KB deep) is far from the deepest one (rank's
     * corner fits, sim/fw/size_report.py), so they cost no stack in the worst case and 1.8 KB less static RAM */
    obs_t obs[PFCW_TRACK_MAX_MEASUREMENTS];
    for (uint32_t i = 0; i < n; i++) {
        observe(&meas[i], c, &obs[i], &fl);
    }
    int nt = (int)trk->n_tracks;
    int32_t dpow[DT_POWS];
    if (nt > 0) {
        dt_pow(dt, dpow);
    }
    for (int i = 0; i < nt; i++) {
        kalman_predict(&trk->tracks[i].est, c, dpow, &fl);
    }
    pair_t pairs[PFCW_TRACK_MAX_TRACKS * PFCW_TRACK_MAX_MEASUREMENTS];
    int np = 0;
    for (int ti = 0; ti < nt; ti++) {
        const pfcw_track_slot_t *tr = &trk->tracks[ti];
        for (int mi = 0; mi < (int)n; mi++) {
            if (tr->key != 0u && obs[mi].key != 0u && tr->key != obs[mi].key) {
                continue;
            }
            int64_t d2;
            if (gate_d2(tr, &obs[mi], &d2, &fl) && d2 <= c->gate_chi2) {
                pair_t p = {d2, (uint8_t)(tr->confirmed ? 0u : 1u), (uint8_t)ti, (uint8_t)mi};
                int k = np++;
                while (k > 0 && pair_less(&p, &pairs[k - 1])) { /* insertion sort, stable */
                    pairs[k] = pairs[k - 1];
                    k--;
                }
                pairs[k] = p;
            }
        }
    }
    int track_of[PFCW_TRACK_MAX_TRACKS];
    int used[PFCW_TRACK_MAX_MEASUREMENTS];
    for (int i = 0; i < MAX_TRACKS; i++) {
        track_of[i] = -1;
    }
    for (int i = 0; i < MAX_MEAS; i++) {
        used[i] = 0;
    }
    for (int k = 0; k < np; k++) {
        if (track_of[pairs[k].ti] >= 0 || used[pairs[k].mi]) {
            continue;
        }
        track_of[pairs[k].ti] = pairs[k].mi;
        used[pairs[k].mi] = 1;
    }
    int kept = 0;
    for (int ti = 0; ti < nt; ti++) {
        pfcw_track_slot_t *tr = &trk->tracks[ti];
        tr->age++;
        if (track_of[ti] >= 0) {
            const obs_t *ob = &obs[track_of[ti]];
            kalman_update(&tr->est, c, ob, &fl);
            tr->hits++;
            tr->misses = 0u;
            tr->measured = 1u;
            if (tr->key == 0u) {
                tr->key = ob->key;
            }
            tr->last_width = ob->width_px;
        } else {
            tr->misses++;
            tr->measured = 0u;
        }
        if (!tr->confirmed && tr->hits >= c->confirm_hits && tr->age <= c->confirm_window) {
            tr->confirmed = 1u;
        }
        int dead;
        if (tr->confirmed) {
            dead = tr->misses >= c->max_misses;
        } else {
            dead = (int64_t)tr->age - tr->hits > (int64_t)c->confirm_window - c->confirm_hits;
        }
        if (!tr->measured && outside_view(tr, c, &fl)) {
            dead = 1;
        }
        if (!dead) {
            if (kept != ti) {
                trk->tracks[kept] = *tr;
            }
            kept++;
        }
    }
    pfcw_track_status_t status = PFCW_TRACK_STATUS_OK;
    for (int mi = 0; mi < (int)n; mi++) {
        if (used[mi]) {
            continue;
        }
        if (kept >= MAX_TRACKS) {
            status = PFCW_TRACK_STATUS_TABLE_FULL;
            continue;
        }
        pfcw_track_slot_t *tr = &trk->tracks[kept++];
        tr->born_us = t_us;
        tr->id = trk->next_id++;
        tr->key = obs[mi].key;
        tr->age = tr->hits = 1u;
        tr->misses = 0u;
        tr->confirmed = c->confirm_hits == 1u ? 1u : 0u;
        tr->measured = 1u;
        tr->last_width = obs[mi].width_px;
        kalman_init(&tr->est, c, &obs[mi], &fl);
    }
    trk->n_tracks = (uint32_t)kept;
    for (int i = 0; i < kept; i++) {
        state_of(&trk->tracks[i], c, t_us, &out[i], &fl);
    }
    *n_out = (uint32_t)kept;
    *flags = fl;
    return status;
}

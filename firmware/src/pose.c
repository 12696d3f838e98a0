/* Plate pose in fixed point: IPPE and the paper's solver; see pfcw_pose.h. The bit-true twin is golden/fixed/pose_q.py, function
 * by function (same names); each step's formats, rounding, saturation and int64 bounds are stated there and
 * repeated briefly here. Signed values are scaled up by multiplying (a left shift of a negative is UB). */
#include <stddef.h>

#include "pfcw_fxdiv.h"
#include "pfcw_fxmath.h"
#include "pfcw_pose.h"

#define Q_PX ((int)PFCW_Q_POSE_PX_FRAC_BITS)
#define Q_CAM ((int)PFCW_Q_POSE_CAM_FRAC_BITS)
#define Q_PLATE ((int)PFCW_Q_POSE_PLATE_FRAC_BITS)
#define Q_RAY ((int)PFCW_Q_POSE_RAY_FRAC_BITS)
#define Q_HOM ((int)PFCW_Q_POSE_HOM_FRAC_BITS)
#define Q_ROT ((int)PFCW_Q_POSE_ROT_FRAC_BITS)
#define Q_RATIO ((int)PFCW_Q_POSE_RATIO_FRAC_BITS)
#define Q_LEN ((int)PFCW_Q_POSE_LEN_FRAC_BITS)
#define Q_T ((int)PFCW_Q_POSE_T_FRAC_BITS)
#define Q_RES ((int)PFCW_Q_POSE_RES_FRAC_BITS)
#define P2(s) ((int64_t)1 << (s))

#define SAT PFCW_FX_STATUS_SATURATED
#define DOMAIN PFCW_FX_STATUS_DOMAIN

_Static_assert(Q_CAM >= Q_PX && 2 * Q_RAY - Q_PLATE - Q_HOM >= 0 && Q_ROT + Q_PLATE + 1 - Q_LEN >= 0,
               "pose formats: the shifts below must be non-negative");
_Static_assert(Q_LEN >= Q_T && Q_CAM + Q_RAY - Q_RES >= 0, "pose formats: the shifts below must be non-negative");
_Static_assert(Q_ROT == Q_RATIO + 1 && Q_RATIO == Q_RAY + 1 && Q_RAY >= Q_PLATE,
               "pose formats: the paper solver reads Q30 s as Q29 2 s and the Q28 diagonal as the Q29 half");
_Static_assert(sizeof(pfcw_pose_result_t) == PFCW_MSG_POSE_RESULT_BYTES, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, flags) == PFCW_MSG_POSE_RESULT_FLAGS_OFFSET, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[0].err) == PFCW_MSG_POSE_RESULT_C0_ERR_OFFSET, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[0].r) == PFCW_MSG_POSE_RESULT_C0_R00_OFFSET, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[0].t) == PFCW_MSG_POSE_RESULT_C0_TX_OFFSET, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[1].status) == PFCW_MSG_POSE_RESULT_C1_STATUS_OFFSET,
               "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[1].r[8]) == PFCW_MSG_POSE_RESULT_C1_R22_OFFSET, "pose_result layout");
_Static_assert(offsetof(pfcw_pose_result_t, cand[1].t[2]) == PFCW_MSG_POSE_RESULT_C1_TZ_OFFSET, "pose_result layout");

/* ---- small exact helpers ---------------------------------------------------------------------------------- */

/* a + b in int64, saturated with FX_SATURATED instead of overflowing (the twin's sat64 of the exact sum) */
static int64_t add_sat64(int64_t a, int64_t b, pfcw_fx_flags_t *fl)
{
    if (b > 0 && a > INT64_MAX - b) {
        *fl |= SAT;
        return INT64_MAX;
    }
    if (b < 0 && a < INT64_MIN - b) {
        *fl |= SAT;
        return INT64_MIN;
    }
    return a + b;
}

static int64_t abs64(int64_t v) { return v < 0 ? -v : v; } /* callers' |v| < 2^62 */

static int64_t clamp64(int64_t v, int64_t lim) { return v > lim ? lim : (v < -lim ? -lim : v); }

/* unsigned 128-bit values for the quad tests, whose squared cross products need up to 126 bits */
typedef struct {
    uint64_t hi, lo;
} u128_t;

static u128_t mul_u64(uint64_t a, uint64_t b)
{
    /* schoolbook on 32-bit limbs: every partial product and the middle sum fit uint64 */
    const uint64_t m32 = 0xffffffffu;
    uint64_t p00 = (a & m32) * (b & m32), p01 = (a & m32) * (b >> 32);
    uint64_t p10 = (a >> 32) * (b & m32), p11 = (a >> 32) * (b >> 32);
    uint64_t mid = (p00 >> 32) + (p01 & m32) + (p10 & m32);
    u128_t r = {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & m32)};
    return r;
}

/* x * c; the caller's bounds keep the product below 2^128 (x.hi * c fits uint64) */
static u128_t mul_u128_u64(u128_t x, uint64_t c)
{
    u128_t r = mul_u64(x.lo, c);
    r.hi += x.hi * c;
    return r;
}

static int le_u128(u128_t a, u128_t b) { return a.hi < b.hi || (a.hi == b.hi && a.lo <= b.lo); }

/* the callers' operands are differences of Q8 pixels (<= 2^21): int32, 32 x 32 -> 64 products */
static int64_t cross(int32_t ax, int32_t ay, int32_t bx, int32_t by) { return (int64_t)ax * by - (int64_t)ay * bx; }

/* ---- input checks and the exact quad tests ---------------------------------------------------------------- */

static int corners_in_range(const int32_t c[8])
{
    const int64_t lim = (int64_t)PFCW_POSE_MAX_ABS_PX * P2(Q_PX);
    for (int i = 0; i < 8; i++) {
        if (c[i] > lim || c[i] < -lim) {
            return 0;
        }
    }
    return 1;
}

/* BAD_INPUT: corners beyond pose_max_abs_px, fx or fy outside (0, pose_max_focal_px], a plate size outside
 * (0, pose_max_plate_m] */
static int check_inputs(const int32_t c[8], const pfcw_pose_camera_t *cam, const pfcw_pose_plate_t *plate)
{
    const int64_t pmax = (int64_t)PFCW_POSE_MAX_PLATE_M * P2(Q_PLATE);
    const int64_t fmax = (int64_t)PFCW_POSE_MAX_FOCAL_PX * P2(Q_CAM);
    return corners_in_range(c) && cam->fx > 0 && cam->fx <= fmax && cam->fy > 0 && cam->fy <= fmax &&
           plate->width > 0 && plate->width <= pmax && plate->height > 0 && plate->height <= pmax;
}

/* validate.classify_quad on Q8 pixels (<= 2^20): differences <= 2^21, cross products and squared lengths
 * <= 2^43 in int64; the relative tests square them in 128 bits (cross^2 * 10^12 <= 2^126, D^2 * 2^32 <= 2^118) */
static pfcw_pose_status_t classify_quad(const int32_t c[8])
{
    /* the corners are int32 (<= 2^20) and so are their differences (<= 2^21) */
    int32_t u[4], v[4];
    for (int i = 0; i < 4; i++) {
        u[i] = c[2 * i];
        v[i] = c[2 * i + 1];
    }
    /* 1 / COLLINEAR_SIN^2 = 10^(2 pose_collinear_sin_pow10) = 10^12, exactly */
    uint64_t inv_sin2 = 1;
    for (uint32_t i = 0; i < 2 * PFCW_POSE_COLLINEAR_SIN_POW10; i++) {
        inv_sin2 *= 10u;
    }
    int collinear = 0;
    for (int a = 0; a < 4; a++) {
        const int b = (a + 1) % 4, cc = (a + 2) % 4;
        int32_t ux = u[b] - u[a], uy = v[b] - v[a], vx = u[cc] - u[a], vy = v[cc] - v[a];
        uint64_t cr = (uint64_t)abs64(cross(ux, uy, vx, vy));
        u128_t lhs = mul_u128_u64(mul_u64(cr, cr), inv_sin2);
        u128_t rhs = mul_u64((uint64_t)((int64_t)ux * ux + (int64_t)uy * uy), (uint64_t)((int64_t)vx * vx + (int64_t)vy * vy));
        collinear |= le_u128(lhs, rhs);
    }
    if (collinear) {
        return PFCW_POSE_STATUS_COLLINEAR;
    }
    int32_t d1x = u[2] - u[0], d1y = v[2] - v[0], d2x = u[3] - u[1], d2y = v[3] - v[1];
    int32_t rx = u[1] - u[0], ry = v[1] - v[0];
    int64_t D = cross(d1x, d1y, d2x, d2y);
    if (D <= 0) {
        return PFCW_POSE_STATUS_WRONG_ORDER;
    }
    int64_t s_num = cross(rx, ry, d2x, d2y), u_num = cross(rx, ry, d1x, d1y);
    if (!(s_num > 0 && s_num < D && u_num > 0 && u_num < D)) {
        return PFCW_POSE_STATUS_NON_CONVEX;
    }
    /* D^2 2^32 < sin^2(3 deg) Q32 |d1|^2 |d2|^2 (strict, as golden) */
    u128_t lhs = mul_u128_u64(mul_u64((uint64_t)D, (uint64_t)D), (uint64_t)1 << PFCW_POSE_EDGE_ON_Q);
    u128_t rhs = mul_u128_u64(mul_u64((uint64_t)((int64_t)d1x * d1x + (int64_t)d1y * d1y),
                                      (uint64_t)((int64_t)d2x * d2x + (int64_t)d2y * d2y)),
                              (uint64_t)PFCW_POSE_EDGE_ON_SIN2_Q32);
    if (!le_u128(rhs, lhs)) {
        return PFCW_POSE_STATUS_EDGE_ON;
    }
    return PFCW_POSE_STATUS_OK;
}

pfcw_pose_status_t pfcw_pose_classify_quad(const int32_t corners[8])
{
    if (corners == NULL || !corners_in_range(corners)) {
        return PFCW_POSE_STATUS_BAD_INPUT;
    }
    return classify_quad(corners);
}

/* ---- IPPE ------------------------------------------------------------------------------------------------- */

/* rays x = (u - cx) / fx, y = (v - cy) / fy in Q28 (div_q: Q16 px << 28 / Q16 px; |num| < 2^32) */
static void normalise(const int32_t c[8], const pfcw_pose_camera_t *cam, int32_t x[4], int32_t y[4],
                      pfcw_fx_flags_t *fl)
{
    for (int i = 0; i < 4; i++) {
        x[i] = pfcw_div_q((int64_t)c[2 * i] * P2(Q_CAM - Q_PX) - cam->cx, cam->fx, Q_RAY, fl);
        y[i] = pfcw_div_q((int64_t)c[2 * i + 1] * P2(Q_CAM - Q_PX) - cam->cy, cam->fy, Q_RAY, fl);
    }
}

/* hh = h00, h01, h02, h10, h11, h12, h20, h21 of ippe._homography_centred, Q28 (|x|, |y| <= 1 in Q28) */
static void homography(const int32_t x[4], const int32_t y[4], int32_t w, int32_t h, int32_t hh[8],
                       pfcw_fx_flags_t *fl)
{
    /* |x|, |y| <= 2^28 (prepare): these sums and differences are int32 (<= 2^30), their products 32 x 32 -> 64 */
    const int32_t sx = x[0] - x[1] + x[2] - x[3], sy = y[0] - y[1] + y[2] - y[3];
    const int32_t dx1 = x[1] - x[2], dx2 = x[3] - x[2];
    const int32_t dy1 = y[1] - y[2], dy2 = y[3] - y[2];
    /* inv22 = 1 / (1 + (g + k) / 2), G = g inv22, K = k inv22 stay bounded on convex quads where g, k do not:
     * from the Q56 cross products, E = 2 den + gnum + knum (< 2^62), inv22 = 2 den / E, G = 2 gnum / E,
     * K = 2 knum / E, exact quotients rounded once to Q28; E / den = 2 + g + k > 0, else FX_DOMAIN */
    int64_t den = (int64_t)dx1 * dy2 - (int64_t)dx2 * dy1;
    int64_t gnum = (int64_t)sx * dy2 - (int64_t)dx2 * sy;
    int64_t knum = (int64_t)dx1 * sy - (int64_t)sx * dy1;
    int64_t E = 2 * den + gnum + knum;
    if (E == 0 || (E > 0) != (den > 0)) {
        *fl |= DOMAIN;
    }
    int32_t inv22 = pfcw_div_q_wide(2 * den, E, Q_HOM, fl);
    int32_t G = pfcw_div_q_wide(2 * gnum, E, Q_HOM, fl);
    int32_t K = pfcw_div_q_wide(2 * knum, E, Q_HOM, fl);
    /* Q56 / w (Q24) is Q32: the divisor carries 2^4 more to land on Q28; one rounding */
    const int sh = 2 * Q_RAY - Q_PLATE - Q_HOM;
    int64_t wd = (int64_t)w * P2(sh), hd = (int64_t)h * P2(sh);
    for (int k = 0; k < 2; k++) { /* the rows of x (hh[0..2]) and of y (hh[3..5]) */
        const int32_t *v = k == 0 ? x : y;
        /* a inv22 = (x1 - x0) inv22 + x1 G etc.: Q56 sums (<= 2^58 + 2^57), kept for the division by the size */
        hh[3 * k] = pfcw_sat32(pfcw_div_round((int64_t)(v[1] - v[0]) * inv22 + (int64_t)v[1] * G, wd, fl), fl);
        hh[3 * k + 1] = pfcw_sat32(pfcw_div_round((int64_t)(v[3] - v[0]) * inv22 + (int64_t)v[3] * K, hd, fl), fl);
        /* the centre's image ((x1 + x3) inv22 + x1 G + x3 K) / 2: a Q56 sum, halved within the rounding to Q28 */
        hh[3 * k + 2] = pfcw_sat32(pfcw_rshift_round((int64_t)(v[1] + v[3]) * inv22 + (int64_t)v[1] * G
                                                         + (int64_t)v[3] * K, Q_RAY + 1), fl);
    }
    hh[6] = pfcw_sat32(pfcw_div_round((int64_t)G * P2(Q_RAY), wd, fl), fl);
    hh[7] = pfcw_sat32(pfcw_div_round((int64_t)K * P2(Q_RAY), hd, fl), fl);
}

/* J = [[h00 - h20 h02, h01 - h21 h02], [h10 - h20 h12, h11 - h21 h12]], Q28 1/m */
static void jacobian(const int32_t hh[8], int32_t j[4], pfcw_fx_flags_t *fl)
{
    for (int r = 0; r < 2; r++) {
        for (int c = 0; c < 2; c++) {
            j[2 * r + c] = pfcw_sat32(hh[3 * r + c] - pfcw_rshift_round((int64_t)hh[6 + c] * hh[3 * r + 2], Q_HOM), fl);
        }
    }
}

/* a b - c d of int32 values in int64 with a checked addition (each product <= 2^62) */
static int64_t det2(int32_t a, int32_t b, int32_t c, int32_t d, pfcw_fx_flags_t *fl)
{
    return add_sat64((int64_t)a * b, -((int64_t)c * d), fl);
}

/* e scaled by the power of two that brings am (< 2^31 + 1) into [2^29, 2^30]: exact left shift, or one
 * rounding right shift when am > 2^30 */
static int32_t normalise_block(int32_t e, uint32_t am)
{
    if (am == 0) {
        return 0;
    }
    if (am > ((uint32_t)1 << 30)) {
        return (int32_t)pfcw_rshift_round(e, 1);
    }
    int up = 0;
    while ((am << up) < ((uint32_t)1 << 29)) {
        up++;
    }
    return (int32_t)((int64_t)e * P2(up));
}

static uint32_t mag32(int32_t v) { return v < 0 ? (uint32_t)0 - (uint32_t)v : (uint32_t)v; }

/* The two IPPE rotations (row-major Q30) for J (Q28) and the centre's image v (Q28): + candidate first */
static void ippe_rotations(const int32_t j[4], int32_t v0, int32_t v1, int32_t ra[9], int32_t rb[9],
                           pfcw_fx_flags_t *fl)
{
    const int64_t one = P2(Q_ROT);
    const int64_t lim = 2 * P2(Q_RAY);
    if (v0 > lim || v0 < -lim || v1 > lim || v1 < -lim) {
        *fl |= DOMAIN;
    }
    /* the clamped v (<= 2^29) and every entry below are int32: 32 x 32 -> 64 products */
    const int32_t vc[2] = {(int32_t)clamp64(v0, lim), (int32_t)clamp64(v1, lim)};
    /* |(v, 1)| in Q29 from the Q58 sum (< 2^62) */
    int64_t n29 = (int64_t)pfcw_isqrt64((uint64_t)((int64_t)vc[0] * vc[0] + (int64_t)vc[1] * vc[1] + P2(2 * Q_RAY)) * 4u);
    int32_t t[3];
    const int64_t tnum[3] = {vc[0], vc[1], P2(Q_RAY)};
    for (int i = 0; i < 3; i++) {
        t[i] = pfcw_div_q(tnum[i], n29, Q_ROT + 1, fl);
    }
    int32_t f = pfcw_div_q(one, one + t[2], Q_ROT, fl);
    int32_t rv[3][3];
    for (int i = 0; i < 2; i++) {
        for (int k = i; k < 2; k++) { /* I - t t^T f on the upper-left block, symmetric */
            rv[i][k] = rv[k][i] = pfcw_sat32((i == k ? one : 0) - pfcw_mul_q(pfcw_mul_q(t[i], t[k], Q_ROT, fl), f, Q_ROT, fl), fl);
        }
        rv[i][2] = t[i];
        rv[2][i] = pfcw_sat32(-(int64_t)t[i], fl);
    }
    rv[2][2] = t[2];
    /* B = [I2 | -v] Rv[:, :2] in Q28 from Q58 (<= 2^58 + 2^61) */
    const int sb = Q_ROT + Q_RAY - Q_HOM;
    int32_t b[2][2];
    for (int i = 0; i < 2; i++) {
        for (int k = 0; k < 2; k++) {
            b[i][k] = pfcw_sat32(pfcw_rshift_round((int64_t)rv[i][k] * P2(Q_RAY) - (int64_t)vc[i] * rv[2][k], sb), fl);
        }
    }
    /* A = adj(B) J / det B, Q56 checked sums, the wide division lands on Q28 1/m: row r of adj(B) is
     * (b11, -b01) or (-b10, b00), so a[2 r + c] = diag[r] j[2 r + c] - off[r] j[2 (1 - r) + c] */
    int64_t det = det2(b[0][0], b[1][1], b[0][1], b[1][0], fl);
    const int32_t diag[2] = {b[1][1], b[0][0]}, off[2] = {b[0][1], b[1][0]};
    int32_t a[4];
    for (int r = 0; r < 2; r++) {
        for (int c = 0; c < 2; c++) {
            a[2 * r + c] = pfcw_div_q_wide(det2(diag[r], j[2 * r + c], off[r], j[2 * (1 - r) + c], fl), det, Q_HOM, fl);
        }
    }
    /* block floating point: the largest |a| into [2^29, 2^30] */
    uint32_t am = mag32(a[0]);
    for (int i = 1; i < 4; i++) {
        am = mag32(a[i]) > am ? mag32(a[i]) : am;
    }
    if (am == 0) {
        *fl |= DOMAIN;
    }
    int32_t n[4]; /* int32 from here on: 32 x 32 -> 64 products */
    for (int i = 0; i < 4; i++) {
        n[i] = normalise_block(a[i], am);
    }
    /* M = A A^T in Q29 (Q60 sums <= 2^61, so |m| <= 2^30); 2 sigma^2 = m00 + m11 + sqrt((m00 - m11)^2 + 4 m01^2) */
    int64_t m00 = pfcw_rshift_round((int64_t)n[0] * n[0] + (int64_t)n[1] * n[1], 31);
    int64_t m11 = pfcw_rshift_round((int64_t)n[2] * n[2] + (int64_t)n[3] * n[3], 31);
    const int32_t m01 = (int32_t)pfcw_rshift_round((int64_t)n[0] * n[2] + (int64_t)n[1] * n[3], 31);
    const int32_t dm = (int32_t)(m00 - m11);
    int64_t hyp = (int64_t)pfcw_isqrt64((uint64_t)((int64_t)dm * dm + 4 * ((int64_t)m01 * m01)));
    int64_t sigma = (int64_t)pfcw_isqrt64((uint64_t)(m00 + m11 + hyp) << 30);
    int32_t r[4]; /* r00, r01, r10, r11 */
    for (int i = 0; i < 4; i++) {
        r[i] = pfcw_div_q(n[i], sigma, Q_ROT, fl);
    }
    /* third row (b0, b1): Q60 differences from 1 clipped at 0, floor square roots in Q30 (|r| <= 1 + 2^-26,
     * since sigma_max bounds every entry, so the squares stay near 2^60) */
    const int64_t q60 = P2(2 * Q_ROT);
    int32_t bb[2];
    for (int k = 0; k < 2; k++) {
        int64_t d = q60 - (int64_t)r[k] * r[k] - (int64_t)r[2 + k] * r[2 + k];
        bb[k] = (int32_t)pfcw_isqrt64(d > 0 ? (uint64_t)d : 0u); /* <= 2^30 */
    }
    if ((int64_t)r[0] * r[1] + (int64_t)r[2] * r[3] > 0) {
        bb[1] = -bb[1];
    }
    for (int cand = 0; cand < 2; cand++) {
        int32_t *out = cand == 0 ? ra : rb;
        /* R = Rv [c0 c1 c0 x c1]: Q60 sums of three products (<= 3 2^60), rounded to Q30 once; columns 0, 1
         * straight into out, the cross product from them */
        for (int k = 0; k < 2; k++) {
            const int32_t bk = cand == 0 ? bb[k] : -bb[k];
            for (int i = 0; i < 3; i++) {
                out[3 * i + k] = pfcw_sat32(pfcw_rshift_round((int64_t)rv[i][0] * r[k] + (int64_t)rv[i][1] * r[2 + k]
                                                                  + (int64_t)bk * rv[i][2], Q_ROT), fl);
            }
        }
        for (int i = 0; i < 3; i++) {
            const int p = (i + 1) % 3, q = (i + 2) % 3;
            out[3 * i + 2] = pfcw_sat32(pfcw_rshift_round((int64_t)out[3 * p] * out[3 * q + 1]
                                                              - (int64_t)out[3 * q] * out[3 * p + 1], Q_ROT), fl);
        }
    }
}

/* R P_plate of the four corners, Q28 m: the sizes are the half sizes in Q25, Q30 x Q25 = Q55 rounded once;
 * rc[k] is row k (x, y, z) of R times the corners, |rc| <= 2^57 / 2^27 = 2^30: int32 */
static void rotate_corners(const int32_t R[9], int32_t w, int32_t h, int32_t rc[3][4])
{
    const int32_t X[4] = {-w, w, w, -w};
    const int32_t Y[4] = {-h, -h, h, h};
    const int sp = Q_ROT + Q_PLATE + 1 - Q_LEN;
    for (int k = 0; k < 3; k++) {
        for (int i = 0; i < 4; i++) {
            rc[k][i] = (int32_t)pfcw_rshift_round((int64_t)R[3 * k] * X[i] + (int64_t)R[3 * k + 1] * Y[i], sp);
        }
    }
}

/* The reprojection of the pose (rotated corners Q28 m, T Q23 m) against the rays: returns ss (Q24 px^2, 0
 * when behind) and sets err (Q12 px) and *status: behind_camera (a corner at z <= 0), overflow (a projection
 * beyond 8 focal lengths off axis, a saturation flag of its own, not the solve's) or ok. (ss is returned, not
 * stored: gcc for the M4F moves a stored int64 constant through a VFP register.) */
static int64_t reprojection(int32_t rc[3][4], const int32_t t[3], const int32_t x[4], const int32_t y[4],
                            const pfcw_pose_camera_t *cam, int32_t *err, pfcw_pose_status_t *status)
{
    const int st = Q_LEN - Q_T;
    *err = 0;
    /* corners P = R P_plate + T in Q28 m (T << 5 <= 2^36) */
    for (int i = 0; i < 4; i++) {
        if (rc[2][i] + (int64_t)t[2] * P2(st) <= 0) {
            *status = PFCW_POSE_STATUS_BEHIND_CAMERA;
            return 0;
        }
    }
    /* residuals P / z - ray (Q28; a projection beyond 8 focal lengths saturates: local flag), |r| < 9 * 2^28,
     * times fx, fy (Q16 <= 2^30) is Q44 < 2^62 -> Q12 px < 2^30; ss < 8 * 2^60 (a sum of non-negative terms:
     * every partial sum is below it too) */
    pfcw_fx_flags_t local = 0;
    const int sr = Q_CAM + Q_RAY - Q_RES;
    const int32_t *ray[2] = {x, y};
    const int32_t f[2] = {cam->fx, cam->fy};
    int64_t ss = 0;
    for (int i = 0; i < 4; i++) {
        const int64_t pz = rc[2][i] + (int64_t)t[2] * P2(st);
        for (int k = 0; k < 2; k++) { /* u, then v */
            const int64_t rk = (int64_t)pfcw_div_q_wide(rc[k][i] + (int64_t)t[k] * P2(st), pz, Q_RAY, &local) - ray[k][i];
            const int64_t d = pfcw_rshift_round(rk * f[k], sr);
            ss += d * d;
        }
    }
    if (local != 0) {
        *status = PFCW_POSE_STATUS_OVERFLOW;
        return ss;
    }
    *err = (int32_t)pfcw_isqrt64((uint64_t)ss >> 2);
    *status = PFCW_POSE_STATUS_OK;
    return ss;
}

/* Least-squares T (Q23) for rotation R, then the reprojection (its ss returned, err and status set). The x and
 * y halves are one loop over k (ray[0] = x, ray[1] = y); the checked sums keep golden's order (all x terms, then
 * all y terms), since a saturating sum depends on it. */
static int64_t translation_and_error(const int32_t R[9], const int32_t x[4], const int32_t y[4], int32_t w,
                                     int32_t h, const pfcw_pose_camera_t *cam, int32_t t[3], int32_t *err,
                                     pfcw_pose_status_t *status, pfcw_fx_flags_t *fl)
{
    const int32_t *ray[2] = {x, y};
    int32_t rc[3][4];
    int64_t b[2][4], sum_b[2] = {0, 0};
    int32_t sum[2] = {0, 0}; /* |x| <= 2^28: sums of four <= 2^30 */
    int64_t num = 0, den = 0;
    rotate_corners(R, w, h, rc);
    for (int k = 0; k < 2; k++) {
        const int32_t *v = ray[k];
        for (int i = 0; i < 4; i++) {
            /* b = x rz - r, Q28 m (x rz Q56 rounded back) */
            b[k][i] = pfcw_rshift_round((int64_t)v[i] * rc[2][i], Q_RAY) - rc[k][i];
            sum[k] += v[i];
            sum_b[k] += b[k][i];
        }
        /* centred rays, Q28 (the mean rounded), int32 */
        const int32_t m = (int32_t)pfcw_rshift_round(sum[k], 2);
        /* tz = -sum(xc bx + yc by) / sum(xc^2 + yc^2): Q56 checked sums, quotient Q23 m (wide division) */
        for (int i = 0; i < 4; i++) {
            const int32_t c = v[i] - m;
            num = add_sat64(num, c * b[k][i], fl);
            den = add_sat64(den, (int64_t)c * c, fl);
        }
    }
    /* a saturated num of INT64_MIN is negated as INT64_MAX (the row is overflow anyway) */
    const int32_t tz = pfcw_div_q_wide(num == INT64_MIN ? INT64_MAX : -num, den, Q_T, fl);
    /* tx = mean(bx) + mean(x) tz, both as Q53 mean-terms, back to Q23 once */
    const int sm = Q_LEN + 2;
    for (int k = 0; k < 2; k++) {
        t[k] = pfcw_sat32(pfcw_rshift_round(sum_b[k] * P2(Q_T) + (int64_t)sum[k] * tz, sm), fl);
    }
    t[2] = tz;
    return reprojection(rc, t, x, y, cam, err, status);
}

static pfcw_pose_status_t fail(pfcw_pose_result_t *out, pfcw_pose_status_t status, pfcw_fx_flags_t flags)
{
    out->status = (int32_t)status;
    out->flags = flags;
    for (int c = 0; c < 2; c++) {
        out->cand[c].status = (int32_t)status;
        out->cand[c].err = 0;
        for (int i = 0; i < 9; i++) {
            out->cand[c].r[i] = (i % 4 == 0) ? (int32_t)P2(Q_ROT) : 0;
        }
        out->cand[c].t[0] = out->cand[c].t[1] = out->cand[c].t[2] = 0;
    }
    return status;
}

static void put(pfcw_pose_cand_t *c, pfcw_pose_status_t st, int32_t err, const int32_t r[9], const int32_t t[3])
{
    c->status = (int32_t)st;
    c->err = err;
    for (int i = 0; i < 9; i++) {
        c->r[i] = r[i];
    }
    for (int i = 0; i < 3; i++) {
        c->t[i] = t[i];
    }
}

/* The checks both solvers run first: bad_input, the quad tests, the rays and their range. On failure out is
 * filled (fail) and the status returned. */
static pfcw_pose_status_t prepare(const int32_t corners[8], const pfcw_pose_camera_t *cam,
                                  const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out, int32_t x[4],
                                  int32_t y[4], pfcw_fx_flags_t *fl)
{
    if (corners == NULL || cam == NULL || plate == NULL || !check_inputs(corners, cam, plate)) {
        return fail(out, PFCW_POSE_STATUS_BAD_INPUT, 0);
    }
    pfcw_pose_status_t st = classify_quad(corners);
    if (st != PFCW_POSE_STATUS_OK) {
        return fail(out, st, 0);
    }
    normalise(corners, cam, x, y, fl);
    const int64_t lim = (int64_t)PFCW_POSE_MAX_RAY * P2(Q_RAY);
    for (int i = 0; i < 4; i++) {
        if (x[i] > lim || x[i] < -lim || y[i] > lim || y[i] < -lim) {
            return fail(out, PFCW_POSE_STATUS_OVERFLOW, *fl);
        }
    }
    if (*fl != 0) {
        return fail(out, PFCW_POSE_STATUS_OVERFLOW, *fl);
    }
    return PFCW_POSE_STATUS_OK;
}

pfcw_pose_status_t pfcw_pose_ippe(const int32_t corners[8], const pfcw_pose_camera_t *cam,
                                  const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out)
{
    if (out == NULL) {
        return PFCW_POSE_STATUS_BAD_INPUT;
    }
    pfcw_fx_flags_t fl = 0;
    int32_t x[4], y[4];
    pfcw_pose_status_t st = prepare(corners, cam, plate, out, x, y, &fl);
    if (st != PFCW_POSE_STATUS_OK) {
        return st;
    }
    int32_t hh[8], j[4], ra[9], rb[9], ta[3], tb[3], ea, eb;
    pfcw_pose_status_t sa, sb;
    homography(x, y, plate->width, plate->height, hh, &fl);
    jacobian(hh, j, &fl);
    ippe_rotations(j, hh[2], hh[5], ra, rb, &fl);
    const int64_t ssa = translation_and_error(ra, x, y, plate->width, plate->height, cam, ta, &ea, &sa, &fl);
    const int64_t ssb = translation_and_error(rb, x, y, plate->width, plate->height, cam, tb, &eb, &sb, &fl);
    if (fl != 0) {
        return fail(out, PFCW_POSE_STATUS_OVERFLOW, fl);
    }
    if (sa != PFCW_POSE_STATUS_OK && sb != PFCW_POSE_STATUS_OK) {
        const int behind = sa == PFCW_POSE_STATUS_BEHIND_CAMERA && sb == PFCW_POSE_STATUS_BEHIND_CAMERA;
        return fail(out, behind ? PFCW_POSE_STATUS_BEHIND_CAMERA : PFCW_POSE_STATUS_OVERFLOW, 0);
    }
    /* the better candidate first: b only when valid and strictly better, or a invalid (ties keep +) */
    const int swap = sb == PFCW_POSE_STATUS_OK && (sa != PFCW_POSE_STATUS_OK || ssb < ssa);
    out->status = PFCW_POSE_STATUS_OK;
    out->flags = 0;
    if (swap) {
        put(&out->cand[0], sb, eb, rb, tb);
        put(&out->cand[1], sa, ea, ra, ta);
    } else {
        put(&out->cand[0], sa, ea, ra, ta);
        put(&out->cand[1], sb, eb, rb, tb);
    }
    return PFCW_POSE_STATUS_OK;
}

/* n quads through one solver, each result (and its status) in out[i] */
typedef pfcw_pose_status_t (*solver_t)(const int32_t *corners, const pfcw_pose_camera_t *cam,
                                       const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out);

static pfcw_pose_status_t batch(solver_t solve, uint32_t n, const int32_t *corners, const pfcw_pose_camera_t *cam,
                                const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out)
{
    if (n == 0) {
        return PFCW_POSE_STATUS_OK;
    }
    if (corners == NULL || out == NULL) {
        return PFCW_POSE_STATUS_BAD_INPUT;
    }
    for (uint32_t i = 0; i < n; i++) {
        (void)solve(corners + (size_t)8 * i, cam, plate, out + i);
    }
    return PFCW_POSE_STATUS_OK;
}

pfcw_pose_status_t pfcw_pose_ippe_batch(uint32_t n, const int32_t *corners, const pfcw_pose_camera_t *cam,
                                        const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out)
{
    return batch(pfcw_pose_ippe, n, corners, cam, plate, out);
}

/* ---- the paper's solver ----------------------------------------------------------------------------------- */

/* v / |v| in Q30 for an int64 3-vector (|v_i| < 2^62): block-normalised by one rounding right shift to at
 * most 2^30 (squares sum < 2^62), floor square root, rounded div_q; a zero vector flags FX_DIV_ZERO */
static void unit3(const int64_t v[3], int32_t out[3], pfcw_fx_flags_t *fl)
{
    uint64_t am = 0;
    for (int i = 0; i < 3; i++) {
        const uint64_t m = (uint64_t)abs64(v[i]);
        am = m > am ? m : am;
    }
    int k = 0;
    while ((am >> k) >= ((uint64_t)1 << 30)) { /* k = bit length of am - 30, at least 0 */
        k++;
    }
    int64_t vn[3];
    for (int i = 0; i < 3; i++) {
        vn[i] = pfcw_rshift_round(v[i], k);
    }
    const int64_t nrm = (int64_t)pfcw_isqrt64((uint64_t)(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]));
    for (int i = 0; i < 3; i++) {
        out[i] = pfcw_div_q(vn[i], nrm, Q_ROT, fl);
    }
}

/* paper.rotation_from_edges for unit edge directions a, b (Q30); R row-major */
static void rotation_from_edges(const int32_t a[3], const int32_t b[3], int32_t R[9], pfcw_fx_flags_t *fl)
{
    int64_t s[3], d[3];
    for (int i = 0; i < 3; i++) {
        s[i] = (int64_t)a[i] + b[i];
        d[i] = (int64_t)a[i] - b[i];
    }
    int32_t c[3], e[3], xv[3], yv[3];
    unit3(s, c, fl);
    unit3(d, e, fl);
    /* sqrt 2 in Q30 as the floor square root of 2 in Q60 */
    const int64_t sqrt2 = (int64_t)pfcw_isqrt64((uint64_t)2 << (2 * Q_ROT));
    for (int i = 0; i < 3; i++) {
        xv[i] = pfcw_div_q((int64_t)c[i] + e[i], sqrt2, Q_ROT, fl);
        yv[i] = pfcw_div_q((int64_t)c[i] - e[i], sqrt2, Q_ROT, fl);
    }
    for (int i = 0; i < 3; i++) {
        const int p = (i + 1) % 3, q = (i + 2) % 3;
        R[3 * i] = xv[i];
        R[3 * i + 1] = yv[i];
        R[3 * i + 2] = pfcw_sat32(pfcw_rshift_round((int64_t)xv[p] * yv[q] - (int64_t)xv[q] * yv[p], Q_ROT), fl);
    }
}

/* paper.solve_paper's pose from a quad that passed the tests: R Q30, T Q23 m (see the twin for the bounds) */
static void paper_pose(const int32_t c[8], const int32_t x[4], const int32_t y[4], int32_t w, int32_t h,
                       int32_t R[9], int32_t t[3], pfcw_fx_flags_t *fl)
{
    /* the crossing parameters s, u from the exact Q8 pixel cross products (<= 2^43), into Q30 */
    const int32_t pd1x = c[4] - c[0], pd1y = c[5] - c[1]; /* Q8 corners <= 2^20: differences int32 */
    const int32_t pd2x = c[6] - c[2], pd2y = c[7] - c[3];
    const int32_t prx = c[2] - c[0], pry = c[3] - c[1];
    const int64_t D = cross(pd1x, pd1y, pd2x, pd2y);
    const int64_t sp = pfcw_div_q_wide(cross(prx, pry, pd2x, pd2y), D, Q_ROT, fl);
    const int64_t up = pfcw_div_q_wide(cross(prx, pry, pd1x, pd1y), D, Q_ROT, fl);
    const int64_t one = P2(Q_ROT);
    /* depth ratios t_i / t5 in Q29: 2 (1 - s), 2 (1 - u), 2 s, 2 u are the Q30 numbers read as Q29 */
    const int64_t ratio[4] = {one - sp, one - up, sp, up};
    /* the centre's ray in Q29 */
    const int64_t d1x = (int64_t)x[2] - x[0], d1y = (int64_t)y[2] - y[0];
    const int s5 = Q_ROT + Q_RAY - Q_RATIO;
    const int64_t x5 = 2 * (int64_t)x[0] + pfcw_rshift_round(sp * d1x, s5);
    const int64_t y5 = 2 * (int64_t)y[0] + pfcw_rshift_round(sp * d1y, s5);
    /* e = (1 - 2 s) p1 - s d1 in Q29 (Q58 sums rounded once); |e| from a checked Q58 sum */
    const int64_t c1 = one - 2 * sp;
    const int64_t ex = pfcw_rshift_round(c1 * x[0] - sp * d1x, s5);
    const int64_t ey = pfcw_rshift_round(c1 * y[0] - sp * d1y, s5);
    const int64_t ez = P2(Q_RATIO) - sp;
    const int64_t e2 = add_sat64(add_sat64(ex * ex, ey * ey, fl), ez * ez, fl);
    const int64_t en = (int64_t)pfcw_isqrt64(e2 < 0 ? 0u : (uint64_t)e2);
    /* the half diagonal in Q29 m: floor sqrt of (w^2 + h^2) Q48 << 8 */
    const int64_t half_diag = (int64_t)pfcw_isqrt64(((uint64_t)((int64_t)w * w + (int64_t)h * h))
                                                    << (2 * Q_RAY - 2 * Q_PLATE));
    const int64_t t5 = pfcw_div_q(half_diag, en, Q_T, fl);
    t[0] = pfcw_sat32(pfcw_rshift_round(t5 * x5, Q_RATIO), fl);
    t[1] = pfcw_sat32(pfcw_rshift_round(t5 * y5, Q_RATIO), fl);
    t[2] = (int32_t)t5;
    /* edge directions P2 - P1 and P4 - P1 without t5, Q57 */
    int32_t a[2][3];
    for (int k = 0; k < 2; k++) {
        const int i = k == 0 ? 1 : 3;
        const int64_t v[3] = {ratio[i] * x[i] - ratio[0] * x[0], ratio[i] * y[i] - ratio[0] * y[0],
                              (ratio[i] - ratio[0]) * P2(Q_RAY)};
        unit3(v, a[k], fl);
    }
    rotation_from_edges(a[0], a[1], R, fl);
}

pfcw_pose_status_t pfcw_pose_paper(const int32_t corners[8], const pfcw_pose_camera_t *cam,
                                   const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out)
{
    if (out == NULL) {
        return PFCW_POSE_STATUS_BAD_INPUT;
    }
    pfcw_fx_flags_t fl = 0;
    int32_t x[4], y[4];
    pfcw_pose_status_t st = prepare(corners, cam, plate, out, x, y, &fl);
    if (st != PFCW_POSE_STATUS_OK) {
        return st;
    }
    int32_t R[9], t[3], err;
    int32_t rc[3][4];
    pfcw_pose_status_t cst;
    paper_pose(corners, x, y, plate->width, plate->height, R, t, &fl);
    rotate_corners(R, plate->width, plate->height, rc);
    (void)reprojection(rc, t, x, y, cam, &err, &cst);
    if (fl != 0) {
        return fail(out, PFCW_POSE_STATUS_OVERFLOW, fl);
    }
    if (cst != PFCW_POSE_STATUS_OK) {
        return fail(out, cst, 0);
    }
    (void)fail(out, PFCW_POSE_STATUS_OK, 0);
    out->cand[1].status = PFCW_POSE_STATUS_NO_CANDIDATE;
    put(&out->cand[0], PFCW_POSE_STATUS_OK, err, R, t);
    return PFCW_POSE_STATUS_OK;
}

pfcw_pose_status_t pfcw_pose_paper_batch(uint32_t n, const int32_t *corners, const pfcw_pose_camera_t *cam,
                                         const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out)
{
    return batch(pfcw_pose_paper, n, corners, cam, plate, out);
}

/* Plate type in fixed point; the bit-true twin is golden/fixed/classify_q.py (see its docstring for the steps
 * and pfcw_classify.h for the interface). Every product's bound is stated where it is formed. */
#include "pfcw_classify.h"

#include <stddef.h>

#include "pfcw_fxmath.h"

_Static_assert((-1 >> 1) == -1, "arithmetic right shift required");
_Static_assert(sizeof(pfcw_classify_result_t) == PFCW_MSG_CLASSIFY_RESULT_BYTES, "result layout = classify_result");
_Static_assert(offsetof(pfcw_classify_result_t, log_aspect) == PFCW_MSG_CLASSIFY_RESULT_LOG_ASPECT_OFFSET, "layout");
_Static_assert(offsetof(pfcw_classify_result_t, fx_flags) == PFCW_MSG_CLASSIFY_RESULT_FX_FLAGS_OFFSET, "layout");
_Static_assert(PFCW_Q_CORNERS_COORD_FRAC_BITS == PFCW_Q_POSE_CAM_FRAC_BITS, "corners and camera share Q16");
_Static_assert(PFCW_Q_CLASSIFY_EXP_FRAC_BITS == 30, "the ln 2 constant is Q30");

#define Q_CONF ((int)PFCW_Q_CLASSIFY_CONF_FRAC_BITS)
#define Q_LOG ((int)PFCW_Q_CLASSIFY_LOG_FRAC_BITS)
#define Q_EXP ((int)PFCW_Q_CLASSIFY_EXP_FRAC_BITS)
#define Q_POS ((int)PFCW_Q_CORNERS_COORD_FRAC_BITS)
#define ONE_EXP ((int64_t)1 << Q_EXP)
#define ONE_CONF ((int64_t)1 << Q_CONF)
#define GRID_U ((int32_t)PFCW_CLASSIFY_GRID_U)
#define GRID_V ((int32_t)PFCW_CLASSIFY_GRID_V)
#define DU ((int64_t)(GRID_U - 1) * 1000)
#define DV ((int64_t)(GRID_V - 1) * 1000)
#define MAX_COORD ((int64_t)PFCW_CORNERS_MAX_COORD)
#define MAX_BOX_PX ((int64_t)(PFCW_CORNERS_MAX_COORD >> PFCW_Q_CORNERS_COORD_FRAC_BITS))
#define MAX_FOCAL ((int64_t)PFCW_POSE_MAX_FOCAL_PX << Q_POS)
#define RAY_LIMIT ((int64_t)1 << PFCW_CLASSIFY_RAY_MAX_BITS)
#define LN2_Q30 ((int64_t)PFCW_CLASSIFY_LN2_Q30)
#define MAX_LOG ((int64_t)PFCW_CLASSIFY_MAX_LOG_Q24)
#define N_CLASSES 6

typedef struct {
    int32_t key, width, height; /* plates_key; pose_plate Q24 m */
    int32_t log_aspect;         /* classify_log Q24 */
    int32_t ch[3];              /* character RGB */
    int32_t colour, region;     /* classify_pixel; plates_region */
} plate_q_t;

#define PLATE(K)                                                                                                 \
    { (int32_t)PFCW_PLATES_KEY_##K, (int32_t)PFCW_PLATES_##K##_WIDTH_Q24, (int32_t)PFCW_PLATES_##K##_HEIGHT_Q24, \
      (int32_t)PFCW_PLATES_##K##_LOG_ASPECT_Q24,                                                                 \
      {(int32_t)PFCW_PLATES_##K##_CHAR_R, (int32_t)PFCW_PLATES_##K##_CHAR_G, (int32_t)PFCW_PLATES_##K##_CHAR_B},  \
      (int32_t)PFCW_PLATES_##K##_COLOUR, (int32_t)PFCW_PLATES_##K##_REGION }

/* in plates_key order (the tests check pfcw_classify_plate_size of every key against the table) */
static const plate_q_t PLATES[] = {PLATE(CN_BLUE), PLATE(CN_GREEN), PLATE(CN_YELLOW), PLATE(CN_YELLOW_2ROW),
                                   PLATE(EU),      PLATE(JP),       PLATE(NHTSA),     PLATE(US)};
#define N_PLATES ((int32_t)(sizeof PLATES / sizeof PLATES[0]))
_Static_assert(sizeof PLATES / sizeof PLATES[0] == PFCW_PLATES_COUNT, "one entry per plate type");

/* golden's PLATE_CLASS order (the first of equal votes wins) and the character candidates' order */
static const int32_t VOTE_ORDER[4] = {PFCW_CLASSIFY_PIXEL_BLUE, PFCW_CLASSIFY_PIXEL_YELLOW, PFCW_CLASSIFY_PIXEL_GREEN,
                                      PFCW_CLASSIFY_PIXEL_WHITE};
static const int32_t CHAR_ORDER[5] = {PFCW_CLASSIFY_PIXEL_BLUE, PFCW_CLASSIFY_PIXEL_YELLOW, PFCW_CLASSIFY_PIXEL_GREEN,
                                      PFCW_CLASSIFY_PIXEL_WHITE, PFCW_CLASSIFY_PIXEL_DARK};

/* ---------------------------------------------------------------- integer helpers */

/* The grid's fractions in lowest common terms: every a (a0 + da i, and DU - a) is a multiple of GA, every b of
 * GB, so a quad point's numerator and its denominator DU DV 2^16 share GA GB, a box point's GA (x) or GB (y):
 * the reduced denominators are below 2^31 and a point's value is (reduced numerator) / (reduced denominator). */
#define GA ((int64_t)100)
#define GB ((int64_t)350)
_Static_assert(((int64_t)PFCW_CLASSIFY_U_LO_PM * (GRID_U - 1)) % GA == 0 &&
                   ((int64_t)PFCW_CLASSIFY_U_HI_PM - (int64_t)PFCW_CLASSIFY_U_LO_PM) % GA == 0 && DU % GA == 0,
               "GA divides the u grid");
_Static_assert(((int64_t)PFCW_CLASSIFY_V_LO_PM * (GRID_V - 1)) % GB == 0 &&
                   ((int64_t)PFCW_CLASSIFY_V_HI_PM - (int64_t)PFCW_CLASSIFY_V_LO_PM) % GB == 0 && DV % GB == 0,
               "GB divides the v grid");
_Static_assert((DU / GA) * (DV / GB) < ((int64_t)1 << (31 - Q_POS)), "reduced quad denominator below 2^31");
_Static_assert(Q_POS > 0 && MAX_BOX_PX << Q_POS <= MAX_COORD,
               "the reduced denominator is even; a box's corners fit corners_coord");

/* A rational's floor form: the value q den + r with 0 <= r < den, den = k 2^sh < 2^31. The grid numerators are
 * linear in the column and the row index, so a row's points and the rows' starts are stepped by adding such
 * pairs (carry from r into q): exact, and in 32 bits. q stays a pixel coordinate or a step of one (|q| < 2^15:
 * the corners are within +-CORNERS_MAX_COORD Q16, the box within +-MAX_BOX_PX). */
typedef struct {
    int32_t q;
    uint32_t r;
} qr_t;

/* v = q k 2^sh + r: floor(v / (k 2^sh)) = floor(floor(v / 2^sh) / k), and |v / 2^sh| < 2^31 (callers' bounds) */
static qr_t qr_of(int64_t v, int32_t k, int sh) {
    const int32_t t = (int32_t)(v >> sh);
    int32_t q = t / k;
    if (q * k > t) q -= 1; /* C truncates: floor */
    qr_t o = {q, (uint32_t)(v - (int64_t)q * ((int64_t)k << sh))};
    return o;
}

static void qr_add(qr_t *a, qr_t b, uint32_t den) {
    a->q += b.q;
    a->r += b.r; /* both below den < 2^31 */
    if (a->r >= den) {
        a->r -= den;
        a->q += 1;
    }
}

/* A grid row along one coordinate: its GRID_U points rint((num + i T) / den) - base for i = 0 .. GRID_U - 1, from
 * pt[0] = (num + den / 2) of the first point and pt[1] = the step T in floor form; den is even, so an exact tie
 * is a zero remainder, and half to even takes one off an odd quotient there. Its own function: its few values
 * stay in registers. */
__attribute__((noinline)) static void grid_line(const qr_t *pt, uint32_t den, int32_t base, int32_t *out) {
    int32_t q = pt[0].q;
    uint32_t r = pt[0].r;
    const int32_t tq = pt[1].q;
    const uint32_t tr = pt[1].r;
    for (int32_t i = 0; i < GRID_U; i++) {
        out[i] = q - base - (int32_t)((uint32_t)q & (uint32_t)(r == 0));
        q += tq;
        r += tr;
        if (r >= den) {
            r -= den;
            q += 1;
        }
    }
}

/* The value of a point alone (p in floor form as above). */
static int32_t grid_point(qr_t p, int32_t base) { return p.q - base - (int32_t)((uint32_t)p.q & (uint32_t)(p.r == 0)); }

/* bit length of v (0 for 0) */
static int bit_length(uint64_t v) { return v ? 64 - __builtin_clzll(v) : 0; }

static int64_t abs64(int64_t v) { return v < 0 ? -v : v; } /* callers' values are far from INT64_MIN */

/* pfcw_div_round(ONE_EXP, d) for odd d = 2 k + 1 > 0: ties away from zero = half up for these positive values,
 * floor((2 ONE_EXP + d) / 2 d), whose numerator is below 2^32: one 32-bit division */
static int32_t ln_coef(uint32_t d) { return (int32_t)((((uint32_t)ONE_EXP << 1) + d) / (2u * d)); }

/* pfcw_mul_q(a, b, 30) where the product's magnitude is below 2^61: rounded half up, never saturates */
static int32_t mul30(int32_t a, int32_t b) { return (int32_t)(((int64_t)a * b + ((int64_t)1 << 29)) >> 30); }

/* ln(x / 2^s) in classify_log (Q24), 0 < x < 2^62: mantissa m in [1, 2) Q30 (rounded, renormalised if it
 * rounds up to 2), 2 atanh(z) with z = (m - 1) / (m + 1) <= 1/3 by Horner in Q30, plus (p - s) ln 2. z in
 * [0, 2^30 / 3], z^2 and the Horner sums below 1.13 2^30: every Q30 product is below 2^61, so the products are
 * pfcw_mul_q's without its saturation (which cannot happen, no flag). */
static int32_t ln_q(int64_t x, int s, pfcw_fx_flags_t *fl) {
    int p = bit_length((uint64_t)x) - 1;
    int64_t m = p >= 30 ? pfcw_rshift_round(x, p - 30) : x << (30 - p);
    if (m == ((int64_t)1 << 31)) {
        m >>= 1;
        p += 1;
    }
    int32_t z = pfcw_div_q(m - ONE_EXP, m + ONE_EXP, Q_EXP, fl);
    int32_t z2 = mul30(z, z);
    int32_t acc = 0;
    for (int k = (int)PFCW_CLASSIFY_LN_TERMS - 1; k >= 0; k--) {
        acc = ln_coef(2u * (uint32_t)k + 1u) + mul30(acc, z2);
    }
    int64_t lnm = 2 * (int64_t)mul30(z, acc);
    return pfcw_sat32(pfcw_rshift_round((int64_t)(p - s) * LN2_Q30 + lnm, Q_EXP - Q_LOG), fl);
}

/* exp(-x / 2^s) in classify_exp (Q30), x >= 0 below 2^40, s <= 30: x = k ln 2 + r (exact: k's 6 bits by shift
 * and subtract, 0 once k > 62), exp(-r) by Horner e = 1 - r e / n (pfcw_div_round by n 2^30, ties away: with
 * r e = A 2^30 + B, A = q n + a, that is q + (2 a + (B >= 2^29) >= n); A < 2^30, so one 32-bit division),
 * then 2^-k rounded. */
static int64_t exp_neg(int64_t x, int s) {
    int64_t r = x << (Q_EXP - s);
    if (r >= 63 * LN2_Q30) return 0;
    int k = 0;
    for (int b = 5; b >= 0; b--) {
        if (r >= (LN2_Q30 << b)) {
            r -= LN2_Q30 << b;
            k |= 1 << b;
        }
    }
    int64_t e = ONE_EXP;
    for (uint32_t n = PFCW_CLASSIFY_EXP_TERMS; n >= 1; n--) {
        const uint64_t re = (uint64_t)r * (uint64_t)e; /* < 2^60 */
        const uint32_t a = (uint32_t)(re >> Q_EXP), b = (uint32_t)re & (((uint32_t)1 << Q_EXP) - 1u);
        const uint32_t q = a / n, rem = a - q * n;
        e = ONE_EXP - (int64_t)(q + (2u * rem + (b >= ((uint32_t)1 << (Q_EXP - 1))) >= n));
    }
    return pfcw_rshift_round(e, k);
}

/* the right shift that brings a magnitude below 2^30 */
static int norm_shift(int64_t mx) {
    int b = bit_length((uint64_t)mx);
    return b > 30 ? b - 30 : 0;
}

/* ln |v| (Q24) of an int64 3-vector, 0 for the zero vector (*zero set): components shifted (rounded) below 2^30
 * so the sum of squares (< 3 2^60) fits int64. */
static int32_t log_len(const int64_t v[3], int *zero, pfcw_fx_flags_t *fl) {
    int64_t mx = 0;
    for (int k = 0; k < 3; k++)
        if (abs64(v[k]) > mx) mx = abs64(v[k]);
    if (mx == 0) {
        *zero = 1;
        return 0;
    }
    int s = norm_shift(mx);
    int64_t sum = 0;
    for (int k = 0; k < 3; k++) {
        int64_t w = pfcw_rshift_round(v[k], s);
        sum += w * w;
    }
    return (int32_t)pfcw_rshift_round(ln_q(sum, -2 * s, fl), 1);
}

/* ---------------------------------------------------------------- pixel classes */

/* golden.plate.colour in integers: low chroma c < WHITE_CHROMA or WHITE_REL_INV c < max; hue bands as
 * lo c <= h c < hi c, h c = sector base c + 60 (difference), 360 c added below 0 (every value < 2^17). Each
 * sector meets only the bands the asserts below leave it: the red one (h in [0, 60] or [300, 360)) yellow's
 * upper part, the green one ([60, 180]) yellow's and green's, the blue one ([180, 300]) blue's; the bands are
 * disjoint, so the first match of golden's order is the only one. */
_Static_assert(PFCW_CLASSIFY_YELLOW_LO_DEG > 0 && PFCW_CLASSIFY_YELLOW_LO_DEG <= 60 &&
                   PFCW_CLASSIFY_YELLOW_HI_DEG > 60 && PFCW_CLASSIFY_YELLOW_HI_DEG == PFCW_CLASSIFY_GREEN_LO_DEG &&
                   PFCW_CLASSIFY_GREEN_HI_DEG <= 180 && PFCW_CLASSIFY_BLUE_LO_DEG > 180 &&
                   PFCW_CLASSIFY_BLUE_HI_DEG <= 300,
               "the hue bands lie in the sectors pixel_class tests them in");
static int32_t pixel_class(int32_t r, int32_t g, int32_t b) {
    /* the sector first (golden's order: r if it is the maximum, else g if it is, else b), then the minimum */
    int32_t mx, mn, sector;
    if (r >= g && r >= b) {
        mx = r, mn = g < b ? g : b, sector = 0;
    } else if (g >= b) {
        mx = g, mn = r < b ? r : b, sector = 1;
    } else {
        mx = b, mn = r < g ? r : g, sector = 2;
    }
    const int32_t c = mx - mn;
    if (mx < (int32_t)PFCW_CLASSIFY_DARK_MAX) return PFCW_CLASSIFY_PIXEL_DARK;
    if (c < (int32_t)PFCW_CLASSIFY_WHITE_CHROMA || c * (int32_t)PFCW_CLASSIFY_WHITE_REL_INV < mx)
        return mx >= (int32_t)PFCW_CLASSIFY_WHITE_MIN ? PFCW_CLASSIFY_PIXEL_WHITE : PFCW_CLASSIFY_PIXEL_OTHER;
    if (sector == 0) /* h c = 60 (g - b), + 360 c below 0: yellow needs g > b */
        return 60 * (g - b) >= (int32_t)PFCW_CLASSIFY_YELLOW_LO_DEG * c ? PFCW_CLASSIFY_PIXEL_YELLOW
                                                                        : PFCW_CLASSIFY_PIXEL_OTHER;
    if (sector == 1) { /* h c = 120 c + 60 (b - r) >= 60 c >= yellow's lower bound */
        const int32_t d = 60 * (b - r);
        if (d < ((int32_t)PFCW_CLASSIFY_YELLOW_HI_DEG - 120) * c) return PFCW_CLASSIFY_PIXEL_YELLOW;
        return d < ((int32_t)PFCW_CLASSIFY_GREEN_HI_DEG - 120) * c ? PFCW_CLASSIFY_PIXEL_GREEN
                                                                   : PFCW_CLASSIFY_PIXEL_OTHER;
    }
    const int32_t d = 60 * (r - g); /* h c = 240 c + d: (lo - 240) c <= d < (hi - 240) c as one unsigned test */
    return (uint32_t)(d - ((int32_t)PFCW_CLASSIFY_BLUE_LO_DEG - 240) * c)
                   < (uint32_t)(((int32_t)PFCW_CLASSIFY_BLUE_HI_DEG - (int32_t)PFCW_CLASSIFY_BLUE_LO_DEG) * c)
               ? PFCW_CLASSIFY_PIXEL_BLUE
               : PFCW_CLASSIFY_PIXEL_OTHER;
}

pfcw_classify_status_t pfcw_classify_pixels(uint32_t n, const uint8_t *rgb, uint8_t *classes) {
    if (n > 0 && (rgb == NULL || classes == NULL)) return PFCW_CLASSIFY_STATUS_BAD_INPUT;
    for (uint32_t i = 0; i < n; i++)
        classes[i] = (uint8_t)pixel_class(rgb[3 * (size_t)i], rgb[3 * (size_t)i + 1], rgb[3 * (size_t)i + 2]);
    return PFCW_CLASSIFY_STATUS_OK;
}

/* ---------------------------------------------------------------- the aspect ratio, as a log */

/* ln((e0 + e2) / (e1 + e3)) of the side lengths (Q16, floor isqrt of exact squares < 2^61); *st degenerate if
 * either sum is 0. */
static int32_t quad_log_aspect(const int32_t *c, pfcw_classify_status_t *st, pfcw_fx_flags_t *fl) {
    int64_t e[4];
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) % 4;
        int64_t dx = (int64_t)c[2 * j] - c[2 * i], dy = (int64_t)c[2 * j + 1] - c[2 * i + 1];
        e[i] = pfcw_isqrt64((uint64_t)(dx * dx + dy * dy));
    }
    if (e[1] + e[3] == 0 || e[0] + e[2] == 0) {
        *st = PFCW_CLASSIFY_STATUS_DEGENERATE;
        return 0;
    }
    return ln_q(e[0] + e[2], 0, fl) - ln_q(e[1] + e[3], 0, fl);
}

/* twice the signed area of the triangle (d[a], d[b], d[c]); the points are below 2^29 apart: < 2^61 */
static int64_t area(int64_t d[4][2], int a, int b, int c) {
    return (d[b][0] - d[a][0]) * (d[c][1] - d[a][1]) - (d[b][1] - d[a][1]) * (d[c][0] - d[a][0]);
}

/* golden's rectangle_aspect: the rays' triple products are fx times triangle areas; see the twin's
 * rect_log_aspect for the derivation and bounds. */
static int32_t rect_log_aspect(const int32_t *c, const pfcw_pose_camera_t *cam, pfcw_classify_status_t *st,
                               pfcw_fx_flags_t *fl) {
    int64_t m[4][3];
    for (int i = 0; i < 4; i++) {
        /* (v - cy) fx < 2^30 2^30: int64; |u - cx| < 2^30 by the input limits */
        m[i][0] = (int64_t)c[2 * i] - cam->cx;
        m[i][1] = cam->fx == cam->fy ? (int64_t)c[2 * i + 1] - cam->cy /* what the division gives, exactly */
                                     : pfcw_div_round(((int64_t)c[2 * i + 1] - cam->cy) * cam->fx, cam->fy, fl);
        m[i][2] = cam->fx;
        if (abs64(m[i][1]) >= RAY_LIMIT) {
            *st = PFCW_CLASSIFY_STATUS_BAD_INPUT;
            return 0;
        }
    }
    int64_t mx = 0;
    for (int i = 1; i < 4; i++)
        for (int k = 0; k < 2; k++)
            if (abs64(m[i][k] - m[0][k]) > mx) mx = abs64(m[i][k] - m[0][k]);
    int b = bit_length((uint64_t)mx), sd = b > 29 ? b - 29 : 0;
    int64_t d[4][2] = {{0, 0}};
    for (int i = 1; i < 4; i++)
        for (int k = 0; k < 2; k++) d[i][k] = pfcw_rshift_round(m[i][k] - m[0][k], sd);
    int64_t n2 = area(d, 0, 2, 3), d2 = area(d, 1, 2, 3), n4 = area(d, 0, 2, 1), d4 = area(d, 3, 2, 1);
    if (d2 == 0 || d4 == 0) {
        *st = PFCW_CLASSIFY_STATUS_DEGENERATE;
        return 0;
    }
    int s2 = norm_shift(abs64(n2) > abs64(d2) ? abs64(n2) : abs64(d2));
    int s4 = norm_shift(abs64(n4) > abs64(d4) ? abs64(n4) : abs64(d4));
    n2 = pfcw_rshift_round(n2, s2);
    d2 = pfcw_rshift_round(d2, s2);
    n4 = pfcw_rshift_round(n4, s4);
    d4 = pfcw_rshift_round(d4, s4);
    if (d2 == 0 || d4 == 0) {
        *st = PFCW_CLASSIFY_STATUS_DEGENERATE;
        return 0;
    }
    int64_t w[3], h[3]; /* |n|, |d| <= 2^30, rays < 2^30: < 2^61 */
    for (int k = 0; k < 3; k++) {
        w[k] = n2 * m[1][k] - d2 * m[0][k];
        h[k] = n4 * m[3][k] - d4 * m[0][k];
    }
    int zw = 0, zh = 0;
    int32_t lw = log_len(w, &zw, fl), lh = log_len(h, &zh, fl);
    if (zw || zh) {
        *st = PFCW_CLASSIFY_STATUS_DEGENERATE;
        return 0;
    }
    /* four logs, each |.| < 44: the sum stays inside int32 Q24 */
    return lw - lh + ln_q(abs64(d4), 0, fl) - ln_q(abs64(d2), 0, fl);
}

/* ---------------------------------------------------------------- the classifier */

static int region_known(int32_t region) {
    if (region == PFCW_PLATES_REGION_GENERIC) return 1;
    for (int32_t i = 0; i < N_PLATES; i++)
        if (PLATES[i].region == region) return 1;
    return 0;
}

static int inputs_ok(const uint8_t *rgb, int32_t roi_x0, int32_t roi_y0, int32_t roi_w, int32_t roi_h,
                     int32_t stride, const int32_t *corners, const int32_t *box, int32_t region,
                     const pfcw_pose_camera_t *cam) {
    if (rgb == NULL) return 0;
    if (roi_w < 1 || roi_w > (int32_t)PFCW_CORNERS_MAX_ROI_W || roi_h < 1 || roi_h > (int32_t)PFCW_CORNERS_MAX_ROI_H)
        return 0;
    if ((int64_t)stride < 3 * (int64_t)roi_w || abs64(roi_x0) > MAX_BOX_PX || abs64(roi_y0) > MAX_BOX_PX) return 0;
    if (!region_known(region)) return 0;
    if (corners != NULL) {
        for (int i = 0; i < 8; i++)
            if (abs64(corners[i]) > MAX_COORD) return 0;
        if (cam != NULL && !(cam->fx > 0 && cam->fx <= MAX_FOCAL && cam->fy > 0 && cam->fy <= MAX_FOCAL &&
                             abs64(cam->cx) <= MAX_COORD && abs64(cam->cy) <= MAX_COORD))
            return 0;
        return 1;
    }
    if (box == NULL || box[0] > box[2] || box[1] > box[3]) return 0;
    for (int i = 0; i < 4; i++)
        if (abs64(box[i]) > MAX_BOX_PX) return 0;
    return 1;
}

static int64_t vote(int32_t cls, const int32_t counts[N_CLASSES]) {
    return (int64_t)counts[cls] *
           (cls == PFCW_CLASSIFY_PIXEL_WHITE ? PFCW_CLASSIFY_WHITE_WEIGHT_X2 : PFCW_CLASSIFY_COLOURED_WEIGHT_X2);
}

static pfcw_classify_status_t fail(pfcw_classify_result_t *out, pfcw_classify_status_t st, pfcw_fx_flags_t fl) {
    *out = (pfcw_classify_result_t){0};
    out->status = st;
    out->fx_flags = (int32_t)fl;
    return st;
}

pfcw_classify_status_t pfcw_classify_plate(const uint8_t *rgb, int32_t roi_x0, int32_t roi_y0, int32_t roi_w,
                                           int32_t roi_h, int32_t stride, const int32_t *corners,
                                           const int32_t *box, int32_t region, const pfcw_pose_camera_t *cam,
                                           pfcw_classify_result_t *out) {
    pfcw_fx_flags_t fl = 0;
    if (out == NULL) return PFCW_CLASSIFY_STATUS_BAD_INPUT;
    if (!inputs_ok(rgb, roi_x0, roi_y0, roi_w, roi_h, stride, corners, box, region, cam))
        return fail(out, PFCW_CLASSIFY_STATUS_BAD_INPUT, fl);

    /* 1-2. the grid: u = a / DU, v = b / DV exactly; a point's numerator over den, rounded half to even:
     * with h = den / 2 (den even), num + h = Q den + R gives Q, less one on an exact tie (R = 0) with Q odd.
     * Along a row the numerator is S + i T, from row to row S and T step by dS, dT (all four linear in the grid
     * indices: the bilinear weights (DU - aa)(DV - bb), aa (DV - bb), aa bb, (DU - aa) bb expanded), each held
     * in floor form (qr_t); a grid row's x's and y's are stepped in grid_line. */
    int32_t counts[N_CLASSES] = {0};
    int32_t n = 0;
    /* the grid in lowest terms: aa / DU = (a0 + da i) / DU with a0, da, DU divided by GA, bb likewise by GB */
    const int64_t a0 = (int64_t)PFCW_CLASSIFY_U_LO_PM * (GRID_U - 1) / GA, du = DU / GA;
    const int64_t da = ((int64_t)PFCW_CLASSIFY_U_HI_PM - (int64_t)PFCW_CLASSIFY_U_LO_PM) / GA; /* aa = a0 + da i */
    const int64_t b0 = (int64_t)PFCW_CLASSIFY_V_LO_PM * (GRID_V - 1) / GB, dv = DV / GB;
    const int64_t db = ((int64_t)PFCW_CLASSIFY_V_HI_PM - (int64_t)PFCW_CLASSIFY_V_LO_PM) / GB; /* bb = b0 + db j */
    /* a box is the quad of its corners (x0, y0), (x1, y0), (x1, y1), (x0, y1) in Q16: the same rationals (the quad's
     * weights sum the box's (x0 DU + aa (x1 - x0)) / DU times DV 2^16 over DU DV 2^16), within +-MAX_COORD */
    int32_t bq[8];
    const int32_t *q = corners;
    if (q == NULL) {
        for (int k = 0; k < 4; k++) {
            bq[2 * k] = box[k == 1 || k == 2 ? 2 : 0] * (1 << Q_POS);
            bq[2 * k + 1] = box[k >= 2 ? 3 : 1] * (1 << Q_POS);
        }
        q = bq;
    }
    /* per coordinate, the denominator kd 2^16 and S, dS, T, dT of row 0: num = du dv c0 + bb du (c3 - c0) + aa
     * (dv (c1 - c0) + bb e), e = (c2 - c3) - (c1 - c0); the corner differences below 2^31, the sum below 2^42
     * (S / 2^16 < 2^26) */
    const int32_t kd = (int32_t)(du * dv), sh = Q_POS;
    int64_t sv[2][4];
    for (int k = 0; k < 2; k++) {
        const int64_t c0 = q[k], c1 = q[2 + k], c2 = q[4 + k], c3 = q[6 + k];
        const int64_t e = (c2 - c3) - (c1 - c0), u = dv * (c1 - c0) + b0 * e;
        sv[k][0] = du * dv * c0 + b0 * du * (c3 - c0) + a0 * u;
        sv[k][1] = db * (du * (c3 - c0) + a0 * e);
        sv[k][2] = da * u;
        sv[k][3] = da * db * e;
    }
    /* per class: the pixel count and the colour sums R + G 2^16 and B (each below 192 x 255 < 2^16); a row whose
     * points are those of the row before (same pixels: its y constant and the same, the same x's) adds that row's
     * tallies again, and a point on the pixel of the one before it adds that pixel's class and colour again */
    uint32_t srg[N_CLASSES] = {0}, sbl[N_CLASSES] = {0};
    {
        const uint32_t dx = (uint32_t)kd << sh, dy = dx; /* even: a tie is R = 0 */
        /* in floor form: the rows' first x, x step, first y, y step and last y (S + (GRID_U - 1) T; below 2^47, its
         * / 2^16 below 2^31), then what each steps by from row to row */
        const int64_t h = dx / 2, v[10] = {sv[0][0] + h, sv[0][2], sv[1][0] + h, sv[1][2],
                                           sv[1][0] + h + (GRID_U - 1) * sv[1][2], sv[0][1], sv[0][3], sv[1][1],
                                           sv[1][3], sv[1][1] + (GRID_U - 1) * sv[1][3]};
        qr_t st[10];
        for (int k = 0; k < 10; k++) st[k] = qr_of(v[k], kd, sh);
        int32_t xs[2][GRID_U], rc[N_CLASSES] = {0}, last_y = 0, have_last = 0;
        uint32_t rrg[N_CLASSES] = {0}, rbl[N_CLASSES] = {0};
        for (int32_t j = 0; j < GRID_V; j++) {
            int32_t *x = xs[j & 1], ys[GRID_U]; /* ROI coordinates: |x|, |y| < 2^15, |roi_x0|, |roi_y0| < 2^13 */
            grid_line(&st[0], dx, roi_x0, x);
            /* rint of a linear function is monotone: equal ends, a constant y */
            const int32_t y0 = grid_point(st[2], roi_y0), flat = y0 == grid_point(st[4], roi_y0);
            if (flat) {
                for (int32_t i = 0; i < GRID_U; i++) ys[i] = y0;
            } else {
                grid_line(&st[2], dy, roi_y0, ys);
            }
            int same = flat && have_last && ys[0] == last_y;
            for (int32_t i = 0; same && i < GRID_U; i++) same = x[i] == xs[(j & 1) ^ 1][i];
            if (!same) {
                for (int k = 0; k < N_CLASSES; k++) rc[k] = 0, rrg[k] = 0, rbl[k] = 0;
                size_t last_off = SIZE_MAX;
                int32_t cls = 0;
                uint32_t vrg = 0, vb = 0;
                for (int32_t i = 0; i < GRID_U; i++) {
                    if ((uint32_t)x[i] >= (uint32_t)roi_w || (uint32_t)ys[i] >= (uint32_t)roi_h) continue;
                    const size_t o = (size_t)ys[i] * (size_t)stride + 3 * (size_t)x[i];
                    if (o != last_off) {
                        const uint8_t *p = rgb + o;
                        cls = pixel_class(p[0], p[1], p[2]);
                        vrg = (uint32_t)p[0] | (uint32_t)p[1] << 16;
                        vb = p[2];
                        last_off = o;
                    }
                    rc[cls]++;
                    rrg[cls] += vrg;
                    rbl[cls] += vb;
                }
                have_last = flat;
                last_y = ys[0];
            }
            for (int k = 0; k < N_CLASSES; k++) counts[k] += rc[k], srg[k] += rrg[k], sbl[k] += rbl[k];
            for (int k = 0; k < 5; k++) qr_add(&st[k], st[5 + k], dx);
        }
    }
    for (int32_t k = 0; k < N_CLASSES; k++) n += counts[k];
    if (n == 0) return fail(out, PFCW_CLASSIFY_STATUS_OUT_OF_IMAGE, fl);
    int32_t bg = VOTE_ORDER[0];
    for (int i = 1; i < 4; i++)
        if (vote(VOTE_ORDER[i], counts) > vote(bg, counts)) bg = VOTE_ORDER[i];
    int32_t ch = -1;
    for (int i = 0; i < 5; i++) {
        if (CHAR_ORDER[i] == bg) continue;
        if (ch < 0 || counts[CHAR_ORDER[i]] > counts[ch]) ch = CHAR_ORDER[i];
    }
    int32_t nc = counts[ch];
    const int32_t sum[3] = {(int32_t)(srg[ch] & 0xffffu), (int32_t)(srg[ch] >> 16), (int32_t)sbl[ch]};

    /* 3. ln aspect */
    pfcw_classify_status_t st = PFCW_CLASSIFY_STATUS_OK;
    int32_t log_aspect, sigma;
    if (corners != NULL && cam != NULL) {
        log_aspect = rect_log_aspect(corners, cam, &st, &fl);
        sigma = (int32_t)PFCW_CLASSIFY_SIGMA_CAMERA_PM;
    } else if (corners != NULL) {
        log_aspect = quad_log_aspect(corners, &st, &fl);
        sigma = (int32_t)PFCW_CLASSIFY_SIGMA_QUAD_PM;
    } else {
        log_aspect = ln_q((int64_t)box[2] - box[0] + 1, 0, &fl) - ln_q((int64_t)box[3] - box[1] + 1, 0, &fl);
        sigma = (int32_t)PFCW_CLASSIFY_SIGMA_BOX_PM;
    }
    if (st != PFCW_CLASSIFY_STATUS_OK) return fail(out, st, fl);

    /* 4. candidates of the background colour in the region, else in every region */
    int32_t cand[PFCW_PLATES_COUNT], nk = 0;
    for (int32_t i = 0; i < N_PLATES; i++)
        if ((region == PFCW_PLATES_REGION_GENERIC || PLATES[i].region == region) && PLATES[i].colour == bg)
            cand[nk++] = i;
    if (nk == 0)
        for (int32_t i = 0; i < N_PLATES; i++)
            if (PLATES[i].colour == bg) cand[nk++] = i;
    if (nk == 0) return fail(out, PFCW_CLASSIFY_STATUS_NO_CANDIDATE, fl);

    int64_t et[PFCW_PLATES_COUNT], at[PFCW_PLATES_COUNT]; /* E and A, classify_log in int64 */
    for (int32_t i = 0; i < nk; i++) {
        const plate_q_t *p = &PLATES[cand[i]];
        int64_t lr = (int64_t)log_aspect - p->log_aspect;
        if (lr > MAX_LOG) lr = MAX_LOG;
        if (lr < -MAX_LOG) lr = -MAX_LOG;
        /* t = lr / sigma (|t| < 2^30.4 Q24), A = t^2 / 2 (Q48 -> Q24) */
        int64_t t = pfcw_div_round(lr * 1000, sigma, &fl);
        int64_t aa = pfcw_rshift_round(t * t, Q_LOG + 1), cc = 0;
        if (nc > 0) { /* D / (4 sigma_c^2 nc^2), D < 2^33 exact */
            int64_t dd = 0;
            for (int k = 0; k < 3; k++) {
                int64_t dk = sum[k] - (int64_t)nc * p->ch[k];
                dd += dk * dk;
            }
            cc = pfcw_div_round(dd << Q_LOG,
                                4 * (int64_t)PFCW_CLASSIFY_CHAR_SIGMA * (int64_t)PFCW_CLASSIFY_CHAR_SIGMA * nc * nc, &fl);
        }
        et[i] = aa + cc;
        at[i] = aa;
    }
    int32_t best = 0;
    for (int32_t i = 1; i < nk; i++) /* smallest E, then smallest A, then the later key */
        if (et[i] < et[best] || (et[i] == et[best] && at[i] <= at[best])) best = i;
    int64_t total = 0; /* <= plates_count 2^30 */
    for (int32_t i = 0; i < nk; i++) total += exp_neg(et[i] - et[best], Q_LOG);
    int32_t posterior = pfcw_div_q(ONE_EXP, total, Q_CONF, &fl);
    int64_t share = pfcw_div_q((int64_t)counts[bg] * 1000, (int64_t)n * (int64_t)PFCW_CLASSIFY_SHARE_FULL_PM, Q_CONF, &fl);
    if (share > ONE_CONF) share = ONE_CONF;
    int32_t conf = pfcw_mul_q(pfcw_mul_q((int32_t)share, posterior, Q_CONF, &fl), (int32_t)exp_neg(at[best], Q_LOG + 1),
                              Q_EXP, &fl);

    out->status = PFCW_CLASSIFY_STATUS_OK;
    out->plate = PLATES[cand[best]].key;
    out->confidence = conf;
    out->samples = n;
    out->background = bg;
    out->bg_count = counts[bg];
    out->character = ch;
    out->char_count = nc;
    out->log_aspect = log_aspect;
    out->candidates = nk;
    out->posterior = posterior;
    out->fx_flags = (int32_t)fl;
    return PFCW_CLASSIFY_STATUS_OK;
}

pfcw_classify_status_t pfcw_classify_plate_size(int32_t plate, pfcw_pose_plate_t *out) {
    if (out == NULL || plate < 0 || plate >= N_PLATES) return PFCW_CLASSIFY_STATUS_BAD_INPUT;
    out->width = PLATES[plate].width;
    out->height = PLATES[plate].height;
    return PFCW_CLASSIFY_STATUS_OK;
}

size_t pfcw_classify_result_size(void) { return sizeof(pfcw_classify_result_t); }

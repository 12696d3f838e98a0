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

/* (a + d i) / den rounded half to even (numpy's rint) for i = 0, 1, ...: the floor quotient and remainder carried
 * along, one division for the start and one for the step instead of one per point (exact; den > 0) */
typedef struct {
    int64_t q, r, dq, dr, den;
} stepper_t;

static void step_init(stepper_t *s, int64_t a, int64_t d, int64_t den) {
    s->den = den;
    s->q = a / den;
    s->r = a % den;
    if (s->r < 0) {
        s->q -= 1;
        s->r += den;
    }
    s->dq = d / den;
    s->dr = d % den;
    if (s->dr < 0) {
        s->dq -= 1;
        s->dr += den;
    }
}

static int64_t step_value(const stepper_t *s) {
    return s->q + (2 * s->r > s->den || (2 * s->r == s->den && s->q % 2 != 0));
}

static void step_next(stepper_t *s) {
    s->q += s->dq;
    s->r += s->dr;
    if (s->r >= s->den) {
        s->r -= s->den;
        s->q += 1;
    }
}

static int bit_length(uint64_t v) {
    int n = 0;
    while (v != 0) {
        n++;
        v >>= 1;
    }
    return n;
}

static int64_t abs64(int64_t v) { return v < 0 ? -v : v; } /* callers' values are far from INT64_MIN */

/* ln(x / 2^s) in classify_log (Q24), 0 < x < 2^62: mantissa m in [1, 2) Q30 (rounded, renormalised if it
 * rounds up to 2), 2 atanh(z) with z = (m - 1) / (m + 1) <= 1/3 by Horner in Q30, plus (p - s) ln 2. */
static int32_t ln_q(int64_t x, int s, pfcw_fx_flags_t *fl) {
    int p = bit_length((uint64_t)x) - 1;
    int64_t m = p >= 30 ? pfcw_rshift_round(x, p - 30) : x << (30 - p);
    if (m == ((int64_t)1 << 31)) {
        m >>= 1;
        p += 1;
    }
    int32_t z = pfcw_div_q(m - ONE_EXP, m + ONE_EXP, Q_EXP, fl);
    int32_t z2 = pfcw_mul_q(z, z, Q_EXP, fl);
    int64_t acc = 0;
    for (int k = (int)PFCW_CLASSIFY_LN_TERMS - 1; k >= 0; k--) {
        /* acc <= 1 + z^2 / (1 - z^2) < 1.13: inside int32 Q30 */
        acc = pfcw_div_round(ONE_EXP, 2 * k + 1, fl) + pfcw_mul_q((int32_t)acc, z2, Q_EXP, fl);
    }
    int64_t lnm = 2 * (int64_t)pfcw_mul_q(z, (int32_t)acc, Q_EXP, fl);
    return pfcw_sat32(pfcw_rshift_round((int64_t)(p - s) * LN2_Q30 + lnm, Q_EXP - Q_LOG), fl);
}

/* exp(-x / 2^s) in classify_exp (Q30), x >= 0 below 2^40, s <= 30: x = k ln 2 + r (exact), exp(-r) by Horner
 * e = 1 - r e / n (r, e <= 2^30: products < 2^60), then 2^-k rounded (0 once k > 62). */
static int64_t exp_neg(int64_t x, int s) {
    int64_t x30 = x << (Q_EXP - s);
    int64_t k = x30 / LN2_Q30;
    if (k > 62) return 0;
    int64_t r = x30 - k * LN2_Q30;
    int64_t e = ONE_EXP;
    pfcw_fx_flags_t fl = 0; /* no flag can rise: n > 0 and the quotient is below 2^30 */
    for (int64_t n = (int64_t)PFCW_CLASSIFY_EXP_TERMS; n >= 1; n--) e = ONE_EXP - pfcw_div_round(r * e, n << Q_EXP, &fl);
    return pfcw_rshift_round(e, (int)k);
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
 * lo c <= h c < hi c, h c = sector base c + 60 (difference), 360 c added below 0 (every value < 2^17). */
static int32_t pixel_class(int32_t r, int32_t g, int32_t b) {
    int32_t mx = r > g ? (r > b ? r : b) : (g > b ? g : b);
    int32_t mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
    int32_t c = mx - mn, hc;
    if (mx < (int32_t)PFCW_CLASSIFY_DARK_MAX) return PFCW_CLASSIFY_PIXEL_DARK;
    if (c < (int32_t)PFCW_CLASSIFY_WHITE_CHROMA || c * (int32_t)PFCW_CLASSIFY_WHITE_REL_INV < mx)
        return mx >= (int32_t)PFCW_CLASSIFY_WHITE_MIN ? PFCW_CLASSIFY_PIXEL_WHITE : PFCW_CLASSIFY_PIXEL_OTHER;
    if (mx == r) {
        hc = 60 * (g - b);
        if (hc < 0) hc += 360 * c;
    } else if (mx == g) {
        hc = 120 * c + 60 * (b - r);
    } else {
        hc = 240 * c + 60 * (r - g);
    }
    if ((int32_t)PFCW_CLASSIFY_YELLOW_LO_DEG * c <= hc && hc < (int32_t)PFCW_CLASSIFY_YELLOW_HI_DEG * c)
        return PFCW_CLASSIFY_PIXEL_YELLOW;
    if ((int32_t)PFCW_CLASSIFY_GREEN_LO_DEG * c <= hc && hc < (int32_t)PFCW_CLASSIFY_GREEN_HI_DEG * c)
        return PFCW_CLASSIFY_PIXEL_GREEN;
    if ((int32_t)PFCW_CLASSIFY_BLUE_LO_DEG * c <= hc && hc < (int32_t)PFCW_CLASSIFY_BLUE_HI_DEG * c)
        return PFCW_CLASSIFY_PIXEL_BLUE;
    return PFCW_CLASSIFY_PIXEL_OTHER;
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
        m[i][1] = pfcw_div_round(((int64_t)c[2 * i + 1] - cam->cy) * cam->fx, cam->fy, fl);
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

    /* 1-2. the grid: u = a / DU, v = b / DV exactly; a quad point's numerator < 2^57, rounded half to even */
    int32_t counts[N_CLASSES] = {0};
    int64_t sums[N_CLASSES][3] = {{0}};
    int32_t n = 0;
    const int64_t a0 = (int64_t)PFCW_CLASSIFY_U_LO_PM * (GRID_U - 1);
    const int64_t da = (int64_t)PFCW_CLASSIFY_U_HI_PM - (int64_t)PFCW_CLASSIFY_U_LO_PM; /* aa = a0 + da i */
    for (int32_t j = 0; j < GRID_V; j++) {
        int64_t bb = (int64_t)PFCW_CLASSIFY_V_LO_PM * (GRID_V - 1) +
                     ((int64_t)PFCW_CLASSIFY_V_HI_PM - (int64_t)PFCW_CLASSIFY_V_LO_PM) * j;
        /* x and y are linear in aa along a grid row: numerator(aa) = n0 + aa n1 */
        stepper_t sx, sy;
        if (corners != NULL) {
            /* weights (DU - aa)(DV - bb), aa (DV - bb), aa bb, (DU - aa) bb */
            int64_t nx0 = 0, ny0 = 0, nx1 = 0, ny1 = 0;
            const int64_t w0[4] = {DU * (DV - bb), 0, 0, DU * bb}, w1[4] = {-(DV - bb), DV - bb, bb, -bb};
            for (int k = 0; k < 4; k++) {
                nx0 += w0[k] * corners[2 * k];
                ny0 += w0[k] * corners[2 * k + 1];
                nx1 += w1[k] * corners[2 * k];
                ny1 += w1[k] * corners[2 * k + 1];
            }
            const int64_t den = (DU * DV) << Q_POS;
            step_init(&sx, nx0 + a0 * nx1, da * nx1, den);
            step_init(&sy, ny0 + a0 * ny1, da * ny1, den);
        } else {
            step_init(&sx, (int64_t)box[0] * DU + a0 * ((int64_t)box[2] - box[0]), da * ((int64_t)box[2] - box[0]), DU);
            step_init(&sy, (int64_t)box[1] * DV + bb * ((int64_t)box[3] - box[1]), 0, DV);
        }
        for (int32_t i = 0; i < GRID_U; i++, step_next(&sx), step_next(&sy)) {
            const int64_t x = step_value(&sx), y = step_value(&sy);
            if (x < roi_x0 || x >= (int64_t)roi_x0 + roi_w || y < roi_y0 || y >= (int64_t)roi_y0 + roi_h) continue;
            const uint8_t *px = rgb + (size_t)(y - roi_y0) * (size_t)stride + 3 * (size_t)(x - roi_x0);
            int32_t cls = pixel_class(px[0], px[1], px[2]);
            counts[cls]++;
            n++;
            for (int k = 0; k < 3; k++) sums[cls][k] += px[k];
        }
    }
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
                int64_t dk = sums[ch][k] - (int64_t)nc * p->ch[k];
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

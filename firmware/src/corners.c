/* Sub-pixel plate corners in fixed point; see pfcw_corners.h. Bit-true twin: golden/fixed/corners_q.py, whose
 * functions carry the same names (without pfcw_corners_) and state the same formats; the float reference is
 * golden/plate/corners.py with channels.py, morph.py, coarse.py, edges.py, linefit.py.
 *
 * Formats: levels Q8, border points Q12, corners and scan-line crossings Q16, line normals Q30, line offsets,
 * residuals and RMS Q16, FLAT mix Q24. Ratios of the float reference are compared as cross-multiplied
 * integers (exact); the roundings are the border centroids, line fits, intersections and the FLAT mix.
 * Every int64 intermediate is bounded by the ROI limits (coordinates < 2^11 px inside the ROI, corners
 * clamped to CORNERS_MAX_COORD); the bounds are stated where they are tight. Done: every step of the float
 * reference with its default CornerParams (FLAT refinement and EU band included), as in the twin.
 *
 * Speed (Cortex-M4): the per-pixel and per-sample loops run in int32 where the bounds allow (32 x 32 -> 64-bit
 * multiplies where they do not), the fixed-point helpers they need are inlined with the library's values and
 * flags, tests against per-mille constants become precomputed integer bounds, and the k = 3 closing works on
 * two levels at a time (SSUB16 / SEL). Every change gives the same bits as the twin. */
#include "pfcw_corners.h"

#include <string.h>
#if defined(__ARM_FEATURE_SIMD32)
#include <arm_acle.h> /* __ssub16, __sel: the closing's lane-wise max and min */
#endif

#include "pfcw_fxmath.h"

_Static_assert((-1 >> 1) == -1, "arithmetic right shift required");
_Static_assert(sizeof(pfcw_corners_result_t) == PFCW_MSG_CORNERS_RESULT_BYTES, "result layout = corners_result");
_Static_assert(offsetof(pfcw_corners_result_t, corners) == PFCW_MSG_CORNERS_RESULT_TL_X_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, lines) == PFCW_MSG_CORNERS_RESULT_TOP_A_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, scanned) == PFCW_MSG_CORNERS_RESULT_SCANNED_TOP_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, points) == PFCW_MSG_CORNERS_RESULT_POINTS_TOP_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, inliers) == PFCW_MSG_CORNERS_RESULT_INLIERS_TOP_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, rms) == PFCW_MSG_CORNERS_RESULT_RMS_TOP_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, quality) == PFCW_MSG_CORNERS_RESULT_QUALITY_OFFSET, "layout");
_Static_assert(offsetof(pfcw_corners_result_t, fx_flags) == PFCW_MSG_CORNERS_RESULT_FX_FLAGS_OFFSET, "layout");
_Static_assert(PFCW_CORNERS_MAX_LINES >= PFCW_CORNERS_COARSE_MAX_LINES, "point buffers hold MAX_LINES");

/* the table's constants are unsigned; every use below is signed arithmetic */
#define K(name) ((int64_t)PFCW_CORNERS_##name)
#define K32(name) ((int32_t)PFCW_CORNERS_##name)
#define Q_LEVEL ((int)PFCW_Q_CORNERS_LEVEL_FRAC_BITS)
#define Q_PX ((int)PFCW_Q_CORNERS_POINT_FRAC_BITS)
#define Q_POS ((int)PFCW_Q_CORNERS_COORD_FRAC_BITS)
#define Q_UNIT ((int)PFCW_Q_CORNERS_UNIT_FRAC_BITS)
#define Q_DIST ((int)PFCW_Q_CORNERS_DIST_FRAC_BITS)
#define Q_MIX ((int)PFCW_Q_CORNERS_MIX_FRAC_BITS)
#define Q_QUALITY ((int)PFCW_Q_CORNERS_QUALITY_FRAC_BITS)
#define SH_DIST (Q_UNIT + Q_PX - Q_DIST) /* Q30 x Q12 (Q42) -> corners_dist */
#define ONE_PX ((int64_t)1 << Q_PX)
#define ONE_POS ((int64_t)1 << Q_POS)
#define MAXL ((int)PFCW_CORNERS_MAX_LINES)

enum { TOP = 0, RIGHT = 1, BOTTOM = 2, LEFT = 3 };
enum { GREY = 0, BLUE_YELLOW = 1, GREEN = 2, FLAT_BY = 3, FLAT_GREEN = 4 };
static const int SIDE_CORNERS[4][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}}; /* TL, TR, BR, BL indices */

typedef struct {
    int32_t a, b, c; /* Q30, Q30 (unit normal: |a|, |b| <= 2^30), Q16 (saturated to int32 where it is made) */
} line_t;

typedef struct {
    int64_t x, y; /* Q16 */
} pt_t;

/* ---------------------------------------------------------------- small integer helpers */

static int64_t shl(int64_t v, int s)
{
    /* v * 2^s: defined for negative v (a left shift of a negative value is not), bounded by the callers */
    return v * ((int64_t)1 << s);
}

static int64_t iabs64(int64_t v) { return v < 0 ? -v : v; }
static int64_t imax64(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t imin64(int64_t a, int64_t b) { return a < b ? a : b; }
static int32_t iabs32(int32_t v) { return v < 0 ? -v : v; }
static int32_t imax32(int32_t a, int32_t b) { return a > b ? a : b; }
static int32_t imin32(int32_t a, int32_t b) { return a < b ? a : b; }
static int32_t clip32(int32_t v, int32_t lo, int32_t hi) { return v < lo ? lo : v > hi ? hi : v; }
static uint64_t magnitude(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

static int bit_length(uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

/* num / den rounded to nearest, ties to even (Python's round, numpy's rint), den > 0; the callers' operands
 * (ROI sizes times per-mille constants) fit int32 */
static int32_t round_half_even(int32_t num, int32_t den)
{
    int32_t q = num / den;
    int32_t r = num % den;
    if (r < 0) { /* floor division, 0 <= r < den */
        q -= 1;
        r += den;
    }
    if (2 * r > den || (2 * r == den && (q & 1) != 0)) {
        q += 1;
    }
    return q;
}

/* round_half_even(v, ONE_POS) of a Q16 int32 by shifts: floor, then the remainder's 16 bits */
static int32_t rint_pos(int32_t v)
{
    const int32_t q = v >> Q_POS, r = v & (int32_t)(ONE_POS - 1), half = (int32_t)(ONE_POS / 2);
    return q + (r > half || (r == half && (q & 1) != 0));
}

static int64_t ceil_pos(int64_t v) { return -((-v) >> Q_POS); }
static int64_t floor_pos(int64_t v) { return v >> Q_POS; }

/* magnitude shifts towards zero, so that scale(-v) = -scale(v) */
static int64_t shr_sym(int64_t v, int s) { return v < 0 ? -((-v) >> s) : v >> s; }

/* pfcw_rshift_round for s >= 1, inline */
static int64_t rshift_round(int64_t x, int s) { return (x + ((int64_t)1 << (s - 1))) >> s; }

/* pfcw_div_round(num, den, fl), the same value and flags; inline when both magnitudes fit 32 bits (then no
 * flag can arise), else the library's */
static int64_t div_round(int64_t num, int64_t den, pfcw_fx_flags_t *fl)
{
    const uint64_t n = magnitude(num), d = magnitude(den);
    if (den != 0 && ((n | d) >> 32) == 0) {
        const uint32_t q0 = (uint32_t)n / (uint32_t)d, r = (uint32_t)n - q0 * (uint32_t)d;
        const int64_t q = (int64_t)q0 + (r >= (uint32_t)d - r);
        return (num < 0) == (den < 0) ? q : -q;
    }
    return pfcw_div_round(num, den, fl);
}

/* pfcw_div_q(v, d, Q_UNIT) for |v| <= d < 2^31: no flag can arise (|v| < 2^32: no DOMAIN; the quotient <=
 * 2^30: no saturation), so the rounded quotient of |v| 2^30 by d, ties away from zero, with the sign of v */
static int32_t div_unit(int32_t v, uint32_t d)
{
    const uint32_t m = v < 0 ? 0u - (uint32_t)v : (uint32_t)v;
    uint32_t r;
    uint32_t q = pfcw_udiv64_32(m >> (32 - Q_UNIT), m << Q_UNIT, d, &r); /* m 2^30 / d: m >> 2 < d */
    q += r >= d - r;
    return v < 0 ? -(int32_t)q : (int32_t)q;
}

/* pfcw_div_q(num, den, s, fl), the same value and flags; inline when |den| < 2^32 and |num| 2^s / |den| < 2^32
 * (then div_round cannot saturate and sat32 decides alone), else the library's */
static int32_t div_q(int64_t num, int64_t den, int s, pfcw_fx_flags_t *fl)
{
    const uint64_t n = magnitude(num), d = magnitude(den);
    if (den != 0 && (d >> 32) == 0 && n < ((uint64_t)1 << (62 - s)) && ((n << s) >> 32) < d) {
        const uint64_t ns = n << s;
        uint32_t q, r;
        if ((ns >> 32) == 0) {
            q = (uint32_t)ns / (uint32_t)d;
            r = (uint32_t)ns - q * (uint32_t)d;
        } else {
            q = pfcw_udiv64_32((uint32_t)(ns >> 32), (uint32_t)ns, (uint32_t)d, &r);
        }
        const uint64_t qr = (uint64_t)q + (r >= (uint32_t)d - r);
        if ((num < 0) == (den < 0) || n == 0) {
            if (qr > (uint64_t)INT32_MAX) {
                *fl |= PFCW_FX_STATUS_SATURATED;
                return INT32_MAX;
            }
            return (int32_t)qr;
        }
        if (qr > (uint64_t)INT32_MAX + 1u) {
            *fl |= PFCW_FX_STATUS_SATURATED;
            return INT32_MIN;
        }
        return (int32_t)(0 - (uint32_t)qr);
    }
    return pfcw_div_q(num, den, s, fl);
}

/* (vx, vy) / |(vx, vy)| in Q30; false for the zero vector. The pair is scaled by a power of two until the
 * larger magnitude lies in [2^29, 2^30): the norm is exact to 2^-29 and its square stays below 2^61; the
 * norm is >= either component, so the divisions raise no flag (div_unit). */
static int unit(int64_t vx, int64_t vy, int32_t *ux, int32_t *uy)
{
    const int64_t m = imax64(iabs64(vx), iabs64(vy));
    if (m == 0) {
        return 0;
    }
    const int bl = bit_length((uint64_t)m);
    const int32_t x = (int32_t)(bl > 30 ? shr_sym(vx, bl - 30) : shl(vx, 30 - bl));
    const int32_t y = (int32_t)(bl > 30 ? shr_sym(vy, bl - 30) : shl(vy, 30 - bl));
    const uint32_t norm = pfcw_isqrt64((uint64_t)((int64_t)x * x + (int64_t)y * y)); /* in [2^29, 2^30.5) */
    *ux = div_unit(x, norm);
    *uy = div_unit(y, norm);
    return 1;
}

/* The k-th smallest (0-based) of v[lo..hi) into v[k], the values before it <= it <= those after it (in place:
 * quickselect with the median of three moved next to the range's start, Hoare partition with sentinels: the
 * scans stay inside the range; Numerical Recipes' select). The order statistic does not depend on how, and
 * every caller reads only order statistics or this partition property. */
static int32_t select_i32(int32_t *v, int lo, int hi, int k)
{
    if (hi - lo < 2) {
        return v[k];
    }
    int32_t *l = v + lo, *r = v + hi - 1;
    int32_t *const t = v + k;
#define SWAP(p, q)                                                                                           \
    do {                                                                                                     \
        const int32_t s_ = *(p);                                                                             \
        *(p) = *(q);                                                                                         \
        *(q) = s_;                                                                                           \
    } while (0)
    for (;;) {
        if (r <= l + 1) {
            if (r == l + 1 && *r < *l) {
                SWAP(l, r);
            }
            return *t;
        }
        int32_t *const m = l + (r - l) / 2;
        SWAP(m, l + 1);
        if (*l > *r) {
            SWAP(l, r);
        }
        if (l[1] > *r) {
            SWAP(l + 1, r);
        }
        if (*l > l[1]) {
            SWAP(l, l + 1);
        }
        /* *l <= pivot = l[1] <= *r: the scans stop at r and at l + 1 at the latest */
        const int32_t pivot = l[1];
        int32_t *i = l + 1, *j = r;
        for (;;) {
            do {
                i++;
            } while (*i < pivot);
            do {
                j--;
            } while (*j > pivot);
            if (j < i) {
                break;
            }
            SWAP(i, j);
        }
        l[1] = *j;
        *j = pivot;
        if (j >= t) {
            r = j - 1;
        }
        if (j <= t) {
            l = i;
        }
    }
#undef SWAP
}

/* twice the median of v[0..n) (the sum of the two middle ones for an even count): exact; leaves v partitioned
 * about n / 2 */
static int64_t median2_select(int32_t *v, int n)
{
    const int64_t hi = select_i32(v, 0, n, n / 2);
    if (n % 2) {
        return 2 * hi;
    }
    int32_t lo = v[0];
    for (int i = 1; i < n / 2; i++) {
        lo = v[i] > lo ? v[i] : lo;
    }
    return lo + hi;
}

/* twice the median of up to MAX_LINES values (copied) */
static int64_t median2(const int32_t *v, int n)
{
    int32_t s[PFCW_CORNERS_MAX_LINES];
    for (int i = 0; i < n; i++) {
        s[i] = v[i];
    }
    return median2_select(s, n);
}

/* a x + b y + c of a Q12 point in Q16: Q42 products (|a x| <= 2^30 x 2^31, 32 x 32 -> 64-bit multiplies)
 * rounded by a shift (rshift_round); off = c 2^26 + 2^25 (line_offset), the same for every point */
static int64_t line_offset(const line_t *l) { return shl(l->c, SH_DIST) + ((int64_t)1 << (SH_DIST - 1)); }

static int64_t residual_at(const line_t *l, int64_t off, int32_t x, int32_t y)
{
    return ((int64_t)l->a * x + (int64_t)l->b * y + off) >> SH_DIST;
}

static int64_t residual(const line_t *l, int32_t x, int32_t y) { return residual_at(l, line_offset(l), x, y); }

/* ---------------------------------------------------------------- ROI (corners.py step 1) */

pfcw_corners_status_t pfcw_corners_roi(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t frame_w,
                                       int32_t frame_h, pfcw_corners_rect_t *roi)
{
    if (roi == NULL) {
        return PFCW_CORNERS_STATUS_BAD_INPUT;
    }
    *roi = (pfcw_corners_rect_t){0, 0, -1, -1, 0, 0};
    if (!(x0 <= x1 && y0 <= y1 && frame_w >= 1 && frame_w <= (int64_t)PFCW_MAX_WIDTH && frame_h >= 1
          && frame_h <= (int64_t)PFCW_MAX_HEIGHT)) {
        return PFCW_CORNERS_STATUS_BAD_INPUT;
    }
    if (x1 < 0 || y1 < 0 || x0 > frame_w - 1 || y0 > frame_h - 1) {
        return PFCW_CORNERS_STATUS_OUT_OF_IMAGE;
    }
    /* clipped to the frame (<= MAX_WIDTH x MAX_HEIGHT): int32 from here on */
    const int32_t cx0 = imax32(x0, 0), cy0 = imax32(y0, 0), cx1 = imin32(x1, frame_w - 1), cy1 = imin32(y1, frame_h - 1);
    const int32_t bw = cx1 - cx0 + 1, bh = cy1 - cy0 + 1;
    if (bw < K32(MIN_BOX_W) || bh < K32(MIN_BOX_H)) {
        return PFCW_CORNERS_STATUS_TOO_SMALL;
    }
    /* ceil(margin x size) as (pm size + 999) / 1000: equal to the float ceil for every size <= 8192 */
    const int32_t mx = imax32(K32(MIN_MARGIN_PX), (K32(MARGIN_X_PM) * bw + 999) / 1000);
    const int32_t my = imax32(K32(MIN_MARGIN_PX), (K32(MARGIN_Y_PM) * bh + 999) / 1000);
    roi->x0 = imax32(0, cx0 - mx);
    roi->y0 = imax32(0, cy0 - my);
    roi->x1 = imin32(frame_w - 1, cx1 + mx);
    roi->y1 = imin32(frame_h - 1, cy1 + my);
    roi->mx = mx;
    roi->my = my;
    return PFCW_CORNERS_STATUS_OK;
}

/* ---------------------------------------------------------------- channels (channels.py) */

typedef struct {
    const uint8_t *rgb;
    int32_t stride, w, h; /* ROI sizes and offsets are far inside int32 (CORNERS_MAX_ROI_W x _H) */
} roi_t;

/* GREY, BLUE_YELLOW, GREEN times 4 (Q2, exact) as weights of R, G, B: R + 2G + B, 4B - 2R - 2G, 4G - 2R - 2B */
static const int8_t WEIGHTS[3][3] = {{1, 2, 1}, {-2, -2, 4}, {-2, 4, -2}};

typedef struct {
    int channel, sign;
    int64_t plate_level, surround_level; /* Q8, sign applied */
    int32_t mix;                         /* Q24 (div_q: int32) */
    int64_t score;                       /* diff (Q8) x (interior samples within half the contrast) x weight */
} chan_t;

/* a channel's Q2 weights of R, G, B in registers (the tables and structures are copied to locals in the loops:
 * the int32 stores of the sample buffers could otherwise alias them, and they would be read again each time) */
typedef struct {
    int32_t r, g, b;
} wts_t;

static wts_t weights(int ch, int32_t sign)
{
    const int8_t *wt = WEIGHTS[ch == FLAT_BY ? BLUE_YELLOW : ch == FLAT_GREEN ? GREEN : ch];
    return (wts_t){sign * wt[0], sign * wt[1], sign * wt[2]};
}

/* a candidate channel's value in Q8 at pixel p: a base channel's Q2 value times 2^6; a FLAT one GREY + k x
 * colour, (grey4 2^24 + k col4 + 2^17) >> 18 (Q26 rounded by a shift to Q8) taken as grey4 2^6 + ((k col4 +
 * 2^17) >> 18): the grey term is a multiple of 2^18, so the floor splits exactly; k col4 is a 32 x 32 -> 64-bit
 * product (|.| < 2^41), the value |.| <= 256 x 1530 < 2^19 for |k| <= 5 */
static int32_t cand_value(const uint8_t *p, int flat, wts_t wt, int32_t k)
{
    const int32_t c4 = wt.r * p[0] + wt.g * p[1] + wt.b * p[2];
    if (!flat) {
        return c4 * (1 << (Q_LEVEL - 2));
    }
    const int sh = Q_MIX + 2 - Q_LEVEL;
    const int32_t g4 = p[0] + 2 * p[1] + p[2];
    return g4 * (1 << (Q_LEVEL - 2)) + (int32_t)(((int64_t)k * c4 + ((int64_t)1 << (sh - 1))) >> sh);
}

/* a regular subsampling of some rectangles of the ROI (rows y0..y1-1, columns x0..x1-1, every step-th) */
typedef struct {
    int32_t rect[4][4];
    int nrect;
    int32_t step;
} sampleset_t;

static int32_t set_count(const sampleset_t *s)
{
    int32_t n = 0;
    for (int i = 0; i < s->nrect; i++) {
        const int32_t *q = s->rect[i];
        if (q[1] > q[0] && q[3] > q[2]) {
            n += ((q[1] - q[0] - 1) / s->step + 1) * ((q[3] - q[2] - 1) / s->step + 1);
        }
    }
    return n;
}

/* every sample (y, x) of the set s (a local copy, see wts_t) */
#define FOR_SET(s, y, x)                                                                                    \
    for (int ri_ = 0; ri_ < (s).nrect; ri_++)                                                               \
        for (int32_t y = (s).rect[ri_][0]; y < (s).rect[ri_][1]; y += (s).step)                              \
            for (int32_t x = (s).rect[ri_][2]; x < (s).rect[ri_][3]; x += (s).step)

static const uint8_t *px_at(const roi_t *r, int32_t y, int32_t x) { return r->rgb + r->stride * y + 3 * x; }

/* the set's values of a channel into buf (the samples are read from the ROI, not stored); their count */
static int fill(const roi_t *rp, const sampleset_t *sp, int ch, int32_t k, int32_t *buf)
{
    const roi_t r = *rp;
    const sampleset_t s = *sp;
    const wts_t wt = weights(ch, 1);
    int n = 0;
    if (ch == FLAT_BY || ch == FLAT_GREEN) {
        FOR_SET(s, y, x) { buf[n++] = cand_value(px_at(&r, y, x), 1, wt, k); }
    } else {
        FOR_SET(s, y, x) { buf[n++] = cand_value(px_at(&r, y, x), 0, wt, 0); }
    }
    return n;
}

/* the Q2 values of GREY, BLUE_YELLOW, GREEN at every sample of the set: q2[ch cnt + j] (int16: |.| <= 1020),
 * read once for the five channels' levels */
static void base_values(const roi_t *rp, const sampleset_t *sp, int32_t cnt, int16_t *q2)
{
    const roi_t r = *rp;
    const sampleset_t s = *sp;
    int16_t *grey = q2, *by = q2 + cnt, *gr = q2 + 2 * cnt;
    FOR_SET(s, y, x)
    {
        const uint8_t *p = px_at(&r, y, x);
        const int32_t R = p[0], G = p[1], B = p[2], S = R + G + B;
        *grey++ = (int16_t)(S + G);          /* R + 2G + B */
        *by++ = (int16_t)(2 * (3 * B - S));  /* 4B - 2R - 2G */
        *gr++ = (int16_t)(2 * (3 * G - S));  /* 4G - 2R - 2B */
    }
}

/* fill from base_values: the same values (cand_value) */
static int fill_q2(const int16_t *q2, int32_t cnt, int ch, int32_t k, int32_t *buf)
{
    const int16_t *c = q2 + (ch == FLAT_BY ? BLUE_YELLOW : ch == FLAT_GREEN ? GREEN : ch) * cnt;
    if (ch == FLAT_BY || ch == FLAT_GREEN) {
        const int sh = Q_MIX + 2 - Q_LEVEL;
        for (int32_t j = 0; j < cnt; j++) {
            buf[j] = q2[j] * (1 << (Q_LEVEL - 2)) + (int32_t)(((int64_t)k * c[j] + ((int64_t)1 << (sh - 1))) >> sh);
        }
    } else {
        for (int32_t j = 0; j < cnt; j++) {
            buf[j] = c[j] * (1 << (Q_LEVEL - 2));
        }
    }
    return (int)cnt;
}

/* The candidate channels best first into chans[]; returns their count, or -1 if a sample set would exceed
 * CORNERS_MAX_SAMPLES. Levels are exact medians of the Q2 samples (in Q8). */
static int rank_channels(const roi_t *rp, pfcw_corners_work_t *wk, const int32_t inner[4], int32_t frame_px,
                         chan_t chans[5])
{
    const roi_t r = *rp;
    const int32_t h = r.h, w = r.w;
    const int32_t r0 = inner[0], r1 = inner[1], c0 = inner[2], c1 = imin32(inner[3], w - 1);
    const int32_t n_lv = K32(LEVEL_SAMPLES);
    const int32_t f = imax32(1, imin32(frame_px, (imin32(h, w) - 1) / 2));
    /* step = max(1, floor(sqrt(area / LEVEL_SAMPLES))) = isqrt(area / LEVEL_SAMPLES), integer division */
    const sampleset_t in = {{{r0, r1 + 1, c0, c1 + 1}}, 1,
                            imax32(1, (int32_t)pfcw_isqrt64((uint32_t)((r1 - r0 + 1) * (c1 - c0 + 1) / n_lv)))};
    /* the ROI's frame of thickness f: top, bottom (all columns), left, right (the rows between) */
    const sampleset_t ring = {{{0, f, 0, w}, {h - f, h, 0, w}, {f, h - f, 0, f}, {f, h - f, w - f, w}}, 4,
                              imax32(1, (int32_t)pfcw_isqrt64((uint32_t)(2 * f * (h + w) / n_lv)))};
    const int32_t n = set_count(&in), m = set_count(&ring);
    if (n > K32(MAX_SAMPLES) || m > K32(MAX_SAMPLES)) {
        return -1;
    }
    int cand_ch[5], nc = 0;
    int32_t cand_k[5];
    for (int ch = 0; ch < 3; ch++) {
        cand_ch[nc] = ch;
        cand_k[nc++] = 0;
    }
    for (int flat = FLAT_BY; flat <= FLAT_GREEN; flat++) {
        const wts_t wt = weights(flat, 1);
        int32_t sg = 0, sx = 0; /* n <= 2^13 samples of |.| <= 1020 */
        int64_t sxx = 0, sgx = 0;
        FOR_SET(in, y, x)
        {
            const uint8_t *p = px_at(&r, y, x);
            const int32_t g = p[0] + 2 * p[1] + p[2], c = wt.r * p[0] + wt.g * p[1] + wt.b * p[2];
            sg += g;
            sx += c;
            sxx += c * c; /* < 2^20 each */
            sgx += g * c;
        }
        /* n^2 var and n^2 cov in Q4 (Q2 squared); n <= 2^13, |x| <= 1020: below 2^47 */
        const int64_t var_n2 = n * sxx - (int64_t)sx * sx;
        const int64_t cov_n2 = n * sgx - (int64_t)sg * sx;
        const int64_t spread = K(MIN_COLOUR_SPREAD);
        if (var_n2 < spread * spread * 16 * n * n) {
            continue;
        }
        const int64_t num = -cov_n2; /* k = -cov / var; |k| in [0.2, 5] by cross-multiplication (exact) */
        if (!(1000 * iabs64(num) >= K(K_MIN_PM) * var_n2 && 1000 * iabs64(num) <= K(K_MAX_PM) * var_n2)) {
            continue;
        }
        /* k in Q24, rounded; div_q needs |num| < 2^38: both scaled down alike when larger */
        int sh = bit_length((uint64_t)iabs64(num)) - 37;
        if (sh < 0) {
            sh = 0;
        }
        pfcw_fx_flags_t kfl = 0;
        cand_ch[nc] = flat;
        cand_k[nc++] = div_q(num >> sh, var_n2 >> sh, Q_MIX, &kfl);
    }
    const int32_t kq = imin32(m - 1, K32(SURROUND_PCT) * m / 100); /* = int(0.8 m) for every m */
    int32_t *buf = wk->u.sort;
    /* the base values behind the sample buffer (int16 slots from 2 max(n, m)) when they fit, else each fill
     * reads the ROI again */
    const int32_t q2_at = 2 * imax32(n, m);
    int16_t *q2in = NULL, *q2ring = NULL;
    if (q2_at + 3 * (n + m) <= (int32_t)(sizeof wk->u.plane / sizeof wk->u.plane[0])) {
        q2in = wk->u.plane + q2_at;
        q2ring = q2in + 3 * n;
        base_values(&r, &in, n, q2in);
        base_values(&r, &ring, m, q2ring);
    }
    for (int c = 0; c < nc; c++) {
        const int ch = cand_ch[c];
        const int32_t k = cand_k[c];
        const int flat = ch == FLAT_BY || ch == FLAT_GREEN;
        const wts_t wt = weights(ch, 1);
        const int n_in = q2in != NULL ? fill_q2(q2in, n, ch, k, buf) : fill(&r, &in, ch, k, buf);
        const int64_t p = rshift_round(median2_select(buf, n_in), 1);
        const int n_ring = q2ring != NULL ? fill_q2(q2ring, m, ch, k, buf) : fill(&r, &ring, ch, k, buf);
        const int64_t q = rshift_round(median2_select(buf, n_ring), 1);
        const int64_t cst = iabs64(p - q);
        const int sign = p >= q ? 1 : -1;
        /* the kq-th smallest of sign x ring (buf holds the ring, partitioned about m / 2) */
        const int at = sign > 0 ? (int)kq : (int)(m - 1 - kq), mid = (int)(m / 2);
        const int32_t kth = at == mid ? buf[mid] : at > mid ? select_i32(buf, mid + 1, (int)m, at)
                                                             : select_i32(buf, 0, mid, at);
        const int64_t worst = sign > 0 ? kth : -(int64_t)kth;
        int64_t n_far = n;
        if (cst > 0) {
            int32_t far = 0;
            FOR_SET(in, y, x) { far += 2 * iabs64(cand_value(px_at(&r, y, x), flat, wt, k) - p) > cst; }
            n_far = far;
        }
        const int64_t weight = ch == GREY ? 1 : K(COLOUR_WEIGHT);
        const chan_t cc = {ch, sign, sign * p, sign * q, k, imax64(0, sign * p - worst) * (n - n_far) * weight};
        /* stable insertion by descending score: grey, tried first, wins ties */
        int j = c;
        while (j > 0 && chans[j - 1].score < cc.score) {
            chans[j] = chans[j - 1];
            j--;
        }
        chans[j] = cc;
    }
    return nc;
}

/* sign x channel over the ROI into plane, rounded half to even to integer levels (as np.rint). Base channels:
 * v = sign x Q2 value (|v| <= 2040), rint(v / 4) = (v + 1 + (bit 2 of v)) >> 2. FLAT: v = sign (grey4 2^24 +
 * mix col4) (Q26) split as T 2^24 + low with T = sign grey4 + floor(X / 2^24), X = sign col4 mix (a 32 x 32
 * -> 64-bit product), 0 <= low < 2^24: floor(v / 2^26) = T >> 2, rounded as below. */
static void channel_plane(const roi_t *r, const chan_t *cc, int16_t *plane)
{
    const int flat = cc->channel == FLAT_BY || cc->channel == FLAT_GREEN;
    const int32_t h = r->h, w = r->w, sign = cc->sign;
    const wts_t wt = weights(cc->channel, sign);
    const int32_t wr = wt.r, wg = wt.g, wb = wt.b;
    for (int32_t y = 0; y < h; y++) {
        const uint8_t *p = r->rgb + r->stride * y;
        int16_t *o = plane + y * w;
        if (flat) {
            const int32_t mix = cc->mix, gs = sign;
            for (int32_t x = 0; x < w; x++, p += 3) {
                const int64_t X = (int64_t)(wr * p[0] + wg * p[1] + wb * p[2]) * mix;
                const int32_t t = gs * (p[0] + 2 * p[1] + p[2]) + (int32_t)(X >> Q_MIX);
                const uint32_t low = (uint32_t)X & (((uint32_t)1 << Q_MIX) - 1u);
                /* (v + 2^25 - 1 + parity) >> 26 (half to even; parity = bit 0 of floor(v / 2^26) = bit 2 of t):
                 * (t 2^24 + L) >> 26 = (t + (L >> 24)) >> 2 for 0 <= L = low + 2^25 - 1 + parity < 2^26 */
                const uint32_t l = low + (((uint32_t)1 << (Q_MIX + 1)) - 1u) + ((uint32_t)t >> 2 & 1u);
                o[x] = (int16_t)((t + (int32_t)(l >> Q_MIX)) >> 2);
            }
        } else {
            for (int32_t x = 0; x < w; x++, p += 3) {
                const int32_t v = wr * p[0] + wg * p[1] + wb * p[2];
                o[x] = (int16_t)((v + 1 + ((v >> 2) & 1)) >> 2);
            }
        }
    }
}

/* ---------------------------------------------------------------- closing (morph.py) */

/* k = 3, the common case, two samples at a time: a uint32 holds two int16 levels (lane 0 at the lower address,
 * little-endian on the host and on the M4); on the Cortex-M4 a lane-wise max or min is SSUB16 (the GE flags per
 * lane) and SEL, elsewhere two compares. Same values as the scalar passes, only faster. */
static uint32_t ld2(const int16_t *p)
{
    uint32_t v;
    __builtin_memcpy(&v, p, sizeof v); /* an unaligned LDR on the M4 (the builtin: -ffreestanding) */
    return v;
}

static void st2(int16_t *p, uint32_t v) { __builtin_memcpy(p, &v, sizeof v); }

#if defined(__ARM_FEATURE_SIMD32)
static uint32_t max2(uint32_t a, uint32_t b)
{
    (void)__ssub16((int16x2_t)a, (int16x2_t)b);
    return __sel(a, b);
}

static uint32_t min2(uint32_t a, uint32_t b)
{
    (void)__ssub16((int16x2_t)a, (int16x2_t)b);
    return __sel(b, a);
}
#else
static int32_t lane(uint32_t v, int i) { return (int16_t)(uint16_t)(v >> (16 * i)); }
static uint32_t pack2(int32_t lo, int32_t hi) { return (uint32_t)(uint16_t)lo | (uint32_t)(uint16_t)hi << 16; }
static uint32_t max2(uint32_t a, uint32_t b)
{
    return pack2(imax32(lane(a, 0), lane(b, 0)), imax32(lane(a, 1), lane(b, 1)));
}

static uint32_t min2(uint32_t a, uint32_t b)
{
    return pack2(imin32(lane(a, 0), lane(b, 0)), imin32(lane(a, 1), lane(b, 1)));
}
#endif

/* in place along every row (n = w >= 2 samples), the border repeated: per pair X = (v[i], v[i+1]) the
 * neighbours L = (v[i-1], v[i]) and R = (v[i+1], v[i+2]) by shifts of the words before and after, all read
 * before they are overwritten */
#define DEFINE_ROWS3(name, EXT2, EXT1)                                                                       \
    static void name(int16_t *img, int32_t h, int32_t w)                                                     \
    {                                                                                                        \
        for (int32_t y = 0; y < h; y++) {                                                                    \
            int16_t *v = img + y * w;                                                                        \
            uint32_t x = ld2(v);                                                                             \
            uint32_t p = x << 16 | (x & 0xFFFFu); /* (v[0], v[0]): v[-1] = v[0] */                            \
            int32_t i = 0;                                                                                   \
            for (; i + 5 < w; i += 4) { /* four samples a step: x, nx and the word after */                   \
                const uint32_t nx = ld2(v + i + 2), nnx = ld2(v + i + 4);                                    \
                st2(v + i, EXT2(EXT2(x << 16 | p >> 16, x), x >> 16 | nx << 16));                           \
                st2(v + i + 2, EXT2(EXT2(nx << 16 | x >> 16, nx), nx >> 16 | nnx << 16));                  \
                p = nx;                                                                                      \
                x = nnx;                                                                                     \
            }                                                                                                \
            for (; i + 3 < w; i += 2) {                                                                      \
                const uint32_t nx = ld2(v + i + 2);                                                          \
                st2(v + i, EXT2(EXT2(x << 16 | p >> 16, x), x >> 16 | nx << 16));                           \
                p = x;                                                                                       \
                x = nx;                                                                                      \
            }                                                                                                \
            /* two or three samples left: v[i + 2] is the last one or v[i + 1] is repeated */                 \
            const int32_t last = i + 2 < w ? v[i + 2] : (int16_t)(x >> 16);                                  \
            const int32_t mid = (int16_t)(x >> 16);                                                          \
            st2(v + i, EXT2(EXT2(x << 16 | p >> 16, x), x >> 16 | (uint32_t)last << 16));                   \
            if (i + 2 < w) {                                                                                 \
                v[i + 2] = (int16_t)EXT1(mid, last);                                                         \
            }                                                                                                \
        }                                                                                                    \
    }
/* in place down every pair of columns (n = h >= 2 rows), the border repeated; an odd last column alone */
#define DEFINE_COLS3(name, EXT2, EXT1)                                                                       \
    static void name(int16_t *img, int32_t h, int32_t w)                                                     \
    {                                                                                                        \
        int32_t x = 0;                                                                                       \
        for (; x + 1 < w; x += 2) {                                                                          \
            int16_t *v = img + x;                                                                            \
            uint32_t a = ld2(v), b = a; /* rows y - 1 and y, the border repeated */                          \
            int32_t o = 0, y = 0;                                                                            \
            for (; y + 2 < h; y += 2, o += 2 * w) { /* two rows a step, sharing the middle pair's extreme */  \
                const uint32_t c = ld2(v + o + w), d = ld2(v + o + 2 * w), m = EXT2(b, c);                   \
                st2(v + o, EXT2(a, m));                                                                      \
                st2(v + o + w, EXT2(m, d));                                                                  \
                a = c;                                                                                       \
                b = d;                                                                                       \
            }                                                                                                \
            for (; y < h - 1; y++, o += w) {                                                                 \
                const uint32_t c = ld2(v + o + w);                                                           \
                st2(v + o, EXT2(EXT2(a, b), c));                                                             \
                a = b;                                                                                       \
                b = c;                                                                                       \
            }                                                                                                \
            st2(v + o, EXT2(a, b));                                                                          \
        }                                                                                                    \
        if (x < w) {                                                                                         \
            int16_t *v = img + x;                                                                            \
            int32_t a = v[0], b = a, o = 0;                                                                  \
            for (int32_t y = 0; y < h - 1; y++, o += w) {                                                    \
                const int32_t c = v[o + w];                                                                  \
                v[o] = (int16_t)EXT1(EXT1(a, b), c);                                                         \
                a = b;                                                                                       \
                b = c;                                                                                       \
            }                                                                                                \
            v[o] = (int16_t)EXT1(a, b);                                                                      \
        }                                                                                                    \
    }
DEFINE_ROWS3(rows3_max, max2, imax32)
DEFINE_ROWS3(rows3_min, min2, imin32)
DEFINE_COLS3(cols3_max, max2, imax32)
DEFINE_COLS3(cols3_min, min2, imin32)

#define EXT(a, b) (take_max ? ((a) > (b) ? (a) : (b)) : ((a) < (b) ? (a) : (b)))

/* max (min) over the k samples (k odd) centred on each one along the rows (or the columns) of img, the border
 * value repeated, i.e. over the window clipped to the line (k = 3: rows3 / cols3). Any k by van Herk / Gil-Werman:
 * in blocks of k samples the extremes from each block's start (g) and to its end (e); a window of k samples
 * (or a clipped one, which starts a block or ends the line) is one of them or spans two blocks: about three
 * comparisons a sample for any k. g and e: line buffers of max(w, h) samples. */
static void running(int16_t *img, int16_t *g, int16_t *e, int32_t h, int32_t w, int32_t k, int along_rows,
                    int take_max)
{
    const int32_t rad = k / 2;
    const int32_t n = along_rows ? w : h, lines = along_rows ? h : w;
    const int32_t step = along_rows ? 1 : w, lstep = along_rows ? w : 1;
    for (int32_t l = 0; l < lines; l++) {
        int16_t *v = img + l * lstep;
        for (int32_t b0 = 0; b0 < n; b0 += k) {
            const int32_t b1 = b0 + k < n ? b0 + k : n;
            g[b0] = v[b0 * step];
            for (int32_t i = b0 + 1; i < b1; i++) {
                g[i] = EXT(g[i - 1], v[i * step]);
            }
            e[b1 - 1] = v[(b1 - 1) * step];
            for (int32_t i = b1 - 2; i >= b0; i--) {
                e[i] = EXT(e[i + 1], v[i * step]);
            }
        }
        /* window [lo, hi] of sample i; lo_off, hi_off: their places in their blocks (hi - lo < k: one block
         * iff hi_off >= lo_off) */
        int32_t lo = 0, hi = rad, lo_off = 0, hi_off = rad;
        for (int32_t i = 0; i < n; i++) {
            int16_t best;
            if (hi_off >= lo_off) {
                best = lo_off == 0 ? g[hi] : e[lo];
            } else {
                best = EXT(e[lo], g[hi]);
            }
            v[i * step] = best;
            if (i + 1 - rad > 0) {
                lo++;
                lo_off = lo_off + 1 == k ? 0 : lo_off + 1;
            }
            if (hi < n - 1) {
                hi++;
                hi_off = hi_off + 1 == k ? 0 : hi_off + 1;
            }
        }
    }
}
#undef EXT

/* grey closing of the plane with a k x k square: row max, column max, row min, column min */
static void close_plane(pfcw_corners_work_t *wk, int32_t h, int32_t w, int32_t k)
{
    if (k == 3 && h >= 2 && w >= 2) {
        rows3_max(wk->u.plane, h, w);
        cols3_max(wk->u.plane, h, w);
        rows3_min(wk->u.plane, h, w);
        cols3_min(wk->u.plane, h, w);
        return;
    }
    int16_t *g = wk->line, *e = wk->line + sizeof wk->line / sizeof wk->line[0] / 2;
    running(wk->u.plane, g, e, h, w, k, 1, 1);
    running(wk->u.plane, g, e, h, w, k, 0, 1);
    running(wk->u.plane, g, e, h, w, k, 1, 0);
    running(wk->u.plane, g, e, h, w, k, 0, 0);
}

/* max(3, 2 round(0.5 (frac bh - 1)) + 1), round half to even on the exact rational */
static int32_t closing_size(int32_t bh)
{
    return imax32(3, 2 * round_half_even(K32(CLOSING_FRAC_PM) * bh - 1000, 2000) + 1);
}

/* ---------------------------------------------------------------- line fits (linefit.py) */

typedef struct {
    line_t line;
    int n_inliers; /* the points the trimmed fit kept */
    int64_t rms; /* Q16 */
} fit_t;

/* Total least squares through n >= 2 Q12 points; 0 if they all coincide. Moments times n (n <= 64 points
 * of |coordinate| < 2^23 in Q12: n sum x^2 < 2^58); the eigenvector of the larger eigenvalue, its two
 * expressions chosen by the sign of sxx - syy. */
static int fit_line_tls(const int32_t *xs, const int32_t *ys, int n, pfcw_fx_flags_t *fl, line_t *out)
{
    if (n < 2) {
        return 0;
    }
    int32_t sx = 0, sy = 0; /* n <= 64 points of |.| < 2^24 */
    int64_t sxx = 0, syy = 0, sxy = 0;
    for (int i = 0; i < n; i++) {
        sx += xs[i];
        sy += ys[i];
        sxx += (int64_t)xs[i] * xs[i];
        syy += (int64_t)ys[i] * ys[i];
        sxy += (int64_t)xs[i] * ys[i];
    }
    int64_t A = n * sxx - (int64_t)sx * sx, B = n * syy - (int64_t)sy * sy, C = n * sxy - (int64_t)sx * sy;
    int64_t h2 = A - B, c2 = 2 * C;
    int32_t ux, uy;
    int64_t m = imax64(iabs64(h2), iabs64(c2));
    if (m == 0) {
        if (A + B <= 0) {
            return 0;
        }
        ux = A >= B ? (int32_t)1 << Q_UNIT : 0;
        uy = A >= B ? 0 : (int32_t)1 << Q_UNIT;
    } else {
        /* hypot of the pair scaled into [2^29, 2^30): squares below 2^61 */
        int s = bit_length((uint64_t)m) - 30;
        int64_t hh = s > 0 ? shr_sym(h2, s) : shl(h2, -s);
        int64_t cc = s > 0 ? shr_sym(c2, s) : shl(c2, -s);
        int64_t hyp = (int64_t)pfcw_isqrt64((uint64_t)(hh * hh + cc * cc));
        int64_t vx = hh >= 0 ? hh + hyp : cc, vy = hh >= 0 ? cc : hyp - hh;
        if (!unit(vx, vy, &ux, &uy)) {
            return 0;
        }
    }
    out->a = -uy;
    out->b = ux;
    /* c = -(a mean x + b mean y): Q30 x Q12 sums (< 2^59) over n, to Q16 */
    out->c = pfcw_sat32(-div_round((int64_t)out->a * sx + (int64_t)out->b * sy, shl(n, SH_DIST), fl), fl);
    return 1;
}

/* the line through the median points of the two halves, split along the longer extent (stable order) */
static int line_through_half_medians(const int32_t *xs, const int32_t *ys, int n, pfcw_fx_flags_t *fl, line_t *out)
{
    if (n < 2) {
        return 0;
    }
    int32_t xmin = xs[0], xmax = xs[0], ymin = ys[0], ymax = ys[0];
    for (int i = 1; i < n; i++) {
        xmin = xs[i] < xmin ? xs[i] : xmin;
        xmax = xs[i] > xmax ? xs[i] : xmax;
        ymin = ys[i] < ymin ? ys[i] : ymin;
        ymax = ys[i] > ymax ? ys[i] : ymax;
    }
    const int32_t *key = (int64_t)xmax - xmin >= (int64_t)ymax - ymin ? xs : ys;
    int order[PFCW_CORNERS_MAX_LINES];
    for (int i = 0; i < n; i++) { /* stable insertion sort of the indices by key */
        int j = i;
        while (j > 0 && key[order[j - 1]] > key[i]) {
            order[j] = order[j - 1];
            j--;
        }
        order[j] = i;
    }
    const int half = n / 2;
    int32_t lx[PFCW_CORNERS_MAX_LINES], ly[PFCW_CORNERS_MAX_LINES], hx[PFCW_CORNERS_MAX_LINES],
        hy[PFCW_CORNERS_MAX_LINES];
    for (int i = 0; i < half; i++) {
        lx[i] = xs[order[i]];
        ly[i] = ys[order[i]];
        hx[i] = xs[order[n - half + i]];
        hy[i] = ys[order[n - half + i]];
    }
    /* the medians fill their copies in place (no further copy) */
    int64_t ax = median2_select(lx, half), ay = median2_select(ly, half), bx = median2_select(hx, half),
            by = median2_select(hy, half); /* Q13 */
    int32_t ux, uy;
    if (!unit(bx - ax, by - ay, &ux, &uy)) {
        return 0;
    }
    out->a = -uy;
    out->b = ux;
    out->c = pfcw_sat32(-rshift_round((int64_t)out->a * ax + (int64_t)out->b * ay, SH_DIST + 1), fl); /* Q30 x Q13 */
    return 1;
}

/* Robust start, then `iterations` rounds of trim-and-TLS; 0 if fewer than min_points. start: an extra
 * candidate start line (or NULL), the one with most points within start_tol (Q16) wins, half-medians first. */
static int fit_line_trimmed(const int32_t *xs, const int32_t *ys, int n, int iterations, int min_points,
                            const line_t *start, int64_t start_tol, pfcw_fx_flags_t *fl, fit_t *out)
{
    if (n < 2 || n < min_points) {
        return 0;
    }
    line_t line, hm;
    int have = line_through_half_medians(xs, ys, n, fl, &hm);
    if (start != NULL) {
        line_t cands[2];
        int nc = 0;
        if (have) {
            cands[nc++] = hm;
        }
        cands[nc++] = *start;
        int best = 0, best_support = -1;
        for (int c = 0; c < nc; c++) {
            int support = 0;
            for (int i = 0; i < n; i++) {
                support += iabs64(residual(&cands[c], xs[i], ys[i])) <= start_tol;
            }
            if (support > best_support) {
                best_support = support;
                best = c;
            }
        }
        line = cands[best];
    } else {
        if (!have) {
            return 0;
        }
        line = hm;
    }
    /* the kept set and the next one: two buffers, swapped when a refit is taken */
    uint8_t kbuf[2][PFCW_CORNERS_MAX_LINES];
    uint8_t *keep = kbuf[0], *nk = kbuf[1];
    for (int i = 0; i < n; i++) {
        keep[i] = 1;
    }
    int32_t r[PFCW_CORNERS_MAX_LINES], kx[PFCW_CORNERS_MAX_LINES], ky[PFCW_CORNERS_MAX_LINES];
    for (int it = 0; it < iterations; it++) {
        int nkeep = 0;
        const int64_t off = line_offset(&line);
        for (int i = 0; i < n; i++) {
            int64_t v = iabs64(residual_at(&line, off, xs[i], ys[i]));
            r[i] = (int32_t)imin64(v, INT32_MAX);
            if (keep[i]) {
                kx[nkeep++] = r[i];
            }
        }
        /* sigma = 1.4826 median |r| (Q17 x Q16 -> Q16); threshold k max(sigma, floor) (Q16 x Q8 -> Q16), > 0:
         * compared with the clamped residuals in int32 */
        int64_t sigma = rshift_round(median2_select(kx, nkeep) * K(MAD_SIGMA_Q16), Q_DIST + 1);
        int64_t thr = rshift_round(imax64(sigma, K(SIGMA_FLOOR_Q16)) * K(TRIM_K_Q8), 8);
        const int32_t thr32 = (int32_t)imin64(thr, INT32_MAX);
        int cnt = 0;
        for (int i = 0; i < n; i++) {
            nk[i] = r[i] <= thr32;
            if (nk[i]) {
                kx[cnt] = xs[i];
                ky[cnt++] = ys[i];
            }
        }
        if (cnt < min_points) {
            break;
        }
        line_t refit;
        if (!fit_line_tls(kx, ky, cnt, fl, &refit)) {
            break;
        }
        line = refit;
        uint8_t *t = keep;
        keep = nk;
        nk = t;
    }
    /* RMS: Q16 residuals squared (Q32; |r| < 2^27, 64 of them < 2^60), mean rounded, integer root -> Q16 */
    int64_t ss = 0;
    int nin = 0;
    const int64_t off = line_offset(&line);
    for (int i = 0; i < n; i++) {
        if (keep[i]) {
            int64_t v = residual_at(&line, off, xs[i], ys[i]);
            ss += v * v;
            nin++;
        }
    }
    out->line = line;
    out->n_inliers = nin;
    out->rms = (int64_t)pfcw_isqrt64((uint64_t)div_round(ss, nin, fl));
    return 1;
}

/* Intersection (Q16) of two lines; 0 if closer to parallel than asin(CORNERS_MIN_SIN_Q30 / 2^30). det in
 * Q60 (<= 2^61) rounded to Q30 for the divisions; numerators Q46 (< 2^59); clamped to +-CORNERS_MAX_COORD. */
static int intersect(const line_t *l1, const line_t *l2, pfcw_fx_flags_t *fl, pt_t *out)
{
    int64_t det = (int64_t)l1->a * l2->b - (int64_t)l1->b * l2->a;
    if (iabs64(det) < shl(K(MIN_SIN_Q30), Q_UNIT)) {
        return 0;
    }
    int64_t d30 = rshift_round(det, Q_UNIT);
    int64_t x = pfcw_div_round((int64_t)l1->b * l2->c - (int64_t)l2->b * l1->c, d30, fl);
    int64_t y = pfcw_div_round((int64_t)l2->a * l1->c - (int64_t)l1->a * l2->c, d30, fl);
    out->x = imax64(-K(MAX_COORD), imin64(K(MAX_COORD), x));
    out->y = imax64(-K(MAX_COORD), imin64(K(MAX_COORD), y));
    return 1;
}

/* ---------------------------------------------------------------- coarse outline (coarse.py) */

/* y (Q16) of the line at integer x: -(a x + c) / b, the numerator in Q30 (div_q's range) */
static int32_t y_at(const line_t *l, int64_t x, pfcw_fx_flags_t *fl)
{
    return div_q(-(l->a * x + shl(l->c, Q_UNIT - Q_DIST)), l->b, Q_POS, fl);
}

static int32_t x_at(const line_t *l, int64_t y, pfcw_fx_flags_t *fl)
{
    return div_q(-(l->b * y + shl(l->c, Q_UNIT - Q_DIST)), l->a, Q_POS, fl);
}

/* a run of integer scan lines first..first+count-1, evenly subsampled to at most max_lines (pos[round(
 * linspace(0, n - 1, m))]: i (n - 1) / (m - 1) never has the fraction 1/2 for odd m - 1) */
static int subsample(int64_t first, int64_t count, int max_lines, int32_t *out)
{
    if (count <= 0) {
        return 0;
    }
    if (count <= max_lines) {
        for (int64_t i = 0; i < count; i++) {
            out[i] = (int32_t)(first + i);
        }
        return (int)count;
    }
    const int64_t m1 = max_lines - 1;
    for (int64_t i = 0; i < max_lines; i++) {
        out[i] = (int32_t)(first + (2 * i * (count - 1) + m1) / (2 * m1));
    }
    return max_lines;
}

/* Integer lines strictly between Q16 lo <= hi, skipping skip_pm2 / 2000 of the extent at each end; all lines
 * strictly inside if that leaves fewer than min_points; within [0, size); at most max_lines */
static int rows_between(int64_t lo, int64_t hi, int64_t skip_pm2, int64_t size, int min_points, int max_lines,
                        int32_t *out)
{
    pfcw_fx_flags_t none = 0;
    int64_t s = div_round((hi - lo) * skip_pm2, 2000, &none);
    int64_t first = ceil_pos(lo + s), last = floor_pos(hi - s);
    if (last - first + 1 < min_points) {
        first = ceil_pos(lo);
        last = floor_pos(hi);
        if (shl(first, Q_POS) <= lo) {
            first++;
        }
        if (shl(last, Q_POS) >= hi) {
            last--;
        }
    }
    first = imax64(first, 0);
    last = imin64(last, size - 1);
    return subsample(first, last - first + 1, max_lines, out);
}

typedef struct {
    const int16_t *img; /* the closed channel, or NULL: |2B - R - G| read from the ROI pixels (step 4b) */
    const roi_t *rgb;
    int32_t h, w;
    int16_t *prof; /* one fine-pass profile (the work area's line buffer: 2 max(w, h) samples) */
} plane_t;

static int32_t plane_at(const plane_t *p, int32_t y, int32_t x)
{
    if (p->img == NULL) {
        const uint8_t *px = px_at(p->rgb, y, x);
        const int32_t v = 2 * (int32_t)px[2] - px[0] - px[1];
        return v < 0 ? -v : v;
    }
    return p->img[y * p->w + x];
}

/* sample k of the profile along row `fixed` from column start by step, clipped (ROI coordinates and profile
 * indices are far inside int32) */
static int32_t sample_row(const plane_t *p, int32_t fixed, int32_t start, int32_t step, int32_t k)
{
    return plane_at(p, fixed, clip32(start + step * k, 0, p->w - 1));
}

typedef struct {
    int32_t scale;              /* px */
    int64_t contrast, surround; /* levels Q8 */
    int32_t out_lim, r_min;     /* the outer-box and minimum-response tests as bounds (coarse_setup) */
} coarse_levels_t;

/* floor(a / b) for b > 0, clamped to +-2^30: a bound for a box sum (|.| < 2^23: scale <= 2^11 int16 levels),
 * exact there */
static int32_t floor_bound(int64_t a, int64_t b)
{
    const int64_t q = a / b - (a % b < 0);
    return (int32_t)imax64(-((int64_t)1 << 30), imin64((int64_t)1 << 30, q));
}

/* outer box like surround, 1000 2^8 S_out <= scale (1000 surround + frac contrast), as S_out <= out_lim; the
 * minimum response 1000 2^8 R >= min_pm scale contrast as R >= r_min = -floor(-rhs / (1000 2^8)) */
static coarse_levels_t coarse_setup(int32_t scale, int64_t contrast, int64_t surround)
{
    const int64_t a = (int64_t)1000 << Q_LEVEL;
    return (coarse_levels_t){scale, contrast, surround,
                             floor_bound(scale * (1000 * surround + K(SURROUND_FRAC_PM) * contrast), a),
                             -floor_bound(-(K(MIN_BOX_STEP_PM) * scale * contrast), a)};
}

/* Innermost strong split e in [scale, hi] of one profile pr[0 .. hi + scale) (see the twin's box_step): R(e) =
 * S_in - S_out (scale x the float's difference of means, exact), a local maximum, >= BOX_REL of the largest,
 * outer box like surround; returns whether it was found and reaches the minimum response, and e. Box sums of
 * int16 levels over scale <= 2^11 samples fit int32. The largest response first (sliding the boxes inwards),
 * then the decisions from the inner end outwards (sliding them back): the first that holds is the innermost. */
static int box_step(const int16_t *pr, int32_t hi, const coarse_levels_t *lv, int32_t *e_out)
{
    const int32_t scale = lv->scale, ne = hi - scale + 1;
    int32_t s_out = 0, s_in = 0;
    for (int32_t k = 0; k < scale; k++) {
        s_out += pr[k];
        s_in += pr[scale + k];
    }
    int32_t rmax = s_in - s_out;
    for (int32_t e = scale; e < hi; e++) {
        s_out += pr[e] - pr[e - scale];
        s_in += pr[e + scale] - pr[e];
        rmax = s_in - s_out > rmax ? s_in - s_out : rmax;
    }
    const int64_t rel = K(BOX_REL_PM) * rmax;
    int32_t cur = s_in - s_out, out_cur = s_out, next = 0;
    for (int32_t i = ne - 1; i >= 0; i--) {
        int32_t prev = 0, out_prev = 0;
        if (i > 0) { /* the boxes of i - 1 */
            const int32_t e = scale + i - 1;
            s_out -= pr[e] - pr[e - scale];
            s_in -= pr[e + scale] - pr[e];
            prev = s_in - s_out;
            out_prev = s_out;
        }
        if (!(i > 0 && cur < prev) && !(i + 1 < ne && !(cur > next)) && out_cur <= lv->out_lim
            && 1000 * (int64_t)cur >= rel) {
            *e_out = scale + i;
            return cur >= lv->r_min;
        }
        next = cur;
        cur = prev;
        out_cur = out_prev;
    }
    return 0;
}

/* scan lines from index outer to inner: those with a strong split and its coordinate (Q12, on the half pixel).
 * Each profile is read once into pr (2 max(w, h) samples: hi + scale <= 1.4 max(w, h)): the samples inside
 * the ROI directly, those beyond its edges (clipped) apart. */
static int coarse_splits(const plane_t *pl, int16_t *pr, const int32_t *lines, int nl, int32_t outer, int32_t inner,
                         int vertical, const coarse_levels_t *lv, int32_t *fixed, int32_t *coord)
{
    const int32_t step = inner >= outer ? 1 : -1;
    const int32_t start = outer - step * lv->scale;
    const int32_t hi = lv->scale + iabs32(inner - outer);
    const int32_t len = hi + lv->scale, n_px = vertical ? pl->h : pl->w;
    const int32_t stride = vertical ? pl->w : 1;
    /* k in [k0, k1) read start + step k inside the ROI */
    const int32_t ka = step > 0 ? -start : start - (n_px - 1);
    const int32_t k0 = clip32(ka, 0, len), k1 = clip32(ka + n_px, k0, len);
    int n = 0;
    for (int i = 0; i < nl; i++) {
        const int16_t *src = pl->img + (vertical ? lines[i] : lines[i] * pl->w);
        for (int32_t k = 0; k < k0; k++) {
            pr[k] = src[clip32(start + step * k, 0, n_px - 1) * stride];
        }
        for (int32_t k = k0; k < k1; k++) {
            pr[k] = src[(start + step * k) * stride];
        }
        for (int32_t k = k1; k < len; k++) {
            pr[k] = src[clip32(start + step * k, 0, n_px - 1) * stride];
        }
        int32_t e;
        if (box_step(pr, hi, lv, &e)) {
            fixed[n] = lines[i] * (int32_t)ONE_PX;
            coord[n++] = start * (int32_t)ONE_PX + step * (e * (int32_t)ONE_PX - (int32_t)ONE_PX / 2);
        }
    }
    return n;
}

/* coarse top, right, bottom, left (ROI coordinates); 0 means NO_EDGES */
static int coarse_outline(const plane_t *pl, int16_t *pr, const int32_t box[4], const coarse_levels_t *lv,
                          pfcw_fx_flags_t *fl, line_t lines[4])
{
    const int32_t h = pl->h, w = pl->w;
    const int32_t x0 = box[0], y0 = box[1], x1 = box[2], y1 = box[3];
    const int32_t bw = x1 - x0 + 1;
    const int32_t yc = (y0 + y1) / 2, xc = (x0 + x1) / 2;
    const int minp = (int)K(MIN_POINTS_LR);
    const int it = (int)K(COARSE_TRIM_ITERATIONS);
    const int32_t mid = K32(COARSE_MIDDLE_PM);
    const int32_t skip = round_half_even((1000 - mid) * bw, 2000);
    int32_t first = imax32(x0 + skip, 0), last = imin32(x1 - skip, w - 1);
    int32_t cols[PFCW_CORNERS_COARSE_MAX_LINES];
    int ncols = subsample(first, last - first + 1, (int)PFCW_CORNERS_COARSE_MAX_LINES, cols);
    if (yc < 2 || h - 1 - yc < 2 || xc < 2 || w - 1 - xc < 2 || ncols < minp) {
        return 0;
    }
    int32_t fa[PFCW_CORNERS_MAX_LINES], fb[PFCW_CORNERS_MAX_LINES];
    fit_t fit;
    for (int k = 0; k < 2; k++) { /* top, bottom */
        int n = coarse_splits(pl, pr, cols, ncols, k == 0 ? 0 : h - 1, yc, 1, lv, fa, fb);
        if (!fit_line_trimmed(fa, fb, n, it, minp, NULL, 0, fl, &fit)
            || iabs32(fit.line.b) < K32(COARSE_MIN_NORMAL_Q30)) {
            return 0;
        }
        lines[k == 0 ? TOP : BOTTOM] = fit.line;
    }
    int32_t rows[2][PFCW_CORNERS_COARSE_MAX_LINES];
    int nrows[2];
    for (int k = 0; k < 2; k++) { /* left (x0), right (x1) */
        const int32_t xb = k == 0 ? x0 : x1;
        int64_t yt = y_at(&lines[TOP], xb, fl), yb = y_at(&lines[BOTTOM], xb, fl);
        nrows[k] = rows_between(imin64(yt, yb), imax64(yt, yb), 1000 - mid, h, minp,
                                (int)PFCW_CORNERS_COARSE_MAX_LINES, rows[k]);
        if (nrows[k] < minp) {
            return 0;
        }
    }
    const line_t *t = &lines[TOP], *b = &lines[BOTTOM];
    const int64_t dot = (int64_t)t->a * b->a + (int64_t)t->b * b->b;
    int32_t ux, uy;
    int have_u = dot >= 0 ? unit((int64_t)t->a + b->a, (int64_t)t->b + b->b, &ux, &uy)
                          : unit((int64_t)t->a - b->a, (int64_t)t->b - b->b, &ux, &uy);
    int64_t yt = y_at(t, xc, fl), yb = y_at(b, xc, fl);
    /* tol = max(1 px, 0.1 |yb - yt|): corners_coord has corners_dist's 16 bits */
    int64_t tol = imax64((int64_t)1 << Q_DIST, pfcw_div_round(iabs64(yb - yt) * K(COARSE_TOL_PM), 1000, fl));
    for (int k = 0; k < 2; k++) {
        int n = coarse_splits(pl, pr, rows[k], nrows[k], k == 0 ? 0 : w - 1, xc, 0, lv, fa, fb);
        /* fa: the rows (fixed, y), fb: the split columns (x) */
        line_t st;
        const line_t *stp = NULL;
        if (n > 0 && have_u) {
            st.a = uy;
            st.b = -ux;
            int64_t mx2 = median2(fb, n), my2 = median2(fa, n); /* Q13 */
            st.c = pfcw_sat32(-rshift_round((int64_t)st.a * mx2 + (int64_t)st.b * my2, SH_DIST + 1), fl);
            stp = &st;
        }
        if (!fit_line_trimmed(fb, fa, n, it, minp, stp, tol, fl, &fit)
            || iabs32(fit.line.a) < K32(COARSE_MIN_NORMAL_Q30)) {
            return 0;
        }
        lines[k == 0 ? LEFT : RIGHT] = fit.line;
    }
    return 1;
}

/* ---------------------------------------------------------------- fine pass (edges.py refine_step) */

/* how far the tests read around a candidate k: D and its neighbours k - 2 .. k + 2, `ahead` to k + 2 +
 * AHEAD_SLACK, the positive run k - HALF_WINDOW .. k + HALF_WINDOW */
#define READ_LO ((int32_t)(K(HALF_WINDOW) > 2 ? K(HALF_WINDOW) : 2))
#define READ_HI ((int32_t)(K(HALF_WINDOW) > 2 + K(AHEAD_SLACK) ? K(HALF_WINDOW) : 2 + K(AHEAD_SLACK)))
/* the profile buffer holds n_px + 1 + READ_LO + READ_HI <= 2 max(w, h) samples: max(w, h) >= MIN_BOX_W */
_Static_assert(1 + READ_LO + READ_HI <= (int)PFCW_CORNERS_MIN_BOX_W, "fine-pass profile fits the line buffer");

/* ceil(a / b) for b > 0, clamped to +-2^20: a bound for a level difference (|.| < 2^17), exact there */
static int32_t ceil_bound(int64_t a, int64_t b)
{
    const int64_t q = a / b + (a % b > 0);
    return (int32_t)imax64(-((int64_t)1 << 20), imin64((int64_t)1 << 20, q));
}

/* what a side's fine pass holds fixed: the plane, the profile direction (vertical: along a column), step
 * (+-1) and length n, and the tests as level bounds: strong 1000 2^8 D >= min_pm_c as D >= dmin, plate level
 * 2^9 ahead >= level_x2 as ahead >= amin (integers: exact) */
typedef struct {
    const plane_t *pl;
    int vertical;
    int32_t step, n, dmin, amin;
} fine_t;

static fine_t fine_setup(const plane_t *pl, int vertical, int32_t step, int32_t n, int64_t min_pm_c, int64_t level_x2)
{
    return (fine_t){pl, vertical, step, n, ceil_bound(min_pm_c, (int64_t)1000 << Q_LEVEL),
                    ceil_bound(level_x2, 2 << Q_LEVEL)};
}

/* the candidate range of a profile: k in [max(2, ceil(expected - radius)), min(n - 3, floor(expected +
 * radius))] (Q16 expected and radius); empty if lo > hi */
static void fine_range(int32_t n, int64_t expected, int64_t radius, int32_t *lo, int32_t *hi)
{
    *lo = (int32_t)imax64(2, imin64(n, ceil_pos(expected - radius)));
    *hi = (int32_t)imin64(n - 3, imax64(-1, floor_pos(expected + radius)));
}

/* Sub-pixel border (Q12 samples from the profile start) at a candidate k in [lo, hi] (fine_range), on the
 * profile p[k] = plane[clip(start + step k)] of f->n samples along line `fixed` (see the twin): the outermost
 * strong local maximum of D[k] = p[k+1] - p[k-1] leading into plate level, then the centroid of the positive
 * forward differences around it. Where start + step k leaves the ROI the profile is constant; a k whose
 * p[k-2 .. k+1] are all equal fails the local-maximum test (D = 0, not > 0), so only k in [kA, kB + 1] are
 * tried, kA..kB the k inside the ROI, and the profile is read once for them and the samples the tests reach. */
static int refine_step(const fine_t *f, int32_t fixed, int32_t start, int32_t lo, int32_t hi, pfcw_fx_flags_t *fl,
                       int32_t *at)
{
    const plane_t *pl = f->pl;
    const int32_t step = f->step, n = f->n, n_px = f->vertical ? pl->h : pl->w;
    const int32_t ka = step > 0 ? -start : start - (n_px - 1), kb = ka + n_px - 1;
    lo = imax32(lo, ka);
    hi = imin32(hi, kb + 1);
    if (lo > hi) {
        return 0;
    }
    /* samples b0 .. b1 of the profile into pr[0 .. b1 - b0] (within 0 .. n - 1: lo >= 2, hi <= n - 3) */
    const int32_t b0 = imax32(0, lo - READ_LO), b1 = imin32(n - 1, hi + READ_HI);
    int16_t *pr = pl->prof;
    if (pl->img != NULL) {
        /* k in [c0, c1] inside the ROI read directly, the clipped ones (at most READ_LO, READ_HI) apart */
        const int32_t stride = f->vertical ? pl->w : 1;
        const int16_t *src = pl->img + (f->vertical ? fixed : fixed * pl->w);
        const int32_t c0 = imax32(b0, ka), c1 = imin32(b1, kb);
        for (int32_t k = b0; k < c0; k++) {
            pr[k - b0] = src[clip32(start + step * k, 0, n_px - 1) * stride];
        }
        const int32_t d = step * stride;
        int32_t o = (start + step * c0) * stride;
        for (int32_t k = c0; k <= c1; k++, o += d) {
            pr[k - b0] = src[o];
        }
        for (int32_t k = imax32(c1 + 1, c0); k <= b1; k++) {
            pr[k - b0] = src[clip32(start + step * k, 0, n_px - 1) * stride];
        }
    } else {
        for (int32_t k = b0; k <= b1; k++) {
            const int32_t j = clip32(start + step * k, 0, n_px - 1);
            pr[k - b0] = (int16_t)(f->vertical ? plane_at(pl, j, fixed) : plane_at(pl, fixed, j));
        }
    }
#define P(k) ((int32_t)pr[(k) - b0])
    /* pass 0: the strongest candidate (top) and the first that reaches dmin; pass 1, the first strong one, only
     * when that one falls short of REL x top, and only after it (those before it do not reach dmin) */
    int32_t top = INT32_MIN, first = -1, first_d = 0, found = -1;
    for (int pass = 0; pass < 2 && found < 0; pass++) {
        for (int32_t k = pass == 0 ? lo : first + 1; k <= hi; k++) {
            const int32_t d = P(k + 1) - P(k - 1);
            if (!(d > P(k) - P(k - 2) && d >= P(k + 2) - P(k))) {
                continue;
            }
            int32_t ahead = P(k + 2);
            for (int32_t x = 1; x <= K32(AHEAD_SLACK) && k + 2 + x <= n - 1; x++) {
                ahead = imax32(ahead, P(k + 2 + x));
            }
            if (ahead < f->amin) {
                continue;
            }
            if (pass == 0) {
                top = imax32(top, d);
                if (first < 0 && d >= f->dmin) {
                    first = k;
                    first_d = d;
                }
            } else if (d >= f->dmin && 256 * d >= K32(REFINE_REL_Q8) * top) { /* |d|, |top| < 2^17 */
                found = k;
                break;
            }
        }
        if (pass == 0) {
            if (first < 0) {
                return 0;
            }
            if (256 * first_d >= K32(REFINE_REL_Q8) * top) {
                found = first;
            }
        }
    }
    if (found < 0) {
        return 0;
    }
    /* forward differences g[j] = p[j+1] - p[j]; the run of positive ones around the peak */
    const int32_t mg = n - 1;
    const int32_t ii = imin32(imax32(found, 1), mg - 1);
    int64_t num = 0;
    int32_t total = 0;
    int grow_l = P(ii) - P(ii - 1) > 0, grow_r = P(ii + 1) - P(ii) > 0;
    if (grow_l) {
        total += P(ii) - P(ii - 1);
        num += (int64_t)(P(ii) - P(ii - 1)) * (2 * (ii - 1) + 1);
    }
    if (grow_r) {
        total += P(ii + 1) - P(ii);
        num += (int64_t)(P(ii + 1) - P(ii)) * (2 * ii + 1);
    }
    for (int32_t s = 1; s < K32(HALF_WINDOW); s++) {
        const int32_t lk = ii - 1 - s, rk = ii + s;
        grow_l = grow_l && lk >= 0 && P(lk + 1) - P(lk) > 0;
        grow_r = grow_r && rk <= mg - 1 && P(rk + 1) - P(rk) > 0;
        if (grow_l) {
            total += P(lk + 1) - P(lk);
            num += (int64_t)(P(lk + 1) - P(lk)) * (2 * lk + 1);
        }
        if (grow_r) {
            total += P(rk + 1) - P(rk);
            num += (int64_t)(P(rk + 1) - P(rk)) * (2 * rk + 1);
        }
    }
    if (total <= 0) {
        return 0;
    }
    /* sum g (j + 1/2) / sum g in Q12: the numerator sum g (2 j + 1) 2^11; the centroid lies in the profile,
     * below n 2^12 < 2^31 */
    *at = (int32_t)div_round(shl(num, Q_PX - 1), total, fl);
    return 1;
#undef P
}

/* the side's scan lines between its corners (Q16 quad), skipping the rounded corners, and the crossings (Q16) */
static int scan_lines(int side, const line_t *line, const pt_t quad[4], int32_t h, int32_t w, pfcw_fx_flags_t *fl,
                      int32_t *pos, int32_t *expected)
{
    const int horizontal = side == TOP || side == BOTTOM;
    const pt_t *qa = &quad[SIDE_CORNERS[side][0]], *qb = &quad[SIDE_CORNERS[side][1]];
    int64_t va = horizontal ? qa->x : qa->y, vb = horizontal ? qb->x : qb->y;
    const int64_t size = horizontal ? w : h;
    int64_t lo = imax64(imin64(va, vb), -ONE_POS), hi = imin64(imax64(va, vb), shl(size, Q_POS));
    const int64_t skip_pm = horizontal ? K(SKIP_TB_PM) : K(SKIP_LR_PM);
    const int need = (int)(horizontal ? K(MIN_POINTS_TB) : K(MIN_POINTS_LR));
    int n = hi >= lo ? rows_between(lo, hi, 2 * skip_pm, size, need, MAXL, pos) : 0;
    for (int i = 0; i < n; i++) {
        expected[i] = horizontal ? y_at(line, pos[i], fl) : x_at(line, pos[i], fl); /* div_q: int32 */
    }
    return n;
}

/* border points (x, y; Q12) of one side: profiles from outside inwards, start = rint(expected) - inw half */
static int scan_side(const plane_t *pl, int side, const int32_t *pos, const int32_t *expected, int n, int64_t band,
                     int64_t min_pm_c, int64_t level_x2, pfcw_fx_flags_t *fl, int32_t *xs, int32_t *ys)
{
    const int32_t inw = side == TOP || side == LEFT ? 1 : -1;
    const int vertical = side == TOP || side == BOTTOM;
    const int64_t half = ceil_pos(band) + 3;
    const fine_t fs = fine_setup(pl, vertical, inw, (int32_t)(2 * half + 1), min_pm_c, level_x2);
    int m = 0;
    /* per line in int32: the band is below 2^28 (Q16; side lengths of a quad clamped to +-CORNERS_MAX_COORD are
     * below 2^30.5, a tenth of two of them below 2^27.2), so half <= 2^12 + 3, |start| < 2^16, the profile
     * coordinates below 2^29.1 (Q16) and 2^28 (Q12); expected - start 2^16 = frac + inw half 2^16 with frac =
     * expected - rint(expected) 2^16 in [-2^15, 2^15] */
    const int32_t b32 = (int32_t)band, h32 = (int32_t)half;
    for (int i = 0; i < n; i++) {
        const int32_t e = expected[i], q = rint_pos(e), start = q - inw * h32;
        const int32_t frac = (e & (int32_t)(ONE_POS - 1)) - (q - (e >> Q_POS)) * (int32_t)ONE_POS;
        const int32_t rel = frac * inw + h32 * (int32_t)ONE_POS;
        const int32_t lo = imax32(2, -((b32 - rel) >> Q_POS)), hi = imin32(fs.n - 3, (rel + b32) >> Q_POS);
        int32_t at;
        if (lo <= hi && refine_step(&fs, pos[i], start, lo, hi, fl, &at)) {
            const int32_t c = start * (int32_t)ONE_PX + inw * at, f = pos[i] * (int32_t)ONE_PX;
            xs[m] = vertical ? f : c;
            ys[m++] = vertical ? c : f;
        }
    }
    return m;
}

/* ---------------------------------------------------------------- quad (corners.py step 5) */

static int tilts_ok(const line_t l[4])
{
    return iabs64(l[TOP].b) >= K(COS_TILT_TB_Q30) && iabs64(l[BOTTOM].b) >= K(COS_TILT_TB_Q30)
           && iabs64(l[LEFT].a) >= K(COS_TILT_LR_Q30) && iabs64(l[RIGHT].a) >= K(COS_TILT_LR_Q30);
}

static int make_quad(const line_t l[4], pfcw_fx_flags_t *fl, pt_t q[4])
{
    return intersect(&l[TOP], &l[LEFT], fl, &q[0]) && intersect(&l[TOP], &l[RIGHT], fl, &q[1])
           && intersect(&l[BOTTOM], &l[RIGHT], fl, &q[2]) && intersect(&l[BOTTOM], &l[LEFT], fl, &q[3]);
}

/* |TL->TR|, |TR->BR|, |BR->BL|, |BL->TL| in Q16 (floor): coordinates within +-2^29 keep the squares < 2^62 */
static void side_lengths(const pt_t c[4], int64_t ln[4])
{
    for (int i = 0; i < 4; i++) {
        int64_t dx = c[(i + 1) % 4].x - c[i].x, dy = c[(i + 1) % 4].y - c[i].y;
        ln[i] = (int64_t)pfcw_isqrt64((uint64_t)(dx * dx + dy * dy));
    }
}

/* angle(u, v) <= limit: the unit vectors' dot product (Q60) >= cos(limit) (Q30 << 30) */
static int converge_ok(int64_t ux, int64_t uy, int64_t vx, int64_t vy, int64_t cos_q30)
{
    int32_t ax, ay, bx, by;
    if (!unit(ux, uy, &ax, &ay) || !unit(vx, vy, &bx, &by)) {
        return 0;
    }
    return (int64_t)ax * bx + (int64_t)ay * by >= shl(cos_q30, Q_UNIT);
}

static pfcw_corners_status_t check_quad(const pt_t c[4], const int32_t rms[4], const int64_t region[4], int64_t W,
                                        int64_t H)
{
    int64_t ex[4], ey[4];
    for (int i = 0; i < 4; i++) {
        ex[i] = c[(i + 1) % 4].x - c[i].x;
        ey[i] = c[(i + 1) % 4].y - c[i].y;
    }
    for (int i = 0; i < 4; i++) { /* clockwise (y down) and convex; |e| < 2^30: products < 2^60 */
        if (!(ex[i] * ey[(i + 1) % 4] - ey[i] * ex[(i + 1) % 4] > 0)) {
            return PFCW_CORNERS_STATUS_DEGENERATE_QUAD;
        }
    }
    int64_t ln[4];
    side_lengths(c, ln);
    const int64_t w2 = ln[0] + ln[2], h2 = ln[1] + ln[3]; /* twice the mean width and height, Q16 */
    if (!(K(MIN_ASPECT_Q8) * h2 <= 256 * w2 && 256 * w2 <= K(MAX_ASPECT_Q8) * h2)) {
        return PFCW_CORNERS_STATUS_DEGENERATE_QUAD;
    }
    if (w2 < shl(2 * K(MIN_BOX_W), Q_POS) || h2 < shl(2 * K(MIN_BOX_H), Q_POS)) {
        return PFCW_CORNERS_STATUS_TOO_SMALL;
    }
    int64_t rmax = 0;
    for (int i = 0; i < 4; i++) {
        rmax = imax64(rmax, rms[i]);
    }
    /* rms > max_rms + frac x height: 2000 rms > 2000 max_rms + frac_pm h2 (all 16 fractional bits) */
    if (2000 * rmax > 2000 * K(MAX_RMS_Q16) + K(MAX_RMS_FRAC_PM) * h2) {
        return PFCW_CORNERS_STATUS_BAD_FIT;
    }
    if (!converge_ok(ex[0], ey[0], -ex[2], -ey[2], K(COS_CONVERGENCE_TB_Q30))
        || !converge_ok(ex[1], ey[1], -ex[3], -ey[3], K(COS_CONVERGENCE_LR_Q30))) {
        return PFCW_CORNERS_STATUS_BAD_FIT;
    }
    for (int i = 0; i < 4; i++) {
        if (c[i].x < shl(region[0], Q_POS) || c[i].x > shl(region[2], Q_POS) || c[i].y < shl(region[1], Q_POS)
            || c[i].y > shl(region[3], Q_POS)) {
            return PFCW_CORNERS_STATUS_BAD_FIT;
        }
    }
    const int64_t half = ONE_POS / 2;
    for (int i = 0; i < 4; i++) {
        if (c[i].x < -half || c[i].y < -half || c[i].x > shl(W, Q_POS) - half || c[i].y > shl(H, Q_POS) - half) {
            return PFCW_CORNERS_STATUS_OUT_OF_IMAGE;
        }
    }
    return PFCW_CORNERS_STATUS_OK;
}

/* share^(1/4) x straightness x contrast term, Q16 (roots by isqrt) */
static int64_t quality(const pfcw_corners_result_t *res, const pt_t c[4], int64_t contrast, pfcw_fx_flags_t *fl)
{
    const int64_t one = (int64_t)1 << Q_QUALITY;
    int64_t sh[4];
    for (int i = 0; i < 4; i++) {
        sh[i] = imin64(one, pfcw_div_q(res->inliers[i], imax64(res->scanned[i], 1), Q_QUALITY, fl));
    }
    int64_t r4 = (int64_t)pfcw_isqrt64((uint64_t)((int64_t)pfcw_isqrt64((uint64_t)(sh[0] * sh[1]))
                                                  * (int64_t)pfcw_isqrt64((uint64_t)(sh[2] * sh[3]))));
    int64_t ln[4];
    side_lengths(c, ln);
    int64_t den = K(STRAIGHT_BASE_Q16) + pfcw_div_round(K(STRAIGHT_FRAC_PM) * (ln[1] + ln[3]), 2000, fl);
    int64_t rmax = 0;
    for (int i = 0; i < 4; i++) {
        rmax = imax64(rmax, res->rms[i]);
    }
    int64_t t = pfcw_div_q(rmax, den, Q_QUALITY, fl);
    int64_t straight = pfcw_div_q((int64_t)1 << 32, ((int64_t)1 << 32) + t * t, Q_QUALITY, fl);
    int64_t con = imin64(one, pfcw_div_q(contrast, 4 * K(MIN_CONTRAST), Q_QUALITY, fl));
    return pfcw_rshift_round(pfcw_rshift_round(r4 * straight, Q_QUALITY) * con, Q_QUALITY);
}

/* ---------------------------------------------------------------- the extraction (corners.py) */

typedef struct {
    int32_t box[4];    /* candidate box in ROI coordinates */
    int64_t origin[4]; /* ROI in the frame, inclusive */
    int64_t mx, my, W, H;
} geometry_t;

/* Step 4a: one more fine pass in a FLAT channel within CORNERS_FLAT_BAND of the lines; a side takes the new
 * line if enough scan lines give inliers, it moves the side's ends at most the band and it is not more ragged
 * than the colour channel's (plus the slack). Overwrites plane[0] (the colour channel is no longer needed). */
static void flat_pass(const roi_t *r, pfcw_corners_work_t *wk, const chan_t *flat, int32_t closing, line_t lines[4],
                      fit_t fits[4], pfcw_fx_flags_t *fl)
{
    pt_t quad[4];
    if (!make_quad(lines, fl, quad)) {
        return;
    }
    channel_plane(r, flat, wk->u.plane);
    close_plane(wk, r->h, r->w, closing);
    const plane_t pl = {wk->u.plane, r, r->h, r->w, wk->line};
    const int64_t band = K(FLAT_BAND_Q16);
    const int64_t contrast = flat->plate_level - flat->surround_level;
    int32_t(*pos)[PFCW_CORNERS_MAX_LINES] = wk->scan.pos;
    int32_t(*expected)[PFCW_CORNERS_MAX_LINES] = wk->scan.expected;
    int32_t *xs = wk->scan.xs, *ys = wk->scan.ys;
    int n[4];
    for (int side = 0; side < 4; side++) { /* every side's scan lines from the lines before this pass */
        n[side] = scan_lines(side, &lines[side], quad, r->h, r->w, fl, pos[side], expected[side]);
    }
    for (int side = 0; side < 4; side++) {
        const int m = scan_side(&pl, side, pos[side], expected[side], n[side], band, 2 * K(STEP_ABS_PM) * contrast,
                                2 * flat->surround_level + contrast, fl, xs, ys);
        const int need = (int)(side == TOP || side == BOTTOM ? K(MIN_POINTS_TB) : K(MIN_POINTS_LR));
        fit_t f;
        if (!fit_line_trimmed(xs, ys, m, (int)K(TRIM_ITERATIONS), need, NULL, 0, fl, &f)
            || 1000 * (int64_t)f.n_inliers < K(FLAT_MIN_SHARE_PM) * n[side]) {
            continue;
        }
        /* how far the new line is from the side's two corners: Q30 x Q16 (< 2^59) -> Q16 */
        int64_t moved = 0;
        for (int e = 0; e < 2; e++) {
            const pt_t *q = &quad[SIDE_CORNERS[side][e]];
            moved = imax64(moved, iabs64(rshift_round(f.line.a * q->x + f.line.b * q->y, Q_UNIT) + f.line.c));
        }
        if (moved <= band && f.rms <= fits[side].rms + K(FLAT_RMS_SLACK_Q16)) {
            fits[side] = f;
            lines[side] = f.line;
        }
    }
}

/* Step 4b (band.py colour_band_side): a new side line at the outer edge of a run of strongly coloured pixels
 * next to the side; col: |2B - R - G| over the ROI (Q1 of |B - (R + G) / 2|, exact); border_x: the side's
 * crossings of its scan rows (Q16); h2: twice the plate height (Q16). 90th percentile (linear) times 100:
 * P100; thr400 = max(400 MIN_COLOUR, P100) is 400 x the float's threshold. */
static int colour_band_side(pfcw_corners_work_t *wk, const plane_t *col, const int32_t *rows, const int32_t *border_x,
                            int n, int64_t outward, int64_t h2, pfcw_fx_flags_t *fl, fit_t *out)
{
    const int minp = (int)K(MIN_POINTS_LR);
    if (n < minp) {
        return 0;
    }
    const int64_t den = (int64_t)2000 << Q_POS; /* a per-mille share of plate_h = h2 / 2^17: pm h2 / den */
    const int64_t length = imax64(4, (K(EUBAND_MAX_RUN_PM) * h2 + den - 1) / den + 3);
    int32_t *starts = wk->scan.start[0];
    int32_t *v = wk->u.sort; /* 3 n <= 3 MAX_LINES samples; the plane is not needed at this step */
    int nv = 0;
    for (int i = 0; i < n; i++) {
        starts[i] = (int32_t)(rint_pos(border_x[i]) - outward); /* one sample inside the side */
        for (int32_t k = 1; k < 4; k++) {
            v[nv++] = sample_row(col, rows[i], starts[i], (int32_t)outward, k);
        }
    }
    /* the two order statistics the linear percentile needs: the lo-th by selection, the next one the
     * smallest of those after it (v is partitioned about lo) */
    const int32_t pct = K32(EUBAND_PERCENTILE);
    const int32_t lo = (nv - 1) * pct / 100, rem = (nv - 1) * pct % 100;
    const int32_t vlo = select_i32(v, 0, nv, lo);
    int32_t vnext = vlo;
    if (rem) {
        vnext = v[lo + 1];
        for (int32_t i = lo + 2; i < nv; i++) {
            vnext = imin32(vnext, v[i]);
        }
    }
    const int64_t p100 = 100 * (int64_t)vlo + (rem ? rem * ((int64_t)vnext - vlo) : 0);
    const int64_t thr400 = imax64(400 * K(EUBAND_MIN_COLOUR), p100);
    int32_t *keep_rows = wk->scan.rows;
    int32_t *outers = wk->scan.start[1];
    int m = 0;
    for (int i = 0; i < n; i++) {
#define STRONG(k) (200 * (int64_t)sample_row(col, rows[i], starts[i], (int32_t)outward, (int32_t)(k)) >= thr400)
        int64_t first = -1;
        for (int64_t k = 0; k < 4 && first < 0; k++) {
            if (STRONG(k)) {
                first = k;
            }
        }
        if (first < 0) {
            continue;
        }
        int64_t end = length;
        for (int64_t k = first + 1; k < length; k++) {
            if (!STRONG(k)) {
                end = k;
                break;
            }
        }
#undef STRONG
        const int64_t run = end - first;
        if (run * den >= K(EUBAND_MIN_RUN_PM) * h2 && run * den <= K(EUBAND_MAX_RUN_PM) * h2 && end < length - 1) {
            keep_rows[m] = rows[i];
            outers[m++] = (int32_t)(starts[i] + outward * end);
        }
    }
    if (m < minp || 1000 * (int64_t)m < K(EUBAND_MIN_SHARE_PM) * n) {
        return 0;
    }
    const int64_t half = K(EUBAND_HALF);
    int32_t *xs = wk->scan.xs, *ys = wk->scan.ys;
    int np = 0;
    /* min strength 0.25 thr on d = D / 4 (col): 400 D >= thr400, i.e. 1000 2^8 D >= 640 thr400 */
    const fine_t fs = fine_setup(col, 0, (int32_t)-outward, (int32_t)(2 * half + 1),
                                ((int64_t)1000 << Q_LEVEL) / 400 * thr400, INT64_MIN / 4);
    int32_t klo, khi;
    fine_range(fs.n, shl(half, Q_POS), shl(half - 1, Q_POS), &klo, &khi);
    for (int i = 0; i < m; i++) {
        const int64_t st = outers[i] + outward * half;
        int32_t at;
        if (klo <= khi && refine_step(&fs, keep_rows[i], (int32_t)st, klo, khi, fl, &at)) {
            xs[np] = (int32_t)(shl(st, Q_PX) - outward * at);
            ys[np++] = (int32_t)shl(keep_rows[i], Q_PX);
        }
    }
    return fit_line_trimmed(xs, ys, np, (int)K(EUBAND_TRIM_ITERATIONS), minp, NULL, 0, fl, out);
}

static void fit_in_channel(const roi_t *r, pfcw_corners_work_t *wk, const geometry_t *g, const chan_t *cc,
                           const chan_t *flat, pfcw_fx_flags_t *fl, pfcw_corners_result_t *res)
{
    memset(res, 0, sizeof *res);
    res->channel = cc->channel;
    const int64_t contrast = cc->plate_level - cc->surround_level;
    res->contrast = (int32_t)contrast;
    res->status = PFCW_CORNERS_STATUS_LOW_CONTRAST;
    if (contrast < K(MIN_CONTRAST)) {
        return;
    }
    const int32_t bh = g->box[3] - g->box[1] + 1;
    const int32_t closing = closing_size(bh);
    channel_plane(r, cc, wk->u.plane);
    close_plane(wk, r->h, r->w, closing);
    const plane_t pl = {wk->u.plane, r, r->h, r->w, wk->line};
    const coarse_levels_t lv = coarse_setup(imax32(2, round_half_even(K32(BOX_FRAC_PM) * bh, 1000)), contrast,
                                            cc->surround_level);
    line_t lines[4];
    if (!coarse_outline(&pl, wk->line, g->box, &lv, fl, lines)) {
        res->status = PFCW_CORNERS_STATUS_NO_EDGES;
        return;
    }
    if (!tilts_ok(lines)) {
        res->status = PFCW_CORNERS_STATUS_BAD_FIT;
        return;
    }
    /* 4. one fine pass (the last: CORNERS_TRIM_ITERATIONS rounds) */
    pt_t quad[4];
    if (!make_quad(lines, fl, quad)) {
        res->status = PFCW_CORNERS_STATUS_DEGENERATE_QUAD;
        return;
    }
    int64_t ln[4];
    side_lengths(quad, ln);
    /* band = max(2 px, 0.1 x mean of the left and right side lengths), Q16 */
    const int64_t band = imax64(K(BAND_PX_Q16), pfcw_div_round((ln[3] + ln[1]) * K(BAND_FRAC_PM), 2000, fl));
    const int64_t min_pm_c = 2 * K(STEP_ABS_PM) * contrast;
    const int64_t level_x2 = 2 * cc->surround_level + contrast;
    fit_t fits[4];
    int all = 1;
    for (int side = 0; side < 4; side++) {
        int32_t *pos = wk->scan.pos[side], *xs = wk->scan.xs, *ys = wk->scan.ys;
        int32_t *expected = wk->scan.expected[side];
        const int n = scan_lines(side, &lines[side], quad, r->h, r->w, fl, pos, expected);
        const int m = scan_side(&pl, side, pos, expected, n, band, min_pm_c, level_x2, fl, xs, ys);
        res->scanned[side] = n;
        res->points[side] = m;
        const int need = (int)(side == TOP || side == BOTTOM ? K(MIN_POINTS_TB) : K(MIN_POINTS_LR));
        all &= fit_line_trimmed(xs, ys, m, (int)K(TRIM_ITERATIONS), need, NULL, 0, fl, &fits[side]);
    }
    if (!all) {
        res->status = PFCW_CORNERS_STATUS_NO_EDGES;
        return;
    }
    for (int side = 0; side < 4; side++) {
        lines[side] = fits[side].line;
    }
    if (!tilts_ok(lines)) {
        res->status = PFCW_CORNERS_STATUS_BAD_FIT;
        return;
    }
    if (flat != NULL) {
        flat_pass(r, wk, flat, closing, lines, fits, fl);
    }
    /* 4b. a coloured strip along a side of a white plate (the EU band) belongs to the plate */
    if (cc->channel == GREY && make_quad(lines, fl, quad)) {
        side_lengths(quad, ln);
        const plane_t col = {NULL, r, r->h, r->w, wk->line};
        for (int k = 0; k < 2; k++) {
            const int side = k == 0 ? LEFT : RIGHT;
            int32_t *rows = wk->scan.pos[side];
            int32_t *xs = wk->scan.expected[side];
            const int n = scan_lines(side, &lines[side], quad, r->h, r->w, fl, rows, xs);
            fit_t moved;
            if (colour_band_side(wk, &col, rows, xs, n, k == 0 ? -1 : 1, ln[1] + ln[3], fl, &moved)) {
                fits[side] = moved;
                lines[side] = moved.line;
            }
        }
    }
    /* 5. the quad */
    for (int side = 0; side < 4; side++) {
        res->inliers[side] = fits[side].n_inliers;
        res->rms[side] = (int32_t)fits[side].rms;
    }
    if (!make_quad(lines, fl, quad)) {
        res->status = PFCW_CORNERS_STATUS_DEGENERATE_QUAD;
        return;
    }
    pt_t corners[4];
    int64_t sx = 0, sy = 0; /* 4 x centre, Q16 (< 2^32) */
    for (int i = 0; i < 4; i++) {
        corners[i].x = quad[i].x + shl(g->origin[0], Q_POS);
        corners[i].y = quad[i].y + shl(g->origin[1], Q_POS);
        sx += corners[i].x;
        sy += corners[i].y;
        res->corners[2 * i] = (int32_t)corners[i].x;
        res->corners[2 * i + 1] = (int32_t)corners[i].y;
    }
    for (int side = 0; side < 4; side++) {
        int64_t a = lines[side].a, b = lines[side].b;
        /* to frame coordinates: c - (a rx0 + b ry0), Q30 x px -> Q16 */
        int64_t ci = lines[side].c - pfcw_rshift_round(a * g->origin[0] + b * g->origin[1], Q_UNIT - Q_DIST);
        /* positive inside: 4 x the value at the centre, (Q46 < 2^63) -> Q16 */
        if (pfcw_rshift_round(a * sx + b * sy, Q_UNIT) + 4 * ci < 0) {
            a = -a;
            b = -b;
            ci = -ci;
        }
        res->lines[3 * side] = (int32_t)a;
        res->lines[3 * side + 1] = (int32_t)b;
        res->lines[3 * side + 2] = pfcw_sat32(ci, fl);
    }
    const int64_t region[4] = {g->origin[0] - g->mx, g->origin[1] - g->my, g->origin[2] + g->mx, g->origin[3] + g->my};
    res->status = check_quad(corners, res->rms, region, g->W, g->H);
    if (res->status == PFCW_CORNERS_STATUS_OK || res->status == PFCW_CORNERS_STATUS_OUT_OF_IMAGE) {
        res->quality = (int32_t)quality(res, corners, contrast, fl);
    }
}

static pfcw_corners_status_t fail(pfcw_corners_result_t *out, pfcw_corners_status_t st)
{
    memset(out, 0, sizeof *out);
    out->status = st;
    return st;
}

pfcw_corners_status_t pfcw_corners_extract(const uint8_t *rgb, int32_t roi_x0, int32_t roi_y0, int32_t roi_w,
                                           int32_t roi_h, int32_t stride, int32_t box_x0, int32_t box_y0,
                                           int32_t box_x1, int32_t box_y1, int32_t frame_w, int32_t frame_h,
                                           pfcw_corners_work_t *work, pfcw_corners_result_t *out)
{
    if (out == NULL) {
        return PFCW_CORNERS_STATUS_BAD_INPUT;
    }
    pfcw_corners_rect_t rect;
    pfcw_corners_status_t st = pfcw_corners_roi(box_x0, box_y0, box_x1, box_y1, frame_w, frame_h, &rect);
    if (st != PFCW_CORNERS_STATUS_OK) {
        return fail(out, st);
    }
    if (rgb == NULL || work == NULL || roi_w < 1 || roi_h < 1 || (int64_t)stride < 3 * (int64_t)roi_w
        || roi_x0 != rect.x0 || roi_y0 != rect.y0 || (int64_t)roi_x0 + roi_w - 1 != rect.x1
        || (int64_t)roi_y0 + roi_h - 1 != rect.y1) {
        return fail(out, PFCW_CORNERS_STATUS_BAD_INPUT);
    }
    if (roi_w > K(MAX_ROI_W) || roi_h > K(MAX_ROI_H) || (int64_t)roi_w * roi_h > K(MAX_ROI_PIXELS)) {
        return fail(out, PFCW_CORNERS_STATUS_TOO_LARGE);
    }
    const roi_t r = {rgb, stride, roi_w, roi_h};
    geometry_t g;
    g.box[0] = imax32(box_x0, 0) - rect.x0;
    g.box[1] = imax32(box_y0, 0) - rect.y0;
    g.box[2] = imin32(box_x1, frame_w - 1) - rect.x0;
    g.box[3] = imin32(box_y1, frame_h - 1) - rect.y0;
    g.origin[0] = rect.x0;
    g.origin[1] = rect.y0;
    g.origin[2] = rect.x1;
    g.origin[3] = rect.y1;
    g.mx = rect.mx;
    g.my = rect.my;
    g.W = frame_w;
    g.H = frame_h;
    const int32_t bw = g.box[2] - g.box[0] + 1, bh = g.box[3] - g.box[1] + 1;
    const int32_t yc = (g.box[1] + g.box[3]) / 2, xc = (g.box[0] + g.box[2]) / 2;
    const int32_t inner[4] = {yc - bh / 8, yc + bh / 8, xc - bw / 5, xc + bw / 5};
    chan_t chans[5];
    const int nc = rank_channels(&r, work, inner, imax32(1, imin32(rect.mx, rect.my) / 2), chans);
    if (nc < 0) {
        return fail(out, PFCW_CORNERS_STATUS_TOO_LARGE);
    }
    pfcw_fx_flags_t fl = 0;
    pfcw_corners_result_t res;
    int have_first = 0;
    for (int c = 0; c < nc && c < (int)K(CHANNEL_TRIES); c++) {
        if (have_first && 2 * chans[c].score < chans[0].score) {
            break;
        }
        /* the first FLAT channel in rank order other than this one, with contrast and a moderate mix */
        const chan_t *flat = NULL;
        for (int j = 0; j < nc && flat == NULL; j++) {
            const chan_t *f = &chans[j];
            if ((f->channel == FLAT_BY || f->channel == FLAT_GREEN) && j != c
                && f->plate_level - f->surround_level >= K(FLAT_MIN_CONTRAST) && iabs64(f->mix) <= K(FLAT_MAX_MIX_Q24)) {
                flat = f;
            }
        }
        fit_in_channel(&r, work, &g, &chans[c], flat, &fl, &res);
        if (res.status == PFCW_CORNERS_STATUS_OK || res.status == PFCW_CORNERS_STATUS_OUT_OF_IMAGE) {
            *out = res;
            out->fx_flags = (int32_t)fl;
            return (pfcw_corners_status_t)out->status;
        }
        if (!have_first) {
            *out = res;
            have_first = 1;
        }
    }
    out->fx_flags = (int32_t)fl;
    return (pfcw_corners_status_t)out->status;
}

size_t pfcw_corners_work_size(void) { return sizeof(pfcw_corners_work_t); }
size_t pfcw_corners_result_size(void) { return sizeof(pfcw_corners_result_t); }

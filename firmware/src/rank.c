/* Rank in fixed point: evidence terms, the plate decision, the total and the selection; the twin is
 * golden/fixed/rank_q.py (see pfcw_rank.h). Parameters are per mille integers of the formats table, so every
 * ratio is cross-multiplied and every threshold comparison exact; the one rounding of a term is stated where it
 * happens (pfcw_div_round: to nearest, ties away from zero; pfcw_rshift_round: ties up). */
#include "pfcw_rank.h"

#include "pfcw_fxmath.h"

#define I(c) ((int32_t)(c))
#define I64(c) ((int64_t)(c))
#define QS I(PFCW_Q_RANK_SCORE_FRAC_BITS)
#define QL I(PFCW_Q_RANK_LOG_FRAC_BITS)
#define ONE (I(1) << QS)
#define ONE_LOG (I64(1) << QL)

int32_t pfcw_rank_ramp(int64_t num, int64_t den, int32_t none_pm, int32_t full_pm)
{
    pfcw_fx_flags_t fl = 0;
    /* the ends compared exactly; in between one rounded division (a < b < 2^36: a << 16 < 2^52) */
    int64_t a = 1000 * num - I64(none_pm) * den, b = I64(full_pm - none_pm) * den;
    if (a <= 0) {
        return 0;
    }
    if (a >= b) {
        return ONE;
    }
    return (int32_t)pfcw_div_round(a * ONE, b, &fl);
}

int32_t pfcw_rank_chars_evidence(int32_t n)
{
    const int32_t lo = I(PFCW_RANK_CHARS_LO), hi = I(PFCW_RANK_CHARS_HI);
    if (lo <= n && n <= hi) {
        return ONE;
    }
    int64_t miss = n < lo ? I64(lo) - n : I64(n) - hi;
    int64_t pm = 1000 - I64(PFCW_RANK_CHARS_MISS_PM) * miss;
    pfcw_fx_flags_t fl = 0;
    return pm <= 0 ? 0 : (int32_t)pfcw_div_round(pm * ONE, 1000, &fl);
}

int64_t pfcw_rank_ln_ratio(int64_t p, int64_t q)
{
    if (!(0 < q && q <= p && p < (I64(1) << 32))) {
        return 0;
    }
    int32_t e = 0;
    while ((q << (e + 1)) <= p) { /* exact exponent: q << 32 < 2^63 */
        e++;
    }
    int64_t m = (p << QL) / (q << e); /* mantissa in [1, 2), Q30, floor; p << 30 < 2^62 */
    int64_t frac = 0;
    for (int32_t k = 1; k <= QL; k++) {
        m = (m * m) >> QL; /* m < 2^31: the square is below 2^62; floor */
        if (m >= (I64(2) << QL)) {
            m >>= 1;
            frac |= I64(1) << (QL - k);
        }
    }
    return I64(e) * I64(PFCW_RANK_LN2_Q30) + pfcw_rshift_round(frac * I64(PFCW_RANK_LN2_Q30), QL);
}

int64_t pfcw_rank_exp_neg(int64_t y)
{
    if (y < 0) {
        return 0;
    }
    pfcw_fx_flags_t fl = 0;
    const int64_t ln2 = I64(PFCW_RANK_LN2_Q30);
    int64_t n = y / ln2, r = y % ln2;
    int64_t s = ONE_LOG;
    /* exp(-r) = 1 - r (1 - r / 2 (1 - r / 3 (...))), each step rounded; r, s <= 2^30 */
    for (int64_t k = I64(PFCW_RANK_EXP_TERMS); k >= 1; k--) {
        s = ONE_LOG - pfcw_div_round(pfcw_rshift_round(r * s, QL), k, &fl);
    }
    return n > 62 ? 0 : pfcw_rshift_round(s, (int)n);
}

int32_t pfcw_rank_aspect(int32_t pw, int32_t ph)
{
    if (!(1 <= pw && pw <= 4096 && 1 <= ph && ph <= 4096)) {
        return 0;
    }
    const int64_t lo = I64(PFCW_RANK_ASPECT_LO_PM), hi = I64(PFCW_RANK_ASPECT_HI_PM);
    int64_t d;
    if (1000 * I64(pw) < lo * ph) {
        d = pfcw_rank_ln_ratio(lo * ph, 1000 * I64(pw));
    } else if (1000 * I64(pw) > hi * ph) {
        d = pfcw_rank_ln_ratio(1000 * I64(pw), hi * ph);
    } else {
        return ONE;
    }
    pfcw_fx_flags_t fl = 0;
    int64_t z = pfcw_div_round(1000 * d, I64(PFCW_RANK_ASPECT_SPREAD_PM), &fl); /* d / spread, Q30; d < 2^35 */
    if (z >= (I64(4) << QL)) { /* (d / spread)^2 >= 16: exp below half a Q16 step */
        return 0;
    }
    int64_t zr = pfcw_rshift_round(z, 8);            /* Q22: the square (< 2^52) stays in int64 */
    int64_t y = pfcw_rshift_round(zr * zr, 2 * (QL - 8) - QL); /* Q30 */
    return (int32_t)pfcw_rshift_round(pfcw_rank_exp_neg(y), QL - QS);
}

/* In the max channel's sector h = base + 60 num / c, so lo <= h < hi is (lo - base) c <= 60 num < (hi - base) c,
 * exact (the float reference's hue differs from it on no 8-bit colour). Each sector meets only the bands the
 * asserts below leave it: the red one (h in [0, 60] or [300, 360)) yellow's upper part, the green one
 * ([60, 180]) yellow's and green's, the blue one ([180, 300]) blue's; the bands are disjoint, so the first match
 * of golden's order (blue, yellow, green) is the only one. */
_Static_assert(PFCW_RANK_YELLOW_LO_DEG > 0 && PFCW_RANK_YELLOW_LO_DEG <= 60 && PFCW_RANK_YELLOW_HI_DEG > 60
                   && PFCW_RANK_YELLOW_HI_DEG == PFCW_RANK_GREEN_LO_DEG && PFCW_RANK_GREEN_HI_DEG <= 180
                   && PFCW_RANK_BLUE_LO_DEG > 180 && PFCW_RANK_BLUE_HI_DEG <= 300,
               "the hue bands lie in the sectors pfcw_rank_classify tests them in");
_Static_assert(1000 % PFCW_RANK_WHITE_REL_PM == 0, "the low-chroma share is 1 / an integer");
pfcw_rank_colour_class_t pfcw_rank_classify(int32_t r, int32_t g, int32_t b)
{
    /* the sector first (golden's order: r if it is the maximum, else g if it is, else b), then the minimum and
     * num (h = base + 60 num / c) */
    int32_t mx, mn, num, sector;
    if (r >= g && r >= b) {
        mx = r, mn = g < b ? g : b, num = g - b, sector = 0;
    } else if (g >= b) {
        mx = g, mn = r < b ? r : b, num = b - r, sector = 1;
    } else {
        mx = b, mn = r < g ? r : g, num = r - g, sector = 2;
    }
    const int32_t c = mx - mn, h = 60 * num;
    if (mx < I(PFCW_RANK_DARK_MAX)) {
        return PFCW_RANK_COLOUR_CLASS_DARK;
    }
    if (c < I(PFCW_RANK_WHITE_CHROMA) || (1000 / I(PFCW_RANK_WHITE_REL_PM)) * c < mx) { /* 1000 c < REL mx */
        return mx >= I(PFCW_RANK_WHITE_MIN) ? PFCW_RANK_COLOUR_CLASS_WHITE : PFCW_RANK_COLOUR_CLASS_OTHER;
    }
    if (sector == 0) { /* base 0 (g >= b) or 360: yellow needs g > b */
        return h >= I(PFCW_RANK_YELLOW_LO_DEG) * c ? PFCW_RANK_COLOUR_CLASS_YELLOW : PFCW_RANK_COLOUR_CLASS_OTHER;
    }
    if (sector == 1) { /* base 120: h >= 60 >= yellow's lower bound */
        if (h < (I(PFCW_RANK_YELLOW_HI_DEG) - 120) * c) {
            return PFCW_RANK_COLOUR_CLASS_YELLOW;
        }
        return h < (I(PFCW_RANK_GREEN_HI_DEG) - 120) * c ? PFCW_RANK_COLOUR_CLASS_GREEN : PFCW_RANK_COLOUR_CLASS_OTHER;
    }
    /* base 240: (lo - 240) c <= h < (hi - 240) c as one unsigned range test (|values| < 2^17) */
    return (uint32_t)(h - (I(PFCW_RANK_BLUE_LO_DEG) - 240) * c)
                   < (uint32_t)((I(PFCW_RANK_BLUE_HI_DEG) - I(PFCW_RANK_BLUE_LO_DEG)) * c)
               ? PFCW_RANK_COLOUR_CLASS_BLUE
               : PFCW_RANK_COLOUR_CLASS_OTHER;
}

void pfcw_rank_classify_pixels(const uint8_t *rgb, int32_t n, uint8_t *out)
{
    if (rgb == NULL || out == NULL) {
        return;
    }
    for (int32_t i = 0; i < n; i++, rgb += 3) {
        out[i] = (uint8_t)pfcw_rank_classify(rgb[0], rgb[1], rgb[2]);
    }
}

int32_t pfcw_rank_colour_counts(const uint8_t *rgb, int32_t pw, int32_t ph, int32_t stride, int32_t counts[7])
{
    if (rgb == NULL || counts == NULL || pw < 1 || ph < 1 || stride < 3 * (int64_t)pw) {
        return -1;
    }
    for (int k = 0; k < 7; k++) {
        counts[k] = 0;
    }
    const int32_t x0 = pw / 10, nx = pw - 2 * x0, y0 = ph / 5, ny = ph - 2 * y0;
    for (int32_t y = y0; y < y0 + ny; y++) {
        const uint8_t *p = rgb + (size_t)y * (size_t)stride + 3 * (size_t)x0;
        for (int32_t x = 0; x < nx; x++, p += 3) {
            counts[pfcw_rank_classify(p[0], p[1], p[2])]++;
        }
    }
    counts[6] = nx * ny; /* pixels counted (the loops' trip counts; nx, ny >= 1) */
    return 0;
}

int32_t pfcw_rank_total(const int32_t terms[6])
{
    const int64_t w[6] = {PFCW_RANK_W_CHAR_PM, PFCW_RANK_W_BORDER_PM, PFCW_RANK_W_COLOUR_PM,
                          PFCW_RANK_W_TRANSITIONS_PM, PFCW_RANK_W_ASPECT_PM, PFCW_RANK_W_FILL_PM};
    int64_t sum = 0, wsum = 0;
    for (int k = 0; k < 6; k++) {
        sum += w[k] * terms[k];
        wsum += w[k];
    }
    pfcw_fx_flags_t fl = 0;
    return pfcw_sat32(pfcw_div_round(sum, wsum, &fl), &fl);
}

int32_t pfcw_rank_is_plate(int32_t e_char)
{
    return 1000 * I64(e_char) >= I64(PFCW_RANK_MIN_CHAR_PM) * ONE;
}

int32_t pfcw_rank_select(const int32_t *totals, const int32_t *plate, int32_t n, int32_t max_plates, int32_t *order)
{
    if (totals == NULL || plate == NULL || order == NULL || n < 0 || n > I(PFCW_MAX_RECORDS)
        || max_plates < 1) {
        return -1;
    }
    int32_t idx[PFCW_MAX_RECORDS];
    int32_t m = 0;
    for (int32_t i = 0; i < n; i++) {
        if (plate[i]) {
            /* insertion by (-total, index): a later index goes after equal totals */
            int32_t j = m++;
            while (j > 0 && totals[idx[j - 1]] < totals[i]) {
                idx[j] = idx[j - 1];
                j--;
            }
            idx[j] = i;
        }
    }
    if (m == 0) {
        return 0;
    }
    const int64_t best = totals[idx[0]];
    int32_t k = 0;
    for (int32_t j = 0; j < m && k < max_plates; j++) {
        int64_t t = totals[idx[j]];
        if (1000 * t >= I64(PFCW_RANK_MIN_SCORE_PM) * ONE && 1000 * t >= I64(PFCW_RANK_REL_THRESHOLD_PM) * best) {
            order[k++] = idx[j];
        }
    }
    return k;
}

/* ---------------------------------------------------------------- one candidate */

typedef struct {
    const uint8_t *px;
    int32_t x0, y0, x1, y1, stride, W, H;
} window_t;

typedef struct {
    int32_t x0, y0, x1, y1;
} rect_t;

static int inside(rect_t r, const window_t *w)
{
    return w->x0 <= r.x0 && w->y0 <= r.y0 && r.x1 <= w->x1 && r.y1 <= w->y1;
}

static const uint8_t *at(const window_t *w, int32_t x, int32_t y)
{
    return w->px + (size_t)(y - w->y0) * (size_t)w->stride + 3u * (size_t)(x - w->x0);
}

/* ceil(pm / 1000 x n), exact, n >= 0. */
static int32_t ceil_pm(int32_t pm, int32_t n)
{
    return (int32_t)((I64(pm) * n + 999) / 1000);
}

static rect_t grown(rect_t b, int32_t mx_pm, int32_t my_pm, int32_t W, int32_t H)
{
    int32_t gx = ceil_pm(mx_pm, b.x1 - b.x0 + 1), gy = ceil_pm(my_pm, b.y1 - b.y0 + 1);
    rect_t g = {b.x0 - gx > 0 ? b.x0 - gx : 0, b.y0 - gy > 0 ? b.y0 - gy : 0, b.x1 + gx < W - 1 ? b.x1 + gx : W - 1,
                b.y1 + gy < H - 1 ? b.y1 + gy : H - 1};
    return g;
}

/* The corner fit of box on its pfcw_corners_roi ROI, read from the window: OK with *res filled, or the rank status
 * that stops the score (OUTSIDE_WINDOW, WORK_LIMIT). */
static pfcw_rank_status_t fit(const window_t *w, rect_t box, pfcw_rank_work_t *work, pfcw_corners_result_t *res)
{
    pfcw_corners_rect_t roi;
    pfcw_corners_status_t st = pfcw_corners_roi(box.x0, box.y0, box.x1, box.y1, w->W, w->H, &roi);
    if (st != PFCW_CORNERS_STATUS_OK) {
        pfcw_corners_result_t z = {0};
        z.status = (int32_t)st;
        *res = z;
        return PFCW_RANK_STATUS_OK;
    }
    rect_t r = {roi.x0, roi.y0, roi.x1, roi.y1};
    if (!inside(r, w)) {
        return PFCW_RANK_STATUS_OUTSIDE_WINDOW;
    }
    st = pfcw_corners_extract(at(w, r.x0, r.y0), r.x0, r.y0, r.x1 - r.x0 + 1, r.y1 - r.y0 + 1, w->stride, box.x0,
                              box.y0, box.x1, box.y1, w->W, w->H, &work->corners, res);
    return st == PFCW_CORNERS_STATUS_TOO_LARGE ? PFCW_RANK_STATUS_WORK_LIMIT : PFCW_RANK_STATUS_OK;
}

static pfcw_rank_status_t fail(pfcw_rank_score_t *out, pfcw_rank_status_t st)
{
    pfcw_rank_score_t z = {0};
    z.status = (int32_t)st;
    z.box[2] = z.box[3] = -1;
    *out = z;
    return st;
}

static int32_t max32(int32_t a, int32_t b) { return a > b ? a : b; }
static int32_t min32(int32_t a, int32_t b) { return a < b ? a : b; }

pfcw_rank_status_t pfcw_rank_score(const uint8_t *win, int32_t wx0, int32_t wy0, int32_t ww, int32_t wh,
                                   int32_t stride, int32_t frame_w, int32_t frame_h, int32_t x0, int32_t y0,
                                   int32_t x1, int32_t y1, int32_t pixel_count, pfcw_rank_work_t *work,
                                   pfcw_rank_score_t *out)
{
    if (out == NULL) {
        return PFCW_RANK_STATUS_BAD_INPUT;
    }
    if (win == NULL || work == NULL || frame_w < 1 || frame_h < 1 || frame_w > I(PFCW_MAX_WIDTH)
        || frame_h > I(PFCW_MAX_HEIGHT) || ww < 1 || wh < 1 || stride < 3 * (int64_t)ww || x0 > x1 || y0 > y1
        || wx0 < 0 || wy0 < 0 || I64(wx0) + ww > frame_w || I64(wy0) + wh > frame_h) {
        return fail(out, PFCW_RANK_STATUS_BAD_INPUT);
    }
    const int32_t W = frame_w, H = frame_h;
    window_t w = {win, wx0, wy0, wx0 + ww - 1, wy0 + wh - 1, stride, W, H};
    if (x1 < 0 || y1 < 0 || x0 >= W || y0 >= H) {
        return fail(out, PFCW_RANK_STATUS_OUT_OF_IMAGE);
    }
    rect_t pb = {max32(0, x0), max32(0, y0), min32(W - 1, x1), min32(H - 1, y1)};
    const int32_t bw = pb.x1 - pb.x0 + 1, bh = pb.y1 - pb.y0 + 1;
    if (bw < I(PFCW_RANK_MIN_W) || bh < I(PFCW_RANK_MIN_H)) {
        return fail(out, PFCW_RANK_STATUS_TOO_SMALL);
    }
    /* characters: searched in the box grown by the corner margins (no minimum: inside the corner ROI) */
    rect_t g = grown(pb, I(PFCW_CORNERS_MARGIN_X_PM), I(PFCW_CORNERS_MARGIN_Y_PM), W, H);
    if (!inside(g, &w)) {
        return fail(out, PFCW_RANK_STATUS_OUTSIDE_WINDOW);
    }
    pfcw_charrow_t cr;
    if (pfcw_charrow_row(at(&w, g.x0, g.y0), g.x1 - g.x0 + 1, g.y1 - g.y0 + 1, stride, pb.x0 - g.x0, pb.y0 - g.y0,
                         pb.x1 - g.x0, pb.y1 - g.y0, &work->charrow, &cr) != PFCW_RANK_CHARROW_STATUS_OK) {
        return fail(out, PFCW_RANK_STATUS_WORK_LIMIT);
    }
    int32_t e_char = pfcw_rank_chars_evidence(cr.n_chars), strokes = 0, fitted = 0;
    pfcw_corners_result_t cres = {0};
    pfcw_rank_status_t st;
    if (bw < I(PFCW_RANK_SMALL_W)) {
        /* small plates: their characters merge, their strokes still turn the grey level up and down */
        if ((st = fit(&w, pb, work, &cres)) != PFCW_RANK_STATUS_OK) {
            return fail(out, st);
        }
        fitted = 1;
        if (cres.status == PFCW_CORNERS_STATUS_OK) {
            /* the fitted plate's pixel box: corners (corners_coord, Q16) rounded half up, clipped to the frame */
            int32_t mnx = INT32_MAX, mny = INT32_MAX, mxx = INT32_MIN, mxy = INT32_MIN;
            for (int k = 0; k < 4; k++) {
                mnx = min32(mnx, cres.corners[2 * k]);
                mxx = max32(mxx, cres.corners[2 * k]);
                mny = min32(mny, cres.corners[2 * k + 1]);
                mxy = max32(mxy, cres.corners[2 * k + 1]);
            }
            rect_t q = {max32(0, (int32_t)pfcw_rshift_round(mnx, 16)), max32(0, (int32_t)pfcw_rshift_round(mny, 16)),
                        min32(W - 1, (int32_t)pfcw_rshift_round(mxx, 16)),
                        min32(H - 1, (int32_t)pfcw_rshift_round(mxy, 16))};
            if (q.x0 <= q.x1 && q.y0 <= q.y1) {
                if (!inside(q, &w)) {
                    return fail(out, PFCW_RANK_STATUS_OUTSIDE_WINDOW);
                }
                (void)pfcw_charrow_stroke_extrema(at(&w, q.x0, q.y0), q.x1 - q.x0 + 1, q.y1 - q.y0 + 1, stride,
                                                  &work->charrow, &strokes);
            }
            e_char = max32(e_char, pfcw_rank_ramp(strokes, ONE, I(PFCW_RANK_SMALL_STROKES_NONE_PM),
                                                   I(PFCW_RANK_SMALL_STROKES_FULL_PM)));
        } else { /* no border to confirm it: denser strokes, both with hysteresis and binarised */
            (void)pfcw_charrow_stroke_extrema(at(&w, pb.x0, pb.y0), bw, bh, stride, &work->charrow, &strokes);
            strokes = min32(strokes, cr.transitions);
            e_char = max32(e_char, pfcw_rank_ramp(strokes, ONE, I(PFCW_RANK_UNFITTED_STROKES_NONE_PM),
                                                   I(PFCW_RANK_UNFITTED_STROKES_FULL_PM)));
        }
    }
    int32_t e_trans = pfcw_rank_ramp(cr.transitions, ONE, I(PFCW_RANK_TRANSITIONS_NONE_PM),
                                     I(PFCW_RANK_TRANSITIONS_FULL_PM));
    int32_t plate = pfcw_rank_is_plate(e_char);
    if (plate) {
        if (!fitted) {
            if ((st = fit(&w, pb, work, &cres)) != PFCW_RANK_STATUS_OK) {
                return fail(out, st);
            }
            fitted = 1;
        }
        /* a box much larger than its character row (a plate merged with a grille) is also fitted around the row */
        if (cr.n_chars >= I(PFCW_RANK_CHARS_LO)) {
            rect_t r = {cr.x0 + g.x0, cr.y0 + g.y0, cr.x1 + g.x0, cr.y1 + g.y0};
            int64_t rw = r.x1 - r.x0 + 1, rh = r.y1 - r.y0 + 1;
            if (1000 * I64(bw) > I64(PFCW_RANK_OVERSIZE_W_PM) * rw || 1000 * I64(bh) > I64(PFCW_RANK_OVERSIZE_H_PM) * rh) {
                rect_t rb = grown(r, I(PFCW_RANK_BAND_GROW_X_PM), I(PFCW_RANK_BAND_GROW_Y_PM), W, H);
                pfcw_corners_result_t alt;
                if ((st = fit(&w, rb, work, &alt)) != PFCW_RANK_STATUS_OK) {
                    return fail(out, st);
                }
                int ok = cres.status == PFCW_CORNERS_STATUS_OK, alt_ok = alt.status == PFCW_CORNERS_STATUS_OK;
                if ((alt_ok && (!ok || alt.quality > cres.quality))
                    || (!ok && cr.height >= I(PFCW_RANK_ROW_TRUST_HEIGHT_PX) << I(PFCW_Q_RANK_COUNT_FRAC_BITS))) {
                    pb = rb;
                    cres = alt;
                }
            }
        }
    }
    int32_t e_border = fitted && cres.status == PFCW_CORNERS_STATUS_OK ? cres.quality : 0;
    if (!inside(pb, &w)) {
        return fail(out, PFCW_RANK_STATUS_OUTSIDE_WINDOW);
    }
    int32_t pw = pb.x1 - pb.x0 + 1, ph = pb.y1 - pb.y0 + 1, counts[7];
    (void)pfcw_rank_colour_counts(at(&w, pb.x0, pb.y0), pw, ph, stride, counts);
    /* max(blue, yellow, green, white / 2) of the middle's pixels, as the exact ratio num / den */
    int64_t num = max32(max32(2 * counts[PFCW_RANK_COLOUR_CLASS_BLUE], 2 * counts[PFCW_RANK_COLOUR_CLASS_YELLOW]),
                        max32(2 * counts[PFCW_RANK_COLOUR_CLASS_GREEN], counts[PFCW_RANK_COLOUR_CLASS_WHITE]));
    int64_t den = 2 * I64(counts[6]);
    int32_t terms[6];
    terms[0] = e_char;
    terms[1] = e_border;
    terms[2] = pfcw_rank_ramp(num, den, I(PFCW_RANK_COLOUR_NONE_PM), I(PFCW_RANK_COLOUR_FULL_PM));
    terms[3] = e_trans;
    terms[4] = pfcw_rank_aspect(pw, ph);
    terms[5] = pixel_count >= 0 ? pfcw_rank_ramp(pixel_count, I64(bw) * bh, I(PFCW_RANK_FILL_NONE_PM),
                                                 I(PFCW_RANK_FILL_FULL_PM))
                                : pfcw_rank_ramp(num, den, I(PFCW_RANK_FILL_NONE_PM), I(PFCW_RANK_FILL_FULL_PM));
    out->status = PFCW_RANK_STATUS_OK;
    out->total = pfcw_rank_total(terms);
    for (int k = 0; k < 6; k++) {
        out->terms[k] = terms[k];
    }
    out->n_chars = cr.n_chars;
    out->plate = plate;
    out->box[0] = pb.x0;
    out->box[1] = pb.y0;
    out->box[2] = pb.x1;
    out->box[3] = pb.y1;
    out->fitted = fitted;
    out->strokes = strokes;
    if (fitted) {
        out->corners = cres;
    } else {
        pfcw_corners_result_t z = {0};
        out->corners = z;
    }
    return PFCW_RANK_STATUS_OK;
}

size_t pfcw_rank_work_size(void) { return sizeof(pfcw_rank_work_t); }
size_t pfcw_rank_score_size(void) { return sizeof(pfcw_rank_score_t); }

/* ---------------------------------------------------------------- the frame's plates (golden.detect.dsp_side) */

typedef struct {
    int64_t x0, y0, x1, y1;
} rect64_t;

/* The box dsp_side compares, Q16 frame pixels: the fitted corners' bounding box, else the plate box. */
static rect64_t plate_rect(const pfcw_rank_score_t *s)
{
    rect64_t r;
    if (s->fitted && s->corners.status == PFCW_CORNERS_STATUS_OK) {
        r.x0 = r.x1 = s->corners.corners[0];
        r.y0 = r.y1 = s->corners.corners[1];
        for (int k = 1; k < 4; k++) {
            int64_t x = s->corners.corners[2 * k], y = s->corners.corners[2 * k + 1];
            r.x0 = x < r.x0 ? x : r.x0;
            r.x1 = x > r.x1 ? x : r.x1;
            r.y0 = y < r.y0 ? y : r.y0;
            r.y1 = y > r.y1 ? y : r.y1;
        }
    } else {
        r.x0 = I64(s->box[0]) * 65536;
        r.y0 = I64(s->box[1]) * 65536;
        r.x1 = I64(s->box[2]) * 65536;
        r.y1 = I64(s->box[3]) * 65536;
    }
    return r;
}

static int64_t gcd64(int64_t a, int64_t b)
{
    while (b) {
        int64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* IoU >= SAME_PLATE_IOU, exact: den inter >= num union, union > 0, with num / den the per mille in lowest terms
 * (1 / 2: Q32 areas below 2^56 times den stay inside int64). */
static int same_plate(rect64_t a, rect64_t b)
{
    int64_t ix = (a.x1 < b.x1 ? a.x1 : b.x1) - (a.x0 > b.x0 ? a.x0 : b.x0);
    int64_t iy = (a.y1 < b.y1 ? a.y1 : b.y1) - (a.y0 > b.y0 ? a.y0 : b.y0);
    ix = ix > 0 ? ix : 0;
    iy = iy > 0 ? iy : 0;
    int64_t inter = ix * iy;
    int64_t uni = (a.x1 - a.x0) * (a.y1 - a.y0) + (b.x1 - b.x0) * (b.y1 - b.y0) - inter;
    int64_t g = gcd64(I64(PFCW_RANK_SAME_PLATE_IOU_PM), 1000);
    int64_t num = I64(PFCW_RANK_SAME_PLATE_IOU_PM) / g, den = 1000 / g;
    return uni > 0 && den * inter >= num * uni;
}

int32_t pfcw_rank_plates(const pfcw_rank_score_t *scores, int32_t n, int32_t max_plates, int32_t *order)
{
    if (scores == NULL || order == NULL || n < 0 || n > I(PFCW_MAX_RECORDS) || max_plates < 1
        || max_plates > I(PFCW_MAX_RECORDS)) {
        return -1;
    }
    int32_t totals[PFCW_MAX_RECORDS], ok[PFCW_MAX_RECORDS], sel[PFCW_MAX_RECORDS];
    for (int32_t i = 0; i < n; i++) {
        totals[i] = scores[i].total;
        ok[i] = scores[i].status == PFCW_RANK_STATUS_OK && scores[i].plate;
    }
    int32_t m = pfcw_rank_select(totals, ok, n, I(PFCW_RANK_RANK_FACTOR) * max_plates, sel);
    int32_t k = 0;
    for (int32_t j = 0; j < m && k < max_plates; j++) {
        rect64_t r = plate_rect(&scores[sel[j]]);
        int dup = 0;
        for (int32_t t = 0; t < k && !dup; t++) {
            dup = same_plate(r, plate_rect(&scores[order[t]]));
        }
        if (!dup) {
            order[k++] = sel[j];
        }
    }
    return k;
}

/* Character-row evidence in integers; the twin is golden/fixed/charrow_q.py (see pfcw_charrow.h). Every ratio of
 * golden/plate/charrow.py is an integer fraction RANK_*_NUM / _DEN of the formats table, so each of its float
 * comparisons is an exact cross-multiplication here; medians of counts are halves, exact in rank_count (Q16);
 * percentiles are numpy's linear ones held in exact hundredths.
 *
 * Speed (the M4 runs it per candidate; results byte for byte those of the straightforward code): the texture
 * thirds are only measured when the whole box alone stays below MIN_TRANSITIONS (their maximum with it is only
 * compared with that bar); band histograms note their occupied bins, so Otsu visits those alone, and leave the
 * histogram cleared; percentiles scan from the end nearer the rank wanted. The search image (f = 1) is not
 * stored: the mask planes of its (at most N_LEVELS) thresholds are built straight from the RGB, 32 pixels a
 * word, and each threshold's dark and bright images are labelled together in one pass over the rows, in runs
 * read off the mask words (count trailing zeros); a row equal to the one above only extends its runs. The
 * labelling gives the pixel-by-pixel scan's components, provisional label counts and order of roots (see
 * label). Block means (f > 1) and planes too large for the work area take the slower path through img. */
#include "pfcw_charrow.h"

#define I(c) ((int32_t)(c))
#define I64(c) ((int64_t)(c))
#define ST(s) PFCW_RANK_CHARROW_STATUS_##s
#define QC I(PFCW_Q_RANK_COUNT_FRAC_BITS)

_Static_assert(PFCW_RANK_N_LEVELS <= 6, "a grey's threshold bits fit 4 apart in 24 bits (to_planes)");
_Static_assert(PFCW_RANK_MAX_ROI_W <= 1024, "a search-image row is at most 32 mask words");
_Static_assert(PFCW_RANK_MAX_SEARCH_PIXELS % 4 == 0, "the planes view of the search image");
_Static_assert(PFCW_RANK_MAX_SEARCH_PIXELS < 65536, "a component's area and a coordinate fit 16 bits");
_Static_assert(PFCW_MAX_WIDTH * PFCW_MAX_HEIGHT / 2 < (1 << 24), "a band's pixel count is below 2^24");
_Static_assert(255 * 100 * PFCW_RANK_STROKE_REL_DEN < INT32_MAX / 2 && 100 * PFCW_RANK_STROKE_REL_NUM < 65536,
               "the stroke step's fraction fits int32");

typedef struct {
    const uint8_t *rgb;
    int32_t stride;
} src_t;

/* (R + 2G + B) >> 2: golden.plate.rank._grey; the sum is below 2^10, so no rounding question. */
static inline __attribute__((always_inline)) int32_t grey3(const uint8_t *p)
{
    return (I(p[0]) + 2 * I(p[1]) + I(p[2])) >> 2;
}

static inline __attribute__((always_inline)) const uint8_t *px_at(const src_t *s, int32_t x, int32_t y)
{
    return s->rgb + (size_t)y * (size_t)s->stride + 3u * (size_t)x;
}

static int32_t grey_at(const src_t *s, int32_t x, int32_t y) { return grey3(px_at(s, x, y)); }

static void clear_hist(uint32_t *hist)
{
    for (int32_t v = 0; v < 256; v += 4) { /* four a step: -Os would not unroll it */
        hist[v] = hist[v + 1] = hist[v + 2] = hist[v + 3] = 0;
    }
}

/* Shell sort of uint16 counts (ascending); deterministic, in place. */
static void sort_u16(uint16_t *a, int32_t n)
{
    for (int32_t gap = n / 2; gap > 0; gap /= 2) {
        for (int32_t i = gap; i < n; i++) {
            uint16_t v = a[i];
            int32_t j = i;
            while (j >= gap && a[j - gap] > v) {
                a[j] = a[j - gap];
                j -= gap;
            }
            a[j] = v;
        }
    }
}

/* np.median of integers in Q16: the two middle values' sum times 2^15 (a half is exact). */
static int32_t median_q(uint16_t *a, int32_t n)
{
    if (n <= 0) {
        return 0;
    }
    sort_u16(a, n);
    return (I(a[(n - 1) / 2]) + I(a[n / 2])) * (1 << (QC - 1));
}

/* numpy's linear percentile q (integer percent) of the n (< 2^24) values of a 256-bin histogram, times 100:
 * position q (n - 1) / 100 (< 2^31, exact) between the sorted values a[i] and a[i + 1]. The two values are found
 * in one scan from the end nearer to rank i (counts below 2^24: uint32). */
static int32_t percentile100(const uint32_t *hist, uint32_t n, int32_t q)
{
    const uint32_t pos = (uint32_t)q * (n - 1u), i = pos / 100u, frac = pos % 100u;
    uint32_t cum = 0;
    int32_t a, b;
    if (i < n / 2u) { /* a: the first v with more than i values <= v; b: rank i + 1 (< n when frac > 0) */
        int32_t v = 0;
        while ((cum += hist[v]) <= i) {
            v++;
        }
        a = b = v;
        if (frac) {
            while (cum <= i + 1u) {
                cum += hist[++v];
            }
            b = v;
        }
    } else { /* from the top: rank i is the (n - 1 - i)-th largest, rank i + 1 the (n - 2 - i)-th */
        int32_t v = 255;
        const uint32_t ja = n - 1u - i;
        if (frac) {
            while ((cum += hist[v]) <= ja - 1u) {
                v--;
            }
            b = v;
            while (cum <= ja) {
                cum += hist[--v];
            }
            a = v;
        } else {
            while ((cum += hist[v]) <= ja) {
                v--;
            }
            a = b = v;
        }
    }
    return 100 * a + I(frac) * (b - a);
}

/* round(num / den) with ties to even (Python's round of the float reference's exact quarters), num >= 0. */
static int32_t round_half_even(int32_t num, int32_t den)
{
    int32_t q = num / den, r = num % den;
    return (2 * r > den || (2 * r == den && (q & 1))) ? q + 1 : q;
}

/* The middle MIDDLE share of h rows: r0 .. r1 - 1. */
static void middle_rows(int32_t h, int32_t *r0, int32_t *r1)
{
    const int32_t n = I(PFCW_RANK_MIDDLE_NUM), d = I(PFCW_RANK_MIDDLE_DEN);
    *r0 = round_half_even(h * (d - n), 2 * d);
    int32_t e = round_half_even(h * (d + n), 2 * d);
    *r1 = e > *r0 + 1 ? e : *r0 + 1;
}

/* ---- unsigned multi-limb products for the exact Otsu comparison (d^2 w0' w1' up to 2^152) ---- */

/* out[0 .. na + nb) = a x b, little-endian 32-bit limbs. */
__attribute__((noinline, cold)) static void mul_limbs(const uint32_t *a, int na, const uint32_t *b, int nb,
                                                     uint32_t *out)
{
    for (int i = 0; i < na + nb; i++) {
        out[i] = 0;
    }
    for (int i = 0; i < na; i++) {
        uint64_t carry = 0;
        for (int j = 0; j < nb; j++) {
            uint64_t t = (uint64_t)a[i] * b[j] + out[i + j] + carry;
            out[i + j] = (uint32_t)t;
            carry = t >> 32;
        }
        out[i + nb] = (uint32_t)carry;
    }
}

/* d^2 x b in 6 limbs (d < 2^63, b < 2^64). */
__attribute__((noinline, cold)) static void sq_times(uint64_t d, uint64_t b, uint32_t *out)
{
    uint32_t dl[2] = {(uint32_t)d, (uint32_t)(d >> 32)}, bl[2] = {(uint32_t)b, (uint32_t)(b >> 32)}, d2[4];
    mul_limbs(dl, 2, dl, 2, d2);
    mul_limbs(d2, 4, bl, 2, out);
}

__attribute__((noinline, cold)) static int cmp_limbs(const uint32_t *a, const uint32_t *b, int n)
{
    for (int i = n - 1; i >= 0; i--) {
        if (a[i] != b[i]) {
            return a[i] > b[i] ? 1 : -1;
        }
    }
    return 0;
}

/* bit length of v (0 for 0) */
__attribute__((noinline, cold)) static int bits(uint64_t v) { return v ? 64 - __builtin_clzll(v) : 0; }

/* The Otsu threshold of a histogram of n values (level sum mt): the first t maximising (mt w0 - n m0)^2 / (w0 w1)
 * over thresholds with both classes non-empty, compared as d1^2 b2 > d2^2 b1 exactly (the float reference's
 * rounding may split exact ties). Fills *o with t and the lower class's count w0 and level sum m0 there; returns
 * 0 if no threshold has both classes non-empty. Counts below 2^24, level sums below 2^32: uint32; d = m1 w0 -
 * m0 w1 lies in [w0 w1, 255 w0 w1] (the upper class's levels are above t, the lower's not), so d < 2^56. For
 * n < 512 both products are below 2^10 n^6 < 2^64 (b <= n^2 / 4), else they are sized (192-bit limbs when
 * needed). An empty bin repeats the previous threshold's (d, b), which cannot beat the best strictly: skipped.
 * The scan stops at the highest level (its upper class is empty). */
typedef struct {
    int32_t t;
    uint32_t w0, m0;
} otsu_t;

static int otsu(uint32_t *hist, const uint32_t *occ, uint32_t n, uint32_t mt, otsu_t *o)
{
    const int small = n < 512u;
    uint32_t w0 = 0, m0 = 0;
    int have = 0;
    uint64_t best_d = 0, best_b = 1;
    for (int32_t wd = 0; wd < 8; wd++) {
        for (uint32_t set = occ[wd]; set; set &= set - 1u) { /* the non-empty bins, rising; each left 0 */
            const int32_t t = 32 * wd + __builtin_ctz(set);
            const uint32_t c = hist[t];
            hist[t] = 0;
            w0 += c;
            if (w0 == n) { /* the highest level: no bin above it is set */
                return have;
            }
            m0 += (uint32_t)t * c;
            const uint64_t d = (uint64_t)mt * w0 - (uint64_t)n * m0, b = (uint64_t)w0 * (n - w0);
            int better = !have;
            if (have && (small || (2 * bits(d) + bits(best_b) <= 64 && 2 * bits(best_d) + bits(b) <= 64))) {
                better = d * d * best_b > best_d * best_d * b; /* both products exact in 64 bits */
            } else if (have) {
                uint32_t lhs[6], rhs[6];
                sq_times(d, best_b, lhs);
                sq_times(best_d, b, rhs);
                better = cmp_limbs(lhs, rhs, 6) > 0;
            }
            if (better) {
                have = 1;
                o->t = t;
                o->w0 = w0;
                o->m0 = m0;
                best_d = d;
                best_b = b;
            }
        }
    }
    return have;
}

/* The band of a (bw x bh at bx, by) box: middle rows, all but a tenth of the columns at each end. */
typedef struct {
    int32_t x0, y0, w, h;
} band_t;

static band_t band_of(int32_t bx, int32_t by, int32_t bw, int32_t bh)
{
    int32_t r0, r1;
    middle_rows(bh, &r0, &r1);
    band_t b = {bx + bw / 10, by + r0, bw - 2 * (bw / 10), r1 - r0};
    return b;
}

/* The grey histogram of a band into hist (all 0 before) and, unless NULL, its non-empty bins as 256 bits in occ;
 * returns the level sum (< 255 2^24). */
__attribute__((noinline)) static uint32_t band_hist(const src_t *s, band_t b, uint32_t *hist, uint32_t *occ)
{
    uint32_t sum = 0;
    if (occ) {
        for (int32_t k = 0; k < 8; k++) {
            occ[k] = 0;
        }
    }
    for (int32_t y = b.y0; y < b.y0 + b.h; y++) {
        const uint8_t *p = px_at(s, b.x0, y);
        for (int32_t x = 0; x < b.w; x++, p += 3) {
            const int32_t v = grey3(p);
            hist[v]++;
            sum += (uint32_t)v;
            if (occ) {
                occ[v >> 5] |= 1u << (v & 31);
            }
        }
    }
    return sum;
}

/* band_transitions of a box (rank_count): the class means must differ by MIN_CONTRAST (cross-multiplied). */
static int32_t transitions_of(const src_t *s, int32_t bx, int32_t by, int32_t bw, int32_t bh, pfcw_charrow_work_t *wk)
{
    if (bh < 2 || bw < 4) {
        return 0;
    }
    band_t b = band_of(bx, by, bw, bh);
    uint32_t occ[8];
    const uint32_t mt = band_hist(s, b, wk->hist, occ), n = (uint32_t)b.w * (uint32_t)b.h;
    otsu_t o;
    if (!otsu(wk->hist, occ, n, mt, &o)) { /* one grey level: a class is empty at every threshold */
        return 0;
    }
    /* mean_up - mean_lo < MIN_CONTRAST; sums < 2^32, counts < 2^24: products < 2^56 */
    const int64_t n_lo = o.w0, s_lo = o.m0, n_up = n - o.w0, s_up = mt - o.m0;
    if (s_up * n_lo - s_lo * n_up < I64(PFCW_RANK_MIN_CONTRAST) * n_up * n_lo) {
        return 0;
    }
    const int32_t t = o.t;
    for (int32_t r = 0; r < b.h; r++) {
        const uint8_t *p = px_at(s, b.x0, b.y0 + r);
        int32_t c = 0, prev = grey3(p) > t;
        for (int32_t x = 1; x < b.w; x++) {
            p += 3;
            const int32_t u = grey3(p) > t;
            c += u ^ prev;
            prev = u;
        }
        wk->u.counts[r] = (uint16_t)c;
    }
    return median_q(wk->u.counts, b.h);
}

/* Turning points of a band row with hysteresis num / den grey levels (charrow._turns, exact): differences times
 * den stay below 255 den < 2^31. */
static int32_t turns_of(const src_t *s, int32_t x0, int32_t y, int32_t w, int32_t num, int32_t den)
{
    const uint8_t *p = px_at(s, x0, y);
    int32_t count = 0, direction = 0;
    int32_t lo = grey3(p), hi = lo, extreme = lo;
    for (int32_t x = 1; x < w; x++) {
        p += 3;
        const int32_t v = grey3(p);
        if (direction == 0) {
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
            if ((v - lo) * den >= num) {
                direction = 1;
                extreme = v;
            } else if ((hi - v) * den >= num) {
                direction = -1;
                extreme = v;
            }
        } else if ((v - extreme) * direction > 0) {
            extreme = v;
        } else if ((v > extreme ? v - extreme : extreme - v) * den >= num) {
            count++;
            direction = -direction;
            extreme = v;
        }
    }
    return count;
}

/* stroke_extrema of a box (rank_count): step max(STROKE_REL (p90 - p10), STROKE_MIN_LEVELS) as a fraction over
 * 100 STROKE_REL_DEN (percentiles in hundredths, <= 25500): no rounding, int32. */
static int32_t strokes_of(const src_t *s, int32_t bx, int32_t by, int32_t bw, int32_t bh, pfcw_charrow_work_t *wk)
{
    if (bh < 2 || bw < 4) {
        return 0;
    }
    band_t b = band_of(bx, by, bw, bh);
    (void)band_hist(s, b, wk->hist, NULL); /* (stroke_extrema's own call: the histogram may stay dirty) */
    const uint32_t n = (uint32_t)b.w * (uint32_t)b.h;
    const int32_t lo = percentile100(wk->hist, n, I(PFCW_RANK_STROKE_LO_PCT));
    const int32_t hi = percentile100(wk->hist, n, I(PFCW_RANK_STROKE_HI_PCT));

    const int32_t den = 100 * I(PFCW_RANK_STROKE_REL_DEN), floor_num = I(PFCW_RANK_STROKE_MIN_LEVELS) * den;
    int32_t num = I(PFCW_RANK_STROKE_REL_NUM) * (hi - lo);
    num = num > floor_num ? num : floor_num;
    for (int32_t r = 0; r < b.h; r++) {
        wk->u.counts[r] = (uint16_t)turns_of(s, b.x0, b.y0 + r, b.w, num, den);
    }
    return median_q(wk->u.counts, b.h);
}

/* ---- labelling ---- */

/* How the binary images of one threshold are formed: read from its mask plane (brighter than the threshold t),
 * or where the planes are not built, from the grey (> t). */
typedef struct {
    int32_t W, H, nw;       /* nw: 32-bit words a row */
    const uint32_t *plane;  /* the threshold's mask plane (nw words a row), or NULL */
    int32_t t;
} mask_t;

__attribute__((noinline)) static uint16_t find(pfcw_charrow_stat_t *st, uint16_t l)
{
    uint16_t r = l;
    while (st[r].parent != r) {
        r = st[r].parent;
    }
    while (st[l].parent != r) { /* compression keeps each parent on the root's side of its label */
        uint16_t next = st[l].parent;
        st[l].parent = r;
        l = next;
    }
    return r;
}

#define LAB_OFF (PFCW_CHARROW_MAX_SEGS + 1) /* a run's label, after its row's edges */

/* A row's mask words (grey > t) from the search image, where the planes are not built. */
__attribute__((noinline, cold)) static const uint32_t *grey_mask(const uint8_t *row, int32_t W, int32_t t,
                                                                 uint32_t *m)
{
    for (int32_t x = 0; x < W; x += 32) {
        uint32_t gt = 0;
        for (int32_t b = 0; b < 32 && x + b < W; b++) {
            gt |= (uint32_t)(I(row[x + b]) > t) << b;
        }
        m[x >> 5] = gt;
    }
    return m;
}

/* A row's runs of one polarity joined with those of the row above (see label): the runs cp[0], cp[2], .. before
 * cend (pixels cp[0] .. cp[1] - 1, label written to cp[LAB_OFF]), the upper runs up[0], up[2], .. before upend;
 * y1 = the row + 1. *next: the polarity's next label, step +1 (dark: 1, 2, ..) or -1 (bright: MAX_LABELS, ..),
 * left: labels still free. Returns the labels made, or -1 when one more was needed than were left. Its own
 * function: its loop state fits the registers. */
__attribute__((noinline)) static int32_t join_runs(pfcw_charrow_stat_t *stat, uint16_t *cp, const uint16_t *cend,
                                                   const uint16_t *up, const uint16_t *upend, int32_t y1,
                                                   int32_t *next, int32_t step, int32_t left)
{
    int32_t made = 0;
    for (; cp < cend; cp += 2) {
        const int32_t s = cp[0], e1 = cp[1]; /* pixels s .. e1 - 1 */
        while (up < upend && I(up[1]) < s) { /* upper runs ending before s - 1 touch no later run */
            up += 2;
        }
        uint32_t l = 0;
        if (up >= upend || I(up[0]) > s + 1) {
            if (made >= left) {
                return -1;
            }
            made++;
            l = (uint32_t)*next;
            *next += step;
            pfcw_charrow_stat_t st0 = {(uint16_t)s, (uint16_t)(y1 - 1), (uint16_t)e1, (uint16_t)y1, 0, (uint16_t)l};
            stat[l] = st0;
        }
        for (const uint16_t *u = up; u < upend && I(u[0]) <= e1; u += 2) {
            const uint32_t v = u[LAB_OFF];
            if (l == 0) {
                l = v;
            } else if (v != l) { /* two labels meet: the later root goes under the earlier */
                const uint16_t a = find(stat, (uint16_t)l), b = find(stat, (uint16_t)v);
                if (a != b) {
                    const int a_first = step > 0 ? a < b : a > b;
                    stat[a_first ? b : a].parent = a_first ? a : b;
                }
            }
        }
        pfcw_charrow_stat_t *st = &stat[l]; /* rows only grow */
        if (s < st->x0) {
            st->x0 = (uint16_t)s;
        }
        if (e1 > st->x1) {
            st->x1 = (uint16_t)e1;
        }
        st->y1 = (uint16_t)y1;
        st->area = (uint16_t)(st->area + e1 - s);
        cp[LAB_OFF] = (uint16_t)l;
    }
    return made;
}

/* One-pass 8-connected labelling of the threshold's two binary images (dark: grey <= t, bright: > t), both in one
 * pass over the mask rows, in runs; `which` (bit 0 dark, bit 1 bright) says which are labelled. Dark labels are
 * numbered up from 1, bright ones down from MAX_LABELS, in order of creation; a component's root is its earliest
 * label (flip: 0 for dark, 0x3ff for bright turns "earlier" into "smaller"), so the roots in order of creation are
 * the components in raster order of their first pixel. n[0], n[1]: the provisional label counts. Returns 0, or
 * -1 when the labels of both no longer fit (the caller labels them one at a time), or 1 when one image alone needs
 * more than MAX_LABELS (n[] then holds MAX_LABELS + 1 for it). The stats end up on the roots.
 * A row's mask is nw words (pixel x at bit x % 32 of word x / 32, bits beyond W clear); the set bits of
 * m ^ (m << 1) cut it into runs of alternating polarity. A row equal to the one above continues each run alone
 * (its neighbours are a gap away): no label is made and none joined, the upper runs stay. Else each run is joined
 * with every upper-row run of its polarity from one column before it to one after it; a label is made where the
 * pixel-by-pixel scan makes one: at the run's first pixel when its upper left, upper and upper right are not of
 * its polarity (no upper run of it reaches [x0 - 1, x0 + 1]: they are sorted and apart, so the first one not
 * ending before x0 - 1 decides). A component's first run makes the earliest of its labels, so the roots (and their
 * order) and the label counts are the pixel scan's. A run takes the label of the run it continues (no root search
 * unless two labels meet); each label's stats are merged into its root at the end. Not inlined: alone it keeps
 * its loop state in registers. */
__attribute__((noinline)) static int32_t label(pfcw_charrow_work_t *wk, const mask_t *mk, int which, int32_t *n)
{
    const int32_t nw = mk->nw, W = mk->W, H = mk->H, t = mk->t, cap = I(PFCW_RANK_MAX_LABELS);
    pfcw_charrow_stat_t *const stat = wk->stat;
    const uint32_t last = (W & 31) ? (1u << (W & 31)) - 1u : ~0u;
    const uint32_t *pw = mk->plane;
    const uint8_t *row = wk->u.img;
    uint32_t m[2][PFCW_RANK_MAX_ROI_W / 32];
    const uint32_t *pm = m[1]; /* the upper row's mask words */
    uint16_t *pe = wk->v.run[0], *ce = wk->v.run[1];
    int32_t pn = 0, pz = 0; /* the upper row's runs and its first run's polarity */
    int32_t next[2] = {1, cap};
    n[0] = n[1] = 0;
    for (int32_t y = 0; y < H; y++) {
        const uint32_t *mw = pw;
        if (pw) {
            pw += nw;
        } else {
            mw = grey_mask(row, W, t, m[y & 1]);
            row += W;
        }
        if (y > 0) {
            int32_t w = 0;
            while (w < nw && mw[w] == pm[w]) {
                w++;
            }
            if (w == nw) {
                for (int32_t i = 0; i < pn; i++) {
                    if (which >> ((pz ^ i) & 1) & 1) {
                        pfcw_charrow_stat_t *st = &stat[pe[i + LAB_OFF]];
                        st->y1 = (uint16_t)(y + 1);
                        st->area = (uint16_t)(st->area + pe[i + 1] - pe[i]);
                    }
                }
                pm = mw;
                continue;
            }
        }
        pm = mw;
        /* the row's run boundaries: 0, the set bits of m ^ (m << 1) past 0, and W */
        uint16_t *ep = ce + 1;
        ce[0] = 0;
        uint32_t carry = 0;
        for (int32_t w = 0; w < nw; w++) {
            const uint32_t mv = mw[w] & (w == nw - 1 ? last : ~0u);
            uint32_t edges = (mv ^ (mv << 1 | carry)) & (w == 0 ? ~1u : ~0u);
            carry = mv >> 31;
            while (edges) {
                *ep++ = (uint16_t)((w << 5) + __builtin_ctz(edges));
                edges &= edges - 1u;
            }
        }
        if (ep[-1] != W) { /* (a bright run ending at W - 1 has set the bit after it, W, unless W fills the words) */
            *ep++ = (uint16_t)W;
        }
        const int32_t cn = (int32_t)(ep - ce) - 1, cz = (int32_t)(mw[0] & 1u);
        /* each polarity's runs joined with its upper runs (none above the top row) */
        for (int32_t z = 0; z < 2; z++) {
            if (which >> z & 1) {
                const int32_t made = join_runs(stat, ce + (cz ^ z), ce + cn, pe + (pz ^ z), y > 0 ? pe + pn : pe,
                                               y + 1, &next[z], z ? -1 : 1, cap - n[0] - n[1]);
                if (made < 0) {
                    if (which != 3) {
                        n[z] = cap + 1;
                        return 1;
                    }
                    return -1;
                }
                n[z] += made;
            }
        }
        uint16_t *sw = pe;
        pe = ce;
        ce = sw;
        pn = cn;
        pz = cz;
    }
    /* each label's stats onto its root (a root is never merged away) */
    for (int32_t z = 0; z < 2; z++) {
        for (int32_t k = 2; k <= n[z]; k++) {
            const uint16_t l = (uint16_t)(z ? cap + 1 - k : k), r = find(stat, l);
            if (r != l) {
                pfcw_charrow_stat_t *a = &stat[r];
                const pfcw_charrow_stat_t *b = &stat[l];
                a->x0 = b->x0 < a->x0 ? b->x0 : a->x0;
                a->y0 = b->y0 < a->y0 ? b->y0 : a->y0;
                a->x1 = b->x1 > a->x1 ? b->x1 : a->x1;
                a->y1 = b->y1 > a->y1 ? b->y1 : a->y1;
                a->area = (uint16_t)(a->area + b->area);
            }
        }
    }
    return 0;
}

/* The mask planes of the nt thresholds from the ROI's grey (search image at f = 1): plane k's row y is nw words at
 * planes[(k H + y) nw], bit x % 32 of word x / 32 set where grey(x, y) > thr[k]. code[v] holds the nt bits of
 * grey v 4 apart (bit 4 k: v > thr[k]), so 4 pixels gather into one word and each plane takes 4 bits from it. */
__attribute__((noinline)) static void to_planes(const src_t *s, pfcw_charrow_work_t *wk, int32_t W, int32_t H,
                                                int32_t nw, const int32_t *thr, int32_t nt)
{
    uint32_t *code = wk->hist;
    int32_t v = 0;
    uint32_t c = 0;
    for (int32_t l = 0; l <= nt; l++, c = c << 4 | 1u) { /* greys thr[l - 1] + 1 .. thr[l]: above l thresholds */
        const int32_t end = l < nt ? thr[l] : 255;
        for (; v <= end; v++) {
            code[v] = c;
        }
    }
    const size_t plane = (size_t)H * (size_t)nw;
    for (int32_t y = 0; y < H; y++) {
        const uint8_t *p = px_at(s, 0, y);
        uint32_t *dst = wk->u.planes + (size_t)y * (size_t)nw;
        for (int32_t w = 0; w < nw; w++, dst++) {
            uint32_t b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0;
            const int32_t xa = 32 * w, xb = xa + 32 < W ? xa + 32 : W;
            for (int32_t x = xa; x < xb; x += 4, p += 12) {
                uint32_t acc;
                if (x + 4 <= xb) {
                    acc = code[grey3(p)] | code[grey3(p + 3)] << 1 | code[grey3(p + 6)] << 2 | code[grey3(p + 9)] << 3;
                } else {
                    acc = code[grey3(p)];
                    for (int32_t k = 1; x + k < xb; k++) {
                        acc |= code[grey3(p + 3 * k)] << k;
                    }
                }
                const int32_t sh = x - xa;
                b0 |= (acc & 0xfu) << sh;
                b1 |= (acc >> 4 & 0xfu) << sh;
                b2 |= (acc >> 8 & 0xfu) << sh;
                b3 |= (acc >> 12 & 0xfu) << sh;
                b4 |= (acc >> 16 & 0xfu) << sh;
                b5 |= (acc >> 20 & 0xfu) << sh;
            }
            const uint32_t b[6] = {b0, b1, b2, b3, b4, b5};
            for (int32_t k = 0; k < nt; k++) {
                dst[(size_t)k * plane] = b[k];
            }
        }
    }
}

/* Blob geometry: x, y, w, h, area, doubled centres. */
typedef struct {
    int32_t x, y, w, h, a, cx2, cy2;
} blob_t;

__attribute__((noinline)) static blob_t blob_of(const pfcw_charrow_work_t *wk, uint16_t l)
{
    const pfcw_charrow_stat_t *s = &wk->stat[l];
    blob_t b;
    b.x = s->x0;
    b.y = s->y0;
    b.w = s->x1 - s->x0;
    b.h = s->y1 - s->y0;
    b.a = s->area;
    b.cx2 = 2 * b.x + b.w - 1;
    b.cy2 = 2 * b.y + b.h - 1;
    return b;
}

/* The MAX_BLOBS largest of the n character-like labels (blobs[]), in order of area, largest first, equal areas
 * in label order (charrow: argsort(-area, kind="stable")[:MAX_BLOBS]): each inserted after the ones at least as
 * large, into a list of at most MAX_BLOBS. Only for rows of more than MAX_BLOBS blobs. */
__attribute__((noinline, cold)) static void largest_blobs(pfcw_charrow_work_t *wk, int32_t n)
{
    uint16_t *a = wk->v.sel.blobs, *t = wk->v.sel.tmp;
    int32_t m = 0;
    for (int32_t i = 0; i < n; i++) {
        const uint16_t l = a[i];
        int32_t k = m;
        while (k > 0 && wk->stat[t[k - 1]].area < wk->stat[l].area) {
            k--;
        }
        if (k >= I(PFCW_RANK_MAX_BLOBS)) {
            continue;
        }
        m = m < I(PFCW_RANK_MAX_BLOBS) ? m + 1 : m;
        for (int32_t q = m - 1; q > k; q--) {
            t[q] = t[q - 1];
        }
        t[k] = l;
    }
    for (int32_t k = 0; k < m; k++) {
        a[k] = t[k];
    }
}

typedef struct {
    int32_t n, x0, y0, x1, y1, height;
} row_t;

/* Every ratio below is cross-multiplied in int32: a blob's w and h (and any member's w times another's h) are
 * within the search image, W H <= RANK_MAX_SEARCH_PIXELS, H <= that too; the table's numerators and
 * denominators are small. */
#define SP ((int64_t)PFCW_RANK_MAX_SEARCH_PIXELS)
_Static_assert(SP * (PFCW_RANK_MIN_HEIGHT_DEN + PFCW_RANK_MAX_HEIGHT_DEN + PFCW_RANK_MAX_HEIGHT_NUM
                     + PFCW_RANK_MIN_WIDTH_DEN + PFCW_RANK_MIN_WIDTH_NUM + PFCW_RANK_MAX_WIDTH_DEN
                     + PFCW_RANK_MAX_WIDTH_NUM + PFCW_RANK_MIN_FILL_DEN + PFCW_RANK_MIN_FILL_NUM
                     + 4 * PFCW_RANK_CENTRE_SLACK_DEN + 2 * PFCW_RANK_CENTRE_SLACK_NUM + PFCW_RANK_HEIGHT_RATIO_DEN
                     + PFCW_RANK_HEIGHT_RATIO_NUM + 2 * (PFCW_RANK_PITCH_MIN_DEN + PFCW_RANK_PITCH_MAX_DEN
                                                        + PFCW_RANK_STEP_DY_DEN)
                     + 2 * (PFCW_RANK_PITCH_MIN_NUM + PFCW_RANK_PITCH_MAX_NUM + PFCW_RANK_STEP_DY_NUM))
                      < INT32_MAX
                  && SP * SP * (2 * PFCW_RANK_MIN_MEDIAN_WIDTH_NUM) < INT32_MAX
                  && SP * 2 * PFCW_RANK_MIN_MEDIAN_WIDTH_DEN < INT32_MAX,
              "row_in_mask's products fit int32");

/* charrow._row_in_mask plus the MIN_MEDIAN_WIDTH test: the longest chain; fills *best if it beats best->n. */
static int32_t row_in_mask(pfcw_charrow_work_t *wk, int32_t W, int32_t H, int32_t nl, int bright, const int32_t *sb,
                           row_t *best)
{
    const int32_t x0 = sb[0], y0 = sb[1], x1 = sb[2], y1 = sb[3], hb = y1 - y0 + 1;
    const int32_t sn = I(PFCW_RANK_CENTRE_SLACK_NUM), sd = I(PFCW_RANK_CENTRE_SLACK_DEN);
    int32_t nb = 0;
    for (int32_t k = 1; k <= nl; k++) { /* the labels in order of creation */
        const int32_t l = bright ? I(PFCW_RANK_MAX_LABELS) + 1 - k : k;
        if (wk->stat[l].parent != l) {
            continue;
        }
        blob_t b = blob_of(wk, (uint16_t)l);
        int ok = b.x > 0 && b.y > 0 && b.x + b.w < W && b.y + b.h < H && b.h >= I(PFCW_RANK_MIN_HEIGHT_PX)
                 && b.h * I(PFCW_RANK_MIN_HEIGHT_DEN) >= I(PFCW_RANK_MIN_HEIGHT_NUM) * hb
                 && b.h * I(PFCW_RANK_MAX_HEIGHT_DEN) <= I(PFCW_RANK_MAX_HEIGHT_NUM) * hb
                 && b.w * I(PFCW_RANK_MIN_WIDTH_DEN) >= I(PFCW_RANK_MIN_WIDTH_NUM) * b.h
                 && b.w * I(PFCW_RANK_MAX_WIDTH_DEN) <= I(PFCW_RANK_MAX_WIDTH_NUM) * b.h
                 && b.a * I(PFCW_RANK_MIN_FILL_DEN) >= I(PFCW_RANK_MIN_FILL_NUM) * b.w * b.h
                 && b.cx2 >= 2 * x0 && b.cx2 <= 2 * x1
                 && sd * b.cy2 >= 2 * sd * y0 - 2 * sn * hb && sd * b.cy2 <= 2 * sd * y1 + 2 * sn * hb;
        if (ok) {
            wk->v.sel.blobs[nb++] = (uint16_t)l;
        }
    }
    if (nb == 0) {
        return 0;
    }
    if (nb > I(PFCW_RANK_MAX_BLOBS)) {
        largest_blobs(wk, nb);
        nb = I(PFCW_RANK_MAX_BLOBS);
    }
    blob_t bl[PFCW_RANK_MAX_BLOBS];
    for (int32_t i = 0; i < nb; i++) {
        bl[i] = blob_of(wk, wk->v.sel.blobs[i]);
    }
    for (int32_t i = 1; i < nb; i++) { /* stable insertion sort by centre x */
        blob_t v = bl[i];
        int32_t j = i;
        while (j > 0 && bl[j - 1].cx2 > v.cx2) {
            bl[j] = bl[j - 1];
            j--;
        }
        bl[j] = v;
    }
    int32_t length[PFCW_RANK_MAX_BLOBS], prev[PFCW_RANK_MAX_BLOBS];
    for (int32_t j = 0; j < nb; j++) {
        length[j] = 1;
        prev[j] = -1;
        int32_t bi = -1;
        for (int32_t i = 0; i < j; i++) {
            const int32_t lo = bl[i].h < bl[j].h ? bl[i].h : bl[j].h, hi = bl[i].h < bl[j].h ? bl[j].h : bl[i].h;
            const int32_t dx2 = bl[j].cx2 - bl[i].cx2, dy = bl[j].cy2 - bl[i].cy2, dy2 = dy < 0 ? -dy : dy;
            /* doubled centre offsets against doubled fractions of the heights */
            if (hi * I(PFCW_RANK_HEIGHT_RATIO_DEN) <= I(PFCW_RANK_HEIGHT_RATIO_NUM) * lo
                && dx2 * I(PFCW_RANK_PITCH_MIN_DEN) >= 2 * I(PFCW_RANK_PITCH_MIN_NUM) * lo
                && dx2 * I(PFCW_RANK_PITCH_MAX_DEN) <= 2 * I(PFCW_RANK_PITCH_MAX_NUM) * hi
                && dy2 * I(PFCW_RANK_STEP_DY_DEN) <= 2 * I(PFCW_RANK_STEP_DY_NUM) * hi
                && (bi < 0 || length[i] > length[bi])) {
                bi = i;
            }
        }
        if (bi >= 0) {
            length[j] = length[bi] + 1;
            prev[j] = bi;
        }
    }
    int32_t j = 0;
    for (int32_t k = 1; k < nb; k++) {
        j = length[k] > length[j] ? k : j;
    }
    int32_t n = length[j];
    if (n <= best->n) {
        return n;
    }
    /* members, in chain order (order does not matter below) */
    int32_t mw[PFCW_RANK_MAX_BLOBS], mh[PFCW_RANK_MAX_BLOBS];
    row_t r = {n, INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN, 0};
    uint16_t hs[PFCW_RANK_MAX_BLOBS];
    int32_t m = 0;
    for (int32_t k = j; k >= 0; k = prev[k]) {
        const blob_t *b = &bl[k];
        mw[m] = b->w;
        mh[m] = b->h;
        hs[m] = (uint16_t)b->h;
        r.x0 = b->x < r.x0 ? b->x : r.x0;
        r.y0 = b->y < r.y0 ? b->y : r.y0;
        r.x1 = b->x + b->w > r.x1 ? b->x + b->w : r.x1;
        r.y1 = b->y + b->h > r.y1 ? b->y + b->h : r.y1;
        m++;
    }
    /* median of w / h >= MIN_MEDIAN_WIDTH: ratios sorted by cross-multiplication (insertion, stable) */
    for (int32_t i = 1; i < m; i++) {
        int32_t vw = mw[i], vh = mh[i], k = i;
        while (k > 0 && vw * mh[k - 1] < mw[k - 1] * vh) {
            mw[k] = mw[k - 1];
            mh[k] = mh[k - 1];
            k--;
        }
        mw[k] = vw;
        mh[k] = vh;
    }
    int32_t a = (m - 1) / 2, b = m / 2;
    if (I(PFCW_RANK_MIN_MEDIAN_WIDTH_DEN) * (mw[a] * mh[b] + mw[b] * mh[a])
        < 2 * I(PFCW_RANK_MIN_MEDIAN_WIDTH_NUM) * mh[a] * mh[b]) {
        return n;
    }
    r.height = median_q(hs, m);
    *best = r;
    return n;
}

/* The search image when the mask planes are not built: the grey, or f x f block means rounded to nearest (cv2
 * INTER_AREA at an integer factor: halves up for f = 2, to even otherwise; sums < 2^8 f^2). Not the bench's case:
 * kept small. */
__attribute__((noinline, cold)) static void search_image(const src_t *s, int32_t f, int32_t W, int32_t H,
                                                        uint8_t *img)
{
    const int32_t area = f * f;
    for (int32_t y = 0; y < H; y++) {
        for (int32_t x = 0; x < W; x++) {
            int32_t sum = 0;
            for (int32_t dy = 0; dy < f; dy++) {
                for (int32_t dx = 0; dx < f; dx++) {
                    sum += grey_at(s, x * f + dx, y * f + dy);
                }
            }
            int32_t q = sum / area, r = sum % area;
            q += (2 * r > area || (2 * r == area && (f == 2 || (q & 1)))) ? 1 : 0;
            img[(size_t)y * (size_t)W + (size_t)x] = (uint8_t)q;
        }
    }
}

static void clear(pfcw_charrow_t *out, int32_t status)
{
    pfcw_charrow_t z = {status, 0, 0, 0, -1, -1, 0, 0, 0, 1, 0};
    *out = z;
}

pfcw_rank_charrow_status_t pfcw_charrow_row(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                            int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                                            pfcw_charrow_work_t *work, pfcw_charrow_t *out)
{
    if (out == NULL) {
        return ST(BAD_INPUT);
    }
    clear(out, ST(BAD_INPUT));
    if (rgb == NULL || work == NULL || w < 1 || h < 1 || stride < 3 * (int64_t)w || !(0 <= x0 && x0 <= x1 && x1 < w)
        || !(0 <= y0 && y0 <= y1 && y1 < h)) {
        return ST(BAD_INPUT);
    }
    int32_t f = (y1 - y0 + 1) / I(PFCW_RANK_MAX_SEARCH_HEIGHT);
    f = f > 1 ? f : 1;
    if (w > I(PFCW_MAX_WIDTH) || h > I(PFCW_MAX_HEIGHT) || w / f > I(PFCW_RANK_MAX_ROI_W)
        || I64(w / f) * (h / f) > I64(PFCW_RANK_MAX_SEARCH_PIXELS)) {
        out->status = ST(TOO_LARGE);
        out->factor = f;
        return ST(TOO_LARGE);
    }
    out->status = ST(OK);
    src_t s = {rgb, stride};
    clear_hist(work->hist); /* histograms are left 0 by their users (band_hist, otsu, strokes_of) */
    int32_t iw = x1 - x0 + 1, ih = y1 - y0 + 1;
    if (ih < 2 || iw < 4) {
        return ST(OK);
    }
    int32_t tr = transitions_of(&s, x0, y0, iw, ih, work);
    out->transitions = tr;
    int32_t tex = tr;
    if (tex < I(PFCW_RANK_MIN_TRANSITIONS) << QC) { /* the texture is the thirds' maximum with tr, only compared
                                                     * with the bar: the thirds matter only below it */
        int32_t h3 = ih / 3 > 1 ? ih / 3 : 1;
        int32_t t2 = transitions_of(&s, x0, y0, iw, h3, work), t3 = transitions_of(&s, x0, y1 + 1 - h3, iw, h3, work);
        tex = t2 > tex ? t2 : tex;
        tex = t3 > tex ? t3 : tex;
        if (tex < I(PFCW_RANK_MIN_TRANSITIONS) << QC) {
            return ST(OK);
        }
    }
    /* the search image: the grey (read from the pixels where they are), or f x f block means rounded to nearest
     * (cv2 INTER_AREA at an integer factor: halves up for f = 2, to even otherwise; sums < 2^8 f^2) in img */
    const int32_t W = w / f, H = h / f, nw = (W + 31) / 32;
    uint8_t *img = work->u.img;
    /* the thresholds' mask planes are built from the pixels where they fit (f = 1; nt <= N_LEVELS), else the
     * search image is kept in img and compared per labelling */
    const int planes = f == 1 && I64(4) * I(PFCW_RANK_N_LEVELS) * nw * H <= I64(sizeof work->u.img);
    if (!planes) {
        search_image(&s, f, W, H, img);
    }
    out->factor = f;
    int32_t sb[4] = {x0 / f, y0 / f, x1 / f < W - 1 ? x1 / f : W - 1, y1 / f < H - 1 ? y1 / f : H - 1};
    if (sb[0] > sb[2] || sb[1] > sb[3]) { /* the box lies in the rows or columns the block means drop */
        return ST(OK);
    }
    /* thresholds: floor(lo + (hi - lo) k / (N_LEVELS + 1)) of the search box's 2nd and 98th percentiles (in
     * hundredths, <= 25500: the numerator stays below 2^31); rising in k, so repeats are neighbours */
    for (int32_t y = sb[1]; y <= sb[3]; y++) { /* the histogram is 0 here (see transitions_of) */
        for (int32_t x = sb[0]; x <= sb[2]; x++) {
            work->hist[planes ? grey_at(&s, x, y) : I(img[(size_t)y * (size_t)W + (size_t)x])]++;
        }
    }
    const uint32_t n = (uint32_t)(sb[2] - sb[0] + 1) * (uint32_t)(sb[3] - sb[1] + 1);
    const int32_t lo = percentile100(work->hist, n, I(PFCW_RANK_LEVEL_LO_PCT));
    const int32_t hi = percentile100(work->hist, n, I(PFCW_RANK_LEVEL_HI_PCT));
    const int32_t nl1 = I(PFCW_RANK_N_LEVELS) + 1;
    int32_t thr[PFCW_RANK_N_LEVELS], nt = 0;
    for (int32_t k = 1; k <= I(PFCW_RANK_N_LEVELS); k++) {
        const int32_t t = (lo * nl1 + (hi - lo) * k) / (100 * nl1);
        if (nt == 0 || t != thr[nt - 1]) {
            thr[nt++] = t;
        }
    }
    if (planes) {
        to_planes(&s, work, W, H, nw, thr, nt);
    }
    mask_t mk = {W, H, nw, NULL, 0};
    row_t best = {0, 0, 0, -1, -1, 0};
    int32_t best_pol = 0, labels = 0;
    for (int32_t k = 0; k < nt; k++) {
        mk.plane = planes ? work->u.planes + (size_t)k * (size_t)H * (size_t)nw : NULL;
        mk.t = thr[k];
        /* dark then bright, as char_row: both labelled in one pass where their labels fit together */
        int32_t nl[2];
        int32_t st = label(work, &mk, 3, nl);
        for (int pol = -1; pol <= 1; pol += 2) {
            const int z = pol > 0;
            if (st < 0) { /* one at a time */
                int32_t n1[2];
                if (label(work, &mk, 1 << z, n1) > 0) {
                    out->status = ST(TOO_MANY_LABELS);
                    out->labels = I(PFCW_RANK_MAX_LABELS) + 1;
                    return ST(TOO_MANY_LABELS);
                }
                nl[z] = n1[z];
            }
            labels = nl[z] > labels ? nl[z] : labels;
            int32_t before = best.n;
            row_in_mask(work, W, H, nl[z], z, sb, &best);
            if (best.n > before) {
                best_pol = pol;
            }
        }
    }
    out->labels = labels;
    if (best.n == 0) {
        return ST(OK);
    }
    out->n_chars = best.n;
    out->x0 = best.x0 * f;
    out->y0 = best.y0 * f;
    out->x1 = best.x1 * f - 1;
    out->y1 = best.y1 * f - 1;
    out->height = best.height * f;
    out->polarity = best_pol;
    return ST(OK);
}

static int box_ok(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride, const void *work, const int32_t *value)
{
    return rgb != NULL && work != NULL && value != NULL && w >= 1 && h >= 1 && w <= I(PFCW_MAX_WIDTH)
           && h <= I(PFCW_MAX_HEIGHT) && stride >= 3 * (int64_t)w;
}

pfcw_rank_charrow_status_t pfcw_charrow_band_transitions(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                                         pfcw_charrow_work_t *work, int32_t *value)
{
    if (!box_ok(rgb, w, h, stride, work, value)) {
        return ST(BAD_INPUT);
    }
    src_t s = {rgb, stride};
    clear_hist(work->hist);
    *value = transitions_of(&s, 0, 0, w, h, work);
    return ST(OK);
}

pfcw_rank_charrow_status_t pfcw_charrow_stroke_extrema(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                                       pfcw_charrow_work_t *work, int32_t *value)
{
    if (!box_ok(rgb, w, h, stride, work, value)) {
        return ST(BAD_INPUT);
    }
    src_t s = {rgb, stride};
    clear_hist(work->hist);
    *value = strokes_of(&s, 0, 0, w, h, work);
    return ST(OK);
}

size_t pfcw_charrow_work_size(void) { return sizeof(pfcw_charrow_work_t); }
size_t pfcw_charrow_result_size(void) { return sizeof(pfcw_charrow_t); }

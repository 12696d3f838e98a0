"""Character-row evidence in integers: the bit-true twin of firmware/src/charrow.c (same names without
`pfcw_charrow_`), mirroring golden/plate/charrow.py (char_row, band_transitions, otsu_threshold, stroke_extrema).

Every ratio of the float module is an exact integer fraction in golden/formats/dsp/rank.yaml (RANK_*_NUM / _DEN),
so every comparison is a cross-multiplication and exact. Counts are medians of integers: halves, held exactly in
rank_count (Q16). Percentiles are numpy's linear ones, held as exact hundredths. What differs from the float
reference is only where its float rounding decides: a product such as 0.2 x 15 = 3.0000000000000004 compared
with an integer, a threshold lo + (hi - lo) k / 7 that is an integer in exact arithmetic but lands below it in
float, or two Otsu thresholds whose between-class variances tie exactly (the twin keeps the first, float may
not); tests/test_fw_rank.py counts these on the vector suite.
Labelling: 8-connected components, numbered in raster order of their first pixel (what a one-pass union-find
labelling with the smaller root kept gives); golden's cv2 numbers them in its own block order, which matters
only where two blobs tie in area (MAX_BLOBS) or in centre x. The twin takes the component sets from cv2 (exact)
and renumbers them; the provisional label count (the C's work-area bound) is counted with numpy.
Integer semantics shared with C: Python ints stand for int64 except the Otsu comparison (d^2 x n, below 2^100,
done in 128 bits in C).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from golden.formats import TABLE

_ST = TABLE.enum("rank_charrow_status")
OK, BAD_INPUT = _ST.value("ok"), _ST.value("bad_input")
TOO_LARGE, TOO_MANY_LABELS = _ST.value("too_large"), _ST.value("too_many_labels")
C = TABLE.const
Q_COUNT = TABLE.q("rank_count").frac_bits
MAX_ROI_W, MAX_SEARCH_PIXELS = C("RANK_MAX_ROI_W"), C("RANK_MAX_SEARCH_PIXELS")
MAX_FRAME_W, MAX_FRAME_H = TABLE.param("MAX_WIDTH"), TABLE.param("MAX_HEIGHT")
MAX_LABELS = C("RANK_MAX_LABELS")
N_LEVELS = C("RANK_N_LEVELS")
LEVEL_LO_PCT, LEVEL_HI_PCT = C("RANK_LEVEL_LO_PCT"), C("RANK_LEVEL_HI_PCT")
MIN_HEIGHT_PX = C("RANK_MIN_HEIGHT_PX")


def _frac(name: str) -> tuple[int, int]:
    return C(f"RANK_{name}_NUM"), C(f"RANK_{name}_DEN")


MIN_HEIGHT, MAX_HEIGHT, CENTRE_SLACK = _frac("MIN_HEIGHT"), _frac("MAX_HEIGHT"), _frac("CENTRE_SLACK")
MIN_WIDTH, MAX_WIDTH, MIN_FILL = _frac("MIN_WIDTH"), _frac("MAX_WIDTH"), _frac("MIN_FILL")
HEIGHT_RATIO, PITCH_MIN, PITCH_MAX = _frac("HEIGHT_RATIO"), _frac("PITCH_MIN"), _frac("PITCH_MAX")
STEP_DY, MIN_MEDIAN_WIDTH, MIDDLE = _frac("STEP_DY"), _frac("MIN_MEDIAN_WIDTH"), _frac("MIDDLE")
STROKE_REL = _frac("STROKE_REL")
MAX_BLOBS = C("RANK_MAX_BLOBS")
MIN_TRANSITIONS, MIN_CONTRAST = C("RANK_MIN_TRANSITIONS"), C("RANK_MIN_CONTRAST")
STROKE_MIN_LEVELS = C("RANK_STROKE_MIN_LEVELS")
STROKE_LO_PCT, STROKE_HI_PCT = C("RANK_STROKE_LO_PCT"), C("RANK_STROKE_HI_PCT")
MAX_SEARCH_HEIGHT = C("RANK_MAX_SEARCH_HEIGHT")
RESULT = TABLE.message("rank_charrow")


@dataclass
class CharRowQ:
    """pfcw_charrow_t, field for field (rank_charrow message)."""

    status: int
    n_chars: int = 0
    x0: int = 0
    y0: int = 0
    x1: int = -1
    y1: int = -1
    height: int = 0  # rank_count (Q16), px
    polarity: int = 0
    transitions: int = 0  # rank_count (Q16)
    factor: int = 1
    labels: int = 0

    def pack(self) -> bytes:
        vals = [getattr(self, f.name) for f in RESULT.fields]
        return np.array(vals, dtype="<i4").tobytes()


def grey(rgb: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """(R + 2G + B) >> 2: golden.plate.rank._grey, exact (the sum is below 2^10)."""
    p = rgb.astype(np.int32)
    return ((p[..., 0] + 2 * p[..., 1] + p[..., 2]) >> 2).astype(np.uint8)


def median_q(values: list[int]) -> int:
    """np.median of integers in rank_count (Q16): the mean of the two middle ones is a half, exact in Q16."""
    s = sorted(values)
    n = len(s)
    if n == 0:
        return 0
    return (s[(n - 1) // 2] + s[n // 2]) << (Q_COUNT - 1)


def percentile100(hist: list[int], n: int, q: int) -> int:
    """numpy's linear percentile q (integer percent) of n values given by their 256-bin histogram, times 100:
    position q (n - 1) / 100 between the sorted values a[i] and a[i + 1], exact in hundredths."""
    pos = q * (n - 1)
    i, frac = divmod(pos, 100)
    a = kth(hist, i)
    b = kth(hist, i + 1) if frac else a
    return 100 * a + frac * (b - a)


def kth(hist: list[int], k: int) -> int:
    """The k-th smallest value (0-based) of the histogram's values."""
    cum = 0
    for v in range(256):
        cum += hist[v]
        if cum > k:
            return v
    return 255


def histogram(box: NDArray[np.uint8]) -> list[int]:
    return [int(c) for c in np.bincount(box.ravel(), minlength=256)]


def round_half_even(num: int, den: int) -> int:
    """Python's round(num / den) for num >= 0, den > 0 (the float reference rounds exact quarters this way)."""
    q, r = divmod(num, den)
    return q + 1 if 2 * r > den or (2 * r == den and q & 1) else q


def middle_rows(h: int) -> tuple[int, int]:
    """Rows r0 .. r1 - 1 of the middle MIDDLE share: round(h (1 -+ MIDDLE) / 2), exact (MIDDLE = num / den)."""
    n, d = MIDDLE
    r0 = round_half_even(h * (d - n), 2 * d)
    r1 = max(round_half_even(h * (d + n), 2 * d), r0 + 1)
    return r0, r1


def otsu_threshold(hist: list[int]) -> int:
    """Otsu's t (pixels > t: upper class): the first t maximising (mt w0 - n m0)^2 / (w0 w1) over thresholds with
    both classes non-empty, compared cross-multiplied (exact; below 2^100, 128 bits in C); 0 if there is none."""
    n = sum(hist)
    mt = sum(v * c for v, c in enumerate(hist))
    w0 = m0 = 0
    best_t, best_d2, best_b = 0, -1, 1
    for t in range(256):
        w0 += hist[t]
        m0 += t * hist[t]
        w1 = n - w0
        if w0 == 0 or w1 == 0:
            continue
        d = mt * w0 - n * m0
        b = w0 * w1
        if best_d2 < 0 or d * d * best_b > best_d2 * b:
            best_t, best_d2, best_b = t, d * d, b
    return best_t


def band_transitions(box: NDArray[np.uint8]) -> int:
    """charrow.band_transitions in rank_count (Q16): median 0/1 changes per middle row at the band's Otsu
    threshold; 0 when the class means differ by less than MIN_CONTRAST (cross-multiplied sums, exact)."""
    h, w = box.shape
    if h < 2 or w < 4:
        return 0
    r0, r1 = middle_rows(h)
    band = box[r0:r1, w // 10: w - w // 10]
    hist = histogram(band)
    t = otsu_threshold(hist)
    n_up = sum(hist[t + 1:])
    n_lo = sum(hist[:t + 1])
    if n_up == 0 or n_lo == 0:
        return 0
    s_up = sum(v * hist[v] for v in range(t + 1, 256))
    s_lo = sum(v * hist[v] for v in range(t + 1))
    if s_up * n_lo - s_lo * n_up < MIN_CONTRAST * n_up * n_lo:  # mean_up - mean_lo < MIN_CONTRAST
        return 0
    upper = band > t
    counts = np.count_nonzero(upper[:, 1:] != upper[:, :-1], axis=1)
    return median_q([int(c) for c in counts])


def turns(row: list[int], step_num: int, step_den: int) -> int:
    """charrow._turns with the hysteresis step = step_num / step_den grey levels: every `>= step` compares
    (difference x step_den) with step_num, exact."""
    count, direction = 0, 0
    lo = hi = extreme = row[0]
    for v in row[1:]:
        if direction == 0:
            lo, hi = min(lo, v), max(hi, v)
            if (v - lo) * step_den >= step_num:
                direction, extreme = 1, v
            elif (hi - v) * step_den >= step_num:
                direction, extreme = -1, v
        elif (v - extreme) * direction > 0:
            extreme = v
        elif abs(v - extreme) * step_den >= step_num:
            count, direction, extreme = count + 1, -direction, v
    return count


def stroke_extrema(box: NDArray[np.uint8]) -> int:
    """charrow.stroke_extrema in rank_count (Q16). The step max(STROKE_REL (p90 - p10), STROKE_MIN_LEVELS) is
    held as a fraction over 100 x STROKE_REL_DEN (percentiles are in hundredths), so no rounding at all."""
    h, w = box.shape
    if h < 2 or w < 4:
        return 0
    r0, r1 = middle_rows(h)
    band = box[r0:r1, w // 10: w - w // 10]
    hist = histogram(band)
    n = band.size
    lo = percentile100(hist, n, STROKE_LO_PCT)
    hi = percentile100(hist, n, STROKE_HI_PCT)
    rn, rd = STROKE_REL
    den = 100 * rd
    num = max(rn * (hi - lo), STROKE_MIN_LEVELS * den)
    return median_q([turns(r, num, den) for r in band.astype(np.int64).tolist()])


def levels(inner: NDArray[np.uint8]) -> list[int]:
    """charrow._levels: floor(lo + (hi - lo) k / (N_LEVELS + 1)), k = 1 .. N_LEVELS, lo and hi the 2nd and
    98th percentiles (exact hundredths), sorted and without repeats."""
    hist = histogram(inner)
    n = inner.size
    lo = percentile100(hist, n, LEVEL_LO_PCT)
    hi = percentile100(hist, n, LEVEL_HI_PCT)
    d = 100 * (N_LEVELS + 1)
    return sorted({(lo * (N_LEVELS + 1) + (hi - lo) * k) // d for k in range(1, N_LEVELS + 1)})


def downsample(roi: NDArray[np.uint8], f: int) -> NDArray[np.uint8]:
    """Block means of f x f (cv2 INTER_AREA at an integer factor): the sum over f^2 rounded to nearest, halves
    up for f = 2 (cv2's 2 x 2 path) and to even otherwise (its general path); odd f^2 has no halves."""
    H, W = roi.shape
    h, w = H // f, W // f
    s = roi[:h * f, :w * f].astype(np.int64).reshape(h, f, w, f).sum(axis=(1, 3))
    a = f * f
    q, r = s // a, s % a
    up = (2 * r > a) | ((2 * r == a) & ((f == 2) | (q & 1 == 1)))
    return (q + up).astype(np.uint8)


def provisional_labels(mask: NDArray[np.bool_]) -> int:
    """Labels a one-pass 8-connected labelling creates: foreground pixels whose W, NW, N and NE neighbours are
    all background."""
    p = np.pad(mask, ((1, 0), (1, 1)))
    new = mask & ~p[1:, :-2] & ~p[:-1, :-2] & ~p[:-1, 1:-1] & ~p[:-1, 2:]
    return int(np.count_nonzero(new))


def components(mask: NDArray[np.bool_]) -> NDArray[np.int64]:
    """Stats (x, y, w, h, area) of the 8-connected components, in raster order of their first pixel."""
    n, lab, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    if n <= 1:
        return np.zeros((0, 5), np.int64)
    flat = lab.ravel()
    vals, first = np.unique(flat, return_index=True)
    order = vals[1:][np.argsort(first[1:], kind="stable")] if vals[0] == 0 else vals[np.argsort(first)]
    return stats[order].astype(np.int64)[:, :5]


def row_in_mask(mask: NDArray[np.bool_], box: tuple[int, int, int, int]) -> tuple[int, NDArray[np.int64]]:
    """charrow._row_in_mask with every ratio cross-multiplied: centres are held doubled (2 cx = 2 x + w - 1)."""
    st = components(mask)
    H, W = mask.shape
    x0, y0, x1, y1 = box
    hb = y1 - y0 + 1
    x, y, w, h, a = (st[:, i] for i in range(5))
    cx2, cy2 = 2 * x + w - 1, 2 * y + h - 1
    sn, sd = CENTRE_SLACK
    ok = ((x > 0) & (y > 0) & (x + w < W) & (y + h < H)
          & (h >= MIN_HEIGHT_PX) & (h * MIN_HEIGHT[1] >= MIN_HEIGHT[0] * hb)
          & (h * MAX_HEIGHT[1] <= MAX_HEIGHT[0] * hb)
          & (w * MIN_WIDTH[1] >= MIN_WIDTH[0] * h) & (w * MAX_WIDTH[1] <= MAX_WIDTH[0] * h)
          & (a * MIN_FILL[1] >= MIN_FILL[0] * w * h)
          & (cx2 >= 2 * x0) & (cx2 <= 2 * x1)
          # cy >= y0 - slack hb  <=>  2 sd cy >= 2 sd y0 - 2 sn hb (cy2 = 2 cy)
          & (sd * cy2 >= 2 * sd * y0 - 2 * sn * hb) & (sd * cy2 <= 2 * sd * y1 + 2 * sn * hb))
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return 0, st[:0]
    if idx.size > MAX_BLOBS:
        idx = idx[np.argsort(-a[idx], kind="stable")[:MAX_BLOBS]]
    idx = idx[np.argsort(cx2[idx], kind="stable")]
    bx, by, bh = [int(v) for v in cx2[idx]], [int(v) for v in cy2[idx]], [int(v) for v in h[idx]]
    n = len(idx)
    length = [1] * n
    prev = [-1] * n
    for j in range(1, n):
        best = -1
        for i in range(j):
            lo, hi = min(bh[i], bh[j]), max(bh[i], bh[j])
            dx2, dy2 = bx[j] - bx[i], abs(by[j] - by[i])  # doubled centre offsets
            if (hi * HEIGHT_RATIO[1] <= HEIGHT_RATIO[0] * lo
                    and dx2 * PITCH_MIN[1] >= 2 * PITCH_MIN[0] * lo and dx2 * PITCH_MAX[1] <= 2 * PITCH_MAX[0] * hi
                    and dy2 * STEP_DY[1] <= 2 * STEP_DY[0] * hi
                    and (best < 0 or length[i] > length[best])):
                best = i
        if best >= 0:
            length[j], prev[j] = length[best] + 1, best
    j = max(range(n), key=lambda k: (length[k], -k))
    members = []
    while j >= 0:
        members.append(int(idx[j]))
        j = prev[j]
    return max(length), st[np.array(members[::-1])]


def median_ratio_at_least(w: list[int], h: list[int], num: int, den: int) -> bool:
    """np.median(w / h) >= num / den, exact: the ratios sorted by cross-multiplication, the two middle ones'
    mean compared as w1 h2 + w2 h1 >= 2 (num / den) h1 h2."""
    order = sorted(range(len(w)), key=lambda k: _RatioKey(w[k], h[k]))
    n = len(order)
    a, b = order[(n - 1) // 2], order[n // 2]
    return den * (w[a] * h[b] + w[b] * h[a]) >= 2 * num * h[a] * h[b]


class _RatioKey:
    __slots__ = ("w", "h")

    def __init__(self, w: int, h: int) -> None:
        self.w, self.h = w, h

    def __lt__(self, other: _RatioKey) -> bool:
        return self.w * other.h < other.w * self.h


def row(rgb: NDArray[np.uint8], box: tuple[int, int, int, int]) -> CharRowQ:
    """pfcw_charrow_row: charrow.char_row of the grey of an RGB ROI around the box (x0, y0, x1, y1, inclusive ROI
    coordinates), as golden.plate.rank calls it. The C reads the full-resolution grey from the RGB pixels where
    they are; only the search image (block means of tall boxes) lives in its work area: TOO_LARGE when that is
    wider than RANK_MAX_ROI_W or larger than RANK_MAX_SEARCH_PIXELS, or the ROI exceeds the frame limits."""
    H, W = rgb.shape[:2]
    x0, y0, x1, y1 = box
    if not (0 <= x0 <= x1 < W and 0 <= y0 <= y1 < H):
        return CharRowQ(BAD_INPUT)
    f = max(1, (y1 - y0 + 1) // MAX_SEARCH_HEIGHT)
    if W > MAX_FRAME_W or H > MAX_FRAME_H or W // f > MAX_ROI_W or (W // f) * (H // f) > MAX_SEARCH_PIXELS:
        return CharRowQ(TOO_LARGE, factor=f)
    roi = grey(rgb)
    inner = roi[y0:y1 + 1, x0:x1 + 1]
    ih, iw = inner.shape
    if ih < 2 or iw < 4:
        return CharRowQ(OK)
    transitions = band_transitions(inner)
    h3 = max(1, ih // 3)
    texture = max(transitions, band_transitions(inner[:h3]), band_transitions(inner[ih - h3:]))
    if texture < MIN_TRANSITIONS << Q_COUNT:
        return CharRowQ(OK, transitions=transitions)
    img, sbox = roi, box
    if f > 1:
        img = downsample(roi, f)
        sbox = (x0 // f, y0 // f, min(W // f - 1, x1 // f), min(H // f - 1, y1 // f))
    if sbox[0] > sbox[2] or sbox[1] > sbox[3]:  # the box lies in the rows or columns the block means drop
        return CharRowQ(OK, transitions=transitions, factor=f)
    inner = img[sbox[1]:sbox[3] + 1, sbox[0]:sbox[2] + 1]
    best_n, best_st, best_pol, labels = 0, np.zeros((0, 5), np.int64), 0, 0
    for t in levels(inner):
        dark = img <= t
        for polarity, mask in ((-1, dark), (1, ~dark)):
            labels = max(labels, min(provisional_labels(mask), MAX_LABELS + 1))  # the C stops counting there
            if labels > MAX_LABELS:
                return CharRowQ(TOO_MANY_LABELS, transitions=transitions, factor=f, labels=labels)
            n, st = row_in_mask(mask, sbox)
            if n > best_n and median_ratio_at_least([int(v) for v in st[:, 2]], [int(v) for v in st[:, 3]],
                                                    *MIN_MEDIAN_WIDTH):
                best_n, best_st, best_pol = n, st, polarity
    if best_n == 0:
        return CharRowQ(OK, transitions=transitions, factor=f, labels=labels)
    st = best_st
    return CharRowQ(OK, best_n, int(st[:, 0].min()) * f, int(st[:, 1].min()) * f,
                    int((st[:, 0] + st[:, 2]).max()) * f - 1, int((st[:, 1] + st[:, 3]).max()) * f - 1,
                    median_q([int(v) for v in st[:, 3]]) * f, best_pol, transitions, f, labels)

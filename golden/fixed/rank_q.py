"""Rank in fixed point (terms and selection): the bit-true twin of firmware/src/rank.c (same names without
`pfcw_rank_`), mirroring golden/plate/rank.py (_ramp, _chars_evidence, _range_evidence, the colour term with
golden/plate/colour.py, the weighted total, the plate decision and rank_candidates' selection). The character
row and the stroke counts are golden/fixed/charrow_q.py.

Formats (golden/formats/dsp/rank.yaml): evidence terms and totals Q16 (rank_score); logarithms and exponents
Q30 (rank_log); the float parameters as per mille integers (RANK_*_PM), so a ramp of a ratio a / b is one
rounded division of cross-multiplied integers, and every threshold comparison (plate decision, min_score,
rel_threshold) is exact on the Q16 values. Rounding: div_round (to nearest, ties away from zero) and
rshift_round (ties up) of golden/fixed/fxmath.py. Colour classes are exact integer forms of the float hue bands:
the same class as golden.plate.colour.classify_pixels for every one of the 2^24 colours (tested).
Integer semantics shared with C: Python ints stand for int64; bounds are stated where they are tight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from golden.fixed import charrow_q
from golden.fixed import corners_q as cq
from golden.fixed.fxmath import FxFlags, div_round, rshift_round
from golden.formats import TABLE

C = TABLE.const
Q_SCORE = TABLE.q("rank_score").frac_bits
Q_LOG = TABLE.q("rank_log").frac_bits
ONE = 1 << Q_SCORE
ONE_LOG = 1 << Q_LOG
LN2 = C("RANK_LN2_Q30")
EXP_TERMS = C("RANK_EXP_TERMS")
_CL = TABLE.enum("rank_colour_class")
OTHER, BLUE, YELLOW, GREEN, WHITE, DARK = (_CL.value(n) for n in ("other", "blue", "yellow", "green", "white",
                                                                  "dark"))
N_CLASSES = 6
WEIGHTS_PM = [C(f"RANK_W_{n}_PM") for n in ("CHAR", "BORDER", "COLOUR", "TRANSITIONS", "ASPECT", "FILL")]
MAX_CANDIDATES = TABLE.param("MAX_RECORDS")  # a frame's records
BANDS = [(cls, C(f"RANK_{n}_LO_DEG"), C(f"RANK_{n}_HI_DEG"))
         for cls, n in ((BLUE, "BLUE"), (YELLOW, "YELLOW"), (GREEN, "GREEN"))]


def ramp(num: int, den: int, none_pm: int, full_pm: int) -> int:
    """rank._ramp of the ratio num / den (den > 0) between none and full (per mille), Q16: the ends compared
    exactly, in between one rounded division. |num| < 2^40, den < 2^25: the products stay below 2^62."""
    a, b = 1000 * num - none_pm * den, (full_pm - none_pm) * den
    if a <= 0:
        return 0
    if a >= b:
        return ONE
    return div_round(a << Q_SCORE, b, FxFlags())


def chars_evidence(n: int) -> int:
    """rank._chars_evidence, Q16: 1 inside the range, less RANK_CHARS_MISS_PM per member missing or extra."""
    lo, hi = C("RANK_CHARS_LO"), C("RANK_CHARS_HI")
    if lo <= n <= hi:
        return ONE
    miss = lo - n if n < lo else n - hi
    pm = max(0, 1000 - C("RANK_CHARS_MISS_PM") * miss)
    return div_round(pm << Q_SCORE, 1000, FxFlags())


def ln_ratio(p: int, q: int) -> int:
    """ln(p / q) in Q30 for p >= q > 0 (p < 2^32): the exponent by exact comparison, the mantissa m in [1, 2)
    Q30 (floor), its 30 fraction bits of log2 by repeated squaring (floor), times ln 2 (rounded); 0 outside
    that domain."""
    if not 0 < q <= p < 1 << 32:
        return 0
    e = 0
    while (q << (e + 1)) <= p:
        e += 1
    m = (p << Q_LOG) // (q << e)  # < 2^31; p << 30 < 2^62
    frac = 0
    for k in range(1, Q_LOG + 1):
        m = (m * m) >> Q_LOG  # m < 2^31: the square is below 2^62
        if m >= 2 << Q_LOG:
            m >>= 1
            frac |= 1 << (Q_LOG - k)
    return e * LN2 + rshift_round(frac * LN2, Q_LOG)


def exp_neg(y: int) -> int:
    """exp(-y), y >= 0 in Q30, as Q30: y = n ln 2 + r, exp(-r) by Horner over RANK_EXP_TERMS Taylor terms
    (each step rounded), then shifted by n (rounded); 0 for y < 0."""
    if y < 0:
        return 0
    n, r = divmod(y, LN2)
    s = ONE_LOG
    for k in range(EXP_TERMS, 0, -1):
        s = ONE_LOG - div_round(rshift_round(r * s, Q_LOG), k, FxFlags())  # r, s <= 2^30
    return 0 if n > 62 else rshift_round(s, n)


def aspect(pw: int, ph: int) -> int:
    """rank._range_evidence(pw / ph, aspect_range), Q16: 1 inside, exp(-(d / spread)^2) outside with d the log
    distance; 0 once (d / spread)^2 >= 16 (exp(-16) is below half a Q16 step). pw, ph in 1 .. 4096, else 0."""
    if not (1 <= pw <= 4096 and 1 <= ph <= 4096):
        return 0
    lo, hi, sp = C("RANK_ASPECT_LO_PM"), C("RANK_ASPECT_HI_PM"), C("RANK_ASPECT_SPREAD_PM")
    if 1000 * pw < lo * ph:
        d = ln_ratio(lo * ph, 1000 * pw)
    elif 1000 * pw > hi * ph:
        d = ln_ratio(1000 * pw, hi * ph)
    else:
        return ONE
    z = div_round(1000 * d, sp, FxFlags())  # d / spread, Q30; d < 2^35
    if z >= 4 << Q_LOG:
        return 0
    zr = rshift_round(z, 8)  # Q22: the square (< 2^52) stays in int64
    y = rshift_round(zr * zr, 2 * (Q_LOG - 8) - Q_LOG)  # Q30
    return rshift_round(exp_neg(y), Q_LOG - Q_SCORE)


def classify(r: int, g: int, b: int) -> int:
    """golden.plate.colour.classify_pixels of one pixel: the hue band test lo <= h < hi becomes
    (lo - base) c <= 60 num < (hi - base) c in the max channel's sector (h = base + 60 num / c), exact."""
    mx, mn = max(r, g, b), min(r, g, b)
    c = mx - mn
    if mx < C("RANK_DARK_MAX"):
        return DARK
    low = c < C("RANK_WHITE_CHROMA") or 1000 * c < C("RANK_WHITE_REL_PM") * mx
    if low:
        return WHITE if mx >= C("RANK_WHITE_MIN") else OTHER
    if mx == r:
        base, num = (0, g - b) if g >= b else (360, g - b)
    elif mx == g:
        base, num = 120, b - r
    else:
        base, num = 240, r - g
    for cls, lo, hi in BANDS:
        if (lo - base) * c <= 60 * num < (hi - base) * c:
            return cls
    return OTHER


def classify_pixels(rgb: NDArray[np.uint8]) -> NDArray[np.int8]:
    """classify over (..., 3) pixels, vectorised (the same integer expressions; every product is below 2^17, so
    int32 is exact)."""
    p = rgb.astype(np.int32)
    r, g, b = p[..., 0], p[..., 1], p[..., 2]
    mx, mn = p.max(axis=-1), p.min(axis=-1)
    c = mx - mn
    base = np.where(mx == r, np.where(g >= b, 0, 360), np.where(mx == g, 120, 240))
    num = np.where(mx == r, g - b, np.where(mx == g, b - r, r - g))
    out = np.full(r.shape, OTHER, np.int8)
    for cls, lo, hi in BANDS[::-1]:  # the first band that holds wins, as in classify (bands do not overlap)
        out[((lo - base) * c <= 60 * num) & (60 * num < (hi - base) * c)] = cls
    low = (c < C("RANK_WHITE_CHROMA")) | (1000 * c < C("RANK_WHITE_REL_PM") * mx)
    out[low] = OTHER
    out[low & (mx >= C("RANK_WHITE_MIN"))] = WHITE
    out[mx < C("RANK_DARK_MAX")] = DARK
    return out


def colour_counts(box: NDArray[np.uint8]) -> list[int]:
    """pfcw_rank_colour: class counts over the middle of a plate box (a fifth of its rows and a tenth of its
    columns off each end, as golden.plate.rank), the last entry the pixel count."""
    ph, pw = box.shape[:2]
    mid = box[ph // 5: ph - ph // 5, pw // 10: pw - pw // 10]
    counts = np.bincount(classify_pixels(mid).ravel(), minlength=N_CLASSES)
    return [int(v) for v in counts] + [int(mid.shape[0] * mid.shape[1])]


def colour_share(counts: list[int]) -> tuple[int, int]:
    """max(blue, yellow, green, white / 2) as the exact ratio (num, den) of the mid's pixel count."""
    return max(2 * counts[BLUE], 2 * counts[YELLOW], 2 * counts[GREEN], counts[WHITE]), 2 * counts[N_CLASSES]


def total(terms: list[int]) -> int:
    """The weighted evidence, Q16: sum of per mille weights x Q16 terms over the weights' sum, rounded."""
    return div_round(sum(w * t for w, t in zip(WEIGHTS_PM, terms, strict=True)), sum(WEIGHTS_PM), FxFlags())


def is_plate(e_char: int) -> bool:
    """The plate decision: char_row evidence (Q16) at least RANK_MIN_CHAR_PM, exact."""
    return 1000 * e_char >= C("RANK_MIN_CHAR_PM") * ONE


def select(totals: list[int], plate: list[bool], max_plates: int) -> list[int]:
    """rank_candidates' selection: the candidates the decision accepts, best first (ties: lower index), those
    with total >= max(min_score, rel_threshold x best), compared exactly on the Q16 totals; at most max_plates."""
    idx = sorted((i for i in range(len(totals)) if plate[i]), key=lambda i: (-totals[i], i))
    if not idx:
        return []
    best = totals[idx[0]]
    keep = [i for i in idx if 1000 * totals[i] >= C("RANK_MIN_SCORE_PM") * ONE
            and 1000 * totals[i] >= C("RANK_REL_THRESHOLD_PM") * best]
    return keep[:max_plates]


# ---------------------------------------------------------------- one candidate: golden.plate.rank.score_candidate

_RS = TABLE.enum("rank_status")
RS_OK, RS_BAD_INPUT, RS_OUT_OF_IMAGE, RS_TOO_SMALL, RS_OUTSIDE_WINDOW, RS_WORK_LIMIT = (
    _RS.value(n) for n in ("ok", "bad_input", "out_of_image", "too_small", "outside_window", "work_limit"))
SCORE = TABLE.message("rank_score")
Rect = tuple[int, int, int, int]


@dataclass
class ScoreQ:
    """pfcw_rank_score_t: the rank_score fields, then the kept corner result (corners_result)."""

    status: int
    total: int = 0
    char_row: int = 0
    border: int = 0
    colour: int = 0
    transitions: int = 0
    aspect: int = 0
    fill: int = 0
    n_chars: int = 0
    plate: int = 0
    box_x0: int = 0
    box_y0: int = 0
    box_x1: int = -1
    box_y1: int = -1
    fitted: int = 0
    strokes: int = 0
    corners: cq.CornersQ | None = None

    def pack(self) -> bytes:
        head = np.array([getattr(self, f.name) for f in SCORE.fields], dtype="<i4").tobytes()
        return head + (self.corners.pack() if self.corners is not None else bytes(cq.RESULT.bytes))


def ceil_pm(pm: int, n: int) -> int:
    """ceil(pm / 1000 x n) for n >= 0, exact (golden: math.ceil of the float product)."""
    return (pm * n + 999) // 1000


def grown(box: Rect, mx_pm: int, my_pm: int, W: int, H: int) -> Rect:
    """golden.plate.rank._grown with the margins per mille."""
    x0, y0, x1, y1 = box
    gx, gy = ceil_pm(mx_pm, x1 - x0 + 1), ceil_pm(my_pm, y1 - y0 + 1)
    return max(0, x0 - gx), max(0, y0 - gy), min(W - 1, x1 + gx), min(H - 1, y1 + gy)


def _inside(r: Rect, win: Rect) -> bool:
    return win[0] <= r[0] and win[1] <= r[1] and r[2] <= win[2] and r[3] <= win[3]


def _fit(frame: NDArray[np.uint8], box: Rect, win: Rect) -> cq.CornersQ | int:
    """pfcw_corners_extract on the corner ROI of box, read from the window; a rank status if it cannot run."""
    H, W = frame.shape[:2]
    st, (rx0, ry0, rx1, ry1), _ = cq.roi(box, W, H)
    if st != cq.OK:
        return cq.CornersQ(st)
    if not _inside((rx0, ry0, rx1, ry1), win):
        return RS_OUTSIDE_WINDOW
    res = cq.extract(frame[ry0:ry1 + 1, rx0:rx1 + 1], rx0, ry0, box, W, H)
    return RS_WORK_LIMIT if res.status == cq.TOO_LARGE else res


def score(frame: NDArray[np.uint8], bbox: Rect, pixel_count: int, win: Rect | None = None) -> ScoreQ:
    """pfcw_rank_score: score_candidate of the box (x0, y0, x1, y1, frame pixels) with the record's pixel count
    (-1: none), reading pixels only inside the window (frame rectangle; None: the whole frame). Deviation from
    golden: the small-box retry with a wider corner margin (RankParams.small_retry_margin_px) is not made,
    because pfcw_corners_extract takes the ROI of pfcw_corners_roi only."""
    H, W = frame.shape[:2]
    win = (0, 0, W - 1, H - 1) if win is None else win
    x0, y0, x1, y1 = bbox
    if x0 > x1 or y0 > y1 or not _inside(win, (0, 0, W - 1, H - 1)) or win[0] > win[2] or win[1] > win[3]:
        return ScoreQ(RS_BAD_INPUT)
    if x1 < 0 or y1 < 0 or x0 >= W or y0 >= H:
        return ScoreQ(RS_OUT_OF_IMAGE)
    pb = cx0, cy0, cx1, cy1 = max(0, x0), max(0, y0), min(W - 1, x1), min(H - 1, y1)
    bw, bh = cx1 - cx0 + 1, cy1 - cy0 + 1
    if bw < C("RANK_MIN_W") or bh < C("RANK_MIN_H"):
        return ScoreQ(RS_TOO_SMALL)
    g = gx0, gy0, gx1, gy1 = grown(pb, C("CORNERS_MARGIN_X_PM"), C("CORNERS_MARGIN_Y_PM"), W, H)
    if not _inside(g, win):
        return ScoreQ(RS_OUTSIDE_WINDOW)
    cr = charrow_q.row(frame[gy0:gy1 + 1, gx0:gx1 + 1], (cx0 - gx0, cy0 - gy0, cx1 - gx0, cy1 - gy0))
    if cr.status != charrow_q.OK:
        return ScoreQ(RS_WORK_LIMIT)
    e_char = chars_evidence(cr.n_chars)
    cres: cq.CornersQ | None = None
    strokes = 0
    if bw < C("RANK_SMALL_W"):
        fit = _fit(frame, pb, win)
        if isinstance(fit, int):
            return ScoreQ(fit)
        cres = fit
        if cres.status == cq.OK:
            # the fitted plate's pixel box: corners (Q16) rounded half up, clipped to the frame
            xs, ys = cres.corners[0::2], cres.corners[1::2]
            q = (max(0, rshift_round(min(xs), 16)), max(0, rshift_round(min(ys), 16)),
                 min(W - 1, rshift_round(max(xs), 16)), min(H - 1, rshift_round(max(ys), 16)))
            if q[0] > q[2] or q[1] > q[3]:
                strokes = 0
            elif not _inside(q, win):
                return ScoreQ(RS_OUTSIDE_WINDOW)
            else:
                strokes = charrow_q.stroke_extrema(charrow_q.grey(frame[q[1]:q[3] + 1, q[0]:q[2] + 1]))
            e_char = max(e_char, ramp(strokes, ONE, C("RANK_SMALL_STROKES_NONE_PM"), C("RANK_SMALL_STROKES_FULL_PM")))
        else:  # no border to confirm it: denser strokes, both with hysteresis and binarised
            strokes = min(charrow_q.stroke_extrema(charrow_q.grey(frame[cy0:cy1 + 1, cx0:cx1 + 1])), cr.transitions)
            e_char = max(e_char, ramp(strokes, ONE, C("RANK_UNFITTED_STROKES_NONE_PM"),
                                      C("RANK_UNFITTED_STROKES_FULL_PM")))
    e_trans = ramp(cr.transitions, ONE, C("RANK_TRANSITIONS_NONE_PM"), C("RANK_TRANSITIONS_FULL_PM"))
    plate = is_plate(e_char)
    if plate:
        if cres is None:
            fit = _fit(frame, pb, win)
            if isinstance(fit, int):
                return ScoreQ(fit)
            cres = fit
        rb = row_box(pb, cr, (gx0, gy0), W, H)
        if rb is not None:
            fit = _fit(frame, rb, win)
            if isinstance(fit, int):
                return ScoreQ(fit)
            ok, alt_ok = cres.status == cq.OK, fit.status == cq.OK
            if (alt_ok and (not ok or fit.quality > cres.quality)
                    or not ok and cr.height >= C("RANK_ROW_TRUST_HEIGHT_PX") << charrow_q.Q_COUNT):
                pb, cres = rb, fit
    e_border = cres.quality if cres is not None and cres.status == cq.OK else 0
    if not _inside(pb, win):
        return ScoreQ(RS_OUTSIDE_WINDOW)
    pw, ph = pb[2] - pb[0] + 1, pb[3] - pb[1] + 1
    counts = colour_counts(frame[pb[1]:pb[3] + 1, pb[0]:pb[2] + 1])
    num, den = colour_share(counts)
    e_colour = ramp(num, den, C("RANK_COLOUR_NONE_PM"), C("RANK_COLOUR_FULL_PM"))
    e_aspect = aspect(pw, ph)
    if pixel_count >= 0:
        e_fill = ramp(pixel_count, bw * bh, C("RANK_FILL_NONE_PM"), C("RANK_FILL_FULL_PM"))
    else:
        e_fill = ramp(num, den, C("RANK_FILL_NONE_PM"), C("RANK_FILL_FULL_PM"))
    terms = [e_char, e_border, e_colour, e_trans, e_aspect, e_fill]
    return ScoreQ(RS_OK, total(terms), *terms, cr.n_chars, int(plate), *pb, int(cres is not None), strokes, cres)


def row_box(box: Rect, cr: charrow_q.CharRowQ, origin: tuple[int, int], W: int, H: int) -> Rect | None:
    """golden.plate.rank._row_box: the row grown to a plate if the box is oversize for it, else None."""
    if cr.n_chars == 0 or cr.n_chars < C("RANK_CHARS_LO"):
        return None
    ox, oy = origin
    r = (cr.x0 + ox, cr.y0 + oy, cr.x1 + ox, cr.y1 + oy)
    rw, rh = r[2] - r[0] + 1, r[3] - r[1] + 1
    bw, bh = box[2] - box[0] + 1, box[3] - box[1] + 1
    if 1000 * bw <= C("RANK_OVERSIZE_W_PM") * rw and 1000 * bh <= C("RANK_OVERSIZE_H_PM") * rh:
        return None
    return grown(r, C("RANK_BAND_GROW_X_PM"), C("RANK_BAND_GROW_Y_PM"), W, H)


def plate_rect(s: ScoreQ) -> Rect:
    """The box golden.detect.dsp_side compares, Q16 frame pixels: the fitted corners' bounding box, else the
    plate box (integers, shifted)."""
    if s.corners is not None and s.corners.status == cq.OK:
        xs, ys = s.corners.corners[0::2], s.corners.corners[1::2]
        return min(xs), min(ys), max(xs), max(ys)
    return s.box_x0 << 16, s.box_y0 << 16, s.box_x1 << 16, s.box_y1 << 16


def iou_fraction() -> tuple[int, int]:
    """RANK_SAME_PLATE_IOU_PM / 1000 in lowest terms (1 / 2): the denominator must stay <= 64 (checked by the
    tests) so that den x area (Q32 areas of up to 4096 px sides: below 2^56) stays inside int64."""
    n, d = C("RANK_SAME_PLATE_IOU_PM"), 1000
    g = math.gcd(n, d)
    return n // g, d // g


def same_plate(a: Rect, b: Rect) -> bool:
    """golden.detect._iou(a, b) >= SAME_PLATE_IOU, exact: den inter >= num union and union > 0 (Q16 sides)."""
    ix = max(0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    n, d = iou_fraction()
    return union > 0 and d * inter >= n * union


def plates(scores: list[ScoreQ], max_plates: int) -> list[int]:
    """pfcw_rank_plates: golden.detect.dsp_side's winners (record indices, golden's order): select up to
    RANK_RANK_FACTOR x max_plates, then skip each whose box is the same plate as one kept, until max_plates."""
    totals = [s.total for s in scores]
    ok = [s.status == RS_OK and bool(s.plate) for s in scores]
    kept: list[int] = []
    for i in select(totals, ok, C("RANK_RANK_FACTOR") * max_plates):
        r = plate_rect(scores[i])
        if any(same_plate(r, plate_rect(scores[k])) for k in kept):
            continue
        kept.append(i)
        if len(kept) == max_plates:
            break
    return kept

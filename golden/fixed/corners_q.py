"""Plate corners in fixed point: the bit-true twin of firmware/src/corners.c (same names without `pfcw_corners_`).

It mirrors golden/plate/corners.py (and the modules it calls: channels, morph, coarse, edges, linefit) step by
step, with the same decisions, on integers only. Formats (golden/formats/dsp/corners.yaml):
  levels Q8 (corners_level), border points Q12 px (corners_point), corners and scan-line crossings Q16 px
  (corners_coord), line normals Q30 (corners_unit), line offsets, residuals and RMS Q16 px (corners_dist),
  FLAT mix k Q24 (corners_mix).
Where the float reference compares a ratio (0.3 x contrast, 0.6 x the largest response, ...), the twin compares
cross-multiplied integers, so those decisions are exact, not rounded. What differs from the float reference:
the rounded divisions (border centroids, line fits, intersections: corners within 0.001 px on the vector
suite), the FLAT channels (k in Q24 and exact sums here, float32 there: a pixel at exactly .5 levels may round
the other way, two near-equal FLAT channels may swap ranks), and ties of the coarse two-box response, which
the float reference breaks by rounding (it subtracts two rounded means) and the twin keeps as ties
(tests/test_fw_corners.py measures both).

Every step of the float reference with its default CornerParams: ROI, channel ranking (all five channels),
closing, coarse outline, one fine pass with trimmed TLS lines, the FLAT refinement (step 4a), the EU band
(step 4b, golden/plate/band.py), intersections, quad checks, quality, the runner-up channel.

Integer semantics shared with C: Python ints stand for int64 (every intermediate below is bounded by 2^62 by
the formats and the ROI limits; the bounds are stated where they are tight), >> is an arithmetic shift.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from golden.fixed.fxmath import FxFlags, div_q, div_round, isqrt64, rshift_round, sat32
from golden.formats import TABLE

_ST = TABLE.enum("corners_status")
OK = _ST.value("ok")
BAD_INPUT = _ST.value("bad_input")
OUT_OF_IMAGE = _ST.value("out_of_image")
TOO_SMALL = _ST.value("too_small")
LOW_CONTRAST = _ST.value("low_contrast")
NO_EDGES = _ST.value("no_edges")
BAD_FIT = _ST.value("bad_fit")
DEGENERATE_QUAD = _ST.value("degenerate_quad")
TOO_LARGE = _ST.value("too_large")

_CH = TABLE.enum("corners_channel")
GREY, BLUE_YELLOW, GREEN = _CH.value("grey"), _CH.value("blue_yellow"), _CH.value("green")
FLAT_BY, FLAT_GREEN = _CH.value("flat_by"), _CH.value("flat_green")

Q_LEVEL = TABLE.q("corners_level").frac_bits
Q_PX = TABLE.q("corners_point").frac_bits
Q_POS = TABLE.q("corners_coord").frac_bits
Q_UNIT = TABLE.q("corners_unit").frac_bits
Q_DIST = TABLE.q("corners_dist").frac_bits
Q_MIX = TABLE.q("corners_mix").frac_bits
Q_QUALITY = TABLE.q("corners_quality").frac_bits
ONE_PX = 1 << Q_PX
ONE_POS = 1 << Q_POS
LEVEL_ONE = 1 << Q_LEVEL
C = TABLE.const
MAX_ROI_W, MAX_ROI_H, MAX_ROI_PIXELS = C("CORNERS_MAX_ROI_W"), C("CORNERS_MAX_ROI_H"), C("CORNERS_MAX_ROI_PIXELS")
MAX_SAMPLES = C("CORNERS_MAX_SAMPLES")
MAX_LINES, COARSE_MAX_LINES = C("CORNERS_MAX_LINES"), C("CORNERS_COARSE_MAX_LINES")
MAX_COORD = C("CORNERS_MAX_COORD")
MAX_FRAME_W, MAX_FRAME_H = TABLE.param("MAX_WIDTH"), TABLE.param("MAX_HEIGHT")
RESULT = TABLE.message("corners_result")

TOP, RIGHT, BOTTOM, LEFT = 0, 1, 2, 3
_SIDE_CORNERS = {TOP: (0, 1), RIGHT: (1, 2), BOTTOM: (3, 2), LEFT: (0, 3)}  # indices into TL, TR, BR, BL
# the shift from a Q30 x Q12 product (Q42) to corners_dist (Q16)
_SH_DIST = Q_UNIT + Q_PX - Q_DIST

Line = tuple[int, int, int]  # a, b (Q30), c (Q16): a x + b y + c, a^2 + b^2 = 1


@dataclass
class CornersQ:
    """pfcw_corners_result_t: the twin's result, field for field (golden/formats/dsp/corners.yaml corners_result)."""

    status: int
    channel: int = GREY
    contrast: int = 0  # Q8
    corners: list[int] = field(default_factory=lambda: [0] * 8)  # TL x, y, TR, BR, BL; Q16 frame px
    lines: list[int] = field(default_factory=lambda: [0] * 12)  # top, right, bottom, left: a, b Q30, c Q16
    scanned: list[int] = field(default_factory=lambda: [0] * 4)
    points: list[int] = field(default_factory=lambda: [0] * 4)
    inliers: list[int] = field(default_factory=lambda: [0] * 4)
    rms: list[int] = field(default_factory=lambda: [0] * 4)  # Q16
    quality: int = 0  # Q16
    fx_flags: int = 0

    def words(self) -> list[int]:
        """The int32 fields in corners_result order."""
        return [self.status, self.channel, self.contrast, *self.corners, *self.lines, *self.scanned, *self.points,
                *self.inliers, *self.rms, self.quality, self.fx_flags]

    def pack(self) -> bytes:
        w = self.words()
        assert len(w) * 4 == RESULT.bytes
        return np.asarray(w, dtype="<i4").tobytes()


# ---------------------------------------------------------------- small integer helpers (module-local)

def round_half_even(num: int, den: int) -> int:
    """num / den rounded to nearest, ties to even (Python's round, numpy's rint), den > 0."""
    q, r = divmod(num, den)  # floor division: 0 <= r < den
    if 2 * r > den or (2 * r == den and q & 1):
        q += 1
    return q


def ceil_pos(v: int) -> int:
    """ceil of a Q16 value (corners_coord), as an integer."""
    return -((-v) >> Q_POS)


def floor_pos(v: int) -> int:
    return v >> Q_POS


def unit(vx: int, vy: int, fl: FxFlags) -> tuple[int, int] | None:
    """(vx, vy) / |(vx, vy)| in Q30; None for the zero vector. The components are first scaled by a power of
    two (magnitudes truncated towards zero, so unit(-v) = -unit(v)) until the larger lies in [2^29, 2^30): the
    norm is then exact to 2^-29 and its square (< 2^61) fits int64."""
    m = max(abs(vx), abs(vy))
    if m == 0:
        return None
    bl = m.bit_length()
    if bl > 30:
        s = bl - 30
        vx = -((-vx) >> s) if vx < 0 else vx >> s
        vy = -((-vy) >> s) if vy < 0 else vy >> s
    else:
        vx, vy = vx << (30 - bl), vy << (30 - bl)
    norm = isqrt64(vx * vx + vy * vy, fl)
    # |v| < 2^30 < 2^(62 - 30): div_q's range; the quotient is <= 1 in Q30
    return div_q(vx, norm, Q_UNIT, fl), div_q(vy, norm, Q_UNIT, fl)


def median2(vals: list[int]) -> int:
    """Twice the median (exact: the sum of the two middle values for an even count)."""
    s = sorted(vals)
    n = len(s)
    return 2 * s[n // 2] if n % 2 else s[n // 2 - 1] + s[n // 2]


def residual(line: Line, x: int, y: int) -> int:
    """a x + b y + c of a Q12 point, in Q16: the Q42 products (|a x| < 2^30 x 2^23) rounded by a shift."""
    a, b, c = line
    return rshift_round(a * x + b * y + (c << _SH_DIST), _SH_DIST)


# ---------------------------------------------------------------- ROI (corners.py step 1)

def roi(box: tuple[int, int, int, int], W: int, H: int) -> tuple[int, tuple[int, int, int, int], tuple[int, int]]:
    """(status, (rx0, ry0, rx1, ry1) inclusive, (mx, my)) of a candidate box in a W x H frame: the box clipped to
    the frame, grown by max(CORNERS_MIN_MARGIN_PX, ceil(margin x size)), clipped again. status is OK, BAD_INPUT
    (box not ordered, frame size outside 1..MAX), OUT_OF_IMAGE (no overlap) or TOO_SMALL (clipped box below
    the minimum size); the rectangle is (0, 0, -1, -1) unless OK. The link/FPGA side cuts exactly this ROI."""
    x0, y0, x1, y1 = box
    none = (0, 0, -1, -1)
    if not (x0 <= x1 and y0 <= y1 and 1 <= W <= MAX_FRAME_W and 1 <= H <= MAX_FRAME_H):
        return BAD_INPUT, none, (0, 0)
    if x1 < 0 or y1 < 0 or x0 > W - 1 or y0 > H - 1:
        return OUT_OF_IMAGE, none, (0, 0)
    x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, W - 1), min(y1, H - 1)
    bw, bh = x1 - x0 + 1, y1 - y0 + 1
    if bw < C("CORNERS_MIN_BOX_W") or bh < C("CORNERS_MIN_BOX_H"):
        return TOO_SMALL, none, (0, 0)
    # ceil(margin x size) on integers: (pm x size + 999) // 1000 (equals the float ceil for every size <= 8192)
    mx = max(C("CORNERS_MIN_MARGIN_PX"), (C("CORNERS_MARGIN_X_PM") * bw + 999) // 1000)
    my = max(C("CORNERS_MIN_MARGIN_PX"), (C("CORNERS_MARGIN_Y_PM") * bh + 999) // 1000)
    return OK, (max(0, x0 - mx), max(0, y0 - my), min(W - 1, x1 + mx), min(H - 1, y1 + my)), (mx, my)


# ---------------------------------------------------------------- channels (golden/plate/channels.py)

def base_planes(rgb: NDArray[np.uint8]) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """GREY, BLUE_YELLOW and GREEN times 4 (Q2, exact): R + 2G + B, 4B - 2R - 2G, 4G - 2R - 2B."""
    r, g, b = (rgb[..., i].astype(np.int64) for i in range(3))
    return r + 2 * g + b, 4 * b - 2 * r - 2 * g, 4 * g - 2 * r - 2 * b


def sample_grid(h: int, w: int, inner: tuple[int, int, int, int], frame_px: int) -> tuple[
        tuple[slice, slice], list[tuple[slice, slice]]]:
    """The level samples' index sets (numpy slices; C loops the same rows and columns): the plate interior
    subsampled to about CORNERS_LEVEL_SAMPLES, and the ROI's frame of thickness f, likewise.
    step = max(1, floor(sqrt(area / LEVEL_SAMPLES))) = isqrt(area // LEVEL_SAMPLES) (the same integer)."""
    r0, r1, c0, c1 = inner
    n = C("CORNERS_LEVEL_SAMPLES")
    f = max(1, min(frame_px, (min(h, w) - 1) // 2))
    s_in = max(1, math.isqrt((r1 - r0 + 1) * (c1 - c0 + 1) // n))
    s_fr = max(1, math.isqrt(2 * f * (h + w) // n))
    inner_sl = (slice(r0, r1 + 1, s_in), slice(c0, min(c1 + 1, w), s_in))
    ring = [(slice(0, f, s_fr), slice(0, w, s_fr)), (slice(h - f, h, s_fr), slice(0, w, s_fr)),
            (slice(f, h - f, s_fr), slice(0, f, s_fr)), (slice(f, h - f, s_fr), slice(w - f, w, s_fr))]
    return inner_sl, ring


@dataclass
class ChannelQ:
    channel: int
    sign: int
    plate_level: int  # Q8, sign applied
    surround_level: int  # Q8
    mix: int  # Q24
    score: int  # diff (Q8) x (interior samples within half the contrast) x weight: a common scale for all

    @property
    def contrast(self) -> int:
        return self.plate_level - self.surround_level


def flat_values(grey4: NDArray[np.int64], col4: NDArray[np.int64], k: int) -> NDArray[np.int64]:
    """GREY + k x colour in Q8: (grey4 2^24 + k col4) is Q26 (int64, |.| < 2^37), rounded by a shift to Q8."""
    sh = Q_MIX + 2 - Q_LEVEL
    return ((grey4 << Q_MIX) + k * col4 + (1 << (sh - 1))) >> sh


def rank_channels(planes: tuple[NDArray[np.int64], ...], inner: tuple[int, int, int, int],
                  frame_px: int) -> list[ChannelQ] | None:
    """The candidate channels, best score first (stable: grey wins ties); None if a sample set would exceed
    CORNERS_MAX_SAMPLES (the C work area). Mirrors rank_contrast_channels; levels are exact medians of the Q2
    samples (in Q8), so plate, surround and contrast equal the float ones for GREY, BLUE_YELLOW, GREEN."""
    h, w = planes[0].shape
    inner_sl, ring_sl = sample_grid(h, w, inner, frame_px)
    ins = [p[inner_sl].ravel() for p in planes]
    rings = [np.concatenate([p[s].ravel() for s in ring_sl]) for p in planes]
    n_in, n_ring = ins[0].size, rings[0].size
    if n_in > MAX_SAMPLES or n_ring > MAX_SAMPLES or n_in == 0 or n_ring == 0:
        return None
    cands: list[tuple[int, int, NDArray[np.int64], NDArray[np.int64]]] = [
        (ch, 0, ins[ch] << (Q_LEVEL - 2), rings[ch] << (Q_LEVEL - 2)) for ch in (GREY, BLUE_YELLOW, GREEN)]
    g = ins[GREY]
    sg = int(g.sum())
    for flat, colour in ((FLAT_BY, BLUE_YELLOW), (FLAT_GREEN, GREEN)):
        x = ins[colour]
        sx, sxx, sgx = int(x.sum()), int((x * x).sum()), int((g * x).sum())
        # n^2 var and n^2 cov in Q4 (Q2 samples squared); n <= 2^13, |x| <= 1020: below 2^47
        var_n2 = n_in * sxx - sx * sx
        cov_n2 = n_in * sgx - sg * sx
        spread = C("CORNERS_MIN_COLOUR_SPREAD")
        if var_n2 < spread * spread * 16 * n_in * n_in:  # var < spread^2 levels^2, exactly
            continue
        num = -cov_n2  # k = -cov / var; |k| in [0.2, 5] tested by cross-multiplication (exact)
        if not C("CORNERS_K_MIN_PM") * var_n2 <= 1000 * abs(num) <= C("CORNERS_K_MAX_PM") * var_n2:
            continue
        # k in Q24, rounded to nearest; div_q needs |num| < 2^38: both scaled down alike when larger
        sh = max(0, abs(num).bit_length() - 37)
        k = div_q(num >> sh, var_n2 >> sh, Q_MIX, FxFlags())
        cands.append((flat, k, flat_values(g, x, k), flat_values(rings[GREY], rings[colour], k)))
    out = []
    kq = min(n_ring - 1, C("CORNERS_SURROUND_PCT") * n_ring // 100)  # = int(0.8 n) for every n (checked)
    for ch, k, inside, ring in cands:
        # medians in Q8: twice the median is exact, halved with rounding (exact for the Q2 channels)
        p = rshift_round(median2(inside.tolist()), 1)
        q = rshift_round(median2(ring.tolist()), 1)
        c = abs(p - q)
        sign = 1 if p >= q else -1
        oriented = np.sort(sign * ring)
        worst = int(oriented[kq])
        # far: farther than half the contrast from the interior median (2 |v - p| > c); all when c == 0
        n_far = int(np.count_nonzero(2 * np.abs(inside - p) > c)) if c > 0 else n_in
        weight = 1 if ch == GREY else C("CORNERS_COLOUR_WEIGHT")
        # float: max(0, sign p - worst) x (1 - far / n) x weight; times n here (n is common): exact integers
        score = max(0, sign * p - worst) * (n_in - n_far) * weight
        out.append(ChannelQ(ch, sign, sign * p, sign * q, k, score))
    out.sort(key=lambda cc: -cc.score)
    return out


def channel_plane(planes: tuple[NDArray[np.int64], ...], cc: ChannelQ) -> NDArray[np.int64]:
    """sign x channel over the ROI, rounded to integer levels half to even as the float reference's np.rint
    (exact for the Q2 channels; FLAT from Q26 = grey4 2^24 + k colour4)."""
    if cc.channel in (FLAT_BY, FLAT_GREEN):
        col = planes[BLUE_YELLOW if cc.channel == FLAT_BY else GREEN]
        v, s = cc.sign * ((planes[GREY] << Q_MIX) + cc.mix * col), Q_MIX + 2
    else:
        v, s = cc.sign * planes[cc.channel], 2
    q = v >> s
    r = v - (q << s)
    half = 1 << (s - 1)
    return q + ((r > half) | ((r == half) & (q & 1 == 1))).astype(np.int64)


# ---------------------------------------------------------------- closing (golden/plate/morph.py)

def running(img: NDArray[np.int64], k: int, axis: int, take_max: bool) -> NDArray[np.int64]:
    """Max (min) over k samples centred on each one along an axis, the border value repeated."""
    r = k // 2
    pad = [(0, 0), (0, 0)]
    pad[axis] = (r, k - 1 - r)
    a = np.pad(img, pad, mode="edge")
    win = np.lib.stride_tricks.sliding_window_view(a, k, axis=axis)
    return win.max(axis=-1) if take_max else win.min(axis=-1)


def close_plane(img: NDArray[np.int64], k: int) -> NDArray[np.int64]:
    """Grey closing with a k x k square (k odd >= 3): row max, column max, row min, column min."""
    d = running(running(img, k, 1, True), k, 0, True)
    return running(running(d, k, 1, False), k, 0, False)


def closing_size(bh: int) -> int:
    """max(3, 2 round(0.5 (frac bh - 1)) + 1), round half to even on the exact rational (3 bh - 20) / 40 for
    frac = 0.15 (equal to the float expression for every bh <= 8192)."""
    pm = C("CORNERS_CLOSING_FRAC_PM")
    return max(3, 2 * round_half_even(pm * bh - 1000, 2000) + 1)


# ---------------------------------------------------------------- line fits (golden/plate/linefit.py)

@dataclass
class FitQ:
    line: Line
    keep: list[bool]
    rms: int  # Q16

    @property
    def n_inliers(self) -> int:
        return sum(self.keep)


def fit_line_tls(xs: list[int], ys: list[int], fl: FxFlags) -> Line | None:
    """Total least squares through >= 2 Q12 points; None if they all coincide. Moments times n (exact int64:
    n <= 64 points of |coordinate| < 2^23 (Q12) make n sum x^2 < 2^58); the eigenvector of the larger
    eigenvalue from lambda = (sxx + syy) / 2 + hypot((sxx - syy) / 2, sxy), as the float reference, with its
    two expressions chosen by the sign of sxx - syy (the same choice as the larger L1 norm)."""
    n = len(xs)
    if n < 2:
        return None
    sx, sy = sum(xs), sum(ys)
    A = n * sum(x * x for x in xs) - sx * sx
    B = n * sum(y * y for y in ys) - sy * sy
    Cxy = n * sum(x * y for x, y in zip(xs, ys, strict=True)) - sx * sy
    h2, c2 = A - B, 2 * Cxy  # 2 x half, 2 x sxy (times n^2 2^16)
    if h2 == 0 and c2 == 0:
        if A + B <= 0:
            return None
        ux, uy = (1 << Q_UNIT, 0) if A >= B else (0, 1 << Q_UNIT)
    else:
        # hypot on the pair scaled into [2^29, 2^30): squares below 2^61
        m = max(abs(h2), abs(c2)).bit_length()
        s = m - 30
        hh = (-((-h2) >> s) if h2 < 0 else h2 >> s) if s > 0 else h2 << -s
        cc = (-((-c2) >> s) if c2 < 0 else c2 >> s) if s > 0 else c2 << -s
        hyp = isqrt64(hh * hh + cc * cc, fl)
        vx, vy = (hh + hyp, cc) if hh >= 0 else (cc, hyp - hh)
        uu = unit(vx, vy, fl)
        if uu is None:
            return None
        ux, uy = uu
    a, b = -uy, ux
    # c = -(a mean x + b mean y): Q30 x Q12 sums (< 2^59) over n, to Q16
    c = -div_round(a * sx + b * sy, n << _SH_DIST, fl)
    return a, b, sat32(c, fl)


def line_through_half_medians(xs: list[int], ys: list[int], fl: FxFlags) -> Line | None:
    """The line through the median points of the two halves, split along the longer extent (stable order)."""
    n = len(xs)
    if n < 2:
        return None
    along_x = max(xs) - min(xs) >= max(ys) - min(ys)
    key = xs if along_x else ys
    order = sorted(range(n), key=lambda i: key[i])  # stable, as np.argsort(kind="stable")
    half = n // 2
    lo, hi = order[:half], order[n - half:]
    ax, ay = median2([xs[i] for i in lo]), median2([ys[i] for i in lo])  # Q13
    bx, by = median2([xs[i] for i in hi]), median2([ys[i] for i in hi])
    u = unit(bx - ax, by - ay, fl)
    if u is None:
        return None
    a, b = -u[1], u[0]
    return a, b, sat32(-rshift_round(a * ax + b * ay, _SH_DIST + 1), fl)  # Q30 x Q13 -> Q16


def fit_line_trimmed(xs: list[int], ys: list[int], iterations: int, min_points: int, fl: FxFlags,
                     starts: list[Line] | None = None, start_tol: int = 1 << Q_DIST) -> FitQ | None:
    """Robust start, then `iterations` rounds of trim-and-TLS (k = CORNERS_TRIM_K_Q8 / 256 robust sigmas, at
    least the floor); None if fewer than min_points. start_tol in Q16."""
    n = len(xs)
    if n < max(2, min_points):
        return None
    line = line_through_half_medians(xs, ys, fl)
    if starts:
        cands = ([line] if line is not None else []) + starts
        support = [sum(1 for x, y in zip(xs, ys, strict=True) if abs(residual(cd, x, y)) <= start_tol) for cd in cands]
        line = cands[support.index(max(support))]
    if line is None:
        return None
    keep = [True] * n
    for _ in range(iterations):
        # |r| held in an int32 (C): clamped, which no kept point or median can reach
        r = [min(abs(residual(line, x, y)), (1 << 31) - 1) for x, y in zip(xs, ys, strict=True)]
        # sigma = 1.4826 median |r| (Q17 x Q16 -> Q16); threshold k max(sigma, floor) (Q16 x Q8 -> Q16)
        sigma = rshift_round(median2([v for v, kp in zip(r, keep, strict=True) if kp]) * C("CORNERS_MAD_SIGMA_Q16"),
                             Q_DIST + 1)
        thr = rshift_round(max(sigma, C("CORNERS_SIGMA_FLOOR_Q16")) * C("CORNERS_TRIM_K_Q8"), 8)
        new_keep = [v <= thr for v in r]
        if sum(new_keep) < min_points:
            break
        refit = fit_line_tls([x for x, k in zip(xs, new_keep, strict=True) if k],
                             [y for y, k in zip(ys, new_keep, strict=True) if k], fl)
        if refit is None:
            break
        line, keep = refit, new_keep
    # RMS: residuals Q16 squared (Q32; |r| < 2^27, 64 of them < 2^60), mean rounded, integer root -> Q16
    ss = sum(residual(line, x, y) ** 2 for x, y, k in zip(xs, ys, keep, strict=True) if k)
    return FitQ(line, keep, isqrt64(div_round(ss, sum(keep), fl), fl))


def intersect(l1: Line, l2: Line, fl: FxFlags) -> tuple[int, int] | None:
    """Intersection (Q16) of two lines; None if closer to parallel than asin(CORNERS_MIN_SIN_Q30 / 2^30).
    det in Q60 (|det| <= 2^61) is rounded to Q30 for the divisions (|det| >= 2^20 there; a plate's corner
    has |det| > 0.26 after the tilt checks: relative 4e-9); the numerators are Q46 (< 2^59), so the quotient
    is Q16; coordinates are clamped to +-CORNERS_MAX_COORD."""
    a1, b1, c1 = l1
    a2, b2, c2 = l2
    det = a1 * b2 - b1 * a2
    if abs(det) < C("CORNERS_MIN_SIN_Q30") << Q_UNIT:
        return None
    d30 = rshift_round(det, Q_UNIT)
    x = div_round(b1 * c2 - b2 * c1, d30, fl)
    y = div_round(a2 * c1 - a1 * c2, d30, fl)
    m = MAX_COORD
    return max(-m, min(m, x)), max(-m, min(m, y))


# ---------------------------------------------------------------- coarse outline (golden/plate/coarse.py)

def y_at(line: Line, x: int, fl: FxFlags) -> int:
    """y (Q16) of the line at integer x: -(a x + c) / b, the numerator in Q30 (|a x| < 2^41, |c 2^14| < 2^45:
    div_q's range); b != 0 by the callers' tilt checks (else 0 and FX_DIV_ZERO)."""
    a, b, c = line
    return div_q(-(a * x + (c << (Q_UNIT - Q_DIST))), b, Q_POS, fl)


def x_at(line: Line, y: int, fl: FxFlags) -> int:
    a, b, c = line
    return div_q(-(b * y + (c << (Q_UNIT - Q_DIST))), a, Q_POS, fl)


def subsample(pos: list[int], m: int) -> list[int]:
    """pos[round(linspace(0, n - 1, m))] for n > m: i (n - 1) / (m - 1) never has a fraction of exactly 1/2
    for odd m - 1 (64 and 24 lines), so rounding up at .5 is the same as numpy's half to even."""
    n = len(pos)
    return [pos[(2 * i * (n - 1) + (m - 1)) // (2 * (m - 1))] for i in range(m)]


def profile(img: NDArray[np.int64], vertical: bool, fixed: int, start: int, step: int, length: int) -> list[int]:
    """`length` samples along column (vertical) or row `fixed` from index `start` by `step`, indices clipped to
    the ROI (the border value repeats: no step)."""
    h, w = img.shape
    along = h if vertical else w
    idx = np.clip(start + step * np.arange(length), 0, along - 1)
    return (img[idx, fixed] if vertical else img[fixed, idx]).tolist()


def box_step(p: list[int], scale: int, hi: int, min_resp_ok: tuple[int, int], outside_ok: tuple[int, int, int]
             ) -> tuple[bool, int]:
    """Innermost split e in [scale, hi] whose two-box response R(e) = sum(p[e:e+scale]) - sum(p[e-scale:e])
    (scale x the float's difference of means, exact) is a local maximum (>= the previous, > the next),
    >= 0.6 of the largest (5 R >= 3 Rmax as BOX_REL_PM), with an outer box that looks like surround; returns
    (found and the response reaches the minimum, e). Threshold tests, all exact integer comparisons:
    min response: 1000 x 2^8 x R >= min_resp_ok[0] x scale x min_resp_ok[1] (pm, contrast Q8);
    outside: 1000 x 2^8 x S_out <= scale x (1000 surround + pm contrast) given as outside_ok."""
    pre = [0]
    for v in p[:hi + scale]:
        pre.append(pre[-1] + v)
    es = range(scale, hi + 1)
    resp = [(pre[e + scale] - pre[e]) - (pre[e] - pre[e - scale]) for e in es]
    rmax = max(resp)
    sur_q8, pm_c, con_q8 = outside_ok
    best = -1
    rel = C("CORNERS_BOX_REL_PM")
    for i, e in enumerate(es):
        r = resp[i]
        if i > 0 and r < resp[i - 1]:
            continue
        if i + 1 < len(resp) and not r > resp[i + 1]:
            continue
        if 1000 * r < rel * rmax:
            continue
        s_out = pre[e] - pre[e - scale]
        if (1000 << Q_LEVEL) * s_out > scale * (1000 * sur_q8 + pm_c * con_q8):
            continue
        best = e
    if best < 0:
        return False, 0
    r = resp[best - scale]
    return (1000 << Q_LEVEL) * r >= min_resp_ok[0] * scale * min_resp_ok[1], best


@dataclass
class CoarseLevels:
    scale: int
    min_pm: int
    contrast: int  # Q8
    surround: int  # Q8
    sur_pm: int


def coarse_splits(img: NDArray[np.int64], lines: list[int], outer: int, inner: int, vertical: bool,
                  lv: CoarseLevels) -> tuple[list[int], list[int]]:
    """Scan lines `lines` (columns if vertical) from index outer to inner: the ones with a strong split, and
    its coordinate (Q12): start + step (e - 1/2), on the half pixel, exact."""
    step = 1 if inner >= outer else -1
    start = outer - step * lv.scale
    hi = lv.scale + abs(inner - outer)
    fixed, coord = [], []
    for f in lines:
        p = profile(img, vertical, f, start, step, hi + lv.scale)
        ok, e = box_step(p, lv.scale, hi, (lv.min_pm, lv.contrast), (lv.surround, lv.sur_pm, lv.contrast))
        if ok:
            fixed.append(f << Q_PX)
            coord.append((start << Q_PX) + step * ((e << Q_PX) - ONE_PX // 2))
    return fixed, coord


def rows_between(lo: int, hi: int, skip_pm2: int, size: int, min_points: int, max_lines: int) -> list[int]:
    """Integer lines strictly between Q16 lo <= hi skipping skip_pm2 / 2000 of the extent at each end (the
    float's skip fraction as per mille, times 2 for coarse's 0.5 (1 - middle)); all lines strictly inside if
    that leaves fewer than min_points; within [0, size); at most max_lines, evenly spaced."""
    s = div_round((hi - lo) * skip_pm2, 2000, FxFlags())
    pos = list(range(ceil_pos(lo + s), floor_pos(hi - s) + 1))
    if len(pos) < min_points:
        pos = [v for v in range(ceil_pos(lo), floor_pos(hi) + 1) if lo < v << Q_POS < hi]
    pos = [v for v in pos if 0 <= v < size]
    return subsample(pos, max_lines) if len(pos) > max_lines else pos


def coarse_outline(img: NDArray[np.int64], box: tuple[int, int, int, int], lv: CoarseLevels,
                   fl: FxFlags) -> list[Line] | None:
    """Coarse top, right, bottom, left lines (ROI coordinates), or None (NO_EDGES): golden.plate.coarse."""
    h, w = img.shape
    x0, y0, x1, y1 = box
    bw = x1 - x0 + 1
    yc, xc = (y0 + y1) // 2, (x0 + x1) // 2
    minp = C("CORNERS_MIN_POINTS_LR")
    mid = C("CORNERS_COARSE_MIDDLE_PM")
    skip = round_half_even((1000 - mid) * bw, 2000)  # round(0.5 (1 - middle) bw), no ties for middle = 0.6
    cols = [v for v in range(x0 + skip, x1 - skip + 1) if 0 <= v < w]
    if len(cols) > COARSE_MAX_LINES:
        cols = subsample(cols, COARSE_MAX_LINES)
    if yc < 2 or h - 1 - yc < 2 or xc < 2 or w - 1 - xc < 2 or len(cols) < minp:
        return None
    lines: dict[str, Line] = {}
    it = C("CORNERS_COARSE_TRIM_ITERATIONS")
    min_n = C("CORNERS_COARSE_MIN_NORMAL_Q30")
    for name, outer in (("top", 0), ("bottom", h - 1)):
        c, r = coarse_splits(img, cols, outer, yc, True, lv)
        fit = fit_line_trimmed(c, r, it, minp, fl)
        if fit is None or abs(fit.line[1]) < min_n:
            return None
        lines[name] = fit.line
    scans = []
    for xb, outer in ((x0, 0), (x1, w - 1)):
        yt, yb = y_at(lines["top"], xb, fl), y_at(lines["bottom"], xb, fl)
        lo, hi = min(yt, yb), max(yt, yb)
        rows = rows_between(lo, hi, 1000 - mid, h, minp, COARSE_MAX_LINES)
        if len(rows) < minp:
            return None
        scans.append((rows, outer))
    at, bt, _ = lines["top"]
    ab, bb, _ = lines["bottom"]
    dot = at * ab + bt * bb
    ux, uy = (at + ab, bt + bb) if dot >= 0 else (at - ab, bt - bb)
    un = unit(ux, uy, fl)
    yt, yb = y_at(lines["top"], xc, fl), y_at(lines["bottom"], xc, fl)
    # tol = max(1 px, 0.1 |yb - yt|): corners_coord has corners_dist's 16 bits
    tol = max(1 << Q_DIST, div_round(abs(yb - yt) * C("CORNERS_COARSE_TOL_PM"), 1000, fl))
    for name, (rows, outer) in zip(("left", "right"), scans, strict=True):
        r, c = coarse_splits(img, rows, outer, xc, False, lv)
        starts: list[Line] = []
        if c and un is not None:
            a, b = un[1], -un[0]
            mx2, my2 = median2(c), median2(r)  # Q13
            starts.append((a, b, sat32(-rshift_round(a * mx2 + b * my2, _SH_DIST + 1), fl)))
        fit = fit_line_trimmed(c, r, it, minp, fl, starts=starts, start_tol=tol)
        if fit is None or abs(fit.line[0]) < min_n:
            return None
        lines[name] = fit.line
    return [lines["top"], lines["right"], lines["bottom"], lines["left"]]


# ---------------------------------------------------------------- fine pass (golden/plate/edges.py refine_step)

def refine_step(p: list[int], expected: int, radius: int, min_pm_c: int, level_x2: int,
                fl: FxFlags) -> tuple[bool, int]:
    """Sub-pixel border (Q12 samples from the profile start) near `expected` (Q16) within `radius` (Q16): the
    outermost local maximum of D[k] = p[k+1] - p[k-1] (twice the float's central difference) at 2 <= k <=
    len - 3 that leads into plate level (2^9 max(p[k+2], p[k+3]) >= level_x2 = 2 surround + contrast, Q8) and
    is strong: 1000 2^8 D >= min_pm_c (= 2 step_abs_pm x contrast) and 256 D >= REL_Q8 x the strongest candidate.
    Then the centroid of the positive forward differences around it, rounded to Q12 (the only rounding)."""
    n = len(p)
    lo = max(2, ceil_pos(expected - radius))
    hi = min(n - 3, floor_pos(expected + radius))
    slack = C("CORNERS_AHEAD_SLACK")
    cands: list[tuple[int, int]] = []
    for k in range(lo, hi + 1):
        d = p[k + 1] - p[k - 1]
        if not (d > p[k] - p[k - 2] and d >= p[k + 2] - p[k]):
            continue
        ahead = max(p[k + 2: min(n, k + 3 + slack)])
        if (2 << Q_LEVEL) * ahead < level_x2:
            continue
        cands.append((k, d))
    if not cands:
        return False, 0
    top = max(d for _, d in cands)
    rel = C("CORNERS_REFINE_REL_Q8")
    i = next((k for k, d in cands if (1000 << Q_LEVEL) * d >= min_pm_c and 256 * d >= rel * top), -1)
    if i < 0:
        return False, 0
    g = [p[j + 1] - p[j] for j in range(n - 1)]
    mg = n - 1
    ii = min(max(i, 1), mg - 1)
    run = []
    if g[ii - 1] > 0:
        run.append(ii - 1)
    if g[ii] > 0:
        run.append(ii)
    grow_l, grow_r = g[ii - 1] > 0, g[ii] > 0
    for s in range(1, C("CORNERS_HALF_WINDOW")):
        lk, rk = ii - 1 - s, ii + s
        grow_l = grow_l and lk >= 0 and g[lk] > 0
        grow_r = grow_r and rk <= mg - 1 and g[rk] > 0
        if grow_l:
            run.append(lk)
        if grow_r:
            run.append(rk)
    total = sum(g[j] for j in run)
    if total <= 0:
        return False, 0
    # sum g (j + 1/2) / sum g in Q12: the numerator sum g (2 j + 1) 2^11
    return True, div_round(sum(g[j] * (2 * j + 1) for j in run) << (Q_PX - 1), total, fl)


def scan_lines(side: int, line: Line, quad: list[tuple[int, int]], shape: tuple[int, int],
               fl: FxFlags) -> tuple[list[int], list[int]]:
    """The side's scan lines (columns for top/bottom, rows for the sides) between its corners, skipping the
    rounded corners, and where the line crosses them (Q16): corners.py _scan_lines."""
    a, b = _SIDE_CORNERS[side]
    horizontal = side in (TOP, BOTTOM)
    k = 0 if horizontal else 1
    lo, hi = min(quad[a][k], quad[b][k]), max(quad[a][k], quad[b][k])
    size = shape[1] if horizontal else shape[0]
    lo, hi = max(lo, -ONE_POS), min(hi, size << Q_POS)
    skip_pm = C("CORNERS_SKIP_TB_PM") if horizontal else C("CORNERS_SKIP_LR_PM")
    need = C("CORNERS_MIN_POINTS_TB") if horizontal else C("CORNERS_MIN_POINTS_LR")
    pos = rows_between(lo, hi, 2 * skip_pm, size, need, MAX_LINES) if hi >= lo else []
    return pos, [(y_at(line, v, fl) if horizontal else x_at(line, v, fl)) for v in pos]


def scan_side(img: NDArray[np.int64], side: int, pos: list[int], expected: list[int], band: int,
              min_pm_c: int, level_x2: int, fl: FxFlags) -> tuple[list[int], list[int]]:
    """Border points (x, y) in Q12 of one side: each scan line's profile from outside inwards around the
    expected crossing, start = rint(expected) - inw (ceil(band) + 3) (rint half to even, as the float)."""
    inw = 1 if side in (TOP, LEFT) else -1
    vertical = side in (TOP, BOTTOM)
    half = ceil_pos(band) + 3
    xs, ys = [], []
    for f, e in zip(pos, expected, strict=True):
        start = round_half_even(e, ONE_POS) - inw * half
        p = profile(img, vertical, f, start, inw, 2 * half + 1)
        ok, at = refine_step(p, (e - (start << Q_POS)) * inw, band, min_pm_c, level_x2, fl)
        if ok:
            c = (start << Q_PX) + inw * at
            fq = f << Q_PX
            xs.append(fq if vertical else c)
            ys.append(c if vertical else fq)
    return xs, ys


# ---------------------------------------------------------------- quad (corners.py steps 5)

def tilts_ok(lines: list[Line]) -> bool:
    tb, lr = C("CORNERS_COS_TILT_TB_Q30"), C("CORNERS_COS_TILT_LR_Q30")
    return (abs(lines[TOP][1]) >= tb and abs(lines[BOTTOM][1]) >= tb
            and abs(lines[LEFT][0]) >= lr and abs(lines[RIGHT][0]) >= lr)


def make_quad(lines: list[Line], fl: FxFlags) -> list[tuple[int, int]] | None:
    pts = [intersect(lines[TOP], lines[LEFT], fl), intersect(lines[TOP], lines[RIGHT], fl),
           intersect(lines[BOTTOM], lines[RIGHT], fl), intersect(lines[BOTTOM], lines[LEFT], fl)]
    if any(q is None for q in pts):
        return None
    return pts  # type: ignore[return-value]


def side_lengths(c: list[tuple[int, int]], fl: FxFlags) -> list[int]:
    """|TL->TR|, |TR->BR|, |BR->BL|, |BL->TL| in Q16 (floor): coordinates within +-2^29 keep the squares < 2^62."""
    out = []
    for i in range(4):
        dx, dy = c[(i + 1) % 4][0] - c[i][0], c[(i + 1) % 4][1] - c[i][1]
        out.append(isqrt64(dx * dx + dy * dy, fl))
    return out


def converge_ok(u: tuple[int, int], v: tuple[int, int], cos_q30: int, fl: FxFlags) -> bool:
    """angle(u, v) <= limit: the unit vectors' dot product (Q60) >= cos(limit) (Q30 << 30)."""
    uu, vv = unit(*u, fl), unit(*v, fl)
    if uu is None or vv is None:
        return False
    return uu[0] * vv[0] + uu[1] * vv[1] >= cos_q30 << Q_UNIT


def check_quad(c: list[tuple[int, int]], rms: list[int], region: tuple[int, int, int, int], W: int, H: int,
               fl: FxFlags) -> int:
    """corners.py _check_quad on Q16 frame corners; every comparison exact on integers except the angle limit
    (unit vectors to 2^-29)."""
    e = [(c[(i + 1) % 4][0] - c[i][0], c[(i + 1) % 4][1] - c[i][1]) for i in range(4)]
    for i in range(4):
        nx = e[(i + 1) % 4]
        if not e[i][0] * nx[1] - e[i][1] * nx[0] > 0:  # |e| < 2^30.5: products < 2^61
            return DEGENERATE_QUAD
    ln = side_lengths(c, fl)
    w2, h2 = ln[0] + ln[2], ln[1] + ln[3]  # twice the mean width and height, Q16
    if not (C("CORNERS_MIN_ASPECT_Q8") * h2 <= 256 * w2 <= C("CORNERS_MAX_ASPECT_Q8") * h2):
        return DEGENERATE_QUAD
    if w2 < 2 * C("CORNERS_MIN_BOX_W") << Q_POS or h2 < 2 * C("CORNERS_MIN_BOX_H") << Q_POS:
        return TOO_SMALL
    # rms > max_rms + frac x height: 2000 rms > 2000 max_rms + frac_pm h2 (all 16 fractional bits)
    if 2000 * max(rms) > 2000 * C("CORNERS_MAX_RMS_Q16") + C("CORNERS_MAX_RMS_FRAC_PM") * h2:
        return BAD_FIT
    neg = [(-e[2][0], -e[2][1]), (-e[3][0], -e[3][1])]
    if (not converge_ok(e[0], neg[0], C("CORNERS_COS_CONVERGENCE_TB_Q30"), fl)
            or not converge_ok(e[1], neg[1], C("CORNERS_COS_CONVERGENCE_LR_Q30"), fl)):
        return BAD_FIT
    x0, y0, x1, y1 = region
    if any(px < x0 << Q_POS or px > x1 << Q_POS or py < y0 << Q_POS or py > y1 << Q_POS for px, py in c):
        return BAD_FIT
    half = ONE_POS // 2
    if any(px < -half or py < -half or px > (W << Q_POS) - half or py > (H << Q_POS) - half for px, py in c):
        return OUT_OF_IMAGE
    return OK


def quality(res: CornersQ, c: list[tuple[int, int]], contrast: int, fl: FxFlags) -> int:
    """share^(1/4) x straightness x contrast term, Q16 (the float's formula; roots by isqrt, so about 1e-4)."""
    one = 1 << Q_QUALITY
    sh = [min(one, div_q(res.inliers[i], max(res.scanned[i], 1), Q_QUALITY, fl)) for i in range(4)]
    r4 = isqrt64(isqrt64(sh[0] * sh[1], fl) * isqrt64(sh[2] * sh[3], fl), fl)  # (Q32 roots: Q16)^2 -> Q16
    ln = side_lengths(c, fl)
    # t = rms / (0.3 + 0.02 h), h = (l1 + l3) / 2; the denominator in Q16
    den = C("CORNERS_STRAIGHT_BASE_Q16") + div_round(C("CORNERS_STRAIGHT_FRAC_PM") * (ln[1] + ln[3]), 2000, fl)
    t = div_q(max(res.rms), den, Q_QUALITY, fl)
    straight = div_q(1 << 32, (1 << 32) + t * t, Q_QUALITY, fl)
    con = min(one, div_q(contrast, 4 * C("CORNERS_MIN_CONTRAST"), Q_QUALITY, fl))
    return rshift_round(rshift_round(r4 * straight, Q_QUALITY) * con, Q_QUALITY)


# ---------------------------------------------------------------- the extraction (corners.py)

@dataclass(frozen=True)
class _Geometry:
    box: tuple[int, int, int, int]  # candidate box in ROI coordinates (clipped to the frame)
    origin: tuple[int, int, int, int]  # ROI in the frame, inclusive
    margin: tuple[int, int]
    size: tuple[int, int]  # frame W, H


def flat_pass(planes: tuple[NDArray[np.int64], ...], flat: ChannelQ, closing: int, lines: list[Line],
              fits: list[FitQ], shape: tuple[int, int], fl: FxFlags) -> None:
    """Step 4a: one more fine pass in a FLAT channel within CORNERS_FLAT_BAND of the lines (rim lines are at
    the plate's level there); a side takes the new line if enough scan lines give inliers, it moves the side's
    ends at most the band and it is not more ragged than the colour channel's (plus the slack). In place."""
    quad = make_quad(lines, fl)
    if quad is None:
        return
    fimg = close_plane(channel_plane(planes, flat), closing)
    band = C("CORNERS_FLAT_BAND_Q16")
    scans = [scan_lines(side, lines[side], quad, shape, fl) for side in (TOP, RIGHT, BOTTOM, LEFT)]
    for side, (pos, exp) in enumerate(scans):
        xs, ys = scan_side(fimg, side, pos, exp, band, 2 * C("CORNERS_STEP_ABS_PM") * flat.contrast,
                           2 * flat.surround_level + flat.contrast, fl)
        need = C("CORNERS_MIN_POINTS_TB") if side in (TOP, BOTTOM) else C("CORNERS_MIN_POINTS_LR")
        f = fit_line_trimmed(xs, ys, C("CORNERS_TRIM_ITERATIONS"), need, fl)
        if f is None or 1000 * f.n_inliers < C("CORNERS_FLAT_MIN_SHARE_PM") * len(pos):
            continue
        # how far the new line is from the side's two corners: Q30 x Q16 (< 2^59) -> Q16
        a, b, c = f.line
        moved = max(abs(rshift_round(a * px + b * py, Q_UNIT) + c) for px, py in (quad[i] for i in _SIDE_CORNERS[side]))
        if moved <= band and f.rms <= fits[side].rms + C("CORNERS_FLAT_RMS_SLACK_Q16"):
            fits[side], lines[side] = f, f.line


def colour_band_side(rgb: NDArray[np.uint8], rows: list[int], border_x: list[int], outward: int, h2: int,
                     fl: FxFlags) -> FitQ | None:
    """golden.plate.band.colour_band_side: a new side line at the outer edge of a run of strongly coloured
    pixels (|B - (R + G) / 2|, as |2B - R - G| in Q1, exact) next to the side, or None. border_x: the side's
    crossings of its scan rows (Q16); h2: twice the plate height (Q16). Thresholds as exact integers: the
    90th percentile (linear, as numpy's) times 100, P100; thr400 = max(400 MIN_COLOUR, P100) is 400 x thr."""
    minp = C("CORNERS_MIN_POINTS_LR")
    n = len(rows)
    if n < minp:
        return None
    r, g, b = (rgb[..., i].astype(np.int64) for i in range(3))
    col2 = np.abs(2 * b - r - g)
    den = 2000 << Q_POS  # plate_h = h2 / 2^17; a per-mille share of it: pm h2 / (2000 2^16)
    length = max(4, -(-C("CORNERS_EUBAND_MAX_RUN_PM") * h2 // den) + 3)
    starts = [round_half_even(x, ONE_POS) - outward for x in border_x]  # one sample inside the side
    profs = [profile(col2, False, row, st, outward, length) for row, st in zip(rows, starts, strict=True)]
    v = sorted(x for pr in profs for x in pr[1:4])
    pct = C("CORNERS_EUBAND_PERCENTILE")
    lo, rem = divmod((len(v) - 1) * pct, 100)
    p100 = 100 * v[lo] + (rem * (v[lo + 1] - v[lo]) if rem else 0)
    thr400 = max(400 * C("CORNERS_EUBAND_MIN_COLOUR"), p100)
    keep_rows, outers = [], []
    for row, st, pr in zip(rows, starts, profs, strict=True):
        strong = [200 * x >= thr400 for x in pr]  # col2 / 2 >= thr
        first = next((i for i in range(4) if strong[i]), -1)
        if first < 0:
            continue
        end = next((i for i in range(first + 1, length) if not strong[i]), length)
        run = end - first
        if (run * den >= C("CORNERS_EUBAND_MIN_RUN_PM") * h2 and run * den <= C("CORNERS_EUBAND_MAX_RUN_PM") * h2
                and end < length - 1):
            keep_rows.append(row)
            outers.append(st + outward * end)
    m = len(keep_rows)
    if m < minp or 1000 * m < C("CORNERS_EUBAND_MIN_SHARE_PM") * n:
        return None
    half = C("CORNERS_EUBAND_HALF")
    xs, ys = [], []
    for row, outer in zip(keep_rows, outers, strict=True):
        st = outer + outward * half
        p = profile(col2, False, row, st, -outward, 2 * half + 1)
        # min strength 0.25 thr on d = D / 4 (col2): 400 D >= thr400, i.e. 1000 2^8 D >= 640 thr400; no plate
        # level to reach
        ok, at = refine_step(p, half << Q_POS, (half - 1) << Q_POS, (1000 << Q_LEVEL) // 400 * thr400, -(1 << 62), fl)
        if ok:
            xs.append((st << Q_PX) - outward * at)
            ys.append(row << Q_PX)
    return fit_line_trimmed(xs, ys, C("CORNERS_EUBAND_TRIM_ITERATIONS"), minp, fl)


def fit_in_channel(rgb: NDArray[np.uint8], planes: tuple[NDArray[np.int64], ...], g: _Geometry, cc: ChannelQ,
                   fl: FxFlags, flat: ChannelQ | None = None) -> CornersQ:
    """Steps 3-5 in one channel (corners.py _fit_in_channel); `flat`: the FLAT channel of step 4a, if any."""
    bx0, by0, bx1, by1 = g.box
    rx0, ry0, _, _ = g.origin
    bh = by1 - by0 + 1
    res = CornersQ(LOW_CONTRAST, channel=cc.channel, contrast=cc.contrast)
    if cc.contrast < C("CORNERS_MIN_CONTRAST"):
        return res
    closing = closing_size(bh)
    plate = close_plane(channel_plane(planes, cc), closing)
    shape = plate.shape
    # coarse: scale = max(2, round(0.2 bh)) (no ties for 0.2); thresholds as exact cross-multiplications
    lv = CoarseLevels(max(2, round_half_even(C("CORNERS_BOX_FRAC_PM") * bh, 1000)), C("CORNERS_MIN_BOX_STEP_PM"),
                      cc.contrast, cc.surround_level, C("CORNERS_SURROUND_FRAC_PM"))
    lines = coarse_outline(plate, g.box, lv, fl)
    if lines is None:
        res.status = NO_EDGES
        return res
    if not tilts_ok(lines):
        res.status = BAD_FIT
        return res

    # 4. one fine pass (CornerParams.fine_passes = 1, so it is the last: CORNERS_TRIM_ITERATIONS rounds)
    quad = make_quad(lines, fl)
    if quad is None:
        res.status = DEGENERATE_QUAD
        return res
    ln = side_lengths(quad, fl)
    # band = max(2 px, 0.1 x mean of the left and right side lengths), Q16
    band = max(C("CORNERS_BAND_PX_Q16"), div_round((ln[3] + ln[1]) * C("CORNERS_BAND_FRAC_PM"), 2000, fl))
    min_pm_c = 2 * C("CORNERS_STEP_ABS_PM") * cc.contrast
    level_x2 = 2 * cc.surround_level + cc.contrast
    fits: list[FitQ | None] = []
    for side in (TOP, RIGHT, BOTTOM, LEFT):
        pos, exp = scan_lines(side, lines[side], quad, shape, fl)
        xs, ys = scan_side(plate, side, pos, exp, band, min_pm_c, level_x2, fl)
        res.scanned[side], res.points[side] = len(pos), len(xs)
        need = C("CORNERS_MIN_POINTS_TB") if side in (TOP, BOTTOM) else C("CORNERS_MIN_POINTS_LR")
        fits.append(fit_line_trimmed(xs, ys, C("CORNERS_TRIM_ITERATIONS"), need, fl))
    if any(f is None for f in fits):
        res.status = NO_EDGES
        return res
    lines = [f.line for f in fits]  # type: ignore[union-attr]
    if not tilts_ok(lines):
        res.status = BAD_FIT
        return res
    done: list[FitQ] = [f for f in fits if f is not None]
    if flat is not None:
        flat_pass(planes, flat, closing, lines, done, shape, fl)
    # 4b. a coloured strip along a side of a white plate (the EU band) belongs to the plate
    if cc.channel == GREY:
        quad = make_quad(lines, fl)
        if quad is not None:
            ln = side_lengths(quad, fl)
            for side, outward in ((LEFT, -1), (RIGHT, 1)):
                rows, xs = scan_lines(side, lines[side], quad, shape, fl)
                moved = colour_band_side(rgb, rows, xs, outward, ln[1] + ln[3], fl)
                if moved is not None:
                    done[side], lines[side] = moved, moved.line

    # 5. the quad
    res.inliers = [f.n_inliers for f in done]
    res.rms = [f.rms for f in done]
    quad = make_quad(lines, fl)
    if quad is None:
        res.status = DEGENERATE_QUAD
        return res
    corners = [(x + (rx0 << Q_POS), y + (ry0 << Q_POS)) for x, y in quad]
    sx, sy = sum(x for x, _ in corners), sum(y for _, y in corners)  # 4 x centre, Q16 (< 2^32)
    out = []
    for a, b, c in lines:
        # to frame coordinates: c - (a rx0 + b ry0), Q30 x px -> Q16
        ci = c - rshift_round(a * rx0 + b * ry0, Q_UNIT - Q_DIST)
        # positive inside: 4 x the value at the centre, (Q46 < 2^63) -> Q16
        if rshift_round(a * sx + b * sy, Q_UNIT) + 4 * ci < 0:
            a, b, ci = -a, -b, -ci
        out += [a, b, sat32(ci, fl)]
    res.lines = out
    res.corners = [v for xy in corners for v in xy]
    mx, my = g.margin
    ox0, oy0, ox1, oy1 = g.origin
    W, H = g.size
    res.status = check_quad(corners, res.rms, (ox0 - mx, oy0 - my, ox1 + mx, oy1 + my), W, H, fl)
    if res.status in (OK, OUT_OF_IMAGE):
        res.quality = quality(res, corners, cc.contrast, fl)
    return res


def extract(rgb: NDArray[np.uint8], x0: int, y0: int, box: tuple[int, int, int, int], W: int, H: int) -> CornersQ:
    """pfcw_corners_extract: corners of the plate near `box` (frame coordinates, inclusive) from the ROI pixels
    `rgb` ((h, w, 3) uint8) whose top-left pixel is frame (x0, y0) in a W x H frame. The ROI must be
    roi(box, W, H) (else BAD_INPUT)."""
    st, (rx0, ry0, rx1, ry1), (mx, my) = roi(box, W, H)
    if st != OK:
        return CornersQ(st)
    h, w = rgb.shape[:2] if rgb.ndim == 3 else (0, 0)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or (x0, y0, x0 + w - 1, y0 + h - 1) != (rx0, ry0, rx1, ry1):
        return CornersQ(BAD_INPUT)
    if w > MAX_ROI_W or h > MAX_ROI_H or w * h > MAX_ROI_PIXELS:
        return CornersQ(TOO_LARGE)
    bx0, by0 = max(box[0], 0) - rx0, max(box[1], 0) - ry0
    bx1, by1 = min(box[2], W - 1) - rx0, min(box[3], H - 1) - ry0
    bw, bh = bx1 - bx0 + 1, by1 - by0 + 1
    yc, xc = (by0 + by1) // 2, (bx0 + bx1) // 2
    inner = (yc - bh // 8, yc + bh // 8, xc - bw // 5, xc + bw // 5)
    planes = base_planes(rgb)
    chans = rank_channels(planes, inner, max(1, min(mx, my) // 2))
    if chans is None:
        return CornersQ(TOO_LARGE)
    geom = _Geometry((bx0, by0, bx1, by1), (rx0, ry0, rx1, ry1), (mx, my), (W, H))
    fl = FxFlags()
    first: CornersQ | None = None
    for i, cc in enumerate(chans[:C("CORNERS_CHANNEL_TRIES")]):
        if first is not None and 2 * cc.score < chans[0].score:
            break
        # the first FLAT channel in rank order other than this one, with contrast and a moderate mix
        flat = next((f for j, f in enumerate(chans) if f.channel in (FLAT_BY, FLAT_GREEN) and j != i
                     and f.contrast >= C("CORNERS_FLAT_MIN_CONTRAST")
                     and abs(f.mix) <= C("CORNERS_FLAT_MAX_MIX_Q24")), None)
        res = fit_in_channel(rgb, planes, geom, cc, fl, flat)
        if res.status in (OK, OUT_OF_IMAGE):
            res.fx_flags = fl.bits
            return res
        first = first or res
    assert first is not None
    first.fx_flags = fl.bits
    return first


def extract_from_frame(frame: NDArray[np.uint8], box: tuple[int, int, int, int]) -> CornersQ:
    """Cut roi(box) from an (H, W, 3) frame and run extract on it (what the DSP sees over the link)."""
    H, W = frame.shape[:2]
    st, (rx0, ry0, rx1, ry1), _ = roi(box, W, H)
    if st != OK:
        return CornersQ(st)
    return extract(frame[ry0:ry1 + 1, rx0:rx1 + 1], rx0, ry0, box, W, H)

"""Plate type in fixed point, the bit-true twin of firmware/src/classify.c (same names without pfcw_classify_).

The float reference is golden/plate/classify.py (classify_plate) with golden/plate/colour.py; the steps are the
same, each made exact or stated:
 1. sample points: the grid fractions are rationals (u = a / DU, v = b / DV with integer a, b), so a point of
    the bilinear quad (Q16 corners) or of the box is an exact rational, rounded to a pixel half to even (numpy's
    rint); points outside the ROI are skipped (golden: outside the frame; the ROI holds the plate).
 2. pixel classes: the hue-band tests compare h c against bound c in integers (exact, as golden's float);
    background by the doubled weights 3 / 2 (exact); the character class as golden; the character colour's
    squared distance to a type's colour is the exact rational D / n^2 (D = sum_k (S_k - n c_k)^2).
 3. ln(aspect) (classify_log, Q24) as ln(width) - ln(height), lengths kept as (mantissa, shift): the box's
    sides, the quad's mean sides (isqrt64) or, with a camera, rectangle_aspect, whose triple products of rays
    with a common z are triangle areas in the image (exact integers, see rect_log_aspect); ln by
    2 atanh((m - 1) / (m + 1)) in Q30.
 4. E_i = 0.5 (ln(a / a_i) / sigma)^2 + d_i^2 / (4 sigma_c^2) (Q24), so score_i = exp(-E_i);
    posterior = 1 / sum_i exp(-(E_i - E_min)) and sqrt(la) = exp(-A / 2), exp by ln 2 reduction and Taylor.
Ties (equal E): the smaller aspect term, then the later key in sorted order (golden's max over (score, la, key)).
Limits: the camera has no distortion (pfcw_pose_camera_t; golden undistorts first if its camera has some); when
every score underflows float64 golden's posterior is 1 / n, here the differences still decide.

plates_yaml() renders golden/formats/dsp/plates.yaml from golden/plates.py's PLATES (python -m
golden.fixed.classify_q writes it; tests/test_fw_classify.py checks it is current).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from golden.fixed.fxmath import FxFlags, div_q, div_round, isqrt64, mul_q, rshift_round, sat32
from golden.formats import TABLE

PLATES_YAML = Path(__file__).resolve().parents[1] / "formats" / "dsp" / "plates.yaml"


def _sym(key: str) -> str:
    return key.replace("-", "_").lower()


def plates_yaml() -> str:
    """The plate-type fragment of the formats table, from golden.plates.PLATES: the key enum in sorted key order
    (the tie-break: the later key wins, as golden's max over (score, la, key)), the region enum and per type its
    size in pose_plate (Q24 m, rounded), ln aspect (classify_log, from the float sizes: equal aspects stay
    equal), colours, colour class (classify_pixel) and region."""
    import math

    from golden.plate.colour import PLATE_CLASS
    from golden.plates import PLATES

    q = 24  # pose_plate frac bits; the test checks it against TABLE.q("pose_plate")
    keys = sorted(PLATES)
    regions = ["generic", *sorted({p.region for p in PLATES.values()})]
    out = ["# plates: the plate-type table for the firmware, GENERATED from golden/plates.py PLATES by",
           "# `python -m golden.fixed.classify_q` (tests/test_fw_classify.py checks it is current). Do not edit.",
           "enums:", "  - name: plates_key",
           '    meaning: "plate type (golden.plates.PLATES key), in sorted key order"', "    values:"]
    out += [f'      - {{name: {_sym(k)}, value: {i}, meaning: "{k}: {PLATES[k].name}"}}' for i, k in enumerate(keys)]
    out += ["  - name: plates_region", '    meaning: "region a plate type belongs to; generic: every region"',
            "    values:"]
    out += [f'      - {{name: {r}, value: {i}, meaning: "{r}"}}' for i, r in enumerate(regions)]
    out += ["dsp_constants:", f'  - {{name: plates_count, value: {len(keys)}, meaning: "plate types in the table"}}']
    for k in keys:
        p, s = PLATES[k], _sym(k)
        rows = [("width_q24", round(p.width_m * (1 << q)), "width, pose_plate (Q24 m)"),
                ("height_q24", round(p.height_m * (1 << q)), "height, pose_plate (Q24 m)"),
                ("log_aspect_q24", round(math.log(p.width_m / p.height_m) * (1 << q)),
                 "ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal)"),
                ("tolerance_q24", round(p.size_tolerance_m * (1 << q)), "size tolerance, pose_plate (Q24 m)"),
                ("bg_r", p.background_rgb[0], "background R"), ("bg_g", p.background_rgb[1], "background G"),
                ("bg_b", p.background_rgb[2], "background B"), ("char_r", p.character_rgb[0], "character R"),
                ("char_g", p.character_rgb[1], "character G"), ("char_b", p.character_rgb[2], "character B"),
                ("colour", int(PLATE_CLASS[p.colour_class]), f"background class ({p.colour_class}, classify_pixel)"),
                ("region", regions.index(p.region), f"region ({p.region}, plates_region)"),
                ("rows", p.rows, "character rows"), ("characters", p.characters, "characters")]
        out += [f'  - {{name: plates_{s}_{n}, value: {v}, meaning: "{k}: {m}"}}' for n, v, m in rows]
    return "\n".join(out) + "\n"




# ---------------------------------------------------------------- the table's numbers

C = TABLE.const
_ST = TABLE.enum("classify_status")
OK = _ST.value("ok")
BAD_INPUT = _ST.value("bad_input")
OUT_OF_IMAGE = _ST.value("out_of_image")
DEGENERATE = _ST.value("degenerate")
NO_CANDIDATE = _ST.value("no_candidate")

_PX = TABLE.enum("classify_pixel")
OTHER, BLUE, YELLOW, GREEN, WHITE, DARK = (_PX.value(n) for n in ("other", "blue", "yellow", "green", "white", "dark"))
GENERIC = TABLE.enum("plates_region").value("generic")

Q_CONF = TABLE.q("classify_conf").frac_bits
Q_LOG = TABLE.q("classify_log").frac_bits
Q_EXP = TABLE.q("classify_exp").frac_bits
Q_POS = TABLE.q("corners_coord").frac_bits  # the corners pfcw_corners_extract gives
Q_CAM = TABLE.q("pose_cam").frac_bits
Q_PLATE = TABLE.q("pose_plate").frac_bits
assert Q_POS == Q_CAM and Q_EXP >= Q_LOG + 1
ONE_CONF, ONE_EXP = 1 << Q_CONF, 1 << Q_EXP

GRID_U, GRID_V = C("classify_grid_u"), C("classify_grid_v")
DU, DV = (GRID_U - 1) * 1000, (GRID_V - 1) * 1000  # u = a / DU, v = b / DV: the grid fractions as rationals
GRID_A = [C("classify_u_lo_pm") * (GRID_U - 1) + (C("classify_u_hi_pm") - C("classify_u_lo_pm")) * i
          for i in range(GRID_U)]
GRID_B = [C("classify_v_lo_pm") * (GRID_V - 1) + (C("classify_v_hi_pm") - C("classify_v_lo_pm")) * j
          for j in range(GRID_V)]
MAX_SAMPLES = GRID_U * GRID_V

DARK_MAX, WHITE_MIN = C("classify_dark_max"), C("classify_white_min")
WHITE_CHROMA, WHITE_REL_INV = C("classify_white_chroma"), C("classify_white_rel_inv")
BANDS = [(YELLOW, C("classify_yellow_lo_deg"), C("classify_yellow_hi_deg")),
         (GREEN, C("classify_green_lo_deg"), C("classify_green_hi_deg")),
         (BLUE, C("classify_blue_lo_deg"), C("classify_blue_hi_deg"))]
VOTE_ORDER = (BLUE, YELLOW, GREEN, WHITE)  # golden's PLATE_CLASS order: the first of equal votes wins
CHAR_ORDER = (BLUE, YELLOW, GREEN, WHITE, DARK)
W_COLOURED, W_WHITE = C("classify_coloured_weight_x2"), C("classify_white_weight_x2")
SHARE_FULL_PM = C("classify_share_full_pm")
SIGMA_QUAD_PM, SIGMA_CAMERA_PM, SIGMA_BOX_PM = (C("classify_sigma_quad_pm"), C("classify_sigma_camera_pm"),
                                                C("classify_sigma_box_pm"))
CHAR_SIGMA = C("classify_char_sigma")
LN2_Q30 = C("classify_ln2_q30")
assert Q_EXP == 30
LN_TERMS, EXP_TERMS = C("classify_ln_terms"), C("classify_exp_terms")
MAX_LOG = C("classify_max_log_q24")
RAY_LIMIT = 1 << C("classify_ray_max_bits")
MAX_COORD = C("CORNERS_MAX_COORD")
MAX_BOX_PX = MAX_COORD >> Q_POS
MAX_ROI_W, MAX_ROI_H = C("CORNERS_MAX_ROI_W"), C("CORNERS_MAX_ROI_H")
MAX_FOCAL = C("pose_max_focal_px") << Q_CAM

RESULT = TABLE.message("classify_result")


@dataclass(frozen=True)
class PlateQ:
    index: int  # plates_key
    key: str
    width: int  # pose_plate (Q24 m)
    height: int
    log_aspect: int  # classify_log (Q24)
    char_rgb: tuple[int, int, int]
    colour: int  # classify_pixel
    region: int  # plates_region


@cache
def plates_q() -> list[PlateQ]:
    """The plate types of plates.yaml in plates_key order (read when first used, so that the generator runs
    before the fragment exists)."""
    out = []
    for v in TABLE.enum("plates_key").values:
        s = f"plates_{v.name}_"
        out.append(PlateQ(v.value, v.meaning.split(":")[0], C(s + "width_q24"), C(s + "height_q24"),
                          C(s + "log_aspect_q24"),
                          (C(s + "char_r"), C(s + "char_g"), C(s + "char_b")), C(s + "colour"), C(s + "region")))
    assert [p.index for p in out] == list(range(C("plates_count")))
    return out


@dataclass
class ClassifyQ:
    """pfcw_classify_result_t (message classify_result): every field int32, in this order."""

    status: int
    plate: int = 0
    confidence: int = 0
    samples: int = 0
    background: int = 0
    bg_count: int = 0
    character: int = 0
    char_count: int = 0
    log_aspect: int = 0
    candidates: int = 0
    posterior: int = 0
    fx_flags: int = 0
    key: str = field(default="", compare=False)

    def words(self) -> list[int]:
        return [getattr(self, f.name) for f in RESULT.fields]

    def to_bytes(self) -> bytes:
        return np.asarray(self.words(), dtype="<i4").tobytes()


# ---------------------------------------------------------------- small integer helpers (module-local)

def round_half_even(num: int, den: int) -> int:
    """num / den rounded to nearest, ties to even (numpy's rint, which golden's sampling uses), den > 0.
    C: floor division fixed up from C's truncation, |num| < 2^57 and den < 2^44 by the callers' formats."""
    q, r = divmod(num, den)
    if 2 * r > den or (2 * r == den and q & 1):
        q += 1
    return q


def ln_q(x: int, s: int, fl: FxFlags) -> int:
    """ln(x / 2^s) in classify_log (Q24) for 0 < x < 2^63: x = m 2^p with m in [1, 2) (Q30, rounded; a
    mantissa rounded up to 2 is renormalised), ln m = 2 atanh(z), z = (m - 1) / (m + 1) in [0, 1/3] (Q30,
    div_q), the odd series to z^(2 LN_TERMS - 1) by Horner in Q30 (each coefficient 1 / (2k + 1) rounded),
    plus (p - s) ln 2 (Q30, int64), rounded to Q24 and saturated (|p - s| <= 126: |ln| < 88, inside int32)."""
    p = x.bit_length() - 1
    m = rshift_round(x, p - 30) if p >= 30 else x << (30 - p)
    if m == 1 << 31:
        m, p = m >> 1, p + 1
    z = div_q(m - ONE_EXP, m + ONE_EXP, Q_EXP, fl)
    z2 = mul_q(z, z, Q_EXP, fl)
    acc = 0
    for k in reversed(range(LN_TERMS)):
        acc = div_round(ONE_EXP, 2 * k + 1, fl) + mul_q(acc, z2, Q_EXP, fl)
    lnm = 2 * mul_q(z, acc, Q_EXP, fl)
    return sat32(rshift_round((p - s) * LN2_Q30 + lnm, Q_EXP - Q_LOG), fl)


def exp_neg(x: int, s: int) -> int:
    """exp(-x / 2^s) in classify_exp (Q30) for 0 <= x (int64, s <= 30): x = k ln 2 + r (k = floor, r in
    [0, ln 2) Q30, exact), exp(-r) by Horner e = 1 - r e / n for n = EXP_TERMS..1 (div_round, Q30),
    then 2^-k by rshift_round (0 once k > 62)."""
    x30 = x << (Q_EXP - s)
    k = x30 // LN2_Q30
    if k > 62:
        return 0
    r = x30 - k * LN2_Q30
    e = ONE_EXP
    fl = FxFlags()  # r, e <= 2^30 and n > 0: no flag can rise
    for n in range(EXP_TERMS, 0, -1):
        e = ONE_EXP - div_round(r * e, n << Q_EXP, fl)
    return rshift_round(e, k)


def _norm_shift(mx: int) -> int:
    """Right shift that brings a magnitude below 2^30 (0 if it already is)."""
    return max(0, mx.bit_length() - 30)


def log_len(v: tuple[int, int, int], fl: FxFlags) -> int | None:
    """ln |v| (Q24) of an int64 3-vector (None for the zero vector): the components shifted right (rounded) by
    s until the largest is below 2^30, so the sum of squares (< 3 2^60) fits int64, then ln(sum 2^2s) / 2."""
    s = _norm_shift(max(abs(c) for c in v))
    if s == 0 and not any(v):
        return None
    w = [rshift_round(c, s) for c in v]
    return rshift_round(ln_q(sum(c * c for c in w), -2 * s, fl), 1)


# ---------------------------------------------------------------- pixel classes

def pixel_class(r: int, g: int, b: int) -> int:
    """classify_pixel of one pixel: golden.plate.colour.classify_pixels in integers. Low chroma is
    c < max(WHITE_CHROMA, max / WHITE_REL_INV), i.e. c < WHITE_CHROMA or WHITE_REL_INV c < max (exact); the
    hue test is lo c <= h c < hi c with h c = sector base c + 60 (difference), 360 c added below 0 (exact)."""
    mx, mn = max(r, g, b), min(r, g, b)
    c = mx - mn
    if mx < DARK_MAX:
        return DARK
    if c < WHITE_CHROMA or c * WHITE_REL_INV < mx:
        return WHITE if mx >= WHITE_MIN else OTHER
    if mx == r:
        hc = 60 * (g - b)
        if hc < 0:
            hc += 360 * c
    elif mx == g:
        hc = 120 * c + 60 * (b - r)
    else:
        hc = 240 * c + 60 * (r - g)
    for cls, lo, hi in BANDS:
        if lo * c <= hc < hi * c:
            return cls
    return OTHER


def pixel_classes(rgb: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """pixel_class of every (..., 3) pixel, vectorised in int32 (every value below 2^17: exact)."""
    p = rgb.astype(np.int32)
    r, g, b = p[..., 0], p[..., 1], p[..., 2]
    mx, mn = p.max(axis=-1), p.min(axis=-1)
    c = mx - mn
    hc = np.where(mx == r, 60 * (g - b), np.where(mx == g, 120 * c + 60 * (b - r), 240 * c + 60 * (r - g)))
    hc = np.where(hc < 0, hc + 360 * c, hc)
    out = np.full(rgb.shape[:-1], OTHER, np.uint8)
    for cls, lo, hi in reversed(BANDS):
        out[(lo * c <= hc) & (hc < hi * c)] = cls
    low = (c < WHITE_CHROMA) | (c * WHITE_REL_INV < mx)
    out[low] = OTHER
    out[low & (mx >= WHITE_MIN)] = WHITE
    out[mx < DARK_MAX] = DARK
    return out


# ---------------------------------------------------------------- the steps

def sample_points(corners: list[int] | None, box: tuple[int, int, int, int] | None) -> list[tuple[int, int]]:
    """The grid's pixels (frame coordinates), rows of v then u as golden's reshape. A quad point is
    sum(weight_i corner_i) / (DU DV 2^16) with integer weights (DU - a)(DV - b), a (DV - b), a b, (DU - a) b
    (|numerator| < 2^57), a box point (x0 DU + a (x1 - x0)) / DU; both rounded half to even."""
    pts = []
    for bb in GRID_B:
        for aa in GRID_A:
            if corners is not None:
                w = ((DU - aa) * (DV - bb), aa * (DV - bb), aa * bb, (DU - aa) * bb)
                den = (DU * DV) << Q_POS
                x = round_half_even(sum(w[i] * corners[2 * i] for i in range(4)), den)
                y = round_half_even(sum(w[i] * corners[2 * i + 1] for i in range(4)), den)
            else:
                assert box is not None
                x0, y0, x1, y1 = box
                x = round_half_even(x0 * DU + aa * (x1 - x0), DU)
                y = round_half_even(y0 * DV + bb * (y1 - y0), DV)
            pts.append((x, y))
    return pts


def quad_log_aspect(corners: list[int], fl: FxFlags) -> int | None:
    """ln((e0 + e2) / (e1 + e3)) of the quad's side lengths (Q16, isqrt64 floor of the exact squares < 2^61);
    None if either sum is 0 (golden: zero height or aspect not > 0)."""
    e = []
    for i in range(4):
        j = (i + 1) % 4
        dx, dy = corners[2 * j] - corners[2 * i], corners[2 * j + 1] - corners[2 * i + 1]
        e.append(isqrt64(dx * dx + dy * dy, fl))
    if e[1] + e[3] == 0 or e[0] + e[2] == 0:
        return None
    return ln_q(e[0] + e[2], 0, fl) - ln_q(e[1] + e[3], 0, fl)


def _cross2(ax: int, ay: int, bx: int, by: int) -> int:
    return ax * by - ay * bx


def rect_log_aspect(corners: list[int], cam: tuple[int, int, int, int], fl: FxFlags) -> tuple[int, int]:
    """(status, ln aspect Q24) of golden's rectangle_aspect. The rays m_i = fx (x_i, y_i, 1) = (u - cx,
    (v - cy) fx / fy, fx) (Q16 px; y by div_round, exact when fx = fy; BAD_INPUT unless |y| < 2^30) share their
    z, so every triple product golden forms is fx times twice a triangle's area in the image:
    m1.(m3 x m4) = fx T(1,3,4) with T(a,b,c) = (p_b - p_a) x (p_c - p_a), translation invariant. The corner
    differences are shifted right together (rounded; no shift below 2^29, so a plate under 8192 px is exact)
    and the areas formed exactly (< 2^61): t2/t1 = T(1,3,4) / T(2,3,4), t4/t1 = T(1,3,2) / T(4,3,2). Each
    ratio's pair is shifted right together below 2^30, so W = n2 m2 - d2 m1 and H = n4 m4 - d4 m1 stay below
    2^61; aspect = |W| |d4| / (|H| |d2|), as logs. DEGENERATE where golden divides by 0 (or a ratio beyond 2^30
    leaves a zero divisor) or a length is 0."""
    fx, fy, cx, cy = cam
    m = []
    for i in range(4):
        u, v = corners[2 * i], corners[2 * i + 1]
        y = div_round((v - cy) * fx, fy, fl)
        if abs(y) >= RAY_LIMIT:
            return BAD_INPUT, 0
        m.append((u - cx, y, fx))
    sd = max(0, max(max(abs(m[i][0] - m[0][0]), abs(m[i][1] - m[0][1])) for i in range(1, 4)).bit_length() - 29)
    dl = [(0, 0)] + [(rshift_round(m[i][0] - m[0][0], sd), rshift_round(m[i][1] - m[0][1], sd)) for i in range(1, 4)]

    def area(a: int, b: int, c: int) -> int:
        return _cross2(dl[b][0] - dl[a][0], dl[b][1] - dl[a][1], dl[c][0] - dl[a][0], dl[c][1] - dl[a][1])

    n2, d2, n4, d4 = area(0, 2, 3), area(1, 2, 3), area(0, 2, 1), area(3, 2, 1)
    if d2 == 0 or d4 == 0:
        return DEGENERATE, 0
    s2, s4 = _norm_shift(max(abs(n2), abs(d2))), _norm_shift(max(abs(n4), abs(d4)))
    n2, d2, n4, d4 = rshift_round(n2, s2), rshift_round(d2, s2), rshift_round(n4, s4), rshift_round(d4, s4)
    if d2 == 0 or d4 == 0:
        return DEGENERATE, 0
    m1, m2, m4 = m[0], m[1], m[3]
    lw = log_len((n2 * m2[0] - d2 * m1[0], n2 * m2[1] - d2 * m1[1], n2 * m2[2] - d2 * m1[2]), fl)
    lh = log_len((n4 * m4[0] - d4 * m1[0], n4 * m4[1] - d4 * m1[1], n4 * m4[2] - d4 * m1[2]), fl)
    if lw is None or lh is None:
        return DEGENERATE, 0
    return OK, lw - lh + ln_q(abs(d4), 0, fl) - ln_q(abs(d2), 0, fl)


def _vote(cls: int, counts: list[int]) -> int:
    return counts[cls] * (W_WHITE if cls == WHITE else W_COLOURED)


def _check_inputs(roi: NDArray[np.uint8] | None, roi_x0: int, roi_y0: int, corners: list[int] | None,
                  box: tuple[int, int, int, int] | None, region: int,
                  cam: tuple[int, int, int, int] | None) -> bool:
    if roi is None or roi.ndim != 3 or roi.shape[2] != 3 or roi.dtype != np.uint8:
        return False
    h, w = roi.shape[:2]
    if not (1 <= w <= MAX_ROI_W and 1 <= h <= MAX_ROI_H and abs(roi_x0) <= MAX_BOX_PX and abs(roi_y0) <= MAX_BOX_PX):
        return False
    if region != GENERIC and region not in {p.region for p in plates_q()}:
        return False
    if corners is not None:
        if len(corners) != 8 or any(abs(c) > MAX_COORD for c in corners):
            return False
        if cam is not None:
            fx, fy, cx, cy = cam
            if not (0 < fx <= MAX_FOCAL and 0 < fy <= MAX_FOCAL and abs(cx) <= MAX_COORD and abs(cy) <= MAX_COORD):
                return False
        return True
    if box is None or len(box) != 4:
        return False
    x0, y0, x1, y1 = box
    return x0 <= x1 and y0 <= y1 and all(abs(c) <= MAX_BOX_PX for c in box)


def classify_plate(roi: NDArray[np.uint8] | None, roi_x0: int, roi_y0: int, corners: list[int] | None,
                   box: tuple[int, int, int, int] | None, region: int,
                   cam: tuple[int, int, int, int] | None) -> ClassifyQ:
    """pfcw_classify_plate: the plate type of the quad `corners` (TL, TR, BR, BL; Q16 frame px) or, if None,
    of the box (x0, y0, x1, y1; frame px, inclusive) from the ROI pixels (its top-left pixel at roi_x0, roi_y0),
    in region (plates_region). cam (fx, fy, cx, cy; pose_cam Q16) is used with corners only."""
    fl = FxFlags()
    if not _check_inputs(roi, roi_x0, roi_y0, corners, box, region, cam):
        return ClassifyQ(BAD_INPUT)
    assert roi is not None
    h, w = roi.shape[:2]
    counts = [0] * 6
    sums = {cls: [0, 0, 0] for cls in CHAR_ORDER}
    n = 0
    for x, y in sample_points(corners, box):
        if roi_x0 <= x < roi_x0 + w and roi_y0 <= y < roi_y0 + h:
            r, g, b = (int(c) for c in roi[y - roi_y0, x - roi_x0])
            cls = pixel_class(r, g, b)
            counts[cls] += 1
            n += 1
            if cls in sums:
                sums[cls] = [sums[cls][0] + r, sums[cls][1] + g, sums[cls][2] + b]
    if n == 0:
        return ClassifyQ(OUT_OF_IMAGE)
    # background: doubled weights keep golden's 1.5 : 1 vote exact; strict > keeps the first of equal votes
    bg = VOTE_ORDER[0]
    for cls in VOTE_ORDER[1:]:
        if _vote(cls, counts) > _vote(bg, counts):
            bg = cls
    others = [cls for cls in CHAR_ORDER if cls != bg]
    ch = others[0]
    for cls in others[1:]:
        if counts[cls] > counts[ch]:
            ch = cls
    nc = counts[ch]

    if corners is not None and cam is not None:
        st, log_aspect = rect_log_aspect(corners, cam, fl)
        if st != OK:
            return ClassifyQ(st, fx_flags=fl.bits)
        sigma = SIGMA_CAMERA_PM
    elif corners is not None:
        qa = quad_log_aspect(corners, fl)
        if qa is None:
            return ClassifyQ(DEGENERATE, fx_flags=fl.bits)
        log_aspect, sigma = qa, SIGMA_QUAD_PM
    else:
        assert box is not None
        log_aspect = ln_q(box[2] - box[0] + 1, 0, fl) - ln_q(box[3] - box[1] + 1, 0, fl)
        sigma = SIGMA_BOX_PM

    cands = [p for p in plates_q() if (region == GENERIC or p.region == region) and p.colour == bg]
    if not cands:  # the region has no plate of that colour: every region's
        cands = [p for p in plates_q() if p.colour == bg]
    if not cands:
        return ClassifyQ(NO_CANDIDATE, fx_flags=fl.bits)
    terms = []  # (E, A) per candidate, classify_log in int64
    for p in cands:
        # ln(a / a_p) clamped to +-MAX_LOG, / sigma (exact rational, rounded), squared and halved (Q48 -> Q24)
        lr = max(-MAX_LOG, min(MAX_LOG, log_aspect - p.log_aspect))
        t = div_round(lr * 1000, sigma, fl)
        aa = rshift_round(t * t, Q_LOG + 1)
        cc = 0
        if nc > 0:  # d^2 / (4 sigma_c^2) = D / (4 sigma_c^2 n^2), D exact (< 2^33)
            dd = sum((sums[ch][k] - nc * p.char_rgb[k]) ** 2 for k in range(3))
            cc = div_round(dd << Q_LOG, 4 * CHAR_SIGMA * CHAR_SIGMA * nc * nc, fl)
        terms.append((aa + cc, aa))
    best = 0
    for i in range(1, len(cands)):  # smallest E, then smallest A, then the later key
        if terms[i][0] < terms[best][0] or (terms[i][0] == terms[best][0] and terms[i][1] <= terms[best][1]):
            best = i
    e_min, a_best = terms[best]
    total = sum(exp_neg(e - e_min, Q_LOG) for e, _ in terms)  # <= plates_count 2^30, the winner's term 2^30
    posterior = div_q(ONE_EXP, total, Q_CONF, fl)
    share = min(ONE_CONF, div_q(counts[bg] * 1000, n * SHARE_FULL_PM, Q_CONF, fl))
    conf = mul_q(mul_q(share, posterior, Q_CONF, fl), exp_neg(a_best, Q_LOG + 1), Q_EXP, fl)
    win = cands[best]
    return ClassifyQ(OK, win.index, conf, n, bg, counts[bg], ch, nc, log_aspect, len(cands), posterior, fl.bits,
                     key=win.key)


def classify_from_frame(frame: NDArray[np.uint8], roi: tuple[int, int, int, int], corners: list[int] | None,
                        box: tuple[int, int, int, int] | None, region: int,
                        cam: tuple[int, int, int, int] | None) -> ClassifyQ:
    """classify_plate on the ROI (x0, y0, x1, y1 inclusive, inside the frame) cut from a frame."""
    x0, y0, x1, y1 = roi
    return classify_plate(frame[y0:y1 + 1, x0:x1 + 1], x0, y0, corners, box, region, cam)


if __name__ == "__main__":
    PLATES_YAML.write_text(plates_yaml())
    print(f"wrote {PLATES_YAML}")

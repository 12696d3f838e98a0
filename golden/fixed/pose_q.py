"""Plate pose in fixed point, the bit-true twin of firmware/src/pose.c (same names without the pfcw_ prefix).

The float references are golden/pose/ippe.py (IPPE, the default solver: both candidates), golden/pose/paper.py
and the quad tests of golden/pose/validate.py; every step below follows them and says in which format it
works, how it rounds and where it saturates. Formats (golden/formats/dsp/pose.yaml, TABLE.q("pose_*")):

  corners u, v         pose_px    Q8 px     |u|, |v| <= pose_max_abs_px (4096 px)
  fx, fy, cx, cy       pose_cam   Q16 px    0 < fx, fy <= pose_max_focal_px (16384 px)
  plate width, height  pose_plate Q24 m     0 < size <= pose_max_plate_m (2 m)
  rays x, y            pose_ray   Q28       |x|, |y| <= pose_max_ray (1: 45 deg off axis)
  H, J, B, A           pose_hom   Q28       1/m where the entry carries one, else unitless
  rotations            pose_rot   Q30       (also unit vectors and the paper's crossing parameters s, u)
  paper depth ratios   pose_ratio Q29       t_i / t5 in (0, 2), the centre ray and e = a1 p1 - p5
  R P_plate, residual  pose_len   Q28 m
  T                    pose_t     Q23 m     (+-256 m)
  residuals, RMS error pose_res / pose_err  Q12 px

Integer rules: int32 storage, int32 x int32 -> int64 products, rshift_round (round half up) to come back,
sat32 with the sticky FX_SATURATED flag where a value may leave its format, divisions by fxmath.div_q /
div_round and the wide fxdiv.div_q_wide (nearest, ties away from zero), square roots by isqrt64 (floor).
Every int64 sum is bounded in a comment from the input limits above, so the C never overflows int64.

Where the fixed point answers otherwise than golden, by design (the formats' ranges): BAD_INPUT for a corner
beyond 4096 px (golden: 1e9 px) or fx, fy beyond 16384 px; OVERFLOW for a ray beyond 45 deg off axis, a plate
beyond 256 m, a homography entry of 8/m or more (a plate nearer than ~0.13 m, or a quad so distorted that golden's
pose is noise), and, per candidate, a projected corner beyond 8 focal lengths off axis (golden: an RMS error of
several focal lengths; for IPPE such a candidate sorts last like one behind the camera).

The twin is vectorised: each function takes (N,) or (N, 4) numpy object arrays of Python ints (exact: it
cannot wrap, so the bounds stated in the comments are what keep the C inside int64), and the batch flags are
an (N,) int64 array of FX_* bits. A C
function that returns early on a failed check is mirrored by `_Solve.fail`, which records the status and
freezes that row's flags as they were at the return; later arithmetic on such rows is discarded.
  C pfcw_pose_ippe / pfcw_pose_ippe_batch   <->  ippe(corners, camera, plate)
  C pfcw_pose_paper / pfcw_pose_paper_batch <->  paper(corners, camera, plate)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from golden.fixed import fxdiv
from golden.fixed import fxmath as fx
from golden.formats import TABLE

Obj = NDArray[np.object_]
I64 = NDArray[np.int64]

Q_PX = TABLE.q("pose_px").frac_bits
Q_CAM = TABLE.q("pose_cam").frac_bits
Q_PLATE = TABLE.q("pose_plate").frac_bits
Q_RAY = TABLE.q("pose_ray").frac_bits
Q_HOM = TABLE.q("pose_hom").frac_bits
Q_ROT = TABLE.q("pose_rot").frac_bits
Q_RATIO = TABLE.q("pose_ratio").frac_bits
Q_LEN = TABLE.q("pose_len").frac_bits
Q_T = TABLE.q("pose_t").frac_bits
Q_RES = TABLE.q("pose_res").frac_bits
Q_ERR = TABLE.q("pose_err").frac_bits

MAX_ABS_PX = TABLE.const("pose_max_abs_px")
MAX_RAY = TABLE.const("pose_max_ray")
MAX_FOCAL_PX = TABLE.const("pose_max_focal_px")
MAX_PLATE_M = TABLE.const("pose_max_plate_m")
COLLINEAR_INV_SIN2 = 10 ** (2 * TABLE.const("pose_collinear_sin_pow10"))  # 1 / COLLINEAR_SIN^2, exactly
EDGE_ON_SIN2 = TABLE.const("pose_edge_on_sin2_q32")
EDGE_ON_Q = TABLE.const("pose_edge_on_q")

_ST = TABLE.enum("pose_status")
OK = _ST.value("ok")
BAD_INPUT = _ST.value("bad_input")
WRONG_ORDER = _ST.value("wrong_order")
NON_CONVEX = _ST.value("non_convex")
COLLINEAR = _ST.value("collinear")
BEHIND_CAMERA = _ST.value("behind_camera")
EDGE_ON = _ST.value("edge_on")
OVERFLOW = _ST.value("overflow")
NO_CANDIDATE = _ST.value("no_candidate")

RESULT = TABLE.message("pose_result")
RESULT_DTYPE = np.dtype({"names": [f.name for f in RESULT.fields],
                         "formats": ["<i4" if f.signed else "<u4" for f in RESULT.fields],
                         "offsets": [f.offset for f in RESULT.fields], "itemsize": RESULT.bytes})

# the formats' arithmetic relations, checked where they are used (the C has the same _Static_asserts)
assert Q_CAM >= Q_PX and 2 * Q_RAY - Q_PLATE - Q_HOM >= 0 and Q_ROT + Q_PLATE + 1 - Q_LEN >= 0
assert Q_LEN >= Q_T and Q_CAM + Q_RAY - Q_RES >= 0
assert Q_ROT + Q_RAY - Q_RATIO >= 0 and Q_ROT == Q_RATIO + 1 and Q_RATIO == Q_RAY + 1 and Q_RAY >= Q_PLATE


# ---- vector forms of the fxmath / fxdiv primitives (elementwise, per-row sticky flags) ----------------------

def _obj(a: ArrayLike) -> Obj:
    """An object array of exact Python ints."""
    arr = np.asarray(a)
    if arr.dtype == object:
        return arr
    return np.frompyfunc(int, 1, 1)(arr) if arr.ndim else np.array(int(arr), dtype=object)


def _or_flags(fl: I64, bits: NDArray[Any]) -> None:
    """OR elementwise flag bits (N,) or (N, k) into the row flags fl (N,)."""
    b = np.asarray(bits, dtype=np.int64)
    if b.ndim > 1:
        b = np.bitwise_or.reduce(b.reshape(b.shape[0], -1), axis=1)
    fl |= np.broadcast_to(b, fl.shape)


def _flagged(fn: Callable[..., int]) -> Callable[..., Obj]:
    """The elementwise form of a primitive fn(*args, FxFlags) -> int, OR-ing each element's flags into fl."""
    def one(*a: int) -> tuple[int, int]:
        f = fx.FxFlags()
        return fn(*a, f), f.bits

    uf = np.frompyfunc(one, fn.__code__.co_argcount - 1, 2)

    def run(*args: Any) -> Obj:
        *a, fl = args
        res, bits = uf(*[np.asarray(x, dtype=object) for x in a])
        _or_flags(fl, bits)
        return np.asarray(res, dtype=object)

    return run


div_round = _flagged(fx.div_round)
div_q = _flagged(fx.div_q)
div_q_wide = _flagged(fxdiv.div_q_wide)
isqrt64 = _flagged(fx.isqrt64)


def sat32(x: Obj, fl: I64) -> Obj:
    """fxmath.sat32, elementwise."""
    hi, lo = x > fx.INT32_MAX, x < fx.INT32_MIN
    _or_flags(fl, (hi | lo) * fx.FX_SATURATED)
    return np.where(hi, fx.INT32_MAX, np.where(lo, fx.INT32_MIN, x))


def sat64(x: Obj, fl: I64) -> Obj:
    """fxmath.sat64, elementwise (the C: an int64 addition checked for overflow)."""
    hi, lo = x > fx.INT64_MAX, x < fx.INT64_MIN
    _or_flags(fl, (hi | lo) * fx.FX_SATURATED)
    return np.where(hi, fx.INT64_MAX, np.where(lo, fx.INT64_MIN, x))


def rshift_round(x: Obj, s: int) -> Obj:
    """fxmath.rshift_round, elementwise: (x + 2^(s-1)) >> s, round half up."""
    return x if s <= 0 else (x + (1 << (s - 1))) >> s


def mul_q(a: Obj, b: Obj, s: int, fl: I64) -> Obj:
    """fxmath.mul_q, elementwise."""
    return sat32(rshift_round(a * b, s), fl)


# ---- results ---------------------------------------------------------------------------------------------

@dataclass
class PoseQ:
    """N fixed-point solves, the fields of pfcw_pose_result_t (message pose_result) as int64 arrays."""

    status: I64  # (N,) pose_status
    flags: I64  # (N,) sticky fx_status bits
    cand_status: I64  # (N, 2)
    err: I64  # (N, 2) pose_err
    R: I64  # (N, 2, 3, 3) pose_rot
    T: I64  # (N, 2, 3) pose_t

    def records(self) -> NDArray[np.void]:
        """The results as pose_result records (RESULT_DTYPE), byte for byte what the C writes."""
        out = np.zeros(self.status.shape[0], dtype=RESULT_DTYPE)
        out["status"], out["flags"] = self.status, self.flags
        for c in range(2):
            out[f"c{c}_status"], out[f"c{c}_err"] = self.cand_status[:, c], self.err[:, c]
            for i in range(3):
                for j in range(3):
                    out[f"c{c}_r{i}{j}"] = self.R[:, c, i, j]
                out[f"c{c}_t{'xyz'[i]}"] = self.T[:, c, i]
        return out


class _Solve:
    """Per-row status and flags of a batch; `fail` is the C's early `return status`."""

    def __init__(self, n: int) -> None:
        self.status = np.full(n, OK, dtype=np.int64)
        self.fl = np.zeros(n, dtype=np.int64)
        self._frozen = np.zeros(n, dtype=np.int64)

    def fail(self, mask: NDArray[np.bool_], code: int) -> None:
        new = np.asarray(mask, dtype=bool) & (self.status == OK)
        self.status[new] = code
        self._frozen[new] = self.fl[new]

    def flags(self) -> I64:
        return np.where(self.status == OK, self.fl, self._frozen)


# ---- input checks and the exact quad tests -----------------------------------------------------------------

def check_inputs(u: Obj, v: Obj, camera: tuple[int, int, int, int], plate: tuple[int, int]) -> NDArray[np.bool_]:
    """(N,) True where the row is BAD_INPUT: a corner beyond MAX_ABS_PX, fx or fy outside (0, MAX_FOCAL_PX], or
    a plate size outside (0, MAX_PLATE_M]. These limits are what bound every int64 sum below."""
    lim = MAX_ABS_PX << Q_PX
    bad = np.any((u > lim) | (u < -lim) | (v > lim) | (v < -lim), axis=1)
    fxq, fyq, _, _ = camera
    w, h = plate
    pmax = MAX_PLATE_M << Q_PLATE
    fmax = MAX_FOCAL_PX << Q_CAM
    if not (0 < fxq <= fmax and 0 < fyq <= fmax and 0 < w <= pmax and 0 < h <= pmax):
        bad[:] = True
    return np.asarray(bad, dtype=bool)


def _cross(ax: Obj, ay: Obj, bx: Obj, by: Obj) -> Obj:
    return ax * by - ay * bx


def classify_quad(u: Obj, v: Obj) -> I64:
    """validate.classify_quad on Q8 pixels (N, 4), exactly: the first failing test, in golden's order.

    With |u|, |v| <= 2^12 px the Q8 coordinates are <= 2^20, differences <= 2^21, cross products and squared
    lengths <= 2^43 (int64). The two relative tests square them: collinear compares cross^2 * 10^12 (<= 2^126)
    with |b - a|^2 |c - a|^2 (<= 2^86), edge-on D^2 * 2^32 (<= 2^118) with sin^2(3 deg) Q32 |d1|^2 |d2|^2
    (<= 2^110); the C forms those products exactly in 128 bits, the twin on Python ints."""
    n = u.shape[0]
    collinear = np.zeros(n, dtype=bool)
    for a in range(4):  # the four triangles (a, a+1, a+2) cyclically
        b, c = (a + 1) % 4, (a + 2) % 4
        ux, uy = u[:, b] - u[:, a], v[:, b] - v[:, a]
        vx, vy = u[:, c] - u[:, a], v[:, c] - v[:, a]
        cr = _cross(ux, uy, vx, vy)
        collinear |= np.asarray(cr * cr * COLLINEAR_INV_SIN2 <= (ux * ux + uy * uy) * (vx * vx + vy * vy), bool)
    d1x, d1y = u[:, 2] - u[:, 0], v[:, 2] - v[:, 0]
    d2x, d2y = u[:, 3] - u[:, 1], v[:, 3] - v[:, 1]
    rx, ry = u[:, 1] - u[:, 0], v[:, 1] - v[:, 0]
    D = _cross(d1x, d1y, d2x, d2y)
    s_num, u_num = _cross(rx, ry, d2x, d2y), _cross(rx, ry, d1x, d1y)
    wrong_order = np.asarray(D <= 0, bool)
    non_convex = ~np.asarray((s_num > 0) & (s_num < D) & (u_num > 0) & (u_num < D), bool)
    edge_on = np.asarray((D * D) << EDGE_ON_Q < EDGE_ON_SIN2 * (d1x * d1x + d1y * d1y) * (d2x * d2x + d2y * d2y),
                         bool)
    status = np.full(n, OK, dtype=np.int64)
    for mask, code in ((edge_on, EDGE_ON), (non_convex, NON_CONVEX), (wrong_order, WRONG_ORDER),
                       (collinear, COLLINEAR)):  # the last assignment (the first test) wins
        status[mask] = code
    return status


# ---- IPPE -------------------------------------------------------------------------------------------------

def normalise(u: Obj, v: Obj, camera: tuple[int, int, int, int], fl: I64) -> tuple[Obj, Obj]:
    """Rays x = (u - cx) / fx, y = (v - cy) / fy in pose_ray Q28, rounded (div_q: Q16 px / Q16 px << 28).

    u << 8 is Q16 and <= 2^28, cx is int32: |num| < 2^32, inside div_q's 2^34; a ray of 8 or more saturates."""
    fxq, fyq, cxq, cyq = camera
    x = div_q((u << (Q_CAM - Q_PX)) - cxq, fxq, Q_RAY, fl)
    y = div_q((v << (Q_CAM - Q_PX)) - cyq, fyq, Q_RAY, fl)
    return x, y


def homography(x: Obj, y: Obj, w: int, h: int, fl: I64) -> tuple[Obj, ...]:
    """(h00, h01, h02, h10, h11, h12, h20, h21) of ippe._homography_centred, pose_hom Q28 (h02, h12 unitless,
    the others 1/m). With |x|, |y| <= 1 (Q28 2^28): sums of four rays <= 2^30, differences <= 2^29."""
    sx = x[:, 0] - x[:, 1] + x[:, 2] - x[:, 3]
    sy = y[:, 0] - y[:, 1] + y[:, 2] - y[:, 3]
    dx1, dx2 = x[:, 1] - x[:, 2], x[:, 3] - x[:, 2]
    dy1, dy2 = y[:, 1] - y[:, 2], y[:, 3] - y[:, 2]
    # golden's g = gnum / den and k = knum / den grow without bound as the quad nears a triangle (a far plate
    # under 1 px of noise reaches g > 100), but the homography only needs them scaled by
    # inv22 = 1 / (1 + (g + k) / 2), and G = g inv22, K = k inv22, inv22 itself are bounded on convex quads
    # (1 + g, 1 + k, 1 + g + k > 0 give inv22 in (0, 2) and |G|, |K| < 2). With the Q56 cross products
    # (den <= 2^59, gnum, knum <= 2^60) and E = 2 den + gnum + knum (< 2^62):
    #   inv22 = 2 den / E, G = 2 gnum / E, K = 2 knum / E, each an exact quotient rounded once to Q28 by the
    #   wide division; E / den = 2 + g + k must be positive (a convex quad), else FX_DOMAIN
    den = dx1 * dy2 - dx2 * dy1
    gnum = sx * dy2 - dx2 * sy
    knum = dx1 * sy - sx * dy1
    E = 2 * den + gnum + knum
    _or_flags(fl, ((E == 0) | ((E > 0) != (den > 0))) * fx.FX_DOMAIN)
    inv22 = div_q_wide(2 * den, E, Q_HOM, fl)
    G = div_q_wide(2 * gnum, E, Q_HOM, fl)
    K = div_q_wide(2 * knum, E, Q_HOM, fl)
    # the scaled unit-square -> quad entries a inv22 = (x1 - x0) inv22 + x1 G etc., Q56 sums (<= 2^58 + 2^57),
    # kept unrounded for the division by the plate size
    a = (x[:, 1] - x[:, 0]) * inv22 + x[:, 1] * G
    b = (x[:, 3] - x[:, 0]) * inv22 + x[:, 3] * K
    d = (y[:, 1] - y[:, 0]) * inv22 + y[:, 1] * G
    e = (y[:, 3] - y[:, 0]) * inv22 + y[:, 3] * K
    # per metre of plate: Q56 / w (Q24) leaves Q32, so the divisor carries the extra 2^4 that lands the quotient
    # on Q28; one rounding
    sh = 2 * Q_RAY - Q_PLATE - Q_HOM
    h00 = sat32(div_round(a, w << sh, fl), fl)
    h01 = sat32(div_round(b, h << sh, fl), fl)
    h10 = sat32(div_round(d, w << sh, fl), fl)
    h11 = sat32(div_round(e, h << sh, fl), fl)
    h20 = sat32(div_round(G << Q_RAY, w << sh, fl), fl)
    h21 = sat32(div_round(K << Q_RAY, h << sh, fl), fl)
    # the centre's image ((a + b) / 2 + x0) inv22 = ((x1 + x3) inv22 + x1 G + x3 K) / 2: a Q56 sum
    # (<= 2^58 + 2^58), halved within the one rounding back to Q28
    h02 = sat32(rshift_round((x[:, 1] + x[:, 3]) * inv22 + x[:, 1] * G + x[:, 3] * K, Q_RAY + 1), fl)
    h12 = sat32(rshift_round((y[:, 1] + y[:, 3]) * inv22 + y[:, 1] * G + y[:, 3] * K, Q_RAY + 1), fl)
    return h00, h01, h02, h10, h11, h12, h20, h21


def jacobian(hh: tuple[Obj, ...], fl: I64) -> tuple[Obj, Obj, Obj, Obj]:
    """J = [[h00 - h20 h02, h01 - h21 h02], [h10 - h20 h12, h11 - h21 h12]] in Q28 1/m (products Q56 rounded)."""
    h00, h01, h02, h10, h11, h12, h20, h21 = hh
    return (sat32(h00 - rshift_round(h20 * h02, Q_HOM), fl), sat32(h01 - rshift_round(h21 * h02, Q_HOM), fl),
            sat32(h10 - rshift_round(h20 * h12, Q_HOM), fl), sat32(h11 - rshift_round(h21 * h12, Q_HOM), fl))


def _sum_products(pairs: list[tuple[Obj, Obj]], fl: I64) -> Obj:
    """sum a_i b_i of int32 pairs in int64, each partial sum checked (sat64: the C's checked addition)."""
    acc = pairs[0][0] * pairs[0][1]
    for a, b in pairs[1:]:
        acc = sat64(acc + a * b, fl)
    return acc


def ippe_rotations(j: tuple[Obj, Obj, Obj, Obj], v0: Obj, v1: Obj, fl: I64) -> tuple[list[Obj], list[Obj]]:
    """The two IPPE rotations (row-major lists of 9 pose_rot Q30 arrays) for J (Q28) and the centre's image
    v (Q28), as ippe._ippe_rotations: the + candidate first."""
    one = 1 << Q_ROT
    # the centre lies inside the quad, so |v| <= 1; beyond 2 it is flagged (the sums below assume it)
    lim = 2 << Q_RAY
    _or_flags(fl, ((v0 > lim) | (v0 < -lim) | (v1 > lim) | (v1 < -lim)) * fx.FX_DOMAIN)
    v0c, v1c = np.clip(v0, -lim, lim), np.clip(v1, -lim, lim)
    # |(v, 1)| in Q29: v0^2 + v1^2 + 1 is Q56 (< 9 * 2^56), << 2 is Q58 < 2^62, its floor square root Q29
    n29 = isqrt64((v0c * v0c + v1c * v1c + (1 << (2 * Q_RAY))) << 2, fl)
    # unit ray t = (v, 1) / n in Q30: Q28 / Q29 << 31 (div_q: |v0| < 2^30 inside its 2^31)
    tx = div_q(v0c, n29, Q_ROT + 1, fl)
    ty = div_q(v1c, n29, Q_ROT + 1, fl)
    tz = div_q(1 << Q_RAY, n29, Q_ROT + 1, fl)
    # Rv, the smallest rotation taking z to t: f = 1 / (1 + tz) in Q30 (tz > 0, so f in (1/2, 1])
    f = div_q(one, one + tz, Q_ROT, fl)
    rv00 = sat32(one - mul_q(mul_q(tx, tx, Q_ROT, fl), f, Q_ROT, fl), fl)
    rv01 = sat32(-mul_q(mul_q(tx, ty, Q_ROT, fl), f, Q_ROT, fl), fl)  # negations saturate: -INT32_MIN
    rv11 = sat32(one - mul_q(mul_q(ty, ty, Q_ROT, fl), f, Q_ROT, fl), fl)
    rv10, rv02, rv12, rv20, rv21, rv22 = rv01, tx, ty, sat32(-tx, fl), sat32(-ty, fl), tz
    # B = [I2 | -v] Rv[:, :2] in Q28: rv Q30 << 28 and v Q28 x rv Q30 are Q58 (<= 2^58 + 2^59), back by 30
    sb = Q_ROT + Q_RAY - Q_HOM
    b00 = sat32(rshift_round((rv00 << Q_RAY) - v0c * rv20, sb), fl)
    b01 = sat32(rshift_round((rv01 << Q_RAY) - v0c * rv21, sb), fl)
    b10 = sat32(rshift_round((rv10 << Q_RAY) - v1c * rv20, sb), fl)
    b11 = sat32(rshift_round((rv11 << Q_RAY) - v1c * rv21, sb), fl)
    # A = B^-1 J = adj(B) J / det B: numerators and det are Q56 sums of two int32 products (checked), their
    # quotient lands on Q28 (1/m) through the wide division
    j00, j01, j10, j11 = j
    det = _sum_products([(b00, b11), (-b01, b10)], fl)
    a00 = div_q_wide(_sum_products([(b11, j00), (-b01, j10)], fl), det, Q_HOM, fl)
    a01 = div_q_wide(_sum_products([(b11, j01), (-b01, j11)], fl), det, Q_HOM, fl)
    a10 = div_q_wide(_sum_products([(b00, j10), (-b10, j00)], fl), det, Q_HOM, fl)
    a11 = div_q_wide(_sum_products([(b00, j11), (-b10, j01)], fl), det, Q_HOM, fl)
    # R~ = A / sigma_max(A) is scale-free: normalise A by a power of two so its largest entry is in
    # [2^29, 2^30] (block floating point; a far plate's A is ~1/range, so this keeps the squares' precision)
    am = np.maximum(np.maximum(np.abs(a00), np.abs(a01)), np.maximum(np.abs(a10), np.abs(a11)))
    _or_flags(fl, (am == 0) * fx.FX_DOMAIN)
    a = [normalise_block(e, am) for e in (a00, a01, a10, a11)]
    n00, n01, n10, n11 = a
    # M = A A^T: Q60 sums <= 2^61, kept in Q29 (<= 2^30); the larger eigenvalue 2 sigma^2 = m00 + m11 + hyp
    # with hyp = sqrt((m00 - m11)^2 + 4 m01^2): a Q58 sum <= 2^60 + 2^62, its floor square root Q29
    m00 = rshift_round(n00 * n00 + n01 * n01, 31)
    m11 = rshift_round(n10 * n10 + n11 * n11, 31)
    m01 = rshift_round(n00 * n10 + n01 * n11, 31)
    dm = m00 - m11
    hyp = isqrt64(dm * dm + 4 * m01 * m01, fl)
    # sigma in Q30 = isqrt(sigma^2 Q29 << 31) = isqrt(2 sigma^2 Q29 << 30), the argument <= 2^62
    sigma = isqrt64((m00 + m11 + hyp) << 30, fl)
    r00, r01, r10, r11 = (div_q(e, sigma, Q_ROT, fl) for e in a)
    # the third row (b0, b1) completing two orthonormal columns: Q60 differences from 1, clipped at 0 against
    # rounding when the plate faces the ray, floor square roots in Q30; b1 takes the sign that makes the
    # columns orthogonal (their Q60 dot product > 0 -> negative)
    q60 = 1 << (2 * Q_ROT)
    bb0 = isqrt64(np.maximum(q60 - r00 * r00 - r10 * r10, 0), fl)
    bb1 = isqrt64(np.maximum(q60 - r01 * r01 - r11 * r11, 0), fl)
    bb1 = np.where(r00 * r01 + r10 * r11 > 0, -bb1, bb1)
    rv = [[rv00, rv01, rv02], [rv10, rv11, rv12], [rv20, rv21, rv22]]
    out = []
    for sign in (1, -1):
        # R = Rv [c0 c1 c0 x c1]: each entry a Q60 sum of three products <= 3 * 2^60, rounded back to Q30 once
        c0 = [sat32(rshift_round(rv[i][0] * r00 + rv[i][1] * r10 + sign * bb0 * rv[i][2], Q_ROT), fl)
              for i in range(3)]
        c1 = [sat32(rshift_round(rv[i][0] * r01 + rv[i][1] * r11 + sign * bb1 * rv[i][2], Q_ROT), fl)
              for i in range(3)]
        c2 = [sat32(rshift_round(c0[(i + 1) % 3] * c1[(i + 2) % 3] - c0[(i + 2) % 3] * c1[(i + 1) % 3], Q_ROT), fl)
              for i in range(3)]
        out.append([c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]])
    return out[0], out[1]


def normalise_block(e: Obj, am: Obj) -> Obj:
    """e scaled by the power of two that brings am (the block's largest magnitude, < 2^31) into [2^29, 2^30]:
    a left shift (exact) when am < 2^29, one rounding right shift when am > 2^30, else unchanged."""
    bits = np.frompyfunc(lambda m: int(m).bit_length(), 1, 1)(am)
    up = np.maximum(30 - bits, 0)
    down = am > (1 << 30)
    return np.where(down, rshift_round(e, 1), np.where(am == 0, 0, e << up))


def rotate_corners(R: list[Obj], w: int, h: int) -> tuple[list[Obj], list[Obj], list[Obj]]:
    """R P_plate for the four plate corners (TL, TR, BR, BL), in pose_len Q28 m.

    The corners are +-w/2, +-h/2: the sizes themselves are the half sizes in Q25, exactly. Q30 x Q25 = Q55
    (<= 2^57 for |R| <= 1, int32 R at worst), rounded once to Q28; |R X| <= |X| + |Y| <= 2 m."""
    X = [-w, w, w, -w]
    Y = [-h, -h, h, h]
    sp = Q_ROT + Q_PLATE + 1 - Q_LEN
    rx = [rshift_round(R[0] * X[i] + R[1] * Y[i], sp) for i in range(4)]
    ry = [rshift_round(R[3] * X[i] + R[4] * Y[i], sp) for i in range(4)]
    rz = [rshift_round(R[6] * X[i] + R[7] * Y[i], sp) for i in range(4)]
    return rx, ry, rz


def reprojection(rx: list[Obj], ry: list[Obj], rz: list[Obj], T: list[Obj], x: Obj, y: Obj,
                 camera: tuple[int, int, int, int]) -> tuple[Obj, Obj, Obj]:
    """(err pose_err Q12 px, candidate status, ss = the Q24 px^2 sum of squared residuals) of the pose whose
    rotated corners are rx, ry, rz (Q28 m) and translation T (Q23 m), against the rays x, y (Q28).

    Corners P = R P_plate + T in Q28 m (int64, T << 5 <= 2^36); a corner at z <= 0 makes the candidate
    BEHIND_CAMERA (golden: err inf). Else the projections P / z in Q28 (wide division; one beyond 8 focal
    lengths off axis saturates, a local flag, not the solve's: the candidate is OVERFLOW) minus the rays
    (|r| < 9, Q28 < 2^32), times fx, fy (Q16 <= 2^30: Q44 < 2^62) to Q12 px (< 2^30); the squares sum to ss
    in Q24 px^2 (< 8 * 2^60), err = floor sqrt(ss / 4) in Q12."""
    fxq, fyq, _, _ = camera
    tx, ty, tz = T
    st = Q_LEN - Q_T
    n = x.shape[0]
    local = np.zeros(n, dtype=np.int64)
    front = np.ones(n, dtype=bool)
    for i in range(4):
        front &= np.asarray(rz[i] + (tz << st) > 0, bool)
    ss: Obj = np.zeros(n, dtype=object)
    sr = Q_CAM + Q_RAY - Q_RES
    for i in range(4):
        pz = np.where(front, rz[i] + (tz << st), 1)
        for p_i, q_i, f_i in ((rx[i] + (tx << st), x[:, i], fxq), (ry[i] + (ty << st), y[:, i], fyq)):
            r = div_q_wide(p_i, pz, Q_RAY, local) - q_i
            du = rshift_round(r * f_i, sr)
            ss = ss + du * du
    err = isqrt64(ss >> 2, local)
    cst = np.where(~front, BEHIND_CAMERA, np.where(local != 0, OVERFLOW, OK)).astype(np.int64)
    return np.where(cst == OK, err, 0), cst, ss


def translation_and_error(R: list[Obj], x: Obj, y: Obj, w: int, h: int, camera: tuple[int, int, int, int],
                          fl: I64) -> tuple[list[Obj], Obj, Obj, Obj]:
    """As ippe._translation_and_error: the least-squares T (3 pose_t Q23 arrays) for rotation R, then the
    reprojection: (T, err, candidate status, ss) as `reprojection` gives them."""
    rx, ry, rz = rotate_corners(R, w, h)
    # algebraic residual offsets b = x rz - r (Q28 m, |b| <= 4 m): x rz is Q56, rounded back
    bx = [rshift_round(x[:, i] * rz[i], Q_RAY) - rx[i] for i in range(4)]
    by = [rshift_round(y[:, i] * rz[i], Q_RAY) - ry[i] for i in range(4)]
    # centred rays in Q28 (the mean rounded, |x - mean| <= 2)
    sum_x, sum_y = x.sum(axis=1), y.sum(axis=1)
    xm, ym = rshift_round(sum_x, 2), rshift_round(sum_y, 2)
    xc = [x[:, i] - xm for i in range(4)]
    yc = [y[:, i] - ym for i in range(4)]
    # tz = -sum(xc bx + yc by) / sum(xc^2 + yc^2): Q56 sums of eight products (<= 2^62 and 2^61 for |R| <= 1;
    # checked all the same, since a flagged R may exceed 1), the quotient in metres, Q23 through the wide
    # division; a plate beyond 256 m saturates
    num = _sum_products([(xc[i], bx[i]) for i in range(4)] + [(yc[i], by[i]) for i in range(4)], fl)
    den = _sum_products([(xc[i], xc[i]) for i in range(4)] + [(yc[i], yc[i]) for i in range(4)], fl)
    # (a saturated num of INT64_MIN is negated as INT64_MAX, as the C must; the row is OVERFLOW anyway)
    tz = div_q_wide(np.where(num == fx.INT64_MIN, fx.INT64_MAX, -num), den, Q_T, fl)
    # tx = mean(bx) + mean(x) tz: sum(bx) << 23 and sum(x) tz are both mean-terms in Q53 (<= 2^55, 2^61),
    # rounded back to Q23 once
    sm = Q_LEN + 2  # a Q28 sum of four is its mean in Q30: Q30 x Q23 = Q53, back to Q23
    tx = sat32(rshift_round((sum(bx) << Q_T) + sum_x * tz, sm), fl)
    ty = sat32(rshift_round((sum(by) << Q_T) + sum_y * tz, sm), fl)
    T = [tx, ty, tz]
    err, cst, ss = reprojection(rx, ry, rz, T, x, y, camera)
    return T, err, cst, ss


def prepare(corners: ArrayLike, camera: tuple[int, int, int, int], plate: tuple[int, int]
            ) -> tuple[_Solve, Obj, Obj, Obj, Obj, tuple[int, int, int, int], int, int]:
    """The checks both solvers run first (the C's `prepare`): BAD_INPUT, the quad tests, the rays and their
    range. Returns the batch state, the pixels u, v (Q8) and rays x, y (Q28) (N, 4), and the camera and
    plate (w, h) to solve with."""
    q = np.asarray(corners)
    if q.shape == (4, 2):
        q = q[None]
    if q.ndim != 3 or q.shape[1:] != (4, 2):
        raise ValueError(f"corners must have shape (N, 4, 2) or (4, 2), got {q.shape}")
    n = q.shape[0]
    u, v = _obj(q[..., 0]).reshape(n, 4), _obj(q[..., 1]).reshape(n, 4)
    cf, cfy, ccx, ccy = (int(c) for c in camera)
    cam = (cf, cfy, ccx, ccy)
    w, h = (int(p) for p in plate)
    s = _Solve(n)
    bad = check_inputs(u, v, cam, (w, h))
    s.fail(bad, BAD_INPUT)
    # rows already refused compute on a harmless quad so that their (discarded) arithmetic stays bounded
    safe = np.array([[-64, -32], [64, -32], [64, 32], [-64, 32]], dtype=object)
    u = np.where(bad[:, None], safe[:, 0], u)
    v = np.where(bad[:, None], safe[:, 1], v)
    cls = classify_quad(u, v)
    for code in (COLLINEAR, WRONG_ORDER, NON_CONVEX, EDGE_ON):
        s.fail(cls == code, code)
    if bad.all():
        cam, w, h = (1 << Q_CAM, 1 << Q_CAM, 0, 0), 1 << Q_PLATE, 1 << Q_PLATE
    x, y = normalise(u, v, cam, s.fl)
    lim = MAX_RAY << Q_RAY
    s.fail(np.any((x > lim) | (x < -lim) | (y > lim) | (y < -lim), axis=1) | (s.fl != 0), OVERFLOW)
    return s, u, v, x, y, cam, w, h


def ippe(corners: ArrayLike, camera: tuple[int, int, int, int], plate: tuple[int, int]) -> PoseQ:
    """Both IPPE candidates for quads corners (N, 4, 2) (or (4, 2)) of Q8 ideal pixels TL, TR, BR, BL, camera
    (fx, fy, cx, cy) in Q16 px and plate (width, height) in Q24 m; the better candidate first, as golden
    orders them (lower squared residual sum; on a tie the + candidate). pfcw_pose_ippe_batch's twin.

    Rows that fail: status as golden's PoseStatus (+ OVERFLOW), both candidates R = I, T = 0, err = 0, with
    the candidate status equal to the row's."""
    s, u, v, x, y, cam, wq, hq = prepare(corners, camera, plate)
    n = x.shape[0]
    hh = homography(x, y, wq, hq, s.fl)
    j = jacobian(hh, s.fl)
    Ra, Rb = ippe_rotations(j, hh[2], hh[5], s.fl)
    Ta, ea, sa, ssa = translation_and_error(Ra, x, y, wq, hq, cam, s.fl)
    Tb, eb, sb, ssb = translation_and_error(Rb, x, y, wq, hq, cam, s.fl)
    s.fail(s.fl != 0, OVERFLOW)
    neither = (sa != OK) & (sb != OK)
    s.fail(neither & (sa == BEHIND_CAMERA) & (sb == BEHIND_CAMERA), BEHIND_CAMERA)
    s.fail(neither, OVERFLOW)
    # the better candidate first: b wins only if it is valid and strictly better (or a is invalid)
    swap = (sb == OK) & ((sa != OK) | np.asarray(ssb < ssa, bool))
    good = s.status == OK
    Rs = np.array([[np.where(swap, Rb[k], Ra[k]) for k in range(9)],
                   [np.where(swap, Ra[k], Rb[k]) for k in range(9)]], dtype=object)  # (2, 9, N)
    Ts = np.array([[np.where(swap, Tb[k], Ta[k]) for k in range(3)],
                   [np.where(swap, Ta[k], Tb[k]) for k in range(3)]], dtype=object)  # (2, 3, N)
    es = np.array([np.where(swap, eb, ea), np.where(swap, ea, eb)], dtype=object)
    cs = np.array([np.where(swap, sb, sa), np.where(swap, sa, sb)], dtype=object)
    eye = np.array([1 << Q_ROT if k in (0, 4, 8) else 0 for k in range(9)], dtype=object)
    R_out = np.where(good[None, None, :], Rs, eye[None, :, None]).transpose(2, 0, 1).reshape(n, 2, 3, 3)
    T_out = np.where(good[None, None, :], Ts, 0).transpose(2, 0, 1)
    return PoseQ(status=s.status.copy(), flags=s.flags(),
                 cand_status=np.where(good[None, :], cs, s.status[None, :]).T.astype(np.int64),
                 err=np.where(good[None, :], es, 0).T.astype(np.int64),
                 R=R_out.astype(np.int64), T=T_out.astype(np.int64))


# ---- quantisation of float inputs, and back ---------------------------------------------------------------

def quantise(corners_px: ArrayLike, fx_px: float, fy_px: float, cx_px: float, cy_px: float, width_m: float,
             height_m: float) -> tuple[NDArray[np.int64], tuple[int, int, int, int], tuple[int, int]]:
    """Float inputs rounded to the input formats: corners (N, 4, 2) Q8 px (clipped to int32), camera Q16 px,
    plate Q24 m. The float reference is then fed these values back (dequantise) so that the twin's losses
    measure its arithmetic, not the input rounding."""
    c = np.clip(np.rint(np.asarray(corners_px, dtype=np.float64) * (1 << Q_PX)), fx.INT32_MIN, fx.INT32_MAX)
    cam = tuple(int(round(float(vv) * (1 << Q_CAM))) for vv in (fx_px, fy_px, cx_px, cy_px))
    pl = (int(round(width_m * (1 << Q_PLATE))), int(round(height_m * (1 << Q_PLATE))))
    return c.astype(np.int64), cam, pl  # type: ignore[return-value]


# ---- the paper's solver -------------------------------------------------------------------------------------

_rshift_round_by = np.frompyfunc(fx.rshift_round, 2, 1)  # per-element shift counts


def unit3(v: list[Obj], fl: I64) -> list[Obj]:
    """v / |v| in pose_rot Q30 for an int64 3-vector (|v_i| < 2^62) of any scale: block-normalised first (one
    rounding right shift bringing the largest |v_i| to at most 2^30, so the squares sum below 2^62), then the
    floor square root and a rounded div_q per entry; a zero vector divides by zero (FX_DIV_ZERO)."""
    am = np.maximum(np.maximum(np.abs(v[0]), np.abs(v[1])), np.abs(v[2]))
    k = np.maximum(np.frompyfunc(lambda m: int(m).bit_length(), 1, 1)(am) - 30, 0)
    vn = [_rshift_round_by(e, k) for e in v]
    nrm = isqrt64(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2], fl)
    return [div_q(e, nrm, Q_ROT, fl) for e in vn]


def rotation_from_edges(a: list[Obj], b: list[Obj], fl: I64) -> list[Obj]:
    """paper.rotation_from_edges for unit edge directions a, b (Q30): c, d the unit bisectors, columns
    x = (c + d) / sqrt 2, y = (c - d) / sqrt 2 (sqrt 2 as the floor square root of 2 in Q30, rounded
    divisions), z = x cross y (Q60 rounded to Q30); row-major."""
    c = unit3([a[i] + b[i] for i in range(3)], fl)
    d = unit3([a[i] - b[i] for i in range(3)], fl)
    sqrt2 = fx.isqrt64(2 << (2 * Q_ROT), fx.FxFlags())
    xv = [div_q(c[i] + d[i], sqrt2, Q_ROT, fl) for i in range(3)]
    yv = [div_q(c[i] - d[i], sqrt2, Q_ROT, fl) for i in range(3)]
    zv = [sat32(rshift_round(xv[(i + 1) % 3] * yv[(i + 2) % 3] - xv[(i + 2) % 3] * yv[(i + 1) % 3], Q_ROT), fl)
          for i in range(3)]
    return [xv[0], yv[0], zv[0], xv[1], yv[1], zv[1], xv[2], yv[2], zv[2]]


def paper_pose(u: Obj, v: Obj, x: Obj, y: Obj, w: int, h: int, fl: I64) -> tuple[list[Obj], list[Obj]]:
    """paper.solve_paper's pose (R row-major Q30, T Q23 m) from a quad that passed the tests: its Q8 pixels
    u, v and its rays x, y (Q28).

    The diagonals cross at s along d1 = q3 - q1 and u along d2 = q4 - q2: s = (r x d2) / D, u = (r x d1) / D
    with r = q2 - q1. These ratios are the same in pixels as in rays (an affine map), so they come from the
    exact Q8 pixel cross products of classify_quad (<= 2^43), divided once into Q30 (in (0, 1) for a convex
    quad): the rays' Q28 rounding would otherwise reach the depths, which the paper's method amplifies by
    range / plate size. The depth ratios t_i / t5 = 2 (1 - s), 2 (1 - u), 2 s, 2 u are those Q30 numbers read
    as Q29, exactly."""
    pd1x, pd1y = u[:, 2] - u[:, 0], v[:, 2] - v[:, 0]
    pd2x, pd2y = u[:, 3] - u[:, 1], v[:, 3] - v[:, 1]
    prx, pry = u[:, 1] - u[:, 0], v[:, 1] - v[:, 0]
    D = pd1x * pd2y - pd1y * pd2x
    sp = div_q_wide(prx * pd2y - pry * pd2x, D, Q_ROT, fl)
    up = div_q_wide(prx * pd1y - pry * pd1x, D, Q_ROT, fl)
    one_r = 1 << Q_ROT
    ratio = [one_r - sp, one_r - up, sp, up]
    # the centre's ray q5 = q1 + s d1 in Q29 (s d1: Q30 x Q28 = Q58, rounded to Q29; 2 x1 is x1 in Q29)
    d1x, d1y = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0]
    s5 = Q_ROT + Q_RAY - Q_RATIO
    x5 = 2 * x[:, 0] + rshift_round(sp * d1x, s5)
    y5 = 2 * y[:, 0] + rshift_round(sp * d1y, s5)
    # scale: t5 = l / |e|, e = a1 p1 - p5 = (1 - 2 s) p1 - s d1 written without the cancellation of a1 p1
    # against p5 (both ~|p1|, e only ~plate / range): Q30 x Q28 = Q58 sums (<= 2^60) rounded once to Q29, the
    # z row 1 - 2 s = 2^29 - s exactly in Q29; |e|^2 a checked Q58 sum (<= 27 * 2^58), its floor root Q29
    c1 = one_r - 2 * sp
    ex = rshift_round(c1 * x[:, 0] - sp * d1x, s5)
    ey = rshift_round(c1 * y[:, 0] - sp * d1y, s5)
    ez = (1 << Q_RATIO) - sp
    en = isqrt64(_sum_products([(ex, ex), (ey, ey), (ez, ez)], fl), fl)
    # l, the half diagonal: w^2 + h^2 is Q48, << 8 is Q56, its floor square root the full diagonal in Q28,
    # which is the half diagonal in Q29 exactly
    half_diag = fx.isqrt64((w * w + h * h) << (2 * Q_RAY - 2 * Q_PLATE), fx.FxFlags())
    # t5 = half_diag (Q29 m) / |e| (Q29) in Q23 m (div_q, |num| < 2^31); T = t5 (x5, y5, 1): Q23 x Q29 back to Q23
    t5 = div_q(np.full(x.shape[0], half_diag, dtype=object), en, Q_T, fl)
    T = [sat32(rshift_round(t5 * x5, Q_RATIO), fl), sat32(rshift_round(t5 * y5, Q_RATIO), fl), t5]
    # edge directions P2 - P1 and P4 - P1 without the common scale t5: ratio_i p_i - ratio_1 p1, Q29 x Q28 = Q57
    # (each <= 2^59), the z row (ratio_i - ratio_1) << 28 in the same Q57
    edges = [unit3([ratio[i] * x[:, i] - ratio[0] * x[:, 0], ratio[i] * y[:, i] - ratio[0] * y[:, 0],
                    (ratio[i] - ratio[0]) << Q_RAY], fl) for i in (1, 3)]
    R = rotation_from_edges(edges[0], edges[1], fl)
    return R, T


def paper(corners: ArrayLike, camera: tuple[int, int, int, int], plate: tuple[int, int]) -> PoseQ:
    """The paper's pose for quads corners (N, 4, 2) of Q8 ideal pixels, camera Q16 px, plate Q24 m, as
    golden/pose/paper.py: one candidate (slot 0; slot 1 NO_CANDIDATE), BEHIND_CAMERA when it puts a corner
    at z <= 0, OVERFLOW on a sticky flag or when its reprojection leaves the residual range. Failed rows as
    ippe(). pfcw_pose_paper_batch's twin."""
    s, u, v, x, y, cam, wq, hq = prepare(corners, camera, plate)
    n = x.shape[0]
    R, T = paper_pose(u, v, x, y, wq, hq, s.fl)
    rx, ry, rz = rotate_corners(R, wq, hq)
    err, cst, _ = reprojection(rx, ry, rz, T, x, y, cam)
    s.fail(s.fl != 0, OVERFLOW)
    s.fail(cst == BEHIND_CAMERA, BEHIND_CAMERA)
    s.fail(cst == OVERFLOW, OVERFLOW)
    good = s.status == OK
    eye = np.eye(3, dtype=np.int64) << Q_ROT
    R_out = np.broadcast_to(eye, (n, 2, 3, 3)).copy()
    R_out[:, 0] = np.where(good[:, None, None], np.stack(R, axis=-1).reshape(n, 3, 3).astype(np.int64), eye)
    T_out = np.zeros((n, 2, 3), dtype=np.int64)
    T_out[:, 0] = np.where(good[:, None], np.stack(T, axis=-1).astype(np.int64), 0)
    cand = np.stack([s.status, np.where(good, NO_CANDIDATE, s.status)], axis=1)
    e = np.stack([np.where(good, err, 0).astype(np.int64), np.zeros(n, dtype=np.int64)], axis=1)
    return PoseQ(status=s.status.copy(), flags=s.flags(), cand_status=cand, err=e, R=R_out, T=T_out)

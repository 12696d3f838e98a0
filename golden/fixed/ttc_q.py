"""Time to collision in fixed point: the bit-true twin of firmware/src/ttc.c (same names without pfcw_ttc_).

Mirrors golden.ttc (the float specification): (a) range / closing speed, (b) the scale filter's closing rate
referred to the body origin, their inverse-variance fusion, (c) the enhanced TTC on the fused rate with the
relative acceleration over range, and the combination rule. Everything is carried as the closing rate
rho = 1 / TTC (format ttc_rate, Q24 1/s), as in golden; TTCs are ttc_time (Q16 s).

Formats (golden/formats/dsp/ttc.yaml, track.yaml) and the bounds that keep every int64 product exact:
- rates, relative accelerations A = a / d and their sigmas: ttc_rate Q24, clamped to +-TTC_RATE_LIMIT (2^30,
  64 1/s: a TTC of 16 ms) with FX_SATURATED, so a product of two of them is < 2^60;
- the range TTC's variance inputs (track_var Q16) are clamped to [0, TTC_VAR_LIMIT] (2^10 m^2, ten times the
  largest a track reports at 100 m), so rho^2 var stays below 2^62;
- max_ttc_s is at most TTC_MAX_TTC_LIMIT_S (64 s), so t, t^2 / 2 and their products with sigmas fit.
Where golden has math.inf (a TTC or sigma that is not valid), the twin has TTC_TIME_INF and an explicit flag
(has_rate, accel_known, closing_rate_known): the status and flags, not the value, say what is usable.

Deviations from golden.ttc, all outside a Kalman track's normal life: a track without scale filters gives (b)
TOO_FEW_SAMPLES (golden would fit a line through log w over a window: the firmware's tracker always has the
filters); ranges at or below TTC_MIN_RANGE_UM are bad_input for (b) and (c) as in golden, while (a) keeps
computing (as golden) with its rate clamped.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, fields
from typing import Any

from golden.fixed.fxmath import (
    FX_SATURATED,
    INT32_MAX,
    FxFlags,
    div_q,
    isqrt64,
    rshift_round,
)
from golden.formats import TABLE

_S = TABLE.enum("ttc_status")
OK = _S.value("ok")
NO_CLOSING = _S.value("no_closing")
NO_COLLISION = _S.value("no_collision")
TOO_FEW_SAMPLES = _S.value("too_few_samples")
BAD_INPUT = _S.value("bad_input")
_C = TABLE.enum("ttc_call")
CALL_OK = _C.value("ok")
CALL_NULL_ARG = _C.value("null_arg")
CALL_BAD_CONFIG = _C.value("bad_config")

RATE_Q = TABLE.q("ttc_rate").frac_bits  # 24
TIME_Q = TABLE.q("ttc_time").frac_bits  # 16
GAIN_Q = TABLE.q("ttc_gain").frac_bits  # 16
RATIO_Q = TABLE.q("ttc_ratio").frac_bits  # 30
POS_Q = TABLE.q("track_pos").frac_bits  # 16 (also track_speed, track_accel, track_var)
SPEED_Q = TABLE.q("track_speed").frac_bits
ACCEL_Q = TABLE.q("track_accel").frac_bits
VAR_Q = TABLE.q("track_var").frac_bits
TRATE_Q = TABLE.q("track_rate").frac_bits  # 24
TRATE_VAR_Q = TABLE.q("track_rate_var").frac_bits  # 28
TIME_INF = TABLE.const("TTC_TIME_INF")
RATE_LIMIT = TABLE.const("TTC_RATE_LIMIT")
VAR_LIMIT = TABLE.const("TTC_VAR_LIMIT")
MAX_TTC_LIMIT_S = TABLE.const("TTC_MAX_TTC_LIMIT_S")
MIN_RANGE_UM = TABLE.const("TTC_MIN_RANGE_UM")


# ---- the message layouts of the formats table, shared by the tests and the other twins ----------------------

def pack(message: str, obj: Any) -> bytes:
    """obj's fields (attributes named like the message's fields) as the message's little-endian bytes."""
    m = TABLE.message(message)
    fmt = "<" + "".join(f.struct_code for f in m.fields)
    return struct.pack(fmt, *(int(getattr(obj, f.name)) for f in m.fields))


def unpack(message: str, data: bytes) -> dict[str, int]:
    """The message's fields by name, from its bytes."""
    m = TABLE.message(message)
    fmt = "<" + "".join(f.struct_code for f in m.fields)
    return dict(zip((f.name for f in m.fields), struct.unpack(fmt, data[:m.bytes]), strict=True))


def first_difference(message: str, got: bytes, want: bytes) -> str | None:
    """The first field (in layout order) whose bytes differ, with both values, or None when equal."""
    a, b = unpack(message, got), unpack(message, want)
    for f in TABLE.message(message).fields:
        if a[f.name] != b[f.name]:
            return f"{message}.{f.name}: C {a[f.name]} != twin {b[f.name]}"
    return None


def to_q(x: float, frac: int, lo: int = -(1 << 31), hi: int = INT32_MAX) -> int:
    """A float as a fixed-point integer, rounded to nearest (ties up) and clamped: for converters only."""
    if x != x:  # NaN: no value; callers mark it with a flag
        return 0
    if x == float("inf") or x * (1 << frac) >= hi:
        return hi
    if x == float("-inf") or x * (1 << frac) <= lo:
        return lo
    return max(lo, min(hi, int((x * (1 << frac) + 0.5) // 1)))


# ---- configuration and estimates -----------------------------------------------------------------------------

@dataclass
class TtcConfigQ:
    """pfcw_ttc_config_t (message ttc_config)."""

    max_ttc_s: int  # ttc_time
    accel_significance_sigma: int  # ttc_gain
    use_range: int
    use_scale: int

    @classmethod
    def from_golden(cls, c: Any) -> TtcConfigQ:
        """From a golden.ttc.TtcConfig (its numbers, rounded to the formats)."""
        return cls(to_q(c.max_ttc_s, TIME_Q), to_q(c.accel_significance_sigma, GAIN_Q), int(c.use_range),
                   int(c.use_scale))


def config_ok(c: TtcConfigQ) -> bool:
    """The stated ranges: 0 < max_ttc_s <= TTC_MAX_TTC_LIMIT_S, 0 <= significance <= 64, a source in use."""
    return (0 < c.max_ttc_s <= MAX_TTC_LIMIT_S << TIME_Q and 0 <= c.accel_significance_sigma <= 64 << GAIN_Q
            and c.use_range in (0, 1) and c.use_scale in (0, 1) and (c.use_range or c.use_scale))


@dataclass
class TtcEstimateQ:
    """pfcw_ttc_estimate_t: golden TtcEstimate; value_s / sigma_s are TIME_INF unless status is OK."""

    status: int
    value_s: int  # ttc_time
    sigma_s: int  # ttc_time
    rate_hz: int  # ttc_rate
    rate_sigma_hz: int  # ttc_rate
    has_rate: int  # 1: usable for fusion (golden TtcEstimate.has_rate)


def unusable(status: int) -> TtcEstimateQ:
    return TtcEstimateQ(status, TIME_INF, TIME_INF, 0, 0, 0)


def clamp_rate(x: int, fl: FxFlags) -> int:
    """A rate, acceleration or sigma into +-TTC_RATE_LIMIT (FX_SATURATED when clamped): the products below
    rely on it."""
    if x > RATE_LIMIT:
        fl.set(FX_SATURATED)
        return RATE_LIMIT
    if x < -RATE_LIMIT:
        fl.set(FX_SATURATED)
        return -RATE_LIMIT
    return x


def min_rate(c: TtcConfigQ, fl: FxFlags) -> int:
    """1 / max_ttc_s in ttc_rate: (2^16 << 24) / max_ttc (Q16 / Q16 -> Q24), rounded to nearest."""
    return div_q(1 << TIME_Q, c.max_ttc_s, RATE_Q, fl)


def from_rate(rate: int, rate_sigma: int, rmin: int, fl: FxFlags) -> TtcEstimateQ:
    """golden _from_rate: NO_CLOSING unless rate > 1 / max_ttc; else TTC = 1 / rate, sigma = sigma_rate /
    rate^2. rate and rate_sigma are clamped ttc_rate (Q24); rate > rmin > 0 here."""
    if not rate > rmin:
        return TtcEstimateQ(NO_CLOSING, TIME_INF, TIME_INF, rate, rate_sigma, 1)
    # 1 / rate: Q24 1 = 2^24, (2^24 << 16) / rate -> Q16 s; rate > 1 / 64 s, so the TTC < 64 s fits
    value = div_q(1 << RATE_Q, rate, TIME_Q, fl)
    # sigma / rate^2 in two divisions (the square would not fit beside the shift): sigma / rate is a
    # dimensionless Q16 (saturated, as is the quotient: a huge sigma is only ever compared with a
    # threshold), then / rate -> Q16 s
    q1 = div_q(rate_sigma, rate, GAIN_Q, fl)
    sigma = div_q(q1, rate, RATE_Q, fl)
    return TtcEstimateQ(OK, value, sigma, rate, rate_sigma, 1)


def from_range(range_q: int, closing_q: int, var_range: int, var_speed: int, cov: int, rmin: int,
               fl: FxFlags) -> TtcEstimateQ:
    """(a) golden ttc_from_range. range track_pos (Q16 m), closing speed track_speed (Q16 m/s), variances and
    covariance track_var (Q16). rho = v / d; var_rho = (var_v - 2 rho cov + rho^2 var_d) / d^2, the same
    first-order propagation as golden's (var_v / d^2 + v^2 var_d / d^4 - 2 v cov / d^3) regrouped so that
    no term needs d^4."""
    if range_q <= 0:
        return unusable(BAD_INPUT)
    # rho: Q16 / Q16 << 24 -> Q24, clamped
    rho = clamp_rate(div_q(closing_q, range_q, RATE_Q, fl), fl)
    # variances into [0, VAR_LIMIT] (a covariance into +-VAR_LIMIT): rho^2 (<= 2^36 in Q24) x 2^26 <= 2^62
    vd = min(max(var_range, 0), VAR_LIMIT)
    vv = min(max(var_speed, 0), VAR_LIMIT)
    cv = min(max(cov, -VAR_LIMIT), VAR_LIMIT)
    rho2 = rshift_round(rho * rho, RATE_Q)  # Q48 -> Q24, <= 2^36
    t3 = rshift_round(rho2 * vd, RATE_Q)  # Q24 x Q16 = Q40 -> Q16 (m^2/s^2)
    t2 = rshift_round(rho * cv, RATE_Q)  # Q24 x Q16 -> Q16, |.| <= 2^32
    num = vv - 2 * t2 + t3  # Q16 m^2/s^2, |.| < 2^39; rounding may leave it just below 0
    num = max(num, 0)
    # sigma_rho = sqrt(num) / d: sqrt of Q16 -> isqrt(num << 16) is Q16 (m/s, < 2^28); / d -> Q24, clamped
    s = isqrt64(num << POS_Q, fl)
    sig = clamp_rate(div_q(s, range_q, RATE_Q, fl), fl)
    return from_rate(rho, sig, rmin, fl)


def to_body_origin(e: TtcEstimateQ, x_q: int, cam_x_q: int, rmin: int, fl: FxFlags) -> TtcEstimateQ:
    """golden to_body_origin: rho_origin = rho_camera |x - x_cam| / |x|, for |x| > 0.1 m."""
    if not e.has_rate:
        return e
    ax = abs(x_q)
    if not ax > _min_range_q():
        return unusable(BAD_INPUT)
    k = _ratio_k(abs(x_q - cam_x_q), ax, fl)
    # Q24 x Q24 -> Q24; |rate| <= 2^30 and k <= 2^30, product <= 2^60
    rate = clamp_rate(rshift_round(e.rate_hz * k, RATE_Q), fl)
    sig = clamp_rate(rshift_round(e.rate_sigma_hz * k, RATE_Q), fl)
    return from_rate(rate, sig, rmin, fl)


def _min_range_q() -> int:
    """TTC_MIN_RANGE_UM in track_pos, truncated: (um << 16) / 10^6."""
    return (MIN_RANGE_UM << POS_Q) // 1_000_000


def _ratio_k(num: int, den: int, fl: FxFlags) -> int:
    """num / den (both track_pos, den > 0) as a Q24 factor, clamped to TTC_RATE_LIMIT (k = depth / range is
    within a few per cent of 1 in use; the clamp only guards the products)."""
    return clamp_rate(div_q(num, den, RATE_Q, fl), fl)


def fuse(a: TtcEstimateQ, b: TtcEstimateQ, rmin: int, fl: FxFlags) -> TtcEstimateQ:
    """golden fuse: inverse-variance weighted mean of two closing rates. With va, vb the variances (Q48, each
    <= 2^60) the fused rate is written as rate = ra + alpha (rb - ra) with
    alpha = va / (va + vb) in Q30; the fused sigma is sqrt(va vb / (va + vb)) = s_small x sqrt(v_big / sum),
    taken on the smaller sigma so the square root's argument is in [1/2, 1] (precise)."""
    have = [e for e in (a, b) if e.has_rate and e.rate_sigma_hz > 0]
    exact = [e for e in (a, b) if e.has_rate and e.rate_sigma_hz == 0]
    if exact:  # a noise-free input dominates, as in golden
        return from_rate(exact[0].rate_hz, 0, rmin, fl)
    if not have:
        for e in (a, b):
            if e.status == BAD_INPUT:
                return unusable(BAD_INPUT)
        return unusable(TOO_FEW_SAMPLES)
    if len(have) == 1:  # one source: its own rate and sigma (golden's sums reduce to them)
        return from_rate(have[0].rate_hz, have[0].rate_sigma_hz, rmin, fl)
    va = a.rate_sigma_hz * a.rate_sigma_hz  # Q48, sigma <= 2^30 so <= 2^60
    vb = b.rate_sigma_hz * b.rate_sigma_hz
    tot = va + vb  # <= 2^61
    # normalise so the numerator of the Q30 division is below 2^32 (div_q needs < 2^(62-30)); truncating
    # shifts keep 31 significant bits of the sum
    n = max(0, tot.bit_length() - 32)
    alpha = div_q(va >> n, tot >> n, RATIO_Q, fl)  # weight of b in Q30, in [0, 2^30]
    rate = a.rate_hz + rshift_round((b.rate_hz - a.rate_hz) * alpha, RATIO_Q)  # diff <= 2^31, x 2^30
    if va <= vb:
        # sigma = sigma_a sqrt(vb / tot), vb / tot = 1 - alpha in [1/2, 1]
        root = isqrt64(((1 << RATIO_Q) - alpha) << RATIO_Q, fl)  # Q60 -> Q30
        sig = rshift_round(a.rate_sigma_hz * root, RATIO_Q)
    else:
        root = isqrt64(alpha << RATIO_Q, fl)
        sig = rshift_round(b.rate_sigma_hz * root, RATIO_Q)
    return from_rate(clamp_rate(rate, fl), clamp_rate(sig, fl), rmin, fl)


def ettc_from_rate(rate: TtcEstimateQ, accel: int, accel_sigma: int, corr: int, c: TtcConfigQ, rmin: int,
                   fl: FxFlags) -> TtcEstimateQ:
    """golden ettc_from_rate (with ttc_enhanced at d = 1): smallest positive root t of 0.5 A t^2 + rho t - 1 = 0,
    t = 2 / (rho + s), s = sqrt(rho^2 + 2 A). sigma_t = sqrt((t s_r)^2 + (t^2/2 s_A)^2 + 2 c (t s_r)(t^2/2 s_A))
    / |A t + rho|, and |A t + rho| = s exactly (so golden's denominator is the root already computed).
    accel, accel_sigma: ttc_rate (Q24 1/s^2), clamped; corr: the rate-A correlation, ttc_ratio (Q30)."""
    if not rate.has_rate:
        return rate
    rho = rate.rate_hz
    if rho <= 0 and accel <= 0:
        return unusable(NO_CLOSING)
    # disc = rho^2 + 2 A: Q48, |rho| and |A| <= 2^30 so < 2^61
    disc = rho * rho + accel * (1 << (RATE_Q + 1))
    if disc < 0:
        return unusable(NO_COLLISION)
    s = isqrt64(disc, fl)  # Q24, floor
    den = rho + s  # Q24, > 0 in exact arithmetic; the floor of s may make it 0 for a vanishing A
    if den <= 0:
        return unusable(NO_CLOSING)  # t = 2 / den is beyond any max_ttc_s
    # t = 2 / den: (2^25 << 16) / den -> Q16 s, saturated (then beyond max_ttc_s)
    t = div_q(2 << RATE_Q, den, TIME_Q, fl)
    if t > c.max_ttc_s:
        return unusable(NO_CLOSING)
    # Jacobians: t (Q16 s, < 2^22) and t^2 / 2 (Q32 -> Q16 with the halving in the shift, < 2^27)
    ja = rshift_round(t * t, TIME_Q + 1)
    # e1 = t s_r, e2 = t^2 / 2 s_A: Q16 x Q24 -> Q24 dimensionless (products < 2^58), clamped to 2^30
    # (sigma_t * s >= 64 is hopeless anyway) so the sum of squares and cross term stays <= 2^62
    e1 = _clamp_e(rshift_round(t * rate.rate_sigma_hz, TIME_Q), fl)
    e2 = _clamp_e(rshift_round(ja * accel_sigma, TIME_Q), fl)
    m = rshift_round(e1 * corr, RATIO_Q)  # c e1, Q24, |.| <= 2^30
    var = e1 * e1 + e2 * e2 + 2 * m * e2  # Q48, < 2^62
    var = max(var, 0)
    root = isqrt64(var, fl)  # Q24
    if s == 0:  # sqrt(disc) vanished: the sigma is unbounded
        fl.set(FX_SATURATED)
        sigma = TIME_INF
    else:
        sigma = div_q(root, s, TIME_Q, fl)  # Q24 / Q24 << 16 -> Q16 s
    # the rate of the enhanced model: 1 / t and sigma / t^2 (as from_rate, in two divisions)
    r = div_q(1 << TIME_Q, t, RATE_Q, fl)  # Q16 / Q16 << 24 -> Q24
    q1 = div_q(sigma, t, TIME_Q, fl)  # Q16 / Q16 << 16 -> Q16 dimensionless
    rs = clamp_rate(div_q(q1, t, RATE_Q, fl), fl)  # Q16 / Q16 << 24 -> Q24 1/s
    return TtcEstimateQ(OK, t, sigma, clamp_rate(r, fl), rs, 1)


def _clamp_e(x: int, fl: FxFlags) -> int:
    lim = 1 << 30
    if x > lim:
        fl.set(FX_SATURATED)
        return lim
    return x


# ---- the track input and the combination rule ----------------------------------------------------------------

@dataclass
class TrackStateQ:
    """pfcw_track_state_t (message track_state): what the TTC and warning stages read from a track."""

    time_us: int
    age_us: int
    track_id: int
    confirmed: int
    measured: int
    key: int
    age_frames: int
    hits: int
    misses: int
    has_scale: int
    x_m: int
    y_m: int
    z_m: int
    vx_mps: int
    ax_mps2: int
    vy_mps: int
    yaw_rad: int
    yaw_rate_rps: int
    var_x: int
    var_vx: int
    cov_x_vx: int
    var_ax: int
    var_y: int
    var_yaw: int
    yaw_score: int
    camera_x_m: int
    width_noise_px: int
    scale_rate_hz: int
    var_scale_rate: int
    scale_ca_rate_hz: int
    var_scale_ca_rate: int
    scale_accel_hz2: int
    var_scale_accel: int
    cov_scale_ca_rate_accel: int

    @classmethod
    def from_golden(cls, t: Any, key: int = 0) -> TrackStateQ:
        """From a golden.track.TrackState, every number rounded to its format (NaN scale fields: has_scale 0)."""
        ang = TABLE.q("track_angle").frac_bits
        scale = all(v == v for v in (t.scale_rate_hz, t.var_scale_rate, t.scale_ca_rate_hz, t.var_scale_ca_rate,
                                     t.scale_accel_hz2, t.var_scale_accel, t.cov_scale_ca_rate_accel))

        def sq(v: float, f: int) -> int:
            return to_q(v, f) if scale else 0

        return cls(
            time_us=round(t.time_s * 1e6), age_us=round(t.age_s * 1e6), track_id=t.track_id,
            confirmed=int(t.confirmed), measured=int(t.measured), key=key, age_frames=t.age_frames, hits=t.hits,
            misses=t.misses, has_scale=int(scale), x_m=to_q(t.x_m, POS_Q), y_m=to_q(t.y_m, POS_Q),
            z_m=to_q(t.z_m, POS_Q), vx_mps=to_q(t.vx_mps, SPEED_Q), ax_mps2=to_q(t.ax_mps2, ACCEL_Q),
            vy_mps=to_q(t.vy_mps, SPEED_Q), yaw_rad=to_q(t.yaw_rad, ang), yaw_rate_rps=to_q(t.yaw_rate_rps, ang),
            var_x=to_q(t.var_x, VAR_Q), var_vx=to_q(t.var_vx, VAR_Q), cov_x_vx=to_q(t.cov_x_vx, VAR_Q),
            var_ax=to_q(t.var_ax, VAR_Q), var_y=to_q(t.var_y, VAR_Q),
            var_yaw=to_q(t.var_yaw, TABLE.q("track_angle_var").frac_bits),
            yaw_score=to_q(t.yaw_score, TABLE.q("track_score").frac_bits), camera_x_m=to_q(t.camera_x_m, POS_Q),
            width_noise_px=to_q(t.width_noise_px, TABLE.q("track_px").frac_bits) if t.width_noise_px == t.width_noise_px
            else 0,
            scale_rate_hz=sq(t.scale_rate_hz, TRATE_Q), var_scale_rate=sq(t.var_scale_rate, TRATE_VAR_Q),
            scale_ca_rate_hz=sq(t.scale_ca_rate_hz, TRATE_Q), var_scale_ca_rate=sq(t.var_scale_ca_rate, TRATE_VAR_Q),
            scale_accel_hz2=sq(t.scale_accel_hz2, TRATE_Q), var_scale_accel=sq(t.var_scale_accel, TRATE_VAR_Q),
            cov_scale_ca_rate_accel=sq(t.cov_scale_ca_rate_accel, TRATE_VAR_Q))

    def range_q(self) -> int:
        """|x| (track_pos); |INT32_MIN| is clamped to INT32_MAX."""
        return min(abs(self.x_m), INT32_MAX)

    def closing_speed_q(self) -> int:
        """-vx ahead, vx behind (track_speed), clamped to int32."""
        return min(-self.vx_mps, INT32_MAX) if self.x_m >= 0 else self.vx_mps

    def closing_accel_q(self) -> int:
        return min(-self.ax_mps2, INT32_MAX) if self.x_m >= 0 else self.ax_mps2


@dataclass
class TtcResultQ:
    """pfcw_ttc_result_t (message ttc_result)."""

    range: TtcEstimateQ
    scale: TtcEstimateQ
    fused: TtcEstimateQ
    enhanced: TtcEstimateQ
    best: TtcEstimateQ
    accel_significant: int
    accel_known: int
    accel_over_range_hz2: int
    accel_over_range_sigma_hz2: int
    closing_rate_known: int
    closing_rate_hz: int
    closing_rate_sigma_hz: int
    flags: int

    def flat(self) -> dict[str, int]:
        """Fields named as in the ttc_result message."""
        out: dict[str, int] = {}
        for name in ("range", "scale", "fused", "enhanced", "best"):
            e = getattr(self, name)
            for f in fields(TtcEstimateQ):
                out[f"{name}_{f.name}"] = getattr(e, f.name)
        for f in fields(self):
            if f.type == "int":
                out[f.name] = getattr(self, f.name)
        return out

    def to_bytes(self) -> bytes:
        return pack("ttc_result", _Attrs(self.flat()))


class _Attrs:
    def __init__(self, d: dict[str, int]) -> None:
        self.__dict__.update(d)


def _sqrt_var_rate(v: int, fl: FxFlags) -> int:
    """sqrt of a track_rate_var (Q28) as a ttc_rate sigma (Q24): isqrt(v << 28) is Q28, rounded down 4 bits."""
    return clamp_rate(rshift_round(isqrt64(max(v, 0) << TRATE_VAR_Q, fl), TRATE_VAR_Q - RATE_Q), fl)


def for_track(tr: TrackStateQ, c: TtcConfigQ) -> tuple[int, TtcResultQ | None]:
    """golden ttc_for_track: (CALL_OK, result), or (CALL_BAD_CONFIG, None)."""
    if not config_ok(c):
        return CALL_BAD_CONFIG, None
    return CALL_OK, _for_track(tr, c, FxFlags())


def _for_track(tr: TrackStateQ, c: TtcConfigQ, fl: FxFlags) -> TtcResultQ:
    """golden ttc_for_track, step for step (module docstring of golden.ttc for the rule)."""
    rmin = min_rate(c, fl)
    d = tr.range_q()
    # (a): cov(range, closing) = -cov(x, vx) ahead and behind alike
    a = from_range(d, tr.closing_speed_q(), tr.var_x, tr.var_vx, -tr.cov_x_vx, rmin, fl)
    # (b): the constant-velocity scale filter's rate (track_rate Q24 = ttc_rate Q24) with the sigma of its
    # variance; no scale filter: TOO_FEW_SAMPLES (module docstring)
    if tr.has_scale and tr.var_scale_rate >= 0:
        rate_b = clamp_rate(tr.scale_rate_hz * (1 << (RATE_Q - TRATE_Q)), fl)
        b_cam = from_rate(rate_b, _sqrt_var_rate(tr.var_scale_rate, fl), rmin, fl)
    else:
        b_cam = unusable(TOO_FEW_SAMPLES)
    b = to_body_origin(b_cam, tr.x_m, tr.camera_x_m, rmin, fl)
    fused = fuse(a if c.use_range else unusable(TOO_FEW_SAMPLES), b if c.use_scale else unusable(TOO_FEW_SAMPLES),
                 rmin, fl)
    cv_known = fused.has_rate
    cv = (fused.rate_hz, fused.rate_sigma_hz) if cv_known else (0, 0)

    def result(enh: TtcEstimateQ, best: TtcEstimateQ, sig: int, known: int, acc: int, acc_sig: int,
               rate: tuple[int, int], rate_known: int) -> TtcResultQ:
        return TtcResultQ(a, b, fused, enh, best, sig, known, acc, acc_sig, rate_known, rate[0], rate[1], fl.bits)

    if not d > _min_range_q():
        return result(unusable(BAD_INPUT), fused, 0, 0, 0, 0, cv, int(cv_known))
    # the (rate, A) source: the constant-acceleration scale filter referred to the body origin by
    # k = depth / range; the range filter only without it. Kept as (rate, sigma_r, A, sigma_A, correlation):
    # k^2 scales the covariance and cancels in the correlation.
    src: tuple[int, int, int, int, int] | None = None  # rate, sigma rate, A, sigma A (ttc_rate), corr (Q30)
    if c.use_scale and tr.has_scale and tr.var_scale_ca_rate >= 0 and tr.var_scale_accel >= 0:
        k = _ratio_k(abs(tr.x_m - tr.camera_x_m), d, fl)
        vr, va, cov = tr.var_scale_ca_rate, tr.var_scale_accel, tr.cov_scale_ca_rate_accel
        rate_s = clamp_rate(rshift_round(tr.scale_ca_rate_hz * k, RATE_Q), fl)  # Q24 x Q24 -> Q24
        acc_s = clamp_rate(rshift_round(tr.scale_accel_hz2 * k, RATE_Q), fl)
        if k == 0 or (vr == 0 and va == 0):
            src = (rate_s, 0, acc_s, 0, 0)  # noise-free (golden: dominates)
        elif vr * va - cov * cov > 0:  # golden _combine: an information matrix needs det > 0 (Q56, exact)
            sr = clamp_rate(rshift_round(_sqrt_var_rate(vr, fl) * k, RATE_Q), fl)
            sa = clamp_rate(rshift_round(_sqrt_var_rate(va, fl) * k, RATE_Q), fl)
            # correlation cov / sqrt(vr va): sqrt of the Q56 product is Q28, cov / it -> Q30, clamped to +-1
            corr = div_q(cov, isqrt64(vr * va, fl), RATIO_Q, fl)
            src = (rate_s, sr, acc_s, sa, max(-(1 << RATIO_Q), min(1 << RATIO_Q, corr)))
        else:  # a singular covariance: golden's _combine has no information matrix to invert
            return result(unusable(TOO_FEW_SAMPLES), fused, 0, 0, 0, 0, cv, int(cv_known))
    elif c.use_range and a.has_rate:
        # (a)'s rate, A = closing accel / d (Q16 / Q16 << 24), sigma_A = sqrt(var_ax) / d, uncorrelated
        acc = clamp_rate(div_q(tr.closing_accel_q(), d, RATE_Q, fl), fl)
        sa = clamp_rate(div_q(isqrt64(max(tr.var_ax, 0) << VAR_Q, fl), d, RATE_Q, fl), fl)
        if a.rate_sigma_hz == 0 and sa == 0:
            src = (a.rate_hz, 0, acc, 0, 0)
        elif a.rate_sigma_hz > 0 and sa > 0:
            src = (a.rate_hz, a.rate_sigma_hz, acc, sa, 0)
    if src is None:
        return result(unusable(TOO_FEW_SAMPLES), fused, 0, 0, 0, 0, cv, int(cv_known))
    rate_e, sig_r, acc, sig_a, corr = src
    # significant: |A| > k_sig sigma_A (Q16 x Q24 -> Q24)
    significant = abs(acc) > rshift_round(c.accel_significance_sigma * sig_a, GAIN_Q)
    enhanced = ettc_from_rate(from_rate(rate_e, sig_r, rmin, fl), acc, sig_a, corr, c, rmin, fl)
    use_enhanced = significant and fused.has_rate
    best = enhanced if use_enhanced else fused
    rate = (rate_e, sig_r) if use_enhanced else cv
    return result(enhanced, best, int(significant), 1, acc, sig_a, rate, int(use_enhanced or cv_known))


__all__ = ["BAD_INPUT", "NO_CLOSING", "NO_COLLISION", "OK", "TOO_FEW_SAMPLES", "TrackStateQ", "TtcConfigQ",
           "TtcEstimateQ", "TtcResultQ", "config_ok", "ettc_from_rate", "first_difference", "for_track",
           "from_range", "from_rate", "fuse", "pack", "to_body_origin", "to_q", "unpack", "unusable"]

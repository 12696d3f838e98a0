"""Warning models and state machine in fixed point: the bit-true twin of firmware/src/warn.c (same names
without pfcw_warn_).

Mirrors golden.warn (the float specification): the Mazda, Honda and Berkeley distances, the danger index, the
ISO 15623 required deceleration, the confident metrics (golden.warn.models.confident_metrics), the in-path
test on the own predicted circle, select_threat, and the NONE / PRELIMINARY / COLLISION / FAULT state machine
with hysteresis, hold times and the fault rules (golden.warn.state).

Formats (golden/formats/dsp/warn.yaml): parameters warn_param Q16 SI; metrics and rule thresholds warn_metric
Q16 in the metric's unit (s, 1, g, m), +-WARN_METRIC_INF standing for +-inf; own speed warn_speed Q16 m/s,
yaw rate warn_yaw_rate Q24 rad/s, acceleration warn_accel Q16 m/s^2; times int64 microseconds (durations of
the configuration int32 us). Bounds that keep every int64 product exact: speeds (own, lead, closing) are
clamped to [-WARN_SPEED_LIMIT, WARN_SPEED_LIMIT] (256 m/s), ranges to WARN_RANGE_LIMIT (4096 m), accelerations
to +-WARN_ACCEL_LIMIT (256 m/s^2), parameters are at most WARN_PARAM_LIMIT (2^24) and decelerations at least
WARN_DIVISOR_MIN (checked by config_ok); then a product of two of them is below 2^53, a quotient below 2^37
and a quotient's shifted numerator below 2^62. Saturation of an input is flagged (FX_SATURATED in
the output's flags); a metric beyond +-WARN_METRIC_INF is that infinity (not flagged: it is the metric's value).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from golden.fixed import ttc_q as tq
from golden.fixed.fxmath import FX_SATURATED, FxFlags, div_round, isqrt64, rshift_round
from golden.formats import TABLE

_L = TABLE.enum("warn_level")
NONE = _L.value("none")
PRELIMINARY = _L.value("preliminary")
COLLISION = _L.value("collision")
FAULT = _L.value("fault")
_R = TABLE.enum("warn_reason")
R_NONE = _R.value("none")
R_NO_FRAMES = _R.value("no_frames")
R_FROZEN_FRAMES = _R.value("frozen_frames")
R_IMPLAUSIBLE = _R.value("implausible")
M_TTC, M_TTC_RANGE, M_TTC_SCALE, M_ETTC = (_R.value(n) for n in ("ttc", "ttc_range", "ttc_scale", "ettc"))
M_BERKELEY_W, M_ISO_DECEL_G = _R.value("berkeley_w"), _R.value("iso_decel_g")
M_MAZDA_MARGIN_M, M_HONDA_MARGIN_M = _R.value("mazda_margin_m"), _R.value("honda_margin_m")
METRIC_NAMES = ("ttc", "ttc_range", "ttc_scale", "ettc", "berkeley_w", "iso_decel_g", "mazda_margin_m",
                "honda_margin_m")
_B = TABLE.enum("warn_braking_model")
BRAKING_HONDA, BRAKING_MAZDA = _B.value("honda"), _B.value("mazda")
_ST = TABLE.enum("warn_status")
ST_OK = _ST.value("ok")
ST_NULL_ARG = _ST.value("null_arg")
ST_BAD_CONFIG = _ST.value("bad_config")
ST_TIME_NOT_INCREASING = _ST.value("time_not_increasing")
ST_TOO_MANY_TRACKS = _ST.value("too_many_tracks")

Q = TABLE.q("warn_param").frac_bits  # 16: parameters, metrics, speeds, accelerations, track positions
assert Q == TABLE.q("warn_metric").frac_bits == TABLE.q("warn_speed").frac_bits == TABLE.q("track_pos").frac_bits
YAW_Q = TABLE.q("warn_yaw_rate").frac_bits  # 24
INF = TABLE.const("WARN_METRIC_INF")
SPEED_LIMIT = TABLE.const("WARN_SPEED_LIMIT")
RANGE_LIMIT = TABLE.const("WARN_RANGE_LIMIT")
ACCEL_LIMIT = TABLE.const("WARN_ACCEL_LIMIT")
PARAM_LIMIT = TABLE.const("WARN_PARAM_LIMIT")
DIVISOR_MIN = TABLE.const("WARN_DIVISOR_MIN")
DT_LIMIT_US = 1 << TABLE.const("WARN_DT_LIMIT_BITS")
DECEL_INF = 1 << TABLE.const("WARN_DECEL_INF_BITS")
COUNT_LIMIT = TABLE.const("WARN_COUNT_LIMIT")
MAX_RULES = TABLE.const("WARN_MAX_RULES")
N_METRICS = TABLE.const("WARN_NUM_METRICS")
MAX_TRACKS = TABLE.const("TRACK_MAX_TRACKS")
US = 1_000_000


def _us(s: float) -> int:
    return round(s * US)


# ---- configuration, inputs ------------------------------------------------------------------------------------

@dataclass
class RuleQ:
    metric: int  # warn_reason value of a metric (1..8)
    enter: int  # warn_metric
    leave: int


@dataclass
class LevelQ:
    rules: list[RuleQ]
    hold_us: int


@dataclass
class WarnConfigQ:
    """pfcw_warn_config_t (message warn_config); the rules of a level in a list here, flattened in the message."""

    mazda_a1_mps2: int
    mazda_a2_mps2: int
    mazda_tau1_s: int
    mazda_tau2_s: int
    mazda_d0_m: int
    honda_warn_gain_s: int
    honda_warn_offset_m: int
    honda_tau1_s: int
    honda_tau2_s: int
    honda_a1_mps2: int
    honda_a2_mps2: int
    berkeley_a_mps2: int
    berkeley_tau_s: int
    berkeley_d0_m: int
    berkeley_braking_model: int
    iso_reaction_time_s: int
    g_mps2: int
    confidence_sigmas: int
    confidence_max_ttc_sigma_s: int
    confidence_min_track_age_us: int
    in_path_lane_half_width_m: int
    in_path_min_speed_mps: int
    preliminary: LevelQ
    collision: LevelQ
    fault_frame_timeout_us: int
    fault_frozen_frames: int
    fault_implausible_frames: int
    fault_recovery_us: int
    fault_max_range_rate_mps: int
    fault_range_jump_margin_m: int
    fault_range_jump_rel: int
    operating_min_speed_mps: int
    operating_max_speed_mps: int
    ttc: tq.TtcConfigQ

    @classmethod
    def from_golden(cls, c: Any) -> WarnConfigQ:
        """From a golden.warn.WarnConfig: every number rounded to its format (times to microseconds)."""
        from golden.warn.config import G_MPS2

        def q(x: float) -> int:
            return tq.to_q(x, Q)

        def level(lp: Any) -> LevelQ:
            return LevelQ([RuleQ(int(r.metric.value), q(r.enter), q(r.leave)) for r in lp.rules], _us(lp.hold_s))

        m, h, b, f = c.mazda, c.honda, c.berkeley, c.fault
        return cls(
            q(m.a1_mps2), q(m.a2_mps2), q(m.tau1_s), q(m.tau2_s), q(m.d0_m), q(h.warn_gain_s), q(h.warn_offset_m),
            q(h.tau1_s), q(h.tau2_s), q(h.a1_mps2), q(h.a2_mps2), q(b.a_mps2), q(b.tau_s), q(b.d0_m),
            BRAKING_HONDA if b.braking_model == "honda" else BRAKING_MAZDA, q(c.iso.reaction_time_s), q(G_MPS2),
            q(c.confidence.sigmas), q(c.confidence.max_ttc_sigma_s), _us(c.confidence.min_track_age_s),
            q(c.in_path.lane_half_width_m), q(c.in_path.min_speed_mps), level(c.preliminary), level(c.collision),
            _us(f.frame_timeout_s), f.frozen_frames, f.implausible_frames, _us(f.recovery_s),
            q(f.max_range_rate_mps), q(f.range_jump_margin_m), q(f.range_jump_rel),
            q(c.operating.min_speed_mps), q(c.operating.max_speed_mps), tq.TtcConfigQ.from_golden(c.ttc))

    def flat(self) -> dict[str, int]:
        """Fields named as in the warn_config message (unused rule slots are 0)."""
        out: dict[str, int] = {}
        for k, v in self.__dict__.items():
            if isinstance(v, LevelQ):
                out[f"{k}_n_rules"] = len(v.rules)
                out[f"{k}_hold_us"] = v.hold_us
                for i in range(MAX_RULES):
                    r = v.rules[i] if i < len(v.rules) else RuleQ(0, 0, 0)
                    out.update({f"{k}_rule{i}_metric": r.metric, f"{k}_rule{i}_enter": r.enter,
                                f"{k}_rule{i}_leave": r.leave})
            elif isinstance(v, tq.TtcConfigQ):
                out.update({f"ttc_{n}": x for n, x in v.__dict__.items()})
            else:
                out[k] = v
        return out

    def to_bytes(self) -> bytes:
        return tq.pack("warn_config", tq._Attrs(self.flat()))


def _danger_when_high(metric: int) -> bool:
    return metric == M_ISO_DECEL_G


def config_ok(c: WarnConfigQ) -> bool:
    """The stated ranges (pfcw_warn_config_ok): decelerations and g in [WARN_DIVISOR_MIN, WARN_PARAM_LIMIT],
    other parameters in [0, WARN_PARAM_LIMIT] (some > 0), times >= 0, rules with a metric 1..8 and hysteresis
    on the safe side, a collision rule, the TTC config's own ranges."""
    div = (c.mazda_a1_mps2, c.mazda_a2_mps2, c.honda_a1_mps2, c.honda_a2_mps2, c.berkeley_a_mps2, c.g_mps2)
    if not all(DIVISOR_MIN <= v <= PARAM_LIMIT for v in div):
        return False
    pos = (c.confidence_max_ttc_sigma_s, c.in_path_lane_half_width_m, c.in_path_min_speed_mps,
           c.fault_max_range_rate_mps, c.operating_max_speed_mps, c.honda_warn_gain_s)
    nonneg = (c.mazda_tau1_s, c.mazda_tau2_s, c.mazda_d0_m, c.honda_warn_offset_m, c.honda_tau1_s, c.honda_tau2_s,
              c.berkeley_tau_s, c.berkeley_d0_m, c.iso_reaction_time_s, c.confidence_sigmas,
              c.fault_range_jump_margin_m, c.fault_range_jump_rel, c.operating_min_speed_mps)
    if not all(0 < v <= PARAM_LIMIT for v in pos) or not all(0 <= v <= PARAM_LIMIT for v in nonneg):
        return False
    if c.honda_tau1_s > c.honda_tau2_s or c.operating_min_speed_mps >= c.operating_max_speed_mps:
        return False
    if c.berkeley_braking_model not in (BRAKING_HONDA, BRAKING_MAZDA):
        return False
    times = (c.confidence_min_track_age_us, c.fault_frame_timeout_us, c.fault_recovery_us, c.preliminary.hold_us,
             c.collision.hold_us)
    if not all(0 <= t <= (1 << 31) - 1 for t in times) or c.fault_frame_timeout_us == 0:
        return False
    if not (1 <= c.fault_frozen_frames <= 1 << 16 and 1 <= c.fault_implausible_frames <= 1 << 16):
        return False
    for lv in (c.preliminary, c.collision):
        if len(lv.rules) > MAX_RULES:
            return False
        for r in lv.rules:
            if not 1 <= r.metric <= N_METRICS:
                return False
            if (r.leave > r.enter) if _danger_when_high(r.metric) else (r.leave < r.enter):
                return False
    return len(c.collision.rules) >= 1 and tq.config_ok(c.ttc)


@dataclass
class OwnMotionQ:
    """pfcw_own_motion_t (message warn_own_motion)."""

    speed_mps: int  # warn_speed
    yaw_rate_rps: int  # warn_yaw_rate
    accel_mps2: int  # warn_accel

    @classmethod
    def from_golden(cls, o: Any) -> OwnMotionQ:
        return cls(tq.to_q(o.speed_mps, Q), tq.to_q(o.yaw_rate_rps, YAW_Q), tq.to_q(o.accel_mps2, Q))


@dataclass
class HealthQ:
    """pfcw_camera_health_t (message warn_health)."""

    frame_received: int = 1
    frame_frozen: int = 0
    measurement_plausible: int = 1

    @classmethod
    def from_golden(cls, h: Any) -> HealthQ:
        if h is None:
            return cls()
        return cls(int(h.frame_received), int(h.frame_frozen), int(h.measurement_plausible))


def _clamp(x: int, lim: int, fl: FxFlags) -> int:
    """x into [-lim, lim], flagged: an input beyond the bound the products below rely on."""
    if x > lim:
        fl.set(FX_SATURATED)
        return lim
    if x < -lim:
        fl.set(FX_SATURATED)
        return -lim
    return x


def metric_clamp(x: int) -> int:
    """A metric into [-INF, INF]: beyond it is +-inf, which is what the metric then is (not flagged)."""
    return max(-INF, min(INF, x))


def mul(a: int, b: int) -> int:
    """Q16 x Q16 -> Q16, rounded (both operands bounded by 2^28 in every call: exact in int64)."""
    return rshift_round(a * b, Q)


# ---- the models (golden.warn.models) ---------------------------------------------------------------------------

def mazda_braking_distance(v: int, vl: int, c: WarnConfigQ, fl: FxFlags) -> int:
    """d_br = 0.5 (v^2/a1 - vl^2/a2) + v tau1 + (v - vl) tau2 + d0 (track_pos). v^2 is Q32 (< 2^49), / a1 (Q16)
    -> Q16; the halving is a rounding shift of the difference."""
    t1 = div_round(v * v, c.mazda_a1_mps2, fl)
    t2 = div_round(vl * vl, c.mazda_a2_mps2, fl)
    return rshift_round(t1 - t2, 1) + mul(v, c.mazda_tau1_s) + mul(v - vl, c.mazda_tau2_s) + c.mazda_d0_m


def honda_warning_distance(vr: int, c: WarnConfigQ) -> int:
    """d_w = gain vr + offset (track_pos)."""
    return mul(c.honda_warn_gain_s, vr) + c.honda_warn_offset_m


def honda_braking_distance(v: int, vl: int, c: WarnConfigQ, fl: FxFlags) -> int:
    """Two branches on vl / a2 >= tau2, tested as vl x 2^16 >= tau2 x a2 (both Q32, exact; a2 > 0)."""
    a1, t1, t2 = c.honda_a1_mps2, c.honda_tau1_s, c.honda_tau2_s
    if vl * (1 << Q) >= t2 * c.honda_a2_mps2:
        return mul(t2, v - vl) + mul(mul(t1, t2), a1) - rshift_round(mul(a1, mul(t1, t1)), 1)
    dt = t2 - t1
    return mul(t2, v) - rshift_round(mul(a1, mul(dt, dt)), 1) - div_round(vl * vl, 2 * c.honda_a2_mps2, fl)


def berkeley_warning_distance(v: int, vl: int, c: WarnConfigQ, fl: FxFlags) -> int:
    """d_w = 0.5 (v^2 - vl^2) / a + v tau + d0: (Q32) / (2 a, Q16) -> Q16."""
    return div_round(v * v - vl * vl, 2 * c.berkeley_a_mps2, fl) + mul(v, c.berkeley_tau_s) + c.berkeley_d0_m


def danger_index(d: int, d_br: int, d_w: int, fl: FxFlags) -> int:
    """w = (d - d_br) / (d_w - d_br) (warn_metric); without a band (d_w <= d_br) +inf at or beyond d_br, else
    -inf. (d - d_br) x 2^16 by a multiply (negative values), < 2^47."""
    den = d_w - d_br
    if not den > 0:
        return INF if d >= d_br else -INF
    return metric_clamp(div_round((d - d_br) * (1 << Q), den, fl))


def iso_required_decel(v: int, vl: int, d: int, al: int, tau: int, fl: FxFlags) -> tuple[bool, int]:
    """golden iso_required_decel (m/s^2, Q16): (True, _) for math.inf (the gap closes within the reaction
    time), else (False, deceleration). Every comparison of quotients is made on cross products (positive
    denominators), so no branch depends on a rounding."""
    if al > 0 and vl * (1 << Q) < al * tau:  # the lead stops during the reaction time: vl / al < tau
        lead_travel, vl1 = div_round(vl * vl, 2 * al, fl), 0
    else:
        lead_travel, vl1 = mul(vl, tau) - rshift_round(mul(al, mul(tau, tau)), 1), vl - mul(al, tau)
    d1 = d + lead_travel - mul(v, tau)
    if d1 <= 0:
        return True, 0
    if v == 0:
        return False, 0
    vr1 = v - vl1
    a_stop = div_round(v * v, 2 * (d1 + div_round(vl1 * vl1, 2 * al, fl)), fl) if al > 0 else 0
    if vr1 <= 0:
        return False, a_stop
    a_match = al + div_round(vr1 * vr1, 2 * d1, fl)
    if al == 0 or 2 * d1 * al <= vl1 * vr1:  # 2 d1 / vr1 <= vl1 / al
        return False, a_match
    return False, a_stop


def _in_g(inf: bool, a: int, c: WarnConfigQ, fl: FxFlags) -> int:
    """A deceleration (Q16 m/s^2) in g (warn_metric): (a x 2^16) / g; from 2^WARN_DECEL_INF_BITS on it is inf."""
    if inf or a >= DECEL_INF:
        return INF
    return metric_clamp(div_round(a * (1 << Q), c.g_mps2, fl))


def _inv_time(lo: int) -> int:
    """1 / lo (lo ttc_rate Q24 > 0) in warn_metric s: 2^40 / lo, rounded; a TTC beyond INF is inf."""
    return min(INF, div_round(1 << (tq.RATE_Q + Q), lo, FxFlags()))


def confident_ttc(e: tq.TtcEstimateQ, k: int, max_sigma: int) -> int:
    """golden confident_ttc: 1 / (rate - k sigma_rate) when valid and sigma <= max_sigma, else inf."""
    if not (e.status == tq.OK and e.sigma_s <= max_sigma):
        return INF
    lo = e.rate_hz - rshift_round(k * e.rate_sigma_hz, Q)  # Q16 x Q24 -> Q24
    return _inv_time(lo) if lo > 0 else INF


def _metrics(d: int, v_own: int, vr: int, acc: int, a_own: int, ttcs: dict[int, int], c: WarnConfigQ,
             fl: FxFlags) -> dict[int, int]:
    """golden _metrics: every metric for one track; d track_pos, speeds warn_speed, accelerations warn_accel,
    all already clamped to their bounds."""
    v = max(v_own, 0)
    vl = max(v - vr, 0)
    lead_decel = max(acc - a_own, 0)
    d_w = berkeley_warning_distance(v, vl, c, fl)
    d_br = (honda_braking_distance(v, vl, c, fl) if c.berkeley_braking_model == BRAKING_HONDA
            else mazda_braking_distance(v, vl, c, fl))
    inf, a_req = iso_required_decel(v, vl, d, lead_decel, c.iso_reaction_time_s, fl)
    return {**ttcs, M_BERKELEY_W: danger_index(d, d_br, d_w, fl), M_ISO_DECEL_G: _in_g(inf, a_req, c, fl),
            M_MAZDA_MARGIN_M: metric_clamp(d - mazda_braking_distance(v, vl, c, fl)),
            M_HONDA_MARGIN_M: metric_clamp(d - honda_warning_distance(vr, c))}


def confident_metrics(range_q: int, range_sigma: int, own: OwnMotionQ, ttc: tq.TtcResultQ, c: WarnConfigQ,
                      fl: FxFlags) -> dict[int, int]:
    """golden confident_metrics: every metric at the safe end of its inputs' confidence interval."""
    k = c.confidence_sigmas
    ms = c.confidence_max_ttc_sigma_s
    ttcs = {M_TTC: confident_ttc(ttc.best, k, ms), M_TTC_RANGE: confident_ttc(ttc.range, k, ms),
            M_TTC_SCALE: confident_ttc(ttc.scale, k, ms), M_ETTC: confident_ttc(ttc.enhanced, k, ms)}
    d = _clamp(range_q, RANGE_LIMIT, fl)
    vr = 0
    if ttc.closing_rate_known:
        rate_lo = ttc.closing_rate_hz - rshift_round(k * ttc.closing_rate_sigma_hz, Q)  # Q24
        vr = _clamp(rshift_round(max(rate_lo, 0) * d, tq.RATE_Q), SPEED_LIMIT, fl)  # Q24 x Q16 -> Q16 m/s
    acc = 0
    if ttc.accel_known:
        acc_lo = ttc.accel_over_range_hz2 - rshift_round(k * ttc.accel_over_range_sigma_hz2, Q)
        acc = _clamp(rshift_round(acc_lo * d, tq.RATE_Q), ACCEL_LIMIT, fl)  # Q24 1/s^2 x Q16 m -> Q16 m/s^2
    d_far = _clamp(d + mul(k, range_sigma), RANGE_LIMIT, fl)
    v = _clamp(own.speed_mps, SPEED_LIMIT, fl)
    a_own = _clamp(own.accel_mps2, ACCEL_LIMIT, fl)
    return _metrics(d_far, v, vr, acc, a_own, ttcs, c, fl)


# ---- in path, threat selection ---------------------------------------------------------------------------------

def path_offset(x: int, own: OwnMotionQ, c: WarnConfigQ, fl: FxFlags) -> int | None:
    """golden path_offset_m (track_pos), None when the circle never reaches x. s = k x = yaw_rate x / speed in
    Q24 (Q24 x Q16 / Q16); y = x s / (1 + sqrt(1 - s^2)), the cancellation-free form of (1 - sqrt(1 - s^2)) / k."""
    if own.speed_mps < c.in_path_min_speed_mps:
        return 0
    s = div_round(own.yaw_rate_rps * x, own.speed_mps, fl)  # speed >= min_speed > 0
    if s == 0:
        return 0
    one = 1 << YAW_Q
    if abs(s) >= one:
        return None
    root = isqrt64(one * one - s * s, fl)  # Q48 -> Q24
    return div_round(x * s, one + root, fl)  # Q16 x Q24 / Q24 -> Q16


def in_path(tr: tq.TrackStateQ, own: OwnMotionQ, c: WarnConfigQ, fl: FxFlags) -> bool:
    if tr.x_m <= 0:
        return False
    y = path_offset(tr.x_m, own, c, fl)
    return y is not None and abs(tr.y_m - y) <= c.in_path_lane_half_width_m


def select_threat(tracks: list[tq.TrackStateQ], own: OwnMotionQ, c: WarnConfigQ) -> tuple[int, int]:
    """golden select_threat: (status, index of the most threatening confirmed in-path track ahead or -1): lowest
    best TTC (inf when not valid), then lowest range; the first of equals."""
    if not config_ok(c):
        return ST_BAD_CONFIG, -1
    if len(tracks) > MAX_TRACKS:
        return ST_TOO_MANY_TRACKS, -1
    best: tuple[int, int] | None = None
    idx = -1
    for i, t in enumerate(tracks):
        if t.confirmed and in_path(t, own, c, FxFlags()):
            _, r = tq.for_track(t, c.ttc)
            assert r is not None
            key = (r.best.value_s, t.range_q())
            if best is None or key < best:
                best, idx = key, i
    return ST_OK, idx


# ---- the state machine (golden.warn.state) --------------------------------------------------------------------

@dataclass
class WarnOutputQ:
    """pfcw_warn_output_t (message warn_output)."""

    time_us: int
    level: int
    reason: int
    held: int
    track_id: int
    in_path: int
    ttc_valid: int
    ttc_s: int
    range_m: int
    closing_speed_mps: int
    metrics_valid: int
    metrics: list[int]
    flags: int

    def flat(self) -> dict[str, int]:
        out = {k: v for k, v in self.__dict__.items() if k != "metrics"}
        out.update({f"metric_{n}": m for n, m in zip(METRIC_NAMES, self.metrics, strict=True)})
        out["reserved"] = 0
        return out

    def to_bytes(self) -> bytes:
        return tq.pack("warn_output", tq._Attrs(self.flat()))


@dataclass
class WarnState:
    """pfcw_warn_state_t: the machine's memory. Times in us; the has_* flags stand for golden's None."""

    has_time: int = 0
    time_us: int = 0
    level: int = NONE
    entered_us: int = 0
    reason: int = R_NONE
    active: list[list[int]] = field(default_factory=lambda: [[0] * MAX_RULES for _ in range(2)])  # [collision,
    # preliminary][rule]
    has_last_frame: int = 0
    last_frame_us: int = 0
    frozen: int = 0
    implausible: int = 0
    has_healthy_since: int = 0
    healthy_since_us: int = 0
    has_prev: int = 0
    prev_track_id: int = 0
    prev_x: int = 0
    prev_us: int = 0


def _range_jump(st: WarnState, tr: tq.TrackStateQ | None, t: int, c: WarnConfigQ, fl: FxFlags) -> bool:
    """golden _range_jump: a track's x moving faster than max_range_rate x dt + margin + rel x |x| (the float
    version's non-finite test has no fixed-point counterpart). dt is clamped to 2^WARN_DT_LIMIT_BITS (2^36 us) so
    the product with the rate (<= 2^24) stays below 2^61."""
    if tr is None:
        st.has_prev = 0
        return False
    jump = False
    if st.has_prev and st.prev_track_id == tr.track_id:
        dt = min(t - st.prev_us, DT_LIMIT_US)
        allowed = div_round(c.fault_max_range_rate_mps * dt, US, fl) + c.fault_range_jump_margin_m \
            + mul(c.fault_range_jump_rel, tr.range_q())
        jump = abs(tr.x_m - st.prev_x) > allowed
    st.has_prev, st.prev_track_id, st.prev_x, st.prev_us = 1, tr.track_id, tr.x_m, t
    return jump


def _hold(c: WarnConfigQ, level: int) -> int:
    return c.collision.hold_us if level == COLLISION else c.preliminary.hold_us if level == PRELIMINARY else 0


def _fires(r: RuleQ, v: int) -> bool:
    return v > r.enter if _danger_when_high(r.metric) else v < r.enter


def _releases(r: RuleQ, v: int) -> bool:
    return v <= r.leave if _danger_when_high(r.metric) else v >= r.leave


def update(st: WarnState, time_us: int, track: tq.TrackStateQ | None, own: OwnMotionQ, health: HealthQ,
           ttc: tq.TtcResultQ | None, c: WarnConfigQ) -> tuple[int, WarnOutputQ | None]:
    """One tick (golden WarningStateMachine.update). ttc: precomputed TTCs of the track, else computed here.
    Returns (status, output); on a status other than ST_OK the state is unchanged and there is no output."""
    if not config_ok(c):
        return ST_BAD_CONFIG, None
    if st.has_time and not time_us > st.time_us:
        return ST_TIME_NOT_INCREASING, None
    fl = FxFlags()
    st.has_time, st.time_us = 1, time_us
    h = health

    # ---- camera health
    if h.frame_received or not st.has_last_frame:
        st.has_last_frame, st.last_frame_us = 1, time_us
    no_frames = time_us - st.last_frame_us > c.fault_frame_timeout_us
    bad_now = no_frames
    if h.frame_received:
        st.frozen = min(st.frozen + 1, COUNT_LIMIT) if h.frame_frozen else 0
        implausible = (not h.measurement_plausible) | _range_jump(st, track, time_us, c, fl)
        st.implausible = min(st.implausible + 1, COUNT_LIMIT) if implausible else 0
        bad_now = bad_now or bool(h.frame_frozen) or implausible
    if no_frames:
        cause = R_NO_FRAMES
    elif st.frozen >= c.fault_frozen_frames:
        cause = R_FROZEN_FRAMES
    elif st.implausible >= c.fault_implausible_frames:
        cause = R_IMPLAUSIBLE
    else:
        cause = R_NONE
    if bad_now:
        st.has_healthy_since = 0
    elif not st.has_healthy_since:
        st.has_healthy_since, st.healthy_since_us = 1, time_us

    # ---- the track, in path or not, and its metrics
    tr = track if track is not None and track.confirmed else None
    on_path = tr is not None and in_path(tr, own, c, fl)
    speed_ok = c.operating_min_speed_mps <= own.speed_mps <= c.operating_max_speed_mps
    ttc_res: tq.TtcResultQ | None = None
    metrics: dict[int, int] = {}
    if tr is not None and on_path:
        if ttc is not None:
            ttc_res = ttc
        else:
            _, ttc_res = tq.for_track(tr, c.ttc)
        assert ttc_res is not None
        if speed_ok and tr.age_us >= c.confidence_min_track_age_us:
            sig = isqrt64(max(tr.var_x, 0) << Q, fl)  # sqrt of Q16 m^2 -> Q16 m
            metrics = confident_metrics(tr.range_q(), sig, own, ttc_res, c, fl)

    def out(level: int, reason: int, held: bool) -> WarnOutputQ:
        best = ttc_res.best if ttc_res is not None else None
        return WarnOutputQ(
            time_us=time_us, level=level, reason=reason, held=int(held), track_id=0 if tr is None else tr.track_id,
            in_path=int(on_path), ttc_valid=int(best is not None and best.status == tq.OK),
            ttc_s=tq.TIME_INF if best is None else best.value_s, range_m=INF if tr is None else tr.range_q(),
            closing_speed_mps=0 if tr is None else tr.closing_speed_q(), metrics_valid=int(bool(metrics)),
            metrics=[metrics.get(i + 1, 0) for i in range(N_METRICS)], flags=fl.bits)

    # ---- FAULT has precedence over every warning
    if st.level == FAULT:
        recovered = cause == R_NONE and st.has_healthy_since and time_us - st.healthy_since_us >= c.fault_recovery_us
        if not recovered:
            if cause != R_NONE:
                st.reason = cause
            return ST_OK, out(FAULT, st.reason, False)
        st.level, st.entered_us, st.reason = NONE, time_us, R_NONE
        st.active = [[0] * MAX_RULES for _ in range(2)]
    elif cause != R_NONE:
        st.level, st.entered_us, st.reason = FAULT, time_us, cause
        st.active = [[0] * MAX_RULES for _ in range(2)]
        return ST_OK, out(FAULT, cause, False)

    # ---- rules with hysteresis; a collision rule may only start on a TTC known to max_ttc_sigma
    best = ttc_res.best if ttc_res is not None else None
    ttc_sure = best is not None and best.status == tq.OK and best.sigma_s <= c.confidence_max_ttc_sigma_s
    requested, req_reason = NONE, R_NONE
    for li, (level, params) in enumerate(((COLLISION, c.collision), (PRELIMINARY, c.preliminary))):
        may_start = ttc_sure or level != COLLISION
        for i, rule in enumerate(params.rules):
            v = metrics.get(rule.metric)
            was = st.active[li][i]
            active = v is not None and (not _releases(rule, v) if was else may_start and _fires(rule, v))
            st.active[li][i] = int(active)
            if active and level > requested:
                requested, req_reason = level, rule.metric

    # ---- levels with minimum hold times
    held = False
    if requested > st.level:
        st.level, st.entered_us, st.reason = requested, time_us, req_reason
    elif requested == st.level:
        st.reason = req_reason
    elif time_us - st.entered_us >= _hold(c, st.level):
        st.level, st.entered_us, st.reason = requested, time_us, req_reason
    else:
        held = True
    return ST_OK, out(st.level, st.reason, held)


__all__ = ["COLLISION", "FAULT", "NONE", "PRELIMINARY", "HealthQ", "OwnMotionQ", "WarnConfigQ", "WarnOutputQ",
           "WarnState", "config_ok", "confident_metrics", "in_path", "iso_required_decel", "path_offset",
           "select_threat", "update"]

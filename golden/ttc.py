"""Time to collision three ways, and the rule that combines them.

(a) range TTC     = range / closing speed, from the track filter (golden.track).
(b) scale TTC     = 1 / (d log w / dt), from the plate's image width w (no plate-size prior at all): the
                    track's constant-velocity scale filter (golden.track: a Kalman filter on 1/w over the
                    whole track) where the track has one, else a weighted least-squares line through log w(t)
                    over a window of ~0.4 s. It times the plate's approach to the camera; ttc_for_track refers
                    it to the body origin like (a).
(c) enhanced TTC  = smallest positive root of 0.5 a t^2 + v t - d = 0 (relative acceleration a).

Everything is carried as the inverse TTC, the "closing rate" rho = closing speed / range (1/s), because that
is what both (a) and (b) measure with near-Gaussian errors, it is finite when nothing approaches (rho <= 0)
and it needs no magic numbers: TTC = 1 / rho only where rho > 1 / max_ttc_s, otherwise the estimate is
flagged NO_CLOSING and its value is math.inf.

Combination rule (ttc_for_track):
1. fused rho = inverse-variance weighted mean of rho_a and rho_b (whichever exist), so neither is preferred by
   fiat: the weights follow the reported variances. A wrong plate-size prior (the NHTSA target's 300 x 150
   plate against a 440 x 140 prior: 5-47 % range bias) scales range and closing speed by the same factor, so
   it cancels in rho_a as it is absent from rho_b; only the unscaled camera-to-bumper offset L survives, a TTC
   error of L (1 - 1/s) / v (0.03 s at 72 km/h for L = 2 m, s = 1.47). The bias lands on the distance-based
   warning models (golden/warn), which compare range with speeds from CAN, not on TTC.
   Why the scale filter usually dominates: the pose range is biased short by an amount that grows with range
   (golden.track), which makes rho_a read 5-10 % low at 40-60 m; the tracker reports that bias as part of
   rho_a's variance and the width is the less noisy measurement, so the weights lean on (b) where it matters.
2. enhanced TTC from the closing rate rho and the relative acceleration over range A = a / d of the track's
   constant-acceleration scale filter (both with their covariance; also independent of the plate prior):
   0.5 A t^2 + rho t - 1 = 0. Its sigma carries the uncertainty of rho, of A and their correlation. The
   range filter's rho and A are used only for a track without scale filters: the pose range's bias, shrinking
   with the range, fakes a closing acceleration (~2 b v^2 / r^2, 0.5 m/s^2 at 20 m/s) of the size to be
   detected, and its acceleration is no less noisy.
3. best = enhanced when the relative acceleration is significant (|A| > accel_significance_sigma x its sigma),
   else the fused constant-velocity TTC; TtcResult.closing_rate_hz is the rate of that model (for the warning
   models' closing speed). An enhanced NO_COLLISION (the approach stops before contact) is then
   the honest answer. Known limit: (c) keeps the relative acceleration constant, so it extrapolates a braking
   lead's deceleration past its standstill and comes early (conservative) for a lead braking to a stop; the
   ISO required-deceleration criterion (golden/warn/models) models the stop.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from enum import IntEnum
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray


class TtcConfigError(ValueError):
    """A TTC parameter is invalid; the message names the field."""


class TtcStatus(IntEnum):
    OK = 0
    NO_CLOSING = 1  # not approaching (closing rate <= 1 / max_ttc_s): TTC is infinite
    NO_COLLISION = 2  # approaching now, but the relative deceleration ends the approach first (enhanced only)
    TOO_FEW_SAMPLES = 3  # the scale-change window holds too few widths or spans too short a time
    BAD_INPUT = 4  # non-positive range or width, or a non-finite number


@dataclass(frozen=True)
class TtcConfig:
    scale_window_s: float = 0.4  # width samples younger than this enter the scale-change fit
    scale_min_samples: int = 5
    scale_min_span_s: float = 0.2  # the samples must span at least this long
    width_sigma_px: float = 0.25  # plate width noise per frame, 1 sigma
    max_ttc_s: float = 20.0  # longer TTCs are reported as NO_CLOSING
    accel_significance_sigma: float = 2.0
    use_range: bool = True  # inputs of the fusion
    use_scale: bool = True

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.type == "bool":
                if not isinstance(v, bool):
                    raise TtcConfigError(f"ttc.{f.name} must be true or false, got {v!r}")
            elif f.type == "int":
                if isinstance(v, bool) or not isinstance(v, int) or v < 3:
                    raise TtcConfigError(f"ttc.{f.name} must be an integer >= 3 (a line fit needs 3), got {v!r}")
            elif isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise TtcConfigError(f"ttc.{f.name} must be a finite number > 0, got {v!r}")
        if self.scale_min_span_s > self.scale_window_s:
            raise TtcConfigError(f"ttc.scale_min_span_s ({self.scale_min_span_s}) must not exceed "
                                 f"ttc.scale_window_s ({self.scale_window_s})")
        if not (self.use_range or self.use_scale):
            raise TtcConfigError("ttc: at least one of use_range and use_scale must be true")


def ttc_config_from_dict(d: dict[str, Any], where: str = "ttc") -> TtcConfig:
    if not isinstance(d, dict):
        raise TtcConfigError(f"{where}: expected a table of TTC parameters, got {type(d).__name__}")
    allowed = {f.name for f in fields(TtcConfig)}
    unknown = set(d) - allowed
    if unknown:
        raise TtcConfigError(f"{where}: unknown field(s) {sorted(unknown)}; allowed: {sorted(allowed)}")
    return TtcConfig(**d)


@dataclass(frozen=True)
class TtcEstimate:
    """value_s is the TTC (s), math.inf unless status is OK; rate_hz = 1/TTC as measured (may be <= 0)."""

    status: TtcStatus
    value_s: float
    sigma_s: float  # 1-sigma of value_s (s); math.inf when unknown
    rate_hz: float  # closing rate (1/s), the quantity that is fused; 0 for BAD_INPUT / TOO_FEW_SAMPLES
    rate_sigma_hz: float  # math.inf when the rate is unusable

    @property
    def valid(self) -> bool:
        return self.status == TtcStatus.OK

    @property
    def has_rate(self) -> bool:
        """The rate is a measurement (OK or NO_CLOSING), usable for fusion."""
        return self.status in (TtcStatus.OK, TtcStatus.NO_CLOSING) and math.isfinite(self.rate_sigma_hz)


def _unusable(status: TtcStatus) -> TtcEstimate:
    return TtcEstimate(status, math.inf, math.inf, 0.0, math.inf)


def _from_rate(rate: float, rate_sigma: float, max_ttc_s: float) -> TtcEstimate:
    if not rate > 1.0 / max_ttc_s:
        return TtcEstimate(TtcStatus.NO_CLOSING, math.inf, math.inf, rate, rate_sigma)
    return TtcEstimate(TtcStatus.OK, 1.0 / rate, rate_sigma / (rate * rate), rate, rate_sigma)


def ttc_from_range(range_m: float, closing_speed_mps: float, var_range: float = 0.0, var_speed: float = 0.0,
                   cov_range_speed: float = 0.0, max_ttc_s: float = 20.0) -> TtcEstimate:
    """(a) TTC = range / closing speed (m, m/s, > 0 approaching). The variances (m^2, m^2/s^2) and the
    covariance of the track filter propagate to the rate rho = v / d to first order."""
    if not (math.isfinite(range_m) and math.isfinite(closing_speed_mps)) or range_m <= 0.0:
        return _unusable(TtcStatus.BAD_INPUT)
    d, v = range_m, closing_speed_mps
    # rho = v / d: d rho / dv = 1 / d, d rho / dd = -v / d^2
    var = var_speed / (d * d) + v * v * var_range / d ** 4 - 2.0 * v * cov_range_speed / d ** 3
    return _from_rate(v / d, math.sqrt(max(var, 0.0)), max_ttc_s)


def ttc_from_scale(times_s: Sequence[float], widths_px: Sequence[float], now_s: float,
                   config: TtcConfig | None = None) -> TtcEstimate:
    """(b) TTC from the plate's scale change: weighted least squares of log w against t over the last
    scale_window_s before now_s (weights w^2 / sigma_w^2, the inverse variance of log w), slope = 1 / TTC at
    the window's mean time t_m; moved on to now_s by TTC(now) = TTC(t_m) - (now - t_m), exact for a constant
    closing speed. The slope's variance is scaled up by the fit's reduced chi^2 when the widths are noisier
    than width_sigma_px says."""
    c = config if config is not None else TtcConfig()
    t = np.asarray(times_s, dtype=np.float64)
    w = np.asarray(widths_px, dtype=np.float64)
    if t.shape != w.shape or t.ndim != 1 or not (np.all(np.isfinite(t)) and np.all(np.isfinite(w))) \
            or not math.isfinite(now_s):
        return _unusable(TtcStatus.BAD_INPUT)
    sel = (t > now_s - c.scale_window_s - 1e-9) & (t <= now_s + 1e-9)
    t, w = t[sel], w[sel]
    if np.any(w <= 0.0):
        return _unusable(TtcStatus.BAD_INPUT)
    if t.size < c.scale_min_samples or float(t.max() - t.min()) < c.scale_min_span_s - 1e-9:
        return _unusable(TtcStatus.TOO_FEW_SAMPLES)
    tr = t - now_s  # times relative to now keep the sums small (fixed point)
    y = np.log(w)
    k = w * w / (c.width_sigma_px ** 2)
    S, St, Sy = float(k.sum()), float((k * tr).sum()), float((k * y).sum())
    Stt, Sty = float((k * tr * tr).sum()), float((k * tr * y).sum())
    den = S * Stt - St * St
    if not den > 0.0:
        return _unusable(TtcStatus.TOO_FEW_SAMPLES)
    slope = (S * Sty - St * Sy) / den
    var_slope = S / den
    resid = y - ((Sy - slope * St) / S + slope * tr)
    chi2_red = float((k * resid * resid).sum()) / (t.size - 2)
    var_slope *= max(1.0, chi2_red)
    lag = -St / S  # now - mean time, >= 0
    # rate now = slope / (1 - slope * lag) (constant closing speed); beyond slope * lag ~ 1 contact is past
    g = max(1.0 - slope * lag, 0.05)
    return _from_rate(slope / g, math.sqrt(var_slope) / (g * g), c.max_ttc_s)


def ttc_enhanced(range_m: float, closing_speed_mps: float, closing_accel_mps2: float,
                 max_ttc_s: float = math.inf) -> TtcEstimate:
    """(c) Smallest positive t with 0.5 a t^2 + v t - d = 0 (d > 0 m, v closing speed m/s, a its rate m/s^2).

    The roots are 2d / (v + s) and 2d / (v - s) with s = sqrt(v^2 + 2 a d); written this way there is no
    cancellation and a = 0 needs no special case. No real roots (a < 0, v^2 < -2ad): the approach stops first,
    NO_COLLISION; v <= 0 and a <= 0: NO_CLOSING, as is a root beyond max_ttc_s. sigma_s is left to the caller
    (ettc_from_rate).
    """
    d, v, a = range_m, closing_speed_mps, closing_accel_mps2
    if not (math.isfinite(d) and math.isfinite(v) and math.isfinite(a)) or d <= 0.0:
        return _unusable(TtcStatus.BAD_INPUT)
    if v <= 0.0 and a <= 0.0:
        return TtcEstimate(TtcStatus.NO_CLOSING, math.inf, math.inf, 0.0, math.inf)
    disc = v * v + 2.0 * a * d
    if disc < 0.0:
        return TtcEstimate(TtcStatus.NO_COLLISION, math.inf, math.inf, 0.0, math.inf)
    # here v > 0 or a > 0 (then sqrt(disc) > |v|), so the denominator is positive
    t = 2.0 * d / (v + math.sqrt(disc))
    if t > max_ttc_s:
        return TtcEstimate(TtcStatus.NO_CLOSING, math.inf, math.inf, 0.0, math.inf)
    return TtcEstimate(TtcStatus.OK, t, math.inf, 1.0 / t, math.inf)


def to_body_origin(e: TtcEstimate, x_m: float, camera_x_m: float, max_ttc_s: float = 20.0) -> TtcEstimate:
    """The scale change times the plate's approach to the camera (distance D = |x - x_cam|), not to the body
    origin (|x|): rho_origin = rho_camera D / |x|. Without it a forward camera 2 m behind the bumper reports a
    TTC 2 m / closing speed too long (0.1 s at 72 km/h)."""
    if not e.has_rate:
        return e
    if not (math.isfinite(x_m) and abs(x_m) > 0.1):
        return _unusable(TtcStatus.BAD_INPUT)
    k = abs(x_m - camera_x_m) / abs(x_m)
    return _from_rate(e.rate_hz * k, e.rate_sigma_hz * k, max_ttc_s)


def fuse(a: TtcEstimate, b: TtcEstimate, max_ttc_s: float = 20.0) -> TtcEstimate:
    """Inverse-variance weighted mean of two closing rates (either may be missing)."""
    have = [e for e in (a, b) if e.has_rate and e.rate_sigma_hz > 0.0]
    exact = [e for e in (a, b) if e.has_rate and e.rate_sigma_hz == 0.0]
    if exact:  # a noise-free input (tests, simulation) dominates any noisy one
        return _from_rate(exact[0].rate_hz, 0.0, max_ttc_s)
    if not have:
        for e in (a, b):
            if e.status == TtcStatus.BAD_INPUT:
                return _unusable(TtcStatus.BAD_INPUT)
        return _unusable(TtcStatus.TOO_FEW_SAMPLES)
    wsum = sum(1.0 / e.rate_sigma_hz ** 2 for e in have)
    rate = sum(e.rate_hz / e.rate_sigma_hz ** 2 for e in have) / wsum
    return _from_rate(rate, math.sqrt(1.0 / wsum), max_ttc_s)


def ettc_from_rate(rate: TtcEstimate, accel_over_range: float, max_ttc_s: float = 20.0,
                   accel_sigma: float = 0.0, cov_rate_accel: float = 0.0) -> TtcEstimate:
    """(c) on a fused rate: 0.5 A t^2 + rho t - 1 = 0 with A = a/d (1/s^2, sigma accel_sigma, covariance with
    the rate cov_rate_accel). sigma from dt/drho = -t / (A t + rho) and dt/dA = -t^2 / (2 (A t + rho))."""
    if not rate.has_rate:
        return rate
    e = ttc_enhanced(1.0, rate.rate_hz, accel_over_range, max_ttc_s)
    if not e.valid:
        return e
    t = e.value_s
    den = abs(accel_over_range * t + rate.rate_hz)
    jr, ja = t, 0.5 * t * t
    var = (jr * rate.rate_sigma_hz) ** 2 + (ja * accel_sigma) ** 2 + 2.0 * jr * ja * cov_rate_accel
    sigma = math.sqrt(max(var, 0.0)) / den
    return TtcEstimate(TtcStatus.OK, t, sigma, 1.0 / t, sigma / (t * t))


class _TrackLike(Protocol):
    """What ttc_for_track reads from a golden.track.TrackState (read-only)."""

    @property
    def time_s(self) -> float: ...
    @property
    def x_m(self) -> float: ...
    @property
    def var_x(self) -> float: ...
    @property
    def var_vx(self) -> float: ...
    @property
    def cov_x_vx(self) -> float: ...
    @property
    def var_ax(self) -> float: ...
    @property
    def width_times_s(self) -> tuple[float, ...]: ...
    @property
    def widths_px(self) -> tuple[float, ...]: ...
    @property
    def camera_x_m(self) -> float: ...
    @property
    def scale_rate_hz(self) -> float: ...
    @property
    def var_scale_rate(self) -> float: ...
    @property
    def scale_accel_hz2(self) -> float: ...
    @property
    def scale_ca_rate_hz(self) -> float: ...
    @property
    def var_scale_ca_rate(self) -> float: ...
    @property
    def var_scale_accel(self) -> float: ...
    @property
    def cov_scale_ca_rate_accel(self) -> float: ...
    @property
    def range_m(self) -> float: ...
    @property
    def closing_speed_mps(self) -> float: ...
    @property
    def closing_accel_mps2(self) -> float: ...


@dataclass(frozen=True)
class TtcResult:
    range: TtcEstimate  # (a)
    scale: TtcEstimate  # (b)
    fused: TtcEstimate  # (a) and (b), constant closing speed
    enhanced: TtcEstimate  # (c) on the fused rate
    best: TtcEstimate  # the combination rule's choice
    accel_significant: bool
    accel_over_range: float = 0.0  # A = closing acceleration / range (1/s^2) behind (c)
    accel_over_range_sigma: float = math.inf
    # closing speed / range now (1/s) of the model best uses: the fused rate, or (c)'s constant-acceleration one
    closing_rate_hz: float = 0.0
    closing_rate_sigma_hz: float = math.inf


F64 = NDArray[np.float64]
_Source = tuple[F64, F64]  # (rate, A) and its 2x2 covariance


def _rate_accel_source(rate: float, accel: float, cov: F64) -> _Source | None:
    """One (rate, A) estimate with its 2x2 covariance, or None when it is not usable."""
    m = np.array([rate, accel], dtype=np.float64)
    if not (np.all(np.isfinite(m)) and np.all(np.isfinite(cov))) or cov[0, 0] < 0.0 or cov[1, 1] < 0.0:
        return None
    return m, cov


def _combine(sources: Sequence[_Source]) -> _Source | None:
    """Information-weighted mean of (rate, A) estimates; a noise-free one (tests, simulation) dominates, as in
    fuse. None without any source."""
    if not sources:
        return None
    for m, P in sources:
        if P[0, 0] == 0.0 and P[1, 1] == 0.0:
            return m, P
    info = np.zeros((2, 2))
    vec = np.zeros(2)
    for m, P in sources:
        det = P[0, 0] * P[1, 1] - P[0, 1] * P[1, 0]
        if not det > 0.0:
            continue
        Pi = np.array([[P[1, 1], -P[0, 1]], [-P[1, 0], P[0, 0]]]) / det
        info += Pi
        vec += Pi @ m
    det = info[0, 0] * info[1, 1] - info[0, 1] * info[1, 0]
    if not det > 0.0:
        return None
    P = np.array([[info[1, 1], -info[0, 1]], [-info[1, 0], info[0, 0]]]) / det
    return P @ vec, P


def ttc_for_track(track: _TrackLike, config: TtcConfig | None = None) -> TtcResult:
    """All TTC estimates of one track and the combined one (rule in the module docstring)."""
    c = config if config is not None else TtcConfig()
    d = track.range_m
    # range |x| and closing speed -d|x|/dt: cov(range, closing) = -cov(x, vx) ahead and behind alike
    a = ttc_from_range(d, track.closing_speed_mps, track.var_x, track.var_vx, -track.cov_x_vx, c.max_ttc_s)
    if math.isfinite(track.scale_rate_hz) and track.var_scale_rate >= 0.0:
        b_cam = _from_rate(track.scale_rate_hz, math.sqrt(track.var_scale_rate), c.max_ttc_s)
    else:  # no scale filter (DifferencingTracker, hand-made states): the windowed fit
        b_cam = ttc_from_scale(track.width_times_s, track.widths_px, track.time_s, c)
    b = to_body_origin(b_cam, track.x_m, track.camera_x_m, c.max_ttc_s)
    fused = fuse(a if c.use_range else _unusable(TtcStatus.TOO_FEW_SAMPLES),
                 b if c.use_scale else _unusable(TtcStatus.TOO_FEW_SAMPLES), c.max_ttc_s)
    cv = (fused.rate_hz, fused.rate_sigma_hz) if fused.has_rate else (0.0, math.inf)
    if not (math.isfinite(d) and d > 0.1):
        bad = _unusable(TtcStatus.BAD_INPUT)
        return TtcResult(a, b, fused, bad, fused, False, 0.0, math.inf, *cv)
    # (rate, A = a / d) from the constant-acceleration scale filter (over camera depth, referred to the body
    # origin by k = depth / range like (b)); from the range filter only without one (module docstring)
    sources = []
    if c.use_scale and math.isfinite(track.scale_ca_rate_hz):
        k = abs(track.x_m - track.camera_x_m) / d
        P = k * k * np.array([[track.var_scale_ca_rate, track.cov_scale_ca_rate_accel],
                              [track.cov_scale_ca_rate_accel, track.var_scale_accel]])
        src = _rate_accel_source(track.scale_ca_rate_hz * k, track.scale_accel_hz2 * k, P)
        if src is not None:
            sources.append(src)
    if not sources and c.use_range and a.has_rate:
        src = _rate_accel_source(a.rate_hz, track.closing_accel_mps2 / d,
                                 np.diag([a.rate_sigma_hz ** 2, max(track.var_ax, 0.0) / (d * d)]))
        if src is not None:
            sources.append(src)
    comb = _combine(sources)
    if comb is None:
        return TtcResult(a, b, fused, _unusable(TtcStatus.TOO_FEW_SAMPLES), fused, False, 0.0, math.inf, *cv)
    (rate_e, acc), P = comb
    sigma_acc = math.sqrt(max(float(P[1, 1]), 0.0))
    significant = abs(acc) > c.accel_significance_sigma * sigma_acc
    enhanced = ettc_from_rate(_from_rate(float(rate_e), math.sqrt(max(float(P[0, 0]), 0.0)), c.max_ttc_s),
                              float(acc), c.max_ttc_s, sigma_acc, float(P[0, 1]))
    use_enhanced = significant and fused.has_rate
    best = enhanced if use_enhanced else fused
    rate = (float(rate_e), math.sqrt(max(float(P[0, 0]), 0.0))) if use_enhanced else cv
    return TtcResult(a, b, fused, enhanced, best, significant, float(acc), sigma_acc, *rate)

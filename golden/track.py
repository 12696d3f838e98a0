"""Per-plate tracks across frames: association, birth and death, the IPPE ambiguity, filtered relative motion.

Input per frame: a time (s) and a list of PlateMeasurement (plate key, IPPE's one or two pose candidates in the
camera frame, image width and corners, and the camera that saw it). Every measurement is moved to the body
frame of golden.camera (x forward, y left, z up, origin on the ground at the own front bumper) with its
camera's R_body_cam / t_body_cam, so one tracker serves a forward and a rear camera (preset eyeq3-rear) alike.

Output per frame: a TrackState for every live track: body x (the gap ahead; negative behind), y, z, the range
rate dx/dt and d2x/dt2, lateral speed, the lead's yaw relative to own heading and its rate, and the plate's
filtered scale change (closing rate and closing acceleration over depth, for golden.ttc).

Filter choice: decoupled Kalman filters with range-dependent measurement noise, run at the actual frame
interval: constant acceleration on x (3 states), constant velocity on y and on yaw (2 states each), a random
walk on z (1 state). Why not a steady-state alpha-beta-gamma, which is cheaper: a plate's range noise grows
with range squared (CRLB: 2 % at 30 m is 8 % at 60 m), so the measurement-to-process noise ratio, and with it
the optimal gains, change by two orders of magnitude over one approach. Fixed gains are either too sluggish
up close (where a warning is decided) or too noisy far away; a Kalman filter picks the right gain every frame
and also tolerates dropped frames (dt varies). It stays MCU-friendly: every measurement is a scalar update
(one division, no matrix inverse) on a matrix of at most 3x3, and the firmware may replace the covariance
recursion by a table of steady-state gains per range bin (which is an alpha-beta-gamma with scheduled gains).
The filters are decoupled because the measurement covariance is nearly diagonal in the body frame (bearing
within +-26 deg of the axis); the x-y correlation is only used by the association gate.

Range bias: with corner noise IPPE's range is biased short by about one sigma of its noise (0.25 px: -3 % at
40 m, -6 % at 60 m, measured on exact corners plus noise), a bias that filtering cannot average out. The
tracker weighs it rather than correcting it, as the size of the bias depends on the corner noise of the
detector at hand: the reported var_x, var_vx, var_ax (not the filter's own covariance) include a bias budget
b = range_bias_sigmas x range_sigma_m(r) and its rates b' = db/dr r', b'' (a bias that shrinks with the
range fakes a closing speed and acceleration), fully correlated, so that the TTC fusion and the warning's
confidence bounds count on the pose range only as far as it deserves.

Scale filters: two more filters on u = 1 / (plate image width), which is the camera depth Z divided by
K = f x plate width, so -u'/u and -u''/u are the closing rate (1/TTC) and the closing acceleration over depth
without any plate-size prior. Why filters on the width besides the one on the pose's range: the pose range is
biased short by a range-dependent amount (with 0.25 px corner noise IPPE reads about 1 sigma short, ~3 % at
40 m and ~6 % at 60 m: noise always looks like a tilt, and a tilted plate must be nearer to look as wide), so
its derivative reads the closing speed 10-20 % low at 40-60 m and its TTC long; the width carries no such bias
and is the less noisy measurement of depth (0.25 px of a 14 px plate at 40 m is 1.8 %, the pose range's noise
there is ~3.5 %). Filtering 1/w rather than log w keeps the models exact: u is linear in time for a constant
closing speed and quadratic for a constant relative acceleration, as the range is.
Why two: a track that must warn is young (a plate becomes detectable at ~70 m, TTC 3.1-3.4 s at 72-80 km/h, and
the warning is due 0.7-1 s later). Over so short a history a model with an acceleration state has the noise of
a quadratic fit's end slope, several times that of a line (measured: TTC sigma 0.4 s instead of 0.1 s at 48 m).
So a constant-velocity filter (white acceleration, scale_cv_accel_psd) gives the constant-closing-speed rate,
and a constant-acceleration filter (white jerk, scale_jerk_psd) gives the rate and acceleration for the
enhanced TTC; golden.ttc uses the latter only where the acceleration is significant (a braking lead). Process
noise densities are the physical ones over K^2. scale_jerk_psd trades the acceleration's noise against its lag
after a braking onset (measured on NCAP LVD and FMVSS 127's 80 km/h / 0.5 g case): at the range filter's
10 m^2/s^5 the enhanced TTC's sigma is 0.3-0.4 s when the warning is due; at 0.3 it is ~0.15 s and the lag
leaves +0.10..+0.17 s of TTC error at the 0.5 g onset; at 0.1, +0.25..+0.29 s.
The width is the scale only while the plate's attitude to the line of sight holds still: a lead turning away
(cut-out) narrows its plate, which reads as opening, the safe side for a warning. The width noise is learnt
per track (covariance matching on the constant-velocity filter's innovations: E[nu^2 R / S] = R), starting
from width_sigma_px: the detector's corner noise is not the tracker's to know (0.1 px for a clean synthetic
frame, more for a blurred real one), and the TTC's sigma, on which the warning waits (golden.warn), is only as
honest as that noise.

IPPE's two-fold ambiguity (golden/pose, pose-math.md): beyond ~10 m both candidates have nearly the same
position but mirror-image yaws, and the wrong one often has the lower reprojection error. Each track carries
two yaw hypotheses, each its own yaw filter; every frame the two candidates are paired with the hypotheses by
closeness to their predicted yaws (temporal consistency), and a saturating log-likelihood ratio accumulates the
evidence (the candidates' reprojection errors under the corner noise model plus the yaw innovations). Each
frame adds at most hyp_step_max (1 nat): beyond 10 m the error magnitudes say little and outliers are common,
so a frame is a vote, not a verdict. The track reports the hypothesis the score favours, with a switching
margin so a single frame cannot flip it; the saturation bounds the time to recover from a wrong lock (and the
accumulator's width in fixed point). At birth the lower reprojection error decides.

Baseline: DifferencingTracker, the seed paper's frame differencing (speed = position difference of adjacent
frames / dt, yaw = the per-frame lower-error candidate), with the same track management and output.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from golden.camera import Camera
from golden.pose.common import PoseBatch, PoseStatus

F64 = NDArray[np.float64]


class TrackConfigError(ValueError):
    """A tracker parameter is invalid; the message names the field and the allowed range."""


class TrackInputError(ValueError):
    """A measurement the tracker cannot interpret (wrong shape, a plate behind the camera, time going back)."""


# ---- configuration ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class TrackerConfig:
    """Noise models, track management and ambiguity parameters. Sigmas are 1-sigma, in SI units."""

    # measurement noise: range along the line of sight grows with range^2 (CRLB), across it with range
    range_sigma_rel_at_ref: float = 0.02  # relative range noise at ref_range_m
    ref_range_m: float = 30.0
    range_sigma_min_m: float = 0.05
    # the pose range's bias, in sigmas of the range noise above: IPPE reads short by ~1 sigma (module docstring)
    range_bias_sigmas: float = 1.0
    bearing_sigma_rad: float = 0.002  # across the line of sight: lateral / height sigma = range x this
    yaw_sigma_rad: float = math.radians(2.0)  # yaw noise up to yaw_ref_range_m, growing linearly beyond
    yaw_ref_range_m: float = 10.0
    reproj_sigma_px: float = 0.5  # corner noise behind the candidates' reprojection errors
    # process noise, continuous-time spectral densities of the driving white noise
    jerk_psd: float = 10.0  # m^2/s^5 on x (constant acceleration model)
    lateral_accel_psd: float = 0.5  # m^2/s^3 on y
    height_rate_psd: float = 0.01  # m^2/s on z (road pitch, suspension)
    yaw_accel_psd: float = 0.02  # rad^2/s^3 on the lead's relative yaw
    # initial uncertainty of the states a single frame does not measure
    init_speed_sigma_mps: float = 20.0
    init_accel_sigma_mps2: float = 5.0
    init_lateral_speed_sigma_mps: float = 3.0
    init_yaw_rate_sigma_rps: float = 0.3
    # association and track management
    gate_chi2: float = 13.8  # Mahalanobis gate on body (x, y), 2 dof: 13.8 keeps 99.9 % of true pairs
    confirm_hits: int = 3  # M: confirmed after M hits ...
    confirm_window: int = 5  # N: ... within the first N frames of the track, else dropped
    max_misses: int = 5  # K: a confirmed track dies after K consecutive missed frames
    view_margin_px: float = 0.0  # a missed track dies once its predicted plate is this far (px) past the border
    width_history_s: float = 1.0  # plate width samples kept for the windowed scale-change TTC
    width_sigma_px: float = 0.25  # image width noise per frame: the scale filters' prior (as golden.ttc's)
    width_noise_prior_frames: int = 15  # ... worth this many frames against the noise learnt from the innovations
    width_noise_memory_frames: int = 60  # the learnt noise forgets with this time constant (frames)
    scale_cv_accel_psd: float = 0.5  # m^2/s^3: the constant-velocity scale filter's white relative acceleration
    scale_jerk_psd: float = 0.3  # m^2/s^5: the constant-acceleration scale filter's white jerk
    # IPPE ambiguity: log-likelihood-ratio score (units of nats)
    hyp_step_max: float = 1.0  # largest evidence one frame may add: a vote, robust to outliers and model error
    hyp_score_max: float = 30.0  # saturation: bounds the time to recover from a wrong lock
    hyp_switch: float = 4.0  # the score must pass +-this to change the reported hypothesis

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.type == "int":
                if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                    raise TrackConfigError(f"TrackerConfig.{f.name} must be an integer >= 1, got {v!r}")
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise TrackConfigError(f"TrackerConfig.{f.name} must be a finite number, got {v!r}")
            if f.name == "view_margin_px":
                continue
            if f.name == "range_bias_sigmas" and v == 0.0:
                continue
            if v <= 0:
                raise TrackConfigError(f"TrackerConfig.{f.name} must be > 0, got {v!r}")
        if self.confirm_hits > self.confirm_window:
            raise TrackConfigError(f"TrackerConfig.confirm_hits ({self.confirm_hits}) must not exceed "
                                   f"confirm_window ({self.confirm_window}): M of N needs M <= N")
        if not self.hyp_step_max <= self.hyp_score_max or not self.hyp_switch < self.hyp_score_max:
            raise TrackConfigError("TrackerConfig: need hyp_step_max <= hyp_score_max and hyp_switch < hyp_score_max")

    def range_sigma_m(self, r: float) -> float:
        """Range noise (m) along the line of sight at camera distance r (m): rel x ref x (r / ref)^2."""
        return max(self.range_sigma_min_m, self.range_sigma_rel_at_ref * r * r / self.ref_range_m)

    def range_bias_m(self, r: float, r_dot: float, r_ddot: float) -> tuple[float, float, float]:
        """The pose range's bias budget range_bias_sigmas x range_sigma_m(r) (m) and its first and second time
        derivatives for a camera distance r changing at r_dot (m/s) and r_ddot (m/s^2)."""
        k = self.range_bias_sigmas
        if self.range_sigma_rel_at_ref * r * r / self.ref_range_m <= self.range_sigma_min_m:
            return k * self.range_sigma_min_m, 0.0, 0.0
        g = k * self.range_sigma_rel_at_ref / self.ref_range_m  # bias = g r^2
        return g * r * r, 2.0 * g * r * r_dot, 2.0 * g * (r_dot * r_dot + r * r_ddot)

    def yaw_sigma_at(self, r: float) -> float:
        return self.yaw_sigma_rad * max(1.0, r / self.yaw_ref_range_m)


# ---- measurements ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PoseCandidate:
    """One IPPE solution: P_cam = R P_plate + T (golden.pose.common), T in metres, error in pixels."""

    R: F64
    T: F64
    reproj_rms_px: float


@dataclass(frozen=True)
class PlateMeasurement:
    """One plate in one frame. candidates: IPPE's one or two solutions (the order does not matter)."""

    key: str | None  # plate identity hint (plate type or read text); None = unknown
    candidates: tuple[PoseCandidate, ...]
    width_px: float  # image width of the plate, for the scale-change TTC
    corners_px: F64  # (4, 2) ideal pixels TL, TR, BR, BL
    camera: Camera

    def __post_init__(self) -> None:
        if not 1 <= len(self.candidates) <= 2:
            raise TrackInputError(f"a measurement needs 1 or 2 pose candidates, got {len(self.candidates)}")
        for c in self.candidates:
            if np.shape(c.R) != (3, 3) or np.shape(c.T) != (3,):
                raise TrackInputError("a pose candidate needs R of shape (3, 3) and T of shape (3,)")
            if not (np.all(np.isfinite(c.R)) and np.all(np.isfinite(c.T)) and c.T[2] > 0.0):
                raise TrackInputError("a pose candidate must be finite with the plate in front of the camera (T z > 0)")
        if not (math.isfinite(self.width_px) and self.width_px > 0.0):
            raise TrackInputError(f"width_px must be a finite positive number of pixels, got {self.width_px!r}")
        if np.shape(self.corners_px) != (4, 2):
            raise TrackInputError(f"corners_px must have shape (4, 2), got {np.shape(self.corners_px)}")


def plate_width_px(corners_px: ArrayLike) -> float:
    """Mean length (px) of the top (TL-TR) and bottom (BL-BR) edges of a quad (4, 2)."""
    q = np.asarray(corners_px, dtype=np.float64)
    return 0.5 * float(np.hypot(*(q[1] - q[0])) + np.hypot(*(q[2] - q[3])))


def measurements_from_poses(batch: PoseBatch, corners_px: ArrayLike, camera: Camera,
                            keys: Sequence[str | None] | None = None) -> list[PlateMeasurement]:
    """The OK rows of a PoseBatch (with IPPE's second candidate where it has one) as tracker measurements."""
    q = np.asarray(corners_px, dtype=np.float64).reshape(-1, 4, 2)
    if q.shape[0] != len(batch):
        raise TrackInputError(f"{q.shape[0]} quads but {len(batch)} poses")
    out: list[PlateMeasurement] = []
    for i in np.flatnonzero(batch.status == PoseStatus.OK):
        cands = [PoseCandidate(batch.R[i].copy(), batch.T[i].copy(), float(batch.reproj_rms_px[i]))]
        if batch.R2 is not None and batch.T2 is not None and batch.reproj_rms_px2 is not None \
                and math.isfinite(float(batch.reproj_rms_px2[i])) and batch.T2[i][2] > 0.0:
            cands.append(PoseCandidate(batch.R2[i].copy(), batch.T2[i].copy(), float(batch.reproj_rms_px2[i])))
        out.append(PlateMeasurement(None if keys is None else keys[i], tuple(cands), plate_width_px(q[i]),
                                    q[i].copy(), camera))
    return out


def fold_yaw(a: float) -> float:
    """An axis direction angle folded into [-pi/2, pi/2): a plate's normal has no front or back."""
    return (a + 0.5 * math.pi) % math.pi - 0.5 * math.pi


def yaw_in_body(R: ArrayLike, camera: Camera) -> float:
    """Relative yaw (rad, > 0 = the other car points left of own heading) of the vehicle carrying a plate of
    pose R (plate -> camera). The plate normal is the vehicle's long axis; folding it to [-pi/2, pi/2) makes a
    rear plate seen ahead and a front plate seen behind give the same answer."""
    n = camera.R_body_cam @ np.asarray(R, dtype=np.float64)[:, 2]
    return fold_yaw(math.atan2(float(n[1]), float(n[0])))


def position_in_body(T: ArrayLike, camera: Camera) -> F64:
    """Plate centre (m) in the body frame."""
    return camera.cam_to_body(np.asarray(T, dtype=np.float64))


# ---- one frame's observation in the body frame -----------------------------------------------------------------

class _Obs(NamedTuple):
    time_s: float
    key: str | None
    p: F64  # (k, 3) body positions of the candidates, lowest reprojection error first
    yaw: F64  # (k,) body yaws
    err: F64  # (k,) reprojection RMS (px)
    C: F64  # (3, 3) body-frame position covariance
    yaw_var: float
    width_px: float
    depth_m: float  # camera-frame depth (z) of the best candidate: scales the scale filter's noise
    camera: Camera


def _observe(m: PlateMeasurement, t: float, cfg: TrackerConfig) -> _Obs:
    cands = sorted(m.candidates, key=lambda c: c.reproj_rms_px)
    cam = m.camera
    p = np.array([position_in_body(c.T, cam) for c in cands])
    yaw = np.array([yaw_in_body(c.R, cam) for c in cands])
    err = np.array([c.reproj_rms_px for c in cands], dtype=np.float64)
    T = np.asarray(cands[0].T, dtype=np.float64)
    r = float(np.linalg.norm(T))
    u = T / r
    s_r, s_t = cfg.range_sigma_m(r), cfg.bearing_sigma_rad * r
    # covariance: s_r^2 along the ray, s_t^2 across it, rotated into the body frame
    C_cam = s_t * s_t * np.eye(3) + (s_r * s_r - s_t * s_t) * np.outer(u, u)
    Rb = cam.R_body_cam
    return _Obs(t, m.key, p, yaw, err, Rb @ C_cam @ Rb.T, cfg.yaw_sigma_at(r) ** 2, m.width_px, float(T[2]), cam)


# ---- small Kalman pieces (firmware mirrors these one for one) --------------------------------------------------

def _predict_ca(x: F64, P: F64, dt: float, q: float) -> tuple[F64, F64]:
    """Constant acceleration [pos, vel, acc], white jerk of spectral density q."""
    F = np.array([[1.0, dt, 0.5 * dt * dt], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    d2, d3, d4, d5 = dt ** 2, dt ** 3, dt ** 4, dt ** 5
    Q = q * np.array([[d5 / 20, d4 / 8, d3 / 6], [d4 / 8, d3 / 3, d2 / 2], [d3 / 6, d2 / 2, dt]])
    return F @ x, F @ P @ F.T + Q


def _predict_cv(x: F64, P: F64, dt: float, q: float) -> tuple[F64, F64]:
    """Constant velocity [pos, vel], white acceleration of spectral density q."""
    F = np.array([[1.0, dt], [0.0, 1.0]])
    Q = q * np.array([[dt ** 3 / 3, dt ** 2 / 2], [dt ** 2 / 2, dt]])
    return F @ x, F @ P @ F.T + Q


def _update_first(x: F64, P: F64, innovation: float, r: float) -> tuple[F64, F64, float]:
    """Scalar update of a measurement of the first state: one division, no inverse. Returns x, P and the
    normalised innovation squared (NIS)."""
    s = float(P[0, 0]) + r
    k = P[:, 0] / s
    x = x + k * innovation
    P = P - np.outer(k, P[0, :])
    P = 0.5 * (P + P.T)
    return x, P, innovation * innovation / s


def _clamp(v: float, lim: float) -> float:
    return max(-lim, min(lim, v))


# ---- estimators ------------------------------------------------------------------------------------------------

class _Estimate(NamedTuple):
    x: float
    vx: float
    ax: float
    y: float
    vy: float
    z: float
    yaw: float
    yaw_rate: float
    var_x: float
    var_vx: float
    cov_x_vx: float
    var_ax: float
    var_y: float
    var_yaw: float
    yaw_score: float
    scale: tuple[float, ...] = ()  # _ScaleFilters.estimate(); empty without scale filters


class _ScaleFilters:
    """The constant-velocity and constant-acceleration filters on u = 1 / w (module docstring)."""

    def __init__(self, cfg: TrackerConfig, ob: _Obs) -> None:
        self.cfg = cfg
        w = ob.width_px
        # K = w Z (px m) turns speeds and accelerations into u's units; with the pose's depth it carries the pose's
        # bias, which only scales the assumed process and initial noise by a few per cent
        self.k = w * ob.depth_m
        # learnt width noise (px^2): an exponentially forgetting mean of innovation samples, the prior first
        self.noise_w = float(cfg.width_noise_prior_frames)
        self.noise_sum = self.noise_w * cfg.width_sigma_px ** 2
        vu, vv = self._var_u(w), (cfg.init_speed_sigma_mps / self.k) ** 2
        self.cv = np.array([1.0 / w, 0.0])
        self.P_cv = np.diag([vu, vv])
        self.ca = np.array([1.0 / w, 0.0, 0.0])
        self.P_ca = np.diag([vu, vv, (cfg.init_accel_sigma_mps2 / self.k) ** 2])

    @property
    def width_noise_px(self) -> float:
        return math.sqrt(self.noise_sum / self.noise_w)

    def _var_u(self, w: float) -> float:
        return self.noise_sum / self.noise_w / (w * w) ** 2  # d(1/w) = -dw / w^2

    def predict(self, dt: float) -> None:
        k2 = self.k * self.k
        self.cv, self.P_cv = _predict_cv(self.cv, self.P_cv, dt, self.cfg.scale_cv_accel_psd / k2)
        self.ca, self.P_ca = _predict_ca(self.ca, self.P_ca, dt, self.cfg.scale_jerk_psd / k2)

    def update(self, ob: _Obs) -> None:
        w = ob.width_px
        r = self._var_u(w)
        nu = 1.0 / w - float(self.cv[0])
        # the measurement's share of the innovation, back in px^2, is an unbiased sample of the width noise
        sample = nu * nu * r / (float(self.P_cv[0, 0]) + r) * (w * w) ** 2
        lam = 1.0 - 1.0 / self.cfg.width_noise_memory_frames
        self.noise_w = lam * self.noise_w + 1.0
        self.noise_sum = lam * self.noise_sum + sample
        self.cv, self.P_cv, _ = _update_first(self.cv, self.P_cv, nu, r)
        self.ca, self.P_ca, _ = _update_first(self.ca, self.P_ca, 1.0 / w - float(self.ca[0]), r)
        self.k = w * ob.depth_m

    def estimate(self) -> tuple[float, ...]:
        """(CV rate, its variance, CA rate, its variance, CA acceleration over depth, its variance, their
        covariance, learnt width noise): rate = -u'/u (1/s), acceleration over depth = -u''/u (1/s^2),
        first-order propagation; noise in px."""
        u, du = float(self.cv[0]), float(self.cv[1])
        ua, dua, ddua = (float(v) for v in self.ca)
        if not (u > 0.0 and ua > 0.0):
            return ()
        j = np.array([du / (u * u), -1.0 / u])
        j_rate = np.array([dua / (ua * ua), -1.0 / ua, 0.0])
        j_acc = np.array([ddua / (ua * ua), 0.0, -1.0 / ua])
        P = self.P_ca
        return (-du / u, float(j @ self.P_cv @ j), -dua / ua, float(j_rate @ P @ j_rate), -ddua / ua,
                float(j_acc @ P @ j_acc), float(j_rate @ P @ j_acc), self.width_noise_px)


class _KalmanEstimator:
    """The filter described in the module docstring."""

    def __init__(self, cfg: TrackerConfig, ob: _Obs) -> None:
        self.cfg = cfg
        p, C = ob.p[0], ob.C
        self.lon = np.array([p[0], 0.0, 0.0])
        self.P_lon = np.diag([C[0, 0], cfg.init_speed_sigma_mps ** 2, cfg.init_accel_sigma_mps2 ** 2])
        self.lat = np.array([p[1], 0.0])
        self.P_lat = np.diag([C[1, 1], cfg.init_lateral_speed_sigma_mps ** 2])
        self.z = np.array([p[2]])
        self.P_z = np.array([[C[2, 2]]])
        # yaw hypotheses: A from the lower-error candidate, B from the other (or the same if there is one)
        yb = ob.yaw[1] if ob.yaw.shape[0] > 1 else ob.yaw[0]
        self.yaw = [np.array([ob.yaw[0], 0.0]), np.array([yb, 0.0])]
        P0 = np.diag([ob.yaw_var, cfg.init_yaw_rate_sigma_rps ** 2])
        self.P_yaw = [P0.copy(), P0.copy()]
        self.score = 0.0  # log-likelihood ratio, > 0 favours hypothesis B
        self.active = 0
        self.scale = _ScaleFilters(cfg, ob)

    def predict(self, dt: float) -> None:
        c = self.cfg
        self.lon, self.P_lon = _predict_ca(self.lon, self.P_lon, dt, c.jerk_psd)
        self.scale.predict(dt)
        self.lat, self.P_lat = _predict_cv(self.lat, self.P_lat, dt, c.lateral_accel_psd)
        self.P_z = self.P_z + c.height_rate_psd * dt
        for h in (0, 1):
            self.yaw[h], self.P_yaw[h] = _predict_cv(self.yaw[h], self.P_yaw[h], dt, c.yaw_accel_psd)

    def predicted_xy(self) -> tuple[F64, F64]:
        return np.array([self.lon[0], self.lat[0]]), np.diag([self.P_lon[0, 0], self.P_lat[0, 0]])

    def position(self) -> F64:
        return np.array([self.lon[0], self.lat[0], self.z[0]])

    def _yaw_cost(self, h: int, y: float, r: float) -> float:
        d = fold_yaw(y - float(self.yaw[h][0]))
        return d * d / (float(self.P_yaw[h][0, 0]) + r)

    def update(self, ob: _Obs) -> None:
        c = self.cfg
        r = ob.yaw_var
        k = ob.yaw.shape[0]
        # pair candidates with hypotheses by closeness to each hypothesis' prediction (temporal consistency)
        if k == 2:
            straight = self._yaw_cost(0, ob.yaw[0], r) + self._yaw_cost(1, ob.yaw[1], r)
            crossed = self._yaw_cost(0, ob.yaw[1], r) + self._yaw_cost(1, ob.yaw[0], r)
            pick = (0, 1) if straight <= crossed else (1, 0)
            nis = [0.0, 0.0]
            for h in (0, 1):
                innov = fold_yaw(float(ob.yaw[pick[h]]) - float(self.yaw[h][0]))
                self.yaw[h], self.P_yaw[h], nis[h] = _update_first(self.yaw[h], self.P_yaw[h], innov, r)
                self.yaw[h][0] = fold_yaw(float(self.yaw[h][0]))
            ea, eb = ob.err[pick[0]], ob.err[pick[1]]
            # -log likelihood of 8 residuals of sigma px each is 4 rms^2 / sigma^2; the yaw innovation adds NIS/2
            step = 4.0 * (ea * ea - eb * eb) / (c.reproj_sigma_px ** 2) + 0.5 * (nis[0] - nis[1])
            step = _clamp(step, c.hyp_step_max)
        else:
            # one candidate: it belongs to the nearer hypothesis, which is the only one updated
            h = 0 if self._yaw_cost(0, ob.yaw[0], r) <= self._yaw_cost(1, ob.yaw[0], r) else 1
            innov = fold_yaw(float(ob.yaw[0]) - float(self.yaw[h][0]))
            self.yaw[h], self.P_yaw[h], _ = _update_first(self.yaw[h], self.P_yaw[h], innov, r)
            self.yaw[h][0] = fold_yaw(float(self.yaw[h][0]))
            pick = (0, -1) if h == 0 else (-1, 0)
            step = -c.hyp_step_max if h == 0 else c.hyp_step_max
        self.score = _clamp(self.score + step, c.hyp_score_max)
        if self.active == 0 and self.score > c.hyp_switch:
            self.active = 1
        elif self.active == 1 and self.score < -c.hyp_switch:
            self.active = 0
        chosen = pick[self.active]
        p = ob.p[chosen if chosen >= 0 else 0]
        C = ob.C
        self.lon, self.P_lon, _ = _update_first(self.lon, self.P_lon, float(p[0] - self.lon[0]), float(C[0, 0]))
        self.lat, self.P_lat, _ = _update_first(self.lat, self.P_lat, float(p[1] - self.lat[0]), float(C[1, 1]))
        self.z, self.P_z, _ = _update_first(self.z, self.P_z, float(p[2] - self.z[0]), float(C[2, 2]))
        self.scale.update(ob)

    def estimate(self) -> _Estimate:
        a = self.active
        # report the score signed so that > 0 always means evidence for the reported hypothesis
        return _Estimate(
            x=float(self.lon[0]), vx=float(self.lon[1]), ax=float(self.lon[2]), y=float(self.lat[0]),
            vy=float(self.lat[1]), z=float(self.z[0]), yaw=float(self.yaw[a][0]), yaw_rate=float(self.yaw[a][1]),
            var_x=float(self.P_lon[0, 0]), var_vx=float(self.P_lon[1, 1]), cov_x_vx=float(self.P_lon[0, 1]),
            var_ax=float(self.P_lon[2, 2]), var_y=float(self.P_lat[0, 0]), var_yaw=float(self.P_yaw[a][0, 0]),
            yaw_score=self.score if a == 1 else -self.score, scale=self.scale.estimate())


class _DifferencingEstimator:
    """The seed paper's method: no filter; speed and acceleration by differencing adjacent frames, yaw from the
    lower-error candidate of each frame. Variances follow from the measurement noise by the same differences."""

    def __init__(self, cfg: TrackerConfig, ob: _Obs) -> None:
        self.cfg = cfg
        self.t = ob.time_s
        self.p = ob.p[0].copy()
        self.C = ob.C.copy()
        self.yaw = float(ob.yaw[0])
        self.v: F64 | None = None  # (vx, vy, yaw rate) once two frames were seen
        self.ax: float | None = None
        self.dt = 0.0
        self.t_pred = ob.time_s
        self.yaw_var = ob.yaw_var

    def predict(self, dt: float) -> None:
        self.t_pred += dt

    def predicted_xy(self) -> tuple[F64, F64]:
        gap = self.t_pred - self.t
        vx, vy = (0.0, 0.0) if self.v is None else (float(self.v[0]), float(self.v[1]))
        # the last position moved on by the last difference, with twice the measurement noise and a speed margin
        sv = self.cfg.init_speed_sigma_mps * gap
        S = 2.0 * self.C[:2, :2] + np.diag([sv * sv, (self.cfg.init_lateral_speed_sigma_mps * gap) ** 2])
        return np.array([self.p[0] + vx * gap, self.p[1] + vy * gap]), S

    def position(self) -> F64:
        gap = self.t_pred - self.t
        v = np.zeros(3) if self.v is None else np.array([self.v[0], self.v[1], 0.0])
        return self.p + v * gap

    def update(self, ob: _Obs) -> None:
        dt = ob.time_s - self.t
        p, yaw = ob.p[0], float(ob.yaw[0])
        v = np.array([(p[0] - self.p[0]) / dt, (p[1] - self.p[1]) / dt, fold_yaw(yaw - self.yaw) / dt])
        if self.v is not None:
            self.ax = float((v[0] - self.v[0]) / dt)
        self.v, self.p, self.yaw, self.t, self.dt, self.C, self.yaw_var = v, p.copy(), yaw, ob.time_s, dt, ob.C, \
            ob.yaw_var
        self.t_pred = ob.time_s

    def estimate(self) -> _Estimate:
        c, s2 = self.cfg, float(self.C[0, 0])
        dt = self.dt
        if self.v is None or dt <= 0.0:
            vx, vy, yr, var_vx, cov = 0.0, 0.0, 0.0, c.init_speed_sigma_mps ** 2, 0.0
        else:
            vx, vy, yr = float(self.v[0]), float(self.v[1]), float(self.v[2])
            var_vx, cov = 2.0 * s2 / dt ** 2, s2 / dt
        if self.ax is None or dt <= 0.0:
            ax, var_ax = 0.0, c.init_accel_sigma_mps2 ** 2
        else:
            ax, var_ax = self.ax, 6.0 * s2 / dt ** 4
        return _Estimate(x=float(self.p[0]), vx=vx, ax=ax, y=float(self.p[1]), vy=vy, z=float(self.p[2]),
                         yaw=self.yaw, yaw_rate=yr, var_x=s2, var_vx=var_vx, cov_x_vx=cov, var_ax=var_ax,
                         var_y=float(self.C[1, 1]), var_yaw=self.yaw_var, yaw_score=0.0)


# ---- tracks ----------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class TrackState:
    """One track after a frame. Body frame (x forward, y left, z up; m, m/s, m/s^2, rad, rad/s)."""

    track_id: int  # 1, 2, ...; never reused
    time_s: float
    confirmed: bool
    measured: bool  # a measurement updated the track in this frame (False: coasting on the prediction)
    key: str | None
    x_m: float  # gap ahead of the front bumper (negative: behind)
    y_m: float  # lateral offset, > 0 left
    z_m: float  # plate height above the ground
    vx_mps: float  # dx/dt: < 0 while a car ahead gets closer
    ax_mps2: float  # d2x/dt2
    vy_mps: float
    yaw_rad: float  # lead's heading relative to own heading, > 0 pointing left, in [-pi/2, pi/2)
    yaw_rate_rps: float
    var_x: float  # variances (SI units squared) and the x-vx covariance, for TTC error propagation
    var_vx: float
    cov_x_vx: float
    var_ax: float
    var_y: float
    var_yaw: float
    yaw_score: float  # IPPE ambiguity evidence for the reported yaw (nats); near 0 = undecided
    width_times_s: tuple[float, ...]  # recent measured plate widths, oldest first (scale-change TTC)
    widths_px: tuple[float, ...]
    camera_x_m: float  # body x of the camera that measured the widths: scale change times its approach
    age_frames: int
    age_s: float  # time since the track's first measurement (s)
    hits: int
    misses: int  # consecutive missed frames
    # scale filters (camera depth, no plate-size prior); NaN where the estimator has none (DifferencingTracker)
    scale_rate_hz: float = math.nan  # constant-velocity filter: closing rate = 1 / TTC to the camera (1/s)
    var_scale_rate: float = math.nan
    scale_ca_rate_hz: float = math.nan  # constant-acceleration filter: closing rate (1/s) ...
    var_scale_ca_rate: float = math.nan
    scale_accel_hz2: float = math.nan  # ... and closing acceleration / camera depth (1/s^2), > 0 speeding up
    var_scale_accel: float = math.nan
    cov_scale_ca_rate_accel: float = math.nan
    width_noise_px: float = math.nan  # the width noise the scale filters learnt (px)

    @property
    def range_m(self) -> float:
        """Distance along the body x axis to the plate (m): the gap for a car ahead. For a car behind it is
        measured to the same origin (the front bumper), so it includes the own vehicle's length."""
        return abs(self.x_m)

    @property
    def closing_speed_mps(self) -> float:
        """Rate at which |x| shrinks (m/s): > 0 approaching, for a car ahead and for a car behind."""
        return -self.vx_mps if self.x_m >= 0.0 else self.vx_mps

    @property
    def closing_accel_mps2(self) -> float:
        """Rate of change of the closing speed (m/s^2): > 0 when the approach speeds up."""
        return -self.ax_mps2 if self.x_m >= 0.0 else self.ax_mps2


_SCALE_FIELDS = ("scale_rate_hz", "var_scale_rate", "scale_ca_rate_hz", "var_scale_ca_rate", "scale_accel_hz2",
                 "var_scale_accel", "cov_scale_ca_rate_accel", "width_noise_px")


def _scale_fields(scale: tuple[float, ...]) -> dict[str, float]:
    return dict(zip(_SCALE_FIELDS, scale, strict=True)) if scale else {}


class _Track:
    def __init__(self, track_id: int, ob: _Obs, est: _KalmanEstimator | _DifferencingEstimator) -> None:
        self.id = track_id
        self.key = ob.key
        self.est = est
        self.born_s = ob.time_s
        self.camera = ob.camera
        self.age = 1
        self.hits = 1
        self.misses = 0
        self.confirmed = False
        self.measured = True
        self.widths: deque[tuple[float, float]] = deque()
        self.widths.append((ob.time_s, ob.width_px))


class PlateTracker:
    """Multi-plate tracker (Kalman). Call update once per frame, with every plate measured in it (or none)."""

    def __init__(self, config: TrackerConfig | None = None) -> None:
        self.config = config if config is not None else TrackerConfig()
        self._tracks: list[_Track] = []
        self._next_id = 1
        self._time: float | None = None

    def _make_estimator(self, ob: _Obs) -> _KalmanEstimator | _DifferencingEstimator:
        return _KalmanEstimator(self.config, ob)

    def _outside_view(self, tr: _Track) -> bool:
        """The predicted plate is (partly) outside its camera's image: its centre is within half the last
        plate width of the border (a plate cut by the border is not detected), or behind the camera."""
        cam = tr.camera
        P = cam.body_to_cam(tr.est.position())
        if P[2] <= 0.1:
            return True
        u, v = cam.project(P)
        half = 0.5 * tr.widths[-1][1] if tr.widths else 0.0
        m = self.config.view_margin_px - half
        return bool(u < -0.5 - m or u > cam.width - 0.5 + m or v < -0.5 - m or v > cam.height - 0.5 + m)

    def update(self, time_s: float, measurements: Sequence[PlateMeasurement]) -> list[TrackState]:
        """Advance to time_s (s, strictly increasing), associate, update, create and delete tracks.
        Returns every live track, tentative ones included (filter on .confirmed)."""
        if not math.isfinite(time_s):
            raise TrackInputError(f"time_s must be finite, got {time_s!r}")
        if self._time is not None and not time_s > self._time:
            raise TrackInputError(f"frame time {time_s} s is not after the previous frame at {self._time} s")
        dt = 0.0 if self._time is None else time_s - self._time
        self._time = time_s
        cfg = self.config
        obs = [_observe(m, time_s, cfg) for m in measurements]
        for tr in self._tracks:
            tr.est.predict(dt)

        # gate and associate: greedy global nearest neighbour, confirmed tracks served first
        pairs: list[tuple[int, float, int, int]] = []
        for ti, tr in enumerate(self._tracks):
            mu, P = tr.est.predicted_xy()
            for mi, ob in enumerate(obs):
                if tr.key is not None and ob.key is not None and tr.key != ob.key:
                    continue
                S = P + ob.C[:2, :2]
                d = ob.p[0, :2] - mu
                det = S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]
                d2 = (S[1, 1] * d[0] * d[0] - 2.0 * S[0, 1] * d[0] * d[1] + S[0, 0] * d[1] * d[1]) / det
                if d2 <= cfg.gate_chi2:
                    pairs.append((0 if tr.confirmed else 1, float(d2), ti, mi))
        pairs.sort()
        track_of: dict[int, int] = {}
        used: set[int] = set()
        for _, _, ti, mi in pairs:
            if ti in track_of or mi in used:
                continue
            track_of[ti] = mi
            used.add(mi)

        keep: list[_Track] = []
        for ti, tr in enumerate(self._tracks):
            tr.age += 1
            if ti in track_of:
                ob = obs[track_of[ti]]
                tr.est.update(ob)
                tr.hits += 1
                tr.misses = 0
                tr.measured = True
                tr.camera = ob.camera
                tr.key = tr.key if tr.key is not None else ob.key
                tr.widths.append((time_s, ob.width_px))
            else:
                tr.misses += 1
                tr.measured = False
            while tr.widths and tr.widths[0][0] < time_s - cfg.width_history_s:
                tr.widths.popleft()
            if not tr.confirmed and tr.hits >= cfg.confirm_hits and tr.age <= cfg.confirm_window:
                tr.confirmed = True
            if tr.confirmed:
                dead = tr.misses >= cfg.max_misses
            else:
                # a tentative track dies as soon as it can no longer collect M hits in its first N frames
                dead = tr.age - tr.hits > cfg.confirm_window - cfg.confirm_hits
            if not tr.measured and self._outside_view(tr):
                dead = True
            if not dead:
                keep.append(tr)
        for mi, ob in enumerate(obs):
            if mi not in used:
                tr = _Track(self._next_id, ob, self._make_estimator(ob))
                self._next_id += 1
                if cfg.confirm_hits == 1:
                    tr.confirmed = True
                keep.append(tr)
        self._tracks = keep
        return [self._state(tr, time_s) for tr in self._tracks]

    def _state(self, tr: _Track, t: float) -> TrackState:
        e = tr.est.estimate()
        # bias budget of the pose range (module docstring); the camera distance changes like x
        cam = tr.camera.t_body_cam
        r = math.dist((e.x, e.y, e.z), (float(cam[0]), float(cam[1]), float(cam[2])))
        b, b1, b2 = self.config.range_bias_m(r, e.vx, e.ax)
        e = e._replace(var_x=e.var_x + b * b, var_vx=e.var_vx + b1 * b1, var_ax=e.var_ax + b2 * b2,
                       cov_x_vx=e.cov_x_vx + b * b1)
        return TrackState(
            track_id=tr.id, time_s=t, confirmed=tr.confirmed, measured=tr.measured, key=tr.key,
            x_m=e.x, y_m=e.y, z_m=e.z, vx_mps=e.vx, ax_mps2=e.ax, vy_mps=e.vy, yaw_rad=e.yaw,
            yaw_rate_rps=e.yaw_rate, var_x=e.var_x, var_vx=e.var_vx, cov_x_vx=e.cov_x_vx, var_ax=e.var_ax,
            var_y=e.var_y, var_yaw=e.var_yaw, yaw_score=e.yaw_score,
            width_times_s=tuple(w[0] for w in tr.widths), widths_px=tuple(w[1] for w in tr.widths),
            camera_x_m=float(tr.camera.t_body_cam[0]), age_frames=tr.age, age_s=t - tr.born_s, hits=tr.hits,
            misses=tr.misses, **_scale_fields(e.scale))

    def tracks(self) -> list[TrackState]:
        """The live tracks as of the last update."""
        return [] if self._time is None else [self._state(tr, self._time) for tr in self._tracks]


class DifferencingTracker(PlateTracker):
    """Baseline with the same association, track management and output as PlateTracker, but the seed paper's
    estimator: adjacent-frame differences for speed and acceleration, per-frame lowest-error yaw."""

    def _make_estimator(self, ob: _Obs) -> _KalmanEstimator | _DifferencingEstimator:
        return _DifferencingEstimator(self.config, ob)

"""The plate tracker in fixed point: the bit-true twin of firmware/src/track.c (same names without pfcw_track_).

Mirrors golden.track.PlateTracker (the float specification): measurements moved to the body frame with a
range-dependent covariance, greedy global-nearest-neighbour association in a Mahalanobis gate (confirmed tracks
first), M-of-N confirmation, death after K misses or once the predicted plate leaves the view, the decoupled
Kalman filters (constant acceleration on x, constant velocity on y and on each of the two IPPE yaw hypotheses,
a random walk on z), the hypothesis score, the two scale filters with the learnt width noise, and the range
bias budget of the reported variances.

Formats (golden/formats/dsp/track.yaml): states in track_pos / track_speed / track_accel (Q16 SI), yaws
track_angle (Q24 rad); the filters' covariances track_cov (Q20 SI^2, yaw filters track_yaw_cov Q28); rotation
entries and unit vectors track_ratio (Q30); the frame interval track_dt (Q30 s, clamped to TRACK_DT_MAX_US);
the learnt width noise track_noise (Q16 px^2 and frames). Every Kalman step is a scalar update of the first
state, x += P[:, 0] nu / s and P -= P[:, 0] P[0, :] / s, computed as one product and one rounded division per
entry on the upper triangle (so P stays exactly symmetric) with the diagonal clamped at 0. Innovations are
clamped to +-2^30 (Q16: 16 km, Q24: 64 rad) so that P x nu fits int64.

The scale filters run on z = u K0 instead of u = 1 / w (K0 = w x depth at the track's birth, so z starts at
the depth in metres): a constant scaling of a linear filter's state changes nothing but the units, and it
puts z and its covariance in the Q16 / Q20 metre formats. The closing rates -z'/z are unchanged.

Deviations from golden.track (documented, outside normal operation): one camera for all measurements (the
config's); the yaw of each candidate comes with the measurement (the pose stage's atan2); the view test is
pinhole (no lens distortion); frame intervals beyond TRACK_DT_MAX_US are clamped; covariances saturate at
2^11 SI^2 (a measurement noise sigma of 45 m: a plate some 260 m away); at most TRACK_MAX_TRACKS live
tracks (a birth beyond is refused with status table_full).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from golden.fixed import ttc_q as tq
from golden.fixed.fxmath import FX_SATURATED, FxFlags, div_q, div_round, isqrt64, rshift_round, sat32
from golden.fixed.fxtrig import ANGLE_Q, atan2_q30
from golden.formats import TABLE

_S = TABLE.enum("track_status")
ST_OK = _S.value("ok")
ST_NULL_ARG = _S.value("null_arg")
ST_BAD_CONFIG = _S.value("bad_config")
ST_TIME_NOT_INCREASING = _S.value("time_not_increasing")
ST_TOO_MANY_MEASUREMENTS = _S.value("too_many_measurements")
ST_BAD_MEASUREMENT = _S.value("bad_measurement")
ST_TABLE_FULL = _S.value("table_full")

PQ = TABLE.q("track_pos").frac_bits  # 16
AQ = TABLE.q("track_angle").frac_bits  # 24
CQ = TABLE.q("track_cov").frac_bits  # 20
YQ = TABLE.q("track_yaw_cov").frac_bits  # 28
RQ = TABLE.q("track_ratio").frac_bits  # 30
GQ = TABLE.q("track_gain").frac_bits  # 16
DQ = TABLE.q("track_dt").frac_bits  # 30
NQ = TABLE.q("track_noise").frac_bits  # 24
PXQ = TABLE.q("track_px").frac_bits  # 16
SQ = TABLE.q("track_score").frac_bits  # 16
VQ = TABLE.q("track_var").frac_bits  # 16
AVQ = TABLE.q("track_angle_var").frac_bits  # 24
TRQ = TABLE.q("track_rate").frac_bits  # 24
TRVQ = TABLE.q("track_rate_var").frac_bits  # 28
POSE_TQ = TABLE.q("pose_t").frac_bits  # the pose stage's translation format (23)
POSE_ERRQ = TABLE.q("pose_err").frac_bits  # and its reprojection error (12)
assert TABLE.q("pose_rot").frac_bits == RQ and POSE_TQ >= PQ and POSE_ERRQ <= PXQ
MAX_TRACKS = TABLE.const("TRACK_MAX_TRACKS")
MAX_MEAS = TABLE.const("TRACK_MAX_MEASUREMENTS")
PI = TABLE.const("TRACK_PI_Q24")
DT_MAX_US = TABLE.const("TRACK_DT_MAX_US")
MIN_DEPTH_UM = TABLE.const("TRACK_MIN_DEPTH_UM")
INNOV_LIMIT = 1 << 30
R_LIMIT = 1 << 25  # distances camera -> plate are clamped to 512 m (Q16)
G_LIMIT = 1 << 26  # the bias slope k rel / ref is clamped to 1/16 per m (Q30)
US = 1_000_000


def _clamp(x: int, lim: int, fl: FxFlags) -> int:
    if x > lim:
        fl.set(FX_SATURATED)
        return lim
    if x < -lim:
        fl.set(FX_SATURATED)
        return -lim
    return x


def fold_yaw(a: int) -> int:
    """golden fold_yaw in track_angle: ((a + pi/2) mod pi) - pi/2 with a floor modulo (result in [-pi/2, pi/2))."""
    half = PI // 2
    return (a + half) % PI - half


# ---- configuration and measurements ---------------------------------------------------------------------------

@dataclass
class TrackConfigQ:
    """pfcw_track_config_t (message track_config): golden TrackerConfig and the camera, rounded to the formats."""

    range_sigma_rel_at_ref: int
    ref_range_m: int
    range_sigma_min_m: int
    range_bias_sigmas: int
    bearing_sigma_rad: int
    yaw_sigma_rad: int
    yaw_ref_range_m: int
    reproj_sigma_px: int
    jerk_psd: int
    lateral_accel_psd: int
    height_rate_psd: int
    yaw_accel_psd: int
    init_speed_sigma_mps: int
    init_accel_sigma_mps2: int
    init_lateral_speed_sigma_mps: int
    init_yaw_rate_sigma_rps: int
    gate_chi2: int
    confirm_hits: int
    confirm_window: int
    max_misses: int
    view_margin_px: int
    width_sigma_px: int
    width_noise_prior_frames: int
    width_noise_memory_frames: int
    scale_cv_accel_psd: int
    scale_jerk_psd: int
    hyp_step_max: int
    hyp_score_max: int
    hyp_switch: int
    cam_r: list[list[int]] = field(default_factory=list)  # R_body_cam, track_ratio
    cam_t: list[int] = field(default_factory=list)  # t_body_cam, track_pos
    cam_fx: int = 0
    cam_fy: int = 0
    cam_cx: int = 0
    cam_cy: int = 0
    cam_width: int = 0
    cam_height: int = 0

    @classmethod
    def from_golden(cls, c: Any, cam: Any) -> TrackConfigQ:
        q = tq.to_q
        R = np.asarray(cam.R_body_cam)
        return cls(
            q(c.range_sigma_rel_at_ref, RQ), q(c.ref_range_m, PQ), q(c.range_sigma_min_m, PQ),
            q(c.range_bias_sigmas, GQ), q(c.bearing_sigma_rad, AQ), q(c.yaw_sigma_rad, AQ), q(c.yaw_ref_range_m, PQ),
            q(c.reproj_sigma_px, PXQ), q(c.jerk_psd, GQ), q(c.lateral_accel_psd, GQ), q(c.height_rate_psd, GQ),
            q(c.yaw_accel_psd, AQ), q(c.init_speed_sigma_mps, PQ), q(c.init_accel_sigma_mps2, PQ),
            q(c.init_lateral_speed_sigma_mps, PQ), q(c.init_yaw_rate_sigma_rps, AQ), q(c.gate_chi2, GQ),
            c.confirm_hits, c.confirm_window, c.max_misses, q(c.view_margin_px, PXQ), q(c.width_sigma_px, PXQ),
            c.width_noise_prior_frames, c.width_noise_memory_frames, q(c.scale_cv_accel_psd, GQ),
            q(c.scale_jerk_psd, GQ), q(c.hyp_step_max, SQ), q(c.hyp_score_max, SQ), q(c.hyp_switch, SQ),
            [[q(float(R[i, j]), RQ) for j in range(3)] for i in range(3)],
            [q(float(v), PQ) for v in cam.t_body_cam], q(cam.fx, PXQ), q(cam.fy, PXQ), q(cam.cx, PXQ),
            q(cam.cy, PXQ), int(cam.width), int(cam.height))

    def flat(self) -> dict[str, int]:
        out = {k: v for k, v in self.__dict__.items() if k not in ("cam_r", "cam_t")}
        out.update({f"cam_r{i}{j}": self.cam_r[i][j] for i in range(3) for j in range(3)})
        out.update({f"cam_t{i}": self.cam_t[i] for i in range(3)})
        return out

    def to_bytes(self) -> bytes:
        return tq.pack("track_config", tq._Attrs(self.flat()))


def config_ok(c: TrackConfigQ) -> bool:
    """The stated ranges (pfcw_track_config_ok): noises and densities > 0 and bounded so every product fits,
    M <= N, counts >= 1, a camera with positive size and focal lengths."""
    pos = (c.ref_range_m, c.range_sigma_min_m, c.bearing_sigma_rad, c.yaw_sigma_rad, c.yaw_ref_range_m,
           c.reproj_sigma_px, c.jerk_psd, c.lateral_accel_psd, c.height_rate_psd, c.yaw_accel_psd,
           c.init_speed_sigma_mps, c.init_accel_sigma_mps2, c.init_lateral_speed_sigma_mps,
           c.init_yaw_rate_sigma_rps, c.gate_chi2, c.width_sigma_px, c.scale_cv_accel_psd, c.scale_jerk_psd,
           c.hyp_step_max, c.hyp_score_max, c.hyp_switch)
    if not all(0 < v <= 1 << 24 for v in pos):  # at most 256 in Q16 (1 in the Q24 ones)
        return False
    if not (0 < c.cam_fx <= 1 << 30 and 0 < c.cam_fy <= 1 << 30 and abs(c.cam_cx) <= 1 << 30
            and abs(c.cam_cy) <= 1 << 30):
        return False
    if not (0 < c.range_sigma_rel_at_ref <= 1 << (RQ - 2) and 0 <= c.range_bias_sigmas <= 16 << GQ
            and c.ref_range_m >= 1 << PQ):
        return False
    if not (abs(c.view_margin_px) <= 1 << 24 and all(abs(v) <= 1 << 24 for v in c.cam_t)):
        return False
    if not all(abs(v) <= 1 << RQ for row in c.cam_r for v in row):
        return False
    counts = (c.confirm_hits, c.confirm_window, c.max_misses, c.width_noise_prior_frames,
              c.width_noise_memory_frames)
    if not all(1 <= v <= 1 << 12 for v in counts) or c.confirm_hits > c.confirm_window:
        return False
    if not (c.hyp_step_max <= c.hyp_score_max and c.hyp_switch < c.hyp_score_max):
        return False
    return 0 < c.cam_width <= 1 << 14 and 0 < c.cam_height <= 1 << 14


@dataclass
class CandQ:
    t: list[int]  # camera-frame position, track_pos
    yaw: int  # body-frame yaw, track_angle
    reproj: int  # track_px


@dataclass
class MeasQ:
    """pfcw_plate_meas_t (message track_meas)."""

    key: int
    width_px: int
    cands: list[CandQ]

    @classmethod
    def from_golden(cls, m: Any, keys: dict[str | None, int]) -> MeasQ:
        """From a golden.track.PlateMeasurement; keys maps plate keys to ids (0 for None, new ids as met)."""
        from golden.track import yaw_in_body

        kid = 0 if m.key is None else keys.setdefault(m.key, len(keys) + 1)
        cands = [CandQ([tq.to_q(float(v), PQ) for v in c.T], tq.to_q(yaw_in_body(c.R, m.camera), AQ),
                       tq.to_q(c.reproj_rms_px, PXQ)) for c in m.candidates]
        return cls(kid, tq.to_q(m.width_px, PXQ), cands)

    def flat(self) -> dict[str, int]:
        out = {"key": self.key, "n_cand": len(self.cands), "width_px": self.width_px}
        for i in range(2):
            c = self.cands[i] if i < len(self.cands) else CandQ([0, 0, 0], 0, 0)
            out.update({f"cand{i}_tx_m": c.t[0], f"cand{i}_ty_m": c.t[1], f"cand{i}_tz_m": c.t[2],
                        f"cand{i}_yaw_rad": c.yaw, f"cand{i}_reproj_px": c.reproj})
        return out

    def to_bytes(self) -> bytes:
        return tq.pack("track_meas", tq._Attrs(self.flat()))


def cand_from_pose(R: list[list[int]], T: list[int], err: int, c: TrackConfigQ, fl: FxFlags) -> CandQ:
    """One candidate from the pose stage's output (formats pose_rot Q30, pose_t Q23, pose_err Q12; see
    golden/formats/dsp/pose.yaml): T rounded to track_pos, the error shifted to track_px, and the yaw of golden
    yaw_in_body: the plate normal n = R_body_cam R[:, 2] (Q30 x Q30 sums -> Q30), atan2(n_y, n_x) by CORDIC
    (fxtrig, Q30) rounded to track_angle and folded. A vertical normal (n_x = n_y = 0) gives yaw 0, FX_DOMAIN."""
    n = [rshift_round(sum(c.cam_r[i][k] * R[k][2] for k in range(3)), RQ) for i in range(2)]
    yaw = fold_yaw(rshift_round(atan2_q30(n[1], n[0], fl), ANGLE_Q - AQ))
    return CandQ([rshift_round(v, POSE_TQ - PQ) for v in T], yaw, sat32(err * (1 << (PXQ - POSE_ERRQ)), fl))


def meas_ok(m: MeasQ) -> bool:
    """golden PlateMeasurement's checks: 1 or 2 candidates, each in front of the camera, a positive width;
    reprojection errors >= 0."""
    return 1 <= len(m.cands) <= 2 and m.width_px > 0 and all(c.t[2] > 0 and c.reproj >= 0 for c in m.cands)


# ---- one frame's observation in the body frame -----------------------------------------------------------------

@dataclass
class ObsQ:
    key: int
    p: list[list[int]]  # candidates' body positions (lowest reprojection error first), track_pos
    yaw: list[int]
    err: list[int]
    C: list[list[int]]  # body covariance 3x3, track_cov
    yaw_var: int  # track_yaw_cov
    width_px: int
    depth: int  # camera z of the best candidate, track_pos


def _rot(R: list[list[int]], v: list[int]) -> list[int]:
    """R (Q30) v: each entry a sum of three Q30 x Q16 products (< 2^61 each) rounded back to Q16."""
    return [rshift_round(R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2], RQ) for i in range(3)]


def range_sigma(c: TrackConfigQ, r: int) -> int:
    """golden range_sigma_m: max(min, rel r^2 / ref) in track_pos. r^2 (Q16 x Q16 -> Q16, r <= 2^25) times rel
    (Q30 <= 1/4) -> Q46 (< 2^62) / ref (Q16) -> Q30 -> Q16."""
    rr = rshift_round(r * r, PQ)
    s = rshift_round(div_round(rr * c.range_sigma_rel_at_ref, c.ref_range_m, FxFlags()), RQ - PQ)
    return max(c.range_sigma_min_m, s)


def observe(m: MeasQ, c: TrackConfigQ, fl: FxFlags) -> ObsQ:
    """golden _observe: positions into the body frame, covariance s_r^2 along the ray and s_t^2 across it,
    rotated into the body frame as s_t^2 I + (s_r^2 - s_t^2) w w^T with w = R_body_cam u (R orthonormal)."""
    order = sorted(range(len(m.cands)), key=lambda i: m.cands[i].reproj)  # stable, as golden's sorted
    cands = [m.cands[i] for i in order]
    p = [[sat32(a + b, fl) for a, b in zip(_rot(c.cam_r, cd.t), c.cam_t, strict=True)] for cd in cands]
    T = cands[0].t
    # r = |T|: sum of squares Q32 (each |T_i| < 2^31, so < 2^64 in uint64), isqrt -> Q16; clamped to 2^25
    # (512 m) so that r^2 rel (rel <= 1/4) fits int64
    r = min(isqrt64(T[0] * T[0] + T[1] * T[1] + T[2] * T[2], fl), R_LIMIT)
    # u = T / r in Q30 (|T_i| <= r, so |u_i| <= 1)
    u = [div_q(t, r, RQ, fl) for t in T] if r > 0 else [0, 0, 0]
    # w = R u (Q30), clamped to +-1 so that w_i w_j dv below stays < 2^61
    w = [_clamp(rshift_round(c.cam_r[i][0] * u[0] + c.cam_r[i][1] * u[1] + c.cam_r[i][2] * u[2], RQ), 1 << RQ, fl)
         for i in range(3)]
    s_r = range_sigma(c, r)
    s_t = rshift_round(c.bearing_sigma_rad * r, AQ)  # Q24 x Q16 -> Q16
    # squares Q32 -> Q20, saturated at 2^11 m^2 (module docstring)
    vr = sat32(rshift_round(s_r * s_r, 2 * PQ - CQ), fl)
    vt = sat32(rshift_round(s_t * s_t, 2 * PQ - CQ), fl)
    dv = vr - vt
    C = [[0] * 3 for _ in range(3)]
    for i in range(3):
        for j in range(i, 3):
            # w_i w_j: Q60 -> Q30; x dv (Q20) -> Q50 -> Q20
            ww = rshift_round(w[i] * w[j], RQ)
            v = rshift_round(ww * dv, RQ) + (vt if i == j else 0)
            C[i][j] = C[j][i] = sat32(v, fl)
    # yaw sigma = yaw_sigma x max(1, r / yaw_ref): Q24; squared Q48 -> Q28
    ratio = max(1 << GQ, div_q(r, c.yaw_ref_range_m, GQ, fl))
    ys = sat32(rshift_round(c.yaw_sigma_rad * ratio, GQ), fl)
    yv = sat32(rshift_round(ys * ys, 2 * AQ - YQ), fl)
    return ObsQ(m.key, p, [cd.yaw for cd in cands], [cd.reproj for cd in cands], C, yv, m.width_px, T[2])


# ---- small Kalman pieces (golden's, one for one) ---------------------------------------------------------------

def _dt_pow(dt: int) -> list[int]:
    """[1, dt, dt^2, dt^3, dt^4, dt^5] in track_dt (Q30), each a rounded product of the previous and dt."""
    out = [1 << DQ, dt]
    for _ in range(4):
        out.append(rshift_round(out[-1] * dt, DQ))
    return out


def _qterm(q: int, dn: int, c: int) -> int:
    """q dt^n / c, the white-noise integral of one Q entry, in Q(qq + 30) (int64: q <= 2^24, dt^n <= 2^30).
    Divided before the caller's rounding shift into the covariance format, so the divisor's rounding is the
    finer one (c is 1..20, never 0: no flag)."""
    return div_round(q * dn, c, FxFlags())


def predict_ca(x: list[int], P: list[list[int]], dt: int, q: int, qq: int, pq: int, fl: FxFlags) -> None:
    """golden _predict_ca in place: x in Q16, P in Q(pq), dt Q30, q (white jerk density) in Q(qq).
    F P F^T as (F P) F^T with every product of an entry and dt (or dt^2 / 2) rounded; Q from dt's powers."""
    d = _dt_pow(dt)
    h = rshift_round(d[2], 1)  # dt^2 / 2, Q30
    x[0] = sat32(x[0] + rshift_round(x[1] * dt, DQ) + rshift_round(x[2] * h, DQ), fl)
    x[1] = sat32(x[1] + rshift_round(x[2] * dt, DQ), fl)
    A = [[0] * 3 for _ in range(3)]  # F P, saturated to int32 (products with dt below stay < 2^61)
    for j in range(3):
        A[0][j] = sat32(P[0][j] + rshift_round(P[1][j] * dt, DQ) + rshift_round(P[2][j] * h, DQ), fl)
        A[1][j] = sat32(P[1][j] + rshift_round(P[2][j] * dt, DQ), fl)
        A[2][j] = P[2][j]
    coef = ((5, 20), (4, 8), (3, 6), (3, 3), (2, 2), (1, 1))  # (power, divisor) of Q00, Q01, Q02, Q11, Q12, Q22
    k = 0
    sh = qq + DQ - pq
    for i in range(3):
        for j in range(i, 3):
            a = A[i]  # (A F^T)_ij
            v = a[j] if j == 2 else a[1] + rshift_round(a[2] * dt, DQ) if j == 1 else \
                a[0] + rshift_round(a[1] * dt, DQ) + rshift_round(a[2] * h, DQ)
            n, cdiv = coef[k]
            k += 1
            v += rshift_round(_qterm(q, d[n], cdiv), sh)
            P[i][j] = P[j][i] = sat32(v, fl)
    for i in range(3):
        P[i][i] = max(P[i][i], 0)


def predict_cv(x: list[int], P: list[list[int]], dt: int, q: int, qq: int, pq: int, fl: FxFlags) -> None:
    """golden _predict_cv in place (formats as predict_ca): Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]]."""
    d = _dt_pow(dt)
    x[0] = sat32(x[0] + rshift_round(x[1] * dt, DQ), fl)
    a0 = [sat32(P[0][j] + rshift_round(P[1][j] * dt, DQ), fl) for j in range(2)]
    a1 = [P[1][0], P[1][1]]
    sh = qq + DQ - pq
    p00 = a0[0] + rshift_round(a0[1] * dt, DQ) + rshift_round(_qterm(q, d[3], 3), sh)
    p01 = a0[1] + rshift_round(_qterm(q, d[2], 2), sh)
    p11 = a1[1] + rshift_round(_qterm(q, d[1], 1), sh)
    P[0][0], P[1][1] = max(sat32(p00, fl), 0), max(sat32(p11, fl), 0)
    P[0][1] = P[1][0] = sat32(p01, fl)


def update_first(x: list[int], P: list[list[int]], innov: int, r: int, fl: FxFlags) -> int:
    """golden _update_first in place: s = P00 + r; x_i += P_i0 nu / s; P_ij -= P_i0 P_0j / s (upper triangle,
    mirrored: exactly symmetric), diagonal clamped at 0. Returns s (the NIS is the caller's, in its formats)."""
    n = len(x)
    nu = _clamp(innov, INNOV_LIMIT, fl)
    s = P[0][0] + r
    col = [P[i][0] for i in range(n)]
    for i in range(n):
        x[i] = sat32(x[i] + div_round(col[i] * nu, s, fl), fl)
    for i in range(n):
        for j in range(i, n):
            v = sat32(P[i][j] - div_round(col[i] * col[j], s, fl), fl)
            P[i][j] = P[j][i] = v
    for i in range(n):
        P[i][i] = max(P[i][i], 0)
    return s


# ---- the scale filters ------------------------------------------------------------------------------------------

@dataclass
class ScaleQ:
    """golden _ScaleFilters on z = u K0 (module docstring)."""

    k0: int  # K0 = w x depth at birth, Q16 px m
    k: int  # current w x depth, Q16
    noise_w: int  # track_noise (frames)
    noise_sum: int  # track_noise (px^2)
    cv: list[int]
    P_cv: list[list[int]]
    ca: list[int]
    P_ca: list[list[int]]


def _var_z(noise_w: int, noise_sum: int, w: int, k0: int, fl: FxFlags) -> int:
    """golden _var_u scaled: n2 / w^4 x K0^2 = n2 (K0 / w^2)^2 (track_cov). a = K0 / w / w: two divisions
    (Q16 / Q16 << 16 -> Q16 m, then / px << 20 -> Q20 m/px); a^2 -> Q20 (saturated at 2048, a plate of 8 px
    at 360 m); x n2 (Q16 px^2) -> Q36 -> Q20."""
    n2 = div_q(noise_sum, noise_w, NQ, fl)
    zm = div_q(k0, w, PQ, fl)
    a = div_q(zm, w, 20, fl)
    a2 = sat32(rshift_round(a * a, 20), fl)
    return sat32(rshift_round(n2 * a2, NQ + 20 - CQ), fl)


def scale_init(c: TrackConfigQ, ob: ObsQ, fl: FxFlags) -> ScaleQ:
    w = ob.width_px
    k0 = sat32(rshift_round(w * ob.depth, PXQ), fl)  # Q16 px x Q16 m -> Q16
    nw = c.width_noise_prior_frames << NQ  # <= 2^12 frames (config_ok)
    ns = sat32(c.width_noise_prior_frames * rshift_round(c.width_sigma_px * c.width_sigma_px, 2 * PXQ - NQ), fl)
    vz = _var_z(nw, ns, w, k0, fl)
    vv = sat32(rshift_round(c.init_speed_sigma_mps * c.init_speed_sigma_mps, 2 * PQ - CQ), fl)
    va = sat32(rshift_round(c.init_accel_sigma_mps2 * c.init_accel_sigma_mps2, 2 * PQ - CQ), fl)
    z0 = div_q(k0, w, PQ, fl)  # = depth, up to the rounding of K0
    return ScaleQ(k0, k0, nw, ns, [z0, 0], [[vz, 0], [0, vv]], [z0, 0, 0], [[vz, 0, 0], [0, vv, 0], [0, 0, va]])


def scale_predict(s: ScaleQ, c: TrackConfigQ, dt: int, fl: FxFlags) -> None:
    """golden: process densities psd / k^2 in u, i.e. psd (K0 / k)^2 in z (rho Q24, rho^2 Q24, x psd Q16)."""
    rho = div_q(s.k0, s.k, 24, fl) if s.k > 0 else 1 << 24
    rho2 = sat32(rshift_round(rho * rho, 24), fl)
    q_cv = sat32(rshift_round(c.scale_cv_accel_psd * rho2, 24), fl)
    q_ca = sat32(rshift_round(c.scale_jerk_psd * rho2, 24), fl)
    predict_cv(s.cv, s.P_cv, dt, q_cv, GQ, CQ, fl)
    predict_ca(s.ca, s.P_ca, dt, q_ca, GQ, CQ, fl)


def scale_update(s: ScaleQ, c: TrackConfigQ, ob: ObsQ, fl: FxFlags) -> None:
    w = ob.width_px
    r = _var_z(s.noise_w, s.noise_sum, w, s.k0, fl)
    zm = div_q(s.k0, w, PQ, fl)  # the measurement K0 / w, Q16 m
    nu = zm - s.cv[0]
    # learnt noise sample nu^2 r / (P00 + r) back in px^2: nu_px = nu w / zm (w^2 / K0 = w / zm, Q24 px/m)
    b = div_q(w, zm, 24, fl) if zm > 0 else 0
    # Q16 px, clamped to 256 px so that its square times frac below stays < 2^62
    nu_px = _clamp(rshift_round(_clamp(nu, INNOV_LIMIT, fl) * b, 24), 1 << 24, fl)
    frac = div_q(r, s.P_cv[0][0] + r, RQ, fl)  # Q30 in [0, 1]
    sample = sat32(rshift_round(rshift_round(nu_px * nu_px, 2 * PXQ - NQ) * frac, RQ), fl)  # Q24 px^2
    mem = c.width_noise_memory_frames
    lam = div_q(mem - 1, mem, RQ, fl)
    s.noise_w = sat32(rshift_round(lam * s.noise_w, RQ) + (1 << NQ), fl)
    s.noise_sum = sat32(rshift_round(lam * s.noise_sum, RQ) + sample, fl)
    update_first(s.cv, s.P_cv, nu, r, fl)
    update_first(s.ca, s.P_ca, zm - s.ca[0], r, fl)
    s.k = sat32(rshift_round(w * ob.depth, PXQ), fl)


def _rate_var(p00: int, p01: int, p11: int, rho: int, z: int, fl: FxFlags) -> int:
    """j P j^T for j = [rho, -1] / z (rho = dz / z, the negated rate, Q24): (P11 - 2 rho P01 + rho^2 P00) / z^2,
    numerator in Q20, then two divisions by z (Q16) -> track_rate_var (Q28), saturated. rho is clamped to
    +-2^27 (8 1/s) here so rho^2 P00 fits int64 (the variance of a TTC below 125 ms is then approximate)."""
    rho = _clamp(rho, 1 << 27, fl)
    rr = rshift_round(rho * rho, 24)
    num = p11 - 2 * rshift_round(rho * p01, 24) + rshift_round(rr * p00, 24)
    v1 = div_q(sat32(num, fl), z, PQ, fl)  # Q20 / Q16 << 16 -> Q20
    return div_q(v1, z, TRVQ - CQ + PQ, fl)  # Q20 / Q16 << 24 -> Q28


def scale_estimate(s: ScaleQ, fl: FxFlags) -> tuple[int, ...] | None:
    """golden estimate(): (cv rate, var, ca rate, var, ca accel, var, cov, width noise) in track_rate /
    track_rate_var / track_px, or None when z <= 0."""
    z, dz = s.cv
    za, dza, ddza = s.ca
    if not (z > 0 and za > 0):
        return None
    rate = div_q(-dz, z, TRQ, fl)  # Q16 / Q16 << 24
    v_rate = _rate_var(s.P_cv[0][0], s.P_cv[0][1], s.P_cv[1][1], -rate, z, fl)
    rate_a = div_q(-dza, za, TRQ, fl)
    acc = div_q(-ddza, za, TRQ, fl)
    P = s.P_ca
    v_rate_a = _rate_var(P[0][0], P[0][1], P[1][1], -rate_a, za, fl)
    v_acc = _rate_var(P[0][0], P[0][2], P[2][2], -acc, za, fl)
    # cov = (rho' alpha' P00 - rho' P02 - alpha' P01 + P12) / za^2 with rho' = -rate_a, alpha' = -acc
    ra, al = _clamp(-rate_a, 1 << 27, fl), _clamp(-acc, 1 << 27, fl)
    num = rshift_round(rshift_round(ra * al, 24) * P[0][0], 24) - rshift_round(ra * P[0][2], 24) \
        - rshift_round(al * P[0][1], 24) + P[1][2]
    v1 = div_q(sat32(num, fl), za, PQ, fl)
    cov = div_q(v1, za, TRVQ - CQ + PQ, fl)
    n2 = div_q(s.noise_sum, s.noise_w, NQ, fl)
    noise = rshift_round(isqrt64(max(n2, 0) << NQ, fl), NQ - PXQ)  # sqrt Q24 -> Q24 -> Q16
    return rate, v_rate, rate_a, v_rate_a, acc, v_acc, cov, noise


# ---- the Kalman estimator ---------------------------------------------------------------------------------------

def _diag(*v: int) -> list[list[int]]:
    n = len(v)
    return [[v[i] if i == j else 0 for j in range(n)] for i in range(n)]


def _sq(sig: int, src_q: int, dst_q: int, fl: FxFlags) -> int:
    return sat32(rshift_round(sig * sig, 2 * src_q - dst_q), fl)


@dataclass
class KalmanQ:
    lon: list[int]
    P_lon: list[list[int]]
    lat: list[int]
    P_lat: list[list[int]]
    z: int
    P_z: int
    yaw: list[list[int]]
    P_yaw: list[list[list[int]]]
    score: int
    active: int
    scale: ScaleQ


def kalman_init(c: TrackConfigQ, ob: ObsQ, fl: FxFlags) -> KalmanQ:
    p, C = ob.p[0], ob.C
    yb = ob.yaw[1] if len(ob.yaw) > 1 else ob.yaw[0]
    p0 = _diag(ob.yaw_var, _sq(c.init_yaw_rate_sigma_rps, AQ, YQ, fl))
    return KalmanQ([p[0], 0, 0], _diag(C[0][0], _sq(c.init_speed_sigma_mps, PQ, CQ, fl),
                                       _sq(c.init_accel_sigma_mps2, PQ, CQ, fl)),
                   [p[1], 0], _diag(C[1][1], _sq(c.init_lateral_speed_sigma_mps, PQ, CQ, fl)), p[2], C[2][2],
                   [[ob.yaw[0], 0], [yb, 0]], [p0, [row[:] for row in p0]], 0, 0, scale_init(c, ob, fl))


def kalman_predict(e: KalmanQ, c: TrackConfigQ, dt: int, fl: FxFlags) -> None:
    predict_ca(e.lon, e.P_lon, dt, c.jerk_psd, GQ, CQ, fl)
    scale_predict(e.scale, c, dt, fl)
    predict_cv(e.lat, e.P_lat, dt, c.lateral_accel_psd, GQ, CQ, fl)
    e.P_z = sat32(e.P_z + rshift_round(c.height_rate_psd * dt, GQ + DQ - CQ), fl)  # Q16 x Q30 -> Q20
    for h in (0, 1):
        predict_cv(e.yaw[h], e.P_yaw[h], dt, c.yaw_accel_psd, AQ, YQ, fl)


def _yaw_cost(e: KalmanQ, h: int, y: int, r: int, fl: FxFlags) -> int:
    """d^2 / (P00 + r) (Q16): d Q24, d^2 Q48 -> Q28, / Q28 << 16."""
    d = fold_yaw(y - e.yaw[h][0])
    return div_q(rshift_round(d * d, 2 * AQ - YQ), e.P_yaw[h][0][0] + r, GQ, fl)


def _yaw_update(e: KalmanQ, h: int, y: int, r: int, fl: FxFlags) -> int:
    """One hypothesis' update; returns its NIS (Q16)."""
    innov = fold_yaw(y - e.yaw[h][0])
    s = update_first(e.yaw[h], e.P_yaw[h], innov, r, fl)
    e.yaw[h][0] = fold_yaw(e.yaw[h][0])
    return div_q(rshift_round(innov * innov, 2 * AQ - YQ), s, GQ, fl)


def kalman_update(e: KalmanQ, c: TrackConfigQ, ob: ObsQ, fl: FxFlags) -> None:
    r = ob.yaw_var
    lim = c.hyp_step_max
    if len(ob.yaw) == 2:
        straight = _yaw_cost(e, 0, ob.yaw[0], r, fl) + _yaw_cost(e, 1, ob.yaw[1], r, fl)
        crossed = _yaw_cost(e, 0, ob.yaw[1], r, fl) + _yaw_cost(e, 1, ob.yaw[0], r, fl)
        pick = (0, 1) if straight <= crossed else (1, 0)
        nis = [_yaw_update(e, h, ob.yaw[pick[h]], r, fl) for h in (0, 1)]
        # errors clamped to 16 px (flagged; beyond, the step saturates anyway) so that 4 (ea^2 - eb^2) < 2^42
        ea, eb = _clamp(ob.err[pick[0]], 1 << 20, fl), _clamp(ob.err[pick[1]], 1 << 20, fl)
        # 4 (ea^2 - eb^2) / sigma^2: Q32 / Q32 << 16 -> Q16 nats; + (nis0 - nis1) / 2
        s2 = c.reproj_sigma_px * c.reproj_sigma_px
        step = div_q(4 * (ea * ea - eb * eb), s2, SQ, fl) + rshift_round(nis[0] - nis[1], 1)
        step = max(-lim, min(lim, step))
        chosen = pick[e.active]
    else:
        h = 0 if _yaw_cost(e, 0, ob.yaw[0], r, fl) <= _yaw_cost(e, 1, ob.yaw[0], r, fl) else 1
        _yaw_update(e, h, ob.yaw[0], r, fl)
        step = -lim if h == 0 else lim
        chosen = -1  # resolved after the score below
    e.score = max(-c.hyp_score_max, min(c.hyp_score_max, e.score + step))
    if e.active == 0 and e.score > c.hyp_switch:
        e.active = 1
    elif e.active == 1 and e.score < -c.hyp_switch:
        e.active = 0
    if len(ob.yaw) == 2:
        chosen = pick[e.active]
    else:
        pk = (0, -1) if h == 0 else (-1, 0)
        chosen = pk[e.active]
    p = ob.p[chosen if chosen >= 0 else 0]
    C = ob.C
    update_first(e.lon, e.P_lon, p[0] - e.lon[0], C[0][0], fl)
    update_first(e.lat, e.P_lat, p[1] - e.lat[0], C[1][1], fl)
    zz, pz = [e.z], [[e.P_z]]
    update_first(zz, pz, p[2] - e.z, C[2][2], fl)
    e.z, e.P_z = zz[0], pz[0][0]
    scale_update(e.scale, c, ob, fl)


# ---- tracks and the tracker -------------------------------------------------------------------------------------

@dataclass
class TrackQ:
    id: int
    key: int
    est: KalmanQ
    born_us: int
    age: int = 1
    hits: int = 1
    misses: int = 0
    confirmed: int = 0
    measured: int = 1
    last_width: int = 0


@dataclass
class TrackerQ:
    """pfcw_tracker_t."""

    tracks: list[TrackQ] = field(default_factory=list)
    next_id: int = 1
    has_time: int = 0
    time_us: int = 0


def _gate_d2(mu: tuple[int, int], P: tuple[int, int], ob: ObsQ, fl: FxFlags) -> int | None:
    """Mahalanobis d^2 of the measurement's (x, y) from a track's prediction (Q16, int64), None without a gate:
    S = diag(P) + C[:2, :2]; d^2 = e0^2 / S00 + e1'^2 / S11' with e1' = d1 - S01 / S00 d0 and
    S11' = S11 - S01^2 / S00 (an LDL^T of S), each term as the square of (e / sqrt(S)) in Q16."""
    s00 = P[0] + ob.C[0][0]
    s01 = ob.C[0][1]
    s11 = P[1] + ob.C[1][1]
    if s00 <= 0:
        return None
    d0 = _clamp(ob.p[0][0] - mu[0], INNOV_LIMIT, fl)
    d1 = _clamp(ob.p[0][1] - mu[1], INNOV_LIMIT, fl)
    s11p = s11 - div_round(s01 * s01, s00, fl)  # Q20
    if s11p <= 0:
        return None
    ratio = div_q(s01, s00, 24, fl)  # Q24
    e1 = d1 - rshift_round(ratio * d0, 24)  # Q16
    lim = 1 << 31
    t = []
    for e, s in ((d0, s00), (e1, s11p)):
        root = isqrt64(s << CQ, fl)  # sqrt of Q20 -> Q20
        v = div_round(e * (1 << 20), root, fl) if root > 0 else lim  # Q16 x 2^20 / Q20 -> Q16 sigmas
        t.append(min(abs(v), lim))
    return rshift_round(t[0] * t[0], GQ) + rshift_round(t[1] * t[1], GQ)


def _outside_view(tr: TrackQ, c: TrackConfigQ, fl: FxFlags) -> bool:
    """golden _outside_view, pinhole: the predicted plate's centre within half its last width of the border
    (plus the margin), or nearer the camera than TRACK_MIN_DEPTH_UM."""
    e = tr.est
    pb = [e.lon[0] - c.cam_t[0], e.lat[0] - c.cam_t[1], e.z - c.cam_t[2]]
    # camera = R^T (p - t): column i of R
    P = [rshift_round(c.cam_r[0][i] * pb[0] + c.cam_r[1][i] * pb[1] + c.cam_r[2][i] * pb[2], RQ) for i in range(3)]
    if P[2] <= (MIN_DEPTH_UM << PQ) // US:
        return True
    # u = fx X / Z + cx: X / Z Q24 (|X / Z| clamped at 2^7), x fx (Q16) -> Q16 px
    xz = _clamp(div_round(P[0] * (1 << 24), P[2], fl), 1 << 31, fl)
    yz = _clamp(div_round(P[1] * (1 << 24), P[2], fl), 1 << 31, fl)
    u = rshift_round(xz * c.cam_fx, 24) + c.cam_cx
    v = rshift_round(yz * c.cam_fy, 24) + c.cam_cy
    half = rshift_round(tr.last_width, 1)
    m = c.view_margin_px - half
    h = 1 << (PXQ - 1)  # 0.5 px
    return u < -h - m or u > (c.cam_width << PXQ) - h + m or v < -h - m or v > (c.cam_height << PXQ) - h + m


def _state(tr: TrackQ, c: TrackConfigQ, t_us: int, fl: FxFlags) -> tq.TrackStateQ:
    """golden _state: the estimate with the range bias budget added to the reported variances."""
    e = tr.est
    x, vx, ax = e.lon
    # r = distance camera -> plate (Q16): squares Q32, isqrt
    dx, dy, dz = x - c.cam_t[0], e.lat[0] - c.cam_t[1], e.z - c.cam_t[2]
    r = min(isqrt64(dx * dx + dy * dy + dz * dz, fl), R_LIMIT)
    rr = rshift_round(r * r, PQ)
    kb = c.range_bias_sigmas
    # rel r^2 / ref <= min, in Q16 (as range_sigma)
    s = rshift_round(div_round(rr * c.range_sigma_rel_at_ref, c.ref_range_m, FxFlags()), RQ - PQ)
    if s <= c.range_sigma_min_m:
        b, b1, b2 = rshift_round(kb * c.range_sigma_min_m, GQ), 0, 0
    else:
        # g = k rel / ref: Q16 x Q30 / Q16 -> Q30 (1/m)
        g = _clamp(div_round(kb * c.range_sigma_rel_at_ref, c.ref_range_m, fl), G_LIMIT, fl)
        b = rshift_round(g * rr, RQ)  # Q30 x Q16 -> Q16 m
        gr = rshift_round(g * r, RQ)  # Q16, g r (dimensionless x 2^16)
        b1 = rshift_round(2 * gr * _clamp(vx, 1 << 24, fl), PQ)  # Q16 m/s
        inner = rshift_round(_clamp(vx, 1 << 24, fl) * _clamp(vx, 1 << 24, fl), PQ) \
            + rshift_round(r * _clamp(ax, 1 << 24, fl), PQ)
        b2 = rshift_round(2 * g * _clamp(inner, 1 << 35, fl), RQ)  # Q16 m/s^2 (2 g inner < 2^62)
    sh = CQ - VQ

    def var(p: int, add: int) -> int:
        return sat32(rshift_round(p, sh) + add, fl)

    bb = rshift_round(_clamp(b, 1 << 30, fl) ** 2, PQ)
    b11 = rshift_round(_clamp(b1, 1 << 30, fl) ** 2, PQ)
    b22 = rshift_round(_clamp(b2, 1 << 30, fl) ** 2, PQ)
    bc = rshift_round(_clamp(b, 1 << 30, fl) * _clamp(b1, 1 << 30, fl), PQ)
    sc = scale_estimate(e.scale, fl)
    a = e.active
    return tq.TrackStateQ(
        time_us=t_us, age_us=t_us - tr.born_us, track_id=tr.id, confirmed=tr.confirmed, measured=tr.measured,
        key=tr.key, age_frames=tr.age, hits=tr.hits, misses=tr.misses, has_scale=int(sc is not None),
        x_m=x, y_m=e.lat[0], z_m=e.z, vx_mps=vx, ax_mps2=ax, vy_mps=e.lat[1], yaw_rad=e.yaw[a][0],
        yaw_rate_rps=e.yaw[a][1], var_x=var(e.P_lon[0][0], bb), var_vx=var(e.P_lon[1][1], b11),
        cov_x_vx=var(e.P_lon[0][1], bc), var_ax=var(e.P_lon[2][2], b22), var_y=var(e.P_lat[0][0], 0),
        var_yaw=rshift_round(e.P_yaw[a][0][0], YQ - AVQ), yaw_score=e.score if a == 1 else -e.score,
        camera_x_m=c.cam_t[0], width_noise_px=0 if sc is None else sc[7],
        scale_rate_hz=0 if sc is None else sc[0], var_scale_rate=0 if sc is None else sc[1],
        scale_ca_rate_hz=0 if sc is None else sc[2], var_scale_ca_rate=0 if sc is None else sc[3],
        scale_accel_hz2=0 if sc is None else sc[4], var_scale_accel=0 if sc is None else sc[5],
        cov_scale_ca_rate_accel=0 if sc is None else sc[6])


def update(trk: TrackerQ, t_us: int, meas: list[MeasQ], c: TrackConfigQ) -> tuple[int, list[tq.TrackStateQ], int]:
    """golden PlateTracker.update: (status, every live track's state, fx flags). On a status other than ST_OK
    and ST_TABLE_FULL nothing changed."""
    if not config_ok(c):
        return ST_BAD_CONFIG, [], 0
    if len(meas) > MAX_MEAS:
        return ST_TOO_MANY_MEASUREMENTS, [], 0
    if not all(meas_ok(m) for m in meas):
        return ST_BAD_MEASUREMENT, [], 0
    if trk.has_time and not t_us > trk.time_us:
        return ST_TIME_NOT_INCREASING, [], 0
    fl = FxFlags()
    dt_us = 0 if not trk.has_time else t_us - trk.time_us
    if dt_us > DT_MAX_US:
        fl.set(FX_SATURATED)
        dt_us = DT_MAX_US
    dt = div_q(dt_us, US, DQ, fl)
    trk.has_time, trk.time_us = 1, t_us
    obs = [observe(m, c, fl) for m in meas]
    for tr in trk.tracks:
        kalman_predict(tr.est, c, dt, fl)
    pairs: list[tuple[int, int, int, int]] = []
    for ti, tr in enumerate(trk.tracks):
        mu = (tr.est.lon[0], tr.est.lat[0])
        P = (tr.est.P_lon[0][0], tr.est.P_lat[0][0])
        for mi, ob in enumerate(obs):
            if tr.key != 0 and ob.key != 0 and tr.key != ob.key:
                continue
            d2 = _gate_d2(mu, P, ob, fl)
            if d2 is not None and d2 <= c.gate_chi2:
                pairs.append((0 if tr.confirmed else 1, d2, ti, mi))
    pairs.sort()
    track_of: dict[int, int] = {}
    used: set[int] = set()
    for _, _, ti, mi in pairs:
        if ti in track_of or mi in used:
            continue
        track_of[ti] = mi
        used.add(mi)
    keep: list[TrackQ] = []
    for ti, tr in enumerate(trk.tracks):
        tr.age += 1
        if ti in track_of:
            ob = obs[track_of[ti]]
            kalman_update(tr.est, c, ob, fl)
            tr.hits += 1
            tr.misses = 0
            tr.measured = 1
            tr.key = tr.key if tr.key != 0 else ob.key
            tr.last_width = ob.width_px
        else:
            tr.misses += 1
            tr.measured = 0
        if not tr.confirmed and tr.hits >= c.confirm_hits and tr.age <= c.confirm_window:
            tr.confirmed = 1
        if tr.confirmed:
            dead = tr.misses >= c.max_misses
        else:
            dead = tr.age - tr.hits > c.confirm_window - c.confirm_hits
        if not tr.measured and _outside_view(tr, c, fl):
            dead = True
        if not dead:
            keep.append(tr)
    status = ST_OK
    for mi, ob in enumerate(obs):
        if mi not in used:
            if len(keep) >= MAX_TRACKS:
                status = ST_TABLE_FULL
                continue
            tr = TrackQ(trk.next_id, ob.key, kalman_init(c, ob, fl), t_us, last_width=ob.width_px)
            trk.next_id += 1
            if c.confirm_hits == 1:
                tr.confirmed = 1
            keep.append(tr)
    trk.tracks = keep
    return status, [_state(tr, c, t_us, fl) for tr in trk.tracks], fl.bits


__all__ = ["CandQ", "MeasQ", "TrackConfigQ", "TrackerQ", "cand_from_pose", "config_ok", "fold_yaw", "meas_ok",
           "observe", "predict_ca", "predict_cv", "update", "update_first"]

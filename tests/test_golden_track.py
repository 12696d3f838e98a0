"""Plate tracker: filtered relative motion in the body frame, association, birth and death, IPPE ambiguity.

Measurements are synthesised from known body-frame motions with the camera's own transforms, so every
expected value below is the motion itself (or a rule of the tracker's spec computed by hand).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from golden.camera import Camera, preset
from golden.pose.ippe import solve_ippe
from golden.track import (
    DifferencingTracker,
    PlateMeasurement,
    PlateTracker,
    PoseCandidate,
    TrackConfigError,
    TrackerConfig,
    TrackInputError,
    TrackState,
    measurements_from_poses,
    plate_width_px,
)

PLATE_W, PLATE_H = 0.44, 0.14
FPS = 30.0
V_LVS = 72.4 / 3.6  # NCAP subject speed, m/s
G = 9.80665


def plate_rotation(cam: Camera, heading: float, behind: bool = False) -> np.ndarray:
    """Plate -> camera rotation for a plate on a vehicle whose heading (body frame, rad, > 0 left) is given.
    Plate axes in the body: Y down; Z into the plate, i.e. away from the camera: the vehicle's heading for
    its rear plate seen ahead, against it for its front plate seen behind; X = Y x Z."""
    h = np.array([math.cos(heading), math.sin(heading), 0.0])
    Y = np.array([0.0, 0.0, -1.0])
    Z = -h if behind else h
    R_body_plate = np.column_stack([np.cross(Y, Z), Y, Z])
    return cam.R_body_cam.T @ R_body_plate


def crlb_like_range_sigma(r: float) -> float:
    """The brief's noise: 2 % of range at 30 m, growing with range^2."""
    return 0.02 * 30.0 * (r / 30.0) ** 2


def measure(cam: Camera, p_body: list[float], heading: float, rng: np.random.Generator | None = None, *,
            range_sigma: Callable[[float], float] | None = None, bearing_sigma: float = 0.0,
            yaw_sigma: float = 0.0, errors: tuple[float, float] = (0.3, 0.9), behind: bool = False,
            key: str | None = None) -> PlateMeasurement:
    """A plate at p_body with IPPE's two candidates: the true pose (error errors[0]) and the mirror image of
    its yaw about the line of sight (error errors[1]), at the same (noisy) position."""
    T = cam.body_to_cam(np.asarray(p_body, dtype=np.float64))
    yaw = heading
    if rng is not None:
        r = float(np.linalg.norm(T))
        u = T / r
        if range_sigma is not None:
            T = T + u * rng.normal() * range_sigma(r)
        n = rng.normal(size=3) * bearing_sigma * r
        T = T + n - u * float(n @ u)
        yaw = heading + rng.normal() * yaw_sigma
    d = np.asarray(p_body) - cam.t_body_cam
    bearing = math.atan2(d[1], d[0])
    if behind:
        bearing = bearing - math.pi if bearing > 0 else bearing + math.pi
    R_true, R_wrong = plate_rotation(cam, yaw, behind), plate_rotation(cam, 2 * bearing - yaw, behind)
    corners = cam.project(np.array([[-PLATE_W / 2, -PLATE_H / 2, 0], [PLATE_W / 2, -PLATE_H / 2, 0],
                                    [PLATE_W / 2, PLATE_H / 2, 0], [-PLATE_W / 2, PLATE_H / 2, 0]]) @ R_true.T + T)
    return PlateMeasurement(key, (PoseCandidate(R_true, T, errors[0]), PoseCandidate(R_wrong, T, errors[1])),
                            plate_width_px(corners), corners, cam)


def confirmed(states: list[TrackState]) -> list[TrackState]:
    return [s for s in states if s.confirmed]


def oldest(states: list[TrackState]) -> TrackState:
    """The longest-lived confirmed track (a rare 3.7-sigma outlier may spawn a short-lived tentative one)."""
    return min(confirmed(states), key=lambda s: s.track_id)


def test_constant_speed_approach_without_noise_is_tracked_exactly() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    for k in range(int(2.0 * FPS)):
        t = k / FPS
        (s,) = tracker.update(t, [measure(cam, [60.0 - V_LVS * t, 0.4, 0.5], 0.0)])
    x_true = 60.0 - V_LVS * t
    assert s.confirmed and s.track_id == 1
    assert s.x_m == pytest.approx(x_true, abs=0.01)
    assert s.range_m == pytest.approx(x_true, abs=0.01)
    # a car ahead getting closer: dx/dt < 0, closing speed > 0
    # the filter started from zero speed and trusts a 60 m plate little: 2 s leave 0.25 % of the speed
    assert s.vx_mps == pytest.approx(-V_LVS, abs=0.05)
    assert s.closing_speed_mps == pytest.approx(V_LVS, abs=0.05)
    assert s.closing_accel_mps2 == pytest.approx(0.0, abs=0.1)
    assert (s.y_m, s.z_m) == pytest.approx((0.4, 0.5), abs=1e-3)
    assert s.vy_mps == pytest.approx(0.0, abs=1e-3)
    assert s.yaw_rad == pytest.approx(0.0, abs=1e-6)


def _approach_errors(cls: type[PlateTracker], seed: int) -> np.ndarray:
    """Closing-speed errors after 0.7 s settling, 72.4 km/h from 60 m to 10 m, brief's noise model."""
    cam, tracker = preset("eyeq3"), cls()
    rng = np.random.default_rng(seed)
    errs = []
    for k in range(int(2.5 * FPS)):
        t = k / FPS
        m = measure(cam, [60.0 - V_LVS * t, 0.3, 0.6], 0.0, rng, range_sigma=crlb_like_range_sigma,
                    bearing_sigma=0.002, yaw_sigma=math.radians(2.0))
        s = tracker.update(t, [m])
        if t > 0.7:
            errs.append(oldest(s).closing_speed_mps - V_LVS)
    return np.array(errs)


def test_noisy_approach_closing_speed_is_unbiased_and_far_better_than_frame_differencing() -> None:
    kf = np.concatenate([_approach_errors(PlateTracker, s) for s in range(3)])
    diff = np.concatenate([_approach_errors(DifferencingTracker, s) for s in range(3)])
    rms_kf, rms_diff = float(np.sqrt(np.mean(kf ** 2))), float(np.sqrt(np.mean(diff ** 2)))
    # frame differencing: sigma_v = sqrt(2) sigma_r / dt = 21 m/s already at 30 m (0.6 m at 30 fps)
    assert rms_diff > math.sqrt(2) * 0.6 * FPS * 0.8
    assert rms_kf < 0.1 * rms_diff
    assert rms_kf < 2.0
    assert abs(float(np.mean(kf))) < 0.5


def _braking_lead(rng: np.random.Generator | None) -> tuple[TrackState, float, list[float]]:
    """NCAP LVD: both at 72.4 km/h, gap 30 m, then the lead brakes at 0.3 g from t = 1 s. Returns the last
    state, its time and the closing accelerations after t = 2.5 s."""
    cam, tracker = preset("eyeq3"), PlateTracker()
    a = 0.3 * G
    acc_late = []
    t = 0.0
    for k in range(int(3.5 * FPS)):
        t = k / FPS
        tb = max(t - 1.0, 0.0)
        states = tracker.update(t, [measure(cam, [30.0 - 0.5 * a * tb * tb, 0.0, 0.5], 0.0, rng,
                                            range_sigma=crlb_like_range_sigma, bearing_sigma=0.002,
                                            yaw_sigma=math.radians(2.0))])
        if t > 2.5:
            acc_late.append(oldest(states).closing_accel_mps2)
    return oldest(states), t, acc_late


def test_lead_braking_at_0_3_g_shows_as_positive_closing_acceleration() -> None:
    a = 0.3 * G
    s, t, acc = _braking_lead(None)
    # the gap shrinks ever faster: d2x/dt2 < 0, closing acceleration +a, closing speed a x braking time
    assert s.ax_mps2 < 0.0
    assert float(np.mean(acc)) == pytest.approx(a, abs=0.15)
    assert s.closing_speed_mps == pytest.approx(a * (t - 1.0), abs=0.05)
    assert s.x_m == pytest.approx(30.0 - 0.5 * a * (t - 1.0) ** 2, abs=0.01)


def test_lead_braking_at_0_3_g_with_noise_is_tracked_without_bias() -> None:
    a = 0.3 * G
    runs = [_braking_lead(np.random.default_rng(seed)) for seed in range(4)]
    assert float(np.mean([np.mean(acc) for _, _, acc in runs])) == pytest.approx(a, abs=0.5)
    for s, t, _ in runs:
        assert s.closing_speed_mps == pytest.approx(a * (t - 1.0), abs=1.0)


def test_lead_moving_left_has_positive_lateral_speed() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    for k in range(int(2.0 * FPS)):
        t = k / FPS
        (s,) = tracker.update(t, [measure(cam, [20.0, -1.0 + 1.0 * t, 0.5], 0.0)])
    assert s.y_m == pytest.approx(-1.0 + t, abs=0.01)
    assert s.vy_mps == pytest.approx(1.0, abs=0.02)
    assert s.closing_speed_mps == pytest.approx(0.0, abs=0.02)


def test_lead_turning_left_has_positive_yaw_and_yaw_rate() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    for k in range(int(2.0 * FPS)):
        t = k / FPS
        (s,) = tracker.update(t, [measure(cam, [15.0, 0.5, 0.5], 0.1 * t)])
    assert s.yaw_rad == pytest.approx(0.1 * t, abs=math.radians(0.5))
    assert s.yaw_rate_rps == pytest.approx(0.1, abs=0.01)


def test_rear_camera_gives_the_body_frame_motion_of_a_car_behind() -> None:
    cam = preset("eyeq3-rear")
    tracker = PlateTracker()
    heading = 0.05  # the follower points slightly left, like own car's heading + 0.05 rad
    for k in range(int(2.0 * FPS)):
        t = k / FPS
        x = -25.0 + 3.0 * t  # 3 m/s faster than us, coming closer from behind
        (s,) = tracker.update(t, [measure(cam, [x, 0.8, 0.5], heading, behind=True)])
    assert s.x_m == pytest.approx(-25.0 + 3.0 * t, abs=0.01)
    assert (s.y_m, s.z_m) == pytest.approx((0.8, 0.5), abs=1e-3)
    assert s.vx_mps == pytest.approx(3.0, abs=0.02)
    assert s.closing_speed_mps == pytest.approx(3.0, abs=0.02)
    assert s.range_m == pytest.approx(25.0 - 3.0 * t, abs=0.01)
    assert s.yaw_rad == pytest.approx(heading, abs=1e-3)


def test_two_vehicles_crossing_each_others_gates_keep_their_ids() -> None:
    cam = preset("eyeq3")
    cfg = TrackerConfig()
    sep = 2.0  # x separation at the crossing
    # with measurement noise alone, the wrong pair's Mahalanobis distance at the crossing would be
    # sep / (sqrt(2) sigma_r) with sigma_r at the camera distance (23 m + 2 m): inside the gate
    sigma_r = crlb_like_range_sigma(25.0)
    assert (sep / (math.sqrt(2.0) * sigma_r)) ** 2 < cfg.gate_chi2
    for seed in range(3):
        rng = np.random.default_rng(seed)
        tracker = PlateTracker(cfg)
        owner: dict[int, int] = {}
        for k in range(int(4.0 * FPS)):
            t = k / FPS
            truth = ([25.0 - t, -2.0 + t, 0.5], [25.0 + sep - t, 2.0 - t, 0.5])  # they cross at t = 2 s
            ms = [measure(cam, p, 0.0, rng, range_sigma=crlb_like_range_sigma, bearing_sigma=0.002,
                          yaw_sigma=math.radians(2.0)) for p in truth]
            live = confirmed(tracker.update(t, ms))
            if k >= 3:
                assert len(live) == 2
            for s in live:
                dist = [math.hypot(s.x_m - p[0], s.y_m - p[1]) for p in truth]
                owner.setdefault(s.track_id, int(np.argmin(dist)))
                assert dist[owner[s.track_id]] < 1.0, f"seed {seed}, t = {t:.2f} s: track {s.track_id} swapped"
        assert sorted(owner) == [1, 2] and sorted(owner.values()) == [0, 1]


def test_different_plate_keys_never_share_a_track() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    for k in range(6):
        key = "A" if k % 2 == 0 else "B"  # same place, alternating identities
        states = tracker.update(k / FPS, [measure(cam, [20.0, 0.0, 0.5], 0.0, key=key)])
    assert sorted((s.key, s.hits) for s in states) == [("A", 3), ("B", 3)]


def _run_pattern(pattern: str, cfg: TrackerConfig | None = None) -> list[list[TrackState]]:
    """One plate, measured in the frames marked 'x' and missed in the frames marked '.'."""
    cam, tracker = preset("eyeq3"), PlateTracker(cfg)
    out = []
    for k, c in enumerate(pattern):
        ms = [measure(cam, [20.0, 0.0, 0.5], 0.0)] if c == "x" else []
        out.append(tracker.update(k / FPS, ms))
    return out


def test_birth_needs_m_hits_within_the_first_n_frames() -> None:
    cfg = TrackerConfig(confirm_hits=3, confirm_window=5)
    # three hits in a row: confirmed on the third frame
    assert [bool(confirmed(f)) for f in _run_pattern("xxx", cfg)] == [False, False, True]
    # hits in frames 1, 3, 5: the third hit comes at age 5 = N, still in time
    assert [bool(confirmed(f)) for f in _run_pattern("x.x.x", cfg)] == [False] * 4 + [True]
    # two misses can still be made up (3 hits in 5); the third miss makes M of N impossible: dropped at once
    assert [len(f) for f in _run_pattern("x..", cfg)] == [1, 1, 1]
    assert [len(f) for f in _run_pattern("x...", cfg)] == [1, 1, 1, 0]


def test_a_confirmed_track_coasts_then_dies_after_k_misses_and_ids_are_not_reused() -> None:
    cfg = TrackerConfig(max_misses=5)
    frames = _run_pattern("xxxx" + "." * 5 + "x", cfg)
    coasting = frames[4:8]
    assert all(len(f) == 1 and not f[0].measured and f[0].track_id == 1 for f in coasting)
    assert [f[0].misses for f in coasting] == [1, 2, 3, 4]
    assert frames[8] == []  # fifth consecutive miss
    assert [s.track_id for s in frames[9]] == [2]


def test_a_track_leaving_the_field_of_view_dies_at_its_first_miss() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker(TrackerConfig(max_misses=5))
    states: list[TrackState] = []
    for k in range(60):
        t = k / FPS
        m = measure(cam, [15.0, 2.0 + 6.0 * t, 0.5], 0.0)
        inside = bool(np.all((m.corners_px >= -0.5) & (m.corners_px <= [cam.width - 0.5, cam.height - 0.5])))
        states = tracker.update(t, [m] if inside else [])
        if not inside:
            break
    assert k > 10 and states == [], "a plate cut by the image border was kept coasting"
    # the same miss in the middle of the image keeps the track (coasting, up to max_misses)
    assert len(_run_pattern("xxxx.")[-1]) == 1


def test_ambiguity_is_resolved_over_time_when_the_wrong_candidate_often_looks_better() -> None:
    # a lead at 25 m yawed 8 deg: IPPE's mirror candidate is at 2 x bearing - 8 deg; in a random 40 % of the
    # frames the wrong candidate has the lower reprojection error
    cam = preset("eyeq3")
    yaw = math.radians(8.0)
    n = int(8.0 * FPS)
    for seed in range(5):
        rng = np.random.default_rng(seed)
        wrong_lower = np.zeros(n, dtype=bool)
        wrong_lower[rng.permutation(n)[: int(0.4 * n)]] = True
        kf, diff = PlateTracker(), DifferencingTracker()
        right_kf, right_diff = [], []
        for k in range(n):
            t = k / FPS
            lo, hi = np.sort(rng.uniform(0.2, 0.8, 2))
            errs = (hi, lo) if wrong_lower[k] else (lo, hi)
            m = measure(cam, [25.0 - 1.5 * t, 0.5, 0.6], yaw, rng, range_sigma=crlb_like_range_sigma,
                        bearing_sigma=0.002, yaw_sigma=math.radians(1.5), errors=errs)
            states_kf, states_diff = kf.update(t, [m]), diff.update(t, [m])
            if t > 2.0:  # settled
                s, b = oldest(states_kf), oldest(states_diff)
                right_kf.append(abs(s.yaw_rad - yaw) < math.radians(5.0))
                right_diff.append(abs(b.yaw_rad - yaw) < math.radians(5.0))
        assert np.mean(right_kf) >= 0.95, f"seed {seed}"
        # per-frame choice by reprojection error is right only as often as the true candidate is lower
        assert np.mean(right_diff) == pytest.approx(0.6, abs=0.1)


def test_real_ippe_candidates_at_close_range_give_the_true_yaw() -> None:
    cam = preset("eyeq3")
    yaw = math.radians(-15.0)
    tracker = PlateTracker()
    for k in range(10):
        p = np.array([8.0 - 0.3 * k / FPS, -0.5, 0.6])
        R = plate_rotation(cam, yaw)
        T = cam.body_to_cam(p)
        corners = cam.project(np.array([[-PLATE_W / 2, -PLATE_H / 2, 0], [PLATE_W / 2, -PLATE_H / 2, 0],
                                        [PLATE_W / 2, PLATE_H / 2, 0], [-PLATE_W / 2, PLATE_H / 2, 0]]) @ R.T + T)
        batch = solve_ippe(corners[None], cam, PLATE_W, PLATE_H)
        ms = measurements_from_poses(batch, corners[None], cam, keys=["cn-blue"])
        assert len(ms) == 1 and len(ms[0].candidates) == 2
        (s,) = tracker.update(k / FPS, ms)
    assert s.yaw_rad == pytest.approx(yaw, abs=math.radians(0.1))
    assert (s.x_m, s.y_m) == pytest.approx((p[0], p[1]), abs=0.01)
    assert s.key == "cn-blue"


def test_a_solver_with_a_single_candidate_is_tracked_too() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    for k in range(20):
        m = measure(cam, [20.0, 0.5, 0.5], 0.1)
        (s,) = tracker.update(k / FPS, [PlateMeasurement(None, m.candidates[:1], m.width_px, m.corners_px, cam)])
    assert s.confirmed and s.yaw_rad == pytest.approx(0.1, abs=1e-6)
    assert s.yaw_score > 0.0  # the evidence backs the reported hypothesis


def test_measurements_from_poses_keeps_ok_rows_only() -> None:
    cam = preset("eyeq3")
    m = measure(cam, [15.0, 0.0, 0.5], 0.2)
    quads = np.stack([m.corners_px, m.corners_px[[1, 0, 3, 2]]])  # the second is mirrored: wrong order
    batch = solve_ippe(quads, cam, PLATE_W, PLATE_H)
    ms = measurements_from_poses(batch, quads, cam)
    assert len(ms) == 1 and ms[0].width_px == pytest.approx(m.width_px)


def test_plate_width_is_the_mean_of_top_and_bottom_edges() -> None:
    q = np.array([[100.0, 50.0], [140.0, 50.0], [138.0, 62.0], [102.0, 62.0]])
    assert plate_width_px(q) == pytest.approx((40.0 + 36.0) / 2)


def test_width_history_keeps_the_last_second_for_scale_ttc() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker(TrackerConfig(width_history_s=0.5))
    for k in range(40):
        (s,) = tracker.update(k / FPS, [measure(cam, [30.0 - 0.5 * k / FPS, 0.0, 0.5], 0.0)])
    assert s.width_times_s[-1] == pytest.approx(39 / FPS)
    assert s.width_times_s[0] >= 39 / FPS - 0.5 - 1e-9
    assert len(s.widths_px) == len(s.width_times_s) == 16  # frames 24..39 at 30 fps
    # width = f W / Z for a plate squarely facing the camera
    assert s.widths_px[-1] == pytest.approx(cam.fx * PLATE_W / (30.0 - 0.5 * 39 / FPS - cam.position_m[0]),
                                            rel=1e-3)


@pytest.mark.parametrize(("field", "value"), [("confirm_hits", 0), ("range_sigma_rel_at_ref", -0.1),
                                              ("gate_chi2", float("nan")), ("max_misses", 2.5)])
def test_bad_config_values_are_rejected_naming_the_field(field: str, value: float) -> None:
    with pytest.raises(TrackConfigError, match=field):
        TrackerConfig(**{field: value})


def test_m_larger_than_n_is_rejected() -> None:
    with pytest.raises(TrackConfigError, match="M <= N"):
        TrackerConfig(confirm_hits=6, confirm_window=5)


def test_time_must_increase_and_plates_must_be_in_front() -> None:
    cam, tracker = preset("eyeq3"), PlateTracker()
    tracker.update(1.0, [])
    with pytest.raises(TrackInputError, match="not after"):
        tracker.update(1.0, [])
    with pytest.raises(TrackInputError, match="in front"):
        PlateMeasurement(None, (PoseCandidate(np.eye(3), np.array([0.0, 0.0, -5.0]), 0.1),), 20.0,
                         np.zeros((4, 2)), cam)


# ---- scale filters and the range bias budget --------------------------------------------------------------------

def _with_width(m: PlateMeasurement, width_px: float) -> PlateMeasurement:
    return PlateMeasurement(m.key, m.candidates, width_px, m.corners_px, m.camera)


def test_scale_filters_measure_the_closing_rate_whatever_the_plate_size() -> None:
    # the camera depth Z = x - camera x shrinks at V: closing rate V / Z, for a 440 mm plate and a 300 mm one
    cam = preset("eyeq3")
    for size in (1.0, 0.30 / 0.44):
        tracker = PlateTracker()
        for k in range(int(2.0 * FPS)):
            t = k / FPS
            m = measure(cam, [60.0 - V_LVS * t, 0.0, 0.5], 0.0)
            (s,) = tracker.update(t, [_with_width(m, m.width_px * size)])
        z = 60.0 - V_LVS * t - cam.t_body_cam[0]
        assert s.scale_rate_hz == pytest.approx(V_LVS / z, rel=0.005)
        assert s.scale_ca_rate_hz == pytest.approx(V_LVS / z, rel=0.005)
        assert abs(s.scale_accel_hz2) < 0.005  # 1/s^2; 0.3 m/s^2 at 60 m
        assert s.var_scale_rate > 0.0 and s.var_scale_ca_rate > 0.0


def test_scale_filter_rate_is_unbiased_with_an_honest_sigma_under_width_noise() -> None:
    # LVS: a plate first seen at 68 m, 0.25 px of width noise; one second later (48 m, TTC 2.4 s)
    cam = preset("eyeq3")
    z_scores, sigmas_ttc = [], []
    for seed in range(150):
        rng = np.random.default_rng(seed)
        tracker = PlateTracker()
        for k in range(int(1.0 * FPS) + 1):
            t = k / FPS
            m = measure(cam, [68.0 - V_LVS * t, 0.0, 0.5], 0.0)
            (s,) = tracker.update(t, [_with_width(m, m.width_px + rng.normal(0.0, 0.25))])
        rate = V_LVS / (68.0 - V_LVS * t - cam.t_body_cam[0])
        sigma = math.sqrt(s.var_scale_rate)
        z_scores.append((s.scale_rate_hz - rate) / sigma)
        sigmas_ttc.append(sigma / rate ** 2)
    z = np.array(z_scores)
    assert abs(float(np.mean(z))) < 0.25
    assert 0.75 < float(np.std(z)) < 1.3
    # one second after detection the TTC is known to ~0.14 s: the warning's confidence gate (golden.warn,
    # max_ttc_sigma_s) opens about then, in time for an onset at TTC >= 2.1 s
    assert float(np.median(sigmas_ttc)) < 0.15


def test_lead_braking_at_0_3_g_shows_in_the_scale_filter_acceleration() -> None:
    s, t, _ = _braking_lead(None)
    cam = preset("eyeq3")
    z = s.x_m - cam.t_body_cam[0]
    # closing acceleration over camera depth, 2.5 s after the lead started braking
    assert s.scale_accel_hz2 == pytest.approx(0.3 * G / z, rel=0.1)
    assert s.scale_ca_rate_hz == pytest.approx(0.3 * G * (t - 1.0) / z, rel=0.05)
    # the constant-velocity filter lags behind the growing closing speed
    assert s.scale_rate_hz < s.scale_ca_rate_hz


def test_the_range_bias_budget_enlarges_the_reported_variances_only() -> None:
    cam = preset("eyeq3")
    out = {}
    for k_bias in (0.0, 1.0):
        cfg = TrackerConfig(range_bias_sigmas=k_bias)
        tracker = PlateTracker(cfg)
        for k in range(int(1.5 * FPS)):
            (s,) = tracker.update(k / FPS, [measure(cam, [50.0 - V_LVS * k / FPS, 0.5, 0.5], 0.0)])
        out[k_bias] = s
    a, b = out[0.0], out[1.0]
    assert (b.x_m, b.vx_mps, b.ax_mps2) == (a.x_m, a.vx_mps, a.ax_mps2)  # the filter itself is unchanged
    # budget = 1 sigma of the range noise, rel x r^2 / ref, at the camera distance r; its rate 2 rel r r' / ref
    cfg = TrackerConfig()
    r = float(np.linalg.norm(np.array([b.x_m, b.y_m, b.z_m]) - cam.t_body_cam))
    g = cfg.range_sigma_rel_at_ref / cfg.ref_range_m
    assert b.var_x - a.var_x == pytest.approx((g * r * r) ** 2, rel=1e-6)
    assert b.var_vx - a.var_vx == pytest.approx((2.0 * g * r * b.vx_mps) ** 2, rel=1e-6)
    assert b.cov_x_vx - a.cov_x_vx == pytest.approx(g * r * r * 2.0 * g * r * b.vx_mps, rel=1e-6)
    assert b.var_ax > a.var_ax


def test_the_scale_filters_learn_the_width_noise_of_the_detector() -> None:
    # the prior is TrackerConfig.width_sigma_px (0.25 px); a cleaner or a noisier detector is learnt within 3 s
    assert TrackerConfig().width_sigma_px == 0.25
    cam = preset("eyeq3")
    for noise_px in (0.1, 0.5):
        learnt = []
        for seed in range(10):
            rng = np.random.default_rng(seed)
            tracker = PlateTracker()
            for k in range(int(3.0 * FPS)):
                m = measure(cam, [30.0 - 5.0 * k / FPS, 0.0, 0.5], 0.0)
                (s,) = tracker.update(k / FPS, [_with_width(m, m.width_px + rng.normal(0.0, noise_px))])
            learnt.append(s.width_noise_px)
        assert float(np.mean(learnt)) == pytest.approx(noise_px, rel=0.2), noise_px


def test_with_a_noisier_detector_the_learnt_noise_keeps_the_rate_sigma_honest() -> None:
    # 0.5 px of width noise, twice the prior: 2 s into an LVS approach from 60 m, the closing rate's error in
    # units of its reported sigma; with the prior frozen (a huge prior weight) the sigma is too small
    cam = preset("eyeq3")
    spread = {}
    for prior_frames in (TrackerConfig().width_noise_prior_frames, 10 ** 6):
        z = []
        for seed in range(60):
            rng = np.random.default_rng(seed)
            tracker = PlateTracker(TrackerConfig(width_noise_prior_frames=prior_frames))
            for k in range(int(2.0 * FPS)):
                t = k / FPS
                m = measure(cam, [60.0 - V_LVS * t, 0.0, 0.5], 0.0)
                (s,) = tracker.update(t, [_with_width(m, m.width_px + rng.normal(0.0, 0.5))])
            rate = V_LVS / (60.0 - V_LVS * t - cam.t_body_cam[0])
            z.append((s.scale_rate_hz - rate) / math.sqrt(s.var_scale_rate))
        spread[prior_frames] = float(np.std(z))
    learnt, frozen = spread.values()
    assert learnt < 1.2 < frozen

"""Warning models against hand computation, their configuration, and every state-machine transition."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from golden.track import TrackState
from golden.ttc import ttc_for_track
from golden.warn import (
    G_MPS2,
    CameraHealth,
    Metric,
    OwnMotion,
    Reason,
    Rule,
    WarnConfig,
    WarnConfigError,
    WarningStateMachine,
    WarnLevel,
    berkeley_warning_distance,
    compute_metrics,
    confident_metrics,
    confident_ttc,
    danger_index,
    honda_braking_distance,
    honda_warning_distance,
    in_path,
    iso_required_decel,
    load_warn_config,
    mazda_braking_distance,
    path_offset_m,
    select_threat,
    ttc_distance,
    warn_config_from_dict,
)

V = 72.4 / 3.6  # NCAP subject speed (m/s)
DT = 0.05  # state machine tick (s)


# ---- models ----------------------------------------------------------------------------------------------------

def test_worked_example_72_km_h_towards_a_stopped_car() -> None:
    # fcw-facts.md: Mazda 53 m, Honda warning 50 m, Berkeley 63 m; TTC 2.1 s is 42 m
    mazda = 0.5 * (V ** 2 / 6.0 - 0.0) + V * 0.1 + V * 0.6 + 5.0
    honda = 2.2 * V + 6.2
    berkeley = 0.5 * V ** 2 / 6.0 + V * 1.2 + 5.0
    assert mazda_braking_distance(V, 0.0) == pytest.approx(mazda)
    assert honda_warning_distance(V) == pytest.approx(honda)
    assert berkeley_warning_distance(V, 0.0) == pytest.approx(berkeley)
    assert ttc_distance(2.1, V) == pytest.approx(2.1 * V)
    assert [round(x) for x in (mazda, honda, berkeley, 2.1 * V)] == [53, 50, 63, 42]


def test_mazda_with_a_moving_lead() -> None:
    v, vl = 25.0, 20.0
    assert mazda_braking_distance(v, vl) == pytest.approx(0.5 * (625 / 6 - 400 / 8) + 2.5 + 5 * 0.6 + 5)


def test_honda_braking_distance_both_branches() -> None:
    # stopped lead: vl / a2 = 0 < tau2 -> tau2 v - 0.5 a1 (tau2 - tau1)^2 - vl^2 / (2 a2)
    assert honda_braking_distance(V, 0.0) == pytest.approx(1.5 * V - 0.5 * 7.8 * 1.0 ** 2)
    # lead at 15 m/s keeps moving beyond tau2 (15 / 7.8 = 1.92 s >= 1.5 s) -> tau2 vr + tau1 tau2 a1 - 0.5 a1 tau1^2
    assert honda_braking_distance(V, 15.0) == pytest.approx(1.5 * (V - 15.0) + 0.5 * 1.5 * 7.8 - 0.5 * 7.8 * 0.25)
    # slow lead, 5 m/s: 0.64 s < tau2 -> second branch with the lead's own stop
    assert honda_braking_distance(V, 5.0) == pytest.approx(1.5 * V - 3.9 - 25.0 / 15.6)


def test_danger_index_is_one_at_the_warning_distance_and_zero_at_the_braking_distance() -> None:
    d_br, d_w = honda_braking_distance(V, 0.0), berkeley_warning_distance(V, 0.0)
    assert danger_index(d_w, d_br, d_w).w == pytest.approx(1.0)
    assert danger_index(d_br, d_br, d_w).w == pytest.approx(0.0)
    assert danger_index(0.5 * (d_br + d_w), d_br, d_w).w == pytest.approx(0.5)
    assert danger_index(10.0, d_br, d_w).w < 0.0
    # no band between the distances: the index degenerates to safe / dangerous by side
    assert danger_index(30.0, 20.0, 20.0) == (math.inf, False)
    assert danger_index(10.0, 20.0, 20.0) == (-math.inf, False)


def test_negative_speeds_are_rejected() -> None:
    with pytest.raises(ValueError, match="speeds"):
        mazda_braking_distance(-1.0, 0.0)


@pytest.mark.parametrize(("v", "vl", "d", "al", "tau", "expected"), [
    (20.0, 0.0, 50.0, 0.0, 1.0, 400.0 / (2 * 30.0)),  # stopped lead: v^2 / (2 (d - v tau))
    (20.0, 10.0, 30.0, 0.0, 1.0, 10.0 ** 2 / (2 * 20.0)),  # steady lead: vr^2 / (2 (d + (vl - v) tau))
    # lead brakes 1 m/s^2: after 0.5 s gap 14.875 m, lead 19.5 m/s, closing 10.5 m/s; speeds match after
    # 2.83 s, long before the lead stops: al + vr^2 / (2 d')
    (30.0, 20.0, 20.0, 1.0, 0.5, 1.0 + 10.5 ** 2 / (2 * 14.875)),
    # lead brakes 2 m/s^2 from the same speed: it stops (after 9 s more) before the speeds would match,
    # so the own car must stop within its stopping point: v^2 / (2 (d' + vl'^2 / (2 al)))
    (20.0, 20.0, 30.0, 2.0, 1.0, 400.0 / (2 * (29.0 + 18.0 ** 2 / 4.0))),
    # the lead stops within the reaction time, 0.5 m further on: own car has 10.5 m to stop
    (20.0, 2.0, 30.0, 4.0, 1.0, 400.0 / (2 * 10.5)),
    (10.0, 20.0, 30.0, 0.0, 1.0, 0.0),  # lead faster and not braking: nothing needed
    (20.0, 0.0, 15.0, 0.0, 1.0, math.inf),  # the gap is gone within the reaction time
])
def test_iso_required_deceleration_closed_forms(v: float, vl: float, d: float, al: float, tau: float,
                                                expected: float) -> None:
    assert iso_required_decel(v, vl, d, al, tau) == pytest.approx(expected)


def _min_gap(v: float, vl: float, d: float, al: float, tau: float, a: float) -> float:
    """Smallest gap (m) when the own car brakes at a after tau and the lead brakes at al to a stop."""
    t = np.linspace(0.0, tau + v / a + 1.0, 200001)
    tb = np.clip(t - tau, 0.0, v / a)
    x_own = v * np.minimum(t, tau) + v * tb - 0.5 * a * tb * tb
    tl = np.clip(t, 0.0, vl / al) if al > 0 else t
    x_lead = d + vl * tl - 0.5 * al * tl * tl
    return float(np.min(x_lead - x_own))


def test_iso_required_deceleration_is_exactly_enough_by_simulation() -> None:
    rng = np.random.default_rng(3)
    checked = 0
    while checked < 25:
        v, d, tau = rng.uniform(8, 35), rng.uniform(10, 90), rng.uniform(0.0, 1.5)
        vl, al = rng.uniform(0, v + 3), rng.choice([0.0, rng.uniform(0.5, 6.0)])
        a = iso_required_decel(v, vl, d, al, tau)
        if not 0.3 < a < 15.0:
            continue
        assert _min_gap(v, vl, d, al, tau, a) == pytest.approx(0.0, abs=0.02)
        assert _min_gap(v, vl, d, al, tau, 0.97 * a) < 0.0
        checked += 1


# ---- configuration ---------------------------------------------------------------------------------------------

def test_defaults_are_the_facts_note_values() -> None:
    c = WarnConfig()
    assert (c.mazda.a1_mps2, c.mazda.a2_mps2, c.mazda.tau1_s, c.mazda.tau2_s, c.mazda.d0_m) == (6, 8, 0.1, 0.6, 5)
    assert (c.honda.warn_gain_s, c.honda.warn_offset_m, c.honda.tau1_s, c.honda.tau2_s) == (2.2, 6.2, 0.5, 1.5)
    assert (c.honda.a1_mps2, c.honda.a2_mps2) == (7.8, 7.8)
    assert (c.berkeley.a_mps2, c.berkeley.tau_s, c.berkeley.d0_m) == (6, 1.2, 5)
    assert c.operating.min_speed_mps == pytest.approx(10 / 3.6)
    assert c.operating.max_speed_mps == pytest.approx(145 / 3.6)
    iso = [r for r in c.collision.rules if r.metric is Metric.ISO_DECEL_G]
    assert iso and iso[0].enter <= 0.68


def test_config_from_dict_overrides_only_what_it_names() -> None:
    c = warn_config_from_dict({"mazda": {"d0_m": 3.0}, "collision": {"rules": [
        {"metric": "ttc", "enter": 2.1, "leave": 2.5}, {"metric": "iso_decel_g", "enter": 0.4, "leave": 0.3}]}})
    assert c.mazda.d0_m == 3.0 and c.mazda.a1_mps2 == 6.0
    assert c.collision.rules == (Rule(Metric.TTC, 2.1, 2.5), Rule(Metric.ISO_DECEL_G, 0.4, 0.3))
    assert c.collision.hold_s == WarnConfig().collision.hold_s
    assert c.preliminary == WarnConfig().preliminary


def test_config_loads_from_yaml_and_json(tmp_path: Path) -> None:
    y = tmp_path / "warn.yaml"
    y.write_text("preliminary:\n  hold_s: 0.5\n  rules:\n    - {metric: berkeley_w, enter: 1.0, leave: 1.1}\n"
                 "fault:\n  frozen_frames: 3\n", encoding="utf-8")
    c = load_warn_config(y)
    assert c.preliminary.hold_s == 0.5 and c.preliminary.rules == (Rule(Metric.BERKELEY_W, 1.0, 1.1),)
    assert c.fault.frozen_frames == 3
    j = tmp_path / "warn.json"
    j.write_text(json.dumps({"iso": {"reaction_time_s": 0.8}}), encoding="utf-8")
    assert load_warn_config(j).iso.reaction_time_s == 0.8


@pytest.mark.parametrize(("d", "match"), [
    ({"mazda": {"a1_mps2": -6.0}}, r"mazda\.a1_mps2 must be > 0"),
    ({"honda": {"tau1_s": 2.0}}, "must not exceed honda.tau2_s"),
    ({"mazda": {"a3": 1.0}}, "unknown field"),
    ({"sirens": {}}, "unknown field"),
    ({"collision": {"rules": [{"metric": "iso_decel_g", "enter": 0.8, "leave": 0.7}]}}, "0.68"),
    ({"collision": {"rules": [{"metric": "ttc", "enter": 2.4, "leave": 2.0}]}}, "leave .* must be >= enter"),
    ({"collision": {"rules": [{"metric": "iso_decel_g", "enter": 0.5, "leave": 0.6}]}}, "must be <= enter"),
    ({"collision": {"rules": [{"metric": "tcc", "enter": 2.4}]}}, "metric' must be one of"),
    ({"collision": {"rules": []}}, "at least one rule"),
    ({"fault": {"frozen_frames": 0}}, "frozen_frames must be an integer"),
    ({"operating": {"min_speed_mps": 50.0}}, "must be below"),
    ({"ttc": {"scale_window_s": 0.0}}, "scale_window_s"),
    ({"berkeley": {"braking_model": "volvo"}}, "braking_model"),
    ({"confidence": {"sigmas": -1.0}}, r"confidence\.sigmas must be >= 0"),
    ({"confidence": {"max_ttc_sigma_s": 0.0}}, r"confidence\.max_ttc_sigma_s must be > 0"),
    ({"confidence": {"min_track_age_s": float("nan")}}, r"confidence\.min_track_age_s must be a finite number"),
    ({"confidence": {"k": 1.0}}, "unknown field"),
])
def test_bad_config_fails_loudly_naming_the_field(d: dict, match: str) -> None:
    with pytest.raises(WarnConfigError, match=match):
        warn_config_from_dict(d)


def test_bad_config_file_names_the_file(tmp_path: Path) -> None:
    p = tmp_path / "bad.yaml"
    p.write_text("mazda: [1, 2\n", encoding="utf-8")
    with pytest.raises(WarnConfigError, match="bad.yaml"):
        load_warn_config(p)
    with pytest.raises(WarnConfigError, match="not found"):
        load_warn_config(tmp_path / "missing.yaml")


# ---- state machine ---------------------------------------------------------------------------------------------

def track(x: float, closing: float, y: float = 0.0, tid: int = 1, t: float = 0.0, accel: float = 0.0,
          confirmed: bool = True, age_s: float = 1.0, var_vx: float = 1e-4, var_ax: float = 1.0) -> TrackState:
    """A precise track by default (tiny variances, no widths and no scale filter: TTC = range / closing speed,
    A = closing accel / range with sigma sqrt(var_ax) / range)."""
    return TrackState(track_id=tid, time_s=t, confirmed=confirmed, measured=True, key=None, x_m=x, y_m=y, z_m=0.5,
                      vx_mps=-closing, ax_mps2=-accel, vy_mps=0.0, yaw_rad=0.0, yaw_rate_rps=0.0, var_x=1e-4,
                      var_vx=var_vx, cov_x_vx=0.0, var_ax=var_ax, var_y=1e-4, var_yaw=1e-4, yaw_score=0.0,
                      width_times_s=(), widths_px=(), camera_x_m=-2.0, age_frames=30, age_s=age_s, hits=30,
                      misses=0)


def ttc_track(ttc: float, t: float = 0.0, y: float = 0.0, closing: float = 10.0) -> TrackState:
    return track(ttc * closing, closing, y=y, t=t)


TTC_ONLY = {
    "preliminary": {"hold_s": 1.0, "rules": [{"metric": "ttc", "enter": 3.0, "leave": 3.3}]},
    "collision": {"hold_s": 1.5, "rules": [{"metric": "ttc", "enter": 2.0, "leave": 2.3}]},
}
OWN = OwnMotion(speed_mps=20.0)


def run(sm: WarningStateMachine, t0: float, t1: float, make: object, own: OwnMotion = OWN,
        health: CameraHealth | None = None) -> list:
    """Ticks from t0 (inclusive) to t1 (exclusive); make(t) gives the track."""
    out = []
    for k in range(round((t1 - t0) / DT)):
        t = t0 + k * DT
        out.append(sm.update(t, make(t), own, health))  # type: ignore[operator]
    return out


def test_none_preliminary_collision_none_with_hold_times() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = run(sm, 0.0, 1.0, lambda t: ttc_track(5.0, t))
    assert {x.level for x in o} == {WarnLevel.NONE}
    o = run(sm, 1.0, 2.0, lambda t: ttc_track(2.8, t))
    assert all(x.level == WarnLevel.PRELIMINARY and x.reason == Reason.TTC and not x.held for x in o)
    o = run(sm, 2.0, 2.2, lambda t: ttc_track(1.8, t))
    assert all(x.level == WarnLevel.COLLISION and x.reason == Reason.TTC for x in o)
    assert o[0].ttc_s == pytest.approx(1.8) and o[0].range_m == pytest.approx(18.0)
    assert o[0].closing_speed_mps == pytest.approx(10.0) and o[0].track_id == 1
    # danger gone at 2.2 s: collision held until 2.0 + 1.5 s, then straight to NONE (nothing requests more)
    o = run(sm, 2.2, 4.0, lambda t: ttc_track(10.0, t))
    held = [x for x in o if x.time_s < 3.5 - 1e-9]
    after = [x for x in o if x.time_s >= 3.5 - 1e-9]
    assert all(x.level == WarnLevel.COLLISION and x.held and x.reason == Reason.TTC for x in held)
    assert all(x.level == WarnLevel.NONE and not x.held and x.reason == Reason.NONE for x in after)


def test_collision_drops_to_preliminary_when_that_is_still_requested_and_holds_it() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    run(sm, 0.0, 0.1, lambda t: ttc_track(1.5, t))
    o = run(sm, 0.1, 1.6, lambda t: ttc_track(2.8, t))  # collision rule released (2.8 >= 2.3)
    assert all(x.level == WarnLevel.COLLISION and x.held for x in o if x.time_s < 1.5 - 1e-9)
    assert o[-1].level == WarnLevel.PRELIMINARY and o[-1].reason == Reason.TTC and not o[-1].held


def test_preliminary_is_held_for_its_minimum_time() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    run(sm, 0.0, 1.0, lambda t: ttc_track(5.0, t))
    run(sm, 1.0, 1.1, lambda t: ttc_track(2.9, t))  # one tick of danger at t = 1.0 and 1.05
    o = run(sm, 1.1, 2.5, lambda t: ttc_track(8.0, t))
    assert [x.level for x in o if x.time_s < 2.0 - 1e-9] == [WarnLevel.PRELIMINARY] * 18
    assert all(x.level == WarnLevel.NONE for x in o if x.time_s >= 2.0 - 1e-9)


def _transitions(outs: list) -> int:
    return sum(1 for a, b in zip(outs, outs[1:], strict=False) if a.level != b.level)


def test_hysteresis_prevents_chatter_on_a_value_oscillating_around_a_threshold() -> None:
    osc = lambda t: ttc_track(3.0 + (0.1 if round(t / DT) % 2 else -0.1), t)  # noqa: E731
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = run(sm, 0.0, 5.0, osc)
    assert o[0].level == WarnLevel.PRELIMINARY and _transitions(o) == 0
    # the same signal without hysteresis and without hold time chatters every tick
    bare = dict(TTC_ONLY, preliminary={"hold_s": 0.0, "rules": [{"metric": "ttc", "enter": 3.0, "leave": 3.0}]})
    o = run(WarningStateMachine(warn_config_from_dict(bare)), 0.0, 5.0, osc)
    assert _transitions(o) == len(o) - 1


def test_leaving_the_hysteresis_band_releases_the_rule() -> None:
    sm = WarningStateMachine(warn_config_from_dict(
        dict(TTC_ONLY, preliminary={"hold_s": 0.0, "rules": [{"metric": "ttc", "enter": 3.0, "leave": 3.3}]})))
    run(sm, 0.0, 0.1, lambda t: ttc_track(2.9, t))
    assert run(sm, 0.1, 0.2, lambda t: ttc_track(3.25, t))[-1].level == WarnLevel.PRELIMINARY
    assert run(sm, 0.2, 0.3, lambda t: ttc_track(3.35, t))[-1].level == WarnLevel.NONE


def test_car_in_the_next_lane_does_not_alarm() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = run(sm, 0.0, 1.0, lambda t: ttc_track(1.5, t, y=3.6))
    assert all(x.level == WarnLevel.NONE and not x.in_path and x.metrics == {} for x in o)
    o = run(sm, 1.0, 1.1, lambda t: ttc_track(1.5, t, y=0.5))
    assert o[-1].level == WarnLevel.COLLISION and o[-1].in_path


def test_in_a_curve_the_path_follows_the_yaw_rate() -> None:
    # 20 m/s on a 250 m left curve: yaw rate 0.08 rad/s; at 40 m the lane centre is 250 - sqrt(250^2 - 40^2) left
    own = OwnMotion(speed_mps=20.0, yaw_rate_rps=20.0 / 250.0)
    y_path = 250.0 - math.sqrt(250.0 ** 2 - 40.0 ** 2)
    assert y_path == pytest.approx(3.22, abs=0.01)
    cfg = WarnConfig()
    assert path_offset_m(40.0, own, cfg.in_path) == pytest.approx(y_path)
    assert path_offset_m(40.0, OwnMotion(20.0, -0.08), cfg.in_path) == pytest.approx(-y_path)
    assert in_path(track(40.0, 20.0, y=3.2), own, cfg.in_path)
    assert not in_path(track(40.0, 20.0, y=0.0), own, cfg.in_path)  # straight ahead is off the road here
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    # TTC 40 m / 25 m/s = 1.6 s
    assert run(sm, 0.0, 0.2, lambda t: track(40.0, 25.0, y=0.0, t=t), own=own)[-1].level == WarnLevel.NONE
    assert run(sm, 0.2, 0.4, lambda t: track(40.0, 25.0, y=3.2, t=t), own=own)[-1].level == WarnLevel.COLLISION


def test_no_warning_outside_the_operating_speed_range() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = run(sm, 0.0, 0.5, lambda t: ttc_track(1.0, t, closing=2.0), own=OwnMotion(speed_mps=2.0))
    assert all(x.level == WarnLevel.NONE for x in o)


def test_unconfirmed_or_missing_tracks_do_not_warn() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    assert sm.update(0.0, track(10.0, 10.0, confirmed=False), OWN).level == WarnLevel.NONE
    out = sm.update(0.05, None, OWN)
    assert out.level == WarnLevel.NONE and out.track_id == 0 and out.range_m == math.inf and not out.ttc_valid


# ---- faults ----------------------------------------------------------------------------------------------------

def test_no_camera_frames_fault_and_recovery() -> None:
    f = WarnConfig().fault  # timeout 0.2 s, recovery 1.0 s
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    run(sm, 0.0, 1.0, lambda t: ttc_track(5.0, t))  # last frame at 0.95 s
    lost = run(sm, 1.0, 1.5, lambda t: None, health=CameraHealth(frame_received=False))
    for x in lost:
        expect = WarnLevel.FAULT if x.time_s - 0.95 > f.frame_timeout_s + 1e-9 else WarnLevel.NONE
        assert x.level == expect, x.time_s
    assert lost[-1].reason == Reason.NO_FRAMES
    back = run(sm, 1.5, 3.0, lambda t: ttc_track(5.0, t))
    assert all(x.level == WarnLevel.FAULT for x in back if x.time_s < 1.5 + f.recovery_s - 1e-9)
    assert all(x.level == WarnLevel.NONE for x in back if x.time_s >= 1.5 + f.recovery_s - 1e-9)


def test_frozen_frames_fault_after_n_and_recovery() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    frozen = CameraHealth(frame_frozen=True)
    o = run(sm, 0.0, 0.25, lambda t: ttc_track(5.0, t), health=frozen)  # 5 frozen frames = frozen_frames
    assert [x.level for x in o] == [WarnLevel.NONE] * 4 + [WarnLevel.FAULT]
    assert o[-1].reason == Reason.FROZEN_FRAMES
    o = run(sm, 0.25, 1.5, lambda t: ttc_track(5.0, t))
    assert o[-1].level == WarnLevel.NONE and o[0].level == WarnLevel.FAULT


def test_a_fault_sign_during_recovery_restarts_the_recovery_time() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    run(sm, 0.0, 0.25, lambda t: ttc_track(5.0, t), health=CameraHealth(frame_frozen=True))
    run(sm, 0.25, 0.8, lambda t: ttc_track(5.0, t))
    assert sm.update(0.8, ttc_track(5.0, 0.8), OWN, CameraHealth(frame_frozen=True)).level == WarnLevel.FAULT
    o = run(sm, 0.85, 2.0, lambda t: ttc_track(5.0, t))
    assert all(x.level == WarnLevel.FAULT for x in o if x.time_s < 1.85 - 1e-9)
    assert o[-1].level == WarnLevel.NONE


def test_implausible_measurements_fault() -> None:
    n = WarnConfig().fault.implausible_frames
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = run(sm, 0.0, n * DT, lambda t: ttc_track(5.0, t), health=CameraHealth(measurement_plausible=False))
    assert [x.level for x in o] == [WarnLevel.NONE] * (n - 1) + [WarnLevel.FAULT]
    assert o[-1].reason == Reason.IMPLAUSIBLE


def test_range_jumping_beyond_physics_is_implausible() -> None:
    f = WarnConfig().fault
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    # allowed change per 50 ms tick at 60 m: 70 m/s x 0.05 s + 3 m + 10 % of 60 m = 12.5 m
    allowed = f.max_range_rate_mps * DT + f.range_jump_margin_m + f.range_jump_rel * 60.0
    assert allowed == pytest.approx(12.5)
    xs = [30.0, 60.0, 30.0, 60.0]  # three jumps of 30 m
    o = [sm.update(k * DT, track(x, 5.0, t=k * DT), OWN) for k, x in enumerate(xs)]
    assert [x.level for x in o] == [WarnLevel.NONE] * 3 + [WarnLevel.FAULT]
    # a fast but physical change is fine
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    o = [sm.update(k * DT, track(60.0 - 10.0 * k, 5.0, t=k * DT), OWN) for k in range(5)]
    assert all(x.level != WarnLevel.FAULT for x in o)


def test_fault_overrides_an_active_collision_warning() -> None:
    sm = WarningStateMachine(warn_config_from_dict(TTC_ONLY))
    assert run(sm, 0.0, 0.1, lambda t: ttc_track(1.5, t))[-1].level == WarnLevel.COLLISION
    o = run(sm, 0.1, 0.5, lambda t: ttc_track(1.5, t), health=CameraHealth(frame_frozen=True))
    assert o[-1].level == WarnLevel.FAULT and o[-1].reason == Reason.FROZEN_FRAMES


def test_time_must_increase() -> None:
    sm = WarningStateMachine()
    sm.update(1.0, None, OWN)
    with pytest.raises(ValueError, match="increase"):
        sm.update(1.0, None, OWN)


# ---- metrics and the default criteria --------------------------------------------------------------------------

def test_metrics_of_one_frame_by_hand() -> None:
    cfg = WarnConfig()
    tr = track(50.0, V)  # stopped lead at 50 m
    m = compute_metrics(50.0, V, V, 0.0, 0.0, ttc_for_track(tr, cfg.ttc), cfg)
    d_br = 1.5 * V - 0.5 * 7.8 * 1.0  # Honda braking, stopped lead
    d_w = 0.5 * V ** 2 / 6.0 + 1.2 * V + 5.0
    assert m[Metric.BERKELEY_W] == pytest.approx((50.0 - d_br) / (d_w - d_br))
    assert m[Metric.TTC] == pytest.approx(50.0 / V)
    assert m[Metric.ISO_DECEL_G] == pytest.approx(V ** 2 / (2 * (50.0 - V * 1.0)) / G_MPS2)
    assert m[Metric.MAZDA_MARGIN_M] == pytest.approx(50.0 - (0.5 * V ** 2 / 6.0 + 0.7 * V + 5.0))
    assert m[Metric.HONDA_MARGIN_M] == pytest.approx(50.0 - (2.2 * V + 6.2))


def _ncap_stopped_lead_onsets(cfg: WarnConfig) -> dict[WarnLevel, tuple[float, Reason]]:
    """72.4 km/h towards a stopped car from 90 m at 30 Hz, a precise track: (range, reason) at each onset."""
    sm = WarningStateMachine(cfg)
    onset: dict[WarnLevel, tuple[float, Reason]] = {}
    for k in range(int(4.0 * 30)):
        t = k / 30.0
        d = 90.0 - V * t
        o = sm.update(t, track(d, V, t=t), OwnMotion(speed_mps=V))
        onset.setdefault(o.level, (d, o.reason))
    return onset


def test_default_criteria_on_the_ncap_stopped_lead_approach() -> None:
    # hand-computed onsets with the defaults:
    # preliminary when d < Berkeley d_w = 62.8 m (TTC 3.12 s), before TTC < 3.0 s;
    # collision when the TTC passes 2.6 s (52.3 m), before the ISO required deceleration (1.0 s reaction)
    # passes 0.68 g at d = v tau + v^2 / (2 x 0.68 g) = 50.4 m (TTC 2.51 s); NCAP wants >= 2.1 s
    cfg = WarnConfig()
    d_prelim = 0.5 * V ** 2 / 6.0 + 1.2 * V + 5.0
    d_ttc = 2.6 * V
    d_iso = V * 1.0 + V ** 2 / (2 * 0.68 * G_MPS2)
    assert d_ttc > d_iso
    onset = _ncap_stopped_lead_onsets(cfg)
    assert onset[WarnLevel.PRELIMINARY][1] == Reason.BERKELEY_W
    assert d_prelim - V / 30.0 <= onset[WarnLevel.PRELIMINARY][0] < d_prelim
    assert onset[WarnLevel.COLLISION][1] == Reason.TTC
    assert d_ttc - V / 30.0 <= onset[WarnLevel.COLLISION][0] < d_ttc
    assert onset[WarnLevel.COLLISION][0] / V >= 2.1
    # the ISO rule alone
    iso_only = warn_config_from_dict({"collision": {"rules": [{"metric": "iso_decel_g", "enter": 0.68,
                                                                "leave": 0.55}]}})
    d, reason = _ncap_stopped_lead_onsets(iso_only)[WarnLevel.COLLISION]
    assert reason == Reason.ISO_DECEL_G
    assert d_iso - V / 30.0 <= d < d_iso


def test_select_threat_picks_the_most_urgent_in_path_car() -> None:
    tracks = [track(30.0, 5.0, tid=1), track(20.0, 10.0, y=3.6, tid=2), track(40.0, 20.0, tid=3),
              track(10.0, 10.0, tid=4, confirmed=False)]
    chosen = select_threat(tracks, OWN)
    assert chosen is not None and chosen.track_id == 3  # TTC 2 s beats 6 s; the next-lane car does not count
    assert select_threat([track(20.0, 10.0, y=3.6)], OWN) is None


# ---- confidence gating ------------------------------------------------------------------------------------------

def test_a_young_track_does_not_warn_however_close() -> None:
    cfg = WarnConfig()
    age = cfg.confidence.min_track_age_s
    # TTC 1 s, measured precisely: dangerous by every rule, but only just seen
    young = run(WarningStateMachine(cfg), 0.0, 0.3, lambda t: track(20.0, 20.0, t=t, age_s=0.5 * age))
    assert all(x.level == WarnLevel.NONE and x.metrics == {} for x in young)
    old = WarningStateMachine(cfg).update(0.0, track(20.0, 20.0, age_s=age), OwnMotion(speed_mps=25.0))
    assert old.level == WarnLevel.COLLISION


def test_an_uncertain_ttc_does_not_start_a_collision_warning_and_a_confident_one_does() -> None:
    # 36 m at 20 m/s: TTC 1.8 s, well below the 2.4 s rule; sigma_TTC = sigma_v TTC^2 / d to first order
    cfg = WarnConfig()
    own = OwnMotion(speed_mps=25.0)
    d, v = 36.0, 20.0
    for sigma_v, expect_collision in ((4.0, False), (0.5, True)):
        tr = track(d, v, var_vx=sigma_v ** 2)
        r = ttc_for_track(tr, cfg.ttc)
        assert r.best.sigma_s == pytest.approx(sigma_v * (d / v) ** 2 / d, rel=0.01)
        assert (r.best.sigma_s <= cfg.confidence.max_ttc_sigma_s) == expect_collision
        o = WarningStateMachine(cfg).update(0.0, tr, own)
        assert (o.level == WarnLevel.COLLISION) == expect_collision, sigma_v
        # the estimate itself is the same: only its confidence differs
        assert o.ttc_s == pytest.approx(d / v)


def test_ttc_rules_test_the_upper_confidence_bound_of_the_ttc() -> None:
    cfg = warn_config_from_dict({"confidence": {"sigmas": 1.0, "max_ttc_sigma_s": 1.0}, **TTC_ONLY})
    own = OwnMotion(speed_mps=25.0)
    d, v, sigma_v = 39.0, 20.0, 1.0  # TTC 1.95 s, below the 2.0 s rule
    tr = track(d, v, var_vx=sigma_v ** 2)
    r = ttc_for_track(tr, cfg.ttc)
    upper = 1.0 / (v / d - sigma_v / d)  # rate v/d, sigma_rate sigma_v/d (var_x is negligible)
    assert upper == pytest.approx(2.05, abs=0.01)
    assert confident_ttc(r.best, 1.0, 1.0) == pytest.approx(upper, rel=1e-3)
    assert confident_ttc(r.best, 0.0, 1.0) == pytest.approx(d / v)
    assert confident_ttc(r.best, 1.0, 0.5 * r.best.sigma_s) == math.inf  # too uncertain
    o = WarningStateMachine(cfg).update(0.0, tr, own)
    assert o.level == WarnLevel.PRELIMINARY and o.metrics[Metric.TTC] == pytest.approx(upper, rel=1e-3)
    # 1 sigma nearer, the bound is below the threshold too
    o = WarningStateMachine(cfg).update(0.0, track(d - 2.0 * sigma_v * d / v, v, var_vx=sigma_v ** 2), own)
    assert o.level == WarnLevel.COLLISION


def test_an_acceleration_within_its_noise_does_not_count_as_a_braking_lead() -> None:
    # ISO's lead deceleration is (A - k sigma_A) x range, A = closing accel / range: a noisy 3 m/s^2 counts as 0
    cfg = WarnConfig()
    k = cfg.confidence.sigmas
    v, d, vr = 20.0, 40.0, 5.0
    for sigma_a in (4.0, 0.5):
        tr = track(d, vr, accel=3.0, var_ax=sigma_a ** 2)
        r = ttc_for_track(tr, cfg.ttc)
        assert r.accel_over_range == pytest.approx(3.0 / d)
        assert r.accel_over_range_sigma == pytest.approx(sigma_a / d)
        m = confident_metrics(d, 0.01, v, 0.0, r, cfg)
        lead_decel = max(3.0 - k * sigma_a, 0.0)
        rate_lo = r.closing_rate_hz - k * r.closing_rate_sigma_hz
        expected = iso_required_decel(v, v - rate_lo * d, d + k * 0.01, lead_decel, cfg.iso.reaction_time_s)
        assert m[Metric.ISO_DECEL_G] == pytest.approx(expected / G_MPS2, rel=1e-6)
    # the noisy acceleration leaves the required deceleration at the constant-speed value
    noisy = confident_metrics(d, 0.01, v, 0.0, ttc_for_track(track(d, vr, accel=3.0, var_ax=16.0), cfg.ttc), cfg)
    none = confident_metrics(d, 0.01, v, 0.0, ttc_for_track(track(d, vr, accel=0.0, var_ax=16.0), cfg.ttc), cfg)
    assert noisy[Metric.ISO_DECEL_G] == pytest.approx(none[Metric.ISO_DECEL_G])


def test_a_noisy_deceleration_does_not_raise_a_collision_warning_a_measured_one_does() -> None:
    # own 20 m/s, lead 10 m/s 30 m ahead (TTC 3 s, known to 0.01 s), the gap closing faster at 6 m/s^2: taken at
    # face value the lead brakes hard and ISO needs 1.1 g; within a 7 m/s^2 noise it is no evidence of braking
    cfg = WarnConfig()
    own = OwnMotion(speed_mps=20.0)
    noisy = track(30.0, 10.0, accel=6.0, var_ax=49.0)
    r = ttc_for_track(noisy, cfg.ttc)
    assert not r.accel_significant and r.best.value_s == pytest.approx(3.0)
    assert r.best.sigma_s <= cfg.confidence.max_ttc_sigma_s
    point = compute_metrics(30.0, 20.0, 10.0, 6.0, 0.0, r, cfg)
    assert point[Metric.ISO_DECEL_G] > 0.68
    o = WarningStateMachine(cfg).update(0.0, noisy, own)
    assert o.level < WarnLevel.COLLISION and o.metrics[Metric.ISO_DECEL_G] < 0.68
    sure = WarningStateMachine(cfg).update(0.0, track(30.0, 10.0, accel=6.0, var_ax=0.04), own)
    assert sure.level == WarnLevel.COLLISION

"""Scenarios: the spec format and its errors, the kinematics, the runner through the golden pipeline (truth
corners at 640 px to stay fast), the pass criteria on hand-made numbers, the report's summary.json, the HMI
stream's timing, the pty path to the HMI emulator in another process, and the command's exit codes."""

from __future__ import annotations

import argparse
import copy
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from golden.camera import get_camera
from golden.hmi.alarms import Profile, WarningLevel
from golden.hmi.protocol import ALERT_COPIES, ALERT_REPEAT_MS, AlertState, Config, Frame, Heartbeat, MsgType
from golden.hmi.stream import FrameDecoder
from golden.track import position_in_body
from golden.warn import Reason, WarnLevel, WarnOutput
from platefcw import cmd_demo, cmd_scenario
from sim.scenarios import (
    ScenarioSpecError,
    builtin_names,
    builtin_spec,
    load_spec,
    run_scenario,
    run_trial,
    spec_from_dict,
    write_report,
)
from sim.scenarios.criteria import (
    all_passed,
    no_collision_warning,
    no_contact,
    onset_by_ttc,
    range_rms,
    range_rms_pct,
    ttc_error_at_onset,
)
from sim.scenarios.detection import GoldenEngine
from sim.scenarios.hmi_replay import replay_in_process, replay_over_pty
from sim.scenarios.hmi_stream import HmiStream
from sim.scenarios.motion import (
    OtherVehicle,
    OwnVehicle,
    SpeedProfile,
    in_contact,
    lateral_at,
    relative,
    ttc_true,
)
from sim.scenarios.spec import KMH, DetectionSpec, LaneChange, OwnSpec, SpeedEvent, VehicleSpec
from sim.scene import Scene, lead_vehicle_scene, render

G = 9.80665
SMALL_CAMERA = {"preset": "eyeq3", "name": "eyeq3-640", "width": 640, "height": 480, "hfov_deg": 52.0}


def short_lvs(**over: Any) -> dict[str, Any]:
    """72.4 km/h towards a stopped car from 75 m (TTC 3.7 s), seen at 640 x 480 with truth corners."""
    d: dict[str, Any] = {
        "name": "short-lvs", "description": "short LVS for tests", "duration_s": 4.0, "fps": 30,
        "camera": SMALL_CAMERA, "seed": 5, "trials": 1, "own": {"speed_kmh": 72.4},
        "vehicles": [{"gap_m": 75.0, "lane": 0, "speed_kmh": 0, "target": True}],
        "detection": {"engine": "truth", "corner_noise_px": 0.1, "min_width_px": 4.0},
        "criteria": {"collision_warning_by_ttc_s": 2.1, "range_rms_pct": {"max": 5.0, "within_m": 30.0}},
    }
    d.update(over)
    return d


@pytest.fixture(scope="module")
def lvs_result() -> Any:
    return run_scenario(spec_from_dict(short_lvs()), progress=False)


# ---- spec ---------------------------------------------------------------------------------------------------

def test_a_minimal_spec_gets_si_units_and_documented_defaults() -> None:
    s = spec_from_dict({"name": "m", "duration_s": 2.0, "own": {"speed_kmh": 36.0},
                        "vehicles": [{"gap_m": 30.0, "lane": 1, "events": [{"at_s": 1.0, "brake_g": 0.5}]}]})
    assert s.own.speed_mps == pytest.approx(10.0)
    v = s.vehicles[0]
    assert v.lateral_m == pytest.approx(3.5)  # lane 1 = one lane width to the left
    assert v.events[0].accel_mps2 == pytest.approx(-0.5 * G) and v.events[0].to_speed_mps == 0.0
    assert (s.camera.name, s.fps, s.trials, s.detection.engine, s.solver) == ("eyeq3", 30.0, 1, "golden", "ippe")
    assert s.frames == 61


@pytest.mark.parametrize("edit, field", [
    (lambda d: d.update(speeed=1), "speeed"),
    (lambda d: d.pop("own"), "own"),
    (lambda d: d["vehicles"][0].update(gap_m=-3.0), "vehicles[0].gap_m"),
    (lambda d: d["vehicles"][0].update(lateral_m=1.0), "give only one of lane, lateral_m"),
    (lambda d: d["vehicles"][0].update(plate="xx-red"), "vehicles[0].plate"),
    (lambda d: d["vehicles"][0].update(colour_rgb=[1, 2]), "vehicles[0].colour_rgb"),
    (lambda d: d["vehicles"][0].update(events=[{"at_s": 1.0, "brake_g": 3.0}]), "vehicles[0].events[0].brake_g"),
    (lambda d: d["vehicles"][0].update(events=[{"at_s": 1.0, "accel_mps2": 1.0}]), "to_speed_kmh or duration_s"),
    (lambda d: d["vehicles"][0].update(events=[{"at_s": 1.0}]), "vehicles[0].events[0]"),
    (lambda d: d["vehicles"][0].update(parked=True, speed_kmh=10), "parked"),
    (lambda d: d["vehicles"][0].update(lane_changes=[{"at_s": 1.0, "to_lane": 1, "duration_s": 3.0},
                                                     {"at_s": 2.0, "to_lane": 0}]), "lane_changes[1].at_s"),
    (lambda d: d["vehicles"][0].update(plate_height_m=3.0), "vehicles[0]"),
    (lambda d: d["detection"].update(engine="magic"), "detection.engine"),
    (lambda d: d.update(camera="fisheye9000"), "camera"),
    (lambda d: d.update(camera={"preset": "eyeq3", "width": 0}), "camera"),
    (lambda d: d["own"].update(manual_brake={"decel_g": -1}), "own.manual_brake.decel_g"),
    (lambda d: d.update(pitch={"rough_rms_deg": "lots"}), "pitch.rough_rms_deg"),
    (lambda d: d.update(hmi={"profile": "loud"}), "hmi.profile"),
    (lambda d: d.update(warn={"collision": {"hold_s": -1}}), "warn"),
    (lambda d: d["criteria"].update(informational=["vibes"]), "criteria.informational[0]"),
    (lambda d: d["criteria"].update(no_collision_warning=True), "contradict"),
    (lambda d: d["criteria"].update(trials_required=3), "trials_required"),
    (lambda d: d.update(duration_s=0), "duration_s"),
])
def test_bad_fields_are_named_in_the_error(edit: Any, field: str) -> None:
    d = copy.deepcopy(short_lvs())
    edit(d)
    with pytest.raises(ScenarioSpecError) as e:
        spec_from_dict(d)
    assert field in str(e.value)


def test_spec_files_errors_start_with_the_file_and_relative_camera_files_resolve(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(ScenarioSpecError, match="bad.yaml"):
        load_spec(bad)
    (tmp_path / "cam.json").write_text(json.dumps(SMALL_CAMERA))
    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(short_lvs(camera="cam.json")))
    assert load_spec(good).camera.width == 640
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(yaml.safe_dump(short_lvs(vehicles=[{"gap_m": "far"}])))
    with pytest.raises(ScenarioSpecError, match=r"wrong\.yaml: vehicles\[0\]\.gap_m"):
        load_spec(wrong)


def test_builtin_scenarios_load_and_approaches_start_at_ttc_5_s_or_earlier() -> None:
    names = builtin_names()
    for must in ("lvs", "lvm", "lvd", "follow-2s", "pass-adjacent", "cut-out", "parked-cars", "plate-mismatch",
                 "rough-road"):
        assert must in names
    for n in names:
        s = builtin_spec(n)
        assert s.criteria.names, n
        own = OwnVehicle(s.own)
        ti = s.target_index
        rel = relative(own.state(0.0), OtherVehicle(s.vehicles[ti]).state(0.0), s.own.yaw_rate_rps)
        assert ttc_true(rel) >= 5.0, n  # FMVSS: runs start at TTC 5 s (inf: nothing closing yet)
    mismatch = builtin_spec("plate-mismatch")
    assert mismatch.vehicles[0].plate == "nhtsa" and mismatch.detection.plate_prior == "cn-blue"
    assert builtin_spec("rough-road").pitch.active


# ---- kinematics ---------------------------------------------------------------------------------------------

def test_constant_speed_and_braking_to_a_stop() -> None:
    p = SpeedProfile(20.0)
    assert p.distance(3.0) == pytest.approx(60.0) and p.speed(3.0) == 20.0
    b = SpeedProfile(20.0, (SpeedEvent(1.0, -0.3 * G, 0.0),))
    t_stop = 1.0 + 20.0 / (0.3 * G)
    assert b.speed(1.0 + 2.0) == pytest.approx(20.0 - 0.6 * G)
    stop_at = 20.0 + 20.0 ** 2 / (2 * 0.3 * G)
    assert b.distance(t_stop) == pytest.approx(stop_at)
    assert b.distance(t_stop + 5.0) == pytest.approx(stop_at) and b.speed(t_stop + 5.0) == 0.0  # never reverses


def test_acceleration_holds_its_target_speed_and_a_later_event_takes_over() -> None:
    p = SpeedProfile(10.0, (SpeedEvent(0.0, 2.0, 20.0), SpeedEvent(10.0, -1.0, None, 2.0)))
    assert p.speed(5.0) == pytest.approx(20.0) and p.speed(9.0) == pytest.approx(20.0)
    assert p.distance(5.0) == pytest.approx(10 * 5 + 0.5 * 2 * 25)
    assert p.speed(11.0) == pytest.approx(19.0) and p.speed(15.0) == pytest.approx(18.0)  # 2 s of -1 m/s^2


def test_cut_out_moves_smoothly_to_the_next_lane() -> None:
    ch = (LaneChange(1.0, 3.5, 2.0),)
    assert lateral_at(0.0, ch, 0.5) == (0.0, 0.0)
    y_mid, vy_mid = lateral_at(0.0, ch, 2.0)
    assert y_mid == pytest.approx(1.75) and vy_mid > 0
    assert lateral_at(0.0, ch, 1.0 + 1e-6)[1] == pytest.approx(0.0, abs=1e-6)  # no lateral jump at the start
    assert lateral_at(0.0, ch, 3.0 - 1e-6)[1] == pytest.approx(0.0, abs=1e-6)
    assert lateral_at(0.0, ch, 5.0) == (3.5, 0.0)
    lead = OtherVehicle(VehicleSpec(gap_m=40.0, speed_mps=14.0, lane_changes=ch))
    assert lead.state(2.0).heading_rad > 0  # a change to the left turns it left


def test_relative_motion_true_ttc_and_contact() -> None:
    own = OwnVehicle(OwnSpec(speed_mps=20.0))
    stopped = OtherVehicle(VehicleSpec(gap_m=50.0))
    rel = relative(own.state(1.0), stopped.state(1.0), 0.0)
    assert rel.gap_m == pytest.approx(30.0) and rel.closing_mps == pytest.approx(20.0)
    assert ttc_true(rel) == pytest.approx(1.5)
    assert not in_contact(rel, 1.8, stopped.spec)
    assert in_contact(relative(own.state(2.6), stopped.state(2.6), 0.0), 1.8, stopped.spec)
    beside = OtherVehicle(VehicleSpec(gap_m=50.0, lateral_m=3.5))
    assert not in_contact(relative(own.state(2.6), beside.state(2.6), 0.0), 1.8, beside.spec)


def test_manual_brake_changes_the_future_only() -> None:
    own = OwnVehicle(OwnSpec(speed_mps=20.0))
    before = own.state(1.0).x_m
    own.add_event(SpeedEvent(2.0, -0.6 * G, 0.0))
    assert own.state(1.0).x_m == pytest.approx(before)
    assert own.state(2.0).speed_mps == pytest.approx(20.0) and own.state(3.0).speed_mps < 20.0 - 5.0


def test_a_turning_own_car_leaves_a_straight_lead_to_one_side() -> None:
    own = OwnVehicle(OwnSpec(speed_mps=20.0, yaw_rate_rps=math.radians(5.0)))
    lead = OtherVehicle(VehicleSpec(gap_m=60.0, speed_mps=20.0))
    rel = relative(own.state(2.0), lead.state(2.0), own.spec.yaw_rate_rps)
    assert rel.lateral_m < -1.0 and rel.yaw_rad == pytest.approx(-math.radians(10.0))


# ---- the runner ---------------------------------------------------------------------------------------------

def test_short_lvs_warns_by_ttc_2_1_s_and_ends_at_contact(lvs_result: Any) -> None:
    tr = lvs_result.trials[0]
    first = tr.first_onset("COLLISION")
    assert first is not None and first.ttc_true_s >= 2.1
    ttc, level = tr.column("ttc_true_s"), tr.column("level")
    assert np.all(level[ttc < 2.1] == int(WarnLevel.COLLISION))  # and it still warns when it matters
    assert tr.contact and tr.contact_time_s == pytest.approx(75.0 / (72.4 * KMH), abs=0.05)
    gap, est = tr.column("gap_true_m"), tr.column("range_est_m")
    near = (gap < 30.0) & np.isfinite(est)
    assert near.sum() > 20 and np.all(np.abs(est[near] - gap[near]) < 0.1 * gap[near])
    # the HMI stream carries the collision alert from the onset on
    alerts = [f for f in tr.hmi.frames if isinstance(f.msg, AlertState)]
    assert any(f.msg.level == WarningLevel.COLLISION and f.t_s == pytest.approx(first.time_s) for f in alerts)


def test_manual_brake_stops_the_own_car_short_of_a_stopped_lead() -> None:
    d = short_lvs(name="brake", duration_s=6.0, own={"speed_kmh": 40.0, "manual_brake": {"delay_s": 1.0,
                                                                                         "decel_g": 0.7}},
                  vehicles=[{"gap_m": 45.0, "lane": 0, "speed_kmh": 0, "target": True}],
                  criteria={"no_contact": True})
    tr = run_trial(spec_from_dict(d))
    onset = tr.first_onset("COLLISION")
    assert onset is not None and not tr.contact
    speed, t = tr.column("own_speed_mps"), tr.column("t_s")
    assert np.all(speed[t < onset.time_s + 1.0 - 1e-9] == pytest.approx(40.0 * KMH))
    assert speed[-1] == 0.0 and tr.column("gap_true_m")[-1] > 0.0


def test_passing_a_car_in_the_next_lane_stays_quiet() -> None:
    d = short_lvs(name="pass", duration_s=3.0, own={"speed_kmh": 80.0},
                  vehicles=[{"gap_m": 40.0, "lane": 1, "speed_kmh": 40.0, "target": True}],
                  criteria={"no_collision_warning": True})
    tr = run_trial(spec_from_dict(d))
    assert tr.column("detections").max() >= 1 and np.nanmin(tr.column("range_est_m")) < 20.0  # seen and tracked
    assert not [o for o in tr.onsets if o.level == "COLLISION"]
    assert not tr.contact


def test_flat_road_range_is_exact_on_a_flat_road_and_breaks_under_pitch() -> None:
    d = short_lvs(name="flat", duration_s=2.0, noise={"sensor_sigma": 0.0},
                  vehicles=[{"gap_m": 50.0, "lane": 0, "speed_kmh": 72.4, "target": True}],
                  flatroad={"row_noise_px": 0.0}, criteria={})
    flat = run_trial(spec_from_dict(d))
    gap = flat.column("gap_true_m")
    assert np.nanmax(np.abs(flat.column("flat_contact_m") - gap)) < 0.01 * 50.0
    rough = run_trial(spec_from_dict({**d, "pitch": {"amplitude_deg": 0.5, "frequency_hz": 2.0}}))
    rms_flat, _ = range_rms_pct(gap, rough.column("flat_contact_m"), 60.0)
    rms_plate, n = range_rms_pct(gap, rough.column("range_raw_m"), 60.0)
    assert np.ptp(rough.column("pitch_deg")) == pytest.approx(1.0, abs=0.05)
    assert n > 30 and rms_flat is not None and rms_plate is not None
    assert rms_flat > 10.0 and rms_flat > 3.0 * rms_plate  # 0.5 deg moves the contact row by ~6 px at 656 px


def test_golden_engine_adapts_find_plates_to_detections(monkeypatch: pytest.MonkeyPatch) -> None:
    cam = get_camera("eyeq3")
    frame = render(lead_vehicle_scene(cam, 15.0, noise_sigma=2.0, seed=3))
    (d,) = GoldenEngine(DetectionSpec(engine="golden"), cam, "ippe").detect(frame)
    assert (d.plate_key, d.vehicle_index, d.plate_size_m) == ("cn-blue", 0, (0.44, 0.14))
    assert len(d.pose) == 1 and d.pose.ok[0] and d.pose.R2 is not None  # IPPE's two candidates for the tracker
    gap = float(position_in_body(d.pose.T[0], cam)[0])
    assert gap == pytest.approx(15.0, rel=0.1)
    (e,) = GoldenEngine(DetectionSpec(engine="golden", plate_prior="eu"), cam, "ippe").detect(frame)
    assert e.plate_size_m == (0.52, 0.11)  # the prior replaces the detected type's size
    assert float(position_in_body(e.pose.T[0], cam)[0]) < 0.9 * gap
    empty = render(Scene(camera=cam, vehicles=()))
    assert GoldenEngine(DetectionSpec(engine="golden"), cam, "ippe").detect(empty) == []
    # the HLS C model on the FPGA side gives the same detections as golden's numpy stages
    (h,) = GoldenEngine(DetectionSpec(engine="hls"), cam, "ippe", fpga="hls").detect(frame)
    assert np.array_equal(h.corners_px, d.corners_px) and h.plate_key == d.plate_key


# ---- criteria -----------------------------------------------------------------------------------------------

def test_onset_criterion_counts_trials_in_time_and_a_missing_warning_fails() -> None:
    r = onset_by_ttc([2.3, 2.05, None], 2.1)
    assert not r.passed and r.measured == 2.05 and r.detail["trials_passed"] == 1
    assert onset_by_ttc([2.3, 2.2], 2.1).passed
    assert onset_by_ttc([2.3, 2.05, None], 2.1, trials_required=1).passed
    assert not onset_by_ttc([None], 2.1).passed and onset_by_ttc([None], 2.1).measured is None


def test_range_rms_uses_only_frames_within_the_range_and_with_an_estimate() -> None:
    rms, n = range_rms_pct([10.0, 20.0, 40.0, 25.0], [10.5, 19.0, 100.0, float("nan")], within_m=30.0)
    assert n == 2 and rms == pytest.approx(5.0)
    assert range_rms([10.0, 20.0], [10.5, 19.0], 5.0, 30.0).passed
    assert not range_rms([10.0, 20.0], [10.6, 19.0], 5.0, 30.0).passed
    assert not range_rms([40.0], [40.0], 5.0, 30.0).passed  # nothing measured is not a pass


def test_ttc_error_contact_and_warning_counts() -> None:
    assert ttc_error_at_onset([0.1, -0.25], 0.3).passed
    e = ttc_error_at_onset([0.1, -0.35], 0.3)
    assert not e.passed and e.measured == pytest.approx(0.35)
    assert not ttc_error_at_onset([0.1, None], 0.3).passed
    assert no_contact([False, False]).passed and not no_contact([False, True]).passed
    assert no_collision_warning([0, 0]).passed and not no_collision_warning([0, 2]).passed
    bad = ttc_error_at_onset([1.0], 0.3)
    info = type(bad)(bad.name, bad.required, bad.measured, bad.passed, enforced=False)
    assert all_passed([no_contact([False]), info]) and not all_passed([no_contact([False]), bad])


# ---- report -------------------------------------------------------------------------------------------------

def test_summary_json_has_the_contract_keys_and_the_files_exist(lvs_result: Any, tmp_path: Path) -> None:
    summary = write_report(lvs_result, tmp_path)
    on_disk = json.loads((tmp_path / "summary.json").read_text())
    assert on_disk == summary
    assert list(on_disk)[:4] == ["scenario", "passed", "criteria", "warning_onsets"]
    assert on_disk["scenario"] == "short-lvs" and isinstance(on_disk["passed"], bool)
    for c in on_disk["criteria"]:
        assert {"name", "required", "measured", "passed"} <= set(c)
    assert [c["name"] for c in on_disk["criteria"]] == ["collision_warning_by_ttc_s", "range_rms_pct"]
    assert on_disk["passed"] == all(c["passed"] for c in on_disk["criteria"])
    for o in on_disk["warning_onsets"]:
        assert {"level", "time_s", "ttc_true_s"} <= set(o) and o["level"] in ("PRELIMINARY", "COLLISION", "FAULT")
    for name in ("plots.png", "contact_sheet.png", "hmi.bin", "hmi_index.jsonl", "timeline.csv", "summary.md",
                 "hmi_device/hmi_timeline.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    rows = (tmp_path / "timeline.csv").read_text().splitlines()
    assert len(rows) == 1 + len(lvs_result.trials[0].logs)
    assert on_disk["hmi"]["device_acks"]["unanswered"] == 0 and "COLLISION" in on_disk["hmi"]["device_levels"]


def test_hmi_bin_decodes_to_the_indexed_frames(lvs_result: Any, tmp_path: Path) -> None:
    write_report(lvs_result, tmp_path, device_replay=False)
    frames = [r for r in FrameDecoder().feed((tmp_path / "hmi.bin").read_bytes()) if isinstance(r, Frame)]
    index = [json.loads(line) for line in (tmp_path / "hmi_index.jsonl").read_text().splitlines()]
    assert len(frames) == len(index) == len(lvs_result.trials[0].hmi.frames)
    assert [i["type"] for i in index] == [f.msg.TYPE.name for f in frames]
    assert [i["seq"] for i in index] == [f.seq for f in frames]
    # one seq a frame; the stream's back-to-back copies (ALERT_COPIES of a change) repeat it with the same bytes
    once = [f for k, f in enumerate(frames) if not k or f != frames[k - 1]]
    assert isinstance(frames[0].msg, Config) and frames[:ALERT_COPIES] == [frames[0]] * ALERT_COPIES
    assert [f.seq for f in once[:300]] == list(range(len(once[:300])))


# ---- HMI stream timing --------------------------------------------------------------------------------------

def _out(t: float, level: WarnLevel, ttc: float = 2.0) -> WarnOutput:
    return WarnOutput(time_s=t, level=level, reason=Reason.TTC if level else Reason.NONE, held=False, track_id=1,
                      in_path=True, ttc_s=ttc, ttc_valid=True, range_m=40.0, closing_speed_mps=20.0)


def test_hmi_stream_heartbeats_alerts_at_once_and_repeats_while_active() -> None:
    s = HmiStream(Profile.FMVSS127)
    fps = 30
    for k in range(46):  # 1.5 s: quiet until 0.5 s, collision 0.5 .. 1.0 s, quiet again
        t = k / fps
        s.update(t, _out(t, WarnLevel.COLLISION if 0.5 <= t < 1.0 else WarnLevel.NONE, ttc=3.0 - t))
    s.finish(1.5)
    hb = [f.t_s for f in s.frames if isinstance(f.msg, Heartbeat)]
    assert hb == pytest.approx([0.1 * k for k in range(16)])
    alerts = [(f.t_s, f.msg.level) for f in s.frames if isinstance(f.msg, AlertState) and not f.copy]
    copies = [f.copy for f in s.frames if isinstance(f.msg, AlertState) and f.t_s in (0.0, 15 / fps, 30 / fps)]
    assert copies == list(range(ALERT_COPIES)) * 3  # each change back to back in copies, the repeats once
    onset = 15 / fps  # the first frame at or after 0.5 s
    assert alerts[0] == (0.0, WarningLevel.NONE)
    assert alerts[1] == (pytest.approx(onset), WarningLevel.COLLISION)
    repeats = [t for t, lv in alerts[2:] if lv == WarningLevel.COLLISION]
    period = ALERT_REPEAT_MS / 1000  # repeated while active: the repeats due up to the frame that ends it (1.0 s)
    assert repeats == pytest.approx([onset + k * period for k in range(1, 10) if onset + k * period <= 1.0 + 1e-9])
    assert alerts[-1][1] == WarningLevel.NONE and alerts[-1][0] == pytest.approx(30 / fps)
    once = [f for f in s.frames if not f.copy]
    assert [f.seq for f in once] == [k & 0xFF for k in range(len(once))]
    assert all(f.seq == s.frames[k - 1].seq and f.wire == s.frames[k - 1].wire
               for k, f in enumerate(s.frames) if f.copy)
    assert s.frames[0].msg == Config(Profile.FMVSS127)


def test_the_stream_played_to_the_device_on_the_simulated_clock_is_acked_and_shown() -> None:
    s = HmiStream(Profile.PAPER)
    for k in range(31):
        t = k / 30
        s.update(t, _out(t, WarnLevel.PRELIMINARY if t >= 0.5 else WarnLevel.NONE))
    s.finish(1.0)
    dev, tally = replay_in_process(s.frames, Profile.PAPER, 1.0)
    assert tally.reliable_sent == sum(f.reliable and not f.copy for f in s.frames) > 0
    assert tally.acked == tally.reliable_sent
    assert dev.level == WarningLevel.PRELIMINARY and dev.link == "up"


def test_pty_path_to_the_hmi_emulator_in_another_process(lvs_result: Any, tmp_path: Path) -> None:
    frames = lvs_result.trials[0].hmi.frames
    got = replay_over_pty(frames, tmp_path / "hmi", Profile.PAPER, speed=2.0)
    acks = got["acks"]
    assert acks["reliable_sent"] == sum(f.reliable and not f.copy for f in frames) > 0
    assert acks["acked"] == acks["reliable_sent"] and acks["unanswered"] == 0 and acks["device_heartbeats"] > 0
    dev = got["device"]
    assert dev["end"] == "eof" and Path(dev["wav"]).stat().st_size > 0 and Path(dev["plot"]).exists()
    log = [json.loads(line) for line in Path(dev["log"]).read_text().splitlines()]
    assert any(e["event"] == "display" and e["level"] == "COLLISION" for e in log)
    assert not any(e["event"] == "rx_error" for e in log)
    assert int(MsgType.ALERT_STATE) in {int(f.msg.TYPE) for f in frames}


# ---- command line -------------------------------------------------------------------------------------------

def _parse(mod: Any, argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    mod.add_parser(p.add_subparsers())
    return p.parse_args(argv)


def test_scenario_command_exit_codes(tmp_path: Path) -> None:
    quick = dict(short_lvs(name="quick", duration_s=1.0, vehicles=[{"gap_m": 40.0, "lane": 1, "speed_kmh": 72.4}],
                           criteria={"no_collision_warning": True}))
    ok = tmp_path / "ok.yaml"
    ok.write_text(yaml.safe_dump(quick))
    fail = tmp_path / "fail.yaml"
    fail.write_text(yaml.safe_dump({**quick, "name": "fails", "criteria": {"no_contact": True},
                                    "vehicles": [{"gap_m": 10.0, "lane": 0, "speed_kmh": 0}]}))
    rep = tmp_path / "rep"
    assert _parse(cmd_scenario, ["scenario", str(ok), "--report", str(rep), "--quiet"]).func(
        _parse(cmd_scenario, ["scenario", str(ok), "--report", str(rep), "--quiet"])) == 0
    a = _parse(cmd_scenario, ["scenario", str(fail), "--report", str(rep), "--quiet"])
    assert a.func(a) == 1
    assert json.loads((rep / "fails" / "summary.json").read_text())["passed"] is False
    assert json.loads((rep / "index.json").read_text()) == [{"scenario": "fails", "passed": False}]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**quick, "fps": -1}))
    a = _parse(cmd_scenario, ["scenario", str(bad), "--report", str(rep)])
    with pytest.raises(ValueError, match="fps"):  # platefcw.cli turns a ValueError into one line and exit 2
        a.func(a)
    a = _parse(cmd_scenario, ["scenario", "no-such-scenario", "--report", str(rep)])
    with pytest.raises(ValueError, match="unknown built-in scenario"):
        a.func(a)


def test_demo_runs_a_scenario_end_to_end_with_the_hmi_in_another_process(tmp_path: Path) -> None:
    spec = tmp_path / "demo.yaml"
    spec.write_text(yaml.safe_dump(short_lvs(name="demo-lvs", duration_s=1.5,
                                             vehicles=[{"gap_m": 40.0, "lane": 0, "speed_kmh": 0, "target": True}])))
    out = tmp_path / "demo"
    a = _parse(cmd_demo, ["demo", "--out", str(out), "--scenario", str(spec), "--engine", "truth", "--quiet"])
    assert a.func(a) == 0
    d = json.loads((out / "demo.json").read_text())
    assert d["scenario"] == "demo-lvs" and {r["solver"] for r in d["pose_solvers"]} == {"paper", "ippe", "refine"}
    assert d["hmi"]["acks"]["acked"] == d["hmi"]["acks"]["reliable_sent"] > 0
    for name in ("demo-lvs/pose_solvers.png", "demo-lvs/summary.json", "hmi/hmi_timeline.png", "hmi/hmi_audio.wav",
                 "demo.md"):
        assert (out / name).exists(), name


def test_trials_in_parallel_processes_give_the_serial_result() -> None:
    spec = spec_from_dict(short_lvs(name="par", duration_s=1.0, trials=2))
    serial = run_scenario(spec, progress=False, thumbs=False)
    parallel = run_scenario(spec, progress=False, thumbs=False, workers=2)
    for a, b in zip(serial.trials, parallel.trials, strict=True):
        assert a.seed == b.seed and len(a.logs) == len(b.logs) > 0
        for la, lb in zip(a.logs, b.logs, strict=True):
            assert (la.t_s, la.range_est_m, la.level, la.ttc_est_s) == pytest.approx(
                (lb.t_s, lb.range_est_m, lb.level, lb.ttc_est_s), rel=0, abs=0, nan_ok=True)
        assert a.hmi.frames == b.hmi.frames

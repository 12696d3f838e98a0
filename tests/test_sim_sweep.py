"""Scenario sweeps: the sweep format and its built-ins (the FMVSS 127 grid, the NHTSA trio, the no-alarm set),
result keys, the same table from a 2-worker LocalCluster and in process, resuming after a partial or killed run
without recomputing what is done, failing trials retried once and reported (in process and on a cluster
through its scheduler address), the replay command of a failing trial, the report files and the command.

The trials are tiny: the truth engine at 320 x 240, 21 frames, about 0.15 s each."""

from __future__ import annotations

import csv
import functools
import json
import math
import os
import shlex
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from platefcw import cli
from sim.scenarios import builtin_spec
from sim.sweeps import (
    SweepSpecError,
    assign_keys,
    builtin_sweep_names,
    expand,
    load_sweep,
    resolve_sweep,
    run_sweep,
    sweep_from_dict,
    write_report,
)
from sim.sweeps.keys import code_fingerprint, spec_identity, trial_key
from sim.sweeps.spec import TrialPlan
from sim.sweeps.trial import run_payload

REPO = Path(__file__).resolve().parents[1]

TINY_SCENARIO = """\
name: tiny
duration_s: 2.0
fps: 10
camera: {preset: eyeq3, name: eyeq3-320, width: 320, height: 240, hfov_deg: 52.0}
seed: 7
own: {speed_kmh: 36}
vehicles:
  - {gap_m: 12.0, speed_kmh: 0, target: true}
detection: {engine: truth}
criteria:
  collision_warning_by_ttc_s: 0.5
"""
# 4 trials: two speeds x two onset requirements; 0.1 s is met by any warning, 5.0 s by none (the run starts at
# TTC 2.2 s), so two trials pass and two fail whatever the warning stage does.
TINY_SWEEP = """\
name: tiny-sweep
base: tiny.yaml
trials: 1
axes:
  subject_speed_kmh: [30, 40]
  criteria.collision_warning_by_ttc_s: [0.1, 5.0]
  start_ttc_s: 2.2
"""


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("tiny")
    (d / "tiny.yaml").write_text(TINY_SCENARIO, encoding="utf-8")
    (d / "sweep.yaml").write_text(TINY_SWEEP, encoding="utf-8")
    return d / "sweep.yaml"


def plan_of(path: Path, **kw: Any) -> tuple[Any, list[TrialPlan]]:
    sweep = load_sweep(path, trials=kw.pop("trials", None))
    plans = expand(sweep, **kw)
    assign_keys(plans)
    return sweep, plans


def results(out: Path) -> dict[str, dict[str, Any]]:
    return {p.stem: json.loads(p.read_text()) for p in sorted((out / "trials").glob("*.json"))}


def csv_rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


# ---- the format and the built-ins -----------------------------------------------------------------------------

def test_builtin_sweeps_are_listed() -> None:
    assert builtin_sweep_names() == ["fmvss127", "nhtsa", "no-alarm"]


def test_fmvss127_grid_is_every_speed_of_the_rule_at_10_kmh_steps_from_ttc_5_s() -> None:
    plans = expand(resolve_sweep("fmvss127"))
    by: dict[str, list[TrialPlan]] = {}
    for p in plans:
        by.setdefault(p.group, []).append(p)
    assert list(by) == ["stopped-lead", "slower-lead", "decelerating-lead", "stopped-lead-manual-brake"]

    def speeds(group: str) -> list[float]:
        return sorted({round(p.spec.own.speed_mps * 3.6, 6) for p in by[group]})

    assert speeds("stopped-lead") == [10, 20, 30, 40, 50, 60, 70, 80]
    assert speeds("stopped-lead-manual-brake") == [10, 20, 30, 40, 50, 60, 70, 80]
    assert speeds("slower-lead") == [40, 50, 60, 70, 80]
    for g in ("stopped-lead", "slower-lead", "stopped-lead-manual-brake"):
        for p in by[g]:
            lead = p.spec.vehicles[p.spec.target_index]
            assert lead.speed_mps * 3.6 == pytest.approx(0.0 if "stopped" in g else 20.0)
            assert lead.gap_m / (p.spec.own.speed_mps - lead.speed_mps) == pytest.approx(5.0, abs=1e-4)
            assert (p.spec.own.manual_brake is not None) == g.endswith("manual-brake")
    grid = {(round(p.spec.own.speed_mps * 3.6, 6), p.spec.vehicles[0].gap_m,
             round(-p.spec.vehicles[0].events[0].accel_mps2 / 9.80665, 6)) for p in by["decelerating-lead"]}
    assert grid == {(v, h, g) for v in (50, 80) for h in (12, 20, 30, 40) for g in (0.3, 0.4, 0.5)}
    for p in by["decelerating-lead"]:
        assert p.spec.vehicles[0].speed_mps == p.spec.own.speed_mps
    assert len(plans) == (8 + 5 + 24 + 8) * 3
    assert all(p.seed == p.spec.seed for p in plans)
    assert {p.trial for p in plans} == {0, 1, 2}
    assert all(p.spec.trials == 1 for p in plans)


def test_nhtsa_trio_is_the_builtin_scenarios_trial_by_trial() -> None:
    plans = expand(resolve_sweep("nhtsa"))
    assert [(g, sum(p.group == g for p in plans)) for g in ("lvs", "lvm", "lvd")] == [("lvs", 7), ("lvm", 7),
                                                                                    ("lvd", 7)]
    for p in plans:
        base = builtin_spec(p.group)
        # trial i of the sweep is trial i of `platefcw scenario lvs`: the same scenario with seed base + i
        same = replace(base, seed=base.seed + p.trial, trials=1, criteria=replace(base.criteria, trials_required=None))
        assert spec_identity(p.spec) == spec_identity(same)
        assert (p.trials_at_point, p.required_at_point) == (7, 5)
    alarm = expand(resolve_sweep("no-alarm"))
    assert len(alarm) == 12 and all(p.spec.criteria.no_collision_warning for p in alarm)


def test_named_axes_paths_and_ranges(tmp_path: Path) -> None:
    (tmp_path / "tiny.yaml").write_text(TINY_SCENARIO, encoding="utf-8")
    sweep = sweep_from_dict({
        "name": "s", "base": "tiny.yaml", "trials": 2, "seed": 40,
        "set": {"target.plate": "cn-yellow", "own.speed_mps": 5.0},
        "axes": {"lead_speed_kmh": {"from": 0, "to": 10, "step": 5}, "noise.defocus_px": [0.0, 1.5],
                 "manual_brake": [None, {"delay_s": 0.5, "decel_g": 0.8}]}}, "", tmp_path)
    plans = expand(sweep)
    assert len(plans) == 3 * 2 * 2 * 2
    assert sweep.groups[0].axes[0].values == (0, 5, 10)
    p = plans[-1]
    assert p.axes == {"lead_speed_kmh": 10, "noise.defocus_px": 1.5, "manual_brake": {"delay_s": 0.5,
                                                                                    "decel_g": 0.8}}
    assert p.spec.vehicles[0].plate == "cn-yellow" and p.spec.noise.defocus_px == 1.5
    assert p.spec.own.speed_mps == 5.0 and "speed_kmh" not in p.scenario["own"]  # m/s replaced km/h
    assert p.spec.own.manual_brake is not None and p.spec.own.manual_brake.delay_s == 0.5
    assert plans[0].spec.own.manual_brake is None
    assert [q.seed for q in plans[:2]] == [40, 41]
    floats = sweep_from_dict({"name": "f", "base": "lvd", "axes": {"lead_decel_g": {"from": 0.3, "to": 0.5,
                                                                                    "step": 0.1}}})
    assert floats.groups[0].axes[0].values == (0.3, 0.4, 0.5)


@pytest.mark.parametrize(("edit", "message"), [
    ({"bogus": 1}, "unknown field(s) ['bogus']"),
    ({"base": "nope"}, "groups[0].base: unknown built-in scenario 'nope'"),
    ({"axes": {"headway_m": []}}, "axes.headway_m: an empty list"),
    ({"axes": {"headway_m": {"from": 5, "to": 1, "step": 1}}}, "needs step > 0 and to >= from"),
    ({"axes": {"noise.sensor_sigma": [2, 500]}},
     "point 1 (noise.sensor_sigma=500): noise.sensor_sigma: must be <= 100"),
    ({"axes": {"lead_speed_kmh": [50], "start_ttc_s": 5}}, "start_ttc_s: the lead is not closing"),
    ({"axes": {"lead_decel_g": [0.3]}}, "the lead has no braking event"),
    ({"axes": {"vehicles[3].gap_m": [10]}}, "vehicles[3].gap_m: index [3] does not exist"),
    ({"axes": {"bad path!": [1]}}, "not a named axis"),
])
def test_bad_sweeps_name_the_field_and_the_point(tmp_path: Path, edit: dict[str, Any], message: str) -> None:
    (tmp_path / "tiny.yaml").write_text(TINY_SCENARIO, encoding="utf-8")
    d: dict[str, Any] = {"name": "bad", "base": "tiny.yaml", **edit}
    with pytest.raises(SweepSpecError) as e:
        expand(sweep_from_dict(d, "bad.yaml", tmp_path))
    assert message in str(e.value)


def test_keys_follow_what_decides_a_trial_and_nothing_else(tmp_path: Path) -> None:
    spec = builtin_spec("lvs")
    code = code_fingerprint("golden")
    k = trial_key(spec, code)
    assert trial_key(replace(spec, name="x", description="y", source="z"), code) == k
    for other in (replace(spec, seed=spec.seed + 1), replace(spec, fps=25.0),
                  replace(spec, detection=replace(spec.detection, engine="truth")),
                  replace(spec, own=replace(spec.own, speed_mps=spec.own.speed_mps + 0.01))):
        assert trial_key(other, code) != k
    assert trial_key(spec, "another-code") != k
    # a camera file counts by its content, not its name
    cam = tmp_path / "cam.json"
    (tmp_path / "camfile.yaml").write_text(TINY_SCENARIO.replace(
        "camera: {preset: eyeq3, name: eyeq3-320, width: 320, height: 240, hfov_deg: 52.0}", "camera: cam.json"))
    keys = []
    for hfov in (52.0, 50.0):
        cam.write_text(json.dumps({"preset": "eyeq3", "width": 320, "height": 240, "hfov_deg": hfov}))
        plans = expand(sweep_from_dict({"name": "c", "base": "camfile.yaml"}, "", tmp_path))
        assign_keys(plans)
        keys.append(plans[0].key)
        assert plans[0].scenario["camera"] == str(cam.resolve())  # the trial's own spec works from anywhere
    assert keys[0] != keys[1]


# ---- running ------------------------------------------------------------------------------------------------

def test_a_two_worker_local_cluster_and_in_process_give_identical_tables(tiny: Path, tmp_path: Path) -> None:
    sweep, plans = plan_of(tiny)
    assert len(plans) == 4
    a, b = tmp_path / "in-process", tmp_path / "cluster"
    sa = run_sweep(sweep, plans, a, in_process=True, progress=False)
    sb = run_sweep(sweep, plans, b, workers=2, progress=False)
    assert (sa.computed, sb.computed, sb.workers, sb.failed) == (4, 4, 2, 0)
    assert sb.mode.startswith("LocalCluster")
    write_report(sweep, plans, a, sa)
    write_report(sweep, plans, b, sb)
    assert (a / "trials.csv").read_bytes() == (b / "trials.csv").read_bytes()
    ra, rb = results(a), results(b)
    assert ra.keys() == rb.keys() == {p.key for p in plans}
    assert all(r["worker"].startswith("tcp://") for r in rb.values())
    assert all(r["worker"].startswith("in-process") for r in ra.values())
    assert [ra[k]["result"] for k in ra] == [rb[k]["result"] for k in ra]
    rows = csv_rows(a / "trials.csv")
    assert [r["passed"] for r in rows] == ["true", "false", "true", "false"]  # 0.1 s met, 5.0 s not
    assert all(r["collision_onset_s"] != "" and float(r["collision_ttc_s"]) < 2.2 for r in rows)


def test_resume_recomputes_nothing_done(tiny: Path, tmp_path: Path) -> None:
    sweep, plans = plan_of(tiny)
    out = tmp_path / "out"
    first = run_sweep(sweep, plans, out, in_process=True, limit=2, progress=False)
    assert (first.to_run, first.computed, first.cached) == (2, 2, 0)
    done_first = set(first.computed_keys)
    stamps = {k: (out / "trials" / f"{k}.json").stat().st_mtime_ns for k in done_first}
    s = write_report(sweep, plans, out, first)
    assert (s["totals"]["done"], s["totals"]["pending"]) == (2, 2)
    assert [r["status"] for r in csv_rows(out / "trials.csv")].count("pending") == 2

    second = run_sweep(sweep, plans, out, in_process=True, progress=False)
    assert (second.cached, second.computed) == (2, 2)
    assert set(second.computed_keys).isdisjoint(done_first)
    assert {k: (out / "trials" / f"{k}.json").stat().st_mtime_ns for k in done_first} == stamps

    third = run_sweep(sweep, plans, out, in_process=True, progress=False)
    assert (third.cached, third.computed, third.to_run) == (4, 0, 0)

    lost = plans[3].key
    (out / "trials" / f"{lost}.json").unlink()
    fourth = run_sweep(sweep, plans, out, in_process=True, progress=False)
    assert fourth.computed_keys == [lost]


def test_a_killed_sweep_resumes_where_it_stopped(tiny: Path, tmp_path: Path) -> None:
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "platefcw.cli", "sweep", str(tiny), "--out", str(out), "--in-process", "--quiet",
           "--trials", "2"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=REPO)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None and not list((out / "trials").glob("*.json")):
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait()
    assert proc.returncode == -signal.SIGKILL, "the run ended before it could be killed"
    left = results(out)  # every file left behind is whole
    assert 1 <= len(left) < 8
    assert not list((out / "trials").glob(".*.tmp"))  # an interrupted write leaves no half file
    sweep, plans = plan_of(tiny, trials=2)
    again = run_sweep(sweep, plans, out, in_process=True, progress=False)
    assert again.cached == len(left)
    assert again.computed == 8 - len(left)
    assert set(again.computed_keys).isdisjoint(left)


def failing_trial(payload: dict[str, Any], *, always: int, once: int, marks: str) -> dict[str, Any]:
    """A trial function that raises every time for seed `always`, and the first time only for seed `once`."""
    seed = payload["scenario"]["seed"]
    if seed == always:
        raise RuntimeError(f"injected failure for seed {seed}")
    mark = Path(marks) / payload["key"]
    if seed == once and not mark.exists():
        mark.write_text("failed once")
        raise ValueError(f"injected first-attempt failure for seed {seed}")
    return run_payload(payload)


def check_failures_are_recorded(out: Path, plans: list[TrialPlan], stats: Any) -> None:
    by_seed = {p.seed: p for p in plans}
    rec = results(out)
    bad, flaky = rec[by_seed[1].key], rec[by_seed[2].key]
    assert bad["status"] == "error" and bad["result"] is None
    assert [a["status"] for a in bad["attempts"]] == ["error", "error"]
    assert bad["error"] == "RuntimeError: injected failure for seed 1"
    assert "failing_trial" in bad["traceback"] and "RuntimeError" in bad["traceback"]
    assert flaky["status"] == "ok" and [a["status"] for a in flaky["attempts"]] == ["error", "ok"]
    assert "first-attempt failure" in flaky["attempts"][0]["error"]
    assert (stats.computed, stats.failed, stats.retried) == (3, 1, 2)
    assert all(len(r["attempts"]) == 1 for k, r in rec.items() if k not in (bad["key"], flaky["key"]))
    rows = csv_rows(out / "trials.csv")
    assert len(rows) == 4
    row = next(r for r in rows if r["key"] == bad["key"])
    assert (row["status"], row["passed"], row["attempts"]) == ("error", "false", "2")
    assert row["error"] == "RuntimeError: injected failure for seed 1"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["totals"]["errors"] == 1
    listed = next(f for f in summary["failing"] if f["key"] == bad["key"])
    assert listed["why"] == ["error: RuntimeError: injected failure for seed 1"]
    assert bad["key"] in (out / "summary.md").read_text()


def _seeded(path: Path) -> tuple[Any, list[TrialPlan]]:
    sweep, plans = plan_of(path)
    for i, p in enumerate(plans):  # seeds 0..3 so the injected failures hit known trials
        p.scenario["seed"] = p.seed = i
        p.spec = replace(p.spec, seed=i)
    assign_keys(plans)
    return sweep, plans


def test_a_failing_trial_is_retried_once_and_reported_not_lost(tiny: Path, tmp_path: Path) -> None:
    sweep, plans = _seeded(tiny)
    (tmp_path / "marks").mkdir()
    fn = functools.partial(failing_trial, always=1, once=2, marks=str(tmp_path / "marks"))
    stats = run_sweep(sweep, plans, tmp_path / "out", in_process=True, progress=False, trial_fn=fn)
    write_report(sweep, plans, tmp_path / "out", stats)
    check_failures_are_recorded(tmp_path / "out", plans, stats)
    # a stored failure is a result: a repeat does not run it, --retry-failed does
    again = run_sweep(sweep, plans, tmp_path / "out", in_process=True, progress=False, trial_fn=fn)
    assert again.to_run == 0
    retry = run_sweep(sweep, plans, tmp_path / "out", in_process=True, progress=False, retry_failed=True)
    assert retry.computed_keys == [plans[1].key] and retry.failed == 0


@pytest.fixture(scope="module")
def scheduler() -> Iterator[str]:
    import logging

    import cloudpickle
    from distributed import LocalCluster

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # workers need not import this test module
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster:
        yield cluster.scheduler_address


def test_failures_on_a_cluster_reached_by_its_scheduler_address(tiny: Path, tmp_path: Path, scheduler: str) -> None:
    sweep, plans = _seeded(tiny)
    (tmp_path / "marks").mkdir()
    fn = functools.partial(failing_trial, always=1, once=2, marks=str(tmp_path / "marks"))
    stats = run_sweep(sweep, plans, tmp_path / "out", scheduler=scheduler, progress=False, trial_fn=fn)
    assert stats.mode == f"scheduler {scheduler}" and stats.workers == 2
    write_report(sweep, plans, tmp_path / "out", stats)
    check_failures_are_recorded(tmp_path / "out", plans, stats)


def test_a_worker_with_other_code_refuses_the_trial(tiny: Path) -> None:
    _, plans = plan_of(tiny)
    p = plans[0]
    with pytest.raises(RuntimeError, match="sources changed since the sweep started"):
        run_payload({"key": p.key, "scenario": p.scenario, "code": "0" * 16, "engine": "truth"})


# ---- report and command -------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def swept(tiny: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, Any]]:
    out = tmp_path_factory.mktemp("swept")
    assert cli.main(["sweep", str(tiny), "--out", str(out), "--in-process", "--quiet"]) == 1  # two trials fail
    return out, json.loads((out / "summary.json").read_text())


def test_report_tables_heat_maps_and_failing_list(swept: tuple[Path, dict[str, Any]]) -> None:
    out, s = swept
    rows = csv_rows(out / "trials.csv")
    assert len(rows) == 4
    for col in ("subject_speed_kmh", "headway_m", "criteria.collision_warning_by_ttc_s", "collision_onset_s",
                "collision_ttc_s", "preliminary_onset_s", "contact", "min_distance_m",
                "collision_warning_by_ttc_s_passed", "passed"):
        assert col in rows[0]
    assert s["totals"] == {"trials": 4, "points": 4, "done": 4, "pending": 0, "errors": 0, "passed": 2,
                           "pass_rate": 0.5, "points_passed": 2, "points_judged": 4}
    assert [p["verdict"] for p in s["points"]] == ["pass", "FAIL", "pass", "FAIL"]
    for h in s["heatmaps"]:
        assert h["file"] and (out / h["file"]).stat().st_size > 1000
    md = (out / "summary.md").read_text()
    assert len(s["failing"]) == 2
    for f in s["failing"]:
        assert f["why"] and f["why"][0].startswith("collision_warning_by_ttc_s: measured")
        assert f"`{f['replay']}`" in md
        assert Path(f["spec"]).is_file()
    # Parquet is the optional extra (pyarrow): with it the table is written too, without it only the CSV
    try:
        import pyarrow.parquet as pq
    except ImportError:
        assert not (out / "trials.parquet").exists()
    else:
        assert pq.read_table(out / "trials.parquet").num_rows == 4


def test_the_replay_command_reproduces_a_failing_trial(swept: tuple[Path, dict[str, Any]]) -> None:
    out, s = swept
    f = s["failing"][0]
    argv = shlex.split(f["replay"])
    assert argv[:2] == ["platefcw", "scenario"]
    assert cli.main([*argv[1:], "--quiet"]) == 1  # it fails alone too
    stored = results(out)[f["key"]]["result"]
    report = Path(argv[argv.index("--report") + 1])
    (summary,) = [json.loads(p.read_text()) for p in report.glob("*/summary.json")]
    assert [(o["level"], o["time_s"], o["ttc_true_s"]) for o in summary["warning_onsets"]] == \
        [(o["level"], o["time_s"], o["ttc_true_s"]) for o in stored["onsets"]]
    assert not summary["passed"] and summary["trials"][0]["seed"] == f["seed"]


def test_command_repeats_for_free_lists_builtins_and_refuses_bad_input(
        swept: tuple[Path, dict[str, Any]], tiny: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out, _ = swept
    before = sorted((p.name, p.stat().st_mtime_ns) for p in (out / "trials").iterdir())
    assert cli.main(["sweep", str(tiny), "--out", str(out), "--in-process", "--quiet"]) == 1
    assert "ran 0 (0 ok, 0 failed, 0 retried), 4 already done" in capsys.readouterr().out
    assert sorted((p.name, p.stat().st_mtime_ns) for p in (out / "trials").iterdir()) == before
    assert cli.main(["sweep", "--list"]) == 0
    listed = capsys.readouterr().out
    assert all(name in listed for name in ("fmvss127", "nhtsa", "no-alarm"))
    bad = tmp_path / "bad.yaml"
    bad.write_text(TINY_SWEEP.replace("trials: 1", "trials: 0").replace("tiny.yaml", str(tiny.parent / "tiny.yaml")))
    assert cli.main(["sweep", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "trials: must be an integer >= 1, got 0" in capsys.readouterr().err
    assert cli.main(["sweep", "nope", "--out", str(tmp_path / "o")]) == 2
    assert "unknown built-in sweep 'nope'" in capsys.readouterr().err


def test_min_distance_and_onsets_come_from_the_trial(swept: tuple[Path, dict[str, Any]]) -> None:
    out, _ = swept
    for r in results(out).values():
        res = r["result"]
        onset = next(o for o in res["onsets"] if o["level"] == "COLLISION")
        assert res["first_onsets"]["collision"] == {k: onset[k] for k in ("time_s", "ttc_true_s", "ttc_est_s",
                                                                            "gap_true_m", "reason")}
        assert res["contact"] is False and 0 < res["min_distance_m"] < onset["gap_true_m"]
        assert math.isclose(res["end_time_s"], 2.0)


def stale_worker(payload: dict[str, Any]) -> dict[str, Any]:
    from sim.sweeps.trial import CodeMismatch

    if payload["scenario"]["seed"] == 0:
        raise CodeMismatch("this process runs other code")
    return run_payload(payload)


def test_a_trial_refused_for_other_code_is_not_stored(tiny: Path, tmp_path: Path) -> None:
    sweep, plans = _seeded(tiny)
    stats = run_sweep(sweep, plans, tmp_path / "out", in_process=True, progress=False, trial_fn=stale_worker)
    assert (stats.stale, stats.computed, stats.failed, stats.retried) == (1, 3, 0, 0)
    assert plans[0].key not in results(tmp_path / "out")  # the next run does it
    again = run_sweep(sweep, plans, tmp_path / "out", in_process=True, progress=False)
    assert again.computed_keys == [plans[0].key]


COVERAGE = """
import json, sys
from dataclasses import replace
from sim.scenarios import builtin_spec, run_trial, with_overrides
from sim.sweeps.trial import warm_up
from golden.camera import camera_from_dict
engine = sys.argv[1]
warm_up([engine])
s = with_overrides(builtin_spec("lvs"), engine=engine, trials=1,
                   camera=camera_from_dict({"preset": "eyeq3", "width": 320, "height": 240, "hfov_deg": 52.0}))
run_trial(replace(s, duration_s=0.1), 0)
print(json.dumps(sorted(m.__file__ for m in list(sys.modules.values()) if getattr(m, "__file__", None))))
"""


def test_the_code_fingerprint_covers_every_project_module_a_trial_imports() -> None:
    from sim.sweeps.keys import code_files

    engine = "golden"  # the truth engine's files are the same set; hls adds its own (sim/hls, hls/)
    assert set(code_files("truth")) == set(code_files("golden")) < set(code_files("hls"))
    out = subprocess.run([sys.executable, "-c", COVERAGE, engine], capture_output=True, text=True, check=True,
                         cwd=REPO)
    loaded = {Path(f).resolve() for f in json.loads(out.stdout.splitlines()[-1])}
    ours = {f for f in loaded if f.is_relative_to(REPO / "golden") or f.is_relative_to(REPO / "sim")}
    covered = set(code_files(engine))
    not_trial = {f for f in ours if f.is_relative_to(REPO / "sim" / "sweeps") and f.name != "trial.py"}
    assert ours - not_trial <= covered, sorted(str(f) for f in ours - not_trial - covered)
    assert any(f.is_relative_to(REPO / "golden" / "warn") for f in ours)  # the check saw the pipeline


def test_a_report_after_a_code_change_uses_the_stored_plan(swept: tuple[Path, dict[str, Any]], tiny: Path,
                                                           tmp_path: Path) -> None:
    import shutil

    from sim.sweeps.run import adopt_stored_plan

    out = tmp_path / "copy"
    shutil.copytree(swept[0], out)
    sweep, plans = plan_of(tiny)
    for p in plans:  # as if the golden model had changed since the sweep ran: other keys, nothing stored
        p.code = "edited-code"
        p.key = trial_key(p.spec, p.code)
    assert write_report(sweep, plans, out)["totals"]["pending"] == 4
    assert adopt_stored_plan(plans, out) == 4
    assert write_report(sweep, plans, out)["totals"]["done"] == 4
    plans[0].scenario["fps"] = 12  # a trial whose scenario changed keeps no stored result
    assert adopt_stored_plan(plans, out) == 3

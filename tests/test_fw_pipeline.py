"""The DSP firmware's whole pipeline end to end (sim/fw/pipeline.py): a short scenario (lvs shortened: 10 m/s
towards a stopped car 32 m ahead, 2.5 s, a 640x480 camera without distortion) rendered and located by golden,
its link byte stream (RECORDS, the ROIs pfcw_corners_roi cuts, OWN_MOTION, FRAME_END) through the twin
(golden/fixed/app_q.py) and the host build: the HMI bytes are identical frame by frame, and so are the
FRAME_ACKs, the counters and the warn stage's level and TTC every frame. Rank selects the plates (at most
APP_MAX_PLATES a frame) and only those become measurements. Against golden's float pipeline on
the same frames (sim.scenarios.runner, golden engine) the warning onsets are the same levels within a frame
or two, with the figures printed (python -m sim.fw.pipeline prints them too). Plate types come from classify
(use_classify = 1); the config's plate (use_classify = 0) is bit-exact too. Also: the configuration is
checked whole (same status in C and twin), an unconfigured app runs rank and corners only, WARN_INJECT replaces the
warn stage's output (test mode) and a time jump shows as a refused tracker update."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import pytest

from golden.fixed import app_q as A
from golden.fixed import link_q as L
from sim.fw import api, linkgen, pipeline
from sim.fw.host import library


@pytest.fixture(scope="module")
def rec() -> pipeline.Recording:
    return pipeline.record(pipeline.short_spec())


@pytest.fixture(scope="module")
def figures(rec: pipeline.Recording) -> dict[str, Any]:
    f = pipeline.compare_recording(rec)
    print({k: v for k, v in f.items() if k != "counters"}, f["counters"])
    return f


def test_scenario_hmi_bytes_c_equal_twin(figures: dict[str, Any]) -> None:
    f = figures
    assert f["hmi_equal"], f["hmi_first_diff"]
    assert f["acks_equal"] and f["counters_equal"] and f["levels_equal"] and f["ttc_equal"]
    c = f["counters"]
    assert c["frames"] == f["frames"] >= 70 and c["corners_ok"] > 0 and c["poses_ok"] > 0
    assert c["stage_failures"] == 0 and c["rois_rejected"] == 0 and c["no_warn"] == 0
    # rank: only selected plates reach pose (non-plate blobs with a plate-like quad no longer do)
    assert 0 < c["poses_ok"] <= c["plates"] <= A.MAX_PLATES * c["frames"] and c["poses_ok"] <= c["corners_ok"]


def test_scenario_onsets_match_golden_float(figures: dict[str, Any]) -> None:
    f = figures
    assert [lv for _, lv in f["golden_onsets"]] == [lv for _, lv in f["twin_onsets"]] == [1, 2]
    for p in f["onset_pairs"]:
        assert abs(p["shift_frames"]) <= 2, p
        assert p["ttc_diff_s"] is not None and abs(p["ttc_diff_s"]) <= 0.1, p
    assert f["level_diff_frames"] <= 3


def _config(rec: pipeline.Recording) -> A.AppConfig:
    return pipeline.app_config(rec)


def test_configure_checks_whole_config(rec: pipeline.Recording) -> None:
    good = _config(rec)
    bad = {
        A.CFG_BAD_CAMERA: dataclasses.replace(good, cam=(0, *good.cam[1:])),
        A.CFG_BAD_PLATE: dataclasses.replace(good, plate=(good.plate[0], 3 << 24)),
        A.CFG_BAD_TRACK: dataclasses.replace(good, track=dataclasses.replace(good.track, confirm_hits=0)),
        A.CFG_BAD_WARN: dataclasses.replace(good, warn=dataclasses.replace(good.warn, g_mps2=0)),
        A.CFG_BAD_CLASSIFY: dataclasses.replace(good, use_classify=2),
    }
    for want, cfg in bad.items():
        a = A.App()
        A.init(a, 0)
        c = api.CApp(library())
        assert A.configure(a, cfg) == want and a.cfg is None
        assert c.configure(cfg.to_bytes()) == want
    c = api.CApp(library())
    assert c.lib.pfcw_app_configure(c.p, None) == A.CFG_NULL_ARG
    assert c.configure(good.to_bytes()) == A.CFG_OK


def _drive(chunks: list[bytes], times: list[int], cfg: A.AppConfig | None) -> tuple[list[bytes], list[int]]:
    """C and twin on the chunks; the HMI bytes are compared here, the FRAME_ACK statuses returned."""
    a = A.App()
    A.init(a, 0)
    c = api.CApp(library())
    if cfg is not None:
        assert A.configure(a, cfg) == A.CFG_OK and c.configure(cfg.to_bytes()) == A.CFG_OK
    ht, hc, tt, tc = [], [], bytearray(A.tx_drain(a)), bytearray(c.tx_drain())
    for ch, t in zip(chunks, times, strict=True):
        pos = 0
        while pos < len(ch):
            pos += A.rx(a, ch, t, pos)[1]
        pos = 0
        while pos < len(ch):
            pos += c.rx(ch, t, pos)[1]
        ht.append(A.hmi_drain(a))
        hc.append(c.hmi_drain())
        tt += A.tx_drain(a)
        tc += c.tx_drain()
    assert hc == ht, pipeline.first_hmi_diff(hc, ht)
    assert tc == tt
    return ht, [r[2]["status"] for r in L.split_replies(bytes(tt)) if r is not None and r[0] == L.T_FRAME_ACK]


def test_plate_from_config_without_classify(rec: pipeline.Recording) -> None:
    """use_classify = 0 (golden's plate_prior): every candidate takes the config's plate and key; C == twin."""
    cfg = dataclasses.replace(_config(rec), use_classify=0)
    chunks = pipeline.link_frames(rec)[:30]
    hmi, st = _drive(chunks, [f.time_ms for f in rec.frames[:30]], cfg)
    assert sum(map(len, hmi)) > 0 and not any(s & (A.F_STAGE_FAILED | A.F_NOT_CONFIGURED) for s in st)


def test_unconfigured_runs_corners_only(rec: pipeline.Recording) -> None:
    chunks = pipeline.link_frames(rec)[:10]
    _, st = _drive(chunks, [f.time_ms for f in rec.frames[:10]], None)
    assert all(s & A.F_NOT_CONFIGURED and s & A.F_NO_WARN for s in st)


def test_inject_replaces_the_warn_stage(rec: pipeline.Recording) -> None:
    fault = linkgen.warn_payload(3, 17, None, None, 0, 0)
    chunks = pipeline.link_frames(rec, inject={k: fault for k in range(4, 8)})[:12]
    hmi, st = _drive(chunks, [f.time_ms for f in rec.frames[:12]], _config(rec))
    assert [bool(s & A.F_INJECTED) for s in st] == [4 <= k < 8 for k in range(12)]


def test_time_jump_is_a_refused_track_update(rec: pipeline.Recording) -> None:
    # frame 5's FRAME_END says 5 s later: a jump the HMI time line does not follow, so the tracker and the warn
    # stage see the previous frame's time again and refuse it (stage_failed); frame 6 steps back: a jump too
    chunks = pipeline.link_frames(rec, time_shift_ms={5: 5000})[:10]
    _, st = _drive(chunks, [f.time_ms for f in rec.frames[:10]], _config(rec))
    assert [bool(s & A.F_TIME_JUMP) for s in st] == [k in (5, 6) for k in range(10)]
    assert [bool(s & A.F_STAGE_FAILED) for s in st] == [k in (5, 6) for k in range(10)]


def test_hostile_pixels_under_asan_ubsan_equal_twin(rec: pipeline.Recording, tmp_path: Path) -> None:
    """The configured pipeline on the scenario's frames with hostile ROI pixels (valid framing, so they reach
    corners, classify, pose, track), in the ASan + UBSan build (a subprocess with libasan preloaded): no report
    (they abort), and the twin's HMI bytes and counters."""
    import os
    import pickle
    import subprocess
    import sys

    bad = pipeline.corrupt_pixels(pipeline.plate_candidates_only(rec, 40), 5)
    chunks, times = pipeline.link_frames(bad), [f.time_ms for f in bad.frames]
    cfg = _config(rec)
    want = pipeline.run_twin(chunks, times, cfg)
    inp, out = tmp_path / "in.pkl", tmp_path / "out.pkl"
    inp.write_bytes(pickle.dumps((chunks, times, cfg.to_bytes())))
    asan = subprocess.run(["gcc", "-print-file-name=libasan.so"], capture_output=True, text=True).stdout.strip()
    env = {**os.environ, "LD_PRELOAD": asan, "ASAN_OPTIONS": "detect_leaks=0:abort_on_error=1",
           "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1"}
    r = subprocess.run([sys.executable, "-m", "sim.fw.pipeline", "--san", str(inp), str(out)], env=env,
                       capture_output=True, text=True, timeout=300, check=False)
    assert r.returncode == 0, r.stderr[-3000:]
    hmi, counters = pickle.loads(out.read_bytes())
    assert hmi == want.hmi, pipeline.first_hmi_diff(hmi, want.hmi)
    assert counters == want.counters
    assert counters["corners_ok"] < sum(len(f.rois) for f in bad.frames)  # some ROIs were spoilt


def test_pipeline_figures_are_finite(figures: dict[str, Any]) -> None:
    assert figures["max_ttc_diff_s"] is not None and math.isfinite(figures["max_ttc_diff_s"])
    assert figures["max_ttc_diff_s"] <= 0.1  # 0.053 s with rank integrated (0.29 s before: non-plate measurements)

"""The whole-chain co-simulation (sim/cosim, platefcw cosim): a short scenario rendered at 640x480 through the
RTL (Verilator harness) and the firmware on QEMU netduinoplus2, its HMI bytes over a real pty to the HMI device
emulator; and the same through the HLS model and the host build. Checked against the golden-only run (golden's
FPGA side -> the same link packing -> golden's bit-true DSP twin) and golden's records frame by frame.

The scenario: the lvs scenario shortened (sim/fw/pipeline.short_spec) to a stopped car 27 m ahead at 10 m/s,
0.6 s, 19 frames: the collision warning comes at frame 15, so the stream carries an alarm change.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from golden.hmi.stream import FrameDecoder
from platefcw.cli import main
from sim.cosim.chain import ChainOptions, ChainResult, run_chain
from sim.cosim.report import build_summary, first_hmi_diff, write_report
from sim.fw import pipeline


def short() -> object:
    return pipeline.short_spec(duration_s=0.6, gap_m=27.0)


@pytest.fixture(scope="module")
def rtl_qemu(tmp_path_factory: pytest.TempPathFactory) -> tuple[ChainResult, dict, Path]:
    r = run_chain(short(), ChainOptions(fpga="rtl", dsp="qemu", progress=False, rtl_workers=1))
    out = tmp_path_factory.mktemp("cosim") / "lvs-short"
    return r, write_report([r], out), out


@pytest.fixture(scope="module")
def hls_host(tmp_path_factory: pytest.TempPathFactory) -> tuple[ChainResult, dict, Path]:
    r = run_chain(short(), ChainOptions(fpga="hls", dsp="host", progress=False))
    out = tmp_path_factory.mktemp("cosim") / "lvs-short"
    return r, write_report([r], out), out


def _check_chain(r: ChainResult, summary: dict, out: Path) -> None:
    spec = r.spec
    assert len(r.frames) == spec.frames == 19  # type: ignore[attr-defined]
    bad = [(f.number, f.records_diff or f.state_diff) for f in r.frames if not f.records_equal or f.state_diff]
    assert not bad, f"records differ from golden's: first {bad[0]}"
    assert r.golden_hmi, "the golden-only run sent no HMI bytes"
    assert [lv for _, lv in pipeline.onsets(r.golden.levels)] == [2]  # the stream holds the collision warning
    d = first_hmi_diff(r.device_rx, r.golden.hmi)
    assert d is None, f"HMI bytes at the device differ from the golden-only run's: {d}"
    # what the device read is the DSP's own output, whole frames, every one valid
    assert r.device_rx == r.dsp_hmi
    frames = FrameDecoder().feed(r.device_rx)
    assert frames and all(not hasattr(x, "kind") for x in frames)
    for name in ("summary.json", "summary.md", "cosim.png", "frames.csv", "latency.csv", "hmi_chain.bin",
                 "hmi_golden.bin", "device_log.jsonl", "golden/summary.json"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    on_disk = json.loads((out / "summary.json").read_text())
    assert list(on_disk)[:4] == ["scenario", "passed", "criteria", "warning_onsets"]
    alarm = {c["name"]: c for c in on_disk["criteria"]}["collision_warning_by_ttc_s"]
    golden = {c["name"]: c for c in on_disk["golden_only"]["criteria"]}["collision_warning_by_ttc_s"]
    assert alarm["passed"] == golden["passed"] and on_disk["golden_only"]["passed"] == alarm["passed"]
    assert on_disk["passed"] and summary["passed"]
    coll = [o for o in on_disk["warning_onsets"] if o["level"] == "COLLISION"]
    assert len(coll) == 1 and coll[0]["ttc_true_s"] >= spec.criteria.collision_warning_by_ttc_s  # type: ignore
    # the chain's alarm reaches the device no earlier than the golden-only stream's (it adds the latency)
    g_coll = [o for o in on_disk["golden_only"]["warning_onsets"] if o["level"] == "COLLISION"]
    assert coll[0]["time_s"] >= g_coll[0]["time_s"]


def test_rtl_qemu_chain_hmi_bytes_and_records_equal_golden(rtl_qemu: tuple[ChainResult, dict, Path]) -> None:
    r, summary, out = rtl_qemu
    _check_chain(r, summary, out)
    assert r.dsp_exit == 0
    # QEMU was stopped while the DSP stage waited for the RTL (SIGSTOP between frames) and still gave golden's bytes
    assert r.timing["dsp_paused_s"] > 0
    assert r.pty is not None and r.pty.startswith("/dev/")
    lat = summary["latency"]
    assert lat["complete"] and lat["frames"] == 19
    assert all(row["rtl_cycles"] > 0 and row["fw_instructions"] > 0 for row in
               (f.latency for f in r.frames))
    # a frame's FPGA latency is past the last pixel only: far below the frame's own pixel count
    assert max(row["rtl_cycles"] for row in (f.latency for f in r.frames)) < 640 * 480
    assert {c["name"]: c for c in summary["criteria"]}["latency_budget_ms"]["enforced"]


def test_hls_host_chain_hmi_bytes_and_records_equal_golden(hls_host: tuple[ChainResult, dict, Path]) -> None:
    r, summary, out = hls_host
    _check_chain(r, summary, out)
    assert not summary["latency"]["complete"]  # no cycle counts from the HLS model or the host build
    assert not {c["name"]: c for c in summary["criteria"]}["latency_budget_ms"]["enforced"]


def test_a_changed_hmi_byte_is_reported_with_its_offset_and_frame(hls_host: tuple[ChainResult, dict, Path]) -> None:
    r, _, _ = hls_host
    k = next(i for i, b in enumerate(r.golden.hmi) if b and i > 0)  # a later frame with HMI bytes
    offset = sum(len(b) for b in r.golden.hmi[:k]) + len(r.golden.hmi[k]) // 2
    bad = bytearray(r.device_rx)
    bad[offset] ^= 0x10
    d = first_hmi_diff(bytes(bad), r.golden.hmi)
    assert d is not None and d["offset"] == offset and d["frame"] == k
    assert d["chain"] == r.golden_hmi[offset] ^ 0x10 and d["golden"] == r.golden_hmi[offset]
    s = build_summary([replace(r, device_rx=bytes(bad))])
    c = {c["name"]: c for c in s["criteria"]}["hmi_equal_golden_only"]
    assert not c["passed"] and c["measured"] == offset and not s["passed"]
    # a missing tail is a difference too, at the first byte not received
    d = first_hmi_diff(r.device_rx[:-1], r.golden.hmi)
    assert d is not None and d["offset"] == len(r.golden_hmi) - 1 and d["chain"] is None


def test_cli_unknown_scenario_and_malformed_spec_give_clear_errors(tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cosim", "no-such-scenario", "--report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "unknown built-in scenario 'no-such-scenario'" in err and "lvs" in err
    spec = tmp_path / "bad.yaml"
    spec.write_text("name: bad\nduration_s: 2\nfps: 30\ncamera: narrow\nown: {speed_kmh: 50}\n"
                    "vehicles: [{gap_m: -3, plate: cn-blue}]\n")
    assert main(["cosim", str(spec), "--report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert str(spec) in err and "gap_m" in err
    spec.write_text("name: [unclosed\n")
    assert main(["cosim", str(spec), "--report", str(tmp_path)]) == 2
    assert "not valid YAML" in capsys.readouterr().err
    assert main(["cosim", str(tmp_path / "missing.yaml"), "--report", str(tmp_path)]) == 2
    assert "not found" in capsys.readouterr().err
    assert main(["cosim", "lvs", "--fpga", "hls", "--dsp", "host", "--fault", "bogus@1-2",
                 "--report", str(tmp_path)]) == 2
    assert "--fault 'bogus@1-2'" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["cosim", "lvs", "--fpga", "gpu"])
    assert e.value.code == 2
    assert not list(tmp_path.glob("*/summary.json"))  # nothing ran


# ------------------------------------------------------------------------------ the latency requirement


def _hmi(*msgs: tuple[object, int]) -> bytes:
    from golden.hmi.protocol import encode

    return b"".join(encode(m, seq) for m, seq in msgs)  # type: ignore[arg-type]


def test_latency_budget_judges_alarm_changes_only() -> None:
    """An alarm-state change over the budget fails the requirement; a frame without one (the start-up CONFIG
    burst, a repeat) over the budget is reported, with what it is, but does not fail it."""
    from golden.hmi.alarms import Profile, WarningLevel
    from golden.hmi.protocol import AlertState, Config, Heartbeat
    from sim.cosim.latency import BUDGET_S, TICKS_PER_INSN, HmiClassifier, budget, frame_row
    from sim.cosim.report import latency_criterion, latency_markdown

    none, coll = AlertState(WarningLevel.NONE), AlertState(WarningLevel.COLLISION, ttc_ms=2000)
    hb = _hmi((Heartbeat(100, 1), 5))
    bursts = [_hmi(*[(Config(Profile.PAPER), 0)] * 4, (Heartbeat(0, 1), 1), *[(none, 2)] * 4),  # start-up
              hb,  # a heartbeat
              hb + _hmi(*[(coll, 6)] * 4),  # NONE -> COLLISION, in 4 copies
              _hmi((coll, 7))]  # its repeat: no change
    cls = HmiClassifier()
    kinds = [cls.feed(b) for b in bursts]
    assert [k.alarm_change for k in kinds] == ["", "", "NONE->COLLISION", ""]
    assert kinds[0].what.startswith("start-up") and "CONFIG x4" in kinds[0].what
    assert kinds[2].onset_bytes == len(hb) + len(_hmi((coll, 6)))  # the end of the first copy
    assert kinds[3].what.startswith("alert repeat")

    def rows(fw_ms: list[float]) -> list[dict]:
        return [frame_row(i, i / 30, 15000, round(ms * 168e3 * TICKS_PER_INSN), len(b), 80.0, content=k)
                for i, (ms, b, k) in enumerate(zip(fw_ms, bursts, kinds, strict=True))]

    limit = BUDGET_S * 1e3
    # the start-up frame far over the budget, the alarm change within: passes, the worst frame is still shown
    ok = budget(rows([60.0, 5.0, 30.0, 50.0]), 80.0, "test")
    assert ok["within"] and ok["worst_frame"]["frame"] == 0 and ok["worst_frame"]["total_ms"] > limit
    assert ok["frames_over_budget"] == 2 and ok["frames_over_budget_list"] == [0, 3]
    assert [a["frame"] for a in ok["alarm_frames"]] == [2] and ok["worst_alarm_frame"]["frame"] == 2
    a = ok["worst_alarm_frame"]
    assert a["alarm_ms"] < a["total_ms"] < limit  # onset at the first copy, before the burst ends
    c = latency_criterion([ok])
    assert c.passed and c.measured == a["alarm_ms"] and c.detail["worst_frame_overall"]["frame"] == 0
    assert "1 frame(s) whose HMI output changes the alarm state" in ok["requirement"]
    md = "\n".join(latency_markdown(ok))
    assert "worst frame overall" in md and "start-up" in md and "not judged" in md and "alarm onset (worst)" in md
    # the alarm change itself over the budget: fails
    bad = budget(rows([5.0, 5.0, 42.0, 5.0]), 80.0, "test")
    assert bad["within"] is False and bad["worst_alarm_frame"]["alarm_ms"] > limit
    c = latency_criterion([bad])
    assert not c.passed and c.detail["over_budget_alarm_frames"] == [2]
    assert "**OVER** (fails)" in "\n".join(latency_markdown(bad))
    # no alarm change at all: nothing to judge, nothing fails
    quiet = budget(rows([60.0, 5.0, 30.0, 50.0])[:2], 80.0, "test")
    assert quiet["within"] and quiet["worst_alarm_frame"] is None and latency_criterion([quiet]).passed


def test_latency_row_dsp_queue_and_line_wait_add_up() -> None:
    from sim.cosim.latency import HmiContent, frame_row

    r = frame_row(3, 0.1, 8000, None, 25, 80.0, content=HmiContent("x", "NONE->PRELIMINARY", 25),
                  dsp_wait_s=0.004, line_wait_s=0.001)
    assert r["fpga_ms"] == 0.1 and r["dsp_wait_ms"] == 4.0 and r["line_wait_ms"] == 1.0
    assert abs(r["alarm_ms"] - (0.1 + 4.0 + 1.0 + 25 * 10 / 115.2)) < 1e-3 and r["alarm_ms"] == r["total_ms"]


# ------------------------------------------------------------------------------ several scenarios at a time

_TIMING_KEYS = {"timing", "elapsed_s", "pty", "files", "stage_s"}


def _stable(x: object) -> object:
    """A summary without its wall times, pty name and file paths."""
    if isinstance(x, dict):
        return {k: _stable(v) for k, v in x.items() if k not in _TIMING_KEYS}
    if isinstance(x, list):
        return [_stable(v) for v in x]
    return x


def test_parallel_run_equals_serial_run(tmp_path: Path) -> None:
    """Two short scenarios through platefcw cosim's runner, one after the other and side by side (one process
    each, HLS model + host build: cheap): the same summaries, HMI bytes, latency rows and device logs."""
    import csv
    import io

    from platefcw.cmd_cosim import run_scenarios

    far = pipeline.short_spec(duration_s=0.6, gap_m=60.0, speed_mps=5.0)  # no warning due
    specs = [replace(short(), name="pair-lead"),
             replace(far, name="pair-far", criteria=replace(far.criteria, collision_warning_by_ttc_s=None,
                                                            no_collision_warning=True))]
    opts = ChainOptions(fpga="hls", dsp="host", progress=False)

    def items(root: Path) -> list:
        return [(s, opts, root / s.name) for s in specs]

    serial = run_scenarios(items(tmp_path / "serial"), ("d", "d"), jobs=1, out=io.StringIO())
    text = io.StringIO()
    parallel = run_scenarios(items(tmp_path / "parallel"), ("d", "d"), jobs=2, progress=True, out=text)
    assert [s["scenario"] for s in parallel] == ["pair-lead", "pair-far"]  # the order given, not of completion
    assert _stable(parallel) == _stable(serial)
    for s in specs:
        a, b = tmp_path / "serial" / s.name, tmp_path / "parallel" / s.name
        for name in ("hmi_chain.bin", "hmi_golden.bin", "latency.csv", "device_log.jsonl"):
            assert (a / name).read_bytes() == (b / name).read_bytes(), f"{s.name}/{name}"
        wall = {"render_s", "fpga_s", "dsp_s", "relay_s"}
        fa, fb = (list(csv.DictReader(open(d / "frames.csv"))) for d in (a, b))
        assert [{k: v for k, v in r.items() if k not in wall} for r in fa] == \
               [{k: v for k, v in r.items() if k not in wall} for r in fb]
    log = text.getvalue()  # not a terminal: prefixed lines per scenario, then each one's result line
    for s in specs:
        assert f"[{s.name}] started" in log and f"[{s.name}] passed" in log
    assert serial[0]["passed"] and serial[1]["passed"]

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

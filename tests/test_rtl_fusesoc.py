"""The FuseSoC core file rtl/platefcw_pl.core: its structure (filesets point at real files, the RTL fileset is
exactly rtl/pl_*.v, the lint/sim/synth targets exist), FuseSoC itself parses it (core-info), and its `sim`
target (Icarus, rtl/boards/ulx3s/tb_ulx3s.v) sends golden's messages over the simulated serial line."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from golden.locate.pipeline import LocatorState, records_bytes
from golden.locate.records import StreamError
from sim.boards.listen import MessageSplitter
from sim.boards.tpg import SIM, render_frame

REPO = Path(__file__).resolve().parents[1]
RTL = REPO / "rtl"
CORE = RTL / "platefcw_pl.core"
VLNV = "platefcw:fpga:pl"


def _fusesoc() -> list[str] | None:
    exe = Path(sys.executable).parent / "fusesoc"
    if exe.exists():
        return [str(exe)]
    return [shutil.which("fusesoc")] if shutil.which("fusesoc") else None


def _files(fileset: dict) -> list[str]:
    return [next(iter(f)) if isinstance(f, dict) else f for f in fileset["files"]]


def test_core_file_structure() -> None:
    text = CORE.read_text()
    assert text.startswith("CAPI=2:")
    core = yaml.safe_load(text)
    assert core["name"].startswith(VLNV + ":")
    for name, fs in core["filesets"].items():
        for f in _files(fs):
            assert (RTL / f).is_file(), f"fileset {name}: {f} does not exist"
    rtl = _files(core["filesets"]["rtl"])
    want = sorted(p.name for p in RTL.glob("pl_*.v"))
    assert sorted(f for f in rtl if f.endswith(".v")) == want, (
        "rtl/platefcw_pl.core's rtl fileset must list exactly rtl/pl_*.v; add or remove the files that differ")
    assert "pl_params.vh" in rtl
    targets = core["targets"]
    assert targets["lint"]["default_tool"] == "verilator"
    assert targets["lint"]["tools"]["verilator"]["mode"] == "lint-only"
    assert targets["sim"]["default_tool"] == "icarus" and targets["sim"]["toplevel"] == "tb_ulx3s"
    assert targets["synth"]["default_tool"] == "trellis" and targets["synth"]["toplevel"] == "ulx3s_top"
    assert "board_ulx3s_pins" in targets["synth"]["filesets"]
    assert "--25k" in targets["synth"]["tools"]["trellis"]["nextpnr_options"]
    assert targets["synth_core"]["toplevel"] == "synth_top"


def test_bench_uses_the_sim_pattern() -> None:
    tb = (RTL / "boards" / "ulx3s" / "tb_ulx3s.v").read_text()
    got = {k: int(v) for k, v in re.findall(r"\.(\w+)\((\d+)\)", tb)}
    want = SIM.verilog_parameters()
    assert {k: got[k] for k in want} == want


def test_fusesoc_parses_the_core() -> None:
    exe = _fusesoc()
    if exe is None:
        pytest.fail("fusesoc not installed (it is in the dev extra)")
    res = subprocess.run([*exe, "--cores-root", str(RTL), "core-info", VLNV], capture_output=True, text=True,
                         cwd=REPO, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
    for t in ("lint", "sim", "synth", "synth_core"):
        assert re.search(rf"^{t}\s*:", res.stdout, re.M), res.stdout


@pytest.mark.slow
def test_fusesoc_sim_target(tmp_path: Path) -> None:
    exe = _fusesoc()
    if exe is None or not shutil.which("iverilog"):
        pytest.fail("fusesoc or iverilog not installed")
    res = subprocess.run([*exe, "--cores-root", str(RTL), "run", "--build-root", str(tmp_path), "--target", "sim",
                          VLNV], capture_output=True, text=True, cwd=REPO, timeout=300)
    assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]
    assert "tb_ulx3s: 2 messages" in res.stdout, res.stdout[-2000:]
    hexfile = next(tmp_path.rglob("uart_bytes.hex"))
    data = bytes(int(t, 16) for t in hexfile.read_text().split())
    msgs = [(m, r) for m, r in MessageSplitter().feed(data)]
    assert all(not isinstance(r, StreamError) for _, r in msgs)
    state, want = LocatorState(), []
    for k in range(2):
        m, state = records_bytes(render_frame(SIM, k), None, state)
        want.append(m)
    assert [m for m, _ in msgs] == want


@pytest.mark.slow
def test_fusesoc_lint_target(tmp_path: Path) -> None:
    exe = _fusesoc()
    if exe is None:
        pytest.fail("fusesoc not installed")
    from sim.rtl.engine import verilator_env

    res = subprocess.run([*exe, "--cores-root", str(RTL), "run", "--build-root", str(tmp_path), "--target", "lint",
                          VLNV], capture_output=True, text=True, cwd=REPO, timeout=300, env=verilator_env())
    assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]

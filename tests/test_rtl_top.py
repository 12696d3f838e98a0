"""RTL top (rtl/pl_top_axil.v: pl_top with its registers on AXI4-Lite) through cocotb and cocotbext-axi on
Icarus and Verilator, MAX_WIDTH = 64, MAX_HEIGHT = 128: small frames byte-identical with golden under the
idle x backpressure matrix, malformed input, reset mid-frame and mid-message, the label-table overflow, the
frame monitor's registers after rendered and aborted frames (sim/rtl/tb_top.py), and the register map over
AXI4-Lite with stalls on every channel (sim/rtl/tb_axil.py)."""

from __future__ import annotations

import shutil

import pytest

from sim.rtl.cocotb_run import run_benches

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("sim", ["icarus", "verilator"])
def test_rtl_top(sim: str) -> None:
    if sim == "icarus" and not shutil.which("iverilog"):
        pytest.fail("iverilog not installed")
    passed = run_benches(sim, "pl_top_axil", ["sim.rtl.tb_top", "sim.rtl.tb_axil"], "top",
                         parameters={"MAX_WIDTH": 64, "MAX_HEIGHT": 128})
    assert {p.split(".")[2] for p in passed} == {"tb_top", "tb_axil"}

"""Each stage module of rtl/ against its golden stage (golden/locate/*), byte-identical on small random
frames (the frame monitor: its status against golden/locate/frame_monitor.py), through cocotb
(sim/rtl/tb_<stage>.py) on Icarus and Verilator. The modules sit side by side in one wrapper
(sim/rtl/pl_stages_tb.v) so each simulator builds once."""

from __future__ import annotations

import shutil

import pytest

from sim.rtl.cocotb_run import run_benches
from sim.rtl.stage_bench import WRAPPER

pytestmark = pytest.mark.slow

BENCHES = ["grey", "colour", "edges", "binarise", "morph", "candidate", "components", "records", "monitor"]


@pytest.mark.parametrize("sim", ["icarus", "verilator"])
def test_rtl_modules(sim: str) -> None:
    if sim == "icarus" and not shutil.which("iverilog"):
        pytest.fail("iverilog not installed")
    passed = run_benches(sim, "pl_stages_tb", [f"sim.rtl.tb_{b}" for b in BENCHES], "stages",
                         extra_sources=[WRAPPER])
    assert {p.split(".")[2] for p in passed} == {f"tb_{b}" for b in BENCHES}

"""The Verilog of rtl/ is clean: `verilator --lint-only -Wall` gives no warning with every module as the top
(waivers only in rtl/verilator.vlt, each with its reason), and Icarus 11 compiles every file as Verilog-2005
with -Wall and says nothing. Every file declares `default_nettype none`."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from sim.rtl.engine import RTL, rtl_sources, verilator_env
from sim.rtl.stage_bench import WRAPPER

SOURCES = rtl_sources()
MODULES = sorted({m for f in SOURCES for m in re.findall(r"^module\s+(\w+)", f.read_text(), re.M)})


def _lint_warnings(*args: str) -> list[str]:
    cmd = ["verilator", "--lint-only", "-Wall", f"-I{RTL}", str(RTL / "verilator.vlt"), *map(str, SOURCES), *args]
    r = subprocess.run(cmd, env=verilator_env(), capture_output=True, text=True)
    warnings = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.startswith("%")]
    return warnings or ([] if r.returncode == 0 else [f"verilator exited {r.returncode}"])


def test_verilator_lint_wall_of_the_whole_tree_has_no_warning() -> None:
    # no --top-module: a module nothing instantiates would be a second top (MULTITOP), which fails too
    assert _lint_warnings() == []


@pytest.mark.parametrize("top", MODULES)
def test_verilator_lint_wall_of_each_module_as_top_has_no_warning(top: str) -> None:
    # a module as top is linted with its own default parameters, as the per-module benches use it
    assert _lint_warnings("--top-module", top) == []


def test_every_waiver_says_why() -> None:
    lines = (RTL / "verilator.vlt").read_text().splitlines()
    for i, ln in enumerate(lines):
        if ln.startswith("lint_off"):
            above = [x for x in lines[:i] if not x.startswith("lint_off")]
            assert above and above[-1].startswith("//"), f"waiver without a reason: {ln}"


def test_the_stage_bench_wrapper_lints_clean_too() -> None:
    # a width slip in the wrapper would hide a stage's bits from its bench
    assert _lint_warnings(str(WRAPPER), "--top-module", "pl_stages_tb") == []


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_icarus_compiles_each_file_as_verilog_2005(path: Path, tmp_path: Path) -> None:
    # -y: the file's own submodules come from rtl/, so each file is elaborated with what it instantiates
    r = subprocess.run(["iverilog", "-g2005", "-Wall", "-y", str(RTL), f"-I{RTL}", "-o", str(tmp_path / "a.vvp"),
                        str(path)], capture_output=True, text=True)
    assert r.returncode == 0 and not (r.stdout + r.stderr).strip(), r.stdout + r.stderr


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_every_file_declares_default_nettype_none(path: Path) -> None:
    text = path.read_text()
    first_module = text.index("\nmodule ")
    assert "`default_nettype none" in text[:first_module], "implicit nets must be an error"

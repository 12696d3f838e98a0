"""The co-simulation's latency budget, per frame: last pixel of the frame -> alarm at the HMI.

  FPGA      last pixel in -> last record byte out, in RTL cycles from the Verilator harness (stats.txt
            `latency`), at the synthesised ECP5 clock (build/synth/synth.json, target ecp5, fmax_mhz) or, when
            synthesis gave none, the 75 MHz requirement (the source is reported).
  firmware  FRAME_ACK.cycles under QEMU -icount shift=0: SysTick at 168 MHz with 1 ns of virtual time per
            instruction counts 0.168 a instruction (sim/fw/bench.py), so instructions = cycles / 0.168; the
            time is instructions at 168 MHz with one instruction a cycle (a floor for the real Cortex-M4F).
  serial    the frame's HMI bytes at 115200 baud, 8N1 (10 bits a byte).

Requirement (issue 8): the worst frame's sum under one frame period at 30 frames/s plus 10 ms.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from sim.cosim.serial_link import BAUD, BITS_PER_BYTE

REPO = Path(__file__).resolve().parents[2]
SYNTH_JSON = REPO / "build" / "synth" / "synth.json"
FPGA_REQUIRED_MHZ = 75.0
FW_MHZ = 168.0
TICKS_PER_INSN = 0.168  # SysTick cycles per instruction under -icount shift=0 (sim/fw/bench.py)
FPS_REQUIRED = 30.0
MARGIN_S = 0.010
BUDGET_S = 1.0 / FPS_REQUIRED + MARGIN_S


def fpga_clock(path: Path = SYNTH_JSON) -> tuple[float, str]:
    """(MHz, where it comes from): the ECP5 target's achieved Fmax if synthesis reported one, else the
    requirement."""
    try:
        t = json.loads(path.read_text())["targets"]["ecp5"]
        f = t.get("fmax_mhz")
        if f:
            return float(f), f"synthesised ECP5 Fmax ({path.relative_to(REPO)}: {t.get('device')}, {t.get('frame')})"
        why = t.get("status", "no fmax_mhz")
    except (OSError, KeyError, ValueError, TypeError) as e:
        why = f"{path.name} not usable ({type(e).__name__})" if path.exists() else f"no {path.relative_to(REPO)}"
    return FPGA_REQUIRED_MHZ, f"the {FPGA_REQUIRED_MHZ:g} MHz requirement (synthesis: {why})"


def frame_row(number: int, t_s: float, rtl_cycles: int | None, fw_ticks: int | None, hmi_bytes: int,
              fpga_mhz: float, baud: int = BAUD) -> dict[str, Any]:
    """One frame's row; None where the chain has no count (HLS model: no cycles; host build: no instructions)."""
    fpga_ms = None if rtl_cycles is None else rtl_cycles / (fpga_mhz * 1e3)
    insns = None if fw_ticks is None else round(fw_ticks / TICKS_PER_INSN)
    fw_ms = None if insns is None else insns / (FW_MHZ * 1e3)
    serial_ms = hmi_bytes * BITS_PER_BYTE / baud * 1e3
    total = sum(x for x in (fpga_ms, fw_ms, serial_ms) if x is not None)
    return {"frame": number, "t_s": round(t_s, 4), "rtl_cycles": rtl_cycles,
            "fpga_ms": None if fpga_ms is None else round(fpga_ms, 4), "fw_instructions": insns,
            "fw_ms": None if fw_ms is None else round(fw_ms, 4), "hmi_bytes": hmi_bytes,
            "serial_ms": round(serial_ms, 4), "total_ms": round(total, 4)}


def budget(rows: list[dict[str, Any]], fpga_mhz: float, clock_source: str) -> dict[str, Any]:
    """The table's summary: the worst frame by total and by each part, against BUDGET_S."""
    worst = max(rows, key=lambda r: r["total_ms"], default=None)

    def mx(key: str) -> float | None:
        v = [r[key] for r in rows if r[key] is not None]
        return max(v) if v else None

    complete = bool(rows) and all(r["fpga_ms"] is not None and r["fw_ms"] is not None for r in rows)
    return {"budget_ms": round(BUDGET_S * 1e3, 3),
            "requirement": f"last pixel -> alarm under one frame period at {FPS_REQUIRED:g} frames/s + "
                           f"{MARGIN_S * 1e3:g} ms",
            "fpga_clock_mhz": fpga_mhz, "fpga_clock_source": clock_source,
            "fw_clock": f"{FW_MHZ:g} MHz, 1 instruction = 1 cycle (QEMU -icount shift=0 instruction count)",
            "serial": f"{BAUD} baud 8N1, {BITS_PER_BYTE} bits a byte",
            "complete": complete, "worst_frame": worst,
            "max_fpga_ms": mx("fpga_ms"), "max_fw_ms": mx("fw_ms"), "max_serial_ms": mx("serial_ms"),
            "max_fw_instructions": mx("fw_instructions"), "max_rtl_cycles": mx("rtl_cycles"),
            "within": None if worst is None else worst["total_ms"] <= BUDGET_S * 1e3,
            "frames": len(rows)}

"""The co-simulation's latency budget, per frame: last pixel of the frame -> alarm at the HMI.

  FPGA      last pixel in -> last record byte out, in RTL cycles from the Verilator harness (stats.txt
            `latency`), at the synthesised ECP5 clock (build/synth/synth.json, target ecp5, fmax_mhz) or, when
            synthesis gave none, the 75 MHz requirement (the source is reported).
  DSP wait  the firmware is one core: a frame's records wait while it is still on the frames before (only when
            the firmware takes longer than a frame period; 0 otherwise).
  firmware  FRAME_ACK.cycles under QEMU -icount shift=0: SysTick at 168 MHz with 1 ns of virtual time per
            instruction counts 0.168 a instruction (sim/fw/bench.py), so instructions = cycles / 0.168; the
            time is instructions at 168 MHz with one instruction a cycle (a floor for the real Cortex-M4F).
  line wait the serial line still busy with earlier bytes (0 unless bursts overlap).
  serial    the frame's HMI bytes at 115200 baud, 8N1 (10 bits a byte).

Requirement (issue 8): last pixel -> alarm onset under one frame period at 30 frames/s plus 10 ms. It is judged
on the frames whose HMI output carries an alarm-state change: an ALERT_STATE whose state (level, voice, flash,
tone, flags: AlertState.state_key, what the DSP sends at once, in HMI_ALERT_COPIES copies) differs from the one
before (before the first: the device's power-up NONE). The onset is the end of the first copy of the changed
ALERT_STATE at the device (the device acts on the first copy; docs/hmi-protocol.md), so the serial part of
alarm_ms counts the frame's bytes up to it. Every frame's whole burst (total_ms) is shown too; the worst frame
overall is reported with what its bytes are (e.g. the stream's start-up CONFIG burst), not judged.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from golden.hmi.alarms import WarningLevel
from golden.hmi.protocol import DELIM, AlertState, Config, Fault, FrameError, MsgType, decode_content
from sim.cosim.serial_link import BAUD, BITS_PER_BYTE

REPO = Path(__file__).resolve().parents[2]
SYNTH_JSON = REPO / "build" / "synth" / "synth.json"
FPGA_REQUIRED_MHZ = 75.0
FW_MHZ = 168.0
TICKS_PER_INSN = 0.168  # SysTick cycles per instruction under -icount shift=0 (sim/fw/bench.py)
FPS_REQUIRED = 30.0
MARGIN_S = 0.010
BUDGET_S = 1.0 / FPS_REQUIRED + MARGIN_S
POWER_UP_KEY = AlertState(WarningLevel.NONE).state_key()  # what the device shows before any ALERT_STATE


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


# ------------------------------------------------------------------------------------- what a burst is

@dataclass(frozen=True)
class HmiContent:
    """One frame's HMI bytes, decoded: what they are and whether they change the alarm state."""

    what: str  # e.g. "alarm change NONE->COLLISION: HEARTBEAT, ALERT_STATE COLLISION x4"
    alarm_change: str  # "" or "NONE->COLLISION" (a prompt/flag change at the same level: "COLLISION (prompt)")
    onset_bytes: int | None  # bytes of the burst up to the end of the first copy of the changed ALERT_STATE


def _label(msg: Any) -> str:
    if isinstance(msg, AlertState):
        return f"ALERT_STATE {msg.level.name}"
    if isinstance(msg, Fault):
        return f"FAULT {msg.code.name} {'on' if msg.active else 'off'}"
    if isinstance(msg, Config):
        return "CONFIG"
    return msg.TYPE.name


class HmiClassifier:
    """The DSP's HMI stream (as sent, before any serial fault), one frame's bytes at a time, in order. Keeps the
    last ALERT_STATE's state so a change is told from a repeat, and any frame split across two bursts."""

    def __init__(self) -> None:
        self.key = POWER_UP_KEY
        self.level = WarningLevel.NONE
        self.pending = bytearray()  # bytes after the last delimiter

    def feed(self, data: bytes) -> HmiContent:
        labels: list[tuple[str, int | None]] = []  # (label, seq) in order
        change, onset = "", None
        kinds: set[MsgType] = set()
        i = 0
        while i < len(data):
            j = data.find(DELIM, i)
            if j < 0:
                self.pending += data[i:]
                break
            content = bytes(self.pending) + data[i:j]
            self.pending.clear()
            i = j + 1
            if not content:
                continue
            try:
                fr = decode_content(content)
            except FrameError:
                labels.append(("invalid frame", None))
                continue
            kinds.add(fr.type)
            labels.append((_label(fr.msg), fr.seq))
            if isinstance(fr.msg, AlertState):
                key = fr.msg.state_key()
                if key != self.key:
                    if not change:
                        lv = fr.msg.level
                        change = f"{self.level.name}->{lv.name}" if lv != self.level else f"{lv.name} (prompt)"
                        onset = j + 1
                    self.key, self.level = key, fr.msg.level
        return HmiContent(_describe(labels, change, kinds), change, onset)


def _describe(labels: list[tuple[str, int | None]], change: str, kinds: set[MsgType]) -> str:
    if not labels:
        return "no HMI bytes"
    runs: list[list[Any]] = []
    for lab, seq in labels:  # copies (same message, same seq) back to back: one entry "x4"
        if runs and runs[-1][0] == lab and runs[-1][1] == seq and seq is not None:
            runs[-1][2] += 1
        else:
            runs.append([lab, seq, 1])
    body = ", ".join(lab if n == 1 else f"{lab} x{n}" for lab, _, n in runs)
    if change:
        kind = f"alarm change {change}"
    elif MsgType.CONFIG in kinds:
        kind = "start-up (CONFIG and the initial state; no alarm change)"
    elif MsgType.FAULT in kinds:
        kind = "fault change (no alarm change)"
    elif MsgType.ALERT_STATE in kinds:
        kind = "alert repeat (no alarm change)"
    else:
        kind = "heartbeat"
    return f"{kind}: {body}"


# ------------------------------------------------------------------------------------------ the rows

def frame_row(number: int, t_s: float, rtl_cycles: int | None, fw_ticks: int | None, hmi_bytes: int,
              fpga_mhz: float, baud: int = BAUD, *, content: HmiContent | None = None, dsp_wait_s: float = 0.0,
              line_wait_s: float = 0.0) -> dict[str, Any]:
    """One frame's row; None where the chain has no count (HLS model: no cycles; host build: no instructions).
    total_ms: last pixel -> the frame's last HMI byte at the device; alarm_ms (frames with an alarm change
    only): last pixel -> the end of the first copy of the changed ALERT_STATE (the onset)."""
    fpga_ms = None if rtl_cycles is None else rtl_cycles / (fpga_mhz * 1e3)
    insns = None if fw_ticks is None else round(fw_ticks / TICKS_PER_INSN)
    fw_ms = None if insns is None else insns / (FW_MHZ * 1e3)
    byte_ms = BITS_PER_BYTE / baud * 1e3
    serial_ms = hmi_bytes * byte_ms
    before = sum(x for x in (fpga_ms, fw_ms) if x is not None) + (dsp_wait_s + line_wait_s) * 1e3
    total = before + serial_ms
    c = content or HmiContent("no HMI bytes" if not hmi_bytes else "", "", None)
    alarm_serial = None if not c.alarm_change or c.onset_bytes is None else c.onset_bytes * byte_ms
    return {"frame": number, "t_s": round(t_s, 4), "rtl_cycles": rtl_cycles,
            "fpga_ms": None if fpga_ms is None else round(fpga_ms, 4), "dsp_wait_ms": round(dsp_wait_s * 1e3, 4),
            "fw_instructions": insns, "fw_ms": None if fw_ms is None else round(fw_ms, 4),
            "line_wait_ms": round(line_wait_s * 1e3, 4), "hmi_bytes": hmi_bytes, "serial_ms": round(serial_ms, 4),
            "total_ms": round(total, 4), "alarm_change": c.alarm_change,
            "alarm_serial_ms": None if alarm_serial is None else round(alarm_serial, 4),
            "alarm_ms": None if alarm_serial is None else round(before + alarm_serial, 4), "what": c.what}


def requirement_text(n_alarm: int) -> str:
    return (f"alarm onset: last pixel -> first copy of each ALERT_STATE change at the HMI device, under one frame "
            f"period at {FPS_REQUIRED:g} frames/s + {MARGIN_S * 1e3:g} ms ({BUDGET_S * 1e3:.3f} ms); covers the "
            f"{n_alarm} frame(s) whose HMI output changes the alarm state; every other frame is shown, not judged")


def budget(rows: list[dict[str, Any]], fpga_mhz: float, clock_source: str) -> dict[str, Any]:
    """The table's summary: the requirement on the alarm-change frames (the worst of them by alarm_ms), and the
    worst frame overall by total_ms with what it is, against BUDGET_S."""
    limit = BUDGET_S * 1e3
    alarm = [r for r in rows if r.get("alarm_change") and r.get("alarm_ms") is not None]
    worst = max(rows, key=lambda r: r["total_ms"], default=None)
    worst_alarm = max(alarm, key=lambda r: r["alarm_ms"], default=None)

    def mx(key: str, among: Iterable[dict[str, Any]] = rows) -> float | None:
        v = [r[key] for r in among if r.get(key) is not None]
        return max(v) if v else None

    over = [r for r in rows if r["total_ms"] > limit]
    complete = bool(rows) and all(r["fpga_ms"] is not None and r["fw_ms"] is not None for r in rows)
    return {"budget_ms": round(limit, 3),
            "requirement": requirement_text(len(alarm)), "covers": "frames with an alarm-state change",
            "fpga_clock_mhz": fpga_mhz, "fpga_clock_source": clock_source,
            "fw_clock": f"{FW_MHZ:g} MHz, 1 instruction = 1 cycle (QEMU -icount shift=0 instruction count)",
            "serial": f"{BAUD} baud 8N1, {BITS_PER_BYTE} bits a byte",
            "complete": complete,
            "alarm_frames": [{**r, "within": r["alarm_ms"] <= limit} for r in alarm],
            "worst_alarm_frame": worst_alarm,
            "within": None if not rows else all(r["alarm_ms"] <= limit for r in alarm),
            "worst_frame": worst,
            "worst_frame_within": None if worst is None else worst["total_ms"] <= limit,
            "frames_over_budget": len(over), "frames_over_budget_list": [r["frame"] for r in over][:50],
            "max_fpga_ms": mx("fpga_ms"), "max_fw_ms": mx("fw_ms"), "max_serial_ms": mx("serial_ms"),
            "max_dsp_wait_ms": mx("dsp_wait_ms"), "max_line_wait_ms": mx("line_wait_ms"),
            "max_fw_instructions": mx("fw_instructions"), "max_rtl_cycles": mx("rtl_cycles"),
            "frames": len(rows)}

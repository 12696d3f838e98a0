"""Where the firmware's instructions go on the Cortex-M4F: the bench's link stream (sim/fw/bench.py: 24
one-candidate frames, then 18 four-candidate frames) through the target in QEMU with `-singlestep -d
exec,nochain`, so every logged TB is one guest instruction; the log's program counters are folded per function
(the ELF's symbol table) over the frames asked for.

A frame's window runs from one entry of pfcw_app_process_frame to the next: that frame's pipeline plus the next
frame's link parsing, so the link bytes are counted once a frame on average. The port (the idle
main loop and the USART transport: the receive interrupt and ring) is shown apart and left out of the
per-frame figures.

    python -m sim.fw.profile                       # frames 30-41 (four candidates), top 40 functions
    python -m sim.fw.profile --frames 10-23 --top 60 --json build/bench/fw-profile.json

The trace is large (about 40 bytes per instruction, ~1.5 GB for the whole stream); it is written under
--workdir and deleted afterwards unless --keep.
"""

from __future__ import annotations

import argparse
import bisect
import collections
import dataclasses
import json
import subprocess
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

from sim.fw import bench, pipeline
from sim.fw import qemu as Q

REPO = Path(__file__).resolve().parents[2]
# the port: the idle main loop and the USART transport (the link's receive interrupt and ring: a stand-in for
# the board's FPGA link, which would not cost ~28 instructions a byte), not the DSP's per-frame work
PORT = {"main", "pfcw_port_clock_init", "pfcw_usart1_handler", "pfcw_rx_take", "pfcw_rx_wait", "pfcw_rx_irq",
        "pfcw_port_ms", "pfcw_usart_write", "pfcw_port_cycles", "pfcw_systick_handler"}


def symbols(elf: Path) -> list[tuple[int, int, str]]:
    """The ELF's functions as (address, size, name), sorted by address (the Thumb bit cleared)."""
    out = subprocess.run(["arm-none-eabi-nm", "-S", "--defined-only", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    syms = []
    for line in out.splitlines():
        p = line.split()
        if len(p) == 4 and p[2] in "tTwW":
            syms.append((int(p[0], 16) & ~1, int(p[1], 16), p[3]))
    syms.sort()
    return syms


@dataclasses.dataclass
class Folded:
    """What fold_pcs counts over the frames asked for (totals, not per frame)."""

    frames: int
    exclusive: collections.Counter[str]  # instructions inside each function
    calls: collections.Counter[str]  # executions of its first instruction (a loop back to it would count too)
    inclusive: collections.Counter[str]  # instructions while it is on the call stack, its callees included


def fold_pcs(pcs: Iterable[int], syms: list[tuple[int, int, str]], first: int, last: int,
             frame_entry: str = "pfcw_app_process_frame") -> Folded:
    """Fold program counters per function over the window from entry `first` of frame_entry to entry
    `last + 1`; syms: (address, size, name) sorted by address.

    The call stack is rebuilt from program counters alone: reaching a function's first instruction from
    elsewhere is a call (a tail call too: it is popped with its caller); landing inside a function below the
    top is a return (or the end of an interrupt) to it. The port's instructions (an interrupt's transport) are
    not added to the inclusive count of the functions they interrupted."""
    starts = [a for a, _, _ in syms]
    entry = next(a for a, _, n in syms if n == frame_entry)
    names: dict[int, str] = {}

    def name(pc: int) -> str:
        n = names.get(pc)
        if n is None:
            i = bisect.bisect_right(starts, pc) - 1
            n = syms[i][2] if i >= 0 and pc < syms[i][0] + syms[i][1] else f"0x{pc:08x}"
            names[pc] = n
        return n

    entries = set(starts)
    counts: collections.Counter[int] = collections.Counter()
    inclusive: collections.Counter[str] = collections.Counter()
    stack: list[str] = []
    frame = -1
    for pc in pcs:
        if pc == entry:
            frame += 1
            if frame > last:
                break
        fn = name(pc)
        if not stack or fn != stack[-1]:
            if pc in entries or fn not in stack:
                stack.append(fn)
            else:
                while stack[-1] != fn:
                    stack.pop()
        if first <= frame <= last:
            counts[pc] += 1
            if fn in PORT:
                continue
            for g in set(stack):
                inclusive[g] += 1
    exclusive: collections.Counter[str] = collections.Counter()
    for pc, n in counts.items():
        exclusive[name(pc)] += n
    calls: collections.Counter[str] = collections.Counter({nm: counts[a] for a, _, nm in syms if a in counts})
    return Folded(last - first + 1, exclusive, calls, inclusive)


def log_pcs(log: Path) -> Iterator[int]:
    """The guest program counter of every `Trace` line of a QEMU `-d exec` log."""
    with open(log, "rb") as f:
        for line in f:
            if line.startswith(b"Trace"):
                yield int(line.split(b"/", 2)[1], 16)


def trace(elf: Path, log: Path) -> None:
    r, _spec = bench.bench_recording()
    chunks, seq = [], 0
    for fr in r.frames:
        c, seq = pipeline.pack_frame(fr, seq, tick=True)
        chunks.append(c)
    popen = Q.subprocess.Popen

    def traced(cmd: list[str], *a: Any, **k: Any) -> Any:
        return popen([*cmd, "-singlestep", "-d", "exec,nochain", "-D", str(log)], *a, **k)

    Q.subprocess.Popen = traced  # type: ignore[assignment]
    try:
        with Q.QemuFirmware(elf, icount=True, build=False, timeout_s=1800.0) as q:
            q.wait_ready(120.0)
            q.send_frames(chunks, window=1)
            q.stop(seq)
    finally:
        Q.subprocess.Popen = popen  # type: ignore[assignment]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None,
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--frames", default="30-41", help="first-last frame of the bench stream (default 30-41)")
    ap.add_argument("--top", type=int, default=40, help="functions to list")
    ap.add_argument("--json", help="also write the whole table here")
    ap.add_argument("--workdir", default=str(REPO / "build" / "fw" / "profile"))
    ap.add_argument("--keep", action="store_true", help="keep the trace")
    a = ap.parse_args(argv)
    lo, hi = (int(x) for x in a.frames.split("-"))
    work = Path(a.workdir)
    r, spec = bench.bench_recording()
    elf = pipeline.build_preset_target(pipeline.spec_config(spec), work / "elf")
    log = work / "trace.log"
    print(f"tracing {elf} (every instruction; a few minutes)", file=sys.stderr)
    trace(elf, log)
    fo = fold_pcs(log_pcs(log), symbols(elf), lo, hi)
    per_fn, n, calls, inclusive = fo.exclusive, fo.frames, fo.calls, fo.inclusive
    if not a.keep:
        log.unlink()
    idle = sum(v for k, v in per_fn.items() if k in PORT)
    work_fns = {k: v for k, v in per_fn.items() if k not in PORT}
    total = sum(work_fns.values())
    print(f"frames {lo}-{hi}: {total / n:,.0f} instructions a frame ({total / n / 168e3:.3f} ms at 168 MHz, CPI 1);"
          f" port (USART transport, idle loop) {idle / n:,.0f} a frame, not counted")
    stages = {k: v for k, v in inclusive.items() if k not in PORT}

    def row(k: str, v: int, extra: str = "") -> str:
        c = calls.get(k, 0) / n
        return f"{v / n:12,.0f} {100 * v / total:5.1f}% {c:8,.1f} {v / n / c if c else 0:9,.0f}{extra}  {k}"

    print(f"{'per frame':>12} {'share':>6} {'calls':>8} {'per call':>9} {'inclusive':>11}  function")
    for k, v in sorted(work_fns.items(), key=lambda kv: -kv[1])[:a.top]:
        print(row(k, v, f" {inclusive[k] / n:11,.0f}"))
    print("\nby inclusive instructions (callees included; the stages of the pipeline):")
    print(f"{'inclusive':>12} {'share':>6} {'calls':>8} {'per call':>9}  function")
    for k, v in sorted(stages.items(), key=lambda kv: -kv[1])[:a.top]:
        print(row(k, v))
    if a.json:
        Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        Path(a.json).write_text(json.dumps({"frames": [lo, hi], "per_frame_total": total / n,
                                            "per_frame": {k: v / n for k, v in work_fns.items()},
                                            "calls_per_frame": {k: calls.get(k, 0) / n for k in work_fns},
                                            "inclusive_per_frame": {k: v / n for k, v in stages.items()}},
                                           indent=2) + "\n")


if __name__ == "__main__":
    main()

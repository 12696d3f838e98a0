"""Bench for rtl/pl_frame_monitor.v against golden/locate/frame_monitor.py: on random frames (sizes down to 1 x 1,
black, white, the largest frame of the wrapper's MAX_WIDTH x MAX_HEIGHT) the latched status equals golden's
monitor() (mean luma, CRC-32 signature), with ce holes; an abort mid-frame latches golden's aborted status
(luma and signature 0); the status stays latched while the next frame runs; reset clears it.

In sim/rtl/pl_stages_tb.v the monitor takes `rgb` as it enters pl_grey and the grey as it leaves it, as in
pl_top."""

from __future__ import annotations

import cocotb
import numpy as np
from cocotb.triggers import ClockCycles, FallingEdge

from golden.locate.frame_monitor import ABORTED as V_ABORTED
from golden.locate.frame_monitor import ABORTED_FRAME, NONE, VideoStatus, monitor
from golden.locate.frame_monitor import MONITOR as V_MONITOR
from sim.rtl.stage_bench import StageBench, Tap
from sim.rtl.tb_grey import rgb24

MAX_W, MAX_H = 32, 64  # the wrapper's parameters
DIVIDE_CLOCKS = 12     # the 8-step divide and the latch need 9 clocks after the last grey; a margin


def status(dut) -> VideoStatus:
    """The latched registers as golden's VideoStatus (video = the link_video bits FRAME_END would carry)."""
    video = (V_MONITOR if int(dut.mon_valid.value) else 0) | (V_ABORTED if int(dut.mon_aborted.value) else 0)
    return VideoStatus(video, int(dut.mon_luma.value), int(dut.mon_signature.value))


async def run_frame(bench: StageBench, rgb: np.ndarray, idle: float = 0.2) -> None:
    """One whole frame through pl_grey and the monitor: until the grey of its last pixel is out, then one more
    flush step, in which the monitor takes that grey (a stage output is taken in a step with ce, as pl_top's
    flush gives it)."""
    h, w = rgb.shape[:2]
    tap = Tap(bench.dut, "grey", w, h)
    await bench.frame(w, h, bench.driver(rgb=rgb24(rgb)), [tap], idle=idle, max_flush=8)
    assert tap.full, "the grey stage did not give every pixel"
    bench.set(ce=1, in_inside=0, rgb=0)
    await FallingEdge(bench.dut.clk)
    bench.set(ce=0)


async def latched(bench: StageBench, frames_before: int, what: str) -> VideoStatus:
    """Wait for the next latch (mon_frames counts one more) and return the status."""
    dut = bench.dut
    for _ in range(DIVIDE_CLOCKS):
        if int(dut.mon_frames.value) == (frames_before + 1) & 0xFFFF:
            return status(dut)
        await FallingEdge(dut.clk)
    raise AssertionError(f"{what}: no status latched within {DIVIDE_CLOCKS} clocks of the last grey")


async def check_frame(bench: StageBench, rgb: np.ndarray, what: str, idle: float = 0.2) -> None:
    before = int(bench.dut.mon_frames.value)
    await run_frame(bench, rgb, idle)
    got = await latched(bench, before, what)
    assert got == monitor(rgb), f"{what}: rtl {got} golden {monitor(rgb)}"


@cocotb.test()
async def test_monitor_status_is_golden_on_random_frames(dut):
    bench = StageBench(dut, 11)
    await bench.reset()
    assert status(dut) == NONE and int(dut.mon_frames.value) == 0, "reset: no status yet"
    rng = np.random.default_rng(11)
    sizes = [(24, 16), (1, 1), (1, 6), (7, 1), (13, 5), (32, 4), (2, 64), (31, 17)]
    for k, (w, h) in enumerate(sizes):
        await check_frame(bench, rng.integers(0, 256, (h, w, 3), dtype=np.uint8), f"frame {k} {w}x{h}")
    # the ends of the luma range and the largest sum the instance is sized for (255 * 32 * 64)
    for level, (w, h) in ((0, (24, 16)), (255, (24, 16)), (255, (MAX_W, MAX_H)), (0, (MAX_W, MAX_H))):
        await check_frame(bench, np.full((h, w, 3), level, np.uint8), f"level {level} {w}x{h}", idle=0.0)
    # a mean just below an integer: floor, not rounding (one grey of 1, the rest 0, gives luma 0)
    f = np.zeros((5, 7, 3), np.uint8)
    f[2, 3] = (255, 255, 255)
    f[4, 6] = (3, 3, 3)
    await check_frame(bench, f, "floor")
    # a frozen frame repeats its signature; one changed bit anywhere changes it
    f = rng.integers(0, 256, (9, 11, 3), dtype=np.uint8)
    await check_frame(bench, f, "frozen 1")
    sig = status(dut).signature
    await check_frame(bench, f, "frozen 2")
    assert status(dut).signature == sig
    f[8, 10, 2] ^= 0x80
    await check_frame(bench, f, "one bit")
    assert status(dut).signature != sig
    assert int(dut.mon_frames.value) == len(sizes) + 4 + 1 + 3


@cocotb.test()
async def test_abort_latches_golden_aborted_status(dut):
    """Half a frame, then an abort (what pl_top does on a malformed line): aborted, luma and signature 0, one
    more frame counted; the next frame is exact (the sums restart at its clr); an abort at once after reset
    (a frame refused for its size) likewise; reset clears everything."""
    bench = StageBench(dut, 12)
    await bench.reset()
    rng = np.random.default_rng(12)
    good = rng.integers(0, 256, (16, 24, 3), dtype=np.uint8)
    await check_frame(bench, good, "before")

    async def abort() -> None:
        bench.set(mon_abort=1)
        await FallingEdge(dut.clk)
        bench.set(mon_abort=0)
        await FallingEdge(dut.clk)

    # half a frame: the first 5 rows, ce every clock, then the abort
    w, h = 24, 16
    bench.set(width=w, height=h, clr=1, ce=0)
    await ClockCycles(dut.clk, 2, rising=False)
    bench.set(clr=0)
    px = rgb24(rng.integers(0, 256, (h, w, 3), dtype=np.uint8))
    for p in range(5 * w):
        bench.set(ce=1, in_x=p % w, in_y=p // w, in_inside=1, in_first=int(p == 0), rgb=int(px[p // w, p % w]))
        await FallingEdge(dut.clk)
    bench.set(ce=0, in_inside=0, in_first=0)
    frames = int(dut.mon_frames.value)
    await abort()
    assert status(dut) == ABORTED_FRAME, status(dut)
    assert int(dut.mon_frames.value) == frames + 1
    await check_frame(bench, good, "after the abort")

    # the status stays latched while the next frame runs, up to its own end
    before = status(dut)
    other = rng.integers(0, 256, (16, 24, 3), dtype=np.uint8)
    bench.set(width=24, height=16)
    tap = Tap(dut, "grey", 24, 16)
    await bench.frame(24, 16, bench.driver(rgb=rgb24(other)), [tap], max_flush=0)  # no flush: last grey not out
    assert status(dut) == before, "the status changed before the frame ended"

    await bench.reset()
    assert status(dut) == NONE and int(dut.mon_frames.value) == 0
    await abort()
    assert status(dut) == ABORTED_FRAME and int(dut.mon_frames.value) == 1

"""What the per-module benches (sim/rtl/tb_<stage>.py) share: a driver for sim/rtl/pl_stages_tb.v that steps
a stage through a frame the way pl_top does, and taps that collect a stage's output image by position.

Timing: inputs change and outputs are read at the falling clock edge, half a cycle away from the rising
edge every register uses, so neither simulator can race the bench.

A frame is W x H pixel steps in raster order (in_inside = 1, in_first on (0, 0)), then flush steps with
in_inside = 0 while the position counts on, exactly what pl_top's frame control does; ce has random holes
(idle) so every stage is also shown to hold its state while ce = 0.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable
from pathlib import Path

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge

WRAPPER = Path(__file__).with_name("pl_stages_tb.v")


def wrapper_inputs() -> list[str]:
    """Every input port of the wrapper (declarations like `input wire [7:0] a, b,`)."""
    names = []
    for decl in re.findall(r"^\s*input\s+wire\s*(?:\[[^\]]*\])?\s*([^;/\n]+)", WRAPPER.read_text(), re.M):
        names += [n.strip() for n in decl.split(",") if n.strip()]
    return names


class Tap:
    """A stage output collected by position: signals `<prefix>_x`, `_y`, `_inside` and value signals."""

    def __init__(self, dut, prefix: str, w: int, h: int, values: dict[str, str] | None = None):
        self.dut = dut
        self.pos = [getattr(dut, f"{prefix}_{s}") for s in ("x", "y", "inside")]
        self.values = {k: getattr(dut, s) for k, s in (values or {"val": f"{prefix}_val"}).items()}
        self.images = {k: np.zeros((h, w), np.int64) for k in self.values}
        self.hits = np.zeros((h, w), np.int64)
        self.name = prefix

    def sample(self) -> None:
        x, y, inside = (int(s.value) for s in self.pos)
        if inside:
            self.hits[y, x] += 1
            for k, s in self.values.items():
                self.images[k][y, x] = int(s.value)

    @property
    def full(self) -> bool:
        return bool(self.hits.all())

    def check(self, key: str, want: np.ndarray, what: str = "") -> None:
        wrong = np.argwhere(self.hits != 1)
        assert not wrong.size, (f"{self.name}{what}: {len(wrong)} pixels not output exactly once, first "
                                f"(x={wrong[0][1]}, y={wrong[0][0]}) {self.hits[tuple(wrong[0])]} times")
        got = self.images[key]
        bad = np.argwhere(got != want.astype(np.int64))
        if bad.size:
            y, x = bad[0]
            raise AssertionError(f"{self.name}.{key}{what}: {len(bad)} pixels differ from golden, first at "
                                 f"(x={x}, y={y}): rtl {got[y, x]} golden {int(want[y, x])}")


class StageBench:
    """One per cocotb test (it starts the clock)."""

    def __init__(self, dut, seed: int = 1):
        self.dut = dut
        self.rng = np.random.default_rng(seed)
        self.prng = random.Random(seed)
        cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
        for name in wrapper_inputs():
            if name != "clk":
                getattr(dut, name).value = 0

    def set(self, **values: int) -> None:
        for k, v in values.items():
            getattr(self.dut, k).value = int(v)

    def driver(self, **images: np.ndarray) -> Callable[[int, int, int, bool], None]:
        """A `drive` for frame(): each named input shows its image's pixel, 0 outside the frame."""
        def drive(p: int, x: int, y: int, inside: bool) -> None:
            self.set(**{k: img[y, x] if inside else 0 for k, img in images.items()})
        return drive

    async def check_stage(self, prefix: str, inputs: dict[str, np.ndarray], want: np.ndarray, what: str) -> None:
        """One frame of a one-output stage: `inputs` (signal -> image) in, `<prefix>_val` equal to `want`."""
        h, w = want.shape
        tap = Tap(self.dut, prefix, w, h)
        await self.frame(w, h, self.driver(**inputs), [tap])
        tap.check("val", want, what)

    async def frame_gap(self, cycles: int = 1) -> None:
        """Let `cycles` clocks pass with ce = 0 (what happens between pl_top's frames)."""
        await ClockCycles(self.dut.clk, cycles, rising=False)

    async def wait_for(self, name: str, limit: int = 1000) -> None:
        for _ in range(limit):
            if int(getattr(self.dut, name).value):
                return
            await FallingEdge(self.dut.clk)
        raise AssertionError(f"{name} did not rise within {limit} clocks")

    async def reset(self) -> None:
        self.set(rst=1, clr=1, ce=0)
        await ClockCycles(self.dut.clk, 3)
        await FallingEdge(self.dut.clk)
        self.set(rst=0)

    async def frame(self, w: int, h: int, drive: Callable[[int, int, int, bool], None], taps: list[Tap],
                    idle: float = 0.2, max_flush: int | None = None,
                    ready: Callable[[], bool] | None = None, flush: bool = True) -> None:
        """Step through a w x h frame. drive(p, x, y, inside) sets the stage's data inputs for raster step p;
        after every ce step each tap samples. The flush goes on until every tap is full (or max_flush)."""
        d = self.dut
        self.set(width=w, height=h, clr=1, ce=0)
        await ClockCycles(d.clk, 2, rising=False)
        self.set(clr=0)
        n = w * h
        limit = n + (8 * w + 256 if max_flush is None else max_flush) if flush else n
        p = x = y = 0
        while True:
            step = p < limit and self.prng.random() >= idle and (ready is None or ready())
            d.ce.value = int(step)
            if step:
                inside = p < n
                self.set(in_x=x, in_y=y, in_inside=inside, in_first=(p == 0))
                drive(p, x, y, inside)
                x, y = (0, min(y + 1, 0xFFFF)) if x == w - 1 else (x + 1, y)
                p += 1
            await FallingEdge(d.clk)
            if step:
                for t in taps:
                    t.sample()
            if p >= limit or (p >= n and all(t.full for t in taps)):
                break
        self.set(ce=0, in_inside=0, in_first=0)

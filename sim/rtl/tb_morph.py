"""Bench for rtl/pl_morph.v (pl_close_rows, pl_erode_rect, pl_dilate_rect) against golden/locate/morph.py:
the closed and opened masks for random masks and random close_gap / open_h / open_w (the table's extremes
included), and the colour gate (dilate_square) for every colour_dil."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.locate.morph import close_rows, dilate_square, open_rect
from sim.rtl.stage_bench import StageBench, Tap

SIZES = [(24, 16), (24, 16), (24, 16), (32, 9), (5, 11), (1, 8)]


def blobs(rng: np.random.Generator, w: int, h: int, density: float) -> np.ndarray:
    """Noise plus a few filled rectangles, so that openings keep something."""
    m = rng.random((h, w)) < density
    for _ in range(3):
        y0, x0 = int(rng.integers(0, h)), int(rng.integers(0, w))
        m[y0:y0 + int(rng.integers(2, 8)), x0:x0 + int(rng.integers(2, 16))] = True
    return m


@cocotb.test()
async def test_closing_and_opening_are_golden(dut):
    bench = StageBench(dut, 5)
    await bench.reset()
    rng = np.random.default_rng(5)
    configs = [(20, 4, 5), (0, 1, 1), (63, 7, 15), (3, 2, 2)]  # defaults, identity, the largest, small
    configs += [(int(rng.integers(0, 30)), int(rng.integers(1, 8)), int(rng.integers(1, 16))) for _ in range(2)]
    for k, ((gap, oh, ow), (w, h)) in enumerate(zip(configs, SIZES, strict=True)):
        bench.set(close_gap=gap, open_h=oh, open_w=ow)
        bits = blobs(rng, w, h, 0.35)
        closed = Tap(dut, "closed", w, h)
        opened = Tap(dut, "opened", w, h)
        await bench.frame(w, h, bench.driver(morph_in=bits), [closed, opened])
        what = f" frame {k} gap {gap} open {oh}x{ow}"
        want_closed = close_rows(bits, gap)
        closed.check("val", want_closed, what)
        opened.check("val", open_rect(want_closed, oh, ow), what)


@cocotb.test()
async def test_colour_gate_is_golden_dilation(dut):
    bench = StageBench(dut, 6)
    await bench.reset()
    rng = np.random.default_rng(6)
    for r in range(8):
        w, h = SIZES[r % len(SIZES)]
        bench.set(colour_dil=r)
        plate = rng.random((h, w)) < 0.04
        await bench.check_stage("gate", {"gate_in": plate}, dilate_square(plate, r), f" colour_dil {r}")

"""Bench for rtl/pl_grey.v against golden/locate/grey.py: every pixel byte-identical on small random frames,
including black, white and the one-pixel-wide and one-row frames."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.locate.grey import grey
from sim.rtl.stage_bench import StageBench

SIZES = [(24, 16), (24, 16), (32, 4), (1, 6), (7, 1)]


def rgb24(rgb: np.ndarray) -> np.ndarray:
    px = rgb.astype(np.int64)
    return px[..., 0] | px[..., 1] << 8 | px[..., 2] << 16


async def run_grey(bench: StageBench, rgb: np.ndarray, what: str) -> None:
    await bench.check_stage("grey", {"rgb": rgb24(rgb)}, grey(rgb), what)


@cocotb.test()
async def test_grey_is_golden_grey(dut):
    bench = StageBench(dut, 1)
    await bench.reset()
    rng = np.random.default_rng(1)
    for k, (w, h) in enumerate(SIZES):
        await run_grey(bench, rng.integers(0, 256, (h, w, 3), dtype=np.uint8), f" frame {k} {w}x{h}")
    for level in (0, 255):  # the weights sum to 2^GREY_SHIFT: black stays 0, white stays 255
        await run_grey(bench, np.full((16, 24, 3), level, np.uint8), f" level {level}")

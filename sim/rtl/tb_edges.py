"""Bench for rtl/pl_edges.v against golden/locate/edges.py (vertical_edges): Sobel-x, the shift, the
saturation at 255 and the zero border, byte-identical on random grey frames, stripes that saturate, and
frames too narrow or too low for a 3x3 window."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.locate.edges import vertical_edges
from sim.rtl.stage_bench import StageBench
from sim.rtl.tb_grey import SIZES


@cocotb.test()
async def test_edges_are_golden_edges(dut):
    bench = StageBench(dut, 3)
    await bench.reset()
    rng = np.random.default_rng(3)
    for k, (w, h) in enumerate([*SIZES, (2, 9), (3, 3)]):
        grey = rng.integers(0, 256, (h, w), dtype=np.uint8)
        await bench.check_stage("edges", {"edges_in": grey}, vertical_edges(grey), f" frame {k} {w}x{h}")
    stripes = np.tile(np.array([0, 0, 255, 255], np.uint8), (16, 6))  # |Sobel-x| = 1020: saturates
    await bench.check_stage("edges", {"edges_in": stripes}, vertical_edges(stripes), " stripes")
    assert vertical_edges(stripes).max() == 255

"""Bench for rtl/pl_binarise.v against golden/locate/edges.py: edge_bin = edge >= thr with the threshold
golden picks (fixed, or adaptive from the previous frame's mean edge), this frame's mean edge (the divide),
and the frame-to-frame state (reset, preset by st_load, commit)."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.formats import TABLE
from golden.locate.config import LocatorConfig
from golden.locate.edges import binarise, edge_threshold, mean_edge
from sim.rtl.stage_bench import StageBench, Tap

FIELDS = ("thr_adaptive", "thr_fixed", "thr_min", "thr_max", "thr_gain", "thr_shift")


def random_thr_config(rng: np.random.Generator) -> LocatorConfig:
    v = {n: int(rng.integers(TABLE.field(n).min, TABLE.field(n).max + 1)) for n in FIELDS}
    v["thr_shift"] = int(rng.integers(0, 8))  # large shifts give thr_min every time
    v["thr_min"], v["thr_max"] = sorted((v["thr_min"], v["thr_max"]))
    return LocatorConfig(**{**v, "thr_adaptive": 1})


async def pulse(bench: StageBench, name: str) -> None:
    bench.set(**{name: 1})
    await bench.frame_gap()
    bench.set(**{name: 0})


@cocotb.test()
async def test_binarise_threshold_mean_and_state_are_golden(dut):
    """Per config, four frames: from reset (thr_fixed), then thr from the first frame's mean (commit), then
    from a preset state (st_load, a DSP restoring it), then with thr_adaptive = 0 (thr_fixed again)."""
    bench = StageBench(dut, 4)
    rng = np.random.default_rng(4)
    for k in range(3):
        await bench.reset()
        cfg = random_thr_config(rng) if k else LocatorConfig()
        bench.set(**{n: getattr(cfg, n) for n in FIELDS})
        prev = None
        for j, (w, h) in enumerate([(24, 16), (24, 16), (13, 5), (32, 7)]):
            what = f" config {k} frame {j}"
            if j == 2:
                prev = int(rng.integers(0, 256))
                bench.set(st_load=1, st_has_prev=1, st_prev_mean=prev)
                await bench.frame_gap()
                bench.set(st_load=0)
            if j == 3:
                cfg = LocatorConfig(**{**cfg.to_dict(), "thr_adaptive": 0})
                bench.set(thr_adaptive=0)
            await bench.frame_gap(2)  # thr is registered in two steps (multiplier, then clamp)
            thr, adaptive = edge_threshold(cfg, prev)
            assert (int(dut.bin_thr.value), int(dut.bin_thr_adaptive.value)) == (thr, adaptive), what
            edge = (rng.integers(0, 256, (h, w)) * (rng.random((h, w)) < 0.5)).astype(np.uint8)
            tap = Tap(dut, "bin", w, h)
            await bench.frame(w, h, bench.driver(bin_in=edge), [tap])
            tap.check("val", binarise(edge, thr), what)
            await bench.wait_for("bin_mean_valid")
            assert int(dut.bin_mean_edge.value) == mean_edge(edge), what
            await pulse(bench, "commit")  # pl_top commits once the frame's message is out
            prev = mean_edge(edge)
            assert (int(dut.bin_has_prev.value), int(dut.bin_prev_mean.value)) == (1, prev), what

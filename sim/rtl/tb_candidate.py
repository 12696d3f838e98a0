"""Bench for rtl/pl_candidate.v against golden/locate/morph.py (candidate_mask) and the features golden
gives the labeller: four streams arrive with different lags (up to D - 1 = 7 W + 127 steps) and come out
aligned: candidate = opened AND gate (if colour_gate) AND roi, edge, edge_bin = edge >= thr, transitions,
colours and plate colour, and the last-pixel flag."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.locate.colour import plate_colour_mask
from golden.locate.config import LocatorConfig
from golden.locate.morph import candidate_mask
from sim.rtl.stage_bench import StageBench, Tap

OUTPUTS = {"cand": "cand_val", "edge": "cand_out_edge", "ebin": "cand_out_ebin", "trans": "cand_out_trans",
           "colours": "cand_out_colours", "plate": "cand_out_plate", "last": "cand_last"}


def transitions(ebin: np.ndarray) -> np.ndarray:
    left = np.zeros_like(ebin)
    left[:, 1:] = ebin[:, :-1]
    return ebin & ~left


def lagged_driver(bench: StageBench, col: np.ndarray, streams: dict[str, np.ndarray], lags: dict[str, int]):
    """The colour classes at the step's own position (the reference stream); every other stream shows the
    position `lag` steps behind it, with its first pulse when that is (0, 0), and 0 outside the frame."""
    n = col.size

    def drive(p: int, x: int, y: int, inside: bool) -> None:
        bench.set(cand_col=col[y, x] if inside else 0)
        for name, data in streams.items():
            q = p - lags[name]
            bench.set(**{f"cand_{name}": int(data[q]) if 0 <= q < n else 0, f"cand_{name}_first": q == 0})
    return drive


@cocotb.test()
async def test_candidate_streams_are_aligned_and_golden(dut):
    bench = StageBench(dut, 7)
    await bench.reset()
    rng = np.random.default_rng(7)
    for k, (w, h) in enumerate([(24, 16), (24, 16), (32, 6), (3, 9), (24, 16)]):
        d = 7 * w + 128
        lags = {"edge": w + 2, "open": int(rng.integers(0, d)), "gate": d - 1} if k else \
            {"edge": 0, "open": 0, "gate": 0}
        x0, x1 = sorted(int(v) for v in rng.integers(0, w, 2))
        y0, y1 = sorted(int(v) for v in rng.integers(0, h, 2))
        cfg = LocatorConfig(colour_gate=k % 2, colour_enable=int(rng.integers(0, 16)), roi_x0=x0, roi_x1=x1,
                            roi_y0=y0, roi_y1=y1)
        thr = int(rng.integers(1, 256))
        bench.set(thr=thr, colour_gate=cfg.colour_gate, colour_enable=cfg.colour_enable, roi_x0=x0, roi_x1=x1,
                  roi_y0=y0, roi_y1=y1)
        colours = rng.random((4, h, w)) < 0.3
        col = sum(colours[i].astype(np.int64) << i for i in range(4))
        edge = rng.integers(0, 256, (h, w))
        opened = rng.random((h, w)) < 0.6
        gate = rng.random((h, w)) < 0.6
        streams = {"edge": edge.ravel(), "open": opened.ravel(), "gate": gate.ravel()}
        tap = Tap(dut, "cand", w, h, OUTPUTS)
        await bench.frame(w, h, lagged_driver(bench, col, streams, lags), [tap], max_flush=d + 4)
        what = f" frame {k} lags {lags}"
        ebin = edge >= thr
        last = np.zeros((h, w), bool)
        last[-1, -1] = True
        want = {"cand": candidate_mask(opened, gate if cfg.colour_gate else None, cfg), "edge": edge,
                "ebin": ebin, "trans": transitions(ebin), "colours": col,
                "plate": plate_colour_mask(colours, cfg), "last": last}
        for name, img in want.items():
            tap.check(name, img, what)

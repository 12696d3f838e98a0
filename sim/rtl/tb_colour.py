"""Bench for rtl/pl_colour.v against golden/locate/colour.py: the four class masks and the plate-colour
mask byte-identical on small random frames under random thresholds and enables."""

from __future__ import annotations

import cocotb
import numpy as np

from golden.formats import TABLE
from golden.locate.colour import colour_planes, plate_colour_mask
from golden.locate.config import LocatorConfig
from golden.locate.grey import split_planes
from sim.rtl.stage_bench import StageBench, Tap
from sim.rtl.tb_grey import SIZES, rgb24

FIELDS = ("colour_enable", "blue_min", "blue_dom", "yellow_min", "yellow_dom", "green_min", "green_dom",
          "white_min", "white_spread")
# near each class, so that every mask is exercised on both sides of its thresholds
PALETTE = np.array([(20, 60, 200), (220, 200, 40), (40, 190, 60), (235, 235, 230), (128, 128, 128)])


def colour_frame(rng: np.random.Generator, w: int, h: int) -> np.ndarray:
    base = PALETTE[rng.integers(0, len(PALETTE), (h, w))] + rng.integers(-60, 61, (h, w, 3))
    mixed = np.where(rng.random((h, w, 1)) < 0.25, rng.integers(0, 256, (h, w, 3)), base)
    return np.clip(mixed, 0, 255).astype(np.uint8)


def random_colour_config(rng: np.random.Generator, k: int) -> LocatorConfig:
    if k == 0:
        return LocatorConfig()
    v = {n: int(rng.integers(TABLE.field(n).min, TABLE.field(n).max + 1)) for n in FIELDS}
    for n in ("blue_min", "yellow_min", "green_min", "white_min"):  # keep them near the defaults, not at 0..255
        v[n] = int(np.clip(getattr(LocatorConfig(), n) + rng.integers(-40, 41), 0, 255))
    for n in ("blue_dom", "yellow_dom", "green_dom", "white_spread"):
        v[n] = int(np.clip(getattr(LocatorConfig(), n) + rng.integers(-30, 31), TABLE.field(n).min, 255))
    return LocatorConfig(**v)


@cocotb.test()
async def test_colour_masks_are_golden_masks(dut):
    bench = StageBench(dut, 2)
    await bench.reset()
    rng = np.random.default_rng(2)
    for k, (w, h) in enumerate(SIZES):
        cfg = random_colour_config(rng, k)
        bench.set(**{n: getattr(cfg, n) for n in FIELDS})
        rgb = colour_frame(rng, w, h)
        data = rgb24(rgb)
        tap = Tap(dut, "colour", w, h, {"classes": "colour_val", "plate": "colour_plate"})
        await bench.frame(w, h, bench.driver(rgb=data), [tap])
        masks = colour_planes(*split_planes(rgb), cfg)
        classes = sum(masks[i].astype(np.int64) << i for i in range(masks.shape[0]))
        tap.check("classes", classes, f" frame {k}")
        tap.check("plate", plate_colour_mask(masks, cfg), f" frame {k}")
        assert classes.any(), "the frame should hit some class"

"""Plate corners in fixed point, as a specification:

- firmware/src/corners.c equals its twin golden/fixed/corners_q.py byte for byte (the corners_result message)
  on every candidate record of every frame of the default vector suite, on rendered plates of every type and
  several sizes, on random boxes and on malformed inputs; the ASan + UBSan build is clean on them; the
  Cortex-M4F build on QEMU's netduinoplus2 gives the same bytes;
- the twin follows the float reference golden/plate/corners.py with its default CornerParams: same status,
  same channel, corners within 1/32 px (but where the reference's float32 FLAT channels round a pixel at
  exactly .5 levels the other way, or rank two near-equal FLAT channels the other way round);
- the integer forms of the float parameters in golden/formats/dsp/corners.yaml are the float defaults.

The float reference breaks ties of its coarse two-box response by rounding (it subtracts two rounded means);
the twin compares exact integer sums. The comparisons therefore run the float reference with its box_step fed
profiles times the box length (`_exact_ties`: the same decisions without the rounding), and report how often
the unmodified reference differs (it cannot be matched without floating point).
Speed: the twin runs once per case (module fixtures); the C and the float reference are cheap.
"""

from __future__ import annotations

import ctypes
import inspect
import math
import sys
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pytest
from numpy.typing import NDArray

import golden.plate.coarse as gcoarse
from golden.camera import preset
from golden.fixed import corners_q as cq
from golden.formats import TABLE
from golden.locate.pipeline import locate_stages
from golden.plate import channels as gch
from golden.plate import edges as gedges
from golden.plate import linefit as glinefit
from golden.plate.corners import CornerParams, CornerResult, extract_corners
from sim.fw.harness import case_main, px_case_table, run_case_table, run_san_script, tools_missing
from sim.fw.host import library
from sim.scene import Effects, Scene, Vehicle, render
from sim.vectors import default_suite

I32 = ctypes.c_int32
FIELDS = [f.name for f in cq.RESULT.fields]
FIRMWARE_PARAMS = CornerParams()  # what the firmware implements: golden's defaults
TOL_PX = 1.0 / 32.0
Box = tuple[int, int, int, int]


def _bind(lib: ctypes.CDLL) -> ctypes.CDLL:
    lib.pfcw_corners_extract.argtypes = [ctypes.c_void_p] + [I32] * 11 + [ctypes.c_void_p, ctypes.c_void_p]
    lib.pfcw_corners_extract.restype = ctypes.c_int
    lib.pfcw_corners_roi.argtypes = [I32] * 6 + [ctypes.c_void_p]
    lib.pfcw_corners_roi.restype = ctypes.c_int
    lib.pfcw_corners_work_size.restype = ctypes.c_size_t
    lib.pfcw_corners_result_size.restype = ctypes.c_size_t
    return lib


class CRunner:
    """pfcw_corners_extract with one static work area, on raw arguments or on a frame and a box."""

    def __init__(self, lib: ctypes.CDLL) -> None:
        self.lib = lib
        assert lib.pfcw_corners_result_size() == cq.RESULT.bytes
        self.work = ctypes.create_string_buffer(lib.pfcw_corners_work_size())
        self.out = ctypes.create_string_buffer(cq.RESULT.bytes)

    def raw(self, roi: NDArray[np.uint8] | None, x0: int, y0: int, w: int, h: int, stride: int, box: Box, W: int,
            H: int, work: bool = True) -> tuple[int, bytes]:
        ptr = None if roi is None else roi.ctypes.data
        st = self.lib.pfcw_corners_extract(ptr, x0, y0, w, h, stride, *box, W, H, self.work if work else None,
                                           self.out)
        return st, self.out.raw

    def frame(self, frame: NDArray[np.uint8], box: Box) -> bytes:
        """What the DSP sees: the ROI that pfcw_corners_roi names, cut from the frame."""
        H, W = frame.shape[:2]
        st, (rx0, ry0, rx1, ry1), _ = cq.roi(box, W, H)
        if st != cq.OK:  # the ROI does not exist; the C must say why from the box alone
            dummy = np.zeros((1, 1, 3), np.uint8)
            return self.raw(dummy, 0, 0, 1, 1, 3, box, W, H)[1]
        roi = np.ascontiguousarray(frame[ry0:ry1 + 1, rx0:rx1 + 1])
        return self.raw(roi, rx0, ry0, rx1 - rx0 + 1, ry1 - ry0 + 1, 3 * (rx1 - rx0 + 1), box, W, H)[1]


@pytest.fixture(scope="module")
def c() -> CRunner:
    return CRunner(_bind(library()))


def _first_difference(got: bytes, want: bytes) -> str | None:
    a, b = np.frombuffer(got, "<i4"), np.frombuffer(want, "<i4")
    diff = np.nonzero(a != b)[0]
    return None if diff.size == 0 else f"field {FIELDS[diff[0]]}: C {a[diff[0]]}, twin {b[diff[0]]}"


def _assert_same(cases: list[tuple[str, bytes, bytes]]) -> None:
    for i, (name, got, want) in enumerate(cases):
        d = _first_difference(got, want)
        assert d is None, f"case {i} ({name}): {d}"


# ---------------------------------------------------------------- cases

@dataclass
class Case:
    name: str
    frame: NDArray[np.uint8]
    box: Box
    twin: cq.CornersQ
    truth: NDArray[np.float64] | None = None  # rendered plates: the exact corners


def _twin_cases(items: list[tuple[str, NDArray[np.uint8], Box]],
                truth: list[NDArray[np.float64]] | None = None) -> list[Case]:
    return [Case(n, f, b, cq.extract_from_frame(f, b), None if truth is None else truth[i])
            for i, (n, f, b) in enumerate(items)]


@pytest.fixture(scope="module")
def suite_cases() -> list[Case]:
    """Every candidate record of every frame of the default vector suite (docs/vectors.md)."""
    items = []
    for vc in default_suite():
        out, _ = locate_stages(vc.rgb, None, vc.state)
        items += [(f"{vc.name}#{i}", vc.rgb, (r.x0, r.y0, r.x1, r.y1)) for i, r in enumerate(out.records)]
    assert len(items) > 500
    return _twin_cases(items)


RENDER_PLATES = ["cn-blue", "cn-yellow", "cn-green", "eu", "us", "jp"]
RENDER_RANGES = [8.0, 12.0, 20.0, 35.0]


@pytest.fixture(scope="module")
def render_cases() -> list[Case]:
    """Rendered plates of six types at four ranges (1920 x 1080 camera: about 115 to 25 px wide; larger ones
    exceed CORNERS_MAX_ROI_PIXELS), turned by up to 8 degrees, with noise; two boxes each: the plate's bounding
    box and its middle 60 % rows (a character band, what the FPGA often reports)."""
    items, truth = [], []
    for i, plate in enumerate(RENDER_PLATES):
        for j, rng in enumerate(RENDER_RANGES):
            v = Vehicle(rng, 0.3 * (j - 1), yaw_deg=8.0 * (i % 3 - 1), plate=plate)
            fr = render(Scene(camera=preset("hd"), vehicles=(v,), effects=Effects(noise_sigma=2.0),
                              seed=50 + 7 * i + j))
            corners = np.asarray(fr.truth.to_dict()["vehicles"][0]["corners_px"], dtype=np.float64)
            (x0, y0), (x1, y1) = np.floor(corners.min(axis=0) + 0.5), np.floor(corners.max(axis=0) + 0.5)
            h = y1 - y0
            band = (int(x0) + 2, int(y0 + 0.2 * h), int(x1) - 2, int(y1 - 0.2 * h))
            items += [(f"{plate}@{rng}m", fr.image, (int(x0), int(y0), int(x1), int(y1))),
                      (f"{plate}@{rng}m band", fr.image, band)]
            truth += [corners, corners]
    return _twin_cases(items, truth)


def _synthetic_frames() -> list[tuple[str, NDArray[np.uint8]]]:
    rng = np.random.default_rng(7)
    grey = np.full((120, 200, 3), 128, np.uint8)
    noise = rng.integers(0, 256, (120, 200, 3), dtype=np.uint8)
    ramp = np.repeat(np.repeat(np.arange(200, dtype=np.uint8)[None, :, None], 120, axis=0), 3, axis=2)
    plate = np.full((120, 200, 3), 60, np.uint8)
    plate[40:80, 30:170] = (20, 60, 190)  # a blue plate with white strokes and a rim
    plate[44:76, 40:160:9] = 240
    plate[41, 31:169] = 240
    checker = ((np.indices((120, 200)).sum(axis=0) // 3) % 2 * 255).astype(np.uint8)
    return [("grey", grey), ("noise", noise), ("ramp", ramp), ("plate", plate),
            ("checker", np.repeat(checker[:, :, None], 3, axis=2))]


@pytest.fixture(scope="module")
def random_cases(suite_cases: list[Case]) -> list[Case]:
    """Random boxes (8 to 220 px wide, some outside or across the border) on the suite's frames and on
    synthetic ones (flat grey, noise, a ramp, a drawn plate, a checkerboard)."""
    rng = np.random.default_rng(2026)
    frames = list({id(c.frame): (c.name.split("#")[0], c.frame) for c in suite_cases}.values()) + _synthetic_frames()
    items = []
    for k in range(260):
        name, fr = frames[k % len(frames)]
        H, W = fr.shape[:2]
        bw, bh = int(rng.integers(4, min(220, W) + 1)), int(rng.integers(2, max(3, min(90, H // 2)) + 1))
        x0, y0 = int(rng.integers(-bw // 2, W - bw // 2)), int(rng.integers(-bh // 2, H - bh // 2))
        items.append((f"random {name} {k}", fr, (x0, y0, x0 + bw - 1, y0 + bh - 1)))
    return _twin_cases(items)


# ---------------------------------------------------------------- the float reference, ties exact

@contextmanager
def _exact_ties() -> Iterator[None]:
    """golden.plate.coarse's box_step on profiles times the box length: every sum, mean and response is then
    an exact integer, so equal responses stay equal (as in the twin); the decisions are the float algorithm's."""
    orig = gcoarse.box_step

    def exact(profiles, scale, lo, hi, rel=0.6, outside_max=np.inf):  # type: ignore[no-untyped-def]
        e, resp = orig(np.asarray(profiles, np.float64) * scale, scale, lo, hi, rel, outside_max * scale)
        return e, resp / scale

    gcoarse.box_step = exact
    try:
        yield
    finally:
        gcoarse.box_step = orig


def _float(cases: list[Case], exact: bool) -> list[CornerResult]:
    if exact:
        with _exact_ties():
            return [extract_corners(k.frame, k.box, params=FIRMWARE_PARAMS) for k in cases]
    return [extract_corners(k.frame, k.box, params=FIRMWARE_PARAMS) for k in cases]


@dataclass
class Loss:
    n: int
    too_large: int  # the ROI exceeds the firmware's work area (golden has no limit)
    status_diff: list[str]  # case: float status / twin status (and channels)
    channel_diff: list[str]  # same status, another channel (two near-equal FLAT channels: float32 vs Q8 levels)
    errors: NDArray[np.float64]  # per case both fitted: largest corner difference, px

    def summary(self) -> str:
        p = np.percentile(self.errors, [50, 90, 99, 100]) if self.errors.size else [math.nan] * 4
        return (f"{self.n} cases, {self.too_large} ROI too large, {len(self.status_diff)} status and "
                f"{len(self.channel_diff)} channel differences, {self.errors.size} fitted by both: corner error "
                f"p50 {p[0]:.4f} p90 {p[1]:.4f} p99 {p[2]:.4f} max {p[3]:.4f} px, {(self.errors > TOL_PX).sum()} "
                f"over 1/32 px")


def _beyond_work_area(cases: list[Case]) -> int:
    """How many cases have an ROI beyond the firmware's work area (CORNERS_MAX_ROI_W / _H / _PIXELS; the pixels
    limit is the link's LINK_ROI_MAX_PIXELS: no larger ROI reaches the DSP)."""
    n = 0
    for k in cases:
        H, W = k.frame.shape[:2]
        st, (x0, y0, x1, y1), _ = cq.roi(k.box, W, H)
        w, h = x1 - x0 + 1, y1 - y0 + 1
        n += st == cq.OK and (w > cq.MAX_ROI_W or h > cq.MAX_ROI_H or w * h > cq.MAX_ROI_PIXELS)
    return n


def _loss(cases: list[Case], ref: list[CornerResult]) -> Loss:
    diffs, chans, errs, big = [], [], [], 0
    for k, f in zip(cases, ref, strict=True):
        t = k.twin
        if t.status == cq.TOO_LARGE:
            big += 1
            continue
        what = f"{k.name} {k.box}: float {f.status.name} in {f.channel.name}, twin {t.status} in {t.channel}"
        if f.status.value != t.status:
            diffs.append(what)
            continue
        if f.channel.value != t.channel:
            chans.append(what)
        if t.status in (cq.OK, cq.OUT_OF_IMAGE):
            errs.append(float(np.abs(np.asarray(t.corners).reshape(4, 2) / cq.ONE_POS - f.corners).max()))
    return Loss(len(cases), big, diffs, chans, np.asarray(errs))


# ---------------------------------------------------------------- the table

def test_table_holds_the_float_parameters() -> None:
    p, K = CornerParams(), TABLE.const
    assert TABLE.enum("corners_status").values[:8] == tuple(
        v for v in TABLE.enum("corners_status").values if v.name.upper() in
        ("OK", "BAD_INPUT", "OUT_OF_IMAGE", "TOO_SMALL", "LOW_CONTRAST", "NO_EDGES", "BAD_FIT", "DEGENERATE_QUAD"))
    from golden.plate.corners import CornerStatus
    for st in CornerStatus:
        assert TABLE.enum("corners_status").value(st.name.lower()) == st.value
    for ch in gch.Channel:
        assert TABLE.enum("corners_channel").value(ch.name.lower()) == ch.value
    pm = {"MARGIN_X_PM": p.margin_x, "MARGIN_Y_PM": p.margin_y, "CLOSING_FRAC_PM": p.closing_frac,
          "BOX_FRAC_PM": p.box_frac, "MIN_BOX_STEP_PM": p.min_box_step, "SURROUND_FRAC_PM": p.surround_frac,
          "STEP_ABS_PM": p.step_abs, "SKIP_TB_PM": p.skip_tb, "SKIP_LR_PM": p.skip_lr, "BAND_FRAC_PM": p.band_frac,
          "MAX_RMS_FRAC_PM": p.max_rms_frac, "K_MIN_PM": gch._K_RANGE[0], "K_MAX_PM": gch._K_RANGE[1],
          "COARSE_MIDDLE_PM": inspect.signature(gcoarse.coarse_outline).parameters["middle"].default,
          "BOX_REL_PM": inspect.signature(gedges.box_step).parameters["rel"].default}
    for name, v in pm.items():
        assert K(f"CORNERS_{name}") == round(1000 * v), name
    ints = {"MIN_MARGIN_PX": p.min_margin_px, "MIN_BOX_W": p.min_box_w, "MIN_BOX_H": p.min_box_h,
            "MIN_POINTS_TB": p.min_points_tb, "MIN_POINTS_LR": p.min_points_lr, "MAX_LINES": p.max_lines,
            "TRIM_ITERATIONS": p.trim_iterations, "CHANNEL_TRIES": p.channel_tries,
            "COLOUR_WEIGHT": gch.COLOUR_WEIGHT, "SURROUND_PCT": gch.SURROUND_PERCENTILE,
            "MIN_COLOUR_SPREAD": gch._MIN_COLOUR_SPREAD, "AHEAD_SLACK": gedges.AHEAD_SLACK,
            "HALF_WINDOW": inspect.signature(gedges.refine_step).parameters["half_window"].default,
            "COARSE_MAX_LINES": inspect.signature(gcoarse.coarse_outline).parameters["max_lines"].default}
    for name, v in ints.items():
        assert K(f"CORNERS_{name}") == v, name
    assert p.fine_passes == 1  # the firmware runs one fine pass
    from golden.plate.corners import FLAT_RMS_SLACK_PX
    assert K("CORNERS_FLAT_MIN_CONTRAST") == round(cq.LEVEL_ONE * p.flat_min_contrast)
    assert K("CORNERS_FLAT_MAX_MIX_Q24") == round(2 ** 24 * p.flat_max_mix)
    assert K("CORNERS_FLAT_BAND_Q16") == round(65536 * p.flat_band_px)
    assert K("CORNERS_FLAT_MIN_SHARE_PM") == round(1000 * p.flat_min_share)
    assert K("CORNERS_FLAT_RMS_SLACK_Q16") == round(65536 * FLAT_RMS_SLACK_PX)
    from golden.plate import band as gband
    assert (K("CORNERS_EUBAND_MIN_RUN_PM"), K("CORNERS_EUBAND_MAX_RUN_PM")) == (round(1000 * gband.MIN_RUN),
                                                                              round(1000 * gband.MAX_RUN))
    assert K("CORNERS_EUBAND_MIN_SHARE_PM") == round(1000 * gband.MIN_SHARE)
    assert K("CORNERS_EUBAND_MIN_COLOUR") == gband.MIN_COLOUR
    bsrc = inspect.getsource(gband)
    assert "np.percentile(prof[:, 1:4], 90)" in bsrc and K("CORNERS_EUBAND_PERCENTILE") == 90
    assert "half = 3" in bsrc and K("CORNERS_EUBAND_HALF") == 3
    assert "min_points=min_points)" in bsrc and K("CORNERS_EUBAND_TRIM_ITERATIONS") == inspect.signature(
        glinefit.fit_line_trimmed).parameters["iterations"].default
    assert K("CORNERS_MIN_CONTRAST") == round(cq.LEVEL_ONE * p.min_contrast)
    assert K("CORNERS_BAND_PX_Q16") == round(65536 * p.band_px)
    assert K("CORNERS_TRIM_K_Q8") == round(256 * p.trim_k)
    assert K("CORNERS_SIGMA_FLOOR_Q16") == round(65536 * p.sigma_floor_px)
    assert K("CORNERS_MAX_RMS_Q16") == round(65536 * p.max_rms_px)
    assert K("CORNERS_MIN_ASPECT_Q8") == round(256 * p.min_aspect)
    assert K("CORNERS_MAX_ASPECT_Q8") == round(256 * p.max_aspect)
    for name, deg in (("CONVERGENCE_TB", p.max_convergence_tb_deg), ("CONVERGENCE_LR", p.max_convergence_lr_deg),
                      ("TILT_TB", p.max_tilt_tb_deg), ("TILT_LR", p.max_tilt_lr_deg)):
        assert K(f"CORNERS_COS_{name}_Q30") == round(math.cos(math.radians(deg)) * 2 ** 30), name
    # literals of the float modules that the table repeats as integers
    src = {m: inspect.getsource(m) for m in (glinefit, gcoarse, gch)}
    assert "1.4826 * median" in src[glinefit] and K("CORNERS_MAD_SIGMA_Q16") == round(1.4826 * 65536)
    assert "min_sin: float = 1e-3" in src[glinefit] and K("CORNERS_MIN_SIN_Q30") == round(1e-3 * 2 ** 30)
    assert "abs(fit.line[1]) < 0.5" in src[gcoarse] and K("CORNERS_COARSE_MIN_NORMAL_Q30") == 1 << 29
    assert "max(1.0, 0.1 * abs(yb - yt))" in src[gcoarse] and K("CORNERS_COARSE_TOL_PM") == 100
    assert "/ LEVEL_SAMPLES" in src[gch] and gch.LEVEL_SAMPLES == K("CORNERS_LEVEL_SAMPLES")  # one number
    assert "(0.3 + 0.02 * height)" in inspect.getsource(sys.modules[CornerParams.__module__])
    assert K("CORNERS_STRAIGHT_BASE_Q16") == round(0.3 * 65536) and K("CORNERS_STRAIGHT_FRAC_PM") == 20


K_LEVEL_SAMPLES = TABLE.const("CORNERS_LEVEL_SAMPLES")


def test_integer_rules_equal_the_float_expressions() -> None:
    """The twin's integer forms of ceil/round expressions equal the float ones on every size up to 8192."""
    p = CornerParams()
    for n in range(1, 8193):
        assert max(4, math.ceil(p.margin_x * n)) == max(4, (cq.C("CORNERS_MARGIN_X_PM") * n + 999) // 1000), n
        assert max(4, math.ceil(p.margin_y * n)) == max(4, (cq.C("CORNERS_MARGIN_Y_PM") * n + 999) // 1000), n
        assert max(3, 2 * round(0.5 * (p.closing_frac * n - 1)) + 1) == cq.closing_size(n), n
        assert round(p.box_frac * n) == cq.round_half_even(cq.C("CORNERS_BOX_FRAC_PM") * n, 1000), n
        assert round(0.5 * (1.0 - 0.6) * n) == cq.round_half_even(400 * n, 2000), n
        assert min(n - 1, int(gch.SURROUND_PERCENTILE / 100.0 * n)) == min(n - 1, 80 * n // 100), n
        ls = K_LEVEL_SAMPLES
        assert max(1, int(np.sqrt(n * 7 / float(ls)))) == max(1, math.isqrt(n * 7 // ls)), n
    for n in range(65, 400):  # the scan-line subsampling is numpy's rounded linspace
        idx = list(range(n))
        assert cq.subsample(idx, 64) == np.linspace(0, n - 1, 64).round().astype(int).tolist()
        assert cq.subsample(idx, 24) == np.linspace(0, n - 1, 24).round().astype(int).tolist()


def test_roi_rule_in_c_equals_the_twin(c: CRunner) -> None:
    rng = np.random.default_rng(3)
    rect = (I32 * 6)()
    edge = [(0, 0, 7, 2, 8, 3), (0, 0, 6, 2, 8, 3), (-5, -5, -1, 3, 640, 480), (639, 479, 700, 500, 640, 480),
            (5, 5, 4, 9, 64, 48), (0, 0, 10, 10, 0, 48), (0, 0, 10, 10, 4097, 48), (0, 0, 4095, 4095, 4096, 4096)]
    cases = edge + [tuple(int(v) for v in (x, y, x + rng.integers(-3, 400), y + rng.integers(-3, 120), W, H))
                    for x, y, W, H in zip(rng.integers(-50, 1300, 3000), rng.integers(-50, 1000, 3000),
                                          rng.integers(1, 1400, 3000), rng.integers(1, 1100, 3000), strict=True)]
    for k in cases:
        st, (x0, y0, x1, y1), (mx, my) = cq.roi(k[:4], k[4], k[5])
        got = c.lib.pfcw_corners_roi(*k, rect)
        assert (got, tuple(rect)) == (st, (x0, y0, x1, y1, mx, my)), k
    # golden's own ROI (corners.py step 1) for a box inside a frame
    assert cq.roi((100, 50, 199, 69), 640, 480) == (cq.OK, (85, 40, 214, 79), (15, 10))


# ---------------------------------------------------------------- C == twin

def test_c_equals_twin_on_every_vector_suite_candidate(c: CRunner, suite_cases: list[Case]) -> None:
    _assert_same([(k.name, c.frame(k.frame, k.box), k.twin.pack()) for k in suite_cases])
    print(f"\nvector suite: {len(suite_cases)} candidate records bit-exact; statuses "
          f"{dict(Counter(k.twin.status for k in suite_cases))}")


def test_c_equals_twin_on_rendered_and_random_rois(c: CRunner, render_cases: list[Case],
                                                   random_cases: list[Case]) -> None:
    cases = render_cases + random_cases
    _assert_same([(k.name, c.frame(k.frame, k.box), k.twin.pack()) for k in cases])
    whole = [k for k in render_cases if not k.name.endswith("band")]
    assert sum(k.twin.status == cq.OK for k in whole) >= 0.75 * len(whole)
    print(f"\nrendered + random: {len(cases)} cases bit-exact; statuses {dict(Counter(k.twin.status for k in cases))}")


def test_malformed_inputs_give_status_codes(c: CRunner) -> None:
    rng = np.random.default_rng(9)
    W, H = 320, 200
    frame = rng.integers(0, 256, (H, W, 3), dtype=np.uint8)
    box = (100, 80, 179, 99)
    st, (rx0, ry0, rx1, ry1), _ = cq.roi(box, W, H)
    roi = np.ascontiguousarray(frame[ry0:ry1 + 1, rx0:rx1 + 1])
    w, h = rx1 - rx0 + 1, ry1 - ry0 + 1
    ok_args = (roi, rx0, ry0, w, h, 3 * w, box, W, H)
    BAD, TOO_LARGE = cq.BAD_INPUT, cq.TOO_LARGE
    cases = {
        "null pixels": ((None, *ok_args[1:]), {}, BAD),
        "null work area": (ok_args, {"work": False}, BAD),
        "zero width": ((roi, rx0, ry0, 0, h, 3 * w, box, W, H), {}, BAD),
        "zero height": ((roi, rx0, ry0, w, 0, 3 * w, box, W, H), {}, BAD),
        "stride below 3 w": ((roi, rx0, ry0, w, h, 3 * w - 1, box, W, H), {}, BAD),
        "ROI origin not the box's": ((roi, rx0 + 1, ry0, w, h, 3 * w, box, W, H), {}, BAD),
        "ROI size not the box's": ((roi, rx0, ry0, w - 1, h, 3 * w, box, W, H), {}, BAD),
        "box reversed": ((roi, rx0, ry0, w, h, 3 * w, (179, 80, 100, 99), W, H), {}, BAD),
        "frame 0 wide": ((roi, rx0, ry0, w, h, 3 * w, box, 0, H), {}, BAD),
        "frame wider than MAX_WIDTH": ((roi, rx0, ry0, w, h, 3 * w, box, TABLE.param("MAX_WIDTH") + 1, H), {}, BAD),
        "box outside the frame": ((roi, rx0, ry0, w, h, 3 * w, (400, 80, 479, 99), W, H), {}, cq.OUT_OF_IMAGE),
        "box too small": ((roi, rx0, ry0, w, h, 3 * w, (100, 80, 106, 99), W, H), {}, cq.TOO_SMALL),
    }
    for name, (args, kw, want) in cases.items():
        got, raw = c.raw(*args, **kw)
        assert got == want and np.frombuffer(raw, "<i4")[0] == want, name
        assert not np.frombuffer(raw, "<i4")[1:].any(), name  # nothing else filled in
    # ROIs beyond the work area: wider than CORNERS_MAX_ROI_W, and more pixels than CORNERS_MAX_ROI_PIXELS
    for FW, FH, big in (((2000, 300, (100, 100, 1099, 139))), (1200, 1200, (100, 100, 899, 499))):
        fr = np.zeros((FH, FW, 3), np.uint8)
        assert cq.extract_from_frame(fr, big).status == TOO_LARGE
        assert np.frombuffer(c.frame(fr, big), "<i4")[0] == TOO_LARGE
    # boxes and frame sizes anywhere in int32 (the ROI given as the rule names it, when it exists): statuses only
    ext = [-(1 << 31), -(1 << 20), -1, 0, 1, 7, 8, 100, 4095, 4096, 4097, (1 << 31) - 1]
    for i in range(400):
        bx = [int(rng.choice(ext)) if rng.random() < 0.5 else int(rng.integers(-50, 700)) for _ in range(4)]
        fw, fh = (int(rng.choice(ext)) if rng.random() < 0.3 else int(rng.integers(1, 700)) for _ in range(2))
        want = cq.roi(tuple(bx), fw, fh)[0]  # type: ignore[arg-type]
        got, raw = c.raw(roi, rx0, ry0, w, h, 3 * w, tuple(bx), fw, fh)  # type: ignore[arg-type]
        assert got == np.frombuffer(raw, "<i4")[0] and (got == want if want != cq.OK else got == BAD), (i, bx, fw, fh)
    # rows `stride` bytes apart: the ROI inside a wider buffer (the frame itself) gives the same bytes
    plate = _synthetic_frames()[3][1]
    pbox = (36, 48, 163, 71)  # an ROI of 8064 pixels (the work area holds 8192)
    st, (px0, py0, px1, py1), _ = cq.roi(pbox, 200, 120)
    inside = np.ascontiguousarray(plate)[py0:py1 + 1, px0:]
    got = c.raw(inside, px0, py0, px1 - px0 + 1, py1 - py0 + 1, 3 * 200, pbox, 200, 120)
    assert got == (cq.OK, cq.extract_from_frame(plate, pbox).pack()), "stride"
    # flat grey: no channel has contrast; noise: no border
    grey = np.full((H, W, 3), 128, np.uint8)
    assert cq.extract_from_frame(grey, box).status == cq.LOW_CONTRAST
    assert c.frame(grey, box) == cq.extract_from_frame(grey, box).pack()
    noisy = cq.extract_from_frame(frame, box)
    assert noisy.status not in (cq.OK, cq.BAD_INPUT) and c.frame(frame, box) == noisy.pack()


SAN_SCRIPT = """
import ctypes, sys
sys.path.insert(0, {root!r})
import numpy as np
import tests.test_fw_corners as t
from golden.fixed import corners_q as cq
c = t.CRunner(t._bind(ctypes.CDLL({lib!r})))
rng = np.random.default_rng(5)
frames = [f for _, f in t._synthetic_frames()]
from sim.scene import Effects, Scene, Vehicle, render
from golden.camera import preset
v = Vehicle(9.0, plate="cn-blue")
fr = render(Scene(camera=preset("eyeq3"), vehicles=(v,), effects=Effects(noise_sigma=2.0), seed=3))
corners = np.asarray(fr.truth.to_dict()["vehicles"][0]["corners_px"])
(x0, y0), (x1, y1) = np.floor(corners.min(axis=0) + 0.5).astype(int), np.floor(corners.max(axis=0) + 0.5).astype(int)
cases = [(fr.image, (int(x0), int(y0), int(x1), int(y1)))]
for k in range(40):
    f = frames[k % len(frames)]
    H, W = f.shape[:2]
    bw, bh = int(rng.integers(4, 150)), int(rng.integers(2, 50))
    x, y = int(rng.integers(-20, W)), int(rng.integers(-10, H))
    cases.append((f, (x, y, x + bw - 1, y + bh - 1)))
for f, b in cases:
    assert c.frame(f, b) == cq.extract_from_frame(f, b).pack(), b
assert cq.extract_from_frame(*cases[0]).status == cq.OK
print("ok")
"""


def test_sanitizer_build_is_clean() -> None:
    """ASan + UBSan build (firmware/Makefile host-san) on a plate and random boxes over synthetic frames, in a
    child process (the sanitizer runtime must be preloaded); C == twin there too."""
    run_san_script(SAN_SCRIPT)


# ---------------------------------------------------------------- twin vs float

def test_twin_follows_the_float_reference_on_the_vector_suite(suite_cases: list[Case]) -> None:
    exact = _loss(suite_cases, _float(suite_cases, exact=True))
    plain = _loss(suite_cases, _float(suite_cases, exact=False))
    print(f"\nvector suite, float with exact ties: {exact.summary()}\nvector suite, float as is: {plain.summary()}")
    for d in plain.status_diff + exact.channel_diff:
        print("  ", d)
    assert exact.status_diff == [] and len(exact.channel_diff) <= 0.01 * exact.n and exact.errors.size >= 100
    assert exact.errors.max() <= TOL_PX
    # the reference as is breaks some ties of equal responses by rounding: rare, and only there
    assert len(plain.status_diff) <= 0.01 * plain.n and (plain.errors > TOL_PX).sum() <= 0.05 * plain.errors.size
    # TOO_LARGE exactly where the ROI exceeds the work area (the link's ROI limit): mostly large clutter
    # candidates, some near plates (no sample set of the suite comes near CORNERS_MAX_SAMPLES)
    assert exact.too_large == plain.too_large == _beyond_work_area(suite_cases) <= 0.15 * exact.n


def test_twin_follows_the_float_reference_on_rendered_plates(render_cases: list[Case]) -> None:
    exact = _loss(render_cases, _float(render_cases, exact=True))
    plain = _loss(render_cases, _float(render_cases, exact=False))
    print(f"\nrendered plates, float with exact ties: {exact.summary()}\nrendered plates, float as is: "
          f"{plain.summary()}")
    for d in exact.status_diff + exact.channel_diff + plain.status_diff:
        print("  ", d)
    assert exact.status_diff == [] and len(exact.channel_diff) <= 2
    # the near (8 m) plates of the HD camera have ROIs beyond the link's limit: TOO_LARGE, nothing else
    assert exact.too_large == _beyond_work_area(render_cases) <= len(render_cases) // 4
    # FLAT channels are float32 in the reference: a pixel exactly at .5 levels can round the other way (one
    # pixel in 1568 of cn-blue@20m moves a FLAT-pass side by 0.04 px), and two near-equal FLAT channels can
    # swap (cn-yellow@20m); the rest is below 0.001 px
    assert exact.errors.size >= 0.5 * len(render_cases)
    assert (exact.errors <= TOL_PX).mean() >= 0.9 and exact.errors.max() <= 0.25
    # and the twin against the truth, for scale: the border fit, not the arithmetic, sets the accuracy
    truth_err = np.asarray([np.abs(np.asarray(k.twin.corners).reshape(4, 2) / cq.ONE_POS - k.truth).max()
                            for k in render_cases if k.twin.status == cq.OK and k.truth is not None])
    print(f"rendered plates, twin against the truth: p50 {np.percentile(truth_err, 50):.3f} p90 "
          f"{np.percentile(truth_err, 90):.3f} max {truth_err.max():.3f} px over {truth_err.size} fits")
    assert np.percentile(truth_err, 50) < 1.0


def test_eu_band_moves_the_left_side_out() -> None:
    """Step 4b on a rendered EU plate (white, blue strip on the left, grey channel): the twin's left side lies
    on the strip's outer edge, as the float reference's with colour_bands, not on its inner edge."""
    v = Vehicle(8.0, plate="eu", colour_rgb=(60, 60, 70))  # a dark car: the white plate stands out in grey
    fr = render(Scene(camera=preset("hd"), vehicles=(v,), effects=Effects(noise_sigma=1.0), seed=4))
    truth = np.asarray(fr.truth.to_dict()["vehicles"][0]["corners_px"])
    (x0, y0), (x1, y1) = np.floor(truth.min(axis=0) + 0.5).astype(int), np.floor(truth.max(axis=0) + 0.5).astype(int)
    box = (int(x0) + 2, int(y0), int(x1), int(y1))
    t = cq.extract_from_frame(fr.image, box)
    with_band = extract_corners(fr.image, box)
    without = extract_corners(fr.image, box, params=replace(CornerParams(), colour_bands=False))
    assert t.status == cq.OK and t.channel == cq.GREY and with_band.ok and without.ok
    q = np.asarray(t.corners).reshape(4, 2) / cq.ONE_POS
    assert np.abs(q - with_band.corners).max() <= TOL_PX
    moved = float(without.corners[0, 0] - with_band.corners[0, 0])
    print(f"\nEU band: the left side moved out by {moved:.2f} px; twin TL x {q[0, 0]:.3f}, truth {truth[0, 0]:.3f}")
    assert moved > 2.0 and abs(q[0, 0] - truth[0, 0]) < 1.0


# ---------------------------------------------------------------- Cortex-M4F (QEMU netduinoplus2)

QEMU_MAIN = case_main("pfcw_corners.h", tag="PFCW_CORNERS", decls="uint32_t ticks = 0, worst = 0;", statics="""
static pfcw_corners_work_t work; /* static storage, as on the DSP */""", body="""
        const case_t *c = &cases[i];
        pfcw_corners_result_t r;
        uint32_t t0 = pfcw_port_cycles();
        (void)pfcw_corners_extract(c->px, c->a[0], c->a[1], c->a[2], c->a[3], c->a[4], c->a[5], c->a[6], c->a[7],
                                   c->a[8], c->a[9], c->a[10], &work, &r);
        uint32_t dt = pfcw_port_cycles() - t0;
        ticks += dt;
        worst = dt > worst ? dt : worst;
        MISMATCH_IF(memcmp(&r, c->want, sizeof r) != 0);""", report=[("ticks", "ticks"), ("worst", "worst")])


def test_cortex_m4_in_qemu_is_bit_exact(render_cases: list[Case], suite_cases: list[Case], tmp_path: Path) -> None:
    """The module built for the Cortex-M4F with the target flags (firmware/Makefile TGT_CFLAGS), its work area
    in static RAM, run on QEMU's netduinoplus2: byte-identical to the twin on rendered plates and suite
    candidates (ROIs cut as the link would send them); the cost is printed as QEMU instructions (-icount
    shift=0: SysTick advances 0.168 per instruction at 168 MHz)."""
    if tools_missing():
        pytest.fail("qemu-system-arm or arm-none-eabi-gcc missing (make setup installs them)")
    fits = [k for k in render_cases + suite_cases[::25] if k.twin.status != cq.TOO_LARGE]
    picked = [k for k in fits if k.twin.status == cq.OK][:10] + [k for k in fits if k.twin.status != cq.OK][:6]
    table = []
    for k in picked:
        H, W = k.frame.shape[:2]
        st, (rx0, ry0, rx1, ry1), _ = cq.roi(k.box, W, H)
        assert st == cq.OK
        roi = np.ascontiguousarray(k.frame[ry0:ry1 + 1, rx0:rx1 + 1])
        w, h = rx1 - rx0 + 1, ry1 - ry0 + 1
        table.append((roi, [rx0, ry0, w, h, 3 * w, *k.box, W, H], k.twin.words()))
    fields, code = run_case_table(tmp_path, tag="PFCW_CORNERS", main=QEMU_MAIN,
                                  cases=px_case_table(table, 11, cq.RESULT.bytes // 4),
                                  sources=("fxmath.c", "corners.c"))
    n = len(picked)
    print(f"\nCortex-M4F on QEMU: {n} ROIs, mismatches {fields['mismatches']}; about "
          f"{int(fields['ticks']) / 0.168 / n:,.0f} instructions per ROI on average, "
          f"{int(fields['worst']) / 0.168:,.0f} at most")
    assert fields["mismatches"] == "0" and code == 0, f"first differing case {fields['first']}"

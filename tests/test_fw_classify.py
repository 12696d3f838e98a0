"""Plate type in fixed point, as a specification:

- firmware/src/classify.c equals its twin golden/fixed/classify_q.py byte for byte (the classify_result message)
  on every plate the DSP side finds in the default vector suite (corners with the eyeq3 camera, corners alone,
  the box), on rendered plates of every type in golden/plates.py at several ranges and yaws, on random quads
  and boxes, and on malformed inputs (status codes);
- the pixel classes equal golden.plate.colour.classify_pixels on all 2^24 colours (twin and C);
- the twin follows the float reference golden.plate.classify.classify_plate on the same inputs: the key
  agreement and the confidence error are printed and bounded;
- golden/formats/dsp/plates.yaml is current with golden/plates.py, and the integers of classify.yaml are
  golden's float constants.
Speed: the twin is pure Python integers (about 2 ms a plate); the 2^24-colour runs are vectorised (numpy int32,
exact) for the twin and one C batch call.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass

import numpy as np
import pytest
from numpy.typing import NDArray

from golden.camera import Camera, preset
from golden.fixed import classify_q as kq
from golden.fixed import corners_q as cq
from golden.formats import TABLE
from golden.plate import classify as gc
from golden.plate.colour import DARK_MAX, HUE_BANDS, WHITE_CHROMA, WHITE_MIN, WHITE_REL, PixelClass, classify_pixels
from golden.plates import PLATES
from sim.fw.harness import run_san_script
from sim.fw.host import library

I32 = ctypes.c_int32
Box = tuple[int, int, int, int]
REGIONS = {"generic": kq.GENERIC, **{v.name: v.value for v in TABLE.enum("plates_region").values}}


class CRunner:
    def __init__(self, lib: ctypes.CDLL) -> None:
        lib.pfcw_classify_plate.argtypes = [ctypes.c_void_p] + [I32] * 5 + [ctypes.c_void_p] * 2 + [I32] + \
            [ctypes.c_void_p] * 2
        lib.pfcw_classify_plate.restype = ctypes.c_int
        lib.pfcw_classify_pixels.argtypes = [ctypes.c_uint32, ctypes.c_void_p, ctypes.c_void_p]
        lib.pfcw_classify_pixels.restype = ctypes.c_int
        lib.pfcw_classify_plate_size.argtypes = [I32, ctypes.c_void_p]
        lib.pfcw_classify_plate_size.restype = ctypes.c_int
        lib.pfcw_classify_result_size.restype = ctypes.c_size_t
        assert lib.pfcw_classify_result_size() == kq.RESULT.bytes
        self.lib = lib

    def raw(self, roi: NDArray[np.uint8] | None, x0: int, y0: int, w: int, h: int, stride: int,
            corners: list[int] | None, box: Box | None, region: int,
            cam: tuple[int, int, int, int] | None, out: bool = True) -> tuple[int, bytes]:
        buf = ctypes.create_string_buffer(kq.RESULT.bytes)
        arr = None if roi is None else np.ascontiguousarray(roi)
        st = self.lib.pfcw_classify_plate(
            None if arr is None else arr.ctypes.data, x0, y0, w, h, stride,
            None if corners is None else (I32 * 8)(*corners), None if box is None else (I32 * 4)(*box), region,
            None if cam is None else (I32 * 4)(*cam), buf if out else None)
        return st, buf.raw

    def run(self, roi: NDArray[np.uint8], x0: int, y0: int, corners: list[int] | None, box: Box | None,
            region: int, cam: tuple[int, int, int, int] | None) -> bytes:
        h, w = roi.shape[:2]
        st, raw = self.raw(roi, x0, y0, w, h, 3 * w, corners, box, region, cam)
        assert st == int(np.frombuffer(raw[:4], "<i4")[0])
        return raw


@pytest.fixture(scope="module")
def c() -> CRunner:
    return CRunner(library())


def _first_difference(got: bytes, want: bytes) -> str | None:
    g, w = np.frombuffer(got, "<i4"), np.frombuffer(want, "<i4")
    for f, a, b in zip(kq.RESULT.fields, g, w, strict=True):
        if a != b:
            return f"{f.name}: C {a}, twin {b}"
    return None


def _assert_same(rows: list[tuple[str, bytes, bytes]]) -> None:
    for i, (name, got, want) in enumerate(rows):
        if got != want:
            pytest.fail(f"case {i} ({name}): first differing field {_first_difference(got, want)}")


def cam_q(cam: Camera) -> tuple[int, int, int, int]:
    return tuple(int(round(v * (1 << kq.Q_CAM))) for v in (cam.fx, cam.fy, cam.cx, cam.cy))  # type: ignore


def corners_q16(corners: NDArray[np.float64]) -> list[int]:
    return [int(v) for v in np.rint(np.asarray(corners, np.float64).reshape(-1) * (1 << kq.Q_POS))]


@dataclass
class Case:
    name: str
    frame: NDArray[np.uint8]
    roi: tuple[int, int, int, int]  # inclusive
    corners: list[int] | None
    box: Box | None
    region: str
    cam: Camera | None
    truth: str | None = None


def _roi_of(box: Box, frame: NDArray[np.uint8]) -> tuple[int, int, int, int] | None:
    H, W = frame.shape[:2]
    st, r, _ = cq.roi(box, W, H)
    return r if st == cq.OK else None


def run_twin(k: Case) -> kq.ClassifyQ:
    return kq.classify_from_frame(k.frame, k.roi, k.corners, k.box, REGIONS[k.region],
                                  None if k.cam is None else cam_q(k.cam))


def run_c(c: CRunner, k: Case) -> bytes:
    x0, y0, x1, y1 = k.roi
    return c.run(k.frame[y0:y1 + 1, x0:x1 + 1], x0, y0, k.corners, k.box, REGIONS[k.region],
                 None if k.cam is None else cam_q(k.cam))


def run_float(k: Case) -> tuple[str, float] | None:
    where = np.asarray(k.corners, np.float64).reshape(4, 2) / (1 << kq.Q_POS) if k.corners is not None else k.box
    try:
        return gc.classify_plate(k.frame, where, k.region, camera=k.cam)  # type: ignore[arg-type]
    except gc.PlateClassifyError:
        return None


def _modes(name: str, frame: NDArray[np.uint8], box: Box, corners: list[int] | None, cam: Camera,
           truth: str | None = None) -> list[Case]:
    r = _roi_of(box, frame)
    if r is None:
        return []
    out = [Case(f"{name} box", frame, r, None, box, "generic", None, truth)]
    if corners is not None:
        out += [Case(f"{name} quad+camera", frame, r, corners, None, "generic", cam, truth),
                Case(f"{name} quad", frame, r, corners, None, "generic", None, truth)]
    return out


@pytest.fixture(scope="module")
def suite_cases() -> list[Case]:
    """Every plate golden's DSP side reports on the default vector suite (dsp.json, camera eyeq3): its corners
    (Q16) with and without the camera, and its box."""
    from golden.detect import dsp_side
    from golden.locate.pipeline import locate_stages
    from sim.vectors import default_suite

    cam = preset("eyeq3")
    cases = []
    for vc in default_suite():
        out, _ = locate_stages(vc.rgb, None, vc.state)
        for i, d in enumerate(dsp_side(vc.rgb, out.records, camera=cam)):
            box = tuple(int(v) for v in d.bbox)
            cor = None if d.corners is None else corners_q16(d.corners)
            cases += _modes(f"{vc.name}#{i}", vc.rgb, box, cor, cam)  # type: ignore[arg-type]
    assert len(cases) > 60
    return cases


RANGES = [8.0, 15.0, 30.0]


@pytest.fixture(scope="module")
def render_cases() -> list[Case]:
    """Rendered plates of every type in golden/plates.py at three ranges (hd camera: about 115 to 20 px wide),
    turned by -8, 0, 8 degrees, with noise; the exact corners (Q16), the box around them."""
    from sim.scene import Effects, Scene, Vehicle, render

    cam = preset("hd")
    cases = []
    for i, key in enumerate(PLATES):
        for j, rng in enumerate(RANGES):
            v = Vehicle(rng, 0.3 * (j - 1), yaw_deg=8.0 * ((i + j) % 3 - 1), plate=key)
            fr = render(Scene(camera=cam, vehicles=(v,), effects=Effects(noise_sigma=2.0), seed=70 + 5 * i + j))
            cor = np.asarray(fr.truth.to_dict()["vehicles"][0]["corners_px"], dtype=np.float64)
            (x0, y0), (x1, y1) = np.floor(cor.min(axis=0) + 0.5), np.floor(cor.max(axis=0) + 0.5)
            cases += _modes(f"{key}@{rng}m", fr.image, (int(x0), int(y0), int(x1), int(y1)), corners_q16(cor),
                            cam, truth=key)
    return cases


@pytest.fixture(scope="module")
def random_cases(suite_cases: list[Case]) -> list[Case]:
    """Random quads (jittered around boxes) and boxes, some across the ROI's edge, in random regions."""
    rng = np.random.default_rng(2027)
    frames = list({id(k.frame): k.frame for k in suite_cases}.values())
    regions = list(REGIONS)
    cam = preset("eyeq3")
    out = []
    for n in range(240):
        fr = frames[n % len(frames)]
        H, W = fr.shape[:2]
        bw, bh = int(rng.integers(8, 200)), int(rng.integers(3, 80))
        x0, y0 = int(rng.integers(-bw // 3, W - bw // 2)), int(rng.integers(-bh // 3, H - bh // 2))
        box = (x0, y0, x0 + bw - 1, y0 + bh - 1)
        r = _roi_of(box, fr)
        if r is None:
            continue
        quad = np.array([[x0, y0], [x0 + bw, y0], [x0 + bw, y0 + bh], [x0, y0 + bh]], np.float64)
        quad += rng.normal(0.0, 0.08 * bh, (4, 2))
        reg = regions[n % len(regions)]
        kind = n % 3
        cor = corners_q16(quad) if kind else None
        out.append(Case(f"random {n}", fr, r, cor, None if cor else box, reg, cam if kind == 2 else None))
    return out


# ---------------------------------------------------------------- the table

def test_plates_yaml_is_current_with_golden_plates() -> None:
    assert kq.PLATES_YAML.read_text() == kq.plates_yaml(), "run: python -m golden.fixed.classify_q"
    assert TABLE.q("pose_plate").frac_bits == 24  # plates_yaml writes sizes in it
    for p in kq.plates_q():
        g = PLATES[p.key]
        assert abs(p.width / (1 << kq.Q_PLATE) - g.width_m) < 2**-24 and p.char_rgb == g.character_rgb
        assert p.colour == {"blue": kq.BLUE, "yellow": kq.YELLOW, "green": kq.GREEN, "white": kq.WHITE}[g.colour_class]


def test_table_holds_the_float_constants() -> None:
    for pc in PixelClass:
        assert TABLE.enum("classify_pixel").value(pc.name.lower()) == pc.value
    assert (kq.GRID_U, kq.GRID_V) == gc.GRID
    assert np.allclose([a / kq.DU for a in kq.GRID_A], np.linspace(0.10, 0.90, gc.GRID[0]), atol=1e-15)
    assert np.allclose([b / kq.DV for b in kq.GRID_B], np.linspace(0.15, 0.85, gc.GRID[1]), atol=1e-15)
    assert (kq.DARK_MAX, kq.WHITE_MIN, kq.WHITE_CHROMA) == (DARK_MAX, WHITE_MIN, WHITE_CHROMA)
    assert 1 / kq.WHITE_REL_INV == WHITE_REL
    assert {cls: (lo, hi) for cls, lo, hi in kq.BANDS} == {
        {"yellow": kq.YELLOW, "green": kq.GREEN, "blue": kq.BLUE}[k]: v for k, v in HUE_BANDS.items()}
    assert kq.W_COLOURED / kq.W_WHITE == gc.COLOURED_WEIGHT
    assert (kq.SIGMA_QUAD_PM, kq.SIGMA_CAMERA_PM, kq.SIGMA_BOX_PM) == tuple(
        round(1000 * s) for s in (gc.ASPECT_SIGMA_QUAD, gc.ASPECT_SIGMA_CAMERA, gc.ASPECT_SIGMA_BOX))
    assert kq.CHAR_SIGMA == gc.CHAR_SIGMA and kq.SHARE_FULL_PM == 500
    assert kq.LN2_Q30 == round(math.log(2) * 2**30)


def test_sample_points_are_goldens() -> None:
    """The exact rational grid rounds to the same pixels as golden's float grid (a frame whose pixels encode
    their own position)."""
    H, W = 300, 400
    yy, xx = np.mgrid[0:H, 0:W]
    img = np.stack([xx & 255, xx >> 8, yy & 255], axis=-1).astype(np.uint8)
    img[..., 1] |= (yy >> 8).astype(np.uint8) << 4
    rng = np.random.default_rng(3)

    def decode(pts: NDArray[np.uint8]) -> list[tuple[int, int]]:
        p = pts.astype(np.int64)
        return [(int(a) + 256 * (int(m) & 15), int(c) + 256 * (int(m) >> 4)) for a, m, c in p]

    differ = 0
    for _ in range(200):
        q = corners_q16(rng.uniform(5, 290, (4, 2)))
        g = decode(gc._samples(img, np.asarray(q, np.float64).reshape(4, 2) / (1 << kq.Q_POS), True))
        differ += sum(a != b for a, b in zip(kq.sample_points(q, None), g, strict=True))
        b = (int(rng.integers(0, 200)), int(rng.integers(0, 150)), 0, 0)
        box = (b[0], b[1], b[0] + int(rng.integers(0, 199)), b[1] + int(rng.integers(0, 149)))
        g = decode(gc._samples(img, np.asarray(box, np.float64), False))
        differ += sum(a != b for a, b in zip(kq.sample_points(None, box), g, strict=True))
    print(f"\nsample points: {differ} of {400 * kq.MAX_SAMPLES} differ from golden's (float ties)")
    assert differ <= 400 * kq.MAX_SAMPLES // 1000  # exact halves (box rows at v h = 7.5 + 5 j) that float misses


# ---------------------------------------------------------------- pixel classes

def test_pixel_classes_equal_golden_on_every_colour(c: CRunner) -> None:
    v = np.arange(1 << 24, dtype=np.uint32)
    rgb = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    out = np.empty(1 << 24, np.uint8)
    assert c.lib.pfcw_classify_pixels(1 << 24, rgb.ctypes.data, out.ctypes.data) == kq.OK
    step = 1 << 21
    for k in range(0, 1 << 24, step):
        twin = kq.pixel_classes(rgb[k:k + step])
        assert np.array_equal(twin, classify_pixels(rgb[k:k + step]).astype(np.uint8)), f"golden differs near {k}"
        assert np.array_equal(out[k:k + step], twin), f"C differs near {k}"
    some = rgb[:: 4099]
    assert [kq.pixel_class(*map(int, p)) for p in some] == list(kq.pixel_classes(some))


# ---------------------------------------------------------------- C == twin

def test_c_equals_twin_on_the_vector_suite(c: CRunner, suite_cases: list[Case]) -> None:
    _assert_same([(k.name, run_c(c, k), run_twin(k).to_bytes()) for k in suite_cases])
    print(f"\nvector suite: {len(suite_cases)} cases bit-exact")


def test_c_equals_twin_on_rendered_plates(c: CRunner, render_cases: list[Case]) -> None:
    _assert_same([(k.name, run_c(c, k), run_twin(k).to_bytes()) for k in render_cases])
    print(f"\nrendered: {len(render_cases)} cases bit-exact")


def test_c_equals_twin_on_random_quads_and_boxes(c: CRunner, random_cases: list[Case]) -> None:
    _assert_same([(k.name, run_c(c, k), run_twin(k).to_bytes()) for k in random_cases])
    st = {s: sum(run_twin(k).status == s for k in random_cases) for s in (kq.OK, kq.DEGENERATE, kq.OUT_OF_IMAGE)}
    print(f"\nrandom: {len(random_cases)} cases bit-exact, statuses {st}")
    assert st[kq.OK] > 100


# ---------------------------------------------------------------- twin against the float reference

def _loss(cases: list[Case]) -> tuple[int, int, int, float, list[float]]:
    agree = both = fail_same = 0
    errs: list[float] = []
    for k in cases:
        t, f = run_twin(k), run_float(k)
        if f is None or t.status != kq.OK:
            fail_same += (f is None) == (t.status != kq.OK)
            continue
        both += 1
        agree += t.key == f[0]
        if t.key == f[0]:
            errs.append(abs(t.confidence / (1 << kq.Q_CONF) - f[1]))
    return agree, both, fail_same, max(errs, default=0.0), errs


@pytest.mark.parametrize("which", ["suite", "render", "random"])
def test_twin_follows_the_float_reference(which: str, request: pytest.FixtureRequest) -> None:
    cases: list[Case] = request.getfixturevalue(f"{which}_cases")
    agree, both, fail_same, worst, errs = _loss(cases)
    failed = len(cases) - both
    print(f"\n{which}: key agreement {agree}/{both}, both failed {fail_same}/{failed}, confidence error "
          f"max {worst:.2e} mean {np.mean(errs) if errs else 0.0:.2e}")
    assert fail_same == failed
    # a disagreement is a float tie of a sample point (an exact half px in the twin) tipping a close vote
    assert agree >= both - max(1, both // 100)
    assert worst < 1e-4  # a few LSB of classify_conf (Q16: 1.5e-5)


def test_rendered_plates_are_their_type(render_cases: list[Case]) -> None:
    """With the camera, every rendered plate's type is found (jp and nhtsa share 2:1 white: the character colour
    decides)."""
    cam = [k for k in render_cases if k.cam is not None]
    right = sum(run_twin(k).key == k.truth for k in cam)
    print(f"\nrendered quad+camera: {right}/{len(cam)} of the true type")
    assert right >= len(cam) - 3


# ---------------------------------------------------------------- malformed inputs

def test_malformed_inputs_give_status_codes(c: CRunner) -> None:
    roi = np.full((40, 100, 3), (10, 60, 180), np.uint8)
    box = (10, 10, 89, 29)
    quad = corners_q16(np.array([[10, 10], [90, 10], [90, 30], [10, 30]], np.float64))
    cam = cam_q(preset("eyeq3"))
    ok = c.run(roi, 0, 0, None, box, 0, None)
    assert np.frombuffer(ok, "<i4")[0] == kq.OK
    bad = kq.BAD_INPUT
    # (C arguments, the twin's view or None where only the C can be wrong, expected status)
    rows = [
        ((None, 0, 0, 100, 40, 300, None, box, 0, None), None, bad),
        ((roi, 0, 0, 0, 40, 300, None, box, 0, None), None, bad),
        ((roi, 0, 0, 100, 40, 299, None, box, 0, None), None, bad),
        ((roi, 0, 0, 100, 40, 300, None, None, 0, None), None, bad),
        ((roi, 0, 0, 100, 40, 300, None, (50, 10, 40, 29), 0, None), (roi, 0, 0, None, (50, 10, 40, 29), 0, None), bad),
        ((roi, 0, 0, 100, 40, 300, None, box, 99, None), (roi, 0, 0, None, box, 99, None), bad),
        ((roi, 0, 0, 100, 40, 300, [kq.MAX_COORD + 1] + quad[1:], None, 0, None),
         (roi, 0, 0, [kq.MAX_COORD + 1] + quad[1:], None, 0, None), bad),
        ((roi, 0, 0, 100, 40, 300, quad, None, 0, (0,) + cam[1:]), (roi, 0, 0, quad, None, 0, (0,) + cam[1:]), bad),
        ((roi, 0, 0, 100, 40, 300, quad, None, 0, (cam[0], 1 << 16, cam[2], cam[3])),
         (roi, 0, 0, quad, None, 0, (cam[0], 1 << 16, cam[2], cam[3])), bad),  # y = (v - cy) fx / fy too large
        ((roi, 500, 500, 100, 40, 300, None, box, 0, None), (roi, 500, 500, None, box, 0, None), kq.OUT_OF_IMAGE),
        ((roi, 0, 0, 100, 40, 300, quad[:2] * 4, None, 0, None), (roi, 0, 0, quad[:2] * 4, None, 0, None),
         kq.DEGENERATE),
        ((roi, 0, 0, 100, 40, 300, quad[:2] * 4, None, 0, cam), (roi, 0, 0, quad[:2] * 4, None, 0, cam),
         kq.DEGENERATE),
        ((roi, 0, 0, 100, 40, 300, quad[:4] + quad[2:4] * 2, None, 0, cam),
         (roi, 0, 0, quad[:4] + quad[2:4] * 2, None, 0, cam), kq.DEGENERATE),
    ]
    for i, (args, targs, want) in enumerate(rows):
        st, raw = c.raw(*args)  # type: ignore[arg-type]
        assert st == want, f"row {i}: status {st}, want {want}"
        assert np.frombuffer(raw, "<i4")[0] == want and not np.frombuffer(raw, "<i4")[1:-1].any(), f"row {i}"
        if targs is not None:
            assert kq.classify_plate(*targs).to_bytes() == raw, f"row {i}: twin differs"  # type: ignore[arg-type]
    # a camera given with a box is not used (golden ignores it); the float reference fails the same way
    assert c.raw(roi, 0, 0, 100, 40, 300, None, box, 0, (0, 0, 0, 0))[1] == ok
    assert c.raw(roi, 0, 0, 100, 40, 300, None, box, 0, None, out=False)[0] == bad
    with pytest.raises(gc.PlateClassifyError):
        gc.classify_plate(roi, box, "xx")
    with pytest.raises(gc.PlateClassifyError), np.errstate(invalid="ignore", divide="ignore"):
        gc.classify_plate(roi, np.array([[10, 10]] * 4, np.float64), camera=preset("eyeq3"))
    assert c.lib.pfcw_classify_pixels(3, None, None) == bad and c.lib.pfcw_classify_pixels(0, None, None) == kq.OK


def test_plate_sizes_for_the_pose(c: CRunner) -> None:
    out = (I32 * 2)()
    for p in kq.plates_q():
        assert c.lib.pfcw_classify_plate_size(p.index, out) == kq.OK
        assert (out[0], out[1]) == (p.width, p.height)
        assert (out[0], out[1]) == (round(PLATES[p.key].width_m * 2**24), round(PLATES[p.key].height_m * 2**24))
    assert c.lib.pfcw_classify_plate_size(len(kq.plates_q()), out) == kq.BAD_INPUT
    assert c.lib.pfcw_classify_plate_size(-1, out) == kq.BAD_INPUT
    assert c.lib.pfcw_classify_plate_size(0, None) == kq.BAD_INPUT


SAN_SCRIPT = """
import ctypes, sys
import numpy as np
sys.path.insert(0, {root!r})
sys.path.insert(0, {root!r} + "/tests")
import test_fw_classify as t
from golden.fixed import classify_q as kq
from golden.camera import preset
c = t.CRunner(ctypes.CDLL({lib!r}))
rng = np.random.default_rng(5)
cam = t.cam_q(preset("eyeq3"))
frame = rng.integers(0, 256, (120, 200, 3), dtype=np.uint8)
frame[40:80, 30:170] = (20, 60, 190)
for n in range(150):
    bw, bh = int(rng.integers(1, 220)), int(rng.integers(1, 90))
    x0, y0 = int(rng.integers(-60, 200)), int(rng.integers(-40, 120))
    box = (x0, y0, x0 + bw - 1, y0 + bh - 1)
    r = t._roi_of(box, frame)
    if r is None:
        continue
    q = np.array([[x0, y0], [x0 + bw, y0], [x0 + bw, y0 + bh], [x0, y0 + bh]], np.float64)
    q += rng.normal(0.0, 3.0, (4, 2))
    for cor, cm in ((None, None), (t.corners_q16(q), None), (t.corners_q16(q), cam)):
        k = t.Case(str(n), frame, r, cor, None if cor else box, "generic", None)
        x0r, y0r, x1r, y1r = r
        roi = frame[y0r:y1r + 1, x0r:x1r + 1]
        got = c.run(roi, x0r, y0r, cor, None if cor else box, 0, cm)
        want = kq.classify_plate(roi, x0r, y0r, cor, None if cor else box, 0, cm).to_bytes()
        assert got == want, (n, t._first_difference(got, want))
print("ok")
"""


def test_sanitizer_build_is_clean() -> None:
    """ASan + UBSan build (firmware/Makefile host-san) on random boxes and quads over a noise frame with a
    plate, in a child process (the sanitizer runtime must be preloaded); C == twin there too."""
    run_san_script(SAN_SCRIPT)

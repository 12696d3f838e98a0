"""Rank in fixed point (firmware/src/rank.c + charrow.c, twins golden/fixed/rank_q.py + charrow_q.py), as a
specification:

- pfcw_rank_score (score_candidate of one record, corner fits included) equals its twin byte for byte (the
  rank_score message and the kept corners_result) on every candidate record of the vector suite, given the whole
  frame and given only the link's window (the candidate's pfcw_corners_roi rectangle); the Cortex-M4F build on
  QEMU's netduinoplus2 gives the same bytes; the twin follows golden.plate.rank.score_candidate (same decision
  and plate box on every candidate it scores, terms within half a Q16 step but where golden's small-box retry
  with a wider corner margin fits and the firmware's fixed-margin corner ROI cannot); the selection
  (pfcw_rank_select) and the frame's plates with the overlap merge (pfcw_rank_plates) equal the twin and golden
  (rank_candidates, detect.dsp_side) where golden picks nothing beyond the corner work area;
- the colour classes equal golden.plate.colour on all 2^24 colours (C == twin) and on every 5th (twin == float);
  ramps, aspect (ln, exp), character evidence, total, decision: C == twin, losses against the float printed;
- firmware/src/charrow.c equals its twin golden/fixed/charrow_q.py byte for byte (the rank_charrow message, and
  the band_transitions / stroke_extrema values) on every candidate record of every frame of the default vector
  suite (the ROI golden.plate.rank.score_candidate searches: the box grown by its corner margins), on random
  boxes in noise and plate-like grids, and on malformed inputs (status codes);
- the twin equals the float reference golden/plate/charrow.py (char_row, band_transitions, stroke_extrema) on
  those candidates: n_chars, row box, median height, polarity, transitions and stroke counts; the counts of
  differing cases are printed and must be zero on the suite (they can only arise where float rounding decides:
  see the twin's docstring);
- the integer fractions of golden/formats/dsp/rank.yaml are the float constants of golden.plate.charrow.
Speed: the twin is vectorised where exact (labelling by cv2, renumbered); each case runs once (module fixtures).
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np
import pytest
from numpy.typing import NDArray

from golden.fixed import charrow_q as q
from golden.formats import TABLE
from golden.locate.pipeline import locate_stages
from golden.plate import charrow as gc
from golden.plate.rank import RankParams, _grey, _grown
from sim.fw.harness import case_main, px_case_table, run_case_table, run_san_script, tools_missing
from sim.fw.host import library
from sim.vectors import default_suite

I32 = ctypes.c_int32
FIELDS = [f.name for f in q.RESULT.fields]
Box = tuple[int, int, int, int]


def _bind(lib: ctypes.CDLL) -> ctypes.CDLL:
    lib.pfcw_charrow_row.argtypes = [ctypes.c_void_p] + [I32] * 7 + [ctypes.c_void_p, ctypes.c_void_p]
    lib.pfcw_charrow_row.restype = ctypes.c_int
    for name in ("pfcw_charrow_band_transitions", "pfcw_charrow_stroke_extrema"):
        fn = getattr(lib, name)
        fn.argtypes = [ctypes.c_void_p] + [I32] * 3 + [ctypes.c_void_p, ctypes.c_void_p]
        fn.restype = ctypes.c_int
    lib.pfcw_charrow_work_size.restype = ctypes.c_size_t
    lib.pfcw_charrow_result_size.restype = ctypes.c_size_t
    return lib


class CRunner:
    def __init__(self, lib: ctypes.CDLL) -> None:
        self.lib = lib
        assert lib.pfcw_charrow_result_size() == q.RESULT.bytes
        self.work = ctypes.create_string_buffer(lib.pfcw_charrow_work_size())
        self.out = ctypes.create_string_buffer(q.RESULT.bytes)
        self.value = I32()

    def row(self, rgb: NDArray[np.uint8], box: Box) -> tuple[int, bytes]:
        rgb = np.ascontiguousarray(rgb)
        h, w = rgb.shape[:2]
        st = self.lib.pfcw_charrow_row(rgb.ctypes.data, w, h, 3 * w, *box, self.work, self.out)
        return st, self.out.raw

    def scalar(self, name: str, rgb: NDArray[np.uint8]) -> tuple[int, int]:
        rgb = np.ascontiguousarray(rgb)
        h, w = rgb.shape[:2]
        st = getattr(self.lib, f"pfcw_charrow_{name}")(rgb.ctypes.data, w, h, 3 * w, self.work,
                                                        ctypes.byref(self.value))
        return st, self.value.value


@pytest.fixture(scope="module")
def c() -> CRunner:
    return CRunner(_bind(library()))


@dataclass
class Case:
    name: str
    rgb: NDArray[np.uint8]  # the search ROI's pixels
    box: Box  # the candidate box in ROI coordinates
    twin: q.CharRowQ


def _first_difference(got: bytes, want: bytes) -> str | None:
    a, b = np.frombuffer(got, "<i4"), np.frombuffer(want, "<i4")
    diff = np.nonzero(a != b)[0]
    return None if diff.size == 0 else f"field {FIELDS[diff[0]]}: C {a[diff[0]]}, twin {b[diff[0]]}"


def _search_roi(frame: NDArray[np.uint8], box: Box) -> tuple[NDArray[np.uint8], Box] | None:
    """What golden.plate.rank.score_candidate searches: the clipped box grown by the corner margins."""
    p = RankParams()
    H, W = frame.shape[:2]
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(W - 1, box[2]), min(H - 1, box[3])
    if x1 - x0 + 1 < p.min_w or y1 - y0 + 1 < p.min_h:
        return None
    gx0, gy0, gx1, gy1 = _grown((x0, y0, x1, y1), p.corners.margin_x, p.corners.margin_y, (W, H))
    return (np.ascontiguousarray(frame[gy0:gy1 + 1, gx0:gx1 + 1]), (x0 - gx0, y0 - gy0, x1 - gx0, y1 - gy0))


@dataclass
class Frame:
    name: str
    rgb: NDArray[np.uint8]
    boxes: list[Box]
    areas: list[int]
    records: list[object]


@pytest.fixture(scope="module")
def suite_frames() -> list[Frame]:
    frames = []
    for vc in default_suite():
        out, _ = locate_stages(vc.rgb, None, vc.state)
        frames.append(Frame(vc.name, vc.rgb, [(r.x0, r.y0, r.x1, r.y1) for r in out.records],
                            [int(r.area) for r in out.records], list(out.records)))
    return frames


@pytest.fixture(scope="module")
def suite_cases(suite_frames: list[Frame]) -> list[Case]:
    """Every candidate record of every frame of the default vector suite that rank scores (not TOO_SMALL)."""
    cases = []
    for fr in suite_frames:
        for i, box in enumerate(fr.boxes):
            s = _search_roi(fr.rgb, box)
            if s is not None:
                cases.append(Case(f"{fr.name}#{i}", s[0], s[1], q.row(*s)))
    assert len(cases) > 500
    return cases


@pytest.fixture(scope="module")
def random_cases() -> list[Case]:
    """Random boxes in noise, in plate-like grids of dark bars (rows of characters) and in flat images."""
    rng = np.random.default_rng(5)
    cases = []
    for k in range(150):
        h, w = int(rng.integers(4, 140)), int(rng.integers(6, 260))
        kind = k % 3
        if kind == 0:
            img = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
        elif kind == 1:
            img = np.full((h, w, 3), 210, np.uint8)
            ch, pitch = max(5, h // 3), max(4, int(rng.integers(4, 16)))
            y = h // 3
            for x in range(2, w - 4, pitch):
                img[y:y + ch, x:x + max(2, pitch * 2 // 3)] = rng.integers(0, 60)
            img = np.clip(img.astype(int) + rng.integers(-12, 13, img.shape), 0, 255).astype(np.uint8)
        else:
            img = np.full((h, w, 3), int(rng.integers(0, 256)), np.uint8)
        x0, y0 = int(rng.integers(0, w)), int(rng.integers(0, h))
        box = (x0, y0, int(rng.integers(x0, w)), int(rng.integers(y0, h)))
        cases.append(Case(f"random#{k}", img, box, q.row(img, box)))
    return cases


def test_table_holds_the_float_constants() -> None:
    C = TABLE.const
    for name in ("MIN_HEIGHT", "MAX_HEIGHT", "CENTRE_SLACK", "MIN_WIDTH", "MAX_WIDTH", "MIN_FILL", "HEIGHT_RATIO",
                 "PITCH_MIN", "PITCH_MAX", "STEP_DY", "MIN_MEDIAN_WIDTH", "MIDDLE", "STROKE_REL"):
        assert C(f"RANK_{name}_NUM") / C(f"RANK_{name}_DEN") == getattr(gc, name), name
    assert C("RANK_N_LEVELS") == gc.N_LEVELS and C("RANK_MIN_HEIGHT_PX") == gc.MIN_HEIGHT_PX
    assert C("RANK_MAX_BLOBS") == gc.MAX_BLOBS and C("RANK_MAX_SEARCH_HEIGHT") == gc.MAX_SEARCH_HEIGHT
    assert C("RANK_MIN_TRANSITIONS") == gc.MIN_TRANSITIONS and C("RANK_STROKE_MIN_LEVELS") == gc.STROKE_MIN_LEVELS


def _assert_c_equals_twin(c: CRunner, cases: list[Case]) -> None:
    for i, cs in enumerate(cases):
        st, raw = c.row(cs.rgb, cs.box)
        assert st == cs.twin.status, f"case {i} ({cs.name}): status C {st}, twin {cs.twin.status}"
        d = _first_difference(raw, cs.twin.pack())
        assert d is None, f"case {i} ({cs.name}): {d}"
        x0, y0, x1, y1 = cs.box
        box = cs.rgb[y0:y1 + 1, x0:x1 + 1]
        g = q.grey(box)
        for name, twin in (("band_transitions", q.band_transitions), ("stroke_extrema", q.stroke_extrema)):
            got = c.scalar(name, box)
            assert got == (q.OK, twin(g)), f"case {i} ({cs.name}): {name} C {got}, twin {twin(g)}"


def test_c_equals_twin_on_every_vector_suite_candidate(c: CRunner, suite_cases: list[Case]) -> None:
    _assert_c_equals_twin(c, suite_cases)
    rows = sum(cs.twin.n_chars > 0 for cs in suite_cases)
    print(f"\n{len(suite_cases)} suite candidates bit-exact ({rows} with a row; search factors "
          f"{sorted({cs.twin.factor for cs in suite_cases})}, at most {max(cs.twin.labels for cs in suite_cases)} "
          f"labels of {q.MAX_LABELS})")


def test_c_equals_twin_on_random_boxes(c: CRunner, random_cases: list[Case]) -> None:
    _assert_c_equals_twin(c, random_cases)
    print(f"\n{len(random_cases)} random cases bit-exact ({sum(cs.twin.n_chars > 0 for cs in random_cases)} rows)")


def _beyond_search_area(cs: Case) -> bool:
    """The search image (block means of tall boxes) exceeds the work area: RANK_MAX_ROI_W wide or
    RANK_MAX_SEARCH_PIXELS (the link's ROI limit: no larger ROI reaches the DSP)."""
    h, w = cs.rgb.shape[:2]
    f = max(1, (cs.box[3] - cs.box[1] + 1) // q.MAX_SEARCH_HEIGHT)
    return w // f > q.MAX_ROI_W or (w // f) * (h // f) > q.MAX_SEARCH_PIXELS


def test_twin_equals_the_float_reference_on_the_vector_suite(suite_cases: list[Case]) -> None:
    """Within the work area; TOO_LARGE exactly beyond it (the float has no limit)."""
    one = 1 << q.Q_COUNT
    bad: dict[str, list[str]] = {k: [] for k in ("n_chars", "box", "height", "polarity", "transitions", "strokes")}
    beyond = [cs for cs in suite_cases if _beyond_search_area(cs)]
    assert [cs.name for cs in suite_cases if cs.twin.status == q.TOO_LARGE] == [cs.name for cs in beyond]
    for cs in suite_cases:
        if cs.twin.status == q.TOO_LARGE:
            continue
        ref = gc.char_row(_grey(cs.rgb), cs.box)
        t = cs.twin
        if t.n_chars != ref.n_chars:
            bad["n_chars"].append(cs.name)
        if (t.x0, t.y0, t.x1, t.y1) != (ref.box or (0, 0, -1, -1)):
            bad["box"].append(cs.name)
        if t.height != ref.height * one:
            bad["height"].append(cs.name)
        if t.polarity != ref.polarity:
            bad["polarity"].append(cs.name)
        if t.transitions != ref.transitions * one:
            bad["transitions"].append(cs.name)
        x0, y0, x1, y1 = cs.box
        g = _grey(cs.rgb[y0:y1 + 1, x0:x1 + 1])
        if q.stroke_extrema(g) != gc.stroke_extrema(g) * one:
            bad["strokes"].append(cs.name)
    print(f"\ntwin vs float on {len(suite_cases) - len(beyond)} candidates ({len(beyond)} beyond the work area), "
          "differing: "
          + ", ".join(f"{k} {len(v)}" for k, v in bad.items()))
    assert all(not v for v in bad.values()), {k: v[:5] for k, v in bad.items() if v}


def test_malformed_inputs_give_status_codes(c: CRunner) -> None:
    lib = c.lib
    img = np.full((20, 40, 3), 128, np.uint8)
    ptr = img.ctypes.data
    BAD, OK = q.BAD_INPUT, q.OK
    assert lib.pfcw_charrow_row(None, 40, 20, 120, 0, 0, 39, 19, c.work, c.out) == BAD
    assert lib.pfcw_charrow_row(ptr, 40, 20, 120, 0, 0, 39, 19, None, c.out) == BAD
    assert lib.pfcw_charrow_row(ptr, 40, 20, 120, 0, 0, 39, 19, c.work, None) == BAD
    for args in [(40, 20, 119, 0, 0, 39, 19), (40, 20, 120, 5, 0, 4, 19), (40, 20, 120, 0, 0, 40, 19),
                 (40, 20, 120, -1, 0, 39, 19), (40, 20, 120, 0, 3, 39, 2), (0, 20, 120, 0, 0, 0, 19),
                 (40, 0, 120, 0, 0, 39, 0)]:
        assert lib.pfcw_charrow_row(ptr, *args, c.work, c.out) == BAD, args
        assert np.frombuffer(c.out.raw, "<i4")[0] == BAD
        assert q.row(img[:max(1, args[1]), :max(1, args[0])], args[3:]).status == BAD or args[:3] != (40, 20, 120)
    st, raw = c.row(img, (0, 0, 39, 19))
    assert st == OK and raw == q.row(img, (0, 0, 39, 19)).pack()  # flat: no texture, no row, OK
    # a search image beyond the work area (wide and not tall enough for block means): TOO_LARGE, as the twin says
    wide = np.zeros((60, 1100, 3), np.uint8)
    st, raw = c.row(wide, (0, 0, 1099, 59))
    assert st == q.TOO_LARGE and raw == q.row(wide, (0, 0, 1099, 59)).pack()
    # isolated dots (a new label every other pixel of every other row): TOO_MANY_LABELS, as the twin says
    dots = np.full((60, 120, 3), 255, np.uint8)  # 1800 labels, within RANK_MAX_SEARCH_PIXELS
    dots[1::2, 1::2] = 0
    st, raw = c.row(dots, (0, 0, 119, 59))
    tw = q.row(dots, (0, 0, 119, 59))
    assert st == q.TOO_MANY_LABELS == tw.status and raw == tw.pack()
    for name in ("band_transitions", "stroke_extrema"):
        fn = getattr(lib, f"pfcw_charrow_{name}")
        v = I32()
        assert fn(None, 40, 20, 120, c.work, ctypes.byref(v)) == BAD
        assert fn(ptr, 40, 20, 119, c.work, ctypes.byref(v)) == BAD
        assert fn(ptr, 0, 20, 120, c.work, ctypes.byref(v)) == BAD
        assert fn(ptr, 40, 20, 120, None, ctypes.byref(v)) == BAD
        assert fn(ptr, 40, 20, 120, c.work, None) == BAD
        assert fn(ptr, 3, 1, 9, c.work, ctypes.byref(v)) == OK and v.value == 0  # below 4 x 2: no band


SAN_SCRIPT = """
import ctypes, sys
import numpy as np
sys.path.insert(0, {root!r})
from golden.fixed import charrow_q as q
lib = ctypes.CDLL({lib!r})
I32 = ctypes.c_int32
lib.pfcw_charrow_row.argtypes = [ctypes.c_void_p] + [I32] * 7 + [ctypes.c_void_p, ctypes.c_void_p]
lib.pfcw_charrow_stroke_extrema.argtypes = [ctypes.c_void_p] + [I32] * 3 + [ctypes.c_void_p, ctypes.c_void_p]
lib.pfcw_charrow_band_transitions.argtypes = lib.pfcw_charrow_stroke_extrema.argtypes
lib.pfcw_charrow_work_size.restype = ctypes.c_size_t
work = ctypes.create_string_buffer(lib.pfcw_charrow_work_size())
out = ctypes.create_string_buffer(q.RESULT.bytes)
v = I32()
rng = np.random.default_rng(9)
imgs = [rng.integers(0, 256, (int(rng.integers(2, 120)), int(rng.integers(4, 300)), 3), dtype=np.uint8)
        for _ in range(40)]
dots = np.full((70, 200, 3), 255, np.uint8); dots[1::2, 1::2] = 0
grid = np.full((100, 260, 3), 220, np.uint8)
for x in range(10, 250, 18): grid[30:70, x:x + 10] = 20
for img in imgs + [dots, grid]:
    h, w = img.shape[:2]
    for box in [(0, 0, w - 1, h - 1), (w // 4, h // 4, (3 * w) // 4, (3 * h) // 4)]:
        buf = np.ascontiguousarray(img)
        lib.pfcw_charrow_row(buf.ctypes.data, w, h, 3 * w, *box, work, out)
        assert out.raw == q.row(buf, box).pack(), box
        lib.pfcw_charrow_stroke_extrema(buf.ctypes.data, w, h, 3 * w, work, ctypes.byref(v))
        lib.pfcw_charrow_band_transitions(buf.ctypes.data, w, h, 3 * w, work, ctypes.byref(v))
from golden.fixed import rank_q as rq
lib.pfcw_rank_score.argtypes = [ctypes.c_void_p] + [I32] * 12 + [ctypes.c_void_p, ctypes.c_void_p]
lib.pfcw_rank_work_size.restype = ctypes.c_size_t
lib.pfcw_rank_score_size.restype = ctypes.c_size_t
rwork = ctypes.create_string_buffer(lib.pfcw_rank_work_size())
rout = ctypes.create_string_buffer(lib.pfcw_rank_score_size())
for img in imgs[:10] + [dots, grid]:
    h, w = img.shape[:2]
    buf = np.ascontiguousarray(img)
    for box in [(2, 2, w - 3, h - 3), (w // 4, h // 3, (3 * w) // 4, (2 * h) // 3), (-5, -5, w // 2, h + 4)]:
        lib.pfcw_rank_score(buf.ctypes.data, 0, 0, w, h, 3 * w, w, h, *box, -1, rwork, rout)
        assert rout.raw == rq.score(buf, box, -1).pack(), box
print("ok")
"""


def test_sanitizer_build_is_clean() -> None:
    """ASan + UBSan build (firmware/Makefile host-san) on random images, isolated dots and a bar grid, in a child
    process (the sanitizer runtime must be preloaded); C == twin there too."""
    run_san_script(SAN_SCRIPT)


# ---------------------------------------------------------------- terms, decision, selection (rank.c, rank_q.py)

def _bind_rank(lib: ctypes.CDLL) -> ctypes.CDLL:
    I64 = ctypes.c_int64
    lib.pfcw_rank_ramp.argtypes, lib.pfcw_rank_ramp.restype = [I64, I64, I32, I32], I32
    lib.pfcw_rank_chars_evidence.argtypes, lib.pfcw_rank_chars_evidence.restype = [I32], I32
    lib.pfcw_rank_ln_ratio.argtypes, lib.pfcw_rank_ln_ratio.restype = [I64, I64], I64
    lib.pfcw_rank_exp_neg.argtypes, lib.pfcw_rank_exp_neg.restype = [I64], I64
    lib.pfcw_rank_aspect.argtypes, lib.pfcw_rank_aspect.restype = [I32, I32], I32
    lib.pfcw_rank_classify.argtypes, lib.pfcw_rank_classify.restype = [I32, I32, I32], ctypes.c_int
    lib.pfcw_rank_classify_pixels.argtypes, lib.pfcw_rank_classify_pixels.restype = [ctypes.c_void_p, I32,
                                                                                      ctypes.c_void_p], None
    lib.pfcw_rank_colour_counts.argtypes = [ctypes.c_void_p, I32, I32, I32, ctypes.c_void_p]
    lib.pfcw_rank_colour_counts.restype = I32
    lib.pfcw_rank_total.argtypes, lib.pfcw_rank_total.restype = [ctypes.c_void_p], I32
    lib.pfcw_rank_is_plate.argtypes, lib.pfcw_rank_is_plate.restype = [I32], I32
    lib.pfcw_rank_select.argtypes = [ctypes.c_void_p, ctypes.c_void_p, I32, I32, ctypes.c_void_p]
    lib.pfcw_rank_select.restype = I32
    return lib


@pytest.fixture(scope="module")
def rk() -> ctypes.CDLL:
    return _bind_rank(library())


def test_rank_table_holds_the_float_parameters() -> None:
    import math

    from golden.plate import colour as gcol
    p, C = RankParams(), TABLE.const
    pm = {"W_CHAR": p.w_char, "W_BORDER": p.w_border, "W_COLOUR": p.w_colour, "W_TRANSITIONS": p.w_transitions,
          "W_ASPECT": p.w_aspect, "W_FILL": p.w_fill, "ASPECT_LO": p.aspect_range[0], "ASPECT_HI": p.aspect_range[1],
          "ASPECT_SPREAD": 0.35, "CHARS_MISS": 0.4, "TRANSITIONS_NONE": p.transitions_none,
          "TRANSITIONS_FULL": p.transitions_full, "SMALL_STROKES_NONE": p.small_strokes[0],
          "SMALL_STROKES_FULL": p.small_strokes[1], "UNFITTED_STROKES_NONE": p.small_strokes_unfitted[0],
          "UNFITTED_STROKES_FULL": p.small_strokes_unfitted[1], "COLOUR_NONE": 0.1, "COLOUR_FULL": 0.5,
          "FILL_NONE": 0.15, "FILL_FULL": 0.5, "MIN_CHAR": p.min_char, "MIN_SCORE": 0.35, "REL_THRESHOLD": 0.5,
          "WHITE_REL": gcol.WHITE_REL}
    for k, v in pm.items():
        assert C(f"RANK_{k}_PM") == round(1000 * v) and abs(C(f"RANK_{k}_PM") - 1000 * v) < 1e-9, k
    assert (C("RANK_CHARS_LO"), C("RANK_CHARS_HI")) == p.chars_range
    assert (C("RANK_DARK_MAX"), C("RANK_WHITE_MIN"), C("RANK_WHITE_CHROMA")) == (gcol.DARK_MAX, gcol.WHITE_MIN,
                                                                                gcol.WHITE_CHROMA)
    for name, (lo, hi) in gcol.HUE_BANDS.items():
        assert (C(f"RANK_{name.upper()}_LO_DEG"), C(f"RANK_{name.upper()}_HI_DEG")) == (lo, hi)
    assert C("RANK_LN2_Q30") == round(math.log(2) * 2**30)
    sig = __import__("inspect").signature(__import__("golden.plate.rank", fromlist=["x"]).rank_candidates)
    assert sig.parameters["min_score"].default == 0.35 and sig.parameters["rel_threshold"].default == 0.5


def test_colour_classes_of_every_8bit_colour(rk: ctypes.CDLL) -> None:
    """C == twin on all 2^24 colours, twin == golden.plate.colour.classify_pixels on a fifth of them (the hue
    bands as exact integers)."""
    from golden.fixed import rank_q as rq
    from golden.plate import colour as gcol
    v = np.arange(1 << 24, dtype=np.uint32)
    rgb = np.ascontiguousarray(np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], -1).astype(np.uint8))
    out = np.zeros(1 << 24, np.uint8)
    rk.pfcw_rank_classify_pixels(rgb.ctypes.data, 1 << 24, out.ctypes.data)
    tw = rq.classify_pixels(rgb)
    first = np.flatnonzero(out != tw)
    assert first.size == 0, f"colour {first[0]:06x}: C {out[first[0]]}, twin {tw[first[0]]}"
    ref = gcol.classify_pixels(rgb[::5])  # every 5th colour here (all 2^24 agree too: a 6 s run)
    first = np.flatnonzero(tw[::5] != ref)
    assert first.size == 0, f"colour {5 * first[0]:06x}: twin {tw[5 * first[0]]}, float {ref[first[0]]}"
    rng = np.random.default_rng(3)
    for i in rng.integers(0, 1 << 24, 3000):
        r, g, b = (int(x) for x in rgb[i])
        assert rq.classify(r, g, b) == tw[i] == rk.pfcw_rank_classify(r, g, b)
    print("\n2^24 colours: C == twin; every 5th: twin == float")


def test_scalar_terms_c_equal_twin_and_follow_the_float(rk: ctypes.CDLL) -> None:
    import math

    from golden.fixed import rank_q as rq
    from golden.plate.rank import _chars_evidence, _ramp, _range_evidence
    one = rq.ONE
    worst_aspect = 0.0
    for pw in range(1, 400, 3):
        for ph in range(1, 130, 2):
            a = rq.aspect(pw, ph)
            assert rk.pfcw_rank_aspect(pw, ph) == a, (pw, ph)
            worst_aspect = max(worst_aspect, abs(a / one - _range_evidence(pw / ph, 1.5, 6.5)))
    assert rk.pfcw_rank_aspect(0, 5) == rq.aspect(0, 5) == 0 and rk.pfcw_rank_aspect(5, 5000) == 0
    for n in range(-2, 30):
        assert rk.pfcw_rank_chars_evidence(n) == rq.chars_evidence(n)
        assert abs(rq.chars_evidence(n) / one - _chars_evidence(n, 4, 12)) <= 0.5 / one
    rng = np.random.default_rng(4)
    worst_ln = worst_exp = worst_ramp = 0.0
    for _ in range(3000):
        q = int(rng.integers(1, 1 << 20))
        p = q + int(rng.integers(0, 1 << 31))
        p = min(p, (1 << 32) - 1)
        ln = rq.ln_ratio(p, q)
        assert rk.pfcw_rank_ln_ratio(p, q) == ln, (p, q)
        worst_ln = max(worst_ln, abs(ln / 2**30 - math.log(p / q)))
        y = int(rng.integers(0, 40 << 30))
        e = rq.exp_neg(y)
        assert rk.pfcw_rank_exp_neg(y) == e, y
        worst_exp = max(worst_exp, abs(e / 2**30 - math.exp(-y / 2**30)))
        num, den = int(rng.integers(-(1 << 24), 1 << 24)), int(rng.integers(1, 1 << 24))
        lo = int(rng.integers(0, 5000))
        hi = lo + int(rng.integers(1, 10000))
        r = rq.ramp(num, den, lo, hi)
        assert rk.pfcw_rank_ramp(num, den, lo, hi) == r
        worst_ramp = max(worst_ramp, abs(r / one - _ramp(num / den, lo / 1000, hi / 1000)))
        terms = [int(v) for v in rng.integers(0, one + 1, 6)]
        assert rk.pfcw_rank_total((I32 * 6)(*terms)) == rq.total(terms)
        e_char = int(rng.integers(0, one + 1))
        assert rk.pfcw_rank_is_plate(e_char) == int(rq.is_plate(e_char))
    for bad in [(0, 1), (1, 0), (3, 4), (1 << 32, 1)]:
        assert rk.pfcw_rank_ln_ratio(*bad) == rq.ln_ratio(*bad) == 0
    assert rk.pfcw_rank_exp_neg(-1) == rq.exp_neg(-1) == 0
    assert rk.pfcw_rank_is_plate(one // 2) == 1 and rk.pfcw_rank_is_plate(one // 2 - 1) == 0
    print(f"\nfixed vs float: aspect {worst_aspect:.2e}, ln {worst_ln:.2e}, exp {worst_exp:.2e}, ramp {worst_ramp:.2e}")
    assert worst_aspect < 1.0 / one and worst_ln < 1e-8 and worst_exp < 1e-8 and worst_ramp <= 0.5 / one + 1e-12


def test_selection_c_equals_twin_and_golden_order(rk: ctypes.CDLL) -> None:
    from golden.fixed import rank_q as rq
    rng = np.random.default_rng(6)
    order = (I32 * rq.MAX_CANDIDATES)()
    for k in range(2000):
        n = int(rng.integers(0, rq.MAX_CANDIDATES + 1))
        totals = [int(v) for v in rng.integers(0, rq.ONE + 1, n)]
        if k % 3 == 0 and n:  # ties and values at the thresholds
            totals = [int(v) for v in rng.choice([0, 22937, 22938, 32768, 45875, 45876, 65536], n)]
        plate = [int(v) for v in rng.integers(0, 2, n)]
        mp = int(rng.integers(1, 9))
        got = rk.pfcw_rank_select((I32 * max(1, n))(*totals), (I32 * max(1, n))(*plate), n, mp, order)
        want = rq.select(totals, [bool(p) for p in plate], mp)
        assert list(order[:got]) == want, (k, totals, plate, mp)
        # golden's rule on the same totals as floats
        idx = sorted((i for i in range(n) if plate[i]), key=lambda i: (-totals[i], i))
        if idx:
            cut = max(0.35, 0.5 * totals[idx[0]] / rq.ONE)
            assert want == [i for i in idx if totals[i] / rq.ONE >= cut][:mp]
    z = (I32 * 1)(0)
    assert rk.pfcw_rank_select(None, z, 0, 1, order) == -1
    assert rk.pfcw_rank_select(z, z, rq.MAX_CANDIDATES + 1, 1, order) == -1
    assert rk.pfcw_rank_select(z, z, 1, 0, order) == -1
    assert rk.pfcw_rank_colour_counts(None, 4, 4, 12, order) == -1
    px = np.zeros((4, 4, 3), np.uint8)
    assert rk.pfcw_rank_colour_counts(px.ctypes.data, 4, 4, 11, order) == -1
    assert rk.pfcw_rank_colour_counts(px.ctypes.data, 0, 4, 12, order) == -1


def test_terms_on_the_vector_suite(rk: ctypes.CDLL, c: CRunner, suite_cases: list[Case]) -> None:
    """Per candidate: colour counts of the box's middle C == twin; the twin's colour and aspect terms against
    golden's (the plate box is the candidate box here) and the character term and decision of boxes at least
    small_w wide (they need no corner fit) against golden score_candidate."""
    from golden.fixed import rank_q as rq
    from golden.plate import colour as gcol
    from golden.plate.rank import _chars_evidence, _range_evidence, score_candidate
    one = rq.ONE
    counts = (I32 * 7)()
    worst = {"colour": 0.0, "aspect": 0.0, "transitions": 0.0}
    decisions = agree = 0
    for i, cs in enumerate(suite_cases):
        x0, y0, x1, y1 = cs.box
        box = np.ascontiguousarray(cs.rgb[y0:y1 + 1, x0:x1 + 1])
        ph, pw = box.shape[:2]
        assert rk.pfcw_rank_colour_counts(box.ctypes.data, pw, ph, 3 * pw, counts) == 0
        tw = rq.colour_counts(box)
        assert list(counts) == tw, f"case {i} ({cs.name}): colour counts C {list(counts)}, twin {tw}"
        num, den = rq.colour_share(tw)
        e_colour = rq.ramp(num, den, TABLE.const("RANK_COLOUR_NONE_PM"), TABLE.const("RANK_COLOUR_FULL_PM"))
        mid = box[ph // 5: ph - ph // 5, pw // 10: pw - pw // 10]
        sh = gcol.class_shares(gcol.classify_pixels(mid))
        share = max(sh[gcol.PixelClass.BLUE], sh[gcol.PixelClass.YELLOW], sh[gcol.PixelClass.GREEN],
                    0.5 * sh[gcol.PixelClass.WHITE])
        worst["colour"] = max(worst["colour"], abs(e_colour / one - min(1.0, max(0.0, (share - 0.1) / 0.4))))
        worst["aspect"] = max(worst["aspect"], abs(rq.aspect(pw, ph) / one - _range_evidence(pw / ph, 1.5, 6.5)))
        e_tr = rq.ramp(cs.twin.transitions, one, TABLE.const("RANK_TRANSITIONS_NONE_PM"),
                       TABLE.const("RANK_TRANSITIONS_FULL_PM"))
        ref_tr = min(1.0, max(0.0, (cs.twin.transitions / one - 3.0) / 9.0))
        worst["transitions"] = max(worst["transitions"], abs(e_tr / one - ref_tr))
        if pw >= RankParams().small_w and cs.twin.status != q.TOO_LARGE:  # beyond the work area: no row
            decisions += 1
            e_char = rq.chars_evidence(cs.twin.n_chars)
            assert abs(e_char / one - _chars_evidence(cs.twin.n_chars, 4, 12)) <= 0.5 / one
            ref = score_candidate(cs.rgb, cs.box)
            agree += rq.is_plate(e_char) == ref.plate
    print(f"\n{len(suite_cases)} candidates: colour counts C == twin; twin vs float terms: "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items())
          + f"; plate decision of {decisions} boxes >= small_w: {agree} agree")
    assert all(v <= 0.5 / one + 1e-12 for v in worst.values())
    assert agree == decisions


# ---------------------------------------------------------------- one candidate, one frame (pfcw_rank_score)

class ScoreRunner:
    def __init__(self, lib: ctypes.CDLL) -> None:
        from golden.fixed import rank_q as rq
        lib.pfcw_rank_score.argtypes = [ctypes.c_void_p] + [I32] * 12 + [ctypes.c_void_p, ctypes.c_void_p]
        lib.pfcw_rank_score.restype = ctypes.c_int
        lib.pfcw_rank_work_size.restype = ctypes.c_size_t
        lib.pfcw_rank_score_size.restype = ctypes.c_size_t
        self.n = rq.SCORE.bytes + TABLE.message("corners_result").bytes
        assert lib.pfcw_rank_score_size() == self.n
        self.lib = lib
        self.work = ctypes.create_string_buffer(lib.pfcw_rank_work_size())
        self.out = ctypes.create_string_buffer(self.n)

    def score(self, frame: NDArray[np.uint8], box: Box, area: int, win: Box | None = None) -> tuple[int, bytes]:
        H, W = frame.shape[:2]
        wx0, wy0, wx1, wy1 = (0, 0, W - 1, H - 1) if win is None else win
        px = np.ascontiguousarray(frame[wy0:wy1 + 1, wx0:wx1 + 1])
        st = self.lib.pfcw_rank_score(px.ctypes.data, wx0, wy0, wx1 - wx0 + 1, wy1 - wy0 + 1, 3 * (wx1 - wx0 + 1),
                                      W, H, *box, area, self.work, self.out)
        return st, self.out.raw


SCORE_FIELDS = [f.name for f in TABLE.message("rank_score").fields] + [f"corners.{n}" for n in FIELDS[:0]] + [
    f"corners.{f.name}" for f in TABLE.message("corners_result").fields]


@pytest.fixture(scope="module")
def twin_scores(suite_frames: list[Frame]) -> list[list[object]]:
    from golden.fixed import rank_q as rq
    return [[rq.score(f.rgb, b, a) for b, a in zip(f.boxes, f.areas, strict=True)] for f in suite_frames]


def test_score_c_equals_twin_on_every_vector_suite_candidate(lib_score: ScoreRunner, suite_frames: list[Frame],
                                                             twin_scores: list[list[object]]) -> None:
    """The whole frame as the window, and the link's window (the candidate's corner ROI): same bytes."""
    from golden.fixed import corners_q as cq
    from golden.fixed import rank_q as rq
    n, link_ok = 0, 0
    for fr, tws in zip(suite_frames, twin_scores, strict=True):
        H, W = fr.rgb.shape[:2]
        for i, (b, a, tw) in enumerate(zip(fr.boxes, fr.areas, tws, strict=True)):
            want = tw.pack()  # type: ignore[attr-defined]
            st, got = lib_score.score(fr.rgb, b, a)
            assert st == tw.status, f"{fr.name}#{i}: status C {st}, twin {tw.status}"  # type: ignore[attr-defined]
            a32, b32 = np.frombuffer(got, "<i4"), np.frombuffer(want, "<i4")
            d = np.nonzero(a32 != b32)[0]
            assert d.size == 0, f"{fr.name}#{i}: field {SCORE_FIELDS[d[0]]}: C {a32[d[0]]}, twin {b32[d[0]]}"
            n += 1
            rst, rect, _ = cq.roi(b, W, H)
            if rst == cq.OK:
                tl = rq.score(fr.rgb, b, a, rect)
                st, got = lib_score.score(fr.rgb, b, a, rect)
                assert got == tl.pack(), f"{fr.name}#{i}: link window"
                assert tl.pack() == want or tl.status == rq.RS_WORK_LIMIT == tw.status  # type: ignore[attr-defined]
                link_ok += tl.status == rq.RS_OK
    print(f"\n{n} candidates: pfcw_rank_score == twin byte for byte (whole frame and the link window); "
          f"{link_ok} scored from the link window alone, identical to the whole-frame score")


@pytest.fixture(scope="module")
def lib_score() -> ScoreRunner:
    return ScoreRunner(library())


def test_score_and_selection_follow_the_float_reference(suite_frames: list[Frame],
                                                        twin_scores: list[list[object]]) -> None:
    from golden.fixed import rank_q as rq
    from golden.plate.rank import rank_candidates, score_candidate
    one = rq.ONE
    n = agree = boxes = 0
    worst: dict[str, float] = {}
    big: list[str] = []
    sel_same = sel_full = frames = 0
    limits = 0
    for fr, tws in zip(suite_frames, twin_scores, strict=True):
        totals, plate, ftotals, fplate = [], [], [], []
        for i, (b, a, tw) in enumerate(zip(fr.boxes, fr.areas, tws, strict=True)):
            ref = score_candidate(fr.rgb, b, {"pixel_count": a})
            ftotals.append(ref.total)
            fplate.append(ref.plate and ref.status == 0 and tw.status != rq.RS_WORK_LIMIT)  # type: ignore[attr-defined]
            if tw.status == rq.RS_WORK_LIMIT:  # type: ignore[attr-defined]
                limits += 1
            totals.append(tw.total)  # type: ignore[attr-defined]
            plate.append(bool(tw.plate) and tw.status == rq.RS_OK)  # type: ignore[attr-defined]
            if tw.status != rq.RS_OK or ref.status != 0:  # type: ignore[attr-defined]
                assert tw.status == int(ref.status) or tw.status == rq.RS_WORK_LIMIT  # type: ignore[attr-defined]
                continue
            n += 1
            agree += bool(tw.plate) == ref.plate  # type: ignore[attr-defined]
            boxes += (tw.box_x0, tw.box_y0, tw.box_x1, tw.box_y1) == ref.plate_box  # type: ignore[attr-defined]
            for k in ("total", "char_row", "border", "colour", "transitions", "aspect", "fill"):
                e = abs(getattr(tw, k) / one - getattr(ref, k))
                worst[k] = max(worst.get(k, 0.0), e)
                if k == "total" and e > 1e-3:
                    big.append(f"{fr.name}#{i}")
        mp = 16
        want = [c.index for c in rank_candidates(fr.rgb, fr.boxes, [{"pixel_count": a} for a in fr.areas],
                                                 max_plates=mp)]
        frames += 1
        got = rq.select(totals, plate, mp)
        sel_full += got == want
        # golden's rule (rank_candidates) on its float scores of the same candidates: those the firmware scores
        idx = sorted((i for i in range(len(ftotals)) if fplate[i]), key=lambda i: (-ftotals[i], i))
        cut = max(0.35, 0.5 * ftotals[idx[0]]) if idx else 0.0
        sel_same += got == [i for i in idx if ftotals[i] >= cut][:mp]
        assert got == want or any(tws[i].status == rq.RS_WORK_LIMIT for i in want)  # type: ignore[attr-defined]
    print(f"\ntwin vs float on {n} scored candidates: decision agrees on {agree}, plate box on {boxes}; worst "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items())
          + f"; total off by > 1e-3 on {len(big)} ({big[:4]}: small boxes whose float fit succeeded only on the "
          f"wider-margin retry); {limits} candidates beyond the corner work area (WORK_LIMIT); selection "
          f"(max_plates 16) identical to golden's rule on the same candidates on {sel_same} of {frames} frames, to "
          f"rank_candidates itself on {sel_full} (the others select a WORK_LIMIT candidate)")
    assert agree == n and boxes == n
    assert len(big) <= 0.01 * n
    assert sel_same == frames


def test_frame_plates_c_equal_twin_and_follow_dsp_side(lib_score: ScoreRunner, suite_frames: list[Frame],
                                                       twin_scores: list[list[object]]) -> None:
    """pfcw_rank_plates == twin on every frame's scores; both equal golden.detect.dsp_side's record indices where
    dsp_side picks no candidate beyond the corner work area."""
    from golden.detect import dsp_side
    from golden.fixed import rank_q as rq
    lib = lib_score.lib
    lib.pfcw_rank_plates.argtypes = [ctypes.c_void_p, I32, I32, ctypes.c_void_p]
    lib.pfcw_rank_plates.restype = I32
    assert rq.iou_fraction()[1] <= 64
    order = (I32 * rq.MAX_CANDIDATES)()
    same = comparable = 0
    for fr, tws in zip(suite_frames, twin_scores, strict=True):
        buf = ctypes.create_string_buffer(b"".join(t.pack() for t in tws) or b"\0")  # type: ignore[attr-defined]
        for mp in (1, 2, 4):
            got = lib.pfcw_rank_plates(buf, len(tws), mp, order)
            want = rq.plates(tws, mp)  # type: ignore[arg-type]
            assert list(order[:got]) == want, f"{fr.name} max_plates {mp}: C {list(order[:got])}, twin {want}"
        ref = [d.record_index for d in dsp_side(fr.rgb, fr.records, max_plates=4)]  # type: ignore[arg-type]
        if any(tws[i].status == rq.RS_WORK_LIMIT for i in ref):  # type: ignore[attr-defined]
            continue
        comparable += 1
        same += rq.plates(tws, 4) == ref  # type: ignore[arg-type]
    print(f"\nframe plates: C == twin on {len(suite_frames)} frames x 3 max_plates; twin == dsp_side on {same} of "
          f"{comparable} frames whose golden plates are all within the work areas")
    assert same == comparable
    assert lib.pfcw_rank_plates(None, 0, 1, order) == -1
    assert lib.pfcw_rank_plates(buf, rq.MAX_CANDIDATES + 1, 1, order) == -1
    assert lib.pfcw_rank_plates(buf, 0, 0, order) == -1


QEMU_MAIN = case_main("pfcw_rank.h", tag="PFCW_RANK", decls="uint32_t ticks = 0, worst = 0;", statics="""
static pfcw_rank_work_t work; /* static storage, as on the DSP */""", body="""
        const case_t *c = &cases[i];
        static pfcw_rank_score_t r;
        uint32_t t0 = pfcw_port_cycles();
        (void)pfcw_rank_score(c->px, c->a[0], c->a[1], c->a[2], c->a[3], c->a[4], c->a[5], c->a[6], c->a[7],
                              c->a[8], c->a[9], c->a[10], c->a[11], &work, &r);
        uint32_t dt = pfcw_port_cycles() - t0;
        ticks += dt;
        worst = dt > worst ? dt : worst;
        MISMATCH_IF(memcmp(&r, c->want, sizeof r) != 0);""", report=[("ticks", "ticks"), ("worst", "worst")])


def test_cortex_m4_in_qemu_is_bit_exact(suite_frames: list[Frame], twin_scores: list[list[object]],
                                        tmp_path: object) -> None:
    """pfcw_rank_score built for the Cortex-M4F (target flags, work area in static RAM) on QEMU's netduinoplus2,
    fed the link's window (the candidate's corner ROI): byte-identical to the twin on suite candidates (plates
    and others); the cost is printed as QEMU instructions (-icount shift=0: 0.168 SysTick per instruction)."""
    from pathlib import Path

    from golden.fixed import corners_q as cq
    from golden.fixed import rank_q as rq
    if tools_missing():
        pytest.fail("qemu-system-arm or arm-none-eabi-gcc missing (make setup installs them)")
    tmp = Path(str(tmp_path))
    plates, others = [], []
    for fr, tws in zip(suite_frames, twin_scores, strict=True):
        H, W = fr.rgb.shape[:2]
        for b, a, tw in zip(fr.boxes, fr.areas, tws, strict=True):
            st, rect, _ = cq.roi(b, W, H)
            if st != cq.OK or (rect[2] - rect[0] + 1) * (rect[3] - rect[1] + 1) > 6000:
                continue
            (plates if tw.plate else others).append((fr.rgb, b, a, rect))  # type: ignore[attr-defined]
    picked = plates[::max(1, len(plates) // 8)][:8] + others[::max(1, len(others) // 6)][:6]
    table = []
    for frame, b, a, rect in picked:
        H, W = frame.shape[:2]
        px = np.ascontiguousarray(frame[rect[1]:rect[3] + 1, rect[0]:rect[2] + 1])
        w, h = rect[2] - rect[0] + 1, rect[3] - rect[1] + 1
        want = np.frombuffer(rq.score(frame, b, a, rect).pack(), "<i4").tolist()
        table.append((px, [rect[0], rect[1], w, h, 3 * w, W, H, *b, a], want))
    fields, code = run_case_table(tmp, tag="PFCW_RANK", main=QEMU_MAIN,
                                  cases=px_case_table(table, 12, (rq.SCORE.bytes + cq.RESULT.bytes) // 4),
                                  sources=("fxmath.c", "corners.c", "charrow.c", "rank.c"))
    n = len(picked)
    print(f"\nCortex-M4F on QEMU: {n} candidates ({min(8, len(plates))} plates), mismatches {fields['mismatches']}; "
          f"about {int(fields['ticks']) / 0.168 / n:,.0f} instructions per candidate on average, "
          f"{int(fields['worst']) / 0.168:,.0f} at most")
    assert fields["mismatches"] == "0" and code == 0, f"first differing case {fields['first']}"


def test_score_malformed_inputs_give_status_codes(lib_score: ScoreRunner) -> None:
    from golden.fixed import rank_q as rq
    lib = lib_score.lib
    frame = np.full((60, 100, 3), 120, np.uint8)
    frame[20:40, 20:80] = 230
    frame[25:35, 24:76:6] = 10
    cases = [((30, 10, 20, 30), None, rq.RS_BAD_INPUT), ((10, 30, 40, 20), None, rq.RS_BAD_INPUT),
             ((-20, -20, -1, 30), None, rq.RS_OUT_OF_IMAGE), ((100, 0, 120, 30), None, rq.RS_OUT_OF_IMAGE),
             ((10, 10, 15, 30), None, rq.RS_TOO_SMALL), ((10, 10, 40, 12), None, rq.RS_TOO_SMALL),
             ((20, 20, 79, 39), (15, 15, 85, 45), rq.RS_OUTSIDE_WINDOW), ((20, 20, 79, 39), None, rq.RS_OK),
             ((20, 20, 79, 39), (0, 0, 100, 59), rq.RS_BAD_INPUT)]
    for box, win, want in cases:
        tw = rq.score(frame, box, -1, win)
        assert tw.status == want, (box, win, tw.status)
        if win is not None and win[2] >= 100:  # a window beyond the frame: the C is told its real size
            st = lib.pfcw_rank_score(frame.ctypes.data, 0, 0, 101, 60, 303, 100, 60, *box, -1, lib_score.work,
                                     lib_score.out)
            assert st == want
            continue
        st, raw = lib_score.score(frame, box, -1, win)
        assert st == want and raw == tw.pack(), (box, win)
    w, o = lib_score.work, lib_score.out
    ptr = frame.ctypes.data
    assert lib.pfcw_rank_score(None, 0, 0, 100, 60, 300, 100, 60, 20, 20, 79, 39, -1, w, o) == rq.RS_BAD_INPUT
    assert lib.pfcw_rank_score(ptr, 0, 0, 100, 60, 300, 100, 60, 20, 20, 79, 39, -1, None, o) == rq.RS_BAD_INPUT
    assert lib.pfcw_rank_score(ptr, 0, 0, 100, 60, 300, 100, 60, 20, 20, 79, 39, -1, w, None) == rq.RS_BAD_INPUT
    assert lib.pfcw_rank_score(ptr, 0, 0, 100, 60, 299, 100, 60, 20, 20, 79, 39, -1, w, o) == rq.RS_BAD_INPUT
    assert lib.pfcw_rank_score(ptr, 0, 0, 100, 60, 300, 0, 60, 20, 20, 79, 39, -1, w, o) == rq.RS_BAD_INPUT
    assert lib.pfcw_rank_score(ptr, -1, 0, 100, 60, 300, 100, 60, 20, 20, 79, 39, -1, w, o) == rq.RS_BAD_INPUT
    assert np.frombuffer(o.raw, "<i4")[0] == rq.RS_BAD_INPUT

"""Plate pose in fixed point, IPPE (firmware/src/pose.c, its twin golden/fixed/pose_q.py), as a specification
(the paper's solver: tests/test_fw_pose_paper.py):

- the C equals the twin byte for byte (every field of every pose_result) on over 100,000 quads drawn as
  golden/pose/bench.py draws them (2-60 m, yaw +-40 deg, pitch and roll +-10 deg, corner noise 0-1 px) for the
  eyeq3 and hd cameras, plus wild and degenerate quads (collinear, repeated, self-intersecting, tiny, huge,
  at and behind the principal point, rays beyond 45 deg, edge-on) that hit every status;
- the twin is within 1e-4 of the float reference's range and ~1e-5 of its rotation entries on the same
  (quantised) inputs, the figures printed;
- the same cases run clean under ASan + UBSan, both solvers (a small harness linked with -fsanitize).

The 100k-case comparison runs the C batch entry point once per camera and the vectorised twin (numpy object
arrays of exact ints) once; both are shared by the tests through a module fixture (about 25 s).
"""

from __future__ import annotations

import ctypes
import math
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from numpy.typing import NDArray

from golden.camera import Camera, preset
from golden.fixed import fxdiv
from golden.fixed import fxmath as fx
from golden.fixed import pose_q as pq
from golden.formats import TABLE
from golden.plates import get_plate
from golden.pose import solve_ippe
from golden.pose import validate as gval
from golden.pose.common import Intrinsics, PoseBatch, PoseStatus
from sim.fw.bench_pose import CCam, CPlate, c_solve, declare, golden_solve, make_cases
from sim.fw.harness import c_array, case_main, run_case_table, tools_missing
from sim.fw.host import FW_DIR, library

F64 = NDArray[np.float64]
CAMERAS = (("eyeq3", "cn-blue"), ("hd", "eu"))
PER_CELL = 4200  # 2 cameras x 3 bands x 4 noise levels x 4200 = 100,800 bench quads
N_WILD = 3000


@pytest.fixture(scope="module")
def lib() -> ctypes.CDLL:
    return declare(library())


def first_difference(got: NDArray[np.void], want: NDArray[np.void]) -> str | None:
    """'field f, case i: C x, twin y' for the first differing case (lowest index), None if byte-identical."""
    if got.tobytes() == want.tobytes():
        return None
    for i in range(got.shape[0]):
        for name in pq.RESULT_DTYPE.names or ():
            if got[name][i] != want[name][i]:
                return f"field {name}, case {i}: C {got[name][i]}, twin {want[name][i]}"
    return "records differ in padding"  # cannot happen: the layout has none


CRAFTED_STATUS = {  # the twin's (and the C's) status, and where golden differs, golden's and why
    "ok": (pq.OK, None),
    "ok_corner_at_principal_point": (pq.OK, None),
    "ok_centred_on_principal_point": (pq.OK, None),
    "collinear": (pq.COLLINEAR, None),
    "collinear_bl_on_diagonal": (pq.COLLINEAR, None),
    "repeated_corner": (pq.COLLINEAR, None),
    "all_corners_equal": (pq.COLLINEAR, None),
    "anticlockwise": (pq.WRONG_ORDER, None),
    "self_intersecting": (pq.WRONG_ORDER, None),
    "dart": (pq.NON_CONVEX, None),
    "edge_on": (pq.EDGE_ON, None),
    "corner_behind_camera": (pq.NON_CONVEX, None),
    "tiny": (pq.OVERFLOW, PoseStatus.OK),  # golden: 70 km away; pose_t holds +-256 m
    "huge_coordinates": (pq.BAD_INPUT, PoseStatus.OK),  # beyond pose_max_abs_px (golden refuses beyond 1e9 px)
    "int32_extremes": (pq.BAD_INPUT, PoseStatus.BEHIND_CAMERA),  # clipped to int32: 8.4e6 px, inside golden's 1e9
    "ray_beyond_45_deg": (pq.OVERFLOW, PoseStatus.OK),  # beyond pose_max_ray
}


@dataclass
class Run:
    """One camera's cases: float quads, their quantised inputs, the C and twin records, golden on the same
    quantised inputs (dequantised), and which rows are bench quads."""

    camera: Camera
    plate_key: str
    quads_px: F64
    corners: NDArray[np.int64]
    cam: tuple[int, int, int, int]
    plate: tuple[int, int]
    c_out: NDArray[np.void]
    twin: pq.PoseQ
    golden: PoseBatch
    n_bench: int
    crafted: dict[str, int]  # name -> row


def make_runs(so: ctypes.CDLL, solver: str) -> list[Run]:
    """C, twin and golden on each camera's cases (the paper's test file uses it too)."""
    twin = pq.ippe if solver == "ippe" else pq.paper
    out = []
    for seed, (cam_name, plate_key) in enumerate(CAMERAS):
        quads, corners, cam, pl, n_bench, rows = make_cases(cam_name, plate_key, 100 + seed, PER_CELL, N_WILD)
        out.append(Run(preset(cam_name), plate_key, quads, corners, cam, pl, c_solve(so, solver, corners, cam, pl),
                       twin(corners, cam, pl), golden_solve(solver, corners, cam, pl), n_bench, rows))
    return out


@pytest.fixture(scope="module")
def runs(lib: ctypes.CDLL) -> list[Run]:
    return make_runs(lib, "ippe")


# ---- the formats and primitives ------------------------------------------------------------------------------

def test_formats_table_mirrors_golden() -> None:
    st = TABLE.enum("pose_status")
    for s in PoseStatus:
        assert st.value(s.name.lower()) == s.value, s
    assert pq.COLLINEAR_INV_SIN2 == round(1.0 / gval.COLLINEAR_SIN**2)
    assert pq.EDGE_ON_SIN2 == round(gval.EDGE_ON_SIN**2 * 2.0**pq.EDGE_ON_Q)
    assert pq.MAX_ABS_PX <= gval.MAX_ABS_PX
    assert pq.RESULT_DTYPE.itemsize == TABLE.message("pose_result").bytes
    # pose_t must hold 0.5..150 m, pose_rot 1.0
    assert 150.0 < 2.0 ** (31 - pq.Q_T) and 2 ** pq.Q_ROT < 2**31


def test_div_q_wide_matches_twin(lib: ctypes.CDLL) -> None:
    rng = np.random.default_rng(7)
    edges = [0, 1, -1, 3, -3, fx.INT64_MAX, fx.INT64_MIN, fx.INT64_MIN + 1, 1 << 62, -(1 << 62), 1 << 40]
    nums = [int(v) for v in rng.integers(-(1 << 63), (1 << 63) - 1, 3000, dtype=np.int64, endpoint=True)]
    dens = [int(v) >> int(b) for v, b in zip(rng.integers(-(1 << 62), 1 << 62, 3000), rng.integers(0, 62, 3000),
                                             strict=True)]
    nums += [int(v) >> int(b) for v, b in zip(rng.integers(-(1 << 62), 1 << 62, 3000), rng.integers(0, 62, 3000),
                                              strict=True)]
    dens += [int(v) for v in rng.integers(-(1 << 40), 1 << 40, 3000)]
    pairs = list(zip(nums, dens, strict=True)) + [(a, b) for a in edges for b in edges]
    shifts = [int(s) for s in rng.integers(-1, 64, len(pairs))]
    for (n, d), s in zip(pairs, shifts, strict=True):
        fl = ctypes.c_uint32(0)
        got = lib.pfcw_div_q_wide(n, d, s, ctypes.byref(fl))
        pf = fx.FxFlags()
        want = fxdiv.div_q_wide(n, d, s, pf)
        assert (got, fl.value) == (want, pf.bits), (n, d, s)
    fl0 = fx.FxFlags()
    assert fxdiv.div_q_wide(1 << 50, 3 << 40, 20, fl0) == 357913941 and fl0.bits == 0  # 2^30 / 3, rounded
    assert fxdiv.div_q_wide(1 << 62, 3, 28, fl0) == fx.INT32_MAX and fl0.bits == fx.FX_SATURATED


def test_vector_primitives_are_fxmath_elementwise() -> None:
    rng = np.random.default_rng(8)
    xs = [int(v) >> int(b) for v, b in zip(rng.integers(-(1 << 62), 1 << 62, 2000), rng.integers(0, 62, 2000),
                                           strict=True)]
    arr = np.array(xs, dtype=object)
    fl = np.zeros(len(xs), dtype=np.int64)
    got = pq.sat32(arr, fl)
    for i, x in enumerate(xs):
        f = fx.FxFlags()
        assert (got[i], fl[i]) == (fx.sat32(x, f), f.bits)
        for s in (0, 1, 17, 30):
            assert pq.rshift_round(arr[i:i + 1], s)[0] == fx.rshift_round(x, s)


def test_classify_quad_matches_twin_at_the_thresholds(lib: ctypes.CDLL) -> None:
    """The 128-bit collinear and edge-on tests, right at their thresholds, and random quads."""
    rng = np.random.default_rng(9)
    lim = (pq.MAX_ABS_PX << pq.Q_PX) - 16
    quads = []
    # TR a hair off the line TL-BR, so the triangle (TL, TR, BR) has a sine of k / lim ~ 1e-6 (the threshold is
    # k = 1.05 at lim = 2^20 - 16: collinear for k <= 1)
    for k in range(0, 4):
        quads.append([[-lim, 0], [0, -k], [lim, 0], [0, lim]])
    # diagonals crossing at their midpoints at an angle whose sine sweeps through sin 3 deg
    a = 2**19
    for t in np.linspace(0.045, 0.06, 301):
        cs, sn = int(round(a * math.sqrt(1 - t * t))), int(round(a * t))
        quads.append([[-a, 0], [cs, -sn], [a, 0], [-cs, sn]])
    quads += rng.integers(-lim, lim, (3000, 4, 2)).tolist()
    q = np.array(quads, dtype=np.int64)
    want = pq.classify_quad(pq._obj(q[..., 0]), pq._obj(q[..., 1]))
    c = np.ascontiguousarray(q, dtype=np.int32)
    got = np.array([lib.pfcw_pose_classify_quad(c[i].ctypes.data) for i in range(len(c))])
    bad = np.nonzero(got != want)[0]
    assert bad.size == 0, f"case {bad[:5]}: C {got[bad[:5]]}, twin {want[bad[:5]]}"
    hit = set(want.tolist())
    assert {pq.OK, pq.COLLINEAR, pq.EDGE_ON, pq.NON_CONVEX, pq.WRONG_ORDER} <= hit
    # golden's float tests agree on these exact integer inputs except within rounding of the thresholds
    g = gval.classify_quad(q / 2.0**pq.Q_PX)
    assert np.mean(g == want) > 0.99


# ---- C == twin, bit for bit -----------------------------------------------------------------------------------

def check_c_equals_twin(runs: list[Run], solver: str) -> None:
    """C == twin byte for byte on every run's quads, over 100,000 of them from the bench (also
    tests/test_fw_pose_paper.py)."""
    total = 0
    for r in runs:
        diff = first_difference(r.c_out, r.twin.records())
        assert diff is None, f"{r.camera.name}: {diff}"
        total += r.c_out.shape[0]
    n_bench = sum(r.n_bench for r in runs)
    print(f"\n{solver}: C == twin byte for byte on {total} quads ({n_bench} bench, {total - n_bench} wild or "
          f"degenerate)")
    assert n_bench >= 100_000


def test_c_equals_twin_bit_for_bit(runs: list[Run]) -> None:
    check_c_equals_twin(runs, "IPPE")


def test_every_status_path_is_hit(runs: list[Run], lib: ctypes.CDLL) -> None:
    statuses: dict[int, int] = {}
    cand: dict[int, int] = {}
    for r in runs:
        for s in r.c_out["status"].tolist():
            statuses[s] = statuses.get(s, 0) + 1
        ok = r.c_out["status"] == pq.OK
        for s in np.concatenate([r.c_out["c0_status"][ok], r.c_out["c1_status"][ok]]).tolist():
            cand[s] = cand.get(s, 0) + 1
        for name, row in r.crafted.items():
            want, golden_status = CRAFTED_STATUS[name]
            assert r.c_out["status"][row] == want, (r.camera.name, name, r.c_out["status"][row])
            g_want = want if golden_status is None else golden_status
            assert r.golden.status[row] == g_want, (name, r.golden.status[row])
    print(f"\nsolve statuses {dict(sorted(statuses.items()))}, "
          f"candidate statuses of solved rows {dict(sorted(cand.items()))}")
    every = {pq.OK, pq.BAD_INPUT, pq.WRONG_ORDER, pq.NON_CONVEX, pq.COLLINEAR, pq.BEHIND_CAMERA, pq.EDGE_ON,
             pq.OVERFLOW}
    assert every <= set(statuses), sorted(statuses)
    assert {pq.OK, pq.BEHIND_CAMERA, pq.OVERFLOW} <= set(cand)
    # BAD_INPUT from the camera and the plate, and null pointers; failed rows hold R = I, T = 0, err = 0
    r = runs[0]
    one = r.corners[:1]
    for cam, plate in (((0, *r.cam[1:]), r.plate), ((r.cam[0], -1, *r.cam[2:]), r.plate), (r.cam, (0, r.plate[1])),
                       (r.cam, (r.plate[0], (pq.MAX_PLATE_M << pq.Q_PLATE) + 1))):
        got = c_solve(lib, "ippe", one, cam, plate)
        assert first_difference(got, pq.ippe(one, cam, plate).records()) is None
        assert got["status"][0] == pq.BAD_INPUT and got["c1_r11"][0] == 1 << pq.Q_ROT and got["c0_tz"][0] == 0
    res = np.zeros(1, dtype=pq.RESULT_DTYPE)
    assert lib.pfcw_pose_ippe(None, CCam(*r.cam), CPlate(*r.plate), res.ctypes.data) == pq.BAD_INPUT
    assert res["status"][0] == pq.BAD_INPUT
    assert lib.pfcw_pose_ippe(np.ascontiguousarray(one, np.int32).ctypes.data, CCam(*r.cam), CPlate(*r.plate),
                              None) == pq.BAD_INPUT
    assert lib.pfcw_pose_ippe_batch(1, None, CCam(*r.cam), CPlate(*r.plate), res.ctypes.data) == pq.BAD_INPUT
    assert lib.pfcw_pose_classify_quad(None) == pq.BAD_INPUT


# ---- twin against the float reference ------------------------------------------------------------------------

def _pct(a: F64) -> str:
    p = np.percentile(a, [50, 99, 99.9, 100])
    return f"p50 {p[0]:.2e}  p99 {p[1]:.2e}  p99.9 {p[2]:.2e}  max {p[3]:.2e}"


def test_twin_against_float_reference(runs: list[Run]) -> None:
    """On the bench quads: the same statuses, the same candidate order except at near-ties, range within 1e-4
    relative and rotation entries within ~1e-5 of golden fed the same quantised inputs."""
    print()
    for r in runs:
        b = slice(0, r.n_bench)
        t, g = r.twin, r.golden
        assert np.array_equal(t.status[b], g.status[b].astype(np.int64)), "statuses differ on bench quads"
        ok = np.nonzero((t.status[b] == pq.OK) & (g.status[b] == PoseStatus.OK))[0]
        R = t.R[ok] / 2.0**pq.Q_ROT
        T = t.T[ok] / 2.0**pq.Q_T
        err = t.err[ok] / 2.0**pq.Q_ERR
        assert g.R2 is not None and g.T2 is not None and g.reproj_rms_px2 is not None
        gR = np.stack([g.R[ok], g.R2[ok]], axis=1)
        gT = np.stack([g.T[ok], g.T2[ok]], axis=1)
        ge = np.stack([g.reproj_rms_px[ok], g.reproj_rms_px2[ok]], axis=1)
        # candidates in the other order: only where golden's two errors nearly tie
        d_same = np.abs(R - gR).max(axis=(2, 3)).max(axis=1)
        d_swap = np.abs(R - gR[:, ::-1]).max(axis=(2, 3)).max(axis=1)
        swapped = d_swap < d_same
        gap = np.abs(ge[:, 0] - ge[:, 1])
        print(f"{r.camera.name}/{r.plate_key}: {ok.size} solved; candidate order differs on {swapped.sum()} "
              f"(golden's two errors then differ by at most {gap[swapped].max(initial=0.0):.2e} px)")
        assert swapped.mean() < 0.002 and gap[swapped].max(initial=0.0) < 2e-3
        gR = np.where(swapped[:, None, None, None], gR[:, ::-1], gR)
        gT = np.where(swapped[:, None, None], gT[:, ::-1], gT)
        ge = np.where(swapped[:, None], ge[:, ::-1], ge)
        rng_rel = np.abs(np.linalg.norm(T, axis=-1) / np.linalg.norm(gT, axis=-1) - 1.0)
        rot = np.abs(R - gR).max(axis=(2, 3))
        finite = np.isfinite(ge)
        assert np.array_equal(finite, t.cand_status[ok] == pq.OK), "candidate validity differs"
        derr = np.abs(err - np.where(finite, ge, 0.0))
        print(f"  range rel error   {_pct(rng_rel.ravel())}")
        print(f"  rotation entries  {_pct(rot.ravel())}")
        print(f"  T abs error (m)   {_pct(np.abs(T - gT).max(axis=-1).ravel())}")
        print(f"  reproj error (px) {_pct(derr[finite])}")
        assert rng_rel.max() < 1e-4
        # the tail is where the pose itself is ill-conditioned (far plates under 1 px of noise): there moving the
        # corners by 2e-5 px (a twelfth of the Q8 input step) moves golden's own rotation ten times as far
        k = Intrinsics(*(v / 2.0**pq.Q_CAM for v in r.cam))
        q = r.corners[b][ok] / 2.0**pq.Q_PX
        moved = solve_ippe(q + np.random.default_rng(1).normal(0.0, 2e-5, q.shape), k, r.plate[0] / 2.0**pq.Q_PLATE,
                           r.plate[1] / 2.0**pq.Q_PLATE)
        sens = np.abs(moved.R - g.R[ok]).max(axis=(1, 2))
        print(f"  (golden's rotation moved by 2e-5 px of corner noise: {_pct(sens[moved.ok])})")
        assert np.percentile(rot, 99) < 1e-5 and np.percentile(rot, 99.9) < 2e-5 and rot.max() < 1e-4
        assert np.percentile(rot[:, 0], 99.9) < np.percentile(sens[moved.ok], 99.9) / 4
        assert derr[finite].max() < 2e-3
        # for scale: what the input rounding (Q8 corners) alone costs, golden on unquantised vs quantised corners
        k0 = Intrinsics(r.camera.fx, r.camera.fy, r.camera.cx, r.camera.cy)
        plate = get_plate(r.plate_key)
        g0 = solve_ippe(r.quads_px[b][ok], k0, plate.width_m, plate.height_m)
        q_rel = np.abs(g0.range_m / g.range_m[ok] - 1.0)
        print(f"  (input rounding alone, range rel: {_pct(q_rel)})")


# ---- sanitizers ----------------------------------------------------------------------------------------------

HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include "pfcw_pose.h"
/* argv: ippe|paper cases.bin results.bin; cases = int32 n, fx, fy, cx, cy, width, height, then n x 8 corners */
int main(int argc, char **argv)
{
    if (argc != 4) return 2;
    const int paper = argv[1][0] == 'p';
    FILE *f = fopen(argv[2], "rb");
    int32_t hdr[7];
    if (!f || fread(hdr, sizeof hdr, 1, f) != 1) return 3;
    uint32_t n = (uint32_t)hdr[0];
    pfcw_pose_camera_t cam = {hdr[1], hdr[2], hdr[3], hdr[4]};
    pfcw_pose_plate_t plate = {hdr[5], hdr[6]};
    int32_t *c = malloc((size_t)n * 8 * sizeof *c);
    pfcw_pose_result_t *out = malloc((size_t)n * sizeof *out);
    if (!c || !out || fread(c, sizeof *c, (size_t)n * 8, f) != (size_t)n * 8) return 4;
    fclose(f);
    for (uint32_t i = 0; i < n; i++) {
        pfcw_pose_status_t st = paper ? pfcw_pose_paper(c + 8 * (size_t)i, &cam, &plate, out + i)
                                      : pfcw_pose_ippe(c + 8 * (size_t)i, &cam, &plate, out + i);
        if (st != (pfcw_pose_status_t)out[i].status) return 5;
    }
    f = fopen(argv[3], "wb");
    if (!f || fwrite(out, sizeof *out, n, f) != n) return 6;
    fclose(f);
    free(c);
    free(out);
    return 0;
}
"""


def test_sanitizers_run_the_cases_clean(runs: list[Run], lib: ctypes.CDLL, tmp_path: Path) -> None:
    """Both solvers, every wild and degenerate case and a fifth of the bench quads, under ASan + UBSan
    (-fno-sanitize-recover: any report fails the run); the results equal the host build's byte for byte."""
    src = tmp_path / "harness.c"
    src.write_text(HARNESS)
    exe = tmp_path / "pose_san"
    srcs = [FW_DIR / "src" / f for f in ("fxmath.c", "fxdiv.c", "pose.c")]
    build = subprocess.run(["gcc", "-std=c11", "-O1", "-g", "-Wall", "-Wextra", "-Werror", "-Wconversion",
                            "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer",
                            f"-I{FW_DIR / 'include'}", *map(str, srcs), str(src), "-o", str(exe)],
                           capture_output=True, text=True, check=False)
    assert build.returncode == 0, build.stderr
    for r in runs:
        rows = np.r_[0:r.n_bench:5, r.n_bench:r.corners.shape[0]]
        corners = np.ascontiguousarray(r.corners[rows], dtype=np.int32)
        cases = tmp_path / f"{r.camera.name}.bin"
        cases.write_bytes(np.array([len(rows), *r.cam, *r.plate], dtype=np.int32).tobytes() + corners.tobytes())
        for solver in ("ippe", "paper"):
            res = tmp_path / f"{r.camera.name}-{solver}.out"
            env = {"ASAN_OPTIONS": "detect_leaks=1", "UBSAN_OPTIONS": "print_stacktrace=1"}
            run = subprocess.run([str(exe), solver, str(cases), str(res)], capture_output=True, text=True,
                                 check=False, env=env)
            assert run.returncode == 0 and "runtime error" not in run.stderr, run.stderr[-3000:]
            got = np.frombuffer(res.read_bytes(), dtype=pq.RESULT_DTYPE)
            want = r.c_out[rows] if solver == "ippe" else c_solve(lib, solver, corners, r.cam, r.plate)
            assert first_difference(got, want) is None, solver


# ---- on the Cortex-M4F (QEMU netduinoplus2) ---------------------------------------------------------------

# cases.inc: N_CASES; cases[i] = 8 corners, fx, fy, cx, cy, width, height; want_*[i] = the twin's pose_result words
QEMU_MAIN = case_main("pfcw_pose.h", tag="PFCW_POSE", decls="uint32_t t_ippe = 0, t_paper = 0;", body="""
        const int32_t *c = cases[i];
        const pfcw_pose_camera_t cam = {c[8], c[9], c[10], c[11]};
        const pfcw_pose_plate_t plate = {c[12], c[13]};
        pfcw_pose_result_t r;
        uint32_t t0 = pfcw_port_cycles();
        (void)pfcw_pose_ippe(c, &cam, &plate, &r);
        t_ippe += pfcw_port_cycles() - t0;
        MISMATCH_IF(memcmp(&r, want_ippe[i], sizeof r) != 0);
        t0 = pfcw_port_cycles();
        (void)pfcw_pose_paper(c, &cam, &plate, &r);
        t_paper += pfcw_port_cycles() - t0;
        MISMATCH_IF(memcmp(&r, want_paper[i], sizeof r) != 0);""", report=[("ippe_ticks", "t_ippe"),
                                                                          ("paper_ticks", "t_paper")])


def test_cortex_m4_in_qemu_is_bit_exact(runs: list[Run], tmp_path: Path) -> None:
    """Both solvers built for the Cortex-M4F with the target flags (firmware/Makefile TGT_CFLAGS) and run on
    QEMU's netduinoplus2: byte-identical to the twin on a sample of every camera's cases; the cost per solve
    is printed as QEMU instructions (-icount shift=0: SysTick advances 0.168 per instruction)."""
    if tools_missing():
        pytest.fail("qemu-system-arm or arm-none-eabi-gcc missing (make setup installs them)")
    rows_c, rows_w = [], []
    for r in runs:
        idx = np.r_[0:r.n_bench:144, r.n_bench:r.n_bench + 300, r.corners.shape[0] - len(r.crafted):r.corners.shape[0]]
        corners = r.corners[idx].reshape(-1, 8)
        rows_c.append(np.hstack([corners, np.tile([*r.cam, *r.plate], (len(idx), 1))]))
        wi = pq.ippe(r.corners[idx], r.cam, r.plate).records()
        wp = pq.paper(r.corners[idx], r.cam, r.plate).records()
        rows_w.append((wi, wp))
    cases = np.concatenate(rows_c)
    want_i = np.concatenate([w[0] for w in rows_w])
    want_p = np.concatenate([w[1] for w in rows_w])
    as_rows = [np.frombuffer(w.tobytes(), dtype="<i4").reshape(len(w), -1).astype(np.int64) for w in (want_i, want_p)]
    words = pq.RESULT_DTYPE.itemsize // 4
    inc = (f"#define N_CASES {len(cases)}u\n" + c_array("cases", cases, "int32_t", 14)
           + c_array("want_ippe", as_rows[0], "int32_t", words) + c_array("want_paper", as_rows[1], "int32_t", words))
    fields, code = run_case_table(tmp_path, tag="PFCW_POSE", main=QEMU_MAIN, cases=inc,
                                  sources=("fxmath.c", "fxdiv.c", "pose.c"), std="c11")
    n = len(cases)
    print(f"\nCortex-M4F on QEMU: {n} cases x 2 solvers, mismatches {fields['mismatches']}; per solve about "
          f"{int(fields['ippe_ticks']) / 0.168 / n:,.0f} instructions (IPPE), "
          f"{int(fields['paper_ticks']) / 0.168 / n:,.0f} (paper)")
    assert fields["mismatches"] == "0" and code == 0, f"first differing case {fields['first']}"

"""The fixed-point pose solvers (firmware/src/pose.c) driven from Python: ctypes wrappers, the quads the tests
and the bench use, and a speed bench of the C batch entry points against the float reference.

    .venv/bin/python -m sim.fw.bench_pose [--n 100000] [--json OUT.json]

prints quads/s of pfcw_pose_ippe_batch and pfcw_pose_paper_batch (host build, -O2, one core) next to
golden.pose.solve_ippe and solve_paper (numpy, vectorised over the batch) on the same quads, the bench
quads of golden/pose/bench.py (eyeq3, cn-blue, 2-60 m, 0-1 px noise).
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from golden.camera import Camera, preset
from golden.fixed import pose_q as pq
from golden.geometry import rotation_from_euler
from golden.plates import get_plate
from golden.pose import solve_ippe, solve_paper
from golden.pose.bench import BANDS_M, SIGMAS_PX, sample_poses
from golden.pose.common import Intrinsics, corners_in_camera

F64 = NDArray[np.float64]
SOLVERS = ("ippe", "paper")


class CCam(ctypes.Structure):
    """pfcw_pose_camera_t: fx, fy, cx, cy in pose_cam Q16 px."""

    _fields_ = [(n, ctypes.c_int32) for n in ("fx", "fy", "cx", "cy")]


class CPlate(ctypes.Structure):
    """pfcw_pose_plate_t: width, height in pose_plate Q24 m."""

    _fields_ = [(n, ctypes.c_int32) for n in ("width", "height")]


def declare(lib: ctypes.CDLL) -> ctypes.CDLL:
    """Argument and result types of the pose entry points on a loaded libpfcw."""
    one = [ctypes.c_void_p, ctypes.POINTER(CCam), ctypes.POINTER(CPlate), ctypes.c_void_p]
    for s in SOLVERS:
        f = getattr(lib, f"pfcw_pose_{s}")
        f.argtypes, f.restype = one, ctypes.c_int
        f = getattr(lib, f"pfcw_pose_{s}_batch")
        f.argtypes, f.restype = [ctypes.c_uint32, *one], ctypes.c_int
    lib.pfcw_pose_classify_quad.argtypes = [ctypes.c_void_p]
    lib.pfcw_pose_classify_quad.restype = ctypes.c_int
    lib.pfcw_div_q_wide.argtypes = [ctypes.c_int64, ctypes.c_int64, ctypes.c_int, ctypes.POINTER(ctypes.c_uint32)]
    lib.pfcw_div_q_wide.restype = ctypes.c_int32
    return lib


def c_solve(lib: ctypes.CDLL, solver: str, corners: NDArray[np.int64], cam: tuple[int, ...],
            plate: tuple[int, int]) -> NDArray[np.void]:
    """pfcw_pose_<solver>_batch on (N, 4, 2) Q8 corners: the raw pose_result records (pq.RESULT_DTYPE)."""
    c = np.ascontiguousarray(corners, dtype=np.int32)
    out = np.zeros(c.shape[0], dtype=pq.RESULT_DTYPE)
    rc = getattr(lib, f"pfcw_pose_{solver}_batch")(c.shape[0], c.ctypes.data, CCam(*cam), CPlate(*plate),
                                                     out.ctypes.data)
    if rc != pq.OK:
        raise RuntimeError(f"pfcw_pose_{solver}_batch returned {rc}")
    return out


def twin_solve(solver: str, corners: NDArray[np.int64], cam: tuple[int, int, int, int],
               plate: tuple[int, int]) -> pq.PoseQ:
    fn: Callable[..., pq.PoseQ] = pq.ippe if solver == "ippe" else pq.paper
    return fn(corners, cam, plate)


def golden_solve(solver: str, corners: NDArray[np.int64], cam: tuple[int, int, int, int],
                 plate: tuple[int, int]) -> Any:
    """The float reference fed the quantised inputs back (so a comparison measures the twin's arithmetic)."""
    k = Intrinsics(*(v / 2.0**pq.Q_CAM for v in cam))
    fn = solve_ippe if solver == "ippe" else solve_paper
    return fn(corners / 2.0**pq.Q_PX, k, plate[0] / 2.0**pq.Q_PLATE, plate[1] / 2.0**pq.Q_PLATE)


# ---- quads -------------------------------------------------------------------------------------------------

def bench_quads(rng: np.random.Generator, camera: Camera, plate_key: str, per_cell: int) -> F64:
    """Quads as golden/pose/bench.py draws them: per range band and noise level, per_cell poses (uniform in
    the image, yaw +-40 deg, pitch and roll +-10 deg) with iid Gaussian corner noise."""
    plate = get_plate(plate_key)
    out = []
    for band in BANDS_M:
        _, _, exact = sample_poses(rng, per_cell * len(SIGMAS_PX), camera, plate, band)
        for k, sigma in enumerate(SIGMAS_PX):
            q = exact[k * per_cell:(k + 1) * per_cell]
            out.append(q + rng.normal(0.0, sigma, q.shape) if sigma > 0 else q)
    return np.concatenate(out)


def wild_quads(rng: np.random.Generator, camera: Camera, n: int) -> F64:
    """Random quads around random centres (corners at increasing angle, so mostly clockwise, often non-convex or
    in extreme perspective): they reach BEHIND_CAMERA, OVERFLOW and the candidate statuses."""
    cen = rng.uniform([0.0, 0.0], [camera.width, camera.height], (n, 1, 2))
    ang = np.sort(rng.uniform(0.0, 2 * np.pi, (n, 4)), axis=1)
    ang = ang - ang[:, :1] + rng.uniform(np.pi, 1.5 * np.pi, (n, 1))
    rad = rng.uniform(5.0, 900.0, (n, 4))
    return np.asarray(cen + np.stack([np.cos(ang) * rad, np.sin(ang) * rad], -1))


def project(camera: Camera, R: F64, T: F64, w: float, h: float) -> F64:
    P = corners_in_camera(R, T, w, h)
    return np.stack([camera.fx * P[..., 0] / P[..., 2] + camera.cx, camera.fy * P[..., 1] / P[..., 2] + camera.cy],
                    axis=-1)


def crafted_quads(camera: Camera, w: float, h: float) -> dict[str, F64]:
    """Named degenerate and edge quads in float pixels (tests/test_fw_pose.py states each one's status)."""
    cx, cy, f = camera.cx, camera.cy, camera.fx
    ok = project(camera, np.eye(3)[None], np.array([[0.3, 0.2, 10.0]]), w, h)[0]
    behind = corners_in_camera(rotation_from_euler(math.radians(80.0), 0.0, 0.0)[None],
                               np.array([[0.0, 0.0, 0.1]]), w, h)[0]
    behind_px = np.stack([f * behind[:, 0] / behind[:, 2] + cx, f * behind[:, 1] / behind[:, 2] + cy], axis=-1)
    return {
        "ok": ok,
        "ok_corner_at_principal_point": ok - ok[0] + [cx, cy],
        "ok_centred_on_principal_point": ok - ok.mean(axis=0) + [cx, cy],
        "collinear": np.array([[500.0, 400.0], [600.0, 400.0], [700.0, 400.0], [500.0, 450.0]]),
        "collinear_bl_on_diagonal": np.array([[500.0, 400.0], [600.0, 400.0], [600.0, 450.0], [700.0, 500.0]]),
        "repeated_corner": np.array([[500.0, 400.0], [500.0, 400.0], [600.0, 450.0], [500.0, 450.0]]),
        "all_corners_equal": np.full((4, 2), 321.0),
        "anticlockwise": ok[::-1].copy(),
        "self_intersecting": ok[[0, 1, 3, 2]],
        "dart": np.array([[500.0, 400.0], [600.0, 400.0], [540.0, 420.0], [500.0, 450.0]]),
        "edge_on": np.array([[600.0, 400.0], [601.0, 400.0], [601.0, 500.0], [600.0, 500.0]]),  # 1.1 deg
        "corner_behind_camera": behind_px,
        "tiny": np.array([[640.0, 480.0], [640.0 + 2 / 256, 480.0], [640.0 + 2 / 256, 480.0 + 1 / 256],
                          [640.0, 480.0 + 1 / 256]]),
        "huge_coordinates": ok + 5000.0,
        "int32_extremes": np.array([[-1e12, -1e12], [1e12, -1e12], [1e12, 1e12], [-1e12, 1e12]]),
        "ray_beyond_45_deg": ok - ok.mean(axis=0) + [cx + 1.1 * f, cy],
    }


def make_cases(camera_name: str, plate_key: str, seed: int, per_cell: int, n_wild: int
               ) -> tuple[F64, NDArray[np.int64], tuple[int, int, int, int], tuple[int, int], int, dict[str, int]]:
    """The tests' cases for one camera: bench quads, then n_wild wild quads, then the crafted ones, as float
    pixels and quantised (corners Q8, camera Q16, plate Q24); also the bench count and the crafted rows."""
    camera, plate = preset(camera_name), get_plate(plate_key)
    rng = np.random.default_rng(seed)
    bench = bench_quads(rng, camera, plate_key, per_cell)
    crafted = crafted_quads(camera, plate.width_m, plate.height_m)
    quads = np.concatenate([bench, wild_quads(rng, camera, n_wild), np.stack(list(crafted.values()))])
    corners, cam, pl = pq.quantise(quads, camera.fx, camera.fy, camera.cx, camera.cy, plate.width_m,
                                   plate.height_m)
    rows = {name: bench.shape[0] + n_wild + i for i, name in enumerate(crafted)}
    return quads, corners, cam, pl, bench.shape[0], rows


# ---- the bench -----------------------------------------------------------------------------------------------

def _best(fn: Callable[[], object], repeats: int = 3) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def run_bench(n: int = 100_000, seed: int = 0, lib: ctypes.CDLL | None = None) -> dict[str, Any]:
    """Quads/s of the C batch entry points and of the float reference on the same n bench quads."""
    if n < 12:
        raise ValueError(f"n must be >= 12 (one quad per band and noise level), got {n}")
    if lib is None:
        from sim.fw.host import library
        lib = library()
    declare(lib)
    camera, plate = preset("eyeq3"), get_plate("cn-blue")
    quads = bench_quads(np.random.default_rng(seed), camera, "cn-blue", -(-n // 12))[:n]
    corners, cam, pl = pq.quantise(quads, camera.fx, camera.fy, camera.cx, camera.cy, plate.width_m,
                                   plate.height_m)
    k = Intrinsics(*(v / 2.0**pq.Q_CAM for v in cam))
    fq = corners / 2.0**pq.Q_PX
    w, h = pl[0] / 2.0**pq.Q_PLATE, pl[1] / 2.0**pq.Q_PLATE
    out: dict[str, Any] = {"n": n, "camera": "eyeq3", "plate": "cn-blue", "quads_per_s": {}}
    for s in SOLVERS:
        tc = _best(lambda s=s: c_solve(lib, s, corners, cam, pl))
        fn = solve_ippe if s == "ippe" else solve_paper
        tf = _best(lambda fn=fn: fn(fq, k, w, h))
        out["quads_per_s"][f"c-{s}"] = n / tc
        out["quads_per_s"][f"float-{s}"] = n / tf
        out[f"{s}_c_over_float"] = tf / tc
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=100_000, help="quads per timed batch (default 100000)")
    ap.add_argument("--json", help="write the figures here as JSON")
    args = ap.parse_args(argv)
    res = run_bench(args.n)
    for name, v in res["quads_per_s"].items():
        print(f"{name:12s} {v:12,.0f} quads/s  ({1e6 / v:.2f} us/quad)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(res, fh, indent=2)


if __name__ == "__main__":
    main()

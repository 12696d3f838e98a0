"""Plate pose in fixed point, the seed paper's closed form (pfcw_pose_paper in firmware/src/pose.c, its twin
golden/fixed/pose_q.paper), as a specification, on the same cases as tests/test_fw_pose.py (IPPE):

- the C equals the twin byte for byte on over 100,000 bench quads (eyeq3 and hd) plus wild and degenerate ones;
- every status the solver can return is hit, the second slot is no_candidate on a solve;
- the twin is within 1e-4 of the float reference's range and 1e-5 of its rotation entries on the same
  (quantised) inputs; the crossing parameters come from the exact pixel cross products, which is what keeps
  the paper's depth ratios (amplified by range / plate size) at the arithmetic's precision.

The sanitizer run of both solvers is in tests/test_fw_pose.py. About 25 s (the vectorised twin).
"""

from __future__ import annotations

import numpy as np
import pytest
from test_fw_pose import CRAFTED_STATUS, Run, check_c_equals_twin, make_runs

from golden.fixed import pose_q as pq
from golden.pose.common import PoseStatus
from sim.fw.bench_pose import CCam, CPlate, declare
from sim.fw.host import library

# where golden's paper solver answers otherwise than its IPPE on the crafted quads (CRAFTED_STATUS)
PAPER_GOLDEN = {"int32_extremes": PoseStatus.OK}


@pytest.fixture(scope="module")
def runs() -> list[Run]:
    return make_runs(declare(library()), "paper")


def _pct(a: np.ndarray) -> str:
    p = np.percentile(a, [50, 99, 99.9, 100])
    return f"p50 {p[0]:.2e}  p99 {p[1]:.2e}  p99.9 {p[2]:.2e}  max {p[3]:.2e}"


def test_paper_c_equals_twin_bit_for_bit(runs: list[Run]) -> None:
    check_c_equals_twin(runs, "paper")


def test_paper_statuses(runs: list[Run]) -> None:
    hit: dict[int, int] = {}
    for r in runs:
        for s in r.c_out["status"].tolist():
            hit[s] = hit.get(s, 0) + 1
        ok = r.c_out["status"] == pq.OK
        assert np.all(r.c_out["c0_status"][ok] == pq.OK) and np.all(r.c_out["c1_status"][ok] == pq.NO_CANDIDATE)
        assert np.all(r.c_out["c1_r00"][ok] == 1 << pq.Q_ROT) and np.all(r.c_out["c1_tz"][ok] == 0)
        assert np.all(r.c_out["c0_status"][~ok] == r.c_out["status"][~ok])
        for name, row in r.crafted.items():
            want, golden_status = CRAFTED_STATUS[name]
            assert r.c_out["status"][row] == want, (r.camera.name, name, r.c_out["status"][row])
            g_want = PAPER_GOLDEN.get(name, want if golden_status is None else golden_status)
            assert r.golden.status[row] == g_want, (name, r.golden.status[row])
    print(f"\npaper: solve statuses {dict(sorted(hit.items()))}")
    assert {pq.OK, pq.BAD_INPUT, pq.WRONG_ORDER, pq.NON_CONVEX, pq.COLLINEAR, pq.BEHIND_CAMERA, pq.EDGE_ON,
            pq.OVERFLOW} <= set(hit)


def test_paper_twin_against_float_reference(runs: list[Run]) -> None:
    print()
    for r in runs:
        b = slice(0, r.n_bench)
        t, g = r.twin, r.golden
        # the same statuses, except where the paper's range has collapsed (far plates under noise) so far that
        # a corner reprojects beyond 8 focal lengths off axis: golden solves with an RMS error of several
        # focal lengths, the twin says OVERFLOW
        differ = np.nonzero(t.status[b] != g.status[b])[0]
        collapsed = (t.status[differ] == pq.OVERFLOW) & (g.status[differ] == PoseStatus.OK) & (
            g.reproj_rms_px[differ] > 4.0 * r.camera.fx)
        print(f"paper {r.camera.name}/{r.plate_key}: statuses differ on {differ.size} of {r.n_bench} bench quads, "
              f"all collapsed solutions (golden RMS error > 4 focal lengths): {bool(collapsed.all())}")
        assert collapsed.all() and differ.size <= 10
        ok = np.nonzero((t.status[b] == pq.OK) & (g.status[b] == PoseStatus.OK))[0]
        R = t.R[ok, 0] / 2.0**pq.Q_ROT
        T = t.T[ok, 0] / 2.0**pq.Q_T
        err = t.err[ok, 0] / 2.0**pq.Q_ERR
        rng_rel = np.abs(np.linalg.norm(T, axis=-1) / g.range_m[ok] - 1.0)
        rot = np.abs(R - g.R[ok]).max(axis=(1, 2))
        derr = np.abs(err - g.reproj_rms_px[ok])
        print(f"  {ok.size} solved by both")
        print(f"  range rel error   {_pct(rng_rel)}")
        print(f"  rotation entries  {_pct(rot)}")
        print(f"  T abs error (m)   {_pct(np.abs(T - g.T[ok]).max(axis=-1))}")
        print(f"  reproj error (px) {_pct(derr)}")
        assert rng_rel.max() < 1e-4
        assert np.percentile(rot, 99.9) < 1e-5 and rot.max() < 1e-4
        # within 2e-3 px, or 1e-5 relative on the large errors (thousands of px) of collapsed solutions
        assert np.all(derr < 2e-3 + 1e-5 * g.reproj_rms_px[ok])


def test_paper_null_pointers(runs: list[Run]) -> None:
    so = declare(library())
    r = runs[0]
    res = np.zeros(1, dtype=pq.RESULT_DTYPE)
    one = np.ascontiguousarray(r.corners[:1], np.int32)
    assert so.pfcw_pose_paper(None, CCam(*r.cam), CPlate(*r.plate), res.ctypes.data) == pq.BAD_INPUT
    assert res["status"][0] == pq.BAD_INPUT and res["c0_r00"][0] == 1 << pq.Q_ROT
    assert so.pfcw_pose_paper(one.ctypes.data, None, CPlate(*r.plate), res.ctypes.data) == pq.BAD_INPUT
    assert so.pfcw_pose_paper(one.ctypes.data, CCam(*r.cam), CPlate(*r.plate), None) == pq.BAD_INPUT
    assert so.pfcw_pose_paper_batch(1, None, CCam(*r.cam), CPlate(*r.plate), res.ctypes.data) == pq.BAD_INPUT
    assert so.pfcw_pose_paper_batch(0, None, None, None, None) == pq.OK

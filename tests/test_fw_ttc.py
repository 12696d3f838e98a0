"""The TTC stage in fixed point: firmware/src/ttc.c equals its twin golden/fixed/ttc_q.py byte for byte (every
field of the ttc_result message) on every track of the built-in scenarios' recorded streams and on random and
malformed tracks; the twin follows the float specification golden.ttc within the stated losses.

Streams: sim/fw/streams.py (one trial per built-in scenario, truth detection engine, cached under build/)."""

from __future__ import annotations

import ctypes
import math
from functools import cache

import numpy as np
import pytest

from golden.fixed import ttc_q as tq
from golden.formats import TABLE
from golden.ttc import TtcConfig, TtcStatus, ttc_for_track
from sim.fw.harness import run_san_script
from sim.fw.host import library
from sim.fw.streams import GoldenFrame, Stream, builtin_names, record, replay_golden

RES = TABLE.message("ttc_result").bytes
CFG = tq.TtcConfigQ.from_golden(TtcConfig())
TIME_ONE = 1 << tq.TIME_Q


def _bind(lib: ctypes.CDLL) -> ctypes.CDLL:
    f = lib.pfcw_ttc_for_track
    f.argtypes, f.restype = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p], ctypes.c_int
    return lib


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    return _bind(library())


def c_for_track(lib: ctypes.CDLL, tr: tq.TrackStateQ, cfg: tq.TtcConfigQ = CFG) -> tuple[int, bytes]:
    tb = ctypes.create_string_buffer(tq.pack("track_state", tr))
    cb = ctypes.create_string_buffer(tq.pack("ttc_config", cfg))
    out = ctypes.create_string_buffer(RES)
    st = lib.pfcw_ttc_for_track(tb, cb, out)
    return st, out.raw


@cache
def streams() -> tuple[Stream, ...]:
    return tuple(record(n) for n in builtin_names())


@cache
def golden() -> tuple[tuple[str, list[GoldenFrame]], ...]:
    """golden's tracker (and the rest) on every stream: the track states the TTC stage takes in."""
    return tuple((s.scenario, replay_golden(s)) for s in streams())


def a_track() -> tq.TrackStateQ:
    """A confirmed track of the LVS stream, mid-approach."""
    frames = next(g for name, g in golden() if name == "lvs")
    fr = frames[len(frames) // 2]
    return tq.TrackStateQ.from_golden(next(t for t in fr.tracks if t.confirmed))


def test_enums_are_golden_ones() -> None:
    e = TABLE.enum("ttc_status")
    assert {v.name.upper(): v.value for v in e.values} == {s.name: s.value for s in TtcStatus}


def test_c_equals_twin_on_every_track_of_every_stream(c: ctypes.CDLL) -> None:
    n = 0
    for name, frames in golden():
        for k, fr in enumerate(frames):
            for t in fr.tracks:
                tr = tq.TrackStateQ.from_golden(t)
                st, got = c_for_track(c, tr)
                st_t, res = tq.for_track(tr, CFG)
                assert st == st_t == tq.CALL_OK
                assert res is not None
                want = res.to_bytes()
                if got != want:
                    pytest.fail(f"{name} frame {k} track {t.track_id}: "
                                f"{tq.first_difference('ttc_result', got, want)}")
                n += 1
    print(f"ttc C == twin on {n} track states of {len(streams())} streams")
    assert n > 1000


def _loss_rows() -> list[tuple[str, float, float, float, float, bool, bool]]:
    """(scenario, golden best TTC, twin best TTC, golden sigma, twin sigma, golden valid, twin valid) for the
    tracks the warning stage tests: confirmed, at least 0.5 s old."""
    rows = []
    for name, frames in golden():
        for fr in frames:
            for t in fr.tracks:
                if not t.confirmed or t.age_s < 0.5:
                    continue
                g = ttc_for_track(t, TtcConfig())
                _, q = tq.for_track(tq.TrackStateQ.from_golden(t), CFG)
                assert q is not None
                rows.append((name, g.best.value_s, q.best.value_s / TIME_ONE, g.best.sigma_s,
                             q.best.sigma_s / TIME_ONE, g.best.valid, q.best.status == tq.OK))
    return rows


def test_twin_follows_the_float_ttc() -> None:
    rows = _loss_rows()
    both = [r for r in rows if r[5] and r[6]]
    status_diff = sum(1 for r in rows if r[5] != r[6])
    d = np.array([abs(r[1] - r[2]) for r in both])
    ds = np.array([abs(r[3] - r[4]) for r in both])
    rel = np.array([abs(r[1] - r[2]) / r[1] for r in both])
    print(f"ttc twin vs float on {len(rows)} warning-relevant track states: validity differs in {status_diff}; "
          f"best TTC |diff| max {d.max():.2e} s, mean {d.mean():.2e} s, rel max {rel.max():.2e}; "
          f"sigma |diff| max {ds.max():.2e} s")
    assert len(both) > 500
    assert status_diff <= max(2, len(rows) // 1000)
    assert d.max() < 0.02
    assert ds.max() < 0.01


def _rand_track(rng: np.random.Generator) -> tq.TrackStateQ:
    def i32() -> int:
        b = int(rng.integers(0, 32))
        return int(rng.integers(-(1 << b), (1 << b) + 1)) if rng.random() > 0.05 else \
            int(rng.choice([-(1 << 31), (1 << 31) - 1, 0, 1, -1]))
    vals = {f: i32() for f in ("x_m", "y_m", "z_m", "vx_mps", "ax_mps2", "vy_mps", "yaw_rad", "yaw_rate_rps",
                               "var_x", "var_vx", "cov_x_vx", "var_ax", "var_y", "var_yaw", "yaw_score",
                               "camera_x_m", "width_noise_px", "scale_rate_hz", "var_scale_rate",
                               "scale_ca_rate_hz", "var_scale_ca_rate", "scale_accel_hz2", "var_scale_accel",
                               "cov_scale_ca_rate_accel")}
    return tq.TrackStateQ(time_us=int(rng.integers(0, 1 << 40)), age_us=int(rng.integers(0, 1 << 30)), track_id=1,
                          confirmed=1, measured=1, key=0, age_frames=3, hits=3, misses=0,
                          has_scale=int(rng.integers(0, 2)), **vals)


def _plausible_track(rng: np.random.Generator) -> tq.TrackStateQ:
    """Physically sensible values (ranges 0.05-150 m, speeds, noises): exercises the normal branches."""
    x = float(rng.uniform(0.05, 150.0)) * float(rng.choice([1, 1, 1, -1]))
    v = float(rng.normal(-10.0, 10.0))
    cam_x = -2.0
    depth = abs(x - cam_x)
    g = dict(x_m=x, y_m=float(rng.normal(0, 2)), z_m=0.5, vx_mps=v, ax_mps2=float(rng.normal(0, 3)), vy_mps=0.0,
             yaw_rad=0.0, yaw_rate_rps=0.0, var_x=float(rng.uniform(0, 50)), var_vx=float(rng.uniform(0, 30)),
             cov_x_vx=float(rng.normal(0, 3)), var_ax=float(rng.choice([0.0, float(rng.uniform(0, 20))])),
             var_y=0.1, var_yaw=0.01, yaw_score=0.0, camera_x_m=cam_x, width_noise_px=0.25,
             scale_rate_hz=-v / depth, var_scale_rate=float(rng.choice([0.0, float(rng.uniform(0, 0.05))])),
             scale_ca_rate_hz=-v / depth + float(rng.normal(0, 0.05)), var_scale_ca_rate=float(rng.uniform(0, 0.05)),
             scale_accel_hz2=float(rng.normal(0, 0.1)), var_scale_accel=float(rng.uniform(0, 0.02)),
             cov_scale_ca_rate_accel=float(rng.normal(0, 0.005)))
    q = {k: tq.to_q(val, tq.TRATE_VAR_Q if k.startswith(("var_scale", "cov_scale")) else
                    tq.TRATE_Q if k.startswith("scale") else 24 if k.startswith("yaw") or k == "var_yaw" else 16)
         for k, val in g.items()}
    return tq.TrackStateQ(time_us=0, age_us=10**6, track_id=1, confirmed=1, measured=1, key=0, age_frames=30,
                          hits=30, misses=0, has_scale=int(rng.random() > 0.1), **q)


def _check_random(lib: ctypes.CDLL, n: int, seed: int) -> int:
    rng = np.random.default_rng(seed)
    cfgs = [CFG, tq.TtcConfigQ(CFG.max_ttc_s, CFG.accel_significance_sigma, 1, 0),
            tq.TtcConfigQ(64 << 16, 0, 0, 1), tq.TtcConfigQ(1, 64 << 16, 1, 1)]
    flagged = 0
    for i in range(n):
        tr = _rand_track(rng) if i % 2 else _plausible_track(rng)
        cfg = cfgs[i % len(cfgs)]
        st, got = c_for_track(lib, tr, cfg)
        st_t, res = tq.for_track(tr, cfg)
        assert st == st_t == tq.CALL_OK
        assert res is not None
        want = res.to_bytes()
        assert got == want, f"case {i}: {tq.first_difference('ttc_result', got, want)}"
        flagged += res.flags != 0
    return flagged


def test_random_and_extreme_tracks_match(c: ctypes.CDLL) -> None:
    flagged = _check_random(c, 6000, 7)
    print(f"ttc C == twin on 6000 random tracks (half with extreme ints), {flagged} raised fx flags")
    assert flagged > 100  # the extreme half saturates: the flags are set, the results still equal


def test_bad_config_and_null_arguments_give_status(c: ctypes.CDLL) -> None:
    tr = a_track()
    for bad in (tq.TtcConfigQ(0, 1, 1, 1), tq.TtcConfigQ(-5, 1, 1, 1), tq.TtcConfigQ((64 << 16) + 1, 1, 1, 1),
                tq.TtcConfigQ(CFG.max_ttc_s, -1, 1, 1), tq.TtcConfigQ(CFG.max_ttc_s, 1, 0, 0),
                tq.TtcConfigQ(CFG.max_ttc_s, 1, 2, 1)):
        st, raw = c_for_track(c, tr, bad)
        assert st == tq.CALL_BAD_CONFIG and raw == bytes(RES), bad
        assert tq.for_track(tr, bad) == (tq.CALL_BAD_CONFIG, None)
    out = ctypes.create_string_buffer(RES)
    cb = ctypes.create_string_buffer(tq.pack("ttc_config", CFG))
    assert c.pfcw_ttc_for_track(None, cb, out) == tq.CALL_NULL_ARG
    assert c.pfcw_ttc_for_track(ctypes.create_string_buffer(tq.pack("track_state", tr)), None, out) == tq.CALL_NULL_ARG


def test_degenerate_tracks_give_status_codes() -> None:
    base = a_track()
    _, r = tq.for_track(tq.TrackStateQ(**{**base.__dict__, "x_m": 0}), CFG)
    assert r is not None and r.range.status == tq.BAD_INPUT and r.enhanced.status == tq.BAD_INPUT
    _, r = tq.for_track(tq.TrackStateQ(**{**base.__dict__, "x_m": 1 << 16, "vx_mps": 1 << 16, "has_scale": 0}), CFG)
    assert r is not None and r.range.status == tq.NO_CLOSING and r.scale.status == tq.TOO_FEW_SAMPLES
    assert r.best.status == tq.NO_CLOSING and r.best.value_s == tq.TIME_INF


SAN_SCRIPT = """
import ctypes, sys
sys.path.insert(0, {root!r})
import tests.test_fw_ttc as t
lib = t._bind(ctypes.CDLL({lib!r}))
t._check_random(lib, 800, 11)
print("ok")
"""


def test_sanitizer_build_is_clean_on_random_tracks() -> None:
    """ASan + UBSan build (firmware/Makefile host-san) on the random cases, in a child process (the sanitizer
    runtime must be preloaded)."""
    run_san_script(SAN_SCRIPT)


def test_twin_reference_points() -> None:
    """Hand-checked values: 40 m at 20 m/s is a 2 s TTC, sigma from var_vx = 1 m^2/s^2: 0.1 s."""
    fl = tq.FxFlags()
    rmin = tq.min_rate(CFG, fl)
    e = tq.from_range(40 << 16, 20 << 16, 0, 1 << 16, 0, rmin, fl)
    assert e.status == tq.OK and e.value_s == 2 * TIME_ONE
    assert math.isclose(e.sigma_s / TIME_ONE, 0.1, abs_tol=2e-5)
    assert fl.bits == 0

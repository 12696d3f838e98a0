"""The plate tracker in fixed point: firmware/src/track.c equals its twin golden/fixed/track_q.py byte for byte
(status, flags and every field of every track_state, every frame) on the built-in scenarios' recorded
measurement streams and on random and malformed inputs (out-of-range values, a flood of measurements beyond the
table's maximum, zero dt, time going backwards: status codes, no crash, sanitizer build clean); the twin follows
the float specification golden.track (same tracks every frame; positions, speeds and TTC within the stated
losses), and the whole fixed-point chain tracker -> threat -> TTC -> warning gives golden's warning onsets.

Streams: sim/fw/streams.py (one trial per built-in scenario, truth detection engine, cached under build/)."""

from __future__ import annotations

import ctypes
from dataclasses import replace
from functools import cache
from typing import Any

import numpy as np
import pytest

from golden.fixed import track_q as kq
from golden.fixed import ttc_q as tq
from golden.fixed import warn_q as wq
from golden.formats import TABLE
from golden.track import TrackerConfig
from golden.ttc import TtcConfig, ttc_for_track
from golden.warn import WarnConfig
from sim.fw.harness import declare, run_san_script
from sim.fw.host import library
from sim.fw.streams import GoldenFrame, Stream, builtin_names, record, replay_golden
from sim.scenarios.spec import builtin_spec

STATE = TABLE.message("track_state").bytes
MEAS = TABLE.message("track_meas").bytes
VP = ctypes.c_void_p
TIME_ONE = 1 << tq.TIME_Q


def _bind(lib: ctypes.CDLL) -> ctypes.CDLL:
    sig: dict[str, tuple[list[Any], Any]] = {
        "pfcw_track_tracker_bytes": ([], ctypes.c_uint32), "pfcw_track_init": ([VP], None),
        "pfcw_track_update": ([VP, ctypes.c_int64, VP, ctypes.c_uint32, VP, VP, VP, VP], ctypes.c_int),
        "pfcw_track_config_ok": ([VP], ctypes.c_int)}
    return declare(lib, sig)


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    return _bind(library())


class CTracker:
    def __init__(self, lib: ctypes.CDLL, cfg: kq.TrackConfigQ) -> None:
        self.lib = lib
        self.mem = ctypes.create_string_buffer(lib.pfcw_track_tracker_bytes())
        lib.pfcw_track_init(self.mem)
        self.cfg = ctypes.create_string_buffer(cfg.to_bytes(), len(cfg.to_bytes()))

    def update(self, t_us: int, meas: list[kq.MeasQ], raw: bytes | None = None) -> tuple[int, list[bytes], int]:
        data = raw if raw is not None else b"".join(m.to_bytes() for m in meas)
        n = len(data) // MEAS
        mb = ctypes.create_string_buffer(data, len(data)) if data else None
        out = ctypes.create_string_buffer(STATE * kq.MAX_TRACKS)
        n_out, flags = ctypes.c_uint32(99), ctypes.c_uint32(0)
        st = self.lib.pfcw_track_update(self.mem, t_us, mb, n, self.cfg, out, ctypes.byref(n_out),
                                        ctypes.byref(flags))
        if st not in (kq.ST_OK, kq.ST_TABLE_FULL):
            return st, [], 0
        return st, [out.raw[i * STATE:(i + 1) * STATE] for i in range(n_out.value)], flags.value


@cache
def streams() -> tuple[Stream, ...]:
    return tuple(record(n) for n in builtin_names())


@cache
def golden() -> tuple[list[GoldenFrame], ...]:
    return tuple(replay_golden(s) for s in streams())


@cache
def config(name: str) -> kq.TrackConfigQ:
    return kq.TrackConfigQ.from_golden(TrackerConfig(), builtin_spec(name).camera)


def _meas(s: Stream) -> list[list[kq.MeasQ]]:
    keys: dict[str | None, int] = {}
    return [[kq.MeasQ.from_golden(m, keys) for m in fr.measurements] for fr in s.frames]


@cache
def twin_states(i: int) -> list[list[tq.TrackStateQ]]:
    s = streams()[i]
    trk = kq.TrackerQ()
    out = []
    for fr, ms in zip(s.frames, _meas(s), strict=True):
        st, states, _ = kq.update(trk, round(fr.t_s * 1e6), ms, config(s.scenario))
        assert st == kq.ST_OK
        out.append(states)
    return out


def test_enums_and_layouts() -> None:
    assert [v.name for v in TABLE.enum("track_status").values][:4] == ["ok", "null_arg", "bad_config",
                                                                       "time_not_increasing"]
    half = kq.PI // 2  # pi / 2 rounded down: folding maps onto [-half, pi - half)
    assert kq.fold_yaw(kq.PI - half) == -half and kq.fold_yaw(-half) == -half and kq.fold_yaw(half) == half
    assert all(-half <= kq.fold_yaw(a) < kq.PI - half for a in range(-(1 << 31), 1 << 31, 99991))


def _check_streams(c: ctypes.CDLL, names: tuple[str, ...] | None = None) -> tuple[int, int]:
    """C == twin (status, flags, every byte of every track state) on every frame of the streams; (frames,
    states)."""
    frames = states = 0
    for i, s in enumerate(streams()):
        if names is not None and s.scenario not in names:
            continue
        cfg = config(s.scenario)
        ct = CTracker(c, cfg)
        trk = kq.TrackerQ()
        for k, (fr, ms) in enumerate(zip(s.frames, _meas(s), strict=True)):
            t = round(fr.t_s * 1e6)
            st, want, fl = kq.update(trk, t, ms, cfg)
            cst, got, cfl = ct.update(t, ms)
            assert (cst, len(got)) == (st, len(want)), f"{s.scenario} frame {k}"
            for g, w in zip(got, want, strict=True):
                wb = tq.pack("track_state", w)
                if g != wb:
                    pytest.fail(f"{s.scenario} frame {k} track {w.track_id}: "
                                f"{tq.first_difference('track_state', g, wb)}")
            assert cfl == fl, f"{s.scenario} frame {k}: flags C {cfl} != twin {fl}"
            frames += 1
            states += len(want)
        assert i >= 0
    return frames, states


def test_c_equals_twin_on_every_frame_of_every_stream(c: ctypes.CDLL) -> None:
    frames, states = _check_streams(c)
    print(f"track C == twin on {frames} frames ({states} track states) of {len(streams())} streams")
    assert frames > 2000


def test_twin_follows_the_float_tracker() -> None:
    worst = {"x_m": 0.0, "vx_mps": 0.0, "y_m": 0.0, "scale_rate_hz": 0.0, "ttc_s": 0.0}
    id_frames = n_ttc = validity = 0
    ttc_cfg = tq.TtcConfigQ.from_golden(TtcConfig())
    for i, g in enumerate(golden()):
        for gf, qs in zip(g, twin_states(i), strict=True):
            if [t.track_id for t in gf.tracks] != [t.track_id for t in qs]:
                id_frames += 1
                continue
            for gt, qt in zip(gf.tracks, qs, strict=True):
                worst["x_m"] = max(worst["x_m"], abs(gt.x_m - qt.x_m / 65536))
                worst["y_m"] = max(worst["y_m"], abs(gt.y_m - qt.y_m / 65536))
                worst["vx_mps"] = max(worst["vx_mps"], abs(gt.vx_mps - qt.vx_mps / 65536))
                if qt.has_scale:
                    worst["scale_rate_hz"] = max(worst["scale_rate_hz"],
                                                 abs(gt.scale_rate_hz - qt.scale_rate_hz / 2 ** 24))
                if gt.confirmed and gt.age_s >= 0.5:
                    a = ttc_for_track(gt, TtcConfig()).best
                    _, b = tq.for_track(qt, ttc_cfg)
                    assert b is not None
                    if a.valid and b.best.status == tq.OK:
                        worst["ttc_s"] = max(worst["ttc_s"], abs(a.value_s - b.best.value_s / TIME_ONE))
                        n_ttc += 1
                    elif a.valid != (b.best.status == tq.OK):
                        validity += 1
    print(f"track twin vs float: track ids differ in {id_frames} frames; worst |diff| "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()) + f" (TTC over {n_ttc} warning-relevant states, "
          f"validity differs in {validity})")
    assert id_frames == 0 and validity <= 2
    assert worst["x_m"] < 0.005 and worst["vx_mps"] < 0.02 and worst["ttc_s"] < 0.02


def test_whole_fixed_point_chain_gives_golden_onsets() -> None:
    """Twin tracker -> twin select_threat -> twin TTC -> twin state machine, against golden's pipeline."""
    cfg = wq.WarnConfigQ.from_golden(WarnConfig())
    worst_shift, worst_ttc, n_on = 0, 0.0, 0
    lines = []
    for i, (s, g) in enumerate(zip(streams(), golden(), strict=True)):
        st = wq.WarnState()
        levels, outs = [], []
        for fr, states in zip(s.frames, twin_states(i), strict=True):
            assert fr.own is not None
            own = wq.OwnMotionQ.from_golden(fr.own)
            _, idx = wq.select_threat(states, own, cfg)
            _, out = wq.update(st, round(fr.t_s * 1e6), states[idx] if idx >= 0 else None, own,
                               wq.HealthQ.from_golden(fr.health), None, cfg)
            assert out is not None
            levels.append(out.level)
            outs.append(out)
        gl = [int(f.warn.level) for f in g]
        go = [(k, lv) for k, lv in enumerate(gl) if lv > (gl[k - 1] if k else 0)]
        qo = [(k, lv) for k, lv in enumerate(levels) if lv > (levels[k - 1] if k else 0)]
        assert [lv for _, lv in go] == [lv for _, lv in qo], f"{s.scenario}: {go} vs {qo}"
        for (kg, _), (kq_, _) in zip(go, qo, strict=True):
            worst_shift = max(worst_shift, abs(kg - kq_))
            if g[kg].warn.ttc_valid and outs[kq_].ttc_valid:
                worst_ttc = max(worst_ttc, abs(g[kg].warn.ttc_s - outs[kq_].ttc_s / TIME_ONE))
            n_on += 1
        lines.append(f"{s.scenario}: onsets {[k for k, _ in go]} (golden) vs {[k for k, _ in qo]} (fixed)")
    print("\n".join(lines))
    print(f"fixed-point chain vs golden: {n_on} onsets, worst shift {worst_shift} frame(s), worst onset TTC diff "
          f"{worst_ttc:.2e} s")
    assert n_on >= 15 and worst_shift <= 1 and worst_ttc < 0.02


def _rand_meas(rng: np.random.Generator, extreme: bool) -> kq.MeasQ:
    def v(lo: float, hi: float, q: int) -> int:
        if extreme and rng.random() < 0.3:
            return int(rng.choice([1, (1 << 31) - 1, 1 << 20, int(rng.integers(1, 1 << 31))]))
        return int(rng.uniform(lo, hi) * (1 << q))

    n = int(rng.integers(1, 3))
    cands = []
    for _ in range(n):
        z = v(3.0, 160.0, 16)
        t = [v(-30.0, 30.0, 16) if not extreme or rng.random() > 0.2 else -v(0, 1 << 14, 0), v(-3.0, 3.0, 16), z]
        cands.append(kq.CandQ(t, int(rng.uniform(-1.5, 1.5) * (1 << 24)), v(0.0, 2.0, 16)))
    return kq.MeasQ(int(rng.integers(0, 3)), v(4.0, 200.0, 16), cands)


def _random_frames(lib: ctypes.CDLL, n_seq: int, seed: int) -> dict[str, int]:
    """Random measurement sequences (plausible and extreme values, floods beyond the maximum, malformed ones,
    zero and negative time steps): C == twin in status, flags and every output byte."""
    rng = np.random.default_rng(seed)
    cfg = config("lvs")
    counts = {"ok": 0, "full": 0, "flood": 0, "bad": 0, "time": 0, "states": 0}
    for seq in range(n_seq):
        extreme = seq % 2 == 1
        trk = kq.TrackerQ()
        ct = CTracker(lib, cfg)
        t = int(rng.integers(0, 1 << 40))
        base = [_rand_meas(rng, False) for _ in range(int(rng.integers(1, 4)))]
        for _ in range(40):
            r = rng.random()
            t += 0 if r < 0.03 else -int(rng.integers(1, 10**5)) if r < 0.05 else \
                int(rng.integers(1, 2 * 10**6)) if r < 0.08 else 33_333
            ms = []
            for m in base:  # the same plates again, moved a little (so tracks form), sometimes missed
                if rng.random() < 0.85:
                    mm = replace(m, cands=[replace(cd, t=[x + int(rng.normal(0, 0.05) * 65536) for x in cd.t])
                                           for cd in m.cands], width_px=m.width_px + int(rng.normal(0, 0.3) * 65536))
                    ms.append(mm)
            ms += [_rand_meas(rng, extreme) for _ in range(int(rng.integers(0, 3 if rng.random() > 0.05 else 12)))]
            if rng.random() < 0.03 and ms:
                bad = ms[0]
                ms[0] = [replace(bad, width_px=0), replace(bad, cands=[]),
                         replace(bad, cands=[replace(bad.cands[0], t=[0, 0, -5])])][int(rng.integers(3))]
            for m in ms:
                for cd in m.cands:
                    cd.t = [max(-(1 << 31), min((1 << 31) - 1, x)) for x in cd.t]
                m.width_px = max(-(1 << 31), min((1 << 31) - 1, m.width_px))
            st, want, fl = kq.update(trk, t, ms, cfg)
            cst, got, cfl = ct.update(t, ms)
            assert cst == st, (seq, t)
            for g_, w in zip(got, want, strict=True):
                wb = tq.pack("track_state", w)
                assert g_ == wb, f"seq {seq} t {t}: {tq.first_difference('track_state', g_, wb)}"
            assert len(got) == len(want)
            assert cfl == fl, (seq, t)
            key = {kq.ST_OK: "ok", kq.ST_TABLE_FULL: "full", kq.ST_TOO_MANY_MEASUREMENTS: "flood",
                   kq.ST_BAD_MEASUREMENT: "bad", kq.ST_TIME_NOT_INCREASING: "time"}[st]
            counts[key] += 1
            counts["states"] += len(want)
    return counts


def test_random_and_malformed_frames_match(c: ctypes.CDLL) -> None:
    counts = _random_frames(c, 60, 3)
    print(f"track C == twin on 2400 random frames: {counts}")
    assert counts["ok"] > 1000 and counts["flood"] > 10 and counts["bad"] > 10 and counts["time"] > 20
    assert counts["full"] > 0


def _random_config(rng: np.random.Generator) -> kq.TrackConfigQ:
    """A configuration drawn log-uniformly over its stated ranges (config_ok), to reach the bounds."""
    base = config("lvs")
    d: dict[str, Any] = dict(base.__dict__)

    def lu(hi_bits: int) -> int:
        return max(1, int(2.0 ** rng.uniform(0, hi_bits)))

    for k in ("range_sigma_min_m", "bearing_sigma_rad", "yaw_sigma_rad", "yaw_ref_range_m", "reproj_sigma_px",
              "jerk_psd", "lateral_accel_psd", "height_rate_psd", "yaw_accel_psd", "init_speed_sigma_mps",
              "init_accel_sigma_mps2", "init_lateral_speed_sigma_mps", "init_yaw_rate_sigma_rps", "gate_chi2",
              "width_sigma_px", "scale_cv_accel_psd", "scale_jerk_psd"):
        if rng.random() < 0.5:
            d[k] = lu(24)
    d["range_sigma_rel_at_ref"] = lu(28)
    d["ref_range_m"] = max(1 << 16, lu(24))
    d["range_bias_sigmas"] = int(rng.integers(0, 16 << 16))
    d["width_noise_prior_frames"], d["width_noise_memory_frames"] = lu(12), lu(12)
    d["hyp_score_max"] = lu(24)
    d["hyp_step_max"] = int(rng.integers(1, d["hyp_score_max"] + 1))
    d["hyp_switch"] = int(rng.integers(1, d["hyp_score_max"])) if d["hyp_score_max"] > 1 else 1
    out = kq.TrackConfigQ(**d)
    return out if kq.config_ok(out) else base


def test_configs_at_their_bounds_match(c: ctypes.CDLL) -> None:
    """The LVS stream under random configurations spanning the stated ranges: C == twin."""
    rng = np.random.default_rng(21)
    s = next(x for x in streams() if x.scenario == "lvs")
    ms_all = _meas(s)
    n_ok = 0
    for _ in range(8):
        cfg = _random_config(rng)
        assert kq.config_ok(cfg)
        trk, ct = kq.TrackerQ(), CTracker(c, cfg)
        for fr, ms in zip(s.frames[::2], ms_all[::2], strict=True):
            t = round(fr.t_s * 1e6)
            st, want, fl = kq.update(trk, t, ms, cfg)
            cst, got, cfl = ct.update(t, ms)
            assert (cst, cfl) == (st, fl)
            for g_, w in zip(got, want, strict=True):
                wb = tq.pack("track_state", w)
                assert g_ == wb, tq.first_difference("track_state", g_, wb)
            n_ok += st == kq.ST_OK
    assert n_ok > 400


def test_malformed_calls_give_status_codes(c: ctypes.CDLL) -> None:
    cfg = config("lvs")
    ct = CTracker(c, cfg)
    m = kq.MeasQ(0, 20 << 16, [kq.CandQ([0, 0, 40 << 16], 0, 1 << 14)])
    assert ct.update(1000, [m])[0] == kq.ST_OK
    assert ct.update(1000, [m])[0] == kq.ST_TIME_NOT_INCREASING
    assert ct.update(10, [m])[0] == kq.ST_TIME_NOT_INCREASING
    assert ct.update(2000, [m] * (kq.MAX_MEAS + 1))[0] == kq.ST_TOO_MANY_MEASUREMENTS
    flat = bytearray(m.to_bytes())
    flat[4:8] = (3).to_bytes(4, "little")  # n_cand 3
    assert ct.update(2000, [], raw=bytes(flat))[0] == kq.ST_BAD_MEASUREMENT
    assert ct.update(2000, [replace(m, width_px=-1)])[0] == kq.ST_BAD_MEASUREMENT
    out = ctypes.create_string_buffer(STATE * kq.MAX_TRACKS)
    n_out, fl = ctypes.c_uint32(0), ctypes.c_uint32(0)
    assert c.pfcw_track_update(None, 3000, None, 0, ct.cfg, out, ctypes.byref(n_out), ctypes.byref(fl)) \
        == kq.ST_NULL_ARG
    assert c.pfcw_track_update(ct.mem, 3000, None, 2, ct.cfg, out, ctypes.byref(n_out), ctypes.byref(fl)) \
        == kq.ST_NULL_ARG
    for bad in (replace(cfg, confirm_hits=cfg.confirm_window + 1), replace(cfg, gate_chi2=0),
                replace(cfg, cam_width=0), replace(cfg, width_noise_memory_frames=0),
                replace(cfg, ref_range_m=1), replace(cfg, hyp_switch=cfg.hyp_score_max)):
        assert not kq.config_ok(bad)
        b = bad.to_bytes()
        assert c.pfcw_track_config_ok(ctypes.create_string_buffer(b, len(b))) == 0
    st, states, _ = ct.update(2000, [m])  # the refused calls changed nothing
    assert st == kq.ST_OK and len(states) == 1


def _check_atan2(lib: ctypes.CDLL, n: int, seed: int) -> tuple[int, float]:
    """fxtrig atan2: C == twin on random vectors of every scale and on the edges; (cases, worst error in rad on
    vectors at least 2^29 long, as the tracker's unit normals are 2^30)."""
    import math

    from golden.fixed import fxtrig

    f = lib.pfcw_atan2_q30
    f.argtypes, f.restype = [ctypes.c_int64, ctypes.c_int64, ctypes.POINTER(ctypes.c_uint32)], ctypes.c_int64
    rng = np.random.default_rng(seed)
    worst = 0.0
    cases = [(0, 1), (1, 0), (0, -1), (-1, 0), (1, -1), (-1, -1), (0, 0), (1 << 60, 1), (5, -(1 << 59)),
             ((1 << 60) - 1, -((1 << 60) - 1))]
    for _ in range(n):
        b = int(rng.integers(1, 61))
        cases.append((int(rng.integers(-(1 << b), 1 << b)), int(rng.integers(-(1 << b), 1 << b))))
    for y, x in cases:
        fl, cfl = kq.FxFlags(), ctypes.c_uint32(0)
        want = fxtrig.atan2_q30(y, x, fl)
        assert f(y, x, ctypes.byref(cfl)) == want and cfl.value == fl.bits, (y, x)
        if fl.bits == 0 and max(abs(x), abs(y)) >= 1 << 29:
            worst = max(worst, abs(want / 2 ** 30 - math.atan2(y, x)))
    return len(cases), worst


def test_atan2_is_exact_twin_and_accurate(c: ctypes.CDLL) -> None:
    n, worst = _check_atan2(c, 4000, 31)
    print(f"fxtrig atan2: C == twin on {n} vectors, worst error {worst:.2e} rad (vectors >= 2^29)")
    assert worst < 1e-7


def test_candidates_from_pose_give_golden_yaws(c: ctypes.CDLL) -> None:
    """cand_from_pose on every candidate of the streams (golden's float R, T rounded to the pose formats): the
    yaw of golden yaw_in_body within 1e-6 rad; C == twin."""
    from golden.track import yaw_in_body

    f = c.pfcw_track_cand_from_pose
    f.argtypes, f.restype = [VP, VP, ctypes.c_int32, VP, VP, ctypes.POINTER(ctypes.c_uint32)], None
    worst, n = 0.0, 0
    for s in streams()[:6]:
        cfg = config(s.scenario)
        cb = ctypes.create_string_buffer(cfg.to_bytes(), len(cfg.to_bytes()))
        for fr in s.frames[::3]:
            for m in fr.measurements:
                for cd in m.candidates:
                    R = [[tq.to_q(float(v), 30) for v in row] for row in cd.R]
                    T = [tq.to_q(float(v), kq.POSE_TQ) for v in cd.T]
                    e = tq.to_q(cd.reproj_rms_px, kq.POSE_ERRQ)
                    fl = kq.FxFlags()
                    want = kq.cand_from_pose(R, T, e, cfg, fl)
                    out, cfl = ctypes.create_string_buffer(20), ctypes.c_uint32(0)
                    rb = np.array(R, dtype="<i4").tobytes()
                    tb = np.array(T, dtype="<i4").tobytes()
                    f(rb, tb, e, cb, out, ctypes.byref(cfl))
                    got = list(np.frombuffer(out.raw, dtype="<i4"))
                    assert got == [*want.t, want.yaw, want.reproj] and cfl.value == fl.bits
                    d = abs(want.yaw / 2 ** 24 - yaw_in_body(cd.R, m.camera))
                    worst = max(worst, min(d, abs(d - np.pi)))
                    n += 1
    print(f"cand_from_pose: C == twin on {n} candidates, worst yaw error vs golden {worst:.2e} rad")
    assert n > 300 and worst < 1e-6


SAN_SCRIPT = """
import ctypes, sys
sys.path.insert(0, {root!r})
import tests.test_fw_track as t
lib = t._bind(ctypes.CDLL({lib!r}))
t._random_frames(lib, 10, 17)
t._check_atan2(lib, 2000, 18)
t._check_streams(lib, ("lvd", "parked-cars"))
print("ok")
"""


def test_sanitizer_build_is_clean_on_random_frames() -> None:
    run_san_script(SAN_SCRIPT)

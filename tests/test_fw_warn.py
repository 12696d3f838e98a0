"""The warning stage in fixed point: firmware/src/warn.c equals its twin golden/fixed/warn_q.py byte for byte
(every field of the warn_output message, every tick) when the built-in scenarios' recorded streams are replayed
through select_threat and the state machine, and on random and malformed inputs (out-of-range values, zero dt,
time going backwards, too many tracks, bad configs: status codes, no crash, sanitizer build clean); the twin
follows the float specification golden.warn: same level in (nearly) every frame, every warning onset within one
frame, the TTC at the onset within 0.02 s.

Streams: sim/fw/streams.py (one trial per built-in scenario, truth detection engine, cached under build/)."""

from __future__ import annotations

import ctypes
from dataclasses import replace
from functools import cache
from typing import Any

import numpy as np
import pytest

from golden.fixed import ttc_q as tq
from golden.fixed import warn_q as wq
from golden.formats import TABLE
from golden.warn import Metric, Reason, WarnConfig, WarnLevel
from golden.warn.config import IsoParams, MazdaParams
from sim.fw.harness import declare, run_san_script
from sim.fw.host import library
from sim.fw.streams import GoldenFrame, Stream, builtin_names, record, replay_golden

OUT = TABLE.message("warn_output").bytes
CFG = wq.WarnConfigQ.from_golden(WarnConfig())
TIME_ONE = 1 << tq.TIME_Q
VP = ctypes.c_void_p


def _bind(lib: ctypes.CDLL) -> ctypes.CDLL:
    sig: dict[str, tuple[list[Any], Any]] = {
        "pfcw_warn_state_bytes": ([], ctypes.c_uint32), "pfcw_warn_init": ([VP], None),
        "pfcw_warn_update": ([VP, ctypes.c_int64, VP, VP, VP, VP, VP, VP], ctypes.c_int),
        "pfcw_warn_select_threat": ([VP, ctypes.c_uint32, VP, VP, VP], ctypes.c_int),
        "pfcw_warn_confident_metrics": ([ctypes.c_int32, ctypes.c_int32, VP, VP, VP, VP, VP], ctypes.c_int),
        "pfcw_warn_config_ok": ([VP], ctypes.c_int)}
    return declare(lib, sig)


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    return _bind(library())


def _buf(b: bytes) -> ctypes.Array[ctypes.c_char]:
    return ctypes.create_string_buffer(b, len(b))


class CMachine:
    """The C state machine and threat selection behind the twin's call signatures."""

    def __init__(self, lib: ctypes.CDLL, cfg: wq.WarnConfigQ = CFG) -> None:
        self.lib = lib
        self.state = ctypes.create_string_buffer(lib.pfcw_warn_state_bytes())
        lib.pfcw_warn_init(self.state)
        self.cfg = _buf(cfg.to_bytes())

    def update(self, t_us: int, track: tq.TrackStateQ | None, own: wq.OwnMotionQ, health: wq.HealthQ,
               ttc: tq.TtcResultQ | None = None) -> tuple[int, bytes]:
        out = ctypes.create_string_buffer(OUT)
        tb = None if track is None else _buf(tq.pack("track_state", track))
        rb = None if ttc is None else _buf(ttc.to_bytes())
        st = self.lib.pfcw_warn_update(self.state, t_us, tb, _buf(tq.pack("warn_own_motion", own)),
                                       _buf(tq.pack("warn_health", health)), rb, self.cfg, out)
        return st, out.raw

    def select(self, tracks: list[tq.TrackStateQ], own: wq.OwnMotionQ) -> tuple[int, int]:
        arr = _buf(b"".join(tq.pack("track_state", t) for t in tracks)) if tracks else None
        idx = ctypes.c_int32(-99)
        st = self.lib.pfcw_warn_select_threat(arr, len(tracks), _buf(tq.pack("warn_own_motion", own)), self.cfg,
                                              ctypes.byref(idx))
        return st, idx.value


@cache
def streams() -> tuple[Stream, ...]:
    return tuple(record(n) for n in builtin_names())


@cache
def golden() -> tuple[list[GoldenFrame], ...]:
    """golden's pipeline (tracker, threat, TTC, state machine) on every stream, in the order of streams()."""
    return tuple(replay_golden(s) for s in streams())


def test_enums_are_golden_ones() -> None:
    assert {v.name.upper(): v.value for v in TABLE.enum("warn_level").values} == {x.name: x.value for x in WarnLevel}
    assert {v.name.upper(): v.value for v in TABLE.enum("warn_reason").values} == {x.name: x.value for x in Reason}
    assert all(TABLE.enum("warn_reason").value(m.key) == m.value for m in Metric)


def _replay_twin_and_c(lib: ctypes.CDLL | None, s: Stream,
                       g: list[GoldenFrame]) -> list[tuple[wq.WarnOutputQ, bytes | None]]:
    """Every frame of a stream (golden's tracks, converted) through the twin's (and, with lib, the C) threat
    selection and state machine."""
    st = wq.WarnState()
    cm = CMachine(lib) if lib is not None else None
    outs: list[tuple[wq.WarnOutputQ, bytes | None]] = []
    for k, (fr, gf) in enumerate(zip(s.frames, g, strict=True)):
        assert fr.own is not None
        tracks = [tq.TrackStateQ.from_golden(t) for t in gf.tracks]
        own = wq.OwnMotionQ.from_golden(fr.own)
        health = wq.HealthQ.from_golden(fr.health)
        sel = wq.select_threat(tracks, own, CFG)
        assert sel[0] == wq.ST_OK
        threat = tracks[sel[1]] if sel[1] >= 0 else None
        t_us = round(fr.t_s * 1e6)
        status, out = wq.update(st, t_us, threat, own, health, None, CFG)
        assert status == wq.ST_OK and out is not None
        got = None
        if cm is not None:
            csel = cm.select(tracks, own)
            assert csel == sel, f"{s.scenario} frame {k}: select_threat C {csel} != twin {sel}"
            cst, got = cm.update(t_us, threat, own, health)
            assert cst == wq.ST_OK
            want = out.to_bytes()
            if got != want:
                pytest.fail(f"{s.scenario} frame {k}: {tq.first_difference('warn_output', got, want)}")
        outs.append((out, got))
    return outs


def test_c_equals_twin_on_every_tick_of_every_stream(c: ctypes.CDLL) -> None:
    n = 0
    for s, g in zip(streams(), golden(), strict=True):
        n += len(_replay_twin_and_c(c, s, g))
    print(f"warn C == twin on {n} ticks of {len(streams())} streams (select_threat and every warn_output field)")
    assert n > 2000


def _onsets(levels: list[int]) -> list[tuple[int, int]]:
    """(frame, level) of every rise in level."""
    out, prev = [], 0
    for k, lv in enumerate(levels):
        if lv > prev:
            out.append((k, lv))
        prev = lv
    return out


def test_twin_follows_the_float_warning() -> None:
    frames = mismatched = 0
    worst_shift, worst_ttc = 0, 0.0
    n_onsets = 0
    lines = []
    for s, g in zip(streams(), golden(), strict=True):
        outs = _replay_twin_and_c(None, s, g)
        g_levels = [int(gf.warn.level) for gf in g]
        q_levels = [o.level for o, _ in outs]
        frames += len(g_levels)
        mismatched += sum(1 for a, b in zip(g_levels, q_levels, strict=True) if a != b)
        go, qo = _onsets(g_levels), _onsets(q_levels)
        assert [lv for _, lv in go] == [lv for _, lv in qo], f"{s.scenario}: onsets {go} vs {qo}"
        for (kg, _), (kq, _) in zip(go, qo, strict=True):
            worst_shift = max(worst_shift, abs(kg - kq))
            wg = g[kg].warn
            oq = outs[kq][0]
            if wg.ttc_valid and oq.ttc_valid:
                worst_ttc = max(worst_ttc, abs(wg.ttc_s - oq.ttc_s / TIME_ONE))
            n_onsets += 1
        lines.append(f"{s.scenario}: {len(go)} onsets, frames {[k for k, _ in go]} vs {[k for k, _ in qo]}")
    print("\n".join(lines))
    print(f"warn twin vs float: {n_onsets} onsets, worst shift {worst_shift} frame(s), worst onset TTC diff "
          f"{worst_ttc:.2e} s; level differs in {mismatched} of {frames} frames")
    assert n_onsets >= 15
    assert worst_shift <= 1
    assert worst_ttc < 0.02
    assert mismatched <= max(2, frames // 200)


def test_float_threat_selection_is_followed() -> None:
    """select_threat on the converted tracks picks golden's track in every frame of every stream."""
    for s, g in zip(streams(), golden(), strict=True):
        for k, (fr, gf) in enumerate(zip(s.frames, g, strict=True)):
            assert fr.own is not None
            tracks = [tq.TrackStateQ.from_golden(t) for t in gf.tracks]
            _, i = wq.select_threat(tracks, wq.OwnMotionQ.from_golden(fr.own), CFG)
            want = 0 if gf.threat is None else gf.threat.track_id
            assert want == (0 if i < 0 else tracks[i].track_id), f"{s.scenario} frame {k}"


def _some_tracks() -> list[tq.TrackStateQ]:
    out = []
    for g in golden():
        for gf in g[::7]:
            out += [tq.TrackStateQ.from_golden(t) for t in gf.tracks]
    return out


def _rand_int(rng: np.random.Generator) -> int:
    b = int(rng.integers(0, 32))
    if rng.random() < 0.05:
        return int(rng.choice([-(1 << 31), (1 << 31) - 1, 0, 1, -1]))
    return int(rng.integers(-(1 << b), (1 << b) + 1))


def _random_config(rng: np.random.Generator) -> wq.WarnConfigQ:
    """A configuration drawn log-uniformly over its stated ranges (config_ok), to reach the bounds."""
    d: dict[str, Any] = dict(CFG.__dict__)

    def lu(lo_bits: int, hi_bits: int) -> int:
        return int(2.0 ** rng.uniform(lo_bits, hi_bits))

    for k in ("mazda_a1_mps2", "mazda_a2_mps2", "honda_a1_mps2", "honda_a2_mps2", "berkeley_a_mps2", "g_mps2"):
        d[k] = lu(12, 24)
    for k in ("mazda_tau1_s", "mazda_tau2_s", "mazda_d0_m", "honda_warn_offset_m", "berkeley_tau_s",
              "berkeley_d0_m", "iso_reaction_time_s", "confidence_sigmas", "fault_range_jump_margin_m",
              "fault_range_jump_rel", "honda_warn_gain_s", "in_path_lane_half_width_m", "in_path_min_speed_mps",
              "fault_max_range_rate_mps", "confidence_max_ttc_sigma_s"):
        d[k] = lu(0, 24)
    d["honda_tau1_s"], d["honda_tau2_s"] = sorted((lu(0, 24), lu(0, 24)))
    d["operating_min_speed_mps"], d["operating_max_speed_mps"] = 0, lu(1, 24)
    d["berkeley_braking_model"] = int(rng.integers(0, 2))

    def level() -> wq.LevelQ:
        rules = []
        for _ in range(int(rng.integers(1, wq.MAX_RULES + 1))):
            m = int(rng.integers(1, wq.N_METRICS + 1))
            e = int(rng.integers(-(1 << 24), 1 << 24))
            gap = int(rng.integers(0, 1 << 20))
            rules.append(wq.RuleQ(m, e, e - gap if m == wq.M_ISO_DECEL_G else e + gap))
        return wq.LevelQ(rules, int(rng.integers(0, 3 * 10**6)))

    d["preliminary"], d["collision"] = level(), level()
    d["ttc"] = tq.TtcConfigQ(int(rng.integers(1, (64 << 16) + 1)), int(rng.integers(0, (64 << 16) + 1)), 1,
                             int(rng.integers(0, 2)))
    out = wq.WarnConfigQ(**d)
    assert wq.config_ok(out), out
    return out


def _random_ticks(lib: ctypes.CDLL, n: int, seed: int, random_configs: bool = False) -> dict[str, int]:
    """Random sequences: real tracks with perturbed fields (and fully random ones), random own motion and
    health, random time steps including zero and negative ones. C == twin for every status and output."""
    rng = np.random.default_rng(seed)
    base = _some_tracks()
    counts = {"ok": 0, "time": 0, "fault": 0, "warn": 0}
    cfgs = [CFG, replace(CFG, berkeley_braking_model=wq.BRAKING_MAZDA,
                         preliminary=wq.LevelQ([wq.RuleQ(m, e, e + 5000) for m, e in
                                                ((wq.M_MAZDA_MARGIN_M, 0), (wq.M_HONDA_MARGIN_M, 0),
                                                 (wq.M_BERKELEY_W, 1 << 16), (wq.M_TTC_SCALE, 3 << 16))], 0),
                         collision=wq.LevelQ([wq.RuleQ(wq.M_ETTC, 2 << 16, 3 << 16),
                                              wq.RuleQ(wq.M_TTC_RANGE, 2 << 16, 2 << 16),
                                              wq.RuleQ(wq.M_ISO_DECEL_G, 30000, 20000)], 500_000))]
    for seq in range(n // 50):
        cfg = _random_config(rng) if random_configs else cfgs[seq % 2]
        st = wq.WarnState()
        cm = CMachine(lib, cfg)
        t = int(rng.integers(0, 1 << 40))
        for _ in range(50):
            r = rng.random()
            t += 0 if r < 0.03 else -int(rng.integers(1, 10**6)) if r < 0.06 else int(rng.integers(1, 400_000))
            tr: tq.TrackStateQ | None = None
            if rng.random() < 0.85:
                tr = replace(base[int(rng.integers(len(base)))])
                for f in ("x_m", "y_m", "vx_mps", "var_x", "scale_rate_hz", "var_scale_rate", "scale_accel_hz2"):
                    if rng.random() < 0.15:
                        setattr(tr, f, _rand_int(rng))
                if rng.random() < 0.2:
                    tr.age_us = int(rng.integers(0, 2 * 10**6))
            own = wq.OwnMotionQ(_rand_int(rng) if rng.random() < 0.1 else int(rng.uniform(0, 45) * 65536),
                                _rand_int(rng) if rng.random() < 0.1 else int(rng.normal(0, 0.05) * (1 << 24)),
                                _rand_int(rng) if rng.random() < 0.1 else int(rng.normal(0, 2) * 65536))
            health = wq.HealthQ(int(rng.random() > 0.05), int(rng.random() < 0.05), int(rng.random() > 0.03))
            ttc = None
            if tr is not None and rng.random() < 0.3:
                _, ttc = tq.for_track(tr, cfg.ttc)
            status, out = wq.update(st, t, tr, own, health, ttc, cfg)
            cst, got = cm.update(t, tr, own, health, ttc)
            assert cst == status, (seq, t)
            if status == wq.ST_OK:
                assert out is not None
                want = out.to_bytes()
                assert got == want, f"seq {seq}: {tq.first_difference('warn_output', got, want)}"
                counts["ok"] += 1
                counts["fault"] += out.level == wq.FAULT
                counts["warn"] += out.level in (wq.PRELIMINARY, wq.COLLISION)
            else:
                assert status == wq.ST_TIME_NOT_INCREASING
                counts["time"] += 1
    return counts


def test_random_sequences_match(c: ctypes.CDLL) -> None:
    counts = _random_ticks(c, 4000, 5)
    print(f"warn C == twin on 4000 random ticks: {counts}")
    assert counts["time"] > 50 and counts["fault"] > 100 and counts["warn"] > 20


def test_configs_at_their_bounds_match(c: ctypes.CDLL) -> None:
    counts = _random_ticks(c, 2000, 6, random_configs=True)
    print(f"warn C == twin on 2000 random ticks under random configurations: {counts}")
    assert counts["ok"] > 1000


def test_models_match_on_random_inputs(c: ctypes.CDLL) -> None:
    """The confident metrics (every model) on random TTC results, ranges and own motion, in range and beyond."""
    rng = np.random.default_rng(9)
    base = _some_tracks()
    mb = ctypes.create_string_buffer(4 * wq.N_METRICS)
    cfgb = _buf(CFG.to_bytes())
    for i in range(3000):
        tr = base[int(rng.integers(len(base)))]
        _, res = tq.for_track(tr, CFG.ttc)
        assert res is not None
        if i % 3 == 0:
            res.closing_rate_hz, res.accel_over_range_hz2 = _rand_int(rng), _rand_int(rng)
            res.closing_rate_sigma_hz = abs(_rand_int(rng)) >> 1
            res.accel_known, res.closing_rate_known = int(rng.integers(0, 2)), int(rng.integers(0, 2))
        rq = _rand_int(rng) if i % 5 == 0 else tr.range_q()
        sig = min(abs(_rand_int(rng)), (1 << 31) - 1) if i % 7 == 0 else int(rng.integers(0, 1 << 20))
        own = wq.OwnMotionQ(_rand_int(rng) if i % 4 == 0 else int(rng.uniform(0, 45) * 65536), 0,
                            _rand_int(rng) if i % 6 == 0 else int(rng.normal(0, 3) * 65536))
        fl = wq.FxFlags()
        want = wq.confident_metrics(rq, sig, own, res, CFG, fl)
        cfl = ctypes.c_uint32(0)
        st = c.pfcw_warn_confident_metrics(rq, sig, _buf(tq.pack("warn_own_motion", own)), _buf(res.to_bytes()),
                                           cfgb, mb, ctypes.byref(cfl))
        assert st == wq.ST_OK
        got = list(np.frombuffer(mb.raw, dtype="<i4"))
        assert got == [want[m + 1] for m in range(wq.N_METRICS)], (i, got, want)
        assert cfl.value == fl.bits, i


def test_twin_models_agree_with_golden_models() -> None:
    """Point checks of the integer models against golden.warn.models (fcw-facts worked example: 72.4 km/h to a
    stopped car, Mazda 53 m, Honda warning 50 m, Berkeley 63 m)."""
    from golden.warn.models import (
        berkeley_warning_distance,
        honda_braking_distance,
        iso_required_decel,
        mazda_braking_distance,
    )

    fl = wq.FxFlags()
    for v, vl in ((72.4 / 3.6, 0.0), (20.0, 9.0), (30.0, 29.0), (5.0, 0.0), (40.0, 12.0)):
        vq, vlq = round(v * 65536), round(vl * 65536)
        assert abs(wq.mazda_braking_distance(vq, vlq, CFG, fl) / 65536 - mazda_braking_distance(v, vl)) < 1e-3
        assert abs(wq.honda_braking_distance(vq, vlq, CFG, fl) / 65536 - honda_braking_distance(v, vl)) < 1e-3
        assert abs(wq.berkeley_warning_distance(vq, vlq, CFG, fl) / 65536 - berkeley_warning_distance(v, vl)) < 1e-3
        for d, al in ((40.0, 0.0), (25.0, 3.0), (60.0, 5.0), (15.0, 0.5)):
            inf, a = wq.iso_required_decel(vq, vlq, round(d * 65536), round(al * 65536), 65536, fl)
            g = iso_required_decel(v, vl, d, al, 1.0)
            assert inf == (g == float("inf"))
            if not inf:
                assert abs(a / 65536 - g) < 1e-3 * max(1.0, g), (v, vl, d, al)
    assert fl.bits == 0


def test_malformed_calls_give_status_codes(c: ctypes.CDLL) -> None:
    cm = CMachine(c)
    own, health = wq.OwnMotionQ(20 << 16, 0, 0), wq.HealthQ()
    assert cm.update(1000, None, own, health)[0] == wq.ST_OK
    assert cm.update(1000, None, own, health)[0] == wq.ST_TIME_NOT_INCREASING  # zero dt
    assert cm.update(999, None, own, health)[0] == wq.ST_TIME_NOT_INCREASING  # time going backwards
    st = wq.WarnState()
    assert wq.update(st, 5, None, own, health, None, CFG)[0] == wq.ST_OK
    assert wq.update(st, 5, None, own, health, None, CFG) == (wq.ST_TIME_NOT_INCREASING, None)
    # too many tracks
    tracks = _some_tracks()[:wq.MAX_TRACKS + 1]
    assert cm.select(tracks, own) == (wq.ST_TOO_MANY_TRACKS, -99)
    assert wq.select_threat(tracks, own, CFG) == (wq.ST_TOO_MANY_TRACKS, -1)
    assert cm.select([], own) == (wq.ST_OK, -1)
    # NULL arguments
    out = ctypes.create_string_buffer(OUT)
    ob, hb = _buf(tq.pack("warn_own_motion", own)), _buf(tq.pack("warn_health", health))
    assert c.pfcw_warn_update(None, 2000, None, ob, hb, None, cm.cfg, out) == wq.ST_NULL_ARG
    assert c.pfcw_warn_update(cm.state, 2000, None, None, hb, None, cm.cfg, out) == wq.ST_NULL_ARG
    assert c.pfcw_warn_update(cm.state, 2000, None, ob, hb, None, None, out) == wq.ST_NULL_ARG
    assert c.pfcw_warn_update(cm.state, 2000, None, ob, hb, None, cm.cfg, None) == wq.ST_NULL_ARG
    # bad configurations: refused by both, state untouched
    bads = [replace(CFG, mazda_a1_mps2=0), replace(CFG, g_mps2=-1), replace(CFG, honda_tau1_s=CFG.honda_tau2_s + 1),
            replace(CFG, berkeley_braking_model=7), replace(CFG, fault_frozen_frames=0),
            replace(CFG, fault_frame_timeout_us=0), replace(CFG, collision=wq.LevelQ([], 0)),
            replace(CFG, preliminary=wq.LevelQ([wq.RuleQ(9, 0, 0)], 0)),
            replace(CFG, preliminary=wq.LevelQ([wq.RuleQ(wq.M_TTC, 3 << 16, 2 << 16)], 0)),
            replace(CFG, collision=wq.LevelQ([wq.RuleQ(wq.M_ISO_DECEL_G, 1 << 16, 2 << 16)], 0)),
            replace(CFG, operating_min_speed_mps=CFG.operating_max_speed_mps),
            replace(CFG, ttc=tq.TtcConfigQ(0, 1, 1, 1)), replace(CFG, mazda_d0_m=(1 << 24) + 1)]
    for bad in bads:
        assert not wq.config_ok(bad)
        assert c.pfcw_warn_config_ok(_buf(bad.to_bytes())) == 0, bad
        assert c.pfcw_warn_update(cm.state, 3000, None, ob, hb, None, _buf(bad.to_bytes()), out) == wq.ST_BAD_CONFIG
        assert wq.update(st, 3000, None, own, health, None, bad) == (wq.ST_BAD_CONFIG, None)
    too_many = bytearray(CFG.to_bytes())
    off = next(f.offset for f in TABLE.message("warn_config").fields if f.name == "preliminary_n_rules")
    too_many[off:off + 4] = (wq.MAX_RULES + 1).to_bytes(4, "little")
    assert c.pfcw_warn_config_ok(_buf(bytes(too_many))) == 0
    assert c.pfcw_warn_config_ok(cm.cfg) == 1 and wq.config_ok(CFG)
    assert cm.update(3000, None, own, health)[0] == wq.ST_OK  # the refused calls did not move the clock


def test_fault_rules_on_frame_loss_and_frozen_frames(c: ctypes.CDLL) -> None:
    """No frames for > 0.2 s: FAULT (no_frames); recovery after 1 s of health; frozen frames: FAULT."""
    cm = CMachine(c)
    st = wq.WarnState()
    own = wq.OwnMotionQ(20 << 16, 0, 0)
    seq = [(k * 33_333, wq.HealthQ(int(not 10 <= k < 20), 0, 1)) for k in range(80)]
    seq += [(80 * 33_333 + k * 33_333, wq.HealthQ(1, int(k < 6), 1)) for k in range(10)]
    levels = []
    for t, h in seq:
        status, out = wq.update(st, t, None, own, h, None, CFG)
        assert status == wq.ST_OK and out is not None
        assert cm.update(t, None, own, h) == (wq.ST_OK, out.to_bytes())
        levels.append((out.level, out.reason))
    assert levels[9] == (wq.NONE, wq.R_NONE)
    assert (wq.FAULT, wq.R_NO_FRAMES) in levels[10:20]
    k_ok = next(k for k in range(20, 80) if levels[k][0] == wq.NONE)
    assert 49 <= k_ok <= 51  # 1 s of health after frame 20
    assert levels[84] == (wq.FAULT, wq.R_FROZEN_FRAMES)


SAN_SCRIPT = """
import ctypes, sys
sys.path.insert(0, {root!r})
import tests.test_fw_warn as t
lib = t._bind(ctypes.CDLL({lib!r}))
t._random_ticks(lib, 1000, 13)
print("ok")
"""


def test_sanitizer_build_is_clean_on_random_sequences() -> None:
    run_san_script(SAN_SCRIPT)


def test_config_converter_keeps_golden_numbers() -> None:
    """from_golden is a rounding of golden's numbers (no second copy): a changed golden value shows up."""
    g = WarnConfig(mazda=MazdaParams(a1_mps2=5.5), iso=IsoParams(reaction_time_s=1.25))
    q = wq.WarnConfigQ.from_golden(g)
    assert q.mazda_a1_mps2 == round(5.5 * 65536) and q.iso_reaction_time_s == round(1.25 * 65536)
    assert CFG.collision.rules[0].enter == round(WarnConfig().collision.rules[0].enter * 65536)

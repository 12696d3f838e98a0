"""The firmware's HMI encoder (firmware/src/hmi.c): its bytes equal its twin golden/fixed/hmi_q.py's, which
equal golden's encode() (golden/hmi/protocol.py) and HmiStream's policy (sim/scenarios/hmi_stream.py) for the
same warning outputs at the same frame times. The numbers the C takes from the formats table match golden's."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from golden.fixed import hmi_q as hq
from golden.formats import TABLE
from golden.hmi import alarms, protocol
from golden.warn import Reason, WarnLevel, WarnOutput
from sim.fw import api
from sim.fw.host import library
from sim.scenarios.hmi_stream import HmiStream as GoldenHmiStream


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    return api.hmi(library())


def first_diff(a: bytes, b: bytes) -> str:
    """Where two byte strings first differ, for assertion messages."""
    for i, (x, y) in enumerate(zip(a, b, strict=False)):
        if x != y:
            return f"first difference at byte {i}: C {x:#04x}, twin {y:#04x} (lengths {len(a)}, {len(b)})"
    return f"equal up to {min(len(a), len(b))} bytes; lengths {len(a)} and {len(b)}"


def test_table_agrees_with_golden_protocol() -> None:
    assert hq.VERSION == protocol.VERSION and hq.MAX_PAYLOAD == protocol.MAX_PAYLOAD
    assert TABLE.const("HMI_MAX_WIRE") == protocol.MAX_WIRE
    assert {v.name.upper(): v.value for v in TABLE.enum("hmi_type").values} == \
        {m.name: m.value for m in protocol.MsgType}
    assert {v.name.upper(): v.value for v in TABLE.enum("hmi_dsp_status").values} == \
        {m.name: m.value for m in protocol.DspStatus}
    assert {v.name.upper(): v.value for v in TABLE.enum("hmi_level").values} == {m.name: m.value for m in WarnLevel}
    for size, msg in ((TABLE.message("hmi_alert_state").bytes, protocol.MsgType.ALERT_STATE),
                      (TABLE.message("hmi_heartbeat").bytes, protocol.MsgType.HEARTBEAT),
                      (TABLE.message("hmi_fault").bytes, protocol.MsgType.FAULT),
                      (TABLE.message("hmi_config").bytes, protocol.MsgType.CONFIG)):
        assert size == protocol.PAYLOAD_LEN[msg], msg
    for (profile, level), ids in hq.ALARMS.items():
        a = alarms.alarm_for(profile, level)
        assert ids == a.voice | a.flash << 8 | a.tone << 16, (profile, level)
    assert hq.pack_config(0) == protocol.Config(alarms.Profile.PAPER)._pack()
    assert hq.FAULT_OF_REASON == {Reason.NO_FRAMES.value: protocol.FaultCode.NO_CAMERA_FRAMES.value,
                                  Reason.FROZEN_FRAMES.value: protocol.FaultCode.FROZEN_FRAMES.value,
                                  Reason.IMPLAUSIBLE.value: protocol.FaultCode.IMPLAUSIBLE_MEASUREMENT.value,
                                  # the app's own faults: reasons past golden.warn.Reason's
                                  TABLE.const("HMI_REASON_LINK_ERROR"): protocol.FaultCode.LINK_ERROR.value,
                                  TABLE.const("HMI_REASON_CAMERA_BLOCKED"): protocol.FaultCode.CAMERA_BLOCKED.value,
                                  TABLE.const("HMI_REASON_VIDEO_ERROR"): protocol.FaultCode.VIDEO_ERROR.value}
    assert not set(hq.FAULT_OF_REASON) - {r.value for r in Reason} - {
        TABLE.const(n) for n in ("HMI_REASON_LINK_ERROR", "HMI_REASON_CAMERA_BLOCKED", "HMI_REASON_VIDEO_ERROR")}
    assert not {r.value for r in Reason} & {TABLE.const(n) for n in ("HMI_REASON_LINK_ERROR",
                                            "HMI_REASON_CAMERA_BLOCKED", "HMI_REASON_VIDEO_ERROR")}


def test_crc16_check_value(c: ctypes.CDLL) -> None:
    assert c.pfcw_hmi_crc16(b"123456789", 9, 0xFFFF) == hq.crc16(b"123456789") == 0x29B1


def _c_frame(c: ctypes.CDLL, mtype: int, seq: int, payload: bytes) -> tuple[int, bytes]:
    out = api.HmiOut()
    r = c.pfcw_hmi_put_frame(ctypes.byref(out), mtype, seq, payload, len(payload))
    return r, out.take()


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 255), st.sampled_from(list(protocol.MsgType)), st.integers(0, 2**32 - 1),
       st.binary(min_size=0, max_size=31))
def test_frames_equal_golden_encode(seq: int, mtype: protocol.MsgType, uptime: int, raw: bytes) -> None:
    c = api.hmi(library())
    msg = protocol.Heartbeat(uptime, 0x000F & uptime)
    payload = msg._pack()
    want = protocol.encode(msg, seq)
    twin = hq.HmiOut()
    assert hq.put_frame(twin, hq.TYPE_HEARTBEAT, seq, payload) == hq.STATUS_OK
    r, got = _c_frame(c, hq.TYPE_HEARTBEAT, seq, payload)
    assert r == hq.STATUS_OK and got == bytes(twin.buf) == want, first_diff(got, want)
    # any type byte and payload (the encoder does not judge content): C == twin
    twin = hq.HmiOut()
    hq.put_frame(twin, int(mtype), seq, raw)
    r, got = _c_frame(c, int(mtype), seq, raw)
    assert got == bytes(twin.buf), first_diff(got, bytes(twin.buf))
    assert protocol.unstuff(got[1:-1])[4:-2] == raw


def test_frame_too_long_is_bad_input_and_full_buffer_drops_whole_frames(c: ctypes.CDLL) -> None:
    assert _c_frame(c, 0x11, 0, bytes(32))[0] == hq.STATUS_BAD_INPUT
    assert hq.put_frame(hq.HmiOut(), 0x11, 0, bytes(32)) == hq.STATUS_BAD_INPUT
    out, twin = api.HmiOut(), hq.HmiOut()
    rc = rt = hq.STATUS_OK
    n = 0
    while rc == hq.STATUS_OK:
        rc = c.pfcw_hmi_put_frame(ctypes.byref(out), 0x12, n & 0xFF, bytes(6), 6)
        rt = hq.put_frame(twin, 0x12, n & 0xFF, bytes(6))
        n += 1
    assert rc == rt == hq.STATUS_OVERFLOW and out.dropped == twin.dropped == 1
    assert bytes(out.buf[:out.len]) == bytes(twin.buf) and out.frames == twin.frames == n - 1


# ------------------------------------------------------------------------------------------ the stream

Step = tuple[int, int, int, bool, int, bool, int, int, int]  # dt, level, reason, ttc_v, ttc, range_v, range, cms, trk

step_st = st.tuples(st.integers(0, 450), st.integers(0, 3), st.sampled_from([0, 1, 2, 16, 17, 18]), st.booleans(),
                    st.integers(0, 70000), st.booleans(), st.integers(0, 70000), st.integers(-40000, 40000),
                    st.integers(0, 3))


def _warn(s: Step) -> hq.HmiWarn:
    _, level, reason, tv, ttc, rv, rng, cms, trk = s
    return hq.HmiWarn(level, reason, tv, rv, ttc, rng, cms, trk)


def run_c(c: ctypes.CDLL, profile: int, times: list[int], warns: list[hq.HmiWarn], out_every: bool = True
          ) -> tuple[bytes, list[int]]:
    s, out = api.HmiStream(), api.HmiOut()
    assert c.pfcw_hmi_stream_init(ctypes.byref(s), profile) == hq.STATUS_OK
    data, codes = bytearray(), []
    for t, w in zip(times, warns, strict=True):
        cw = api.HmiWarn(w.level, w.reason, w.ttc_valid, w.range_valid, w.ttc_ms, w.range_cm, w.closing_cms,
                         w.track_id)
        codes.append(c.pfcw_hmi_stream_update(ctypes.byref(s), t, ctypes.byref(cw), ctypes.byref(out)))
        data += out.take()
    return bytes(data), codes


def run_twin(profile: int, times: list[int], warns: list[hq.HmiWarn]) -> tuple[bytes, list[int]]:
    s, out = hq.HmiStream(), hq.HmiOut()
    assert hq.stream_init(s, profile) == hq.STATUS_OK
    data, codes = bytearray(), []
    for t, w in zip(times, warns, strict=True):
        codes.append(hq.stream_update(s, t, w, out))
        data += out.buf
        hq.out_clear(out)
    return bytes(data), codes


def run_golden(profile: int, times: list[int], warns: list[hq.HmiWarn]) -> bytes:
    g = GoldenHmiStream(alarms.Profile(profile))
    for t, w in zip(times, warns, strict=True):
        g.update(t / 1000, WarnOutput(
            time_s=t / 1000, level=WarnLevel(w.level), reason=Reason(w.reason), held=False, track_id=w.track_id,
            in_path=True, ttc_s=w.ttc_ms / 1000 if w.ttc_valid else math.inf, ttc_valid=w.ttc_valid,
            range_m=w.range_cm / 100 if w.range_valid else math.inf,
            closing_speed_mps=w.closing_cms / 100 if w.track_id else 0.0))
    return g.wire()


def _off_grid(t: int) -> int:
    """Golden's HmiStream compares float k x 0.1 s with an accumulated t + 0.2 s: where a heartbeat and an alert
    repeat fall on the same ms (an alert that changed at a multiple of 100 ms), float rounding may put the repeat
    first. The twin keeps golden's intended rule (heartbeat first, `<=`) in exact ms; test_tie_order pins it.
    Frame times off the 100 ms grid make no ties, so the comparison with golden is exact byte for byte."""
    return t + 1 if t % 100 == 0 else t


def _times(steps: list[Step]) -> list[int]:
    return [_off_grid(int(t)) for t in np.cumsum([s[0] for s in steps])]


@settings(max_examples=150, deadline=None)
@given(st.lists(step_st, min_size=1, max_size=40), st.sampled_from([0, 1]))
def test_stream_bytes_equal_twin_and_golden_hmistream(steps: list[Step], profile: int) -> None:
    c = api.hmi(library())
    times, warns = _times(steps), [_warn(s) for s in steps]
    got, gc = run_c(c, profile, times, warns)
    want, wc = run_twin(profile, times, warns)
    assert gc == wc and got == want, first_diff(got, want)
    gold = run_golden(profile, times, warns)
    assert want == gold, first_diff(want, gold)


def test_stream_long_markov_run_equals_golden() -> None:
    """A 10-minute drive at 30 frames/s with levels that persist, faults that come and go."""
    c = api.hmi(library())
    rng = np.random.default_rng(5)
    times, warns, level, reason, trk = [], [], 0, 0, 0
    t = 0
    for _ in range(18000):
        t += int(rng.integers(30, 37))
        if rng.random() < 0.02:
            level = int(rng.integers(0, 4))
            reason = int(rng.choice([0, 16, 17, 18])) if level == 3 else 1
            trk = int(rng.integers(0, 5))
        t = _off_grid(t)
        times.append(t)
        warns.append(hq.HmiWarn(level, reason, bool(rng.random() < 0.8), True, int(rng.integers(0, 9000)),
                                int(rng.integers(100, 9000)), int(rng.integers(-2000, 3000)), trk))
    got, _ = run_c(c, 0, times, warns)
    want, _ = run_twin(0, times, warns)
    assert got == want, first_diff(got, want)
    gold = run_golden(0, times, warns)
    assert want == gold, first_diff(want, gold)
    assert len(protocol.unstuff(b"")) == 0 and want.count(b"\x00\x00") > 1000


def test_stream_statuses(c: ctypes.CDLL) -> None:
    s, out, w = api.HmiStream(), api.HmiOut(), api.HmiWarn()
    assert c.pfcw_hmi_stream_init(ctypes.byref(s), 2) == hq.STATUS_BAD_INPUT
    assert c.pfcw_hmi_stream_update(ctypes.byref(s), 0, ctypes.byref(w), ctypes.byref(out)) == hq.STATUS_BAD_INPUT
    assert hq.stream_init(hq.HmiStream(), 2) == hq.STATUS_BAD_INPUT
    assert c.pfcw_hmi_stream_init(ctypes.byref(s), 0) == hq.STATUS_OK
    assert c.pfcw_hmi_stream_update(ctypes.byref(s), 500, ctypes.byref(w), ctypes.byref(out)) == hq.STATUS_OK
    # time going backwards and a level beyond FAULT: refused, nothing sent
    n = out.len
    assert c.pfcw_hmi_stream_update(ctypes.byref(s), 499, ctypes.byref(w), ctypes.byref(out)) == hq.STATUS_BAD_INPUT
    w.level = 4
    assert c.pfcw_hmi_stream_update(ctypes.byref(s), 600, ctypes.byref(w), ctypes.byref(out)) == hq.STATUS_BAD_INPUT
    assert out.len == n
    # a jump of a minute: 600 heartbeats do not fit; the overflow is reported and counted, the seq not spent
    w.level = 0
    out.take()
    r = c.pfcw_hmi_stream_update(ctypes.byref(s), 60_500, ctypes.byref(w), ctypes.byref(out))
    assert r == hq.STATUS_OVERFLOW and out.dropped > 0 and s.frames_dropped == out.dropped
    assert s.seq == (s.frames_sent & 0xFF)
    ts = hq.HmiStream()
    hq.stream_init(ts, 0)
    to = hq.HmiOut()
    hq.stream_update(ts, 500, hq.HmiWarn(), to)
    hq.out_clear(to)
    assert hq.stream_update(ts, 60_500, hq.HmiWarn(), to) == hq.STATUS_OVERFLOW
    assert bytes(to.buf) == bytes(out.buf[:out.len]) and ts.frames_dropped == s.frames_dropped


def test_tie_order_heartbeat_before_repeat(c: ctypes.CDLL) -> None:
    """An alert set at t = 100 ms is repeated at 200 and 300 ms (HMI_ALERT_REPEAT_MS 100), when a heartbeat is also
    due: the heartbeat goes first."""
    assert hq.ALERT_REPEAT_MS == 100
    warns = [hq.HmiWarn(2, 1, True, True, 1500, 2000, 300, 1), hq.HmiWarn(2, 1, True, True, 1500, 2000, 300, 1)]
    got, _ = run_c(c, 0, [100, 350], warns)
    want, _ = run_twin(0, [100, 350], warns)
    assert got == want
    from golden.hmi.stream import FrameDecoder
    kinds = [f.msg.TYPE.name for f in FrameDecoder().feed(want)]  # type: ignore[union-attr]
    n = hq.ALERT_COPIES  # CONFIG and the alert's change in copies, the repeats once
    assert kinds == ["CONFIG"] * n + ["HEARTBEAT", "HEARTBEAT"] + ["ALERT_STATE"] * n + \
        ["HEARTBEAT", "ALERT_STATE", "HEARTBEAT", "ALERT_STATE"]


def test_changes_go_out_in_back_to_back_copies_with_one_seq(c: ctypes.CDLL) -> None:
    """CONFIG, every FAULT and every ALERT_STATE change: HMI_ALERT_COPIES identical frames (one seq) in a row, as
    reliable as transport.py's ACK + MAX_RETRIES without the return path; heartbeats and the alert's repeats once.
    C == twin == golden HmiStream."""
    assert hq.ALERT_COPIES == protocol.ALERT_COPIES == 1 + protocol.MAX_RETRIES
    times = [33, 67, 133, 167, 233, 267, 401]
    warns = [hq.HmiWarn(0), hq.HmiWarn(1, 1, True, True, 3000, 4000, 200, 1),
             hq.HmiWarn(2, 1, True, True, 1500, 3000, 300, 1), hq.HmiWarn(2, 1, True, True, 1400, 2900, 300, 1),
             hq.HmiWarn(3, 16), hq.HmiWarn(3, 17), hq.HmiWarn(0)]
    got, _ = run_c(c, 0, times, warns)
    want, _ = run_twin(0, times, warns)
    assert got == want, first_diff(got, want)
    assert run_golden(0, times, warns) == want
    from golden.hmi.stream import FrameDecoder
    frames = FrameDecoder().feed(want)
    runs: list[tuple[str, int, int]] = []  # (type, seq, how many in a row)
    for i, f in enumerate(frames):
        assert isinstance(f, protocol.Frame)
        if i and f.seq == runs[-1][1] and frames[i - 1] == f:
            runs[-1] = (runs[-1][0], f.seq, runs[-1][2] + 1)
        else:
            runs.append((f.msg.TYPE.name, f.seq, 1))
    assert [r[1] for r in runs] == list(range(len(runs)))  # one seq a frame, copies share it
    n = hq.ALERT_COPIES
    assert [(t, k) for t, _, k in runs] == [
        ("CONFIG", n), ("HEARTBEAT", 1), ("ALERT_STATE", n),  # 33: NONE, the first state
        ("ALERT_STATE", n), ("HEARTBEAT", 1), ("ALERT_STATE", n),  # 67 PRELIMINARY, 100 heartbeat, 133 COLLISION
        ("HEARTBEAT", 1), ("ALERT_STATE", 1),  # 200 heartbeat, the repeat at 233 (only a measurement changed)
        ("FAULT", n), ("ALERT_STATE", n),  # 233: FAULT NO_CAMERA_FRAMES, the alert ends (NONE)
        ("FAULT", n), ("FAULT", n),  # 267: that fault cleared, FROZEN_FRAMES raised
        ("HEARTBEAT", 1), ("HEARTBEAT", 1), ("FAULT", n)]  # 300, 400 heartbeats; 401 the fault cleared

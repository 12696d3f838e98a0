"""The firmware's per-frame loop (firmware/src/app.c) against its twin golden/fixed/app_q.py: for the same link
bytes at the same local times, the same HMI bytes, the same replies, the same counters; and the HMI bytes are
golden's HmiStream for the warning outputs the host injected. The watchdog raises and clears its fault."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path
from typing import Protocol

import numpy as np
import pytest

from golden.fixed import app_q as A
from golden.fixed import link_q as L
from golden.hmi import alarms, protocol
from golden.hmi.stream import FrameDecoder
from golden.warn import Reason, WarnLevel, WarnOutput
from sim.fw import api, linkgen
from sim.fw.host import library
from sim.scenarios.hmi_stream import HmiStream as GoldenHmiStream


class Driven(Protocol):
    def rx(self, data: bytes, now_ms: int, start: int = 0) -> tuple[int, int]: ...
    def tick(self, now_ms: int) -> int: ...
    def hmi_drain(self) -> bytes: ...
    def tx_drain(self) -> bytes: ...


class Twin:
    def __init__(self, profile: int = 0) -> None:
        self.a = A.App()
        A.init(self.a, profile)

    def rx(self, data: bytes, now_ms: int, start: int = 0) -> tuple[int, int]:
        return A.rx(self.a, data, now_ms, start)

    def tick(self, now_ms: int) -> int:
        return A.tick(self.a, now_ms)

    def hmi_drain(self) -> bytes:
        return A.hmi_drain(self.a)

    def tx_drain(self) -> bytes:
        return A.tx_drain(self.a)


Schedule = list[tuple[int, bytes | None]]  # (local ms, link bytes) or (local ms, None) for a tick


def drive(app: Driven, schedule: Schedule) -> tuple[bytes, bytes]:
    hmi, tx = bytearray(), bytearray(app.tx_drain())
    for now, data in schedule:
        if data is None:
            app.tick(now)
        else:
            pos = 0
            while pos < len(data):
                _, n = app.rx(data, now, pos)
                pos += n
                hmi += app.hmi_drain()
                tx += app.tx_drain()
        hmi += app.hmi_drain()
    return bytes(hmi), bytes(tx)


def first_diff(a: bytes, b: bytes) -> str:
    for i, (x, y) in enumerate(zip(a, b, strict=False)):
        if x != y:
            return f"first difference at byte {i}: C {x:#04x}, twin {y:#04x} (lengths {len(a)}, {len(b)})"
    return f"equal up to {min(len(a), len(b))} bytes; lengths {len(a)} and {len(b)}"


def both(schedule: Schedule, profile: int = 0) -> tuple[bytes, bytes, dict[str, int], dict[str, object]]:
    c = api.CApp(library(), profile)
    t = Twin(profile)
    ch, ct = drive(c, schedule)
    th, tt = drive(t, schedule)
    assert ch == th, "HMI bytes: " + first_diff(ch, th)
    assert ct == tt, "replies: " + first_diff(ct, tt)
    cc, cl = c.counters()
    assert cc == t.a.count, f"app counters: C {cc}, twin {t.a.count}"
    assert cl == vars(t.a.rx.count), f"link counters: C {cl}, twin {vars(t.a.rx.count)}"
    return th, tt, cc, cl


def per_frame(frames: list[linkgen.LinkFrame], local0: int = 0) -> Iterator[tuple[int, bytes | None]]:
    """Each frame's messages as one chunk at local time = its frame time (+ local0)."""
    seq = 0
    for f in frames:
        chunk = bytearray()
        for mtype, payload in f.messages:
            chunk += L.put_frame(mtype, seq & 0xFF, payload)
            seq += 1
        yield f.time_ms - frames[0].time_ms + local0, bytes(chunk)


def golden_hmi(frames: list[linkgen.LinkFrame], profile: int = 0) -> bytes:
    g = GoldenHmiStream(alarms.Profile(profile))
    t0 = frames[0].time_ms
    for f in frames:
        w = next((L.read_warn_inject(p) for m, p in f.messages if m == L.T_WARN_INJECT), None)
        t = (f.time_ms - t0) / 1000
        if w is None:
            out = WarnOutput(t, WarnLevel.NONE, Reason.NONE, False, 0, False, math.inf, False, math.inf, 0.0)
        else:
            out = WarnOutput(t, WarnLevel(w["level"]), Reason(w["reason"]), False, w["track_id"], True,
                             w["ttc_ms"] / 1000 if w["valid"] & 1 else math.inf, bool(w["valid"] & 1),
                             w["range_cm"] / 100 if w["valid"] & 2 else math.inf,
                             w["closing_cms"] / 100 if w["track_id"] else 0.0)
        g.update(t, out)
    return g.wire()


@pytest.mark.parametrize("profile", [0, 1])
def test_a_drive_gives_golden_hmistream_bytes(profile: int) -> None:
    frames = linkgen.random_frames(11 + profile, 450, t0_ms=123_456, max_box=(60, 20))  # 15 s at 30 frames/s
    hmi, tx, count, link = both(list(per_frame(frames)), profile)
    gold = golden_hmi(frames, profile)
    assert hmi == gold, first_diff(hmi, gold)
    assert count["frames"] == 450 and count["records_ok"] == 450 and link["errors"] == 0
    replies = L.split_replies(tx)
    assert replies[0] is not None and replies[0][0] == L.T_READY
    ready = replies[0][2]
    assert ready["selftest"] == 0 and ready["stages"] == A.STAGES and ready["max_payload"] == L.MAX_PAYLOAD
    acks = [r[2] for r in replies[1:] if r is not None and r[0] == L.T_FRAME_ACK]
    assert [a["frame_number"] for a in acks] == list(range(450))
    assert all(a["cycles"] == 0 and a["rx_errors"] == 0 for a in acks)
    assert sum(a["hmi_frames"] for a in acks) == len(FrameDecoder().feed(hmi))


def test_selftest_passes(c_app: api.CApp) -> None:
    assert c_app.lib.pfcw_app_selftest(c_app.p) == 0


@pytest.fixture()
def c_app() -> api.CApp:
    return api.CApp(library())


def _msg(mtype: int, payload: bytes, seq: int = 0) -> bytes:
    return L.put_frame(mtype, seq, payload)


def _once(hmi: bytes) -> list[protocol.Frame]:
    """The HMI frames with the stream's back-to-back copies (CONFIG, FAULT, ALERT_STATE changes: ALERT_COPIES of
    one seq) taken once; any other number of copies fails."""
    def copies_ok(f: protocol.Frame, n: int) -> bool:
        t = f.msg.TYPE
        if t == protocol.MsgType.ALERT_STATE:
            return n in (1, protocol.ALERT_COPIES)  # a repeat goes out once
        return n == (protocol.ALERT_COPIES if t in protocol.RELIABLE_TYPES else 1)

    out: list[protocol.Frame] = []
    n = 0
    for f in FrameDecoder().feed(hmi):
        assert isinstance(f, protocol.Frame), f
        if out and f == out[-1]:
            n += 1
            continue
        assert not out or copies_ok(out[-1], n), (out[-1], n)
        out.append(f)
        n = 1
    assert not out or copies_ok(out[-1], n), (out[-1], n)
    return out


def test_frame_level_checks_are_counted() -> None:
    rng = np.random.default_rng(12)
    res = linkgen.random_records(rng, 5, 320, 240, 3)
    from golden.locate import records as rec
    recs = rec.pack(res)
    r0 = res.records[0]
    x0, y0, w, h = L.roi_rect(r0.x0, r0.y0, r0.x1, r0.y1, 320, 240)  # type: ignore[misc]
    roi = L.pack_roi(5, 0, x0, y0, w, h, bytes(3 * w * h))
    fe = L.pack(L.FRAME_END, frame_number=5, time_ms=1000)
    warn = linkgen.warn_payload(1, 1, 2000, 1500, 300, 2)
    small = L.pack_roi(5, 1, res.records[1].x0 + 1, res.records[1].y0, 1, 1, bytes(3))  # misses the box
    schedule: Schedule = [
        (0, _msg(L.T_ROI, roi)),                                   # before any RECORDS: rejected
        (1, _msg(L.T_RECORDS, recs) + _msg(L.T_ROI, roi) + _msg(L.T_ROI, roi)  # the second is a repeat
         + _msg(L.T_ROI, small) + _msg(L.T_ROI, L.pack_roi(6, 2, 0, 0, 1, 1, bytes(3)))  # box missed, other frame
         + _msg(L.T_WARN_INJECT, warn) + _msg(L.T_FRAME_END, fe)),
        (40, _msg(L.T_RECORDS, recs)),                             # its FRAME_END gets lost ...
        (70, _msg(L.T_RECORDS, recs) + _msg(L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=9, time_ms=1070))),
        (100, _msg(L.T_RECORDS, b"PFCL" + bytes(40)) + _msg(L.T_FRAME_END, L.pack(L.FRAME_END, time_ms=900))),
        (130, _msg(L.T_FRAME_END, L.pack(L.FRAME_END, time_ms=1130))),
    ]
    hmi, tx, count, link = both(schedule)
    assert count["rois_rejected"] == 4 and count["rois_ok"] == 1 and count["frames"] == 4
    assert count["frames_unterminated"] == 1 and count["number_mismatch"] == 1 and count["records_bad"] == 1
    assert count["time_jumps"] == 1 and count["no_warn"] == 3 and count["rois_missing"] == 2 + 3
    assert link["by_status"][L.BAD_STREAM] == 1  # type: ignore[index]
    acks = [r[2] for r in L.split_replies(tx) if r is not None and r[0] == L.T_FRAME_ACK]
    # not configured: corners only, warn from the host; every message has seq 0, so the link sees gaps (link_bad
    # and, after APP_FAULT_FRAMES, the link fault: test_link_errors_raise_and_clear_the_link_fault)
    st = [a["status"] & ~(A.F_NOT_CONFIGURED | A.F_LINK_BAD | A.F_FAULT) for a in acks]
    assert all(a["status"] & A.F_NOT_CONFIGURED for a in acks)
    assert st[0] == A.F_ROI_REJECTED | A.F_INJECTED and st[1] == A.F_NUMBER_MISMATCH | A.F_NO_WARN
    assert st[2] == A.F_NO_RECORDS | A.F_NO_WARN | A.F_TIME_JUMP and st[3] == A.F_NO_RECORDS | A.F_NO_WARN
    kinds = [f.msg.TYPE for f in _once(hmi)]
    assert kinds[:2] == [protocol.MsgType.CONFIG, protocol.MsgType.HEARTBEAT]


def test_roi_flood_beyond_the_maximum_is_dropped_and_counted() -> None:
    rng = np.random.default_rng(13)
    res = linkgen.random_records(rng, 0, 320, 240, 12)
    from golden.locate import records as rec
    chunk = bytearray(_msg(L.T_RECORDS, rec.pack(res)))
    for i, r in enumerate(res.records):
        x0, y0, w, h = L.roi_rect(r.x0, r.y0, r.x1, r.y1, 320, 240)  # type: ignore[misc]
        if w * h <= L.ROI_MAX_PIXELS:
            chunk += _msg(L.T_ROI, L.pack_roi(0, i, x0, y0, w, h, bytes(3 * w * h)), (i + 1) & 0xFF)
    chunk += _msg(L.T_FRAME_END, L.pack(L.FRAME_END), 13)
    _, tx, count, _ = both([(0, bytes(chunk))])
    assert count["rois_ok"] == A.MAX_ROIS and count["rois_dropped"] + count["rois_ok"] + count["rois_rejected"] \
        == sum(1 for r in res.records if (lambda q: q[2] * q[3])(L.roi_rect(r.x0, r.y0, r.x1, r.y1, 320, 240))
               <= L.ROI_MAX_PIXELS)
    assert count["rois_dropped"] > 0


def test_watchdog_fault_while_frames_stop_and_recovery() -> None:
    frames = linkgen.random_frames(14, 120, max_rois=0)
    sched = list(per_frame(frames))
    head, tail = sched[:60], sched[60:]
    stall = 2500
    last = head[-1][0]
    ticks: Schedule = [(last + k * 10, None) for k in range(1, stall // 10)]
    tail = [(t + stall, d) for t, d in tail]
    hmi, tx, count, _ = both(head + ticks + tail)
    assert count["watchdog_trips"] == 1
    dec = [(f.seq, f.msg) for f in _once(hmi)]
    faults = [m for _, m in dec if isinstance(m, protocol.Fault) and m.code == protocol.FaultCode.NO_CAMERA_FRAMES]
    assert [f.active for f in faults] == [True, False]
    hb = [m.uptime_ms for _, m in dec if isinstance(m, protocol.Heartbeat)]
    assert all(b - a == 100 for a, b in zip(hb, hb[1:], strict=False))  # heartbeats went on through the stall
    assert hb[-1] >= frames[-1].time_ms - frames[0].time_ms + stall - 200
    i_on = next(i for i, (_, m) in enumerate(dec) if isinstance(m, protocol.Fault) and m.active)
    on_hb = next(m for _, m in dec[i_on:] if isinstance(m, protocol.Heartbeat))
    assert on_hb.status & protocol.DspStatus.FAULT_ACTIVE
    acks = [r[2] for r in L.split_replies(tx) if r is not None and r[0] == L.T_FRAME_ACK]
    assert acks[60]["status"] & A.F_WATCHDOG_RECOVERED and not acks[61]["status"] & A.F_WATCHDOG_RECOVERED


def test_corrupted_link_c_equals_twin() -> None:
    rng = np.random.default_rng(15)
    sched = list(per_frame(linkgen.random_frames(16, 150, max_rois=1)))
    bad: Schedule = []
    for t, d in sched:
        b = bytearray(d or b"")
        for _ in range(int(rng.integers(0, 3))):
            b[int(rng.integers(0, len(b)))] ^= 1 << int(rng.integers(0, 8))
        bad.append((t, bytes(b)))
        if rng.random() < 0.1:
            bad.append((t + 1, None))
    _, _, count, link = both(bad)
    assert link["errors"] > 0 and count["frames"] < 150  # type: ignore[operator]


def test_stop_ends_the_run(c_app: api.CApp) -> None:
    data = _msg(L.T_FRAME_END, L.pack(L.FRAME_END)) + _msg(L.T_STOP, L.pack(L.STOP, magic=L.STOP_MAGIC), 1)
    ev, n = c_app.rx(data, 0)
    assert ev == A.EVENT_FRAME
    ev2, n2 = c_app.rx(data, 0, n)
    assert ev2 == A.EVENT_STOP and n + n2 == len(data)
    assert c_app.rx(data, 0)[0] == A.EVENT_STOP


# ------------------------------------------------------------------- robustness under ASan + UBSan

def _host_run(variant: str) -> Path:
    import subprocess
    from pathlib import Path
    repo = Path(__file__).resolve().parents[1]
    r = subprocess.run(["make", "-C", str(repo / "firmware"), f"BUILD={repo / 'build' / 'fw'}",
                        str(repo / "build" / "fw" / variant / "pfcw_host")], capture_output=True, text=True,
                       check=False)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return repo / "build" / "fw" / variant / "pfcw_host"


def twin_host_run(data: bytes, chunk: int, step: int) -> tuple[bytes, bytes, dict[str, int]]:
    """What firmware/port/host/main.c does, with the twin."""
    a = A.App()
    A.init(a, 0)
    hmi, tx = bytearray(), bytearray(A.tx_drain(a))
    now, stopped = 0, False
    for off in range(0, len(data), chunk):
        c = data[off:off + chunk]
        pos = 0
        while pos < len(c) and not stopped:
            ev, n = A.rx(a, c, now, pos)
            stopped = ev == A.EVENT_STOP
            pos += n
            hmi += A.hmi_drain(a)
            tx += A.tx_drain(a)
        if stopped:
            break
        now += step
        A.tick(a, now)
        hmi += A.hmi_drain(a)
        tx += A.tx_drain(a)
    return bytes(hmi), bytes(tx), {**a.count, "frames_ok": a.rx.count.frames_ok, "errors": a.rx.count.errors}


@pytest.mark.parametrize("seed,chunk,step", [(31, 512, 20), (32, 97, 3), (33, 4096, 200)])
def test_fuzz_host_san_equals_twin(seed: int, chunk: int, step: int, tmp_path: Path) -> None:
    """A hostile stream through the ASan + UBSan build: no crash, no sanitizer report (they abort), every
    frame accounted for, and the same HMI bytes, replies and counters as the twin."""
    import json
    import subprocess

    from sim.fw import fuzz
    exe = _host_run("host-san")
    data = fuzz.stream(seed, 250)
    src, rep = tmp_path / "in.bin", tmp_path / "replies.bin"
    src.write_bytes(data)
    r = subprocess.run([str(exe), str(src), "--replies", str(rep), "--chunk", str(chunk), "--ms-per-chunk",
                        str(step)], capture_output=True, check=False, timeout=120,
                       env={"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=1", "UBSAN_OPTIONS": "print_stacktrace=1"})
    assert r.returncode == 0, r.stderr.decode(errors="replace")[-3000:]
    got = json.loads(r.stderr.decode().strip().splitlines()[-1])
    hmi, tx, count = twin_host_run(data, chunk, step)
    assert r.stdout == hmi, "HMI bytes: " + first_diff(r.stdout, hmi)
    assert rep.read_bytes() == tx, "replies: " + first_diff(rep.read_bytes(), tx)
    for k in ("frames", "records_ok", "records_bad", "rois_ok", "rois_rejected", "rois_dropped", "watchdog_trips",
              "frames_ok", "errors"):
        assert got[k] == count[k], (k, got[k], count[k])
    assert got["errors"] > 50 and got["records_bad"] > 0 and got["frames"] > 100
    assert got["bytes_in"] == len(data)


def test_fuzz_long_run_host_san() -> None:
    """Twenty times longer, the C alone: still no sanitizer report, counters consistent."""
    import json
    import subprocess

    from sim.fw import fuzz
    exe = _host_run("host-san")
    data = b"".join(fuzz.stream(s, 250) for s in range(40, 60))
    r = subprocess.run([str(exe), "--chunk", "300", "--ms-per-chunk", "10"], input=data, capture_output=True,
                       check=False, timeout=300, env={"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=1"})
    assert r.returncode == 0, r.stderr.decode(errors="replace")[-3000:]
    got = json.loads(r.stderr.decode().strip().splitlines()[-1])
    assert got["bytes_in"] == len(data) and got["selftest"] == 0
    assert got["frames_ok"] + got["errors"] + got["idle"] <= data.count(b"\x00")
    assert len(FrameDecoder().feed(r.stdout)) > 1000


# ------------------------------------------------------------------ the TICK clock and the app faults

def _steps(app: Driven, steps: list[tuple[int, bytes]]) -> list[tuple[bytes, bytes]]:
    """(HMI bytes, replies) after each step's bytes, fed at its local time."""
    out = [(b"", app.tx_drain())]
    for now, data in steps:
        pos = 0
        while pos < len(data):
            pos += app.rx(data, now, pos)[1]
        out.append((app.hmi_drain(), app.tx_drain()))
    return out


def _both_steps(steps: list[tuple[int, bytes]], cfg: A.AppConfig | None = None) -> tuple[
        list[bytes], list[dict[str, int]], dict[str, int]]:
    """C and twin step by step: equal HMI bytes and replies at every step; the twin's per-step HMI bytes, its
    FRAME_ACKs and its counters."""
    c, t = api.CApp(library()), Twin()
    if cfg is not None:
        assert c.configure(cfg.to_bytes()) == A.CFG_OK and A.configure(t.a, cfg) == A.CFG_OK
    sc, st = _steps(c, steps), _steps(t, steps)
    for k, ((ch, ct), (th, tt)) in enumerate(zip(sc, st, strict=True)):
        assert ch == th, f"step {k}: HMI bytes: " + first_diff(ch, th)
        assert ct == tt, f"step {k}: replies: " + first_diff(ct, tt)
    assert c.counters()[0] == t.a.count
    acks = [r[2] for r in L.split_replies(b"".join(x[1] for x in st)) if r is not None and r[0] == L.T_FRAME_ACK]
    return [x[0] for x in st[1:]], acks, dict(t.a.count)


def _faults(hmi: bytes) -> list[tuple[protocol.FaultCode, bool]]:
    return [(f.msg.code, f.msg.active) for f in _once(hmi)  # type: ignore[union-attr]
            if isinstance(f.msg, protocol.Fault)]  # type: ignore[union-attr]


def _plain_frames(seed: int, n: int, video: dict[int, dict[str, int]] | None = None,
                  aborted: set[int] | None = None) -> list[linkgen.LinkFrame]:
    """Frames without injected warnings (the app's own output is NONE), FRAME_END with the given video status:
    video[k] the fields of frame k (default: monitor, luma 120, signature k), aborted: no RECORDS and ROIs."""
    frames = linkgen.random_frames(seed, n, max_rois=1, max_box=(40, 12))
    for f in frames:
        v = (video or {}).get(f.number, {"video": L.VIDEO_MONITOR, "mean_luma": 120, "signature": f.number})
        if f.number in (aborted or set()):
            v = {"video": L.VIDEO_MONITOR | L.VIDEO_ABORTED}
        keep = [(m, p) for m, p in f.messages if m not in (L.T_WARN_INJECT, L.T_FRAME_END)
                and not (f.number in (aborted or set()) and m in (L.T_RECORDS, L.T_ROI))]
        f.messages = [*keep, (L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=f.number, time_ms=f.time_ms, **v))]
    return frames


def _ticked(frames: list[linkgen.LinkFrame], drop: set[int] = frozenset(), end_pad_ms: int = 100,  # type: ignore[assignment]
            port_ms: int | None = 7) -> list[tuple[int, bytes]]:
    """linkgen.with_ticks over the frames not in drop; the port clock passed is port_ms (constant: TICK rules)
    or, with None, the TICK time."""
    kept = [f for f in frames if f.number not in drop]
    chunks, _ = linkgen.chunks(kept)
    steps = linkgen.with_ticks(chunks, [f.time_ms for f in kept], kept[-1].time_ms + end_pad_ms)
    return [(t if port_ms is None else port_ms, d) for t, d in steps]


def test_tick_is_the_local_clock_the_watchdog_trips_after_exactly_its_time() -> None:
    frames = _plain_frames(41, 40)
    drop = set(range(20, 30))
    steps = _ticked(frames, drop)
    times = [linkgen.split_messages(d)[0] for _, d in steps]  # every step starts with its TICK
    tick_ms = [L.read_tick(p) for m, p in times if m == L.T_TICK]
    assert len(tick_ms) == len(steps)
    hmi, acks, count = _both_steps(steps)
    on = next(k for k, h in enumerate(hmi) if (protocol.FaultCode.NO_CAMERA_FRAMES, True) in _faults(h))
    off = next(k for k, h in enumerate(hmi) if (protocol.FaultCode.NO_CAMERA_FRAMES, False) in _faults(h))
    assert tick_ms[on] - frames[19].time_ms == A.WATCHDOG_MS  # ticks every 10 ms from the frame: exact
    assert tick_ms[off] == frames[30].time_ms and count["watchdog_trips"] == 1
    assert count["ticks"] == len(steps) and count["time_jumps"] == 0
    assert acks[20]["frame_number"] == 30 and acks[20]["status"] & A.F_WATCHDOG_RECOVERED
    # the port's clock no longer matters: wild port times give the same bytes
    rng = np.random.default_rng(42)
    wild = [(int(rng.integers(0, 2**32)), d) for _, d in steps]
    assert _both_steps(wild)[0] == hmi


def test_with_ticks_the_heartbeats_keep_their_time_through_a_dropout_before_the_watchdog_trips() -> None:
    """The device takes HMI_LINE_SILENCE_MS without a byte for a dead line: with the TICK clock the DSP's heartbeats
    go out within one TICK step of their time also while no frame comes (before and after the watchdog trips)."""
    frames = _plain_frames(41, 40)
    steps = _ticked(frames, set(range(20, 30)))
    tick_ms = [L.read_tick(linkgen.split_messages(d)[0][1]) for _, d in steps]
    hmi, _, _ = _both_steps(steps)
    sent = [(tick_ms[k] - frames[0].time_ms, f.msg.uptime_ms) for k, h in enumerate(hmi) for f in _once(h)
            if isinstance(f.msg, protocol.Heartbeat)]
    assert [u for _, u in sent] == [k * protocol.HEARTBEAT_PERIOD_MS for k in range(len(sent))]
    late = [t - u for t, u in sent]
    assert min(late) >= 0 and max(late) < linkgen.TICK_STEP_MS, late
    gaps = [b[0] - a[0] for a, b in zip(sent, sent[1:], strict=False)]
    assert max(gaps) < protocol.LINE_SILENCE_MS, gaps
    assert sum(frames[19].time_ms - frames[0].time_ms < u <= frames[30].time_ms - frames[0].time_ms
               for _, u in sent) >= 3  # the dropout's heartbeats


def test_on_the_port_clock_the_heartbeats_keep_their_time_through_a_dropout_too() -> None:
    """A board sends no TICK: the local clock is the port's (SysTick ms), and the main loop calls pfcw_app_tick
    every ms. A dropout (no frame for 10 frame periods, the port ticking every 10 ms meanwhile) must not leave
    the line silent until the watchdog trips either: heartbeats within one tick call of their time, no gap of
    HMI_LINE_SILENCE_MS; C and twin equal at every step."""
    frames = _plain_frames(41, 40)
    kept = [f for f in frames if not 20 <= f.number < 30]
    t0 = frames[0].time_ms
    sched: list[tuple[int, bytes | None]] = []
    for (now, chunk), f_next in zip(per_frame(kept), [*kept[1:], None], strict=True):
        sched.append((now, chunk))
        end = f_next.time_ms - t0 if f_next is not None else now + 100
        sched += [(u, None) for u in range(now + 10, end, 10)]
    c, t = api.CApp(library()), Twin()
    c.tx_drain(), t.tx_drain()
    sent = []
    for k, (now, data) in enumerate(sched):
        for app in (c, t):
            if data is None:
                app.tick(now)
            else:
                pos = 0
                while pos < len(data):
                    pos += app.rx(data, now, pos)[1]
        hc, ht = c.hmi_drain(), t.hmi_drain()
        assert hc == ht, f"step {k} at {now} ms: " + first_diff(hc, ht)
        sent += [(now, f.msg.uptime_ms) for f in _once(ht) if isinstance(f.msg, protocol.Heartbeat)]
    assert [u for _, u in sent] == [k * protocol.HEARTBEAT_PERIOD_MS for k in range(len(sent))]
    late = [now - u for now, u in sent]
    assert min(late) >= 0 and max(late) < 10, late
    gaps = [b[0] - a[0] for a, b in zip(sent, sent[1:], strict=False)]
    assert max(gaps) < protocol.LINE_SILENCE_MS, gaps
    dropout = (frames[19].time_ms - t0, frames[30].time_ms - t0)
    assert sum(dropout[0] < u <= dropout[1] for _, u in sent) >= 3  # the dropout's heartbeats


def test_tick_jumps_are_counted_and_do_not_flood_the_hmi() -> None:
    frames = _plain_frames(43, 12)
    s = linkgen.LinkSender()
    steps = [(0, s.tick(f.time_ms) + s.messages(f.messages)) for f in frames]
    steps.append((0, s.tick(frames[-1].time_ms + 3_600_000)))  # an hour ahead: a jump, not time passing
    steps.append((0, s.tick(frames[-1].time_ms + 3_600_000 + A.WATCHDOG_MS)))
    hmi, _, count = _both_steps(steps)
    assert count["time_jumps"] == 1
    assert _faults(b"".join(hmi)) == [(protocol.FaultCode.NO_CAMERA_FRAMES, True)]  # after the quiet time only
    assert len(b"".join(hmi[-2:])) < 200


def test_black_and_aborted_frames_raise_their_faults_after_three_and_clear_after_three_good() -> None:
    black = {k: {"video": L.VIDEO_MONITOR, "mean_luma": A.BLACK_LUMA - 1, "signature": 1000 + k}
             for k in range(10, 18)}
    frames = _plain_frames(44, 50, black, aborted=set(range(30, 38)))
    steps = _ticked(frames, port_ms=None)
    hmi, acks, count = _both_steps(steps)
    frame_of_step = []  # the last frame whose FRAME_END came by each step
    n = -1
    for _, d in steps:
        if any(m == L.T_FRAME_END for m, _ in linkgen.split_messages(d)):
            n += 1
        frame_of_step.append(n)
    changes = [(fc, frame_of_step[i]) for i, h in enumerate(hmi) for fc in _faults(h)]
    assert changes == [((protocol.FaultCode.CAMERA_BLOCKED, True), 10 + A.FAULT_FRAMES - 1),
                       ((protocol.FaultCode.CAMERA_BLOCKED, False), 17 + A.FAULT_CLEAR_FRAMES),
                       ((protocol.FaultCode.VIDEO_ERROR, True), 30 + A.FAULT_FRAMES - 1),
                       ((protocol.FaultCode.VIDEO_ERROR, False), 37 + A.FAULT_CLEAR_FRAMES)]
    assert count["fault_trips"] == 2 and count["video_bad"] == 16 and count["watchdog_trips"] == 0
    bad = [a["frame_number"] for a in acks if a["status"] & A.F_VIDEO_BAD]
    assert bad == [*range(10, 18), *range(30, 38)]
    assert all(a["status"] & A.F_NO_RECORDS for a in acks if 30 <= a["frame_number"] < 38)


def test_frozen_frames_are_the_warn_stages_fault_with_golden_numbers() -> None:
    from golden.warn import WarnConfig
    from sim.fw.pipeline import small_camera

    frozen = {k: {"video": L.VIDEO_MONITOR, "mean_luma": 120, "signature": 77} for k in range(10, 20)}
    frames = _plain_frames(45, 70, frozen)
    cfg = A.AppConfig.from_golden(small_camera(320, 240), (0.52, 0.11), 1, use_classify=False)
    steps = _ticked(frames, port_ms=None)
    hmi, acks, count = _both_steps(steps, cfg)
    changes = [(fc, i) for i, h in enumerate(hmi) for fc in _faults(h)]
    assert [fc for fc, _ in changes] == [(protocol.FaultCode.FROZEN_FRAMES, True),
                                         (protocol.FaultCode.FROZEN_FRAMES, False)]
    fn = [a["frame_number"] for a in acks]
    frozen_acks = [a["frame_number"] for a in acks if a["status"] & A.F_VIDEO_BAD]
    assert frozen_acks == list(range(11, 20))  # frame 10 differs from 9; 11..19 repeat 10
    fp = WarnConfig().fault
    # raised by the frozen_frames-th repeat, cleared recovery_s after the first live frame
    on_step, off_step = changes[0][1], changes[1][1]
    tick_of = [L.read_tick(linkgen.split_messages(d)[0][1]) for _, d in steps]
    assert tick_of[on_step] == frames[10 + fp.frozen_frames].time_ms
    assert tick_of[off_step] - frames[20].time_ms == pytest.approx(fp.recovery_s * 1000, abs=40)
    assert len(fn) == 70


def test_link_errors_raise_and_clear_the_link_fault() -> None:
    frames = _plain_frames(46, 40)
    steps = _ticked(frames, port_ms=None)
    rng = np.random.default_rng(47)
    bad = []
    for t, d in steps:
        msgs = linkgen.split_messages(d)
        b = bytearray(d)
        fe = L.read_frame_end(next(p for m, p in msgs if m == L.T_FRAME_END))[0] if any(
            m == L.T_FRAME_END for m, _ in msgs) else -1
        if 10 <= fe < 20:  # corrupt the RECORDS (the frame's second wire frame), keep its FRAME_END
            i = b.index(b"\x00\x00") + 2 + int(rng.integers(0, 6))
            b[i] ^= 1 << int(rng.integers(0, 8))
        bad.append((t, bytes(b)))
    hmi, acks, count = _both_steps(bad)
    fbad = [a["frame_number"] for a in acks if a["status"] & A.F_LINK_BAD]
    assert fbad == list(range(10, 20))
    on = [a["frame_number"] for a in acks if a["status"] & A.F_FAULT]
    assert on == list(range(10 + A.FAULT_FRAMES - 1, 20 + A.FAULT_CLEAR_FRAMES - 1))
    assert _faults(b"".join(hmi)) == [(protocol.FaultCode.LINK_ERROR, True), (protocol.FaultCode.LINK_ERROR, False)]
    assert count["link_bad"] == 10 and count["records_ok"] == 30


def test_frames_that_arrive_broken_trip_the_watchdog_as_a_link_fault() -> None:
    frames = _plain_frames(48, 30)
    steps = _ticked(frames, port_ms=None)
    bad = []
    for t, d in steps:
        msgs = linkgen.split_messages(d)
        fe = [L.read_frame_end(p)[0] for m, p in msgs if m == L.T_FRAME_END]
        b = bytearray(d)
        if fe and 10 <= fe[0] < 20:  # every frame but the leading TICK (the clock goes on) fails its CRC
            for i in [i for i in range(1, len(b) - 1) if b[i] == 0 and b[i - 1] == 0]:
                b[i + 1] ^= 0x01  # the version byte
        bad.append((t, bytes(b)))
    hmi, _, count = _both_steps(bad)
    assert _faults(b"".join(hmi))[0] == (protocol.FaultCode.LINK_ERROR, True)
    assert count["watchdog_trips"] == 1

"""The FPGA/host -> DSP link parser (firmware/src/link.c) against its twin golden/fixed/link_q.py, and the record
stream checks against golden/locate/records.py: the same status for every input, the same messages, the same
counters; malformed, truncated, corrupted and flooding input gives status codes and counts, never a crash."""

from __future__ import annotations

import ctypes
import struct
import zlib

import numpy as np
import pytest

from golden.fixed import link_q as L
from golden.locate import records as rec
from sim.fw import api, linkgen
from sim.fw.host import library

S = rec.StreamStatus


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    return api.link(library())


def _norm(events: list[tuple[int, int, int, bytes, int]]) -> list[tuple[int, int, int, bytes, int]]:
    # the payload is only defined where the length field was checked (OK, BAD_STREAM)
    return [(st, t, q, p if st in (L.OK, L.BAD_STREAM) else b"", ss) for st, t, q, p, ss in events]


def run_both(c: ctypes.CDLL, data: bytes) -> tuple[list[tuple[int, int, int, bytes, int]], dict[str, object]]:
    """C and twin over the same bytes; asserts they agree (events and counters) and returns the twin's."""
    rx = api.LinkRx()
    c.pfcw_link_rx_init(ctypes.byref(rx))
    got = _norm(api.c_feed_all(c, rx, data))
    trx = L.LinkRx()
    want = _norm([(st, m.type, m.seq, m.payload, m.stream_status) for st, m in L.feed_bytes(trx, data)])
    for i, (g, w) in enumerate(zip(got, want, strict=False)):
        assert g == w, f"event {i}: C {L.STATUS_NAMES[g[0]]} {g[1:3]} {g[4]}, twin {L.STATUS_NAMES[w[0]]} " \
                       f"{w[1:3]} {w[4]}"
    assert len(got) == len(want)
    tc = vars(trx.count)
    assert rx.count.as_dict() == tc, f"counters: C {rx.count.as_dict()}, twin {tc}"
    return want, tc


def test_crc32_is_zlib(c: ctypes.CDLL) -> None:
    assert c.pfcw_link_crc32(b"123456789", 9, 0) == 0xCBF43926
    rng = np.random.default_rng(0)
    for n in (0, 1, 7, 100, 3000):
        d = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
        assert c.pfcw_link_crc32(d, n, 0) == zlib.crc32(d)
        assert c.pfcw_link_crc32(d[n // 2:], n - n // 2, c.pfcw_link_crc32(d, n // 2, 0)) == zlib.crc32(d)


# ------------------------------------------------------------------------------ record stream checks

def _stream(seed: int, n: int = 2) -> bytes:
    return rec.pack(linkgen.random_records(np.random.default_rng(seed), 7, 640, 480, n))


def _recrc(b: bytearray) -> bytes:
    b[-4:] = struct.pack("<I", zlib.crc32(bytes(b[:-4])))
    return bytes(b)


def _c_status(c: ctypes.CDLL, data: bytes) -> int:
    return int(c.pfcw_link_records_check(data, len(data)))


def test_records_check_every_single_bit_flip(c: ctypes.CDLL) -> None:
    data = _stream(1, 1)
    assert _c_status(c, data) == S.OK
    for i in range(len(data) * 8):
        b = bytearray(data)
        b[i // 8] ^= 1 << (i % 8)
        want = rec.stream_status(bytes(b))
        assert want != S.OK and _c_status(c, bytes(b)) == want, f"bit {i}: C {_c_status(c, bytes(b))}, golden {want}"


def test_records_check_truncation_extension_and_ranges(c: ctypes.CDLL) -> None:
    data = _stream(2, 3)
    for n in range(len(data) + 3):
        d = (data + b"\x01\x02\x03")[:n]
        assert _c_status(c, d) == rec.stream_status(d), f"length {n}"
    hdr = {f.name: f for f in rec.S.header}
    recf = {f.name: f for f in rec.S.record}

    def patched(block: str, name: str, value: int, index: int = 0) -> bytes:
        b = bytearray(data)
        f = (hdr if block == "h" else recf)[name]
        off = f.offset + (0 if block == "h" else rec.S.header_bytes + index * rec.S.record_bytes)
        b[off:off + f.size] = value.to_bytes(f.size, "little")
        return _recrc(b)

    cases = [("h", "width", 0), ("h", "width", 4097), ("h", "height", 0), ("h", "flags", 0x10),
             ("h", "passed_count", 0), ("h", "component_count", 1025), ("h", "version", 2),
             ("h", "header_bytes", 33), ("h", "record_bytes", 71), ("r", "x1", 700), ("r", "first_x", 0xFFFF),
             ("r", "area", 0), ("r", "area", 10 ** 9), ("r", "edge_count", 10 ** 9), ("r", "edge_sum", 2 ** 32 - 1),
             ("r", "sum_x", 0), ("r", "sum_y", 2 ** 64 - 1), ("r", "reserved", 1), ("r", "top_run_count", 0xFFFF)]
    for block, name, value in cases:
        d = patched(block, name, value, 1)
        want = rec.stream_status(d)
        assert want != S.OK and _c_status(c, d) == want, (name, value, want)


def test_records_flood_beyond_max_records(c: ctypes.CDLL) -> None:
    """record_count 200 > MAX_RECORDS 128, CRC right: BAD_RECORD, not a buffer overrun."""
    res = linkgen.random_records(np.random.default_rng(3), 1, 640, 480, 200)
    h = res.header
    flood = rec.FrameResult(rec.FrameHeader(h.flags, h.frame_number, h.width, h.height, 200, 200, 200, h.threshold,
                                            h.mean_edge, h.top_runs), res.records)
    d = rec.pack(flood)
    assert rec.stream_status(d) == S.BAD_RECORD == _c_status(c, d)
    events, count = run_both(c, L.put_frame(L.T_RECORDS, 0, d))
    assert events[0][0] == L.BAD_STREAM and events[0][4] == S.BAD_RECORD
    assert count["by_stream"][S.BAD_RECORD] == 1 and count["errors"] == 1


# ------------------------------------------------------------------------------------ the parser

def test_clean_stream_decodes_every_message(c: ctypes.CDLL) -> None:
    frames = linkgen.random_frames(4, 40)
    msgs = [m for f in frames for m in f.messages]
    data = linkgen.wire(frames, stop=True)
    events, count = run_both(c, data)
    assert [e[0] for e in events] == [L.OK] * (len(msgs) + 1)
    assert [(e[1], e[3]) for e in events[:-1]] == msgs
    assert count["frames_ok"] == len(msgs) + 1 and count["errors"] == 0 and count["seq_gaps"] == 0
    assert count["bytes_in"] == len(data) and count["idle"] == len(msgs)  # 00 00 between frames
    assert count["by_stream"][S.OK] == 40


def _one(c: ctypes.CDLL, wire: bytes) -> int:
    events, _ = run_both(c, b"\x00" + wire)
    assert len(events) == 1, events
    return events[0][0]


def _raw(body: bytes) -> bytes:
    return b"\x00" + L.stuff(body) + b"\x00"


def _body(mtype: int, payload: bytes, *, version: int = L.VERSION, flags: int = 0, length: int | None = None,
          crc: bool = True) -> bytes:
    head = L.pack(L.HEADER, version=version, type=mtype, seq=0, flags=flags,
                  length=len(payload) if length is None else length)
    body = head + payload
    return body + (zlib.crc32(body) if crc else zlib.crc32(body) ^ 1).to_bytes(4, "little")


def test_each_malformed_kind_has_its_status(c: ctypes.CDLL) -> None:
    fe = L.pack(L.FRAME_END, frame_number=1, time_ms=2)
    good_roi = L.pack_roi(0, 0, 10, 10, 2, 2, bytes(12))
    cases = {
        "framing: escape then 0x41": (b"\x00\x01\x24\x7d\x41\x00", L.FRAMING),
        "framing: escape then delimiter": (b"\x00\x01\x7d\x00", L.FRAMING),
        "too short": (_raw(b"\x01\x24\x00\x00\x00"), L.TOO_SHORT),
        "bad crc": (_raw(_body(L.T_FRAME_END, fe, crc=False)), L.BAD_CRC),
        "bad version": (_raw(_body(L.T_FRAME_END, fe, version=L.VERSION + 1)), L.BAD_VERSION),
        "the previous version": (_raw(_body(L.T_FRAME_END, fe, version=L.VERSION - 1)), L.BAD_VERSION),
        "length field wrong": (_raw(_body(L.T_FRAME_END, fe, length=9)), L.BAD_LENGTH),
        "size wrong for the type": (_raw(_body(L.T_FRAME_END, fe + b"\x00")), L.BAD_LENGTH),
        "DSP -> host type sent to the DSP": (_raw(_body(L.T_READY, bytes(12))), L.UNKNOWN_TYPE),
        "unknown type": (_raw(_body(0x7E, fe)), L.UNKNOWN_TYPE),
        "reserved header flags": (_raw(_body(L.T_FRAME_END, fe, flags=1)), L.BAD_VALUE),
        "own motion reserved bit": (_raw(_body(L.T_OWN_MOTION, L.pack(L.OWN_MOTION, valid=8))), L.BAD_VALUE),
        "own motion value without flag": (_raw(_body(L.T_OWN_MOTION, L.pack(L.OWN_MOTION, speed=5, valid=6))),
                                          L.BAD_VALUE),
        "warn level 4": (_raw(_body(L.T_WARN_INJECT, L.pack(L.WARN_INJECT, level=4))), L.BAD_VALUE),
        "warn closing without track": (_raw(_body(L.T_WARN_INJECT, L.pack(L.WARN_INJECT, closing_cms=-5))),
                                       L.BAD_VALUE),
        "stop without magic": (_raw(_body(L.T_STOP, L.pack(L.STOP, magic=1))), L.BAD_VALUE),
        "tick cut": (_raw(_body(L.T_TICK, bytes(3))), L.BAD_LENGTH),
        "frame end of the old size": (_raw(_body(L.T_FRAME_END, fe[:8])), L.BAD_LENGTH),
        "video reserved bit": (_raw(_body(L.T_FRAME_END, L.pack(L.FRAME_END, video=4))), L.BAD_VALUE),
        "aborted without the monitor": (_raw(_body(L.T_FRAME_END, L.pack(L.FRAME_END, video=L.VIDEO_ABORTED))),
                                        L.BAD_VALUE),
        "luma without the monitor": (_raw(_body(L.T_FRAME_END, L.pack(L.FRAME_END, mean_luma=9))), L.BAD_VALUE),
        "signature of an aborted frame": (_raw(_body(L.T_FRAME_END, L.pack(
            L.FRAME_END, video=L.VIDEO_MONITOR | L.VIDEO_ABORTED, signature=1))), L.BAD_VALUE),
        "frame end reserved field": (_raw(_body(L.T_FRAME_END, L.pack(L.FRAME_END, video=1, reserved=1))),
                                     L.BAD_VALUE),
        "roi head cut": (_raw(_body(L.T_ROI, good_roi[:10])), L.BAD_LENGTH),
        "roi pixels missing": (_raw(_body(L.T_ROI, good_roi[:-1])), L.BAD_LENGTH),
        "roi of zero width": (_raw(_body(L.T_ROI, L.pack(L.ROI, w=0, h=5))), L.BAD_VALUE),
        "roi beyond the frame limit": (_raw(_body(L.T_ROI, L.pack_roi(0, 0, 4095, 0, 2, 1, bytes(6)))), L.BAD_VALUE),
        "roi above its pixel budget": (_raw(_body(L.T_ROI, L.pack_roi(0, 0, 0, 0, 8193, 1, bytes(3 * 8193)))),
                                       L.TOO_LONG),
        "records that fail the stream checks": (_raw(_body(L.T_RECORDS, b"PFCL")), L.BAD_STREAM),
        "good frame end": (_raw(_body(L.T_FRAME_END, fe)), L.OK),
        "good frame end with its video status": (_raw(_body(L.T_FRAME_END, L.pack(
            L.FRAME_END, video=L.VIDEO_MONITOR, mean_luma=200, signature=0xDEADBEEF))), L.OK),
        "good aborted frame end": (_raw(_body(L.T_FRAME_END, L.pack(
            L.FRAME_END, video=L.VIDEO_MONITOR | L.VIDEO_ABORTED))), L.OK),
        "good tick": (_raw(_body(L.T_TICK, L.pack(L.TICK, time_ms=0xFFFFFFFF))), L.OK),
        "good roi": (_raw(_body(L.T_ROI, good_roi)), L.OK),
    }
    for name, (wire, want) in cases.items():
        got = _one(c, wire)
        assert got == want, f"{name}: {L.STATUS_NAMES[got]}, expected {L.STATUS_NAMES[want]}"


def test_too_long_is_dropped_whole_and_the_next_frame_is_found(c: ctypes.CDLL) -> None:
    flood = b"\x00" + b"\x55" * (L.MAX_BODY + 5000) + L.put_frame(L.T_FRAME_END, 9, bytes(L.FRAME_END.bytes))
    events, count = run_both(c, flood)
    assert [e[0] for e in events] == [L.TOO_LONG, L.OK] and events[1][2] == 9
    assert count["by_status"][L.TOO_LONG] == 1 and count["frames_ok"] == 1


def test_unsynced_start_seq_gaps_and_noise(c: ctypes.CDLL) -> None:
    fe = L.pack(L.FRAME_END)
    data = b"\x12\x34\x56" + L.put_frame(L.T_FRAME_END, 0, fe) + L.put_frame(L.T_FRAME_END, 1, fe) \
        + L.put_frame(L.T_FRAME_END, 5, fe) + b"\x99\x98" + L.put_frame(L.T_FRAME_END, 6, fe) \
        + L.put_frame(L.T_FRAME_END, 2, fe)
    events, count = run_both(c, data)
    assert count["unsynced_bytes"] == 3
    assert count["seq_gaps"] == 3 + 251  # 2..4 missing; then 2 after 6: the counter wrapped past 251 frames
    assert [e[0] for e in events].count(L.OK) == 5
    assert count["errors"] == 1  # the noise "99 98" between two frames: too short


def test_random_corruption_c_equals_twin(c: ctypes.CDLL) -> None:
    """Bit flips, dropped and inserted bytes, cut frames: both ends see the same statuses and counters, and
    everything is accounted for: frames_ok + errors + idle = candidates."""
    rng = np.random.default_rng(6)
    clean = bytearray(linkgen.wire(linkgen.random_frames(7, 30, max_rois=1)))
    for _ in range(6):
        d = bytearray(clean)
        for _ in range(int(rng.integers(5, 60))):
            i = int(rng.integers(0, len(d)))
            op = rng.integers(0, 4)
            if op == 0:
                d[i] ^= 1 << int(rng.integers(0, 8))
            elif op == 1:
                del d[i]
            elif op == 2:
                d.insert(i, int(rng.integers(0, 256)))
            else:
                del d[i:i + int(rng.integers(1, 400))]
        events, count = run_both(c, bytes(d))
        candidates = bytes(d).lstrip(b"\x00" if not d or d[0] == 0 else b"").count(b"\x00")
        assert count["frames_ok"] + count["errors"] + count["idle"] <= candidates + 1
        assert count["errors"] == sum(count["by_status"])  # type: ignore[arg-type]
        assert count["errors"] > 0


def test_put_frame_equals_twin_and_checks_capacity(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(8)
    for n in (0, 1, 12, 300, 5000):
        p = rng.integers(0, 256, n, dtype=np.uint8).tobytes().replace(b"\x01", b"\x00")
        buf = (ctypes.c_uint8 * (2 * n + 24))()
        w = ctypes.c_uint32(0)
        assert c.pfcw_link_put_frame(buf, len(buf), L.T_READY, n & 0xFF, p, n, ctypes.byref(w)) == L.OK
        assert bytes(buf[:w.value]) == L.put_frame(L.T_READY, n & 0xFF, p)
        assert c.pfcw_link_put_frame(buf, w.value - 1, L.T_READY, 0, p, n, ctypes.byref(w)) == L.BAD_LENGTH
        assert w.value == 0


def test_roi_rule_c_equals_twin(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(9)
    out = [ctypes.c_uint32() for _ in range(4)]
    refs = [ctypes.byref(o) for o in out]
    for _ in range(3000):
        W, H = int(rng.integers(1, 2000)), int(rng.integers(1, 2000))
        x0, y0 = int(rng.integers(0, W + 2)), int(rng.integers(0, H + 2))
        x1, y1 = x0 + int(rng.integers(-2, 300)), y0 + int(rng.integers(-2, 100))
        r = c.pfcw_link_roi_rect(max(x0, 0), max(y0, 0), max(x1, 0), max(y1, 0), W, H, *refs)
        want = L.roi_rect(max(x0, 0), max(y0, 0), max(x1, 0), max(y1, 0), W, H)
        assert (r == 0) == (want is not None)
        if want is not None:
            assert tuple(o.value for o in out) == want
            rx0, ry0, w, h = want
            assert rx0 <= x0 and ry0 <= y0 and rx0 + w - 1 >= x1 and ry0 + h - 1 >= y1 and rx0 + w <= W


# ------------------------------------------------------------------ the buffer feed against the byte feed

def _events_per_byte(c: ctypes.CDLL, data: bytes) -> tuple[list[tuple[int, int, int, bytes, int]], api.LinkRx]:
    """pfcw_link_feed one byte at a time (the state machine pfcw_link_feed_n must equal)."""
    rx = api.LinkRx()
    c.pfcw_link_rx_init(ctypes.byref(rx))
    out = []
    for b in data:
        st = c.pfcw_link_feed(ctypes.byref(rx), b)
        if st != L.PENDING:
            out.append((st, rx.msg.type, rx.msg.seq, rx.payload() if st in (L.OK, L.BAD_STREAM) else b"",
                        rx.msg.stream_status))
    return out, rx


def _events_chunked(c: ctypes.CDLL, data: bytes, rng: np.random.Generator,
                    sizes: tuple[int, ...]) -> tuple[list[tuple[int, int, int, bytes, int]], api.LinkRx]:
    """pfcw_link_feed_n over chunks cut at random (sizes drawn from `sizes`, 0 meaning all that is left)."""
    rx = api.LinkRx()
    c.pfcw_link_rx_init(ctypes.byref(rx))
    out, pos, used = [], 0, ctypes.c_uint32(0)
    cuts = iter(rng.choice(sizes, len(data)).tolist())
    while pos < len(data):
        m = next(cuts)
        chunk = data[pos:pos + m] if m else data[pos:]
        st = c.pfcw_link_feed_n(ctypes.byref(rx), chunk, len(chunk), ctypes.byref(used))
        # every byte up to and including the one that ends a candidate, all of them when none does
        assert 1 <= used.value <= len(chunk) and (st != L.PENDING or used.value == len(chunk))
        pos += used.value
        if st != L.PENDING:
            out.append((st, rx.msg.type, rx.msg.seq, rx.payload() if st in (L.OK, L.BAD_STREAM) else b"",
                        rx.msg.stream_status))
    return out, rx


def _state(rx: api.LinkRx) -> tuple[object, ...]:
    return (rx.count.as_dict(), rx.len, rx.synced, rx.esc, rx.framing, rx.overflow, rx.have_seq, rx.next_seq,
            bytes(rx.buf[:min(rx.len, len(rx.buf))]))


def _corrupt(rng: np.random.Generator, data: bytes, n_ops: int) -> bytes:
    """Bit flips, dropped, inserted and cut bytes, and the bytes the unstuffing turns on (delimiters, escapes,
    the two escaped values and illegal ones) put in anywhere."""
    d = bytearray(data)
    specials = [b"\x00", b"\x7d", b"\x7d\x20", b"\x7d\x5d", b"\x7d\x00", b"\x7d\x7d", b"\x7d\x41", b"\x20", b"\x5d"]
    for _ in range(n_ops):
        i = int(rng.integers(0, len(d) + 1))
        op = int(rng.integers(0, 5))
        if op == 0 and i < len(d):
            d[i] ^= 1 << int(rng.integers(0, 8))
        elif op == 1:
            del d[i:i + int(rng.integers(1, 3))]
        elif op == 2:
            d[i:i] = bytes([int(rng.integers(0, 256))])
        elif op == 3:
            del d[i:i + int(rng.integers(1, 400))]
        else:
            d[i:i] = specials[int(rng.integers(0, len(specials)))]
    return bytes(d)


def _edge_streams() -> list[bytes]:
    """Candidates that end at, just before and just after the buffer's end with an escape pair or an escape
    there; an unsynced start with escapes; escapes before delimiters; runs of escaped zeros of every phase."""
    fe = L.put_frame(L.T_FRAME_END, 3, L.pack(L.FRAME_END, frame_number=0x7D00, time_ms=0x7D7D0000))
    out = [b"\x7d\x20\x7d\x5d\x12\x7d" + fe, b"\x00\x7d\x00\x7d" + fe, b"\x00\x01\x02\x7d" + fe + b"\x7d"]
    for n in (L.MAX_BODY - 1, L.MAX_BODY, L.MAX_BODY + 1):
        for tail in (b"", b"\x7d\x5d", b"\x7d", b"\x7d\x41"):
            out.append(b"\x00" + b"\x55" * n + tail + fe)
            out.append(b"\x00" + b"\x7d\x20" * n + tail + fe)
    for k in range(9):
        out.append(b"\x00" + b"\x11" * k + b"\x7d\x20" * (k + 3) + b"\x22" * (9 - k) + b"\x7d\x5d" + fe)
    return out


def _same(c: ctypes.CDLL, streams: list[bytes], rng: np.random.Generator, sizes: tuple[int, ...]) -> None:
    for k, data in enumerate(streams):
        want, rx_byte = _events_per_byte(c, data)
        got, rx_chunk = _events_chunked(c, data, rng, sizes)
        assert got == want, f"stream {k}: events differ"
        assert _state(rx_chunk) == _state(rx_byte), f"stream {k}: state differs"
        twin = L.LinkRx()
        events = L.feed_bytes(twin, data)
        assert [e[0] for e in got] == [st for st, _ in events], f"stream {k}: statuses differ from the twin"
        assert rx_chunk.count.as_dict() == vars(twin.count), f"stream {k}: counters differ from the twin"


@pytest.mark.parametrize("sizes", [(1, 2, 3), (4, 5, 7, 8, 9), (1, 16, 200, 256, 0), (600, 5000, 0)],
                         ids=["tiny", "words", "port", "large"])
def test_buffer_feed_equals_byte_feed_and_twin(c: ctypes.CDLL, sizes: tuple[int, ...]) -> None:
    """pfcw_link_feed_n, whose runs of ordinary bytes and escape pairs skip the state machine, against
    pfcw_link_feed byte by byte and against the twin: clean, corrupted and random streams cut into chunks at
    random; every event, counter and the parser's state the same."""
    rng = np.random.default_rng(11)
    clean = linkgen.wire(linkgen.random_frames(12, 12, max_records=8, max_rois=4), stop=True)
    streams = [clean] + [_corrupt(rng, clean, int(rng.integers(3, 80))) for _ in range(5)]
    alphabet = np.array([0x00, 0x7D, 0x20, 0x5D, 0x41, 0x55, 0xFF], dtype=np.uint8)
    for _ in range(3):  # random bytes, rich in the special ones
        streams.append(alphabet[rng.integers(0, len(alphabet), 6000)].tobytes())
    _same(c, streams, rng, sizes)


def test_buffer_feed_at_the_buffer_end(c: ctypes.CDLL) -> None:
    """The same at the edges: a full buffer reached by an ordinary byte, an escape pair or a lone escape."""
    _same(c, _edge_streams(), np.random.default_rng(12), (1, 2, 3, 4, 5, 7, 8, 9, 200, 0))

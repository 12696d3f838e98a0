"""The FPGA/host -> DSP link, the bit-true twin of firmware/src/link.c (same names without pfcw_link_).

Wire frame: 0x00 | stuff(header, payload, crc32) | 0x00, stuffed as the HMI protocol (0x00 -> 7D 20,
7D -> 7D 5D), so every 0x00 is a delimiter and resynchronises. Header (link_header in the formats table):
version, type, seq, flags (0), length (u16). CRC-32 (zlib) over header and payload, low byte first: the frames
are long (a full RECORDS stream is 9260 bytes, an ROI up to 24592), beyond what CRC-16 guards well.

The parser takes one byte at a time (a UART interrupt's view) and checks a candidate at its delimiter, in this
order: too long (dropped whole, never buffered past LINK_MAX_PAYLOAD), framing (illegal escape), too short, CRC,
version, length field = bytes present, type known, the type's size, field values; a RECORDS payload then goes
through the record stream checks (golden/locate/records.py, the spec) and fails as BAD_STREAM with their code.
Every byte and outcome is counted; gaps in the seq of trusted frames are counted as lost frames.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field

from golden.formats import TABLE
from golden.locate import records as rec

_LT = TABLE.enum("link_type")
T_RECORDS, T_ROI, T_OWN_MOTION = _LT.value("records"), _LT.value("roi"), _LT.value("own_motion")
T_FRAME_END, T_WARN_INJECT, T_STOP = _LT.value("frame_end"), _LT.value("warn_inject"), _LT.value("stop")
T_READY, T_FRAME_ACK, T_TICK = _LT.value("ready"), _LT.value("frame_ack"), _LT.value("tick")
_LV = TABLE.enum("link_video")
VIDEO_MONITOR, VIDEO_ABORTED = _LV.value("monitor"), _LV.value("aborted")
_LS = TABLE.enum("link_status")
OK, PENDING, FRAMING, TOO_SHORT = _LS.value("ok"), _LS.value("pending"), _LS.value("framing"), _LS.value("too_short")
TOO_LONG, BAD_CRC, BAD_VERSION = _LS.value("too_long"), _LS.value("bad_crc"), _LS.value("bad_version")
BAD_LENGTH, UNKNOWN_TYPE = _LS.value("bad_length"), _LS.value("unknown_type")
BAD_VALUE, BAD_STREAM = _LS.value("bad_value"), _LS.value("bad_stream")
STATUS_NAMES = {v.value: v.name for v in _LS.values}

VERSION = TABLE.const("LINK_VERSION")
CRC_BYTES = TABLE.const("LINK_CRC_BYTES")
MAX_PAYLOAD = TABLE.const("LINK_MAX_PAYLOAD")
ROI_MAX_PIXELS = TABLE.const("LINK_ROI_MAX_PIXELS")
STOP_MAGIC = TABLE.const("LINK_STOP_MAGIC")
HEADER = TABLE.message("link_header")
ROI = TABLE.message("link_roi")
OWN_MOTION = TABLE.message("link_own_motion")
FRAME_END = TABLE.message("link_frame_end")
TICK = TABLE.message("link_tick")
WARN_INJECT = TABLE.message("link_warn_inject")
STOP = TABLE.message("link_stop")
READY = TABLE.message("link_ready")
FRAME_ACK = TABLE.message("link_frame_ack")
MIN_BODY = HEADER.bytes + CRC_BYTES
MAX_BODY = HEADER.bytes + MAX_PAYLOAD + CRC_BYTES
MAX_WIDTH, MAX_HEIGHT = TABLE.param("MAX_WIDTH"), TABLE.param("MAX_HEIGHT")
STREAM_OK = rec.StreamStatus.OK.value
DELIM, ESC, ESC_XOR = 0x00, 0x7D, 0x20
_FIXED_SIZE = {T_OWN_MOTION: OWN_MOTION.bytes, T_FRAME_END: FRAME_END.bytes, T_WARN_INJECT: WARN_INJECT.bytes,
               T_STOP: STOP.bytes, T_TICK: TICK.bytes}
_HOST_TO_DSP = {T_RECORDS, T_ROI, *_FIXED_SIZE}
_OWN_MOTION_VALID_MASK, _WARN_VALID_MASK = 0x0007, 0x03
assert MAX_PAYLOAD == ROI.bytes + 3 * ROI_MAX_PIXELS, "LINK_MAX_PAYLOAD must be the largest ROI"
assert MAX_PAYLOAD >= rec.S.header_bytes + TABLE.param("MAX_RECORDS") * rec.S.record_bytes + rec.S.trailer_bytes


def _fields(msg: object, p: bytes, offset: int = 0) -> dict[str, int]:
    """A table message's fields read from p (little-endian, signed where the table says)."""
    out = {}
    for f in msg.fields:  # type: ignore[attr-defined]
        out[f.name] = int.from_bytes(p[offset + f.offset:offset + f.offset + f.size], "little", signed=f.signed)
    return out


def pack(msg: object, **values: int) -> bytes:
    """A table message's payload from field values (missing fields 0)."""
    p = bytearray(msg.bytes)  # type: ignore[attr-defined]
    for f in msg.fields:  # type: ignore[attr-defined]
        v = values.pop(f.name, 0)
        p[f.offset:f.offset + f.size] = v.to_bytes(f.size, "little", signed=f.signed)
    if values:
        raise KeyError(f"unknown fields {sorted(values)}")
    return bytes(p)


@dataclass
class LinkCounters:
    """pfcw_link_counters_t."""

    bytes_in: int = 0
    unsynced_bytes: int = 0
    idle: int = 0
    frames_ok: int = 0
    errors: int = 0
    by_status: list[int] = field(default_factory=lambda: [0] * (BAD_STREAM + 1))
    by_stream: list[int] = field(default_factory=lambda: [0] * (rec.StreamStatus.BAD_RECORD + 1))
    seq_gaps: int = 0


@dataclass
class LinkMsg:
    """pfcw_link_msg_t (payload is a copy here, a pointer into the buffer in C)."""

    type: int = 0
    seq: int = 0
    length: int = 0
    payload: bytes = b""
    stream_status: int = STREAM_OK


@dataclass
class LinkRx:
    """pfcw_link_rx_t."""

    buf: bytearray = field(default_factory=bytearray)
    synced: bool = False
    esc: bool = False
    framing: bool = False
    overflow: bool = False
    have_seq: bool = False
    next_seq: int = 0
    msg: LinkMsg = field(default_factory=LinkMsg)
    count: LinkCounters = field(default_factory=LinkCounters)


def crc32(data: bytes, crc: int = 0) -> int:
    """CRC-32/ISO-HDLC; zlib computes the same function the C computes four bits at a time."""
    return zlib.crc32(data, crc)


def rx_init(rx: LinkRx) -> None:
    rx.__init__()  # type: ignore[misc]


def records_check(p: bytes) -> int:
    """The record stream checks: golden/locate/records.py's unpack() is the specification the C follows."""
    return int(rec.stream_status(p))


def records_header(p: bytes) -> dict[str, int]:
    return dict(zip([f.name for f in rec.S.header], rec._HDR.unpack_from(p, 0), strict=True))


def records_record(p: bytes, i: int) -> dict[str, int]:
    return dict(zip([f.name for f in rec.S.record],
                    rec._REC.unpack_from(p, rec.S.header_bytes + i * rec.S.record_bytes), strict=True))


def read_roi(p: bytes) -> dict[str, int]:
    return _fields(ROI, p)


def read_own_motion(p: bytes) -> dict[str, int]:
    return _fields(OWN_MOTION, p)


def read_warn_inject(p: bytes) -> dict[str, int]:
    return _fields(WARN_INJECT, p)


def read_frame_end(p: bytes) -> tuple[int, int]:
    f = _fields(FRAME_END, p)
    return f["frame_number"], f["time_ms"]


def read_frame_video(p: bytes) -> tuple[int, int, int]:
    """FRAME_END's video status: (video bits, mean_luma, signature)."""
    f = _fields(FRAME_END, p)
    return f["video"], f["mean_luma"], f["signature"]


def read_tick(p: bytes) -> int:
    return _fields(TICK, p)["time_ms"]


def _check_frame_end(p: bytes) -> int:
    f = _fields(FRAME_END, p)
    v = f["video"]
    # one encoding per message: the monitor's fields are 0 when it did not run or the frame was aborted
    measured = v == VIDEO_MONITOR
    if (v & ~(VIDEO_MONITOR | VIDEO_ABORTED) or (v & VIDEO_ABORTED and not v & VIDEO_MONITOR) or f["reserved"]
            or (not measured and (f["mean_luma"] or f["signature"]))):
        return BAD_VALUE
    return OK


def _check_roi(p: bytes) -> int:
    if len(p) < ROI.bytes:
        return BAD_LENGTH
    r = read_roi(p)
    pixels = r["w"] * r["h"]
    if len(p) != ROI.bytes + 3 * pixels:
        return BAD_LENGTH
    if (r["w"] < 1 or r["h"] < 1 or pixels > ROI_MAX_PIXELS or r["x0"] + r["w"] > MAX_WIDTH
            or r["y0"] + r["h"] > MAX_HEIGHT or r["reserved"] != 0):
        return BAD_VALUE
    return OK


def _check_own_motion(p: bytes) -> int:
    m = read_own_motion(p)
    v = m["valid"]
    # one encoding per message, as in the HMI protocol: a value without its validity flag is 0
    if (v & ~_OWN_MOTION_VALID_MASK or (not v & 1 and m["speed"]) or (not v & 2 and m["yaw_rate"])
            or (not v & 4 and m["accel"])):
        return BAD_VALUE
    return OK


def _check_warn_inject(p: bytes) -> int:
    w = read_warn_inject(p)
    v = w["valid"]
    if (w["level"] > 3 or v & ~_WARN_VALID_MASK or w["reserved"] or (not v & 1 and w["ttc_ms"])
            or (not v & 2 and w["range_cm"]) or (w["track_id"] == 0 and w["closing_cms"] != 0)):
        return BAD_VALUE
    return OK


def decode_body(body: bytes, msg: LinkMsg) -> int:
    msg.stream_status = STREAM_OK
    n = len(body)
    if n < MIN_BODY:
        return TOO_SHORT
    plen = n - MIN_BODY
    h = _fields(HEADER, body)
    msg.type, msg.seq, msg.length = h["type"], h["seq"], h["length"]
    msg.payload = bytes(body[HEADER.bytes:HEADER.bytes + plen])
    if crc32(body[:n - CRC_BYTES]) != int.from_bytes(body[n - CRC_BYTES:], "little"):
        return BAD_CRC
    if h["version"] != VERSION:
        return BAD_VERSION
    if msg.length != plen:
        return BAD_LENGTH
    t = msg.type
    if t not in _HOST_TO_DSP:
        return UNKNOWN_TYPE
    if t in _FIXED_SIZE and plen != _FIXED_SIZE[t]:
        return BAD_LENGTH
    if t == T_ROI:
        st = _check_roi(msg.payload)
        if st != OK:
            return st
    if h["flags"] != 0:
        return BAD_VALUE
    if t == T_RECORDS:
        msg.stream_status = records_check(msg.payload)
        return OK if msg.stream_status == STREAM_OK else BAD_STREAM
    if t == T_OWN_MOTION:
        return _check_own_motion(msg.payload)
    if t == T_WARN_INJECT:
        return _check_warn_inject(msg.payload)
    if t == T_FRAME_END:
        return _check_frame_end(msg.payload)
    if t == T_STOP:
        return OK if int.from_bytes(msg.payload[:4], "little") == STOP_MAGIC else BAD_VALUE
    return OK


def _end_candidate(rx: LinkRx) -> int:
    if rx.overflow:
        st = TOO_LONG
    elif rx.framing or rx.esc:  # an escape right before the delimiter is illegal too
        st = FRAMING
    elif not rx.buf:
        rx.count.idle += 1
        return PENDING
    else:
        st = decode_body(bytes(rx.buf), rx.msg)
    if rx.msg.type == T_RECORDS and st in (OK, BAD_STREAM):
        rx.count.by_stream[rx.msg.stream_status] += 1
    if st == OK or st >= BAD_LENGTH:  # CRC and version passed: the seq can be trusted
        if rx.have_seq and rx.msg.seq != rx.next_seq:
            rx.count.seq_gaps += (rx.msg.seq - rx.next_seq) & 0xFF
        rx.have_seq = True
        rx.next_seq = (rx.msg.seq + 1) & 0xFF
    if st == OK:
        rx.count.frames_ok += 1
    else:
        rx.count.errors += 1
        rx.count.by_status[st] += 1
    return st


def feed(rx: LinkRx, byte: int) -> int:
    rx.count.bytes_in += 1
    if byte == DELIM:
        st = _end_candidate(rx) if rx.synced else PENDING
        rx.synced = True
        rx.buf.clear()
        rx.esc = rx.framing = rx.overflow = False
        return st
    if not rx.synced:
        rx.count.unsynced_bytes += 1
        return PENDING
    if rx.overflow or rx.framing:
        return PENDING  # the candidate is lost already: wait for its delimiter
    b = byte
    if rx.esc:
        rx.esc = False
        if byte not in (DELIM ^ ESC_XOR, ESC ^ ESC_XOR):
            rx.framing = True
            return PENDING
        b = byte ^ ESC_XOR
    elif byte == ESC:
        rx.esc = True
        return PENDING
    if len(rx.buf) >= MAX_BODY:
        rx.overflow = True
        return PENDING
    rx.buf.append(b)
    return PENDING


def feed_bytes(rx: LinkRx, data: bytes) -> list[tuple[int, LinkMsg]]:
    """feed() over data: every non-PENDING status with a copy of the message it refers to."""
    out = []
    for b in data:
        st = feed(rx, b)
        if st != PENDING:
            m = rx.msg
            out.append((st, LinkMsg(m.type, m.seq, m.length, m.payload, m.stream_status)))
    return out


def stuff(body: bytes) -> bytes:
    return body.replace(b"\x7d", b"\x7d\x5d").replace(b"\x00", b"\x7d\x20")


def put_frame(mtype: int, seq: int, payload: bytes) -> bytes:
    """One wire frame (the C's pfcw_link_put_frame has a capacity; here the caller has all the room)."""
    if len(payload) > MAX_PAYLOAD:
        raise ValueError(f"{len(payload)} payload bytes, at most {MAX_PAYLOAD}")
    head = pack(HEADER, version=VERSION, type=mtype, seq=seq, flags=0, length=len(payload))
    body = head + payload
    return b"\x00" + stuff(body + crc32(body).to_bytes(CRC_BYTES, "little")) + b"\x00"


def roi_rect(x0: int, y0: int, x1: int, y1: int, width: int, height: int) -> tuple[int, int, int, int] | None:
    """The ROI the sender cuts for a box inside the frame: the corners module's rule (corners_q.roi) as
    (x0, y0, w, h); None (C: 1) when the box is not inside the frame or the rule refuses it (too small)."""
    from golden.fixed import corners_q  # the rule's owner; imported here so the link twin loads without it

    if x0 > x1 or y0 > y1 or x1 >= width or y1 >= height or width > MAX_WIDTH or height > MAX_HEIGHT:
        return None
    st, (a, b, c, d), _ = corners_q.roi((x0, y0, x1, y1), width, height)
    if st != corners_q.OK:
        return None
    return a, b, c - a + 1, d - b + 1


# ------------------------------------------------------------------ the host end (no C counterpart)

def pack_roi(frame_number: int, candidate: int, x0: int, y0: int, w: int, h: int, rgb: bytes) -> bytes:
    if len(rgb) != 3 * w * h:
        raise ValueError(f"{len(rgb)} pixel bytes for a {w} x {h} ROI")
    return pack(ROI, frame_number=frame_number, candidate=candidate, x0=x0, y0=y0, w=w, h=h) + rgb


def decode_reply(body: bytes) -> tuple[int, int, dict[str, int]] | None:
    """A DSP -> host frame body (READY, FRAME_ACK): (type, seq, fields), None if it fails a check."""
    if len(body) < MIN_BODY or crc32(body[:-CRC_BYTES]) != int.from_bytes(body[-CRC_BYTES:], "little"):
        return None
    h = _fields(HEADER, body)
    msg = {T_READY: READY, T_FRAME_ACK: FRAME_ACK}.get(h["type"])
    if h["version"] != VERSION or msg is None or h["length"] != len(body) - MIN_BODY or h["length"] != msg.bytes:
        return None
    return h["type"], h["seq"], _fields(msg, body, HEADER.bytes)


def unstuff(data: bytes) -> bytes | None:
    out, it = bytearray(), iter(data)
    for b in it:
        if b == ESC:
            n = next(it, None)
            if n not in (0x20, 0x5D):
                return None
            out.append(n ^ ESC_XOR)
        else:
            out.append(b)
    return bytes(out)


def split_replies(data: bytes) -> list[tuple[int, int, dict[str, int]] | None]:
    """Every delimited DSP -> host frame in a byte string, decoded (None for a bad one)."""
    out = []
    for part in data.split(b"\x00"):
        if part:
            body = unstuff(part)
            out.append(decode_reply(body) if body is not None else None)
    return out


def feed_n(rx: LinkRx, data: bytes) -> tuple[int, int]:
    """feed() over data until a status other than PENDING: (status, bytes consumed)."""
    for i, b in enumerate(data):
        st = feed(rx, b)
        if st != PENDING:
            return st, i + 1
    return PENDING, len(data)

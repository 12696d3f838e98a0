"""HMI frame encoder and send policy, the bit-true twin of firmware/src/hmi.c (same names without pfcw_hmi_).

The policy is golden's HmiStream (sim/scenarios/hmi_stream.py) in integer milliseconds: CONFIG at start,
HEARTBEAT at k x HMI_HEARTBEAT_PERIOD_MS, ALERT_STATE when its state (level, alarm ids, flags) changes and every
HMI_ALERT_REPEAT_MS while the level is not NONE, FAULT on entering and leaving a fault, one sequence counter.
CONFIG, FAULT and an ALERT_STATE change go out HMI_ALERT_COPIES times back to back (same seq, same bytes): the
stream reads no ACKs, so the copies stand in for the retransmissions.
The frame bytes are golden/hmi/protocol.py's encode(); tests/test_fw_hmi.py checks both equalities.

Measurements come in HMI units (ms, cm, cm/s) with validity flags; one outside its field's range is sent as not
valid, as protocol.to_fixed does (rounding into these units is the producer's job). An output buffer of
HMI_OUT_BYTES takes whole frames; one that does not fit is dropped and counted, and does not use a seq.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from golden.formats import TABLE

_T = TABLE.enum("hmi_type")
TYPE_ALERT_STATE, TYPE_HEARTBEAT = _T.value("alert_state"), _T.value("heartbeat")
TYPE_FAULT, TYPE_CONFIG = _T.value("fault"), _T.value("config")
_L = TABLE.enum("hmi_level")
LEVEL_NONE, LEVEL_PRELIMINARY = _L.value("none"), _L.value("preliminary")
LEVEL_COLLISION, LEVEL_FAULT = _L.value("collision"), _L.value("fault")
_D = TABLE.enum("hmi_dsp_status")
CAMERA_OK, TARGET_TRACKED = _D.value("camera_ok"), _D.value("target_tracked")
FAULT_ACTIVE, ALERT_ACTIVE = _D.value("fault_active"), _D.value("alert_active")
_S = TABLE.enum("hmi_status")
STATUS_OK, STATUS_OVERFLOW, STATUS_BAD_INPUT = _S.value("ok"), _S.value("overflow"), _S.value("bad_input")

VERSION = TABLE.const("HMI_VERSION")
MAX_PAYLOAD = TABLE.const("HMI_MAX_PAYLOAD")
HEARTBEAT_PERIOD_MS = TABLE.const("HMI_HEARTBEAT_PERIOD_MS")
ALERT_REPEAT_MS = TABLE.const("HMI_ALERT_REPEAT_MS")
ALERT_COPIES = TABLE.const("HMI_ALERT_COPIES")
OUT_BYTES = TABLE.const("HMI_OUT_BYTES")
PROFILE_PAPER, PROFILE_FMVSS127 = TABLE.const("HMI_PROFILE_PAPER"), TABLE.const("HMI_PROFILE_FMVSS127")
FAULT_OF_REASON = {TABLE.const("HMI_REASON_NO_FRAMES"): TABLE.const("HMI_FAULT_NO_CAMERA_FRAMES"),
                   TABLE.const("HMI_REASON_FROZEN_FRAMES"): TABLE.const("HMI_FAULT_FROZEN_FRAMES"),
                   TABLE.const("HMI_REASON_IMPLAUSIBLE"): TABLE.const("HMI_FAULT_IMPLAUSIBLE"),
                   # the app's own faults (golden/fixed/app_q.py): no warn stage reason, the app sends them
                   TABLE.const("HMI_REASON_LINK_ERROR"): TABLE.const("HMI_FAULT_LINK_ERROR"),
                   TABLE.const("HMI_REASON_CAMERA_BLOCKED"): TABLE.const("HMI_FAULT_CAMERA_BLOCKED"),
                   TABLE.const("HMI_REASON_VIDEO_ERROR"): TABLE.const("HMI_FAULT_VIDEO_ERROR")}
ALARMS = {(PROFILE_PAPER, LEVEL_PRELIMINARY): TABLE.const("HMI_ALARM_PAPER_PRELIMINARY"),
          (PROFILE_PAPER, LEVEL_COLLISION): TABLE.const("HMI_ALARM_PAPER_COLLISION"),
          (PROFILE_FMVSS127, LEVEL_PRELIMINARY): TABLE.const("HMI_ALARM_FMVSS127_PRELIMINARY"),
          (PROFILE_FMVSS127, LEVEL_COLLISION): TABLE.const("HMI_ALARM_FMVSS127_COLLISION")}

HEAD = TABLE.message("hmi_body_head")
ALERT = TABLE.message("hmi_alert_state")
HEARTBEAT = TABLE.message("hmi_heartbeat")
FAULT = TABLE.message("hmi_fault")
CONFIG = TABLE.message("hmi_config")

DELIM, ESC, ESC_XOR = 0x00, 0x7D, 0x20
_ALERT_TTC, _ALERT_RANGE, _ALERT_SPEED, _ALERT_TRACK = 0x01, 0x02, 0x04, 0x08
# the bytes of the alert whose change is sent at once (protocol.AlertState.state_key)
_STATE_FIELDS = ("level", "voice", "flash", "tone", "flags")


def _off(msg: object, name: str) -> int:
    return next(f.offset for f in msg.fields if f.name == name)  # type: ignore[attr-defined]


def _put(p: bytearray, msg: object, name: str, value: int) -> None:
    f = next(f for f in msg.fields if f.name == name)  # type: ignore[attr-defined]
    p[f.offset:f.offset + f.size] = (value & ((1 << (8 * f.size)) - 1)).to_bytes(f.size, "little")


@dataclass
class HmiWarn:
    """pfcw_hmi_warn_t: the warning stage's output in HMI units."""

    level: int = LEVEL_NONE
    reason: int = 0
    ttc_valid: bool = False
    range_valid: bool = False
    ttc_ms: int = 0  # u32
    range_cm: int = 0  # u32
    closing_cms: int = 0  # i32
    track_id: int = 0  # u16


@dataclass
class HmiOut:
    """pfcw_hmi_out_t."""

    buf: bytearray = field(default_factory=bytearray)
    frames: int = 0
    dropped: int = 0


@dataclass
class HmiStream:
    """pfcw_hmi_stream_t."""

    profile: int = PROFILE_PAPER
    seq: int = 0
    started: int = 0  # 0xFF: unusable (bad profile)
    have_alert: bool = False
    repeat_armed: bool = False
    fault: int = 0
    status: int = CAMERA_OK
    t_ms: int = 0
    hb_k: int = 0
    next_repeat_ms: int = 0
    alert: bytes = bytes(ALERT.bytes)
    frames_sent: int = 0
    frames_dropped: int = 0


def crc16(data: bytes, crc: int = 0xFFFF) -> int:
    """CRC-16/CCITT-FALSE, bitwise."""
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
        crc &= 0xFFFF
    return crc


def put_frame(out: HmiOut, mtype: int, seq: int, payload: bytes) -> int:
    if len(payload) > MAX_PAYLOAD:
        return STATUS_BAD_INPUT
    body = bytes((VERSION, mtype, seq, len(payload))) + payload
    body += crc16(body).to_bytes(2, "little")
    wire = bytearray((DELIM,))
    for b in body:
        wire += bytes((ESC, b ^ ESC_XOR)) if b in (DELIM, ESC) else bytes((b,))
    wire.append(DELIM)
    if len(wire) > OUT_BYTES - len(out.buf):  # whole or not at all
        out.dropped += 1
        return STATUS_OVERFLOW
    out.buf += wire
    out.frames += 1
    return STATUS_OK


def pack_heartbeat(uptime_ms: int, status: int) -> bytes:
    p = bytearray(HEARTBEAT.bytes)
    _put(p, HEARTBEAT, "uptime_ms", uptime_ms)
    _put(p, HEARTBEAT, "status", status)
    return bytes(p)


def pack_fault(code: int, active: int, detail: int) -> bytes:
    p = bytearray(FAULT.bytes)
    _put(p, FAULT, "code", code)
    _put(p, FAULT, "active", active)
    _put(p, FAULT, "detail", detail)
    return bytes(p)


def pack_config(profile: int) -> bytes:
    p = bytearray(CONFIG.bytes)
    _put(p, CONFIG, "profile", profile)
    _put(p, CONFIG, "volume_pct", TABLE.const("HMI_CONFIG_VOLUME_PCT"))
    _put(p, CONFIG, "brightness_pct", TABLE.const("HMI_CONFIG_BRIGHTNESS_PCT"))
    _put(p, CONFIG, "flags", TABLE.const("HMI_CONFIG_FLAGS"))
    return bytes(p)


def alarm_ids(level: int, profile: int) -> int:
    if level in (LEVEL_PRELIMINARY, LEVEL_COLLISION):
        return ALARMS[(PROFILE_FMVSS127 if profile == PROFILE_FMVSS127 else PROFILE_PAPER, level)]
    return 0


def pack_alert(level: int, profile: int, w: HmiWarn) -> bytes:
    # out of range is "not valid", never clamped: a clamped TTC would look like a real one
    valid = ttc = rng = speed = track = 0
    if w.ttc_valid and w.ttc_ms <= 0xFFFF:
        valid |= _ALERT_TTC
        ttc = w.ttc_ms
    if w.range_valid and w.range_cm <= 0xFFFF:
        valid |= _ALERT_RANGE
        rng = w.range_cm
    if w.track_id:
        valid |= _ALERT_TRACK
        track = w.track_id
        if -0x8000 <= w.closing_cms <= 0x7FFF:
            valid |= _ALERT_SPEED
            speed = w.closing_cms
    ids = alarm_ids(level, profile)
    p = bytearray(ALERT.bytes)
    for name, v in (("level", level), ("valid", valid), ("ttc_ms", ttc), ("range_cm", rng),
                    ("closing_speed_cms", speed), ("track_id", track), ("voice", ids & 0xFF),
                    ("flash", (ids >> 8) & 0xFF), ("tone", (ids >> 16) & 0xFF), ("flags", 0)):
        _put(p, ALERT, name, v)
    return bytes(p)


def out_clear(out: HmiOut) -> None:
    out.buf.clear()
    out.frames = 0
    out.dropped = 0


def stream_init(s: HmiStream, profile: int) -> int:
    s.__init__()  # type: ignore[misc]
    s.profile = profile
    if profile not in (PROFILE_PAPER, PROFILE_FMVSS127):
        s.started = 0xFF
        return STATUS_BAD_INPUT
    return STATUS_OK


def _send(s: HmiStream, out: HmiOut, mtype: int, p: bytes) -> int:
    st = put_frame(out, mtype, s.seq, p)
    if st == STATUS_OK:
        s.seq = (s.seq + 1) & 0xFF
        s.frames_sent += 1
    else:
        s.frames_dropped += 1
    return st


def _send_copies(s: HmiStream, out: HmiOut, mtype: int, p: bytes) -> int:
    """A frame the device must not miss: ALERT_COPIES copies with one seq, so the device acts on the first that
    arrives and takes the others as retransmissions whose ACK was lost. A copy that does not fit is dropped
    (out.dropped); the seq is used when at least one went out (frames_sent counts frames, not copies)."""
    st, sent = STATUS_OK, 0
    for _ in range(ALERT_COPIES):
        c = put_frame(out, mtype, s.seq, p)
        sent += c == STATUS_OK
        st = _worse(st, c)
    if sent:
        s.seq = (s.seq + 1) & 0xFF
        s.frames_sent += 1
    else:
        s.frames_dropped += 1
    return st


def _worse(a: int, b: int) -> int:
    return a if a != STATUS_OK else b


def stream_timers(s: HmiStream, until_ms: int, out: HmiOut) -> int:
    if s.started == 0xFF:
        return STATUS_BAD_INPUT
    st = STATUS_OK
    while True:
        t_hb = s.hb_k * HEARTBEAT_PERIOD_MS
        t_next = s.next_repeat_ms if s.repeat_armed and s.next_repeat_ms < t_hb else t_hb
        if t_next > until_ms:
            return st
        if not s.repeat_armed or t_hb <= s.next_repeat_ms:  # a tie: the heartbeat first, as golden
            st = _worse(st, _send(s, out, TYPE_HEARTBEAT, pack_heartbeat(t_hb & 0xFFFFFFFF, s.status)))
            s.hb_k += 1
        else:
            st = _worse(st, _send(s, out, TYPE_ALERT_STATE, s.alert))
            s.next_repeat_ms += ALERT_REPEAT_MS


def _state_key(a: bytes) -> tuple[int, ...]:
    return tuple(a[_off(ALERT, n)] for n in _STATE_FIELDS)


def stream_update(s: HmiStream, t_ms: int, w: HmiWarn, out: HmiOut) -> int:
    if s.started == 0xFF or w.level > LEVEL_FAULT or (s.started and t_ms < s.t_ms):
        return STATUS_BAD_INPUT
    st = STATUS_OK
    if not s.started:
        s.started = 1
        s.t_ms = t_ms
        st = _worse(st, _send_copies(s, out, TYPE_CONFIG, pack_config(s.profile)))
    st = _worse(st, stream_timers(s, t_ms, out))
    s.t_ms = t_ms
    fault = FAULT_OF_REASON.get(w.reason, 0) if w.level == LEVEL_FAULT else 0
    if fault != s.fault:
        if s.fault:
            st = _worse(st, _send_copies(s, out, TYPE_FAULT, pack_fault(s.fault, 0, 0)))
        if fault:
            st = _worse(st, _send_copies(s, out, TYPE_FAULT, pack_fault(fault, 1, 0)))
        s.fault = fault
    level = LEVEL_NONE if w.level == LEVEL_FAULT else w.level
    a = pack_alert(level, s.profile, w)
    status = 0 if fault else CAMERA_OK
    if w.track_id:
        status |= TARGET_TRACKED
    if fault:
        status |= FAULT_ACTIVE
    if level != LEVEL_NONE:
        status |= ALERT_ACTIVE
    s.status = status
    changed = not s.have_alert or _state_key(a) != _state_key(s.alert)
    s.alert = a
    s.have_alert = True
    if changed:
        st = _worse(st, _send_copies(s, out, TYPE_ALERT_STATE, a))
        s.repeat_armed = level != LEVEL_NONE
        s.next_repeat_ms = t_ms + ALERT_REPEAT_MS
    elif level == LEVEL_NONE:
        s.repeat_armed = False
    return st

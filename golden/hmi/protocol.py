"""The DSP <-> HMI device serial protocol: messages, frame encoding and decoding, CRC (docs/hmi-protocol.md).

Wire frame: 0x00, stuff(body), 0x00. body = version, type, seq, length, payload, crc16 (little-endian), the
CRC-16/CCITT-FALSE of version .. payload. Stuffing replaces 0x00 by 0x7D 0x20 and 0x7D by 0x7D 0x5D, so
0x00 appears only as a delimiter. Everything multi-byte is little-endian.

Byte stuffing, not COBS: a bit flip in a COBS code byte moves the implied zeros and corrupts many bytes,
which only the CRC then catches (with probability 1 - 2^-16). With stuffing, the length byte, the strict
escape rule and MAX_PAYLOAD < 0x20 every single-bit error is caught deterministically (see the doc).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from enum import Enum, IntEnum, IntFlag
from typing import Any, ClassVar

from golden.formats import TABLE
from golden.hmi.alarms import Flash, Profile, Tone, VoicePrompt, WarningLevel, alarm_for

VERSION = 1
DELIM = 0x00
ESC = 0x7D
ESC_XOR = 0x20
HEADER_LEN = 4  # version, type, seq, length
CRC_LEN = 2
# below 0x20 so that no legal length byte equals an escaped value (0x20, 0x5D): part of the single-bit proof
MAX_PAYLOAD = 31
MIN_BODY = HEADER_LEN + CRC_LEN
MAX_BODY = HEADER_LEN + MAX_PAYLOAD + CRC_LEN
MAX_STUFFED = 2 * MAX_BODY
MAX_WIRE = MAX_STUFFED + 2

# timing (milliseconds), normative for both ends; the values the DSP firmware shares come from the formats table
HEARTBEAT_PERIOD_MS = TABLE.const("HMI_HEARTBEAT_PERIOD_MS")  # both ends send a HEARTBEAT this often
# device: bytes arrive but no valid frame for this long -> fault display. Not 300: at 1e-3 bit errors a heartbeat
# is lost with p ~ 0.13, three in a row (300 ms with no alert on) in a few % of 3 s runs; ten in a row: p ~ 1e-9. A dead
# line (the disconnect) is seen by LINE_SILENCE_MS.
LINK_TIMEOUT_MS = 1000
# device: no byte at all for this long -> link lost (a disconnect, seen sooner than LINK_TIMEOUT_MS)
LINE_SILENCE_MS = TABLE.const("HMI_LINE_SILENCE_MS")
STARTUP_TIMEOUT_MS = 2000  # device: no valid frame at all this long after power-up -> fault display
# DSP: repeat the current ALERT_STATE this often while level != NONE (a change lost to a line error arrives with
# the next repeat)
ALERT_REPEAT_MS = TABLE.const("HMI_ALERT_REPEAT_MS")
# DSP stream (no ACKs read): every ALERT_STATE change, FAULT and CONFIG goes out this many times back to back,
# same seq and bytes, as reliable as the ACK + MAX_RETRIES of transport.py
ALERT_COPIES = TABLE.const("HMI_ALERT_COPIES")
ALERT_HOLD_MS = 1000  # device: an active alert with no ALERT_STATE for this long is dropped (stale)
ACK_TIMEOUT_MS = 50  # DSP: a reliable frame not ACKed within this is retransmitted
MAX_RETRIES = 3  # retransmissions after the first attempt; then the send has failed


class MsgType(IntEnum):
    # starting at 0x11: no type equals VERSION, 0x00 or ESC, or differs from ESC in one bit (single-bit proof)
    ALERT_STATE = 0x11
    HEARTBEAT = 0x12
    FAULT = 0x13
    ACK = 0x14
    CONFIG = 0x15


RELIABLE_TYPES = frozenset({MsgType.ALERT_STATE, MsgType.FAULT, MsgType.CONFIG})  # ACKed, retransmitted


class AckResult(IntEnum):
    OK = 0
    BAD_CRC = 1  # the only result worth a retransmission
    UNKNOWN_TYPE = 2
    BAD_LENGTH = 3
    BAD_VALUE = 4
    BAD_VERSION = 5


class FaultCode(IntEnum):
    NO_CAMERA_FRAMES = 1
    FROZEN_FRAMES = 2  # identical frames: a stuck sensor or pipeline
    IMPLAUSIBLE_MEASUREMENT = 3
    LINK_ERROR = 4  # the DSP saw no device heartbeat or ACK
    CAMERA_BLOCKED = 5
    INTERNAL = 6  # watchdog, self-test
    VIDEO_ERROR = 7  # malformed video: the locator aborts the frames (line packets of wrong lengths)


class DspStatus(IntFlag):
    """HEARTBEAT status bits sent by the DSP."""

    CAMERA_OK = 0x01
    TARGET_TRACKED = 0x02
    FAULT_ACTIVE = 0x04
    ALERT_ACTIVE = 0x08


class DeviceStatus(IntFlag):
    """HEARTBEAT status bits sent by the HMI device."""

    FAULT_DISPLAY = 0x01
    ALERT_ACTIVE = 0x02
    LINK_LOST_SEEN = 0x04  # sticky: a link timeout happened since power-up
    AUDIO_OK = 0x08


STATUS_MASK = 0x000F


class ErrorKind(Enum):
    FRAMING = "framing"  # an escape not followed by 0x20 or 0x5D, or a frame not delimited as encode() makes it
    TOO_SHORT = "too_short"  # fewer than 6 bytes after unstuffing: no header and CRC
    TOO_LONG = "too_long"  # more stuffed bytes than any legal frame can have (stream decoder only)
    BAD_CRC = "bad_crc"
    BAD_VERSION = "bad_version"
    BAD_LENGTH = "bad_length"  # length byte > MAX_PAYLOAD, != bytes present, or wrong for the type
    UNKNOWN_TYPE = "unknown_type"
    BAD_VALUE = "bad_value"  # a field out of range, a reserved bit set, a value present without its flag


_ACK_FOR_ERROR = {
    ErrorKind.BAD_CRC: AckResult.BAD_CRC,
    ErrorKind.BAD_VERSION: AckResult.BAD_VERSION,
    ErrorKind.BAD_LENGTH: AckResult.BAD_LENGTH,
    ErrorKind.UNKNOWN_TYPE: AckResult.UNKNOWN_TYPE,
    ErrorKind.BAD_VALUE: AckResult.BAD_VALUE,
}


class FrameError(ValueError):
    """A rejected frame. seq and type_byte are the received bytes (untrustworthy after BAD_CRC), set when
    the unstuffed frame had at least a header and a CRC; ack_result is what the device answers (None: no
    answer, nothing identifies the frame)."""

    def __init__(self, kind: ErrorKind, detail: str, seq: int | None = None, type_byte: int | None = None):
        super().__init__(f"{kind.value}: {detail}")
        self.kind = kind
        self.detail = detail
        self.seq = seq
        self.type_byte = type_byte

    @property
    def ack_result(self) -> AckResult | None:
        return _ACK_FOR_ERROR.get(self.kind) if self.seq is not None else None


# ---------------------------------------------------------------------------------------------------- CRC

def _crc_table() -> tuple[int, ...]:
    table = []
    for b in range(256):
        c = b << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) if c & 0x8000 else (c << 1)
        table.append(c & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _crc_table()


def crc16_ccitt_false(data: bytes, crc: int = 0xFFFF) -> int:
    """CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor."""
    for b in data:
        crc = ((crc << 8) & 0xFFFF) ^ _CRC_TABLE[((crc >> 8) ^ b) & 0xFF]
    return crc


# -------------------------------------------------------------------------------------------- validation

def _int(name: str, v: Any, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise ValueError(f"{name} must be an integer, got {v!r}")
    if not lo <= v <= hi:
        raise ValueError(f"{name}={v} outside {lo}..{hi}")
    return int(v)


def _opt_int(name: str, v: Any, lo: int, hi: int) -> int | None:
    return None if v is None else _int(name, v, lo, hi)


def _enum(name: str, cls: type[IntEnum], v: Any) -> Any:
    if isinstance(v, bool) or not isinstance(v, int):
        raise ValueError(f"{name} must be a {cls.__name__}, got {v!r}")
    try:
        return cls(v)
    except ValueError:
        raise ValueError(f"{name}={v} is not a {cls.__name__}") from None


def _set(obj: object, name: str, value: Any) -> None:
    object.__setattr__(obj, name, value)


def to_fixed(value: float | None, scale: float, lo: int, hi: int) -> int | None:
    """SI value -> fixed-point integer, or None (validity flag clear) when absent, not finite or outside
    lo..hi after rounding. Rounding: value * scale in double precision, then to nearest, ties to even
    (C: nearbyint() in the default rounding mode)."""
    if value is None or not math.isfinite(value):
        return None
    r = round(value * scale)
    return r if lo <= r <= hi else None


# ------------------------------------------------------------------------------------------------ messages

_ALERT_FMT = struct.Struct("<BBHHhHBBBB")
_ALERT_TTC, _ALERT_RANGE, _ALERT_SPEED, _ALERT_TRACK = 0x01, 0x02, 0x04, 0x08
_FLAG_REPEAT_PROMPT, _FLAG_SILENT = 0x01, 0x02


@dataclass(frozen=True)
class AlertState:
    """DSP -> device: the warning to show now. A measurement is None when not valid (its flag clear)."""

    TYPE: ClassVar[MsgType] = MsgType.ALERT_STATE
    level: WarningLevel
    ttc_ms: int | None = None  # time to collision, ms, 0..65535
    range_cm: int | None = None  # range to the lead's plate, cm, 0..65535
    closing_speed_cms: int | None = None  # cm/s, -32768..32767, > 0 closing
    track_id: int | None = None  # 0..65535
    voice: VoicePrompt = VoicePrompt.NONE
    flash: Flash = Flash.OFF
    tone: Tone = Tone.OFF
    repeat_prompt: bool = False  # play the voice prompt again although it did not change
    silent: bool = False  # visual only: mute voice and tone (e.g. the driver already brakes)

    def __post_init__(self) -> None:
        _set(self, "level", _enum("level", WarningLevel, self.level))
        _set(self, "ttc_ms", _opt_int("ttc_ms", self.ttc_ms, 0, 0xFFFF))
        _set(self, "range_cm", _opt_int("range_cm", self.range_cm, 0, 0xFFFF))
        _set(self, "closing_speed_cms", _opt_int("closing_speed_cms", self.closing_speed_cms, -0x8000, 0x7FFF))
        _set(self, "track_id", _opt_int("track_id", self.track_id, 0, 0xFFFF))
        _set(self, "voice", _enum("voice", VoicePrompt, self.voice))
        _set(self, "flash", _enum("flash", Flash, self.flash))
        _set(self, "tone", _enum("tone", Tone, self.tone))
        for name in ("repeat_prompt", "silent"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"{name} must be a bool")
        if self.level == WarningLevel.NONE and (self.voice or self.flash or self.tone or self.repeat_prompt):
            raise ValueError("level NONE must have voice, flash and tone 0 and no repeat_prompt")

    @classmethod
    def from_si(cls, level: WarningLevel | int, profile: Profile | int, *, ttc_s: float | None = None,
                range_m: float | None = None, closing_speed_mps: float | None = None,
                track_id: int | None = None, repeat_prompt: bool = False, silent: bool = False) -> AlertState:
        """The alert the DSP sends for a level under a profile (ids from alarms.ALARMS), SI measurements
        converted by to_fixed (out of range -> not valid)."""
        a = alarm_for(profile, level)
        return cls(WarningLevel(level), to_fixed(ttc_s, 1000.0, 0, 0xFFFF), to_fixed(range_m, 100.0, 0, 0xFFFF),
                   to_fixed(closing_speed_mps, 100.0, -0x8000, 0x7FFF), track_id, a.voice, a.flash, a.tone,
                   repeat_prompt, silent)

    def state_key(self) -> tuple[Any, ...]:
        """The fields whose change the DSP sends at once (measurements alone ride on the repeats)."""
        return (self.level, self.voice, self.flash, self.tone, self.repeat_prompt, self.silent)

    def _pack(self) -> bytes:
        valid = ((_ALERT_TTC if self.ttc_ms is not None else 0) | (_ALERT_RANGE if self.range_cm is not None else 0)
                 | (_ALERT_SPEED if self.closing_speed_cms is not None else 0)
                 | (_ALERT_TRACK if self.track_id is not None else 0))
        flags = (_FLAG_REPEAT_PROMPT if self.repeat_prompt else 0) | (_FLAG_SILENT if self.silent else 0)
        return _ALERT_FMT.pack(self.level, valid, self.ttc_ms or 0, self.range_cm or 0, self.closing_speed_cms or 0,
                               self.track_id or 0, self.voice, self.flash, self.tone, flags)

    @classmethod
    def _unpack(cls, p: bytes) -> AlertState:
        level, valid, ttc, rng, spd, trk, voice, flash, tone, flags = _ALERT_FMT.unpack(p)
        if valid & ~0x0F or flags & ~0x03:
            raise ValueError("reserved bit set in the valid or flags byte")
        # one encoding per message: a value without its validity flag must be 0
        fields = []
        for bit, v, name in ((_ALERT_TTC, ttc, "ttc"), (_ALERT_RANGE, rng, "range"),
                             (_ALERT_SPEED, spd, "closing speed"), (_ALERT_TRACK, trk, "track id")):
            if not valid & bit and v != 0:
                raise ValueError(f"{name} is not flagged valid but is {v}, not 0")
            fields.append(v if valid & bit else None)
        return cls(level, *fields, voice=voice, flash=flash, tone=tone,
                   repeat_prompt=bool(flags & _FLAG_REPEAT_PROMPT), silent=bool(flags & _FLAG_SILENT))


_HB_FMT = struct.Struct("<IH")


@dataclass(frozen=True)
class Heartbeat:
    """Both directions, every HEARTBEAT_PERIOD_MS; never ACKed. status: DspStatus or DeviceStatus bits."""

    TYPE: ClassVar[MsgType] = MsgType.HEARTBEAT
    uptime_ms: int  # sender's uptime modulo 2^32
    status: int = 0

    def __post_init__(self) -> None:
        _int("uptime_ms", self.uptime_ms, 0, 0xFFFFFFFF)
        _set(self, "status", _int("status", self.status, 0, 0xFFFF))
        if self.status & ~STATUS_MASK:
            raise ValueError(f"status 0x{self.status:04x} has reserved bits set (defined: 0x{STATUS_MASK:04x})")

    def _pack(self) -> bytes:
        return _HB_FMT.pack(self.uptime_ms, self.status)

    @classmethod
    def _unpack(cls, p: bytes) -> Heartbeat:
        return cls(*_HB_FMT.unpack(p))


_FAULT_FMT = struct.Struct("<BBH")


@dataclass(frozen=True)
class Fault:
    """DSP -> device: a fault became active or was cleared."""

    TYPE: ClassVar[MsgType] = MsgType.FAULT
    code: FaultCode
    active: bool
    detail: int = 0  # code-specific, e.g. ms since the last camera frame; 0 when unused

    def __post_init__(self) -> None:
        _set(self, "code", _enum("code", FaultCode, self.code))
        if not isinstance(self.active, bool):
            raise ValueError("active must be a bool")
        _int("detail", self.detail, 0, 0xFFFF)

    def _pack(self) -> bytes:
        return _FAULT_FMT.pack(self.code, int(self.active), self.detail)

    @classmethod
    def _unpack(cls, p: bytes) -> Fault:
        code, active, detail = _FAULT_FMT.unpack(p)
        if active > 1:
            raise ValueError(f"active byte must be 0 or 1, got {active}")
        return cls(code, bool(active), detail)


_ACK_FMT = struct.Struct("<BBB")


@dataclass(frozen=True)
class Ack:
    """Device -> DSP: answer to a reliable frame (OK) or to a rejected one (the error; a NAK)."""

    TYPE: ClassVar[MsgType] = MsgType.ACK
    acked_seq: int
    acked_type: int  # the type byte as received (any value: a NAK may answer an unknown type)
    result: AckResult = AckResult.OK

    def __post_init__(self) -> None:
        _int("acked_seq", self.acked_seq, 0, 0xFF)
        _int("acked_type", self.acked_type, 0, 0xFF)
        _set(self, "result", _enum("result", AckResult, self.result))

    def _pack(self) -> bytes:
        return _ACK_FMT.pack(self.acked_seq, self.acked_type, self.result)

    @classmethod
    def _unpack(cls, p: bytes) -> Ack:
        return cls(*_ACK_FMT.unpack(p))


_CONFIG_FMT = struct.Struct("<BBBB")
_CFG_VOICE_ENABLED = 0x01


@dataclass(frozen=True)
class Config:
    """DSP -> device: alarm profile and output levels. Volume and brightness cannot be 0: a warning must not
    be switched off over the link."""

    TYPE: ClassVar[MsgType] = MsgType.CONFIG
    profile: Profile
    volume_pct: int = 80  # 1..100
    brightness_pct: int = 100  # 1..100
    voice_enabled: bool = True

    def __post_init__(self) -> None:
        _set(self, "profile", _enum("profile", Profile, self.profile))
        _int("volume_pct", self.volume_pct, 1, 100)
        _int("brightness_pct", self.brightness_pct, 1, 100)
        if not isinstance(self.voice_enabled, bool):
            raise ValueError("voice_enabled must be a bool")

    def _pack(self) -> bytes:
        return _CONFIG_FMT.pack(self.profile, self.volume_pct, self.brightness_pct,
                                _CFG_VOICE_ENABLED if self.voice_enabled else 0)

    @classmethod
    def _unpack(cls, p: bytes) -> Config:
        profile, vol, bright, flags = _CONFIG_FMT.unpack(p)
        if flags & ~_CFG_VOICE_ENABLED:
            raise ValueError("reserved bit set in the config flags byte")
        return cls(profile, vol, bright, bool(flags & _CFG_VOICE_ENABLED))


Message = AlertState | Heartbeat | Fault | Ack | Config

MESSAGE_CLASSES: dict[MsgType, Any] = {c.TYPE: c for c in (AlertState, Heartbeat, Fault, Ack, Config)}
PAYLOAD_LEN = {MsgType.ALERT_STATE: _ALERT_FMT.size, MsgType.HEARTBEAT: _HB_FMT.size,
               MsgType.FAULT: _FAULT_FMT.size, MsgType.ACK: _ACK_FMT.size, MsgType.CONFIG: _CONFIG_FMT.size}
assert max(PAYLOAD_LEN.values()) <= MAX_PAYLOAD


@dataclass(frozen=True)
class Frame:
    """A decoded frame: the sender's sequence number and the message."""

    seq: int
    msg: Message

    @property
    def type(self) -> MsgType:
        return self.msg.TYPE


# ------------------------------------------------------------------------------------------- framing

def stuff(body: bytes) -> bytes:
    out = bytearray()
    for b in body:
        if b == DELIM or b == ESC:
            out += bytes((ESC, b ^ ESC_XOR))
        else:
            out.append(b)
    return bytes(out)


def unstuff(data: bytes) -> bytes:
    """Inverse of stuff; strict: an escape must be followed by 0x20 or 0x5D, a 0x00 must not occur."""
    out = bytearray()
    it = iter(data)
    for b in it:
        if b == DELIM:
            raise FrameError(ErrorKind.FRAMING, "0x00 inside a frame")
        if b == ESC:
            nxt = next(it, None)
            if nxt not in (DELIM ^ ESC_XOR, ESC ^ ESC_XOR):
                raise FrameError(ErrorKind.FRAMING, "escape 0x7D not followed by 0x20 or 0x5D")
            out.append(nxt ^ ESC_XOR)
        else:
            out.append(b)
    return bytes(out)


def encode_body(msg: Message, seq: int) -> bytes:
    """The unstuffed body: version, type, seq, length, payload, CRC (low byte first)."""
    _int("seq", seq, 0, 0xFF)
    if type(msg) not in MESSAGE_CLASSES.values():
        raise TypeError(f"not a protocol message: {type(msg).__name__}")
    payload = msg._pack()
    head = bytes((VERSION, msg.TYPE, seq, len(payload))) + payload
    return head + struct.pack("<H", crc16_ccitt_false(head))


def encode(msg: Message, seq: int) -> bytes:
    """One complete wire frame: 0x00, stuffed body, 0x00."""
    return bytes((DELIM,)) + stuff(encode_body(msg, seq)) + bytes((DELIM,))


def decode_body(body: bytes) -> Frame:
    """Check and parse an unstuffed body; raises FrameError naming the first check that fails."""
    if len(body) < MIN_BODY:
        raise FrameError(ErrorKind.TOO_SHORT, f"{len(body)} bytes, a frame has at least {MIN_BODY}")
    version, type_byte, seq, length = body[0], body[1], body[2], body[3]

    def fail(kind: ErrorKind, detail: str) -> FrameError:
        return FrameError(kind, detail, seq, type_byte)

    want = struct.unpack_from("<H", body, len(body) - CRC_LEN)[0]
    got = crc16_ccitt_false(body[:-CRC_LEN])
    if got != want:
        raise fail(ErrorKind.BAD_CRC, f"CRC 0x{got:04x}, frame says 0x{want:04x}")
    if version != VERSION:
        raise fail(ErrorKind.BAD_VERSION, f"version {version}, this is version {VERSION}")
    present = len(body) - MIN_BODY
    if length > MAX_PAYLOAD or length != present:
        raise fail(ErrorKind.BAD_LENGTH, f"length byte {length}, {present} payload bytes present")
    try:
        mtype = MsgType(type_byte)
    except ValueError:
        raise fail(ErrorKind.UNKNOWN_TYPE, f"type 0x{type_byte:02x}") from None
    if length != PAYLOAD_LEN[mtype]:
        raise fail(ErrorKind.BAD_LENGTH, f"{mtype.name} has {PAYLOAD_LEN[mtype]} payload bytes, frame has {length}")
    try:
        msg = MESSAGE_CLASSES[mtype]._unpack(body[HEADER_LEN:HEADER_LEN + length])
    except ValueError as e:
        raise fail(ErrorKind.BAD_VALUE, f"{mtype.name}: {e}") from None
    return Frame(seq, msg)


def decode_content(content: bytes) -> Frame:
    """Decode the bytes between two delimiters."""
    return decode_body(unstuff(content))


def decode_frame(frame: bytes) -> Frame:
    """Decode one complete wire frame as encode() makes it (0x00, stuffed body, 0x00); raises FrameError."""
    if len(frame) < 2 or frame[0] != DELIM or frame[-1] != DELIM:
        raise FrameError(ErrorKind.FRAMING, "a frame starts and ends with 0x00")
    if len(frame) - 2 > MAX_STUFFED:
        raise FrameError(ErrorKind.TOO_LONG, f"{len(frame) - 2} stuffed bytes, at most {MAX_STUFFED}")
    return decode_content(frame[1:-1])

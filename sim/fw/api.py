"""ctypes mirrors of the firmware's public structs and signatures (firmware/include/pfcw_{hmi,link,app}.h).
The app's configuration goes in as bytes (golden/fixed/app_q.py AppConfig.to_bytes), its size checked.

`hmi(lib)`, `link(lib)`, `app(lib)` declare argtypes/restype on a loaded libpfcw (host or host-san build) and
return it, so tests and the fuzz harness drive the C the same way. Array sizes come from the formats table.
"""

from __future__ import annotations

import ctypes as C

from golden.formats import TABLE

U8, U16, U32, U64, I32 = C.c_uint8, C.c_uint16, C.c_uint32, C.c_uint64, C.c_int32
P = C.POINTER


class HmiWarn(C.Structure):
    _fields_ = [("level", U8), ("reason", U8), ("ttc_valid", U8), ("range_valid", U8), ("ttc_ms", U32),
                ("range_cm", U32), ("closing_cms", I32), ("track_id", U16)]


class HmiOut(C.Structure):
    _fields_ = [("buf", U8 * TABLE.const("HMI_OUT_BYTES")), ("len", U32), ("frames", U32), ("dropped", U32)]

    def take(self) -> bytes:
        """The bytes so far; clears the buffer."""
        data = bytes(self.buf[:self.len])
        self.len = self.frames = self.dropped = 0
        return data


class HmiStream(C.Structure):
    _fields_ = [("profile", U8), ("seq", U8), ("started", U8), ("have_alert", U8), ("repeat_armed", U8),
                ("fault", U8), ("status", U16), ("t_ms", U64), ("hb_k", U64), ("next_repeat_ms", U64),
                ("alert", U8 * TABLE.message("hmi_alert_state").bytes), ("frames_sent", U32),
                ("frames_dropped", U32)]


def _declare(lib: C.CDLL, sig: dict[str, tuple[list[object], object]]) -> C.CDLL:
    for name, (args, res) in sig.items():
        fn = getattr(lib, name)
        fn.argtypes, fn.restype = args, res
    return lib


def hmi(lib: C.CDLL) -> C.CDLL:
    return _declare(lib, {
        "pfcw_hmi_crc16": ([C.c_char_p, U32, U16], U16),
        "pfcw_hmi_put_frame": ([P(HmiOut), U8, U8, C.c_char_p, U32], C.c_int),
        "pfcw_hmi_pack_alert": ([P(U8), U8, U8, P(HmiWarn)], None),
        "pfcw_hmi_out_clear": ([P(HmiOut)], None),
        "pfcw_hmi_stream_init": ([P(HmiStream), U8], C.c_int),
        "pfcw_hmi_stream_timers": ([P(HmiStream), U64, P(HmiOut)], C.c_int),
        "pfcw_hmi_stream_update": ([P(HmiStream), U64, P(HmiWarn), P(HmiOut)], C.c_int),
    })


_MAX_BODY = TABLE.message("link_header").bytes + TABLE.const("LINK_MAX_PAYLOAD") + TABLE.const("LINK_CRC_BYTES")
_N_LINK_STATUS = max(v.value for v in TABLE.enum("link_status").values) + 1
_N_STREAM_STATUS = max(c.value for c in TABLE.stream_status) + 1


class LinkCounters(C.Structure):
    _fields_ = [("bytes_in", U32), ("unsynced_bytes", U32), ("idle", U32), ("frames_ok", U32), ("errors", U32),
                ("by_status", U32 * _N_LINK_STATUS), ("by_stream", U32 * _N_STREAM_STATUS), ("seq_gaps", U32)]

    def as_dict(self) -> dict[str, object]:
        return {n: (list(getattr(self, n)) if n.startswith("by_") else getattr(self, n)) for n, _ in self._fields_}


class LinkMsg(C.Structure):
    _fields_ = [("type", U8), ("seq", U8), ("length", U16), ("payload", P(U8)), ("stream_status", C.c_int)]


class LinkRx(C.Structure):
    _fields_ = [("buf", U8 * _MAX_BODY), ("len", U32), ("synced", U8), ("esc", U8), ("framing", U8),
                ("overflow", U8), ("have_seq", U8), ("next_seq", U8), ("msg", LinkMsg), ("count", LinkCounters)]

    def payload(self) -> bytes:
        return C.string_at(self.msg.payload, self.msg.length) if self.msg.payload else b""


def link(lib: C.CDLL) -> C.CDLL:
    U32P = P(U32)
    return _declare(lib, {
        "pfcw_link_crc32": ([C.c_char_p, U32, U32], U32),
        "pfcw_link_rx_init": ([P(LinkRx)], None),
        "pfcw_link_feed": ([P(LinkRx), U8], C.c_int),
        "pfcw_link_feed_n": ([P(LinkRx), C.c_char_p, U32, U32P], C.c_int),
        "pfcw_link_decode_body": ([C.c_char_p, U32, P(LinkMsg)], C.c_int),
        "pfcw_link_records_check": ([C.c_char_p, U32], C.c_int),
        "pfcw_link_put_frame": ([P(U8), U32, U8, U8, C.c_char_p, U32, U32P], C.c_int),
        "pfcw_link_roi_rect": ([U32, U32, U32, U32, U32, U32, U32P, U32P, U32P, U32P], C.c_int),
    })


def c_feed_all(lib: C.CDLL, rx: LinkRx, data: bytes) -> list[tuple[int, int, int, bytes, int]]:
    """Feed data through pfcw_link_feed_n: every non-PENDING status as (status, type, seq, payload, stream)."""
    out, pos, used = [], 0, U32(0)
    pending = TABLE.enum("link_status").value("pending")
    while pos < len(data):
        chunk = data[pos:]
        st = lib.pfcw_link_feed_n(C.byref(rx), chunk, len(chunk), C.byref(used))
        pos += used.value
        if st != pending:
            out.append((st, rx.msg.type, rx.msg.seq, rx.payload(), rx.msg.stream_status))
    return out


class AppCounters(C.Structure):
    _fields_ = [(n, U32) for n in ("frames", "records_ok", "records_bad", "frames_unterminated", "number_mismatch",
                                   "rois_ok", "rois_rejected", "rois_dropped", "rois_missing", "own_motion",
                                   "no_warn", "time_jumps", "watchdog_trips", "hmi_dropped", "tx_dropped",
                                   "corners_ok", "poses_ok", "meas_dropped", "stage_failures", "classify_ok", "plates",
                                   "ticks", "video_bad", "link_bad", "fault_trips")]

    def as_dict(self) -> dict[str, int]:
        return {n: getattr(self, n) for n, _ in self._fields_}


def app(lib: C.CDLL) -> C.CDLL:
    V = C.c_void_p
    return _declare(lib, {
        "pfcw_app_size": ([], U32),
        "pfcw_app_selftest": ([V], U16),
        "pfcw_app_init": ([V, U8, V], None),
        "pfcw_app_rx": ([V, C.c_char_p, U32, U32, P(U32)], C.c_int),
        "pfcw_app_tick": ([V, U32], C.c_int),
        "pfcw_app_hmi_drain": ([V, P(U8), U32], U32),
        "pfcw_app_tx_drain": ([V, P(U8), U32], U32),
        "pfcw_app_get_counters": ([V, P(AppCounters), P(LinkCounters)], None),
        "pfcw_app_configure": ([V, C.c_char_p], C.c_int),
        "pfcw_app_config_size": ([], U32),
        "pfcw_app_get_pipeline": ([V, C.c_char_p, C.c_char_p], U32),
    })


class CApp:
    """A pfcw_app_t in a ctypes buffer, driven like golden/fixed/app_q.py's App."""

    def __init__(self, lib: C.CDLL, profile: int = 0) -> None:
        self.lib = app(lib)
        self.mem = (C.c_uint64 * ((lib.pfcw_app_size() + 7) // 8))()
        self.p = C.cast(self.mem, C.c_void_p)
        self.lib.pfcw_app_init(self.p, profile, None)
        self._buf = (U8 * 65536)()

    def rx(self, data: bytes, now_ms: int, start: int = 0) -> tuple[int, int]:
        used = U32(0)
        chunk = data[start:]
        ev = self.lib.pfcw_app_rx(self.p, chunk, len(chunk), now_ms & 0xFFFFFFFF, C.byref(used))
        return ev, used.value

    def tick(self, now_ms: int) -> int:
        return int(self.lib.pfcw_app_tick(self.p, now_ms & 0xFFFFFFFF))

    def hmi_drain(self) -> bytes:
        n = self.lib.pfcw_app_hmi_drain(self.p, self._buf, len(self._buf))
        return bytes(self._buf[:n])

    def tx_drain(self) -> bytes:
        n = self.lib.pfcw_app_tx_drain(self.p, self._buf, len(self._buf))
        return bytes(self._buf[:n])

    def configure(self, config: bytes) -> int:
        """pfcw_app_configure with a pfcw_app_config_t's bytes (golden/fixed/app_q.py AppConfig.to_bytes)."""
        if len(config) != self.lib.pfcw_app_config_size():
            raise ValueError(f"config is {len(config)} bytes, pfcw_app_config_t {self.lib.pfcw_app_config_size()}")
        return int(self.lib.pfcw_app_configure(self.p, config))

    def pipeline(self) -> tuple[bytes, list[bytes]]:
        """The last warn stage output (warn_output bytes) and the live tracks (track_state bytes each)."""
        wb = C.create_string_buffer(TABLE.message("warn_output").bytes)
        n_max, sb = TABLE.const("TRACK_MAX_TRACKS"), TABLE.message("track_state").bytes
        tb = C.create_string_buffer(n_max * sb)
        n = self.lib.pfcw_app_get_pipeline(self.p, wb, tb)
        return wb.raw, [tb.raw[i * sb:(i + 1) * sb] for i in range(n)]

    def counters(self) -> tuple[dict[str, int], dict[str, object]]:
        a, lc = AppCounters(), LinkCounters()
        self.lib.pfcw_app_get_counters(self.p, C.byref(a), C.byref(lc))
        return a.as_dict(), lc.as_dict()

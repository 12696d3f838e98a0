"""The DSP's per-frame main loop, the bit-true twin of firmware/src/app.c (same names without pfcw_app_).

Link bytes in (golden/fixed/link_q.py) -> messages -> the pipeline at each FRAME_END, one call per stage:
records (integrated), rank, corners, pose, track, ttc (not integrated: nothing computed; ROIs are checked and
counted), warn (not integrated: the host's WARN_INJECT for the frame, else level NONE), hmi (integrated:
golden/fixed/hmi_q.py). HMI time is ms since the first frame, never decreasing; FRAME_END time drives it.
A watchdog, armed by the first frame, raises FAULT NO_CAMERA_FRAMES when no FRAME_END came for APP_WATCHDOG_MS
of local time, keeps the heartbeats going on the local clock, and clears with the next frame. Replies to the
host (READY at start, FRAME_ACK per frame) are link frames; cycles are 0 here (the host build has no counter).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from golden.fixed import hmi_q as H
from golden.fixed import link_q as L
from golden.formats import TABLE

EVENT_NONE, EVENT_FRAME, EVENT_STOP = 0, 1, 2
_F = TABLE.enum("app_frame")
F_OK, F_NO_RECORDS, F_NUMBER_MISMATCH = _F.value("ok"), _F.value("no_records"), _F.value("number_mismatch")
F_ROI_REJECTED, F_TIME_JUMP = _F.value("roi_rejected"), _F.value("time_jump")
F_NO_WARN, F_HMI_OVERFLOW = _F.value("no_warn"), _F.value("hmi_overflow")
F_WATCHDOG_RECOVERED = _F.value("watchdog_recovered")
_ST = TABLE.enum("app_selftest")
WATCHDOG_MS = TABLE.const("APP_WATCHDOG_MS")
MAX_FRAME_STEP_MS = TABLE.const("APP_MAX_FRAME_STEP_MS")
MAX_ROIS = TABLE.const("LINK_MAX_ROIS")
# the C sizes its TX buffer for APP_TX_FRAMES worst-case (fully escaped) FRAME_ACKs
TX_BYTES = TABLE.const("APP_TX_FRAMES") * (2 * (L.HEADER.bytes + L.FRAME_ACK.bytes + L.CRC_BYTES) + 2)
COUNTERS = ("frames", "records_ok", "records_bad", "frames_unterminated", "number_mismatch", "rois_ok",
            "rois_rejected", "rois_dropped", "rois_missing", "own_motion", "no_warn", "time_jumps",
            "watchdog_trips", "hmi_dropped", "tx_dropped")


@dataclass
class App:
    """pfcw_app_t (records kept as dicts of their fields)."""

    rx: L.LinkRx = field(default_factory=L.LinkRx)
    hmi: H.HmiStream = field(default_factory=H.HmiStream)
    hmi_out: H.HmiOut = field(default_factory=H.HmiOut)
    tx: bytearray = field(default_factory=bytearray)
    tx_seq: int = 0
    have_records: bool = False
    have_warn: bool = False
    rois_taken: int = 0
    frame_status: int = F_OK
    hdr: dict[str, int] = field(default_factory=dict)
    records: list[dict[str, int]] = field(default_factory=list)
    roi_seen: set[int] = field(default_factory=set)
    warn: dict[str, int] = field(default_factory=dict)
    have_own: bool = False
    own: dict[str, int] = field(default_factory=dict)
    have_frame: bool = False
    watchdog_fault: bool = False
    last_frame_raw_ms: int = 0
    last_frame_local: int = 0
    frame_t: int = 0
    hmi_t: int = 0
    selftest: int = 0
    stopped: bool = False
    count: dict[str, int] = field(default_factory=lambda: dict.fromkeys(COUNTERS, 0))


def selftest() -> int:
    """The C's known-answer tests hold by construction here (the twin uses the same functions golden checks)."""
    return _ST.value("ok")


def _reply(a: App, mtype: int, payload: bytes) -> None:
    w = L.put_frame(mtype, a.tx_seq, payload)
    if len(w) > TX_BYTES - len(a.tx):
        a.count["tx_dropped"] += 1
        return
    a.tx += w
    a.tx_seq = (a.tx_seq + 1) & 0xFF


def _reset_frame(a: App) -> None:
    a.have_records = a.have_warn = False
    a.rois_taken = 0
    a.frame_status = F_OK
    a.roi_seen = set()


def init(a: App, profile: int) -> None:
    a.__init__()  # type: ignore[misc]
    a.selftest = selftest()
    if H.stream_init(a.hmi, profile) != H.STATUS_OK:
        H.stream_init(a.hmi, H.PROFILE_PAPER)  # the paper profile, not silence
    _reset_frame(a)
    _reply(a, L.T_READY, L.pack(L.READY, fw_version=TABLE.const("APP_FW_VERSION"), table_version=TABLE.table_version,
                                 stages=TABLE.const("APP_STAGES_INTEGRATED"), selftest=a.selftest,
                                 max_payload=L.MAX_PAYLOAD))


def _stage_records(a: App, frame_number: int) -> None:
    if not a.have_records:
        a.frame_status |= F_NO_RECORDS
    elif a.hdr["frame_number"] != frame_number:
        a.frame_status |= F_NUMBER_MISMATCH
        a.count["number_mismatch"] += 1


def _stage_rank(a: App) -> None:
    """Not integrated: every record stays a candidate, in record order."""


def _stage_corners(a: App) -> None:
    """Not integrated: ROIs were checked on arrival; the records left without one are counted."""
    if a.have_records and a.hdr["record_count"] > a.rois_taken:
        a.count["rois_missing"] += a.hdr["record_count"] - a.rois_taken


def _stage_pose(a: App) -> None:
    """Not integrated."""


def _stage_track(a: App) -> None:
    """Not integrated."""


def _stage_ttc(a: App) -> None:
    """Not integrated."""


def _stage_warn(a: App) -> H.HmiWarn:
    """Not integrated: the host's WARN_INJECT for this frame, else level NONE without a track."""
    if not a.have_warn:
        a.frame_status |= F_NO_WARN
        a.count["no_warn"] += 1
        return H.HmiWarn()
    w = a.warn
    return H.HmiWarn(w["level"], w["reason"], bool(w["valid"] & 1), bool(w["valid"] & 2), w["ttc_ms"],
                     w["range_cm"], w["closing_cms"], w["track_id"])


def _hmi_update(a: App, t: int, w: H.HmiWarn) -> None:
    before = a.hmi_out.dropped
    H.stream_update(a.hmi, t, w, a.hmi_out)
    if a.hmi_out.dropped != before:
        a.count["hmi_dropped"] += a.hmi_out.dropped - before
        a.frame_status |= F_HMI_OVERFLOW
    a.hmi_t = t


def _stage_hmi(a: App, time_ms: int, w: H.HmiWarn) -> None:
    if not a.have_frame:
        a.have_frame = True
        a.frame_t = 0
    else:
        d = (time_ms - a.last_frame_raw_ms) & 0xFFFFFFFF
        if d > MAX_FRAME_STEP_MS:  # behind, or a step the watchdog would have caught: a jump, not time passing
            a.frame_status |= F_TIME_JUMP
            a.count["time_jumps"] += 1
        else:
            a.frame_t += d
    a.last_frame_raw_ms = time_ms
    a.frame_t = max(a.frame_t, a.hmi_t)  # after a watchdog stall the HMI time line is ahead: it waits
    _hmi_update(a, a.frame_t, w)


def process_frame(a: App, frame_number: int, time_ms: int, now_ms: int) -> None:
    if a.watchdog_fault:
        a.watchdog_fault = False
        a.frame_status |= F_WATCHDOG_RECOVERED
    _stage_records(a, frame_number)
    _stage_rank(a)
    _stage_corners(a)
    _stage_pose(a)
    _stage_track(a)
    _stage_ttc(a)
    w = _stage_warn(a)
    _stage_hmi(a, time_ms, w)
    a.last_frame_local = now_ms & 0xFFFFFFFF
    a.count["frames"] += 1
    _reply(a, L.T_FRAME_ACK, L.pack(L.FRAME_ACK, frame_number=frame_number, cycles=0,
                                     rx_errors=a.rx.count.errors & 0xFFFFFFFF,
                                     hmi_frames=a.hmi_out.frames & 0xFFFF, status=a.frame_status))
    _reset_frame(a)


def _begin_frame(a: App) -> None:
    if a.have_records:
        a.count["frames_unterminated"] += 1
    _reset_frame(a)


def _on_records(a: App, p: bytes) -> None:
    _begin_frame(a)
    a.hdr = L.records_header(p)
    a.records = [L.records_record(p, i) for i in range(a.hdr["record_count"])]
    a.have_records = True
    a.count["records_ok"] += 1


def _on_roi(a: App, p: bytes) -> None:
    roi = L.read_roi(p)
    k = roi["candidate"]
    if (not a.have_records or roi["frame_number"] != a.hdr["frame_number"] or k >= a.hdr["record_count"]
            or k in a.roi_seen):
        a.count["rois_rejected"] += 1
        a.frame_status |= F_ROI_REJECTED
        return
    if a.rois_taken >= MAX_ROIS:
        a.count["rois_dropped"] += 1
        a.frame_status |= F_ROI_REJECTED
        return
    r = a.records[k]
    x1, y1 = roi["x0"] + roi["w"] - 1, roi["y0"] + roi["h"] - 1
    if (x1 >= a.hdr["width"] or y1 >= a.hdr["height"] or roi["x0"] > r["x0"] or roi["y0"] > r["y0"] or x1 < r["x1"]
            or y1 < r["y1"]):
        a.count["rois_rejected"] += 1
        a.frame_status |= F_ROI_REJECTED
        return
    a.roi_seen.add(k)
    a.rois_taken += 1
    a.count["rois_ok"] += 1


def _on_message(a: App, now_ms: int) -> int:
    m = a.rx.msg
    if m.type == L.T_RECORDS:
        _on_records(a, m.payload)
    elif m.type == L.T_ROI:
        _on_roi(a, m.payload)
    elif m.type == L.T_OWN_MOTION:
        a.own = L.read_own_motion(m.payload)
        a.have_own = True
        a.count["own_motion"] += 1
    elif m.type == L.T_WARN_INJECT:
        a.warn = L.read_warn_inject(m.payload)
        a.have_warn = True
    elif m.type == L.T_FRAME_END:
        fn, t = L.read_frame_end(m.payload)
        process_frame(a, fn, t, now_ms)
        return EVENT_FRAME
    elif m.type == L.T_STOP:
        a.stopped = True
        return EVENT_STOP
    return EVENT_NONE


def rx(a: App, data: bytes, now_ms: int, start: int = 0) -> tuple[int, int]:
    """(event, bytes consumed) from data[start:]."""
    if a.stopped:
        return EVENT_STOP, len(data) - start
    ev, i = EVENT_NONE, start
    while i < len(data) and ev == EVENT_NONE:
        st = L.feed(a.rx, data[i])
        i += 1
        if st == L.OK:
            ev = _on_message(a, now_ms)
        elif st == L.BAD_STREAM:
            _begin_frame(a)  # a rejected RECORDS still starts a frame: it has no candidates
            a.count["records_bad"] += 1
    return ev, i - start


def tick(a: App, now_ms: int) -> int:
    if not a.have_frame or a.stopped:
        return EVENT_NONE
    quiet = (now_ms - a.last_frame_local) & 0xFFFFFFFF
    if not a.watchdog_fault and quiet < WATCHDOG_MS:
        return EVENT_NONE
    t = max(a.frame_t + quiet, a.hmi_t)  # the HMI time line goes on at the local clock's pace
    before = len(a.hmi_out.buf)
    if not a.watchdog_fault:
        a.watchdog_fault = True
        a.count["watchdog_trips"] += 1
        _hmi_update(a, t, H.HmiWarn(level=H.LEVEL_FAULT, reason=TABLE.const("HMI_REASON_NO_FRAMES")))
    else:
        dropped = a.hmi_out.dropped
        H.stream_timers(a.hmi, t, a.hmi_out)
        a.count["hmi_dropped"] += a.hmi_out.dropped - dropped
        a.hmi_t = t
    return EVENT_FRAME if len(a.hmi_out.buf) != before else EVENT_NONE


def hmi_drain(a: App) -> bytes:
    data = bytes(a.hmi_out.buf)
    H.out_clear(a.hmi_out)
    return data


def tx_drain(a: App) -> bytes:
    data = bytes(a.tx)
    a.tx.clear()
    return data

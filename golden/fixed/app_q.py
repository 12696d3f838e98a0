"""The DSP's per-frame main loop, the bit-true twin of firmware/src/app.c (same names without pfcw_app_).

Link bytes in (golden/fixed/link_q.py) -> messages -> the pipeline. Each ROI's candidate is scored when it
arrives (rank_q.score, which fits the corners itself; its pixels live only in the link buffer), and the
candidates the plate decision accepts are classified then (classify_q, with use_classify). At each FRAME_END,
one call per stage: records, time, rank (rank_q.plates over the frame's candidates in record order: golden's
dsp_side selection, IoU merge and APP_MAX_PLATES), pose of the selected plates in rank's order (pose_q.ippe;
corners Q16 -> pose_px Q8 by a rounding shift; the classified type's size, or the config's plate and key),
track (track_q.update), ttc and warn (warn_q.select_threat,
ttc_q.for_track, warn_q.update; own motion from the last OWN_MOTION, camera health frame_received = 1,
frame_frozen = FRAME_END's signature equal to the previous frame's, plausible = 1), hmi (hmi_q). Before them the
frame's video status and the link's error counters give the app faults (VIDEO_ERROR, CAMERA_BLOCKED, LINK_ERROR:
APP_FAULT_FRAMES bad frames in a row raise one, APP_FAULT_CLEAR_FRAMES good ones clear it; while one is active its
FAULT replaces the warn stage's output, and flagged frames give no measurements). The local clock is the port's
until the first TICK, then the latest TICK's (docs/dsp-link.md "Clock"). The stages past
corners run only once configure() took an AppConfig (the link has no configuration message). WARN_INJECT is a
test mode: it replaces the warn stage's output for its frame. HMI time is ms since the first frame, never
decreasing; FRAME_END time drives it, and the tracker and the state machine run on it x 1000 us.
A watchdog, armed by the first frame, raises FAULT NO_CAMERA_FRAMES when no FRAME_END came for APP_WATCHDOG_MS
of local time, keeps the heartbeats going on the local clock, and clears with the next frame. Replies to the
host (READY at start, FRAME_ACK per frame) are link frames; cycles are 0 here (the host build has no counter).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field

import numpy as np

from golden.fixed import classify_q as KL
from golden.fixed import corners_q as CQ
from golden.fixed import hmi_q as H
from golden.fixed import link_q as L
from golden.fixed import pose_q as PQ
from golden.fixed import rank_q as RQ
from golden.fixed import track_q as KQ
from golden.fixed import ttc_q as TQ
from golden.fixed import warn_q as WQ
from golden.fixed.fxmath import FxFlags, rshift_round, sat32
from golden.formats import TABLE

EVENT_NONE, EVENT_FRAME, EVENT_STOP = 0, 1, 2
_F = TABLE.enum("app_frame")
F_OK, F_NO_RECORDS, F_NUMBER_MISMATCH = _F.value("ok"), _F.value("no_records"), _F.value("number_mismatch")
F_ROI_REJECTED, F_TIME_JUMP = _F.value("roi_rejected"), _F.value("time_jump")
F_NO_WARN, F_HMI_OVERFLOW = _F.value("no_warn"), _F.value("hmi_overflow")
F_WATCHDOG_RECOVERED = _F.value("watchdog_recovered")
F_NOT_CONFIGURED, F_STAGE_FAILED = _F.value("not_configured"), _F.value("stage_failed")
F_MEAS_DROPPED, F_INJECTED = _F.value("meas_dropped"), _F.value("injected")
F_VIDEO_BAD, F_LINK_BAD, F_FAULT = _F.value("video_bad"), _F.value("link_bad"), _F.value("fault")
_CS = TABLE.enum("app_config_status")
CFG_OK, CFG_NULL_ARG, CFG_BAD_CAMERA = _CS.value("ok"), _CS.value("null_arg"), _CS.value("bad_camera")
CFG_BAD_PLATE, CFG_BAD_TRACK, CFG_BAD_WARN = _CS.value("bad_plate"), _CS.value("bad_track"), _CS.value("bad_warn")
CFG_BAD_CLASSIFY = _CS.value("bad_classify")
MAX_MEAS = TABLE.const("TRACK_MAX_MEASUREMENTS")
STAGES = TABLE.const("APP_STAGES_INTEGRATED")
SH_POSE_PX = CQ.Q_POS - PQ.Q_PX  # corners_coord Q16 -> pose_px Q8
Q_UNITS = TABLE.q("ttc_time").frac_bits  # ttc_time, track_pos, track_speed: all Q16
assert Q_UNITS == TABLE.q("track_pos").frac_bits == TABLE.q("track_speed").frac_bits == 16
assert CQ.Q_POS == TABLE.q("track_px").frac_bits
SH_SPEED = WQ.Q - TABLE.q("LINK_SPEED").frac_bits
SH_YAW = WQ.YAW_Q - TABLE.q("LINK_YAW_RATE").frac_bits
SH_ACCEL = TABLE.q("warn_accel").frac_bits - TABLE.q("LINK_ACCEL").frac_bits
MAX_FOCAL_Q = PQ.MAX_FOCAL_PX << PQ.Q_CAM
MAX_PLATE_Q = PQ.MAX_PLATE_M << PQ.Q_PLATE
_ST = TABLE.enum("app_selftest")
WATCHDOG_MS = TABLE.const("APP_WATCHDOG_MS")
BLACK_LUMA = TABLE.const("APP_BLACK_LUMA")
FAULT_FRAMES = TABLE.const("APP_FAULT_FRAMES")
FAULT_CLEAR_FRAMES = TABLE.const("APP_FAULT_CLEAR_FRAMES")
R_VIDEO_ERROR = TABLE.const("HMI_REASON_VIDEO_ERROR")
R_CAMERA_BLOCKED = TABLE.const("HMI_REASON_CAMERA_BLOCKED")
R_LINK_ERROR = TABLE.const("HMI_REASON_LINK_ERROR")
MAX_FRAME_STEP_MS = TABLE.const("APP_MAX_FRAME_STEP_MS")
MAX_ROIS = TABLE.const("LINK_MAX_ROIS")
MAX_PLATES = TABLE.const("APP_MAX_PLATES")
# the C sizes its TX buffer for APP_TX_FRAMES worst-case (fully escaped) FRAME_ACKs
TX_BYTES = TABLE.const("APP_TX_FRAMES") * (2 * (L.HEADER.bytes + L.FRAME_ACK.bytes + L.CRC_BYTES) + 2)
COUNTERS = ("frames", "records_ok", "records_bad", "frames_unterminated", "number_mismatch", "rois_ok",
            "rois_rejected", "rois_dropped", "rois_missing", "own_motion", "no_warn", "time_jumps",
            "watchdog_trips", "hmi_dropped", "tx_dropped", "corners_ok", "poses_ok", "meas_dropped",
            "stage_failures", "classify_ok", "plates", "ticks", "video_bad", "link_bad", "fault_trips")


@dataclass
class AppConfig:
    """pfcw_app_config_t: camera (fx, fy, cx, cy) pose_cam Q16, plate (width, height) pose_plate Q24 and the
    plate key id of every measurement (used when use_classify is 0), the classify region (plates_region),
    use_classify, the tracker and the warning configurations."""

    cam: tuple[int, int, int, int]
    plate: tuple[int, int]
    plate_key: int
    region: int
    use_classify: int
    track: KQ.TrackConfigQ
    warn: WQ.WarnConfigQ

    def to_bytes(self) -> bytes:
        """The C struct's bytes (int32 fields, no padding: pfcw_app_config_size() says the size)."""
        return (struct.pack("<6iIiI", *self.cam, *self.plate, self.plate_key, self.region, self.use_classify)
                + self.track.to_bytes() + self.warn.to_bytes())

    @classmethod
    def from_golden(cls, camera: object, plate_size_m: tuple[float, float], plate_key: int = 0,
                    tracker: object | None = None, warn: object | None = None, *, use_classify: bool = True,
                    region: str = "generic") -> AppConfig:
        """From a golden Camera, a plate size (m) and golden TrackerConfig / WarnConfig (defaults if None)."""
        from golden.track import TrackerConfig
        from golden.warn import WarnConfig

        cam = camera
        q = TQ.to_q
        return cls((q(cam.fx, PQ.Q_CAM), q(cam.fy, PQ.Q_CAM), q(cam.cx, PQ.Q_CAM), q(cam.cy, PQ.Q_CAM)),  # type: ignore[attr-defined]
                   (q(plate_size_m[0], PQ.Q_PLATE), q(plate_size_m[1], PQ.Q_PLATE)), plate_key,
                   TABLE.enum("plates_region").value(region), int(use_classify),
                   KQ.TrackConfigQ.from_golden(tracker if tracker is not None else TrackerConfig(), cam),
                   WQ.WarnConfigQ.from_golden(warn if warn is not None else WarnConfig()))


@dataclass
class Cand:
    """pfcw_app_cand_t with its pfcw_rank_score_t: one ROI's candidate."""

    record: int
    score: RQ.ScoreQ
    plate: int = -1  # plates_key from classify, -1 = none

    @property
    def fit_ok(self) -> bool:
        """The score kept an OK corner fit."""
        return self.score.corners is not None and self.score.fitted == 1 and self.score.corners.status == CQ.OK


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
    have_tick: bool = False  # a TICK came: the local clock is tick_ms from now on
    tick_ms: int = 0
    have_sig: bool = False  # the previous frame's signature (frozen test)
    prev_sig: int = 0
    bad_cause: int = 0  # the app fault cause of the current run of bad frames (an HMI_REASON_*), 0: none
    bad_run: int = 0  # consecutive frames with bad_cause
    good_run: int = 0  # consecutive good frames while a fault is active
    fault: int = 0  # active app fault (HMI_REASON_*), 0: none
    link_mark: int = 0  # link errors + seq gaps at the previous FRAME_END
    frozen: bool = False  # this frame's signature repeats the previous frame's (the warn stage's health input)
    last_frame_raw_ms: int = 0
    last_frame_local: int = 0
    frame_t: int = 0
    hmi_t: int = 0
    selftest: int = 0
    stopped: bool = False
    count: dict[str, int] = field(default_factory=lambda: dict.fromkeys(COUNTERS, 0))
    cand: list[Cand] = field(default_factory=list)  # in record order
    plates: list[int] = field(default_factory=list)  # indices into cand, rank's order
    cfg: AppConfig | None = None
    tracker: KQ.TrackerQ = field(default_factory=KQ.TrackerQ)
    tracks: list[TQ.TrackStateQ] = field(default_factory=list)
    warn_state: WQ.WarnState = field(default_factory=WQ.WarnState)
    warn_out: WQ.WarnOutputQ | None = None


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
    a.frozen = False
    a.cand = []
    a.plates = []


def init(a: App, profile: int) -> None:
    a.__init__()  # type: ignore[misc]
    a.selftest = selftest()
    if H.stream_init(a.hmi, profile) != H.STATUS_OK:
        H.stream_init(a.hmi, H.PROFILE_PAPER)  # the paper profile, not silence
    _reset_frame(a)
    _reply(a, L.T_READY, L.pack(L.READY, fw_version=TABLE.const("APP_FW_VERSION"), table_version=TABLE.table_version,
                                 stages=STAGES, selftest=a.selftest,
                                 max_payload=L.MAX_PAYLOAD))


def _stage_records(a: App, frame_number: int) -> None:
    if not a.have_records:
        a.frame_status |= F_NO_RECORDS
    elif a.hdr["frame_number"] != frame_number:
        a.frame_status |= F_NUMBER_MISMATCH
        a.count["number_mismatch"] += 1


def _stage_rank(a: App) -> None:
    """The frame's plates as golden.detect.dsp_side selects them (rank_q.plates over the candidates, which are in
    record order: ties go to the lower record)."""
    a.plates = []
    if not a.have_records or not a.cand:
        return
    a.plates = RQ.plates([c.score for c in a.cand], MAX_PLATES)
    a.count["plates"] += len(a.plates)


def _stage_corners(a: App) -> None:
    """Integrated (inside rank): corners were fitted on arrival; the records left without an ROI are counted."""
    if a.have_records and a.hdr["record_count"] > a.rois_taken:
        a.count["rois_missing"] += a.hdr["record_count"] - a.rois_taken


def _stage_time(a: App, time_ms: int) -> None:
    """The frame's time on the HMI time line (ms since the first frame, never backwards), also the tracker's."""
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


def width_q16(c: list[int], fl: FxFlags) -> int:
    """golden plate_width_px on Q16 corners: floor roots of the two edges' Q32 squared lengths, their sum halved
    with rounding, saturated to int32 (track_px Q16)."""
    def edge(i: int, j: int) -> int:
        return math.isqrt((c[2 * j] - c[2 * i]) ** 2 + (c[2 * j + 1] - c[2 * i + 1]) ** 2)

    return sat32(rshift_round(edge(0, 1) + edge(3, 2), 1), fl)


def _stage_pose(a: App) -> list[KQ.MeasQ]:
    """IPPE on the corners of each selected plate in rank's order (no fitted corners: no pose, as golden); an OK
    solve gives one measurement (the second candidate where it is OK and in front, as golden
    measurements_from_poses)."""
    assert a.cfg is not None
    out: list[KQ.MeasQ] = []
    if not a.have_records:
        return out
    for j in a.plates:
        cd = a.cand[j]
        if not cd.fit_ok:
            continue
        assert cd.score.corners is not None
        corners = list(cd.score.corners.corners)
        plate, key = a.cfg.plate, a.cfg.plate_key
        if a.cfg.use_classify:  # no type, no size: dropped (golden drops a plate without a size)
            if cd.plate < 0:
                continue
            p = KL.plates_q()[cd.plate]
            plate, key = (p.width, p.height), cd.plate + 1  # 0 is the tracker's unknown key
        q8 = np.array([rshift_round(v, SH_POSE_PX) for v in corners], dtype=np.int64).reshape(4, 2)
        pr = PQ.ippe(q8, a.cfg.cam, plate)
        if int(pr.status[0]) != PQ.OK:
            continue
        a.count["poses_ok"] += 1
        if len(out) >= MAX_MEAS:
            a.count["meas_dropped"] += 1
            a.frame_status |= F_MEAS_DROPPED
            continue
        cands = []
        for c in range(2):
            if int(pr.cand_status[0, c]) != PQ.OK or int(pr.T[0, c, 2]) <= 0:
                continue
            R = [[int(pr.R[0, c, i, j]) for j in range(3)] for i in range(3)]
            cands.append(KQ.cand_from_pose(R, [int(v) for v in pr.T[0, c]], int(pr.err[0, c]), a.cfg.track,
                                           FxFlags()))
        width = width_q16(corners, FxFlags())
        if cands and width > 0:  # a measurement the tracker would refuse (with the whole frame) is not made
            out.append(KQ.MeasQ(key, width, cands))
    return out


def _stage_track(a: App, t_us: int, meas: list[KQ.MeasQ]) -> None:
    assert a.cfg is not None
    st, states, _ = KQ.update(a.tracker, t_us, meas, a.cfg.track)
    a.tracks = states if st in (KQ.ST_OK, KQ.ST_TABLE_FULL) else []
    if st != KQ.ST_OK:
        a.frame_status |= F_STAGE_FAILED
        a.count["stage_failures"] += 1


def own_motion(a: App) -> WQ.OwnMotionQ:
    """LINK_SPEED Q8, LINK_YAW_RATE Q12, LINK_ACCEL Q8 -> warn_speed Q16, warn_yaw_rate Q24, warn_accel Q16."""
    o = a.own or {"speed": 0, "yaw_rate": 0, "accel": 0}
    return WQ.OwnMotionQ(o["speed"] << SH_SPEED, o["yaw_rate"] << SH_YAW, o["accel"] << SH_ACCEL)


def _units(x: int, scale: int) -> int:
    """Q16 x scale -> integer units, rounding shift."""
    return rshift_round(x * scale, Q_UNITS)


def _stage_warn(a: App, t_us: int) -> H.HmiWarn:
    """Threat, its TTCs, one state machine tick; the output in HMI units (ms, cm, cm/s). WARN_INJECT (test
    mode) replaces it."""
    w = H.HmiWarn()
    if a.cfg is not None:
        own = own_motion(a)
        st, idx = WQ.select_threat(a.tracks, own, a.cfg.warn)
        threat = a.tracks[idx] if st == WQ.ST_OK and idx >= 0 else None
        ttc = None
        if threat is not None:
            call, ttc = TQ.for_track(threat, a.cfg.warn.ttc)
            ttc = ttc if call == TQ.CALL_OK else None
        st, o = WQ.update(a.warn_state, t_us, threat, own, WQ.HealthQ(1, int(a.frozen), 1), ttc, a.cfg.warn)
        if st == WQ.ST_OK:
            assert o is not None
            a.warn_out = o
            w = H.HmiWarn(o.level, o.reason)
            if o.ttc_valid and o.ttc_s >= 0:
                w.ttc_valid, w.ttc_ms = True, _units(o.ttc_s, 1000)
            if o.range_m != WQ.INF and o.range_m >= 0:
                w.range_valid, w.range_cm = True, _units(o.range_m, 100)
            if o.track_id:
                w.closing_cms = _units(o.closing_speed_mps, 100)
                w.track_id = min(o.track_id, 0xFFFF)
        else:
            a.frame_status |= F_STAGE_FAILED
            a.count["stage_failures"] += 1
    if a.have_warn:
        a.frame_status |= F_INJECTED
        v = a.warn
        return H.HmiWarn(v["level"], v["reason"], bool(v["valid"] & 1), bool(v["valid"] & 2), v["ttc_ms"],
                         v["range_cm"], v["closing_cms"], v["track_id"])
    if a.cfg is None:
        a.frame_status |= F_NO_WARN
        a.count["no_warn"] += 1
    return w


def _hmi_update(a: App, t: int, w: H.HmiWarn) -> None:
    before = a.hmi_out.dropped
    H.stream_update(a.hmi, t, w, a.hmi_out)
    if a.hmi_out.dropped != before:
        a.count["hmi_dropped"] += a.hmi_out.dropped - before
        a.frame_status |= F_HMI_OVERFLOW
    a.hmi_t = t


def _stage_hmi(a: App, w: H.HmiWarn) -> None:
    _hmi_update(a, a.frame_t, w)


def local_ms(a: App, now_ms: int) -> int:
    """The local clock: the latest TICK once one came (co-simulation time), else the port's."""
    return a.tick_ms if a.have_tick else now_ms & 0xFFFFFFFF


def _stage_video(a: App, video: int, luma: int, sig: int) -> int:
    """The frame's video and link health: the frame's app fault cause (0: good), the frozen flag for the warn
    stage in frame_status. Aborted and black frames and frames with link errors count towards their app fault;
    a frozen frame (signature equal to the previous frame's) is the warn stage's (golden's frozen rule)."""
    errs = (a.rx.count.errors + a.rx.count.seq_gaps) & 0xFFFFFFFF
    link_bad = errs != a.link_mark
    a.link_mark = errs
    cause = 0
    if video & L.VIDEO_ABORTED:
        cause = R_VIDEO_ERROR
        a.have_sig = False
    elif video & L.VIDEO_MONITOR:
        if luma < BLACK_LUMA:
            cause = R_CAMERA_BLOCKED
        elif a.have_sig and sig == a.prev_sig:  # black frames repeat trivially: blocked, not frozen
            a.frame_status |= F_VIDEO_BAD
            a.frozen = True
        a.have_sig, a.prev_sig = True, sig
    if cause:
        a.frame_status |= F_VIDEO_BAD
    if link_bad:
        a.frame_status |= F_LINK_BAD
        a.count["link_bad"] += 1
        cause = cause or R_LINK_ERROR
    if a.frame_status & F_VIDEO_BAD:
        a.count["video_bad"] += 1
    return cause


def _stage_fault(a: App, cause: int) -> None:
    """App faults: APP_FAULT_FRAMES frames in a row with the same cause raise it, APP_FAULT_CLEAR_FRAMES good
    frames in a row clear it (a different bad cause keeps the active one)."""
    if cause:
        a.bad_run = a.bad_run + 1 if cause == a.bad_cause else 1
        a.bad_cause = cause
        a.good_run = 0
        if not a.fault and a.bad_run >= FAULT_FRAMES:
            a.fault = cause
            a.count["fault_trips"] += 1
    else:
        a.bad_run, a.bad_cause = 0, 0
        if a.fault:
            a.good_run += 1
            if a.good_run >= FAULT_CLEAR_FRAMES:
                a.fault, a.good_run = 0, 0
    if a.fault:
        a.frame_status |= F_FAULT


def process_frame(a: App, frame_number: int, time_ms: int, now_ms: int, video: int = 0, luma: int = 0,
                  sig: int = 0) -> None:
    # FRAME_ACK.hmi_frames: this frame's own frames, not those of a TICK before it that the caller may or may not
    # have drained yet (the heartbeats run at every TICK)
    hmi_frames0 = a.hmi_out.frames
    if a.watchdog_fault:
        a.watchdog_fault = False
        a.frame_status |= F_WATCHDOG_RECOVERED
    _stage_records(a, frame_number)
    _stage_time(a, time_ms)
    _stage_fault(a, _stage_video(a, video, luma, sig))
    t_us = a.frame_t * 1000
    _stage_rank(a)
    _stage_corners(a)
    if a.cfg is not None:
        # a flagged frame or an active fault: no measurements, the tracks coast (and age out by the tracker's rules)
        meas = _stage_pose(a) if not a.frame_status & (F_VIDEO_BAD | F_FAULT) else []
        _stage_track(a, t_us, meas)
    else:
        a.frame_status |= F_NOT_CONFIGURED
    w = _stage_warn(a, t_us)
    if a.fault:  # the app fault replaces the warn stage's output: no warning can start during it
        w = H.HmiWarn(level=H.LEVEL_FAULT, reason=a.fault)
    _stage_hmi(a, w)
    a.last_frame_local = local_ms(a, now_ms)
    a.count["frames"] += 1
    _reply(a, L.T_FRAME_ACK, L.pack(L.FRAME_ACK, frame_number=frame_number, cycles=0,
                                     rx_errors=a.rx.count.errors & 0xFFFFFFFF,
                                     hmi_frames=(a.hmi_out.frames - hmi_frames0) & 0xFFFF, status=a.frame_status))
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
    # rank and corners: scored now, while the pixels are in the link buffer (the score reads only the ROI)
    W, H = a.hdr["width"], a.hdr["height"]
    rgb = np.frombuffer(p, dtype=np.uint8, count=3 * roi["w"] * roi["h"], offset=L.ROI.bytes)
    roi_px = rgb.reshape(roi["h"], roi["w"], 3)
    frame = np.zeros((H, W, 3), np.uint8)
    frame[roi["y0"]:y1 + 1, roi["x0"]:x1 + 1] = roi_px
    sc = RQ.score(frame, (r["x0"], r["y0"], r["x1"], r["y1"]), min(r["area"], 0x7FFFFFFF),
                  (roi["x0"], roi["y0"], x1, y1))
    cd = Cand(k, sc)
    a.cand.insert(sum(c.record < k for c in a.cand), cd)  # record order
    if cd.fit_ok:
        a.count["corners_ok"] += 1
    # classify: the candidates rank may select (the plate decision), on the fitted quad with the camera, else on
    # the plate box (golden dsp_side)
    if sc.status == RQ.RS_OK and sc.plate and a.cfg is not None and a.cfg.use_classify:
        corners = list(sc.corners.corners) if cd.fit_ok and sc.corners is not None else None
        box = None if corners is not None else (sc.box_x0, sc.box_y0, sc.box_x1, sc.box_y1)
        cl = KL.classify_plate(roi_px, roi["x0"], roi["y0"], corners, box, a.cfg.region, a.cfg.cam)
        if cl.status == KL.OK:
            cd.plate = cl.plate
            a.count["classify_ok"] += 1
    a.rois_taken += 1
    a.count["rois_ok"] += 1


def _on_tick(a: App, t: int) -> None:
    """The local clock becomes the TICK's time. The first TICK restarts the watchdog's quiet time (the port's
    clock it replaces is unrelated); a step backwards or longer than APP_MAX_FRAME_STEP_MS is a time jump
    (counted): the clock is re-based so that the quiet time carries over, as a frame time jump does not move the
    HMI time line (a jump of hours would otherwise mean millions of heartbeats)."""
    if not a.have_tick:
        a.last_frame_local = t
    else:
        d = (t - a.tick_ms) & 0xFFFFFFFF
        if d > MAX_FRAME_STEP_MS:
            a.last_frame_local = (a.last_frame_local + d) & 0xFFFFFFFF
            a.count["time_jumps"] += 1
    a.have_tick, a.tick_ms = True, t
    a.count["ticks"] += 1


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
        process_frame(a, fn, t, now_ms, *L.read_frame_video(m.payload))
        return EVENT_FRAME
    elif m.type == L.T_TICK:
        _on_tick(a, L.read_tick(m.payload))
        return tick(a, now_ms)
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
    quiet = (local_ms(a, now_ms) - a.last_frame_local) & 0xFFFFFFFF
    if not a.watchdog_fault and quiet < WATCHDOG_MS:
        # on the local clock (TICK's or the port's) the heartbeats keep their time between frames too: a camera
        # dropout must not fall silent until the watchdog trips, or the device would take it for a dead line
        # (HMI_LINE_SILENCE_MS). hmi_t stays: the frames' time line is the camera's.
        before = len(a.hmi_out.buf)
        dropped = a.hmi_out.dropped
        H.stream_timers(a.hmi, a.frame_t + quiet, a.hmi_out)
        a.count["hmi_dropped"] += a.hmi_out.dropped - dropped
        return EVENT_FRAME if len(a.hmi_out.buf) != before else EVENT_NONE
    t = max(a.frame_t + quiet, a.hmi_t)  # the HMI time line goes on at the local clock's pace
    before = len(a.hmi_out.buf)
    if not a.watchdog_fault:
        a.watchdog_fault = True
        a.count["watchdog_trips"] += 1
        # frames that arrive broken are a link fault, not a camera's
        broken = (a.rx.count.errors + a.rx.count.seq_gaps) & 0xFFFFFFFF != a.link_mark
        _hmi_update(a, t, H.HmiWarn(level=H.LEVEL_FAULT,
                                    reason=R_LINK_ERROR if broken else TABLE.const("HMI_REASON_NO_FRAMES")))
    else:
        dropped = a.hmi_out.dropped
        H.stream_timers(a.hmi, t, a.hmi_out)
        a.count["hmi_dropped"] += a.hmi_out.dropped - dropped
        a.hmi_t = t
    return EVENT_FRAME if len(a.hmi_out.buf) != before else EVENT_NONE


def configure(a: App, c: AppConfig) -> int:
    """pfcw_app_configure: checks the whole configuration first; OK resets the tracker and the warning state."""
    if not (0 < c.cam[0] <= MAX_FOCAL_Q and 0 < c.cam[1] <= MAX_FOCAL_Q):
        return CFG_BAD_CAMERA
    if not (0 < c.plate[0] <= MAX_PLATE_Q and 0 < c.plate[1] <= MAX_PLATE_Q):
        return CFG_BAD_PLATE
    if c.use_classify not in (0, 1):
        return CFG_BAD_CLASSIFY
    if not KQ.config_ok(c.track):
        return CFG_BAD_TRACK
    if not WQ.config_ok(c.warn):
        return CFG_BAD_WARN
    a.cfg = c
    a.tracker, a.tracks, a.warn_state, a.warn_out = KQ.TrackerQ(), [], WQ.WarnState(), None
    return CFG_OK


def hmi_drain(a: App) -> bytes:
    data = bytes(a.hmi_out.buf)
    H.out_clear(a.hmi_out)
    return data


def tx_drain(a: App) -> bytes:
    data = bytes(a.tx)
    a.tx.clear()
    return data

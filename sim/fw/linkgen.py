"""Link streams for the firmware tests, the QEMU run and the bench: random but valid FPGA record streams
(golden/locate/records.py pack()), ROIs by the provisional rule (golden/fixed/link_q.py roi_rect), own motion,
the warning output the host injects while the DSP's warn stage is not integrated, frame ends. Seeded.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from golden.fixed import link_q as L
from golden.locate import records as rec


@dataclass
class LinkFrame:
    """What the host sends for one camera frame, as link messages (type, payload)."""

    number: int
    time_ms: int
    messages: list[tuple[int, bytes]] = field(default_factory=list)


def random_records(rng: np.random.Generator, number: int, width: int, height: int, n: int,
                   max_box: tuple[int, int] = (120, 40)) -> rec.FrameResult:
    """n records with consistent fields (every range check of the stream passes), boxes up to max_box."""
    recs = []
    for _ in range(n):
        bw, bh = int(rng.integers(8, min(max_box[0], width))), int(rng.integers(3, min(max_box[1], height)))
        x0, y0 = int(rng.integers(0, width - bw + 1)), int(rng.integers(0, height - bh + 1))
        x1, y1 = x0 + bw - 1, y0 + bh - 1
        area = int(rng.integers(1, bw * bh + 1))
        cnt = [int(rng.integers(0, area + 1)) for _ in range(9)]
        recs.append(rec.CandidateRecord(
            x0=x0, y0=y0, x1=x1, y1=y1, first_x=int(rng.integers(x0, x1 + 1)), top_run_count=cnt[8], area=area,
            run_count=cnt[0], edge_count=cnt[1], edge_sum=int(rng.integers(0, 255 * area + 1)),
            transitions=cnt[2], blue_count=cnt[3], yellow_count=cnt[4], green_count=cnt[5], white_count=cnt[6],
            colour_count=cnt[7], sum_x=int(rng.integers(x0 * area, x1 * area + 1)),
            sum_y=int(rng.integers(y0 * area, y1 * area + 1))))
    passed = n + int(rng.integers(0, 3))
    hdr = rec.FrameHeader(flags=int(rng.integers(0, 16)), frame_number=number, width=width, height=height,
                          record_count=n, passed_count=passed, component_count=passed + int(rng.integers(0, 5)),
                          threshold=int(rng.integers(0, 256)), mean_edge=int(rng.integers(0, 256)),
                          top_runs=int(rng.integers(0, 5000)))
    return rec.FrameResult(hdr, tuple(recs))


def warn_payload(level: int, reason: int, ttc_ms: int | None, range_cm: int | None, closing_cms: int,
                 track_id: int) -> bytes:
    valid = (1 if ttc_ms is not None else 0) | (2 if range_cm is not None else 0)
    return L.pack(L.WARN_INJECT, level=level, reason=reason, valid=valid, ttc_ms=ttc_ms or 0,
                  range_cm=range_cm or 0, closing_cms=closing_cms if track_id else 0, track_id=track_id)


def random_frames(seed: int, n_frames: int, *, width: int = 320, height: int = 240, max_records: int = 4,
                  max_rois: int = 2, period_ms: tuple[int, int] = (30, 37), t0_ms: int = 0,
                  off_grid: bool = True, max_box: tuple[int, int] = (120, 40)) -> list[LinkFrame]:
    """A drive: records, a few ROIs, own motion, a warning level that persists and changes now and then.

    off_grid: no frame falls on a multiple of 100 ms after the first (golden's HmiStream orders a heartbeat and
    an alert repeat due on the same ms by float rounding; tests/test_fw_hmi.py explains)."""
    rng = np.random.default_rng(seed)
    frames, t, level, reason, trk, first = [], t0_ms, 0, 0, 0, 0
    for k in range(n_frames):
        t += int(rng.integers(*period_ms))
        if off_grid and k and (t - first) % 100 == 0:
            t += 1
        if not k:
            first = t
        f = LinkFrame(k, t & 0xFFFFFFFF)
        res = random_records(rng, k, width, height, int(rng.integers(0, max_records + 1)), max_box)
        f.messages.append((L.T_RECORDS, rec.pack(res)))
        for i, r in enumerate(res.records[:max_rois]):
            roi = L.roi_rect(r.x0, r.y0, r.x1, r.y1, width, height)
            assert roi is not None
            x0, y0, w, h = roi
            if w * h <= L.ROI_MAX_PIXELS:
                rgb = rng.integers(0, 256, 3 * w * h, dtype=np.uint8).tobytes()
                f.messages.append((L.T_ROI, L.pack_roi(k, i, x0, y0, w, h, rgb)))
        f.messages.append((L.T_OWN_MOTION, L.pack(L.OWN_MOTION, speed=int(rng.integers(0, 40 * 256)),
                                                  yaw_rate=int(rng.integers(-400, 400)),
                                                  accel=int(rng.integers(-2000, 800)), valid=7)))
        if rng.random() < 0.03:
            level = int(rng.integers(0, 4))
            reason = int(rng.choice([0, 16, 17, 18])) if level == 3 else 1
            trk = int(rng.integers(0, 4))
        if rng.random() < 0.97:  # now and then a frame without the injected output: level NONE is sent
            f.messages.append((L.T_WARN_INJECT, warn_payload(
                level, reason, int(rng.integers(0, 9000)) if rng.random() < 0.8 else None,
                int(rng.integers(100, 9000)), int(rng.integers(-2000, 3000)), trk)))
        f.messages.append((L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=k, time_ms=f.time_ms)))
        frames.append(f)
    return frames


def wire(frames: list[LinkFrame], seq0: int = 0, stop: bool = False) -> bytes:
    """The frames as one link byte stream (one seq counter), optionally ended by STOP."""
    out, seq = bytearray(), seq0
    for f in frames:
        for mtype, payload in f.messages:
            out += L.put_frame(mtype, seq & 0xFF, payload)
            seq += 1
    if stop:
        out += L.put_frame(L.T_STOP, seq & 0xFF, L.pack(L.STOP, magic=L.STOP_MAGIC))
    return bytes(out)


def chunks(frames: list[LinkFrame], seq0: int = 0) -> tuple[list[bytes], int]:
    """Each frame's messages as one byte chunk (one seq counter over all); and the next seq."""
    out, seq = [], seq0
    for f in frames:
        c = bytearray()
        for mtype, payload in f.messages:
            c += L.put_frame(mtype, seq & 0xFF, payload)
            seq += 1
        out.append(bytes(c))
    return out, seq


# ------------------------------------------------------------------ the co-simulation clock (TICK)

TICK_STEP_MS = 10  # between frames and during a dropout the co-simulation sends a TICK this often


class LinkSender:
    """Everything the host sends, on one seq counter: the DSP counts a seq gap as a lost frame, and lost frames
    in APP_FAULT_FRAMES frames in a row raise the link fault, so TICKs must share the frames' counter."""

    def __init__(self, seq0: int = 0) -> None:
        self.seq = seq0 & 0xFF

    def put(self, mtype: int, payload: bytes) -> bytes:
        w = L.put_frame(mtype, self.seq, payload)
        self.seq = (self.seq + 1) & 0xFF
        return w

    def tick(self, time_ms: int) -> bytes:
        """TICK(time_ms): from the first one on the DSP's local clock is the latest TICK's time."""
        return self.put(L.T_TICK, L.pack(L.TICK, time_ms=time_ms & 0xFFFFFFFF))

    def messages(self, msgs: list[tuple[int, bytes]]) -> bytes:
        return b"".join(self.put(t, p) for t, p in msgs)

    def rechunk(self, chunk: bytes) -> bytes:
        """A chunk of wire frames (e.g. sim/fw/pipeline.link_frames') renumbered onto this counter."""
        return self.messages(split_messages(chunk))

    def stop(self) -> bytes:
        return self.put(L.T_STOP, L.pack(L.STOP, magic=L.STOP_MAGIC))


def split_messages(chunk: bytes) -> list[tuple[int, bytes]]:
    """The (type, payload) of every well-formed host -> DSP wire frame in a chunk (a bad one: ValueError)."""
    out = []
    for part in chunk.split(b"\x00"):
        if not part:
            continue
        body = L.unstuff(part)
        msg = L.LinkMsg()
        if body is None or L.decode_body(body, msg) != L.OK:
            raise ValueError("not a well-formed host -> DSP link frame")
        out.append((msg.type, msg.payload))
    return out


def tick_times(t0_ms: int, t1_ms: int, step_ms: int = TICK_STEP_MS) -> list[int]:
    """The TICK times strictly between two instants (ms): t0 + step, t0 + 2 step, ... < t1."""
    if step_ms <= 0:
        raise ValueError("step_ms must be > 0")
    return list(range(t0_ms + step_ms, t1_ms, step_ms))


def with_ticks(chunks: list[bytes], times_ms: list[int], end_ms: int | None = None,
               step_ms: int = TICK_STEP_MS) -> list[tuple[int, bytes]]:
    """Per frame TICK(frame time) + the frame's messages, then TICKs every step_ms until the next frame (or
    end_ms), all on one seq counter: a list of (local time ms, bytes) to send in order."""
    if len(chunks) != len(times_ms):
        raise ValueError("one time per chunk")
    s, out = LinkSender(), []
    nxt = [*times_ms[1:], end_ms if end_ms is not None else (times_ms[-1] + 1 if times_ms else 0)]
    for c, t, t_next in zip(chunks, times_ms, nxt, strict=True):
        out.append((t, s.tick(t) + s.rechunk(c)))
        out += [(u, s.tick(u)) for u in tick_times(t, t_next, step_ms)]
    return out

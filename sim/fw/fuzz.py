"""Seeded hostile link streams for the robustness run (tests/test_fw_app.py, against the ASan + UBSan build):
valid frames mixed with bit flips, cuts, inserted noise, runs of escapes and of non-delimiters longer than any
frame, frames with a correct CRC around random headers and payloads (so that the checks after the CRC are
reached), record streams mutated and re-sealed with a correct CRC-32 (the stream checks past the CRC), random
ROIs, warning outputs, own motion, frame ends with times going backwards, idle gaps (the watchdog)."""

from __future__ import annotations

import struct
import zlib

import numpy as np

from golden.fixed import link_q as L
from sim.fw import linkgen


def _sealed(rng: np.random.Generator, mtype: int, payload: bytes) -> bytes:
    """A link frame with a correct CRC but random version/flags/length now and then."""
    version = L.VERSION if rng.random() < 0.9 else int(rng.integers(0, 256))
    flags = 0 if rng.random() < 0.9 else int(rng.integers(0, 256))
    length = len(payload) if rng.random() < 0.9 else int(rng.integers(0, 65536))
    body = bytes((version, mtype, int(rng.integers(0, 256)), flags)) + struct.pack("<H", length) + payload
    return b"\x00" + L.stuff(body + struct.pack("<I", zlib.crc32(body))) + b"\x00"


def _mutated_records(rng: np.random.Generator, k: int) -> bytes:
    from golden.locate import records as rec
    d = bytearray(rec.pack(linkgen.random_records(rng, k, 320, 240, int(rng.integers(0, 6)))))
    for _ in range(int(rng.integers(0, 4))):
        d[int(rng.integers(0, len(d)))] = int(rng.integers(0, 256))
    if rng.random() < 0.7 and len(d) >= 12:  # re-seal: the range checks after the CRC get the mutations
        d[-4:] = struct.pack("<I", zlib.crc32(bytes(d[:-4])))
    return bytes(d)


def _random_message(rng: np.random.Generator, k: int) -> bytes:
    choice = int(rng.integers(0, 8))
    if choice == 0:
        return _sealed(rng, L.T_RECORDS, _mutated_records(rng, k))
    if choice == 1:
        w, h = int(rng.integers(0, 40)), int(rng.integers(0, 20))
        rgb = bytes(int(rng.integers(0, 256)) for _ in range(min(3 * w * h, 3000)))
        return _sealed(rng, L.T_ROI, L.pack(L.ROI, frame_number=k, candidate=int(rng.integers(0, 8)),
                                            x0=int(rng.integers(0, 330)), y0=int(rng.integers(0, 250)), w=w, h=h,
                                            reserved=0 if rng.random() < 0.9 else 1) + rgb)
    if choice == 2:
        return _sealed(rng, L.T_WARN_INJECT, rng.integers(0, 256, L.WARN_INJECT.bytes, dtype=np.uint8).tobytes()
                       if rng.random() < 0.5 else linkgen.warn_payload(
                           int(rng.integers(0, 4)), int(rng.choice([0, 1, 16, 17, 18, 99])),
                           int(rng.integers(0, 65536)), int(rng.integers(0, 65536)), int(rng.integers(-32768, 32768)),
                           int(rng.integers(0, 3))))
    if choice == 3:
        return _sealed(rng, L.T_OWN_MOTION, rng.integers(0, 256, L.OWN_MOTION.bytes, dtype=np.uint8).tobytes())
    if choice == 4:
        if rng.random() < 0.3:  # the co-simulation clock, anywhere in time (the watchdog follows it)
            return _sealed(rng, L.T_TICK, L.pack(L.TICK, time_ms=int(rng.integers(0, 2**32))))
        video = int(rng.choice([0, L.VIDEO_MONITOR, L.VIDEO_MONITOR | L.VIDEO_ABORTED, 4]))
        measured = video == L.VIDEO_MONITOR
        return _sealed(rng, L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=k, time_ms=int(rng.integers(0, 2**32)),
                                                  video=video, mean_luma=int(rng.integers(0, 256)) if measured else 0,
                                                  signature=int(rng.integers(0, 4)) if measured else 0))
    if choice == 5:
        return _sealed(rng, int(rng.integers(0, 256)), rng.integers(0, 256, int(rng.integers(0, 64)),
                                                                    dtype=np.uint8).tobytes())
    if choice == 6:
        return _sealed(rng, L.T_STOP, struct.pack("<I", int(rng.integers(0, 2**32)) | 1))  # never the magic
    return bytes(rng.integers(0, 256, int(rng.integers(1, 200)), dtype=np.uint8))


def stream(seed: int, n_frames: int) -> bytes:
    rng = np.random.default_rng(seed)
    frames = linkgen.random_frames(seed, n_frames, max_rois=1, max_box=(40, 12))
    chunks, _ = linkgen.chunks(frames)
    out = bytearray()
    for k, c in enumerate(chunks):
        b = bytearray(c)
        r = rng.random()
        if r < 0.15:
            for _ in range(int(rng.integers(1, 6))):
                b[int(rng.integers(0, len(b)))] ^= 1 << int(rng.integers(0, 8))
        elif r < 0.22:
            i = int(rng.integers(0, len(b)))
            del b[i:i + int(rng.integers(1, 300))]
        elif r < 0.27:
            i = int(rng.integers(0, len(b)))
            b[i:i] = rng.integers(0, 256, int(rng.integers(1, 100)), dtype=np.uint8).tobytes()
        out += b
        r = rng.random()
        if r < 0.15:
            out += _random_message(rng, k)
        elif r < 0.17:
            out += b"\x7d" * int(rng.integers(1, 50))
        elif r < 0.18:
            out += b"\x55" * (L.MAX_BODY + int(rng.integers(1, 3000)))  # longer than any frame
        elif r < 0.20:
            out += b"\x00" * int(rng.integers(512, 40 * 512))  # idle: time passes (the watchdog)
    return bytes(out)

"""Fault injection for the co-simulation (issue 8; docs/cosim.md "Faults"): what each fault does to the chain's
streams, seeded and deterministic. The chain (sim/cosim/chain.py) asks a FaultInjector at each stage:

| kind | where | what | rate |
|---|---|---|---|
| dropout | camera -> FPGA | no frame in [start, end) (video() returns None) | - |
| frozen | camera -> FPGA | every frame in [start, end) repeats the last frame before start | - |
| black | camera -> FPGA | all-zero frames (a covered lens) | - |
| malformed_lines | camera -> FPGA | line packets of wrong lengths: the frame is aborted | lines hit (0: one) |
| link_corrupt | FPGA -> DSP | one bit flipped in link frames | frames hit (0: all) |
| serial_bit_errors | DSP -> HMI | every data bit flipped with probability rate | bit error rate (> 0) |
| serial_drop | DSP -> HMI | every byte dropped with probability rate | drop probability (> 0) |
| hmi_disconnect | DSP -> HMI | the relay passes nothing (the cable is out) | - |
| dsp_reset | DSP | the DSP is reset at start (end ignored) | - |

The CLI form is "kind@start-end[:rate]" (seconds of scenario time; "dsp_reset@1.2"), a SPEC.yaml has a
`faults:` list of {kind, start_s, end_s, rate}. Each stage draws from its own random stream (video, link,
serial), so a fault on one stage does not change what another stage sees.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from golden.fixed import link_q as L

KINDS = ("dropout", "frozen", "black", "malformed_lines", "link_corrupt", "serial_bit_errors", "serial_drop",
         "hmi_disconnect", "dsp_reset")
_NEEDS_RATE = ("serial_bit_errors", "serial_drop")
_TAKES_RATE = ("malformed_lines", "link_corrupt", *_NEEDS_RATE)
_CLI = re.compile(r"^\s*([a-z_]+)@([0-9.eE+]+)(?:-([0-9.eE+]+))?(?::([0-9.eE+-]+))?\s*$")


class FaultError(ValueError):
    """A fault that is not one: unknown kind, times out of order, a rate outside [0, 1]."""


@dataclass(frozen=True)
class Fault:
    kind: str
    start_s: float  # scenario time the fault starts (inclusive)
    end_s: float  # and clears (exclusive); dsp_reset: the instant, end_s ignored
    rate: float = 0.0  # bit error rate, byte drop probability, fraction of records/lines hit

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise FaultError(f"unknown fault kind {self.kind!r}; one of {', '.join(KINDS)}")
        if not (math.isfinite(self.start_s) and self.start_s >= 0):
            raise FaultError(f"{self.kind}: start_s must be a time >= 0, got {self.start_s!r}")
        if self.kind != "dsp_reset" and not (math.isfinite(self.end_s) and self.end_s > self.start_s):
            raise FaultError(f"{self.kind}: end_s ({self.end_s!r}) must come after start_s ({self.start_s!r})")
        if not (0.0 <= self.rate <= 1.0):
            raise FaultError(f"{self.kind}: rate must be in [0, 1], got {self.rate!r}")
        if self.rate and self.kind not in _TAKES_RATE:
            raise FaultError(f"{self.kind} takes no rate")
        if self.kind in _NEEDS_RATE and self.rate == 0.0:
            raise FaultError(f"{self.kind} needs a rate > 0 (e.g. {self.kind}@1-2:1e-3)")

    def active(self, t_s: float) -> bool:
        return self.kind != "dsp_reset" and self.start_s <= t_s < self.end_s

    def label(self) -> str:
        if self.kind == "dsp_reset":
            return f"dsp_reset@{self.start_s:g}"
        return f"{self.kind}@{self.start_s:g}-{self.end_s:g}" + (f":{self.rate:g}" if self.rate else "")


def parse_fault(text: str) -> Fault:
    """ "kind@start-end[:rate]", e.g. "dropout@2.0-2.5", "serial_bit_errors@0-2.5:1e-3", "dsp_reset@1.2"."""
    m = _CLI.match(text)
    if m is None:
        raise FaultError(f"fault {text!r}: expected kind@start-end[:rate] (seconds), e.g. dropout@2.0-2.5")
    kind, a, b, r = m.groups()
    try:
        start = float(a)
        end = float(b) if b is not None else start
        rate = float(r) if r is not None else 0.0
    except ValueError as e:
        raise FaultError(f"fault {text!r}: {e}") from None
    if b is None and kind != "dsp_reset":
        raise FaultError(f"fault {text!r}: {kind} needs start-end")
    return Fault(kind, start, end, rate)


def faults_from_spec(items: list[dict[str, Any]] | None) -> tuple[Fault, ...]:
    """A SPEC.yaml `faults:` list: each {kind, start_s, end_s (not for dsp_reset), rate (optional)}."""
    out = []
    for i, it in enumerate(items or []):
        if not isinstance(it, dict):
            raise FaultError(f"faults[{i}]: expected a mapping, got {type(it).__name__}")
        unknown = set(it) - {"kind", "start_s", "end_s", "rate"}
        if unknown or "kind" not in it or "start_s" not in it:
            raise FaultError(f"faults[{i}]: needs kind and start_s (end_s, rate optional); unknown {sorted(unknown)}")
        try:
            start = float(it["start_s"])
            end = float(it.get("end_s", start))
            rate = float(it.get("rate", 0.0))
        except (TypeError, ValueError) as e:
            raise FaultError(f"faults[{i}]: {e}") from None
        try:
            out.append(Fault(str(it["kind"]), start, end, rate))
        except FaultError as e:
            raise FaultError(f"faults[{i}]: {e}") from None
    return tuple(out)


@dataclass(frozen=True)
class VideoFrame:
    rgb: NDArray[np.uint8]  # H x W x 3
    line_lengths: tuple[int, ...] | None = None  # None: a well-formed frame; else the pixel count of each
    # line packet the camera sends (malformed_lines)


def aborted(frame: VideoFrame) -> bool:
    """Golden's rule (docs/registers.md ERRORS): the locator aborts a frame whose line packets are not H lines of W
    pixels each; an aborted frame gives no records and leaves the locator's state unchanged."""
    if frame.line_lengths is None:
        return False
    h, w = frame.rgb.shape[:2]
    return len(frame.line_lengths) != h or any(n != w for n in frame.line_lengths)


def rtl_job_lines(frame: VideoFrame) -> tuple[int, ...] | None:
    """What sim/rtl/engine.Job takes as line_lengths: None for a well-formed frame (the harness sends H lines of
    W pixels), else the pixel count of each line packet (line i carries the first n pixels of row i, cycling
    through the rows; a longer packet repeats the row's last pixel)."""
    if frame.line_lengths is None:
        return None
    if len(frame.line_lengths) != frame.rgb.shape[0] or any(n < 0 for n in frame.line_lengths):
        # a frame cut short is aborted only by the next frame's start (err_sof_mid), a frame with extra lines
        # completes and drops the rest (err_orphan): one job cannot show either, so the harness takes H packets
        raise FaultError(f"the RTL harness takes {frame.rgb.shape[0]} line packets of >= 0 pixels, got "
                         f"{len(frame.line_lengths)}")
    return tuple(int(n) for n in frame.line_lengths)


class FaultInjector:
    """The faults of one run, applied stage by stage; seeded and deterministic (one random stream per stage)."""

    def __init__(self, faults: Sequence[Fault], seed: int) -> None:
        self.faults = tuple(faults)
        ss = np.random.SeedSequence(seed)
        self._rng_video, self._rng_link, self._rng_serial = (np.random.default_rng(s) for s in ss.spawn(3))
        self._last_good: NDArray[np.uint8] | None = None  # the last frame delivered unfrozen
        self.counts = {"frames_dropped": 0, "frames_frozen": 0, "frames_black": 0, "frames_malformed": 0,
                       "link_frames_corrupted": 0, "serial_bits_flipped": 0, "serial_bytes_dropped": 0,
                       "serial_bytes_withheld": 0}

    def active(self, t_s: float) -> list[Fault]:
        return [f for f in self.faults if f.active(t_s)]

    def _on(self, kind: str, t_s: float) -> Fault | None:
        return next((f for f in self.faults if f.kind == kind and f.active(t_s)), None)

    def video(self, index: int, t_s: float, rgb: NDArray[np.uint8]) -> VideoFrame | None:
        """Frame index at t_s as the camera delivers it; None = no frame (dropout)."""
        if self._on("dropout", t_s):
            self.counts["frames_dropped"] += 1
            return None
        if self._on("frozen", t_s) and self._last_good is not None:
            self.counts["frames_frozen"] += 1
            return VideoFrame(self._last_good)
        self._last_good = rgb
        if self._on("black", t_s):
            self.counts["frames_black"] += 1
            return VideoFrame(np.zeros_like(rgb))
        f = self._on("malformed_lines", t_s)
        if f is not None:
            h, w = rgb.shape[:2]
            lengths = np.full(h, w, dtype=np.int64)
            rng = self._rng_video
            hit = rng.random(h) < f.rate if f.rate else np.zeros(h, bool)
            if not hit.any():
                hit[int(rng.integers(0, h))] = True
            short = rng.random(h) < 0.5
            delta = rng.integers(1, max(2, w // 8), h)
            lengths[hit] = np.where(short[hit], np.maximum(w - delta[hit], 0), w + delta[hit])
            self.counts["frames_malformed"] += 1
            return VideoFrame(rgb, tuple(int(n) for n in lengths))
        return VideoFrame(rgb)

    def link(self, t_s: float, data: bytes) -> bytes:
        """One frame's FPGA -> DSP bytes: under link_corrupt one bit flipped in each hit link frame (a byte between
        its delimiters), so the DSP's CRC rejects it. TICKs pass untouched: they stand for the DSP's own clock,
        which a bad link does not stop (docs/dsp-link.md "Clock")."""
        f = self._on("link_corrupt", t_s)
        if f is None or not data:
            return data
        d = bytearray(data)
        rng = self._rng_link
        zeros = [i for i, b in enumerate(d) if b == 0]
        for a, b in zip(zeros, zeros[1:], strict=False):
            if b - a > 2 and d[a + 2] == L.T_TICK:  # version, type: a TICK's type byte is never stuffed
                continue
            if b - a > 1 and (f.rate == 0.0 or rng.random() < f.rate):
                i = int(rng.integers(a + 1, b))
                d[i] ^= 1 << int(rng.integers(0, 8))
                self.counts["link_frames_corrupted"] += 1
        return bytes(d)

    def serial(self, t_s: float, data: bytes) -> bytes:
        """DSP -> HMI bytes through the relay: bit errors (each data bit of 8N1 flipped with probability rate),
        dropped bytes."""
        if not data:
            return data
        rng = self._rng_serial
        out = bytearray(data)
        f = self._on("serial_bit_errors", t_s)
        if f is not None:
            n = int(rng.binomial(8 * len(out), f.rate))
            for pos in rng.choice(8 * len(out), size=n, replace=False) if n else ():
                out[int(pos) // 8] ^= 1 << (int(pos) % 8)
            self.counts["serial_bits_flipped"] += n
        f = self._on("serial_drop", t_s)
        if f is not None:
            keep = rng.random(len(out)) >= f.rate
            self.counts["serial_bytes_dropped"] += int((~keep).sum())
            out = bytearray(b for b, k in zip(out, keep, strict=True) if k)
        return bytes(out)

    def hmi_connected(self, t_s: float) -> bool:
        """False while an hmi_disconnect is active: the relay passes nothing (what the DSP sends then is lost)."""
        return self._on("hmi_disconnect", t_s) is None

    def dsp_reset_between(self, t0_s: float, t1_s: float) -> bool:
        """A dsp_reset falls in (t0, t1]: reset the DSP before the frame at t1."""
        return any(f.kind == "dsp_reset" and t0_s < f.start_s <= t1_s for f in self.faults)

"""Play a run's HMI stream (hmi_stream.TimedFrame list) to an HMI device and collect its answers.

  replay_in_process  to a sim.hmi HmiDevice on the simulated clock: deterministic, for every report.
  replay_over_pty    to `platefcw hmi` running in another process on a real pty, paced in real time: the
                     frames cross a real serial line discipline, the device ACKs them, and its own log,
                     timeline and WAV come back (what `platefcw demo` shows).

Both check the device's ACKs against the reliable frames sent (seq and type; the stream's back-to-back copies of a
frame count once). Over the pty, a reliable frame
not ACKed within ACK_TIMEOUT_MS is sent again (same bytes) up to MAX_RETRIES times unless a newer frame of
its type has superseded it, as golden.hmi.transport does.
"""

from __future__ import annotations

import json
import os
import select
import subprocess
import sys
import time
import tty
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from golden.hmi.alarms import PROFILE_NAMES, Profile
from golden.hmi.protocol import ACK_TIMEOUT_MS, MAX_RETRIES, Ack, AckResult, Frame
from golden.hmi.stream import FrameDecoder
from sim.hmi.emulator import HmiDevice
from sim.scenarios.hmi_stream import TimedFrame

_TICK_S = 0.01


@dataclass
class AckTally:
    reliable_sent: int = 0
    acked: int = 0
    naks: int = 0
    unanswered: list[int] = field(default_factory=list)  # seqs of reliable frames never ACKed
    retransmissions: int = 0
    device_heartbeats: int = 0

    def to_json(self) -> dict[str, Any]:
        return {"reliable_sent": self.reliable_sent, "acked": self.acked, "naks": self.naks,
                "unanswered": len(self.unanswered), "retransmissions": self.retransmissions,
                "device_heartbeats": self.device_heartbeats}


def _match(tally: AckTally, pending: dict[int, TimedFrame], data: bytes, dec: FrameDecoder) -> None:
    for r in dec.feed(data):
        if not isinstance(r, Frame):
            continue
        if isinstance(r.msg, Ack):
            f = pending.get(r.msg.acked_seq)
            if f is not None and int(f.msg.TYPE) == r.msg.acked_type:
                if r.msg.result == AckResult.OK:
                    tally.acked += 1
                else:
                    tally.naks += 1
                del pending[r.msg.acked_seq]
        else:
            tally.device_heartbeats += 1


def replay_in_process(frames: Sequence[TimedFrame], profile: Profile, end_t: float) -> tuple[HmiDevice, AckTally]:
    """Feed the frames to an HmiDevice at their times (ticking every 10 ms between them)."""
    dev = HmiDevice(profile)
    dev.start(0.0)
    tally, dec, pending = AckTally(), FrameDecoder(), {}
    now = 0.0
    for f in frames:
        while now + _TICK_S < f.t_s:
            now += _TICK_S
            _match(tally, pending, dev.tick(now), dec)
        now = max(now, f.t_s)
        if f.reliable and not f.copy:  # a copy is ACKed as a retransmission: one frame, one tally
            tally.reliable_sent += 1
            pending[f.seq] = f
        _match(tally, pending, dev.receive(f.wire, now) + dev.tick(now), dec)
    while now < end_t + 0.1:
        now += _TICK_S
        _match(tally, pending, dev.tick(now), dec)
    dev.finish(now, "end")
    tally.unanswered = sorted(pending)
    return dev, tally


def _read(fd: int, timeout_s: float) -> bytes:
    r, _, _ = select.select([fd], [], [], max(timeout_s, 0.0))
    if not r:
        return b""
    try:
        return os.read(fd, 4096)
    except OSError:
        return b""


def replay_over_pty(frames: Sequence[TimedFrame], out_dir: str | Path, profile: Profile, *,
                    speed: float = 1.0, startup_timeout_s: float = 15.0) -> dict[str, Any]:
    """Start `python -m platefcw.cli hmi --port /dev/pts/N --out out_dir` as a subprocess on a fresh pty, wait
    for its first heartbeat, play the frames at their times (divided by speed), then close the line (the
    device ends at end of data and writes hmi_log.jsonl, hmi_timeline.png, hmi_audio.wav). Returns the ACK
    tally, the device's JSON summary and the port used."""
    master, slave = os.openpty()
    tty.setraw(slave)
    port = os.ttyname(slave)
    cmd = [sys.executable, "-m", "platefcw.cli", "hmi", "--port", port, "--out", str(out_dir),
           "--profile", PROFILE_NAMES[profile], "--duration", f"{frames[-1].t_s / speed + 30.0:.1f}" if frames
           else "30"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    tally, dec = AckTally(), FrameDecoder()
    pending: dict[int, TimedFrame] = {}
    retries: dict[int, tuple[float, int]] = {}  # seq -> (deadline, attempts)
    newest_of_type: dict[int, int] = {}
    try:
        deadline = time.monotonic() + startup_timeout_s
        while tally.device_heartbeats == 0:  # the device is listening once it talks
            if time.monotonic() > deadline or proc.poll() is not None:
                err = proc.stderr.read() if proc.stderr and proc.poll() is not None else ""
                raise RuntimeError(f"the HMI emulator on {port} did not start: {err}")
            _match(tally, pending, _read(master, 0.05), dec)
        t0 = time.monotonic()
        ack_s = ACK_TIMEOUT_MS / 1000

        def service(until: float) -> None:
            while True:
                now = time.monotonic()
                for seq, (dl, n) in list(retries.items()):
                    f = pending.get(seq)
                    if f is None:
                        del retries[seq]
                    elif newest_of_type.get(int(f.msg.TYPE)) != seq or n > MAX_RETRIES:
                        del retries[seq]  # superseded by a newer frame of its type, or given up
                    elif now >= dl:
                        os.write(master, f.wire)
                        tally.retransmissions += 1
                        retries[seq] = (now + ack_s, n + 1)
                if now >= until:
                    return
                _match(tally, pending, _read(master, min(until - now, 0.005)), dec)

        for f in frames:
            service(t0 + f.t_s / speed)
            os.write(master, f.wire)
            if f.reliable and not f.copy:  # copies stand in for retransmissions: one frame, one tally
                tally.reliable_sent += 1
                pending[f.seq] = f
                retries[f.seq] = (time.monotonic() + ack_s, 1)
                newest_of_type[int(f.msg.TYPE)] = f.seq
        service(time.monotonic() + 0.3)  # the last ACKs
    finally:
        os.close(master)  # end of data: the device stops and writes its outputs
        os.close(slave)
    stdout, stderr = proc.communicate(timeout=120)
    if proc.returncode != 0:
        raise RuntimeError(f"the HMI emulator exited with {proc.returncode}: {stderr.strip()}")
    tally.unanswered = sorted(pending)
    return {"port": port, "command": " ".join(cmd), "acks": tally.to_json(), "device": json.loads(stdout)}

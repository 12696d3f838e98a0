"""The DSP's side of the HMI link during a run, in simulated time: every frame it would put on the wire, with
its send time (docs/hmi-protocol.md, section 3).

CONFIG (the scenario's alarm profile) at start; HEARTBEAT every HEARTBEAT_PERIOD_MS; ALERT_STATE at once when its
state (level, alarm ids, flags) changes and repeated every ALERT_REPEAT_MS while the level is not NONE; FAULT when
the warning state machine enters or leaves FAULT. One sequence counter over all frames, as encode() expects.
No ACK is read (the firmware's stream, golden/fixed/hmi_q.py, reads none): CONFIG, FAULT and an ALERT_STATE change
go out ALERT_COPIES times back to back with one seq, which the device takes as retransmissions. The stream is
replayed later to a device (sim/scenarios/hmi_replay.py) or decoded for the report.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from golden.hmi.alarms import Profile, WarningLevel
from golden.hmi.protocol import (
    ALERT_COPIES,
    ALERT_REPEAT_MS,
    HEARTBEAT_PERIOD_MS,
    RELIABLE_TYPES,
    AlertState,
    Config,
    DspStatus,
    Fault,
    FaultCode,
    Heartbeat,
    Message,
    encode,
)
from golden.warn import Reason, WarnLevel, WarnOutput

_FAULT_OF_REASON = {Reason.NO_FRAMES: FaultCode.NO_CAMERA_FRAMES, Reason.FROZEN_FRAMES: FaultCode.FROZEN_FRAMES,
                    Reason.IMPLAUSIBLE: FaultCode.IMPLAUSIBLE_MEASUREMENT}


@dataclass(frozen=True)
class TimedFrame:
    t_s: float
    seq: int
    msg: Message
    wire: bytes
    copy: int = 0  # 0: the frame; 1 .. ALERT_COPIES - 1: a copy sent right after it (same seq and bytes)

    @property
    def reliable(self) -> bool:
        return self.msg.TYPE in RELIABLE_TYPES

    def to_json(self, offset: int) -> dict[str, Any]:
        fields = {k: (v.name if hasattr(v, "name") else v) for k, v in vars(self.msg).items()}
        return {"t_s": round(self.t_s, 6), "offset": offset, "length": len(self.wire), "seq": self.seq,
                "type": self.msg.TYPE.name, **fields}


class HmiStream:
    def __init__(self, profile: Profile, heartbeat_period_s: float = HEARTBEAT_PERIOD_MS / 1000,
                 alert_repeat_s: float = ALERT_REPEAT_MS / 1000) -> None:
        self.profile = profile
        self.heartbeat_period_s = heartbeat_period_s
        self.alert_repeat_s = alert_repeat_s
        self.frames: list[TimedFrame] = []
        self._seq = 0
        self._started = False
        self._t = 0.0
        self._hb_k = 0  # index of the next heartbeat (at hb_k x period)
        self._alert: AlertState | None = None
        self._next_repeat = math.inf
        self._status = int(DspStatus.CAMERA_OK)
        self._fault: FaultCode | None = None

    def _send(self, t: float, msg: Message, copies: int = 1) -> None:
        seq, self._seq = self._seq, (self._seq + 1) & 0xFF
        wire = encode(msg, seq)
        self.frames.extend(TimedFrame(t, seq, msg, wire, k) for k in range(copies))

    def start(self, t: float = 0.0) -> None:
        self._started, self._t = True, t
        self._send(t, Config(self.profile), ALERT_COPIES)

    def _timers(self, until: float) -> None:
        """Heartbeats and alert repeats due up to `until`, in time order, with the state as last updated."""
        while True:
            t_hb = self._hb_k * self.heartbeat_period_s
            t_next = min(t_hb, self._next_repeat)
            if t_next > until + 1e-12:
                return
            if t_hb <= self._next_repeat:
                self._send(t_hb, Heartbeat(int(round(t_hb * 1000)) & 0xFFFFFFFF, self._status))
                self._hb_k += 1
            else:
                assert self._alert is not None
                self._send(self._next_repeat, self._alert)
                self._next_repeat += self.alert_repeat_s

    def update(self, t: float, out: WarnOutput) -> None:
        """The state machine's output at frame time t (s, not decreasing)."""
        if not self._started:
            self.start(t)
        self._timers(t)
        self._t = t
        fault = _FAULT_OF_REASON.get(out.reason) if out.level == WarnLevel.FAULT else None
        if fault != self._fault:
            if self._fault is not None:
                self._send(t, Fault(self._fault, False), ALERT_COPIES)
            if fault is not None:
                self._send(t, Fault(fault, True), ALERT_COPIES)
            self._fault = fault
        level = WarningLevel(int(out.level)) if out.level != WarnLevel.FAULT else WarningLevel.NONE
        alert = AlertState.from_si(
            level, self.profile, ttc_s=out.ttc_s if out.ttc_valid else None,
            range_m=out.range_m if math.isfinite(out.range_m) else None,
            closing_speed_mps=out.closing_speed_mps if out.track_id else None,
            track_id=out.track_id or None)
        status = DspStatus(0) if fault is not None else DspStatus.CAMERA_OK
        if out.track_id:
            status |= DspStatus.TARGET_TRACKED
        if fault is not None:
            status |= DspStatus.FAULT_ACTIVE
        if level != WarningLevel.NONE:
            status |= DspStatus.ALERT_ACTIVE
        self._status = int(status)
        changed = self._alert is None or alert.state_key() != self._alert.state_key()
        self._alert = alert
        if changed:
            self._send(t, alert, ALERT_COPIES)
            self._next_repeat = t + self.alert_repeat_s if level != WarningLevel.NONE else math.inf
        elif level == WarningLevel.NONE:
            self._next_repeat = math.inf

    def finish(self, t: float) -> None:
        """Run the timers on to t (the end of the run)."""
        self._timers(t)
        self._t = t

    def wire(self) -> bytes:
        return b"".join(f.wire for f in self.frames)

    def index(self) -> list[dict[str, Any]]:
        out, off = [], 0
        for f in self.frames:
            out.append(f.to_json(off))
            off += len(f.wire)
        return out

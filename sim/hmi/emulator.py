"""The HMI device: reads DSP frames from a pyserial URL, ACKs them, keeps the display state and records a
timeline of everything it shows and sounds (docs/hmi-protocol.md, "The device").

The behaviour is a pure core, receive(bytes, now) and tick(now) returning the bytes to send, so tests can
drive it with a fake clock; serve() wires it to a port. Times in events are seconds since start().
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from threading import Event as ThreadEvent
from typing import Any

import serial

from golden.hmi.alarms import FAULT_ALARM, PROFILE_NAMES, PROMPT_TEXT, Flash, Profile, Tone, VoicePrompt, WarningLevel
from golden.hmi.protocol import (
    ALERT_HOLD_MS,
    HEARTBEAT_PERIOD_MS,
    LINE_SILENCE_MS,
    LINK_TIMEOUT_MS,
    STARTUP_TIMEOUT_MS,
    Ack,
    AckResult,
    AlertState,
    Config,
    DeviceStatus,
    DspStatus,
    Fault,
    FaultCode,
    Frame,
    FrameError,
    Heartbeat,
    Message,
    MsgType,
    encode,
)
from golden.hmi.stream import FrameDecoder

DUPLICATE_WINDOW_S = 1.0  # a retransmission comes within (1 + MAX_RETRIES) * ACK_TIMEOUT (0.2 s), a copy at once


@dataclass
class Event:
    t: float  # seconds since the device started
    kind: str
    data: dict[str, Any] = field(default_factory=dict)

    def as_json(self) -> dict[str, Any]:
        return {"t": round(self.t, 6), "event": self.kind, **self.data}


class HmiDevice:
    def __init__(self, profile: Profile | int = Profile.PAPER, *, link_timeout_s: float = LINK_TIMEOUT_MS / 1000,
                 line_silence_s: float = LINE_SILENCE_MS / 1000,
                 startup_timeout_s: float = STARTUP_TIMEOUT_MS / 1000,
                 heartbeat_period_s: float = HEARTBEAT_PERIOD_MS / 1000,
                 alert_hold_s: float = ALERT_HOLD_MS / 1000, follow_dsp_status: bool = False) -> None:
        if min(link_timeout_s, line_silence_s, startup_timeout_s, heartbeat_period_s, alert_hold_s) <= 0:
            raise ValueError("timeouts and periods must be > 0")
        self.profile = Profile(profile)
        self.volume_pct = 80
        self.brightness_pct = 100
        self.voice_enabled = True
        self.link_timeout_s = link_timeout_s
        # a dead line (no byte at all) is seen sooner than a noisy one (bytes but no valid frame): the DSP's
        # heartbeat keeps the line busy at least every HEARTBEAT_PERIOD_MS, bit errors do not silence it
        self.line_silence_s = line_silence_s
        self.startup_timeout_s = startup_timeout_s
        self.heartbeat_period_s = heartbeat_period_s
        self.alert_hold_s = alert_hold_s
        # docs/hmi-protocol.md "Heartbeat state": the DSP heartbeat's ALERT_ACTIVE and FAULT_ACTIVE bits end an
        # alert and raise or clear the fault display whose own frame a line error destroyed
        self.follow_dsp_status = follow_dsp_status
        self.status_fault = False  # FAULT_ACTIVE seen in a heartbeat without a FAULT frame: code unknown
        self.peer_uptime_ms: int | None = None  # the DSP's last heartbeat uptime (a step back: it restarted)
        self.decoder = FrameDecoder()
        self.events: list[Event] = []
        self.counters: Counter[str] = Counter()
        self.t0: float | None = None
        self.link = "waiting"  # waiting (no valid frame yet) | up | lost (fault display)
        self.link_lost_seen = False
        self.last_rx: float | None = None  # clock time of the last valid frame
        self.last_byte: float | None = None  # clock time of the last byte of any kind
        self.alert: AlertState | None = None  # the active alert (level != NONE), if any
        self.last_alert_t = 0.0
        self.faults: dict[FaultCode, int] = {}  # active DSP faults -> detail
        self.peer_status = 0
        self._seq = 0
        self._next_hb = 0.0
        self._last_accepted: dict[MsgType, tuple[Frame, float]] = {}
        self._display: dict[str, Any] | None = None

    # ----------------------------------------------------------------------------------------- core

    def start(self, now: float) -> None:
        self.t0 = now
        self._next_hb = now
        self._event(now, "start", profile=PROFILE_NAMES[self.profile], link_timeout_s=self.link_timeout_s,
                    line_silence_s=self.line_silence_s, startup_timeout_s=self.startup_timeout_s)
        self._update_display(now)

    def receive(self, data: bytes, now: float) -> bytes:
        """Feed bytes from the line; returns the ACKs to send."""
        self._require_started()
        if data:
            self.last_byte = now
        out = bytearray()
        for r in self.decoder.feed(data):
            if isinstance(r, FrameError):
                self.counters[f"rx_{r.kind.value}"] += 1
                self._event(now, "rx_error", kind=r.kind.value, detail=r.detail)
                result = r.ack_result
                if result is not None and r.type_byte not in (MsgType.ACK, MsgType.HEARTBEAT):
                    assert r.seq is not None and r.type_byte is not None
                    out += self._frame(Ack(r.seq, r.type_byte, result))
                    self.counters["naks_sent"] += 1
                continue
            self._on_valid(now)
            out += self._on_frame(r, now)
        return bytes(out)

    def tick(self, now: float) -> bytes:
        """Run the timers; returns the heartbeat to send, if one is due."""
        self._require_started()
        assert self.t0 is not None
        if self.link != "lost":
            if self.last_rx is None:
                if now - self.t0 >= self.startup_timeout_s:
                    self._link_lost(now, now - self.t0, "startup")
            elif self.last_byte is not None and now - self.last_byte >= self.line_silence_s:
                self._link_lost(now, now - self.last_byte, "line_silence")
            elif now - self.last_rx >= self.link_timeout_s:
                self._link_lost(now, now - self.last_rx, "no_valid_frame")
        if self.alert is not None and now - self.last_alert_t >= self.alert_hold_s:
            self.alert = None
            self._event(now, "alert_stale", hold_s=self.alert_hold_s)
            self._update_display(now)
        out = b""
        if now >= self._next_hb:
            out = self._frame(Heartbeat(int((now - self.t0) * 1000) & 0xFFFFFFFF, self._status()))
            self._next_hb += self.heartbeat_period_s
            if self._next_hb <= now:
                self._next_hb = now + self.heartbeat_period_s
        return out

    def finish(self, now: float, reason: str = "end") -> None:
        self._event(now, "end", reason=reason, counters=dict(sorted(self.counters.items())),
                    rx=self.decoder.stats())

    @property
    def fault_display(self) -> bool:
        return self.link == "lost" or bool(self.faults) or self.status_fault

    @property
    def level(self) -> WarningLevel:
        return self.alert.level if self.alert is not None else WarningLevel.NONE

    def display(self) -> dict[str, Any]:
        """What the device shows and sounds now (besides voice prompts, which are events)."""
        if self.alert is not None:
            flash, tone = self.alert.flash, Tone.OFF if self.alert.silent else self.alert.tone
        elif self.fault_display:
            flash, tone = FAULT_ALARM.flash, FAULT_ALARM.tone
        else:
            flash, tone = Flash.OFF, Tone.OFF
        return {"level": self.level.name, "flash": flash.name, "tone": tone.name,
                "fault_display": self.fault_display, "profile": PROFILE_NAMES[self.profile],
                "volume_pct": self.volume_pct, "brightness_pct": self.brightness_pct}

    # -------------------------------------------------------------------------------------- handlers

    def _on_valid(self, now: float) -> None:
        self.last_rx = now
        if self.link != "up":
            state = "restored" if self.link == "lost" else "up"
            self.link = "up"
            self._event(now, "link", state=state)
            if not self.faults:
                self._voice(now, VoicePrompt.SYSTEM_READY)
            self._update_display(now)

    def _on_frame(self, fr: Frame, now: float) -> bytes:
        msg: Message = fr.msg
        if isinstance(msg, Heartbeat):
            self.peer_status = msg.status
            self.counters["heartbeats"] += 1
            last, self.peer_uptime_ms = self.peer_uptime_ms, msg.uptime_ms
            if last is not None and (last - msg.uptime_ms) & 0xFFFFFFFF < 0x80000000 and last != msg.uptime_ms:
                # uptime went back (not a wrap, which steps forward): the DSP restarted
                self.counters["peer_restarts"] += 1
                self._event(now, "peer_restart", uptime_ms=msg.uptime_ms, previous_ms=last)
            if self.follow_dsp_status:
                self._follow_status(msg.status, now)
            return b""
        if isinstance(msg, Ack):
            self.counters["unexpected_acks"] += 1  # the device sends nothing reliable
            return b""
        ack = self._frame(Ack(fr.seq, msg.TYPE, AckResult.OK))
        last = self._last_accepted.get(msg.TYPE)
        if last is not None and last[0] == fr and now - last[1] <= DUPLICATE_WINDOW_S:
            self.counters["duplicates"] += 1
            self._event(now, "duplicate", type=msg.TYPE.name, seq=fr.seq)
            return ack  # our ACK was lost: ACK again, do nothing twice
        self._last_accepted[msg.TYPE] = (fr, now)
        if isinstance(msg, AlertState):
            self._on_alert(msg, now)
        elif isinstance(msg, Fault):
            self._on_fault(msg, now)
        elif isinstance(msg, Config):
            self._on_config(msg, now)
        return ack

    def _on_alert(self, a: AlertState, now: float) -> None:
        prev = self.alert
        self.last_alert_t = now
        self.counters["alerts"] += 1
        self.alert = a if a.level != WarningLevel.NONE else None
        if (prev.state_key() if prev else None) != (self.alert.state_key() if self.alert else None):
            self._event(now, "alert", level=a.level.name, ttc_ms=a.ttc_ms, range_cm=a.range_cm,
                        closing_speed_cms=a.closing_speed_cms, track_id=a.track_id, voice=a.voice.name,
                        flash=a.flash.name, tone=a.tone.name, repeat_prompt=a.repeat_prompt, silent=a.silent)
        # a prompt plays when level or prompt changes, or repeat_prompt rises (edge: repeats do not replay)
        new_prompt = prev is None or prev.level != a.level or prev.voice != a.voice
        rising = a.repeat_prompt and not (prev is not None and prev.repeat_prompt)
        if self.alert is not None and a.voice != VoicePrompt.NONE and not a.silent and (new_prompt or rising):
            self._voice(now, a.voice)
        self._update_display(now)

    def _follow_status(self, status: int, now: float) -> None:
        """A DSP heartbeat is sent after every frame of the state it reports (golden/fixed/hmi_q.py), so a
        contradiction means a lost frame: no ALERT_ACTIVE ends the alert (its NONE was lost; a rise is repeated
        every ALERT_REPEAT_MS anyway), FAULT_ACTIVE without a known fault raises the display, its absence clears
        every fault."""
        if self.alert is not None and not status & DspStatus.ALERT_ACTIVE:
            self.alert = None
            self.counters["status_alert_cleared"] += 1
            self._event(now, "alert_cleared", reason="dsp_status")
            self._update_display(now)
        before = self.fault_display
        if status & DspStatus.FAULT_ACTIVE and not self.faults and not self.status_fault:
            self.status_fault = True
            self.counters["status_fault_raised"] += 1
            self._event(now, "fault", code="UNKNOWN", active=True, detail=0, source="dsp_status")
        elif not status & DspStatus.FAULT_ACTIVE and (self.faults or self.status_fault):
            for code in list(self.faults):
                self._event(now, "fault", code=code.name, active=False, detail=0, source="dsp_status")
            if self.status_fault:
                self._event(now, "fault", code="UNKNOWN", active=False, detail=0, source="dsp_status")
            self.faults.clear()
            self.status_fault = False
            self.counters["status_fault_cleared"] += 1
        else:
            return
        if not before and self.fault_display:
            self._voice(now, FAULT_ALARM.voice)
        elif before and not self.fault_display and self.link == "up":
            self._voice(now, VoicePrompt.SYSTEM_READY)
        self._update_display(now)

    def _on_fault(self, f: Fault, now: float) -> None:
        before = bool(self.faults) or self.status_fault
        self.status_fault = False  # the code is known now
        if f.active:
            self.faults[f.code] = f.detail
        else:
            self.faults.pop(f.code, None)
        self._event(now, "fault", code=f.code.name, active=f.active, detail=f.detail)
        if not before and self.faults and self.link != "lost":
            self._voice(now, FAULT_ALARM.voice)
        elif before and not self.faults and self.link == "up":
            self._voice(now, VoicePrompt.SYSTEM_READY)
        self._update_display(now)

    def _on_config(self, c: Config, now: float) -> None:
        self.profile, self.volume_pct, self.brightness_pct = c.profile, c.volume_pct, c.brightness_pct
        self.voice_enabled = c.voice_enabled
        self._event(now, "config", profile=PROFILE_NAMES[c.profile], volume_pct=c.volume_pct,
                    brightness_pct=c.brightness_pct, voice_enabled=c.voice_enabled)
        self._update_display(now)

    def _link_lost(self, now: float, silent_s: float, cause: str) -> None:
        """cause: "startup" (no valid frame since power-up), "line_silence" (no byte for line_silence_s),
        "no_valid_frame" (bytes, but no valid frame for link_timeout_s); silent_s: the time since that reference."""
        was_fault = self.fault_display
        self.link = "lost"
        self.link_lost_seen = True
        self._event(now, "link", state="lost", silent_s=round(silent_s, 6), cause=cause)
        if self.alert is not None:
            # a warning the DSP can no longer update or end would go stale: show the fault instead
            self.alert = None
            self._event(now, "alert_cleared", reason="link_lost")
        if not was_fault:
            self._voice(now, FAULT_ALARM.voice)
        self._update_display(now)

    # ----------------------------------------------------------------------------------------- helpers

    def _voice(self, now: float, prompt: VoicePrompt) -> None:
        if not self.voice_enabled:
            self.counters["voice_muted"] += 1
            return
        self._event(now, "voice", prompt=prompt.name, text=PROMPT_TEXT[prompt], volume_pct=self.volume_pct)

    def _update_display(self, now: float) -> None:
        d = self.display()
        if d != self._display:
            self._display = d
            self._event(now, "display", **d)

    def _status(self) -> int:
        s = DeviceStatus.AUDIO_OK
        if self.fault_display:
            s |= DeviceStatus.FAULT_DISPLAY
        if self.alert is not None:
            s |= DeviceStatus.ALERT_ACTIVE
        if self.link_lost_seen:
            s |= DeviceStatus.LINK_LOST_SEEN
        return int(s)

    def _frame(self, msg: Message) -> bytes:
        seq, self._seq = self._seq, (self._seq + 1) & 0xFF
        return encode(msg, seq)

    def _event(self, now: float, kind: str, /, **data: Any) -> None:
        assert self.t0 is not None
        self.events.append(Event(now - self.t0, kind, data))

    def _require_started(self) -> None:
        if self.t0 is None:
            raise RuntimeError("call start(now) first")

    # -------------------------------------------------------------------------------------------- I/O

    def serve(self, port: str, *, baudrate: int = 115200, duration_s: float | None = None,
              stop: ThreadEvent | None = None, clock: Callable[[], float] = time.monotonic,
              poll_s: float = 0.005, ready: ThreadEvent | None = None) -> str:
        """Run the device on a pyserial URL until duration_s passes, stop is set or the far end closes.
        Returns why it ended: "duration", "stopped", "eof" or "interrupted" (Ctrl-C)."""
        if duration_s is not None and duration_s <= 0:
            raise ValueError("duration must be > 0")
        ser = serial.serial_for_url(port, baudrate=baudrate, timeout=poll_s, write_timeout=1.0)
        self.start(clock())
        if ready is not None:
            ready.set()
        reason = "eof"
        assert self.t0 is not None
        try:
            while True:
                now = clock()
                if stop is not None and stop.is_set():
                    reason = "stopped"
                    break
                if duration_s is not None and now - self.t0 >= duration_s:
                    reason = "duration"
                    break
                try:
                    n = ser.in_waiting
                    data = ser.read(n if n else 1)
                    now = clock()
                    out = (self.receive(data, now) if data else b"") + self.tick(now)
                    if out:
                        ser.write(out)
                except (serial.SerialException, OSError):
                    break  # the far end closed: end of data
        except KeyboardInterrupt:
            reason = "interrupted"  # Ctrl-C ends a run like the far end closing: the outputs are still wanted
        finally:
            self.finish(clock(), reason)
            try:
                ser.close()
            except (serial.SerialException, OSError):
                pass
        return reason

    def write_outputs(self, out_dir: str | Path, voice: str = "auto") -> dict[str, Any]:
        """Write hmi_log.jsonl, hmi_audio.wav and hmi_timeline.png into out_dir; returns their paths and the
        voice backend used."""
        from sim.hmi.timeline import write_all

        return write_all(self.events, Path(out_dir), voice=voice)

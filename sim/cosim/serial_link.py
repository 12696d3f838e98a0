"""The DSP -> HMI serial line of the co-simulation, in scenario time, over a real pty.

SerialRelay takes the DSP's HMI bytes with the scenario time the DSP put them on its UART, passes them through
the fault injector (bit errors, dropped bytes, a disconnected device), and writes them into the master end of
an os.openpty() pair whose slave end the HMI device emulator (sim.hmi.emulator.HmiDevice) reads with pyserial.

The line runs at `baud` with 10 bits a byte (8N1): a burst starts when the line is free and its bytes arrive
one byte time apart. The relay writes a few bytes at a time and waits until the device has read them, giving
the device the scenario time the last of them arrived; between bursts the device's timers run every 10 ms of
scenario time. So the device's timeline (its events' t) is scenario time and does not depend on host speed.
What the device writes back (ACKs, heartbeats) is read from the master end and kept; the DSP firmware's HMI
stream needs no answers (docs/hmi-protocol.md), so nothing goes back to the DSP.

pty=False runs the same time model without the pty (the golden-only run's device replay).
"""

from __future__ import annotations

import os
import select
import time
import tty
from typing import Any

import serial

from golden.hmi.alarms import Profile
from sim.hmi.emulator import Event, HmiDevice

BAUD = 115200
BITS_PER_BYTE = 10  # 8N1: start bit, 8 data bits, stop bit
TICK_S = 0.01  # the device's timers run at least this often in scenario time
SLICE = 8  # bytes written to the pty before the device reads them
# a pty that delivers nothing for this long is broken. Host time, so generous: the time model is scenario time,
# and on a loaded host (three scenarios beside other jobs, load 7-10) one read has taken over 5 s (the old limit,
# which was also checked after a read that had got every byte)
PTY_TIMEOUT_S = 120.0


def byte_time_s(baud: int = BAUD) -> float:
    return BITS_PER_BYTE / baud


class SerialRelay:
    def __init__(self, profile: Profile | int, injector: Any = None, *, baud: int = BAUD, pty: bool = True) -> None:
        self.baud = baud
        self.injector = injector
        # the device takes the DSP heartbeat's alert/fault bits as state (docs/hmi-protocol.md "Heartbeat
        # state"): a lost ALERT_STATE or FAULT frame under bit errors still reaches it
        self.dev = HmiDevice(profile, follow_dsp_status=True)
        self.dev.start(0.0)
        self.now = 0.0  # scenario time the device has been run up to
        self.line_free_s = 0.0  # when the line is idle again
        self.next_tick = 0.0
        self.received = bytearray()  # what the device read off its port
        self.offered = bytearray()  # what the DSP sent (before any fault)
        self.back = bytearray()  # what the device wrote back
        self.dropped_disconnected = 0
        self.bursts: list[tuple[float, float, int]] = []  # (start, end, bytes) on the line
        self.master = self.slave = -1
        self.port: str | None = None
        self.ser: serial.Serial | None = None
        if pty:
            self.master, self.slave = os.openpty()
            tty.setraw(self.master)
            tty.setraw(self.slave)
            self.port = os.ttyname(self.slave)
            self.ser = serial.Serial(self.port, baudrate=baud, timeout=0.05, write_timeout=1.0)

    # --------------------------------------------------------------------------------------- time

    def advance(self, t_s: float) -> None:
        """Run the device's timers up to scenario time t_s."""
        while self.next_tick <= t_s:
            self._device_write(self.dev.tick(self.next_tick))
            self.now = self.next_tick
            self.next_tick += TICK_S
        self.now = max(self.now, t_s)

    def deliver(self, t_s: float, data: bytes) -> tuple[float, float]:
        """The DSP put `data` on its UART at scenario time t_s; returns when the burst starts and ends."""
        self.offered += data
        if self.injector is not None:
            if not self.injector.hmi_connected(t_s):
                self.dropped_disconnected += len(data)
                data = b""
            else:
                data = self.injector.serial(t_s, data)
        start = max(t_s, self.line_free_s)
        if not data:
            return start, start
        bt = byte_time_s(self.baud)
        for i in range(0, len(data), SLICE):
            part = data[i:i + SLICE]
            t_done = start + (i + len(part)) * bt
            self.advance(t_done)
            got = self._transfer(part)
            self.received += got
            self._device_write(self.dev.receive(got, t_done))
        end = start + len(data) * bt
        self.line_free_s = end
        self.bursts.append((start, end, len(data)))
        return start, end

    def finish(self, t_end_s: float) -> None:
        self.advance(max(t_end_s, self.line_free_s))
        self.dev.finish(self.now)
        self._drain_back()

    # ---------------------------------------------------------------------------------------- I/O

    def _transfer(self, part: bytes) -> bytes:
        """part through the pty: written at the master end, read by pyserial at the slave end."""
        if self.ser is None:
            return part
        os.write(self.master, part)
        got = bytearray()
        end = time.monotonic() + PTY_TIMEOUT_S
        while len(got) < len(part):
            got += self.ser.read(len(part) - len(got))
            if len(got) < len(part) and time.monotonic() > end:
                raise RuntimeError(f"pty {self.port}: {len(got)} of {len(part)} bytes arrived within "
                                   f"{PTY_TIMEOUT_S:g} s")
        self._drain_back()
        return bytes(got)

    def _device_write(self, out: bytes) -> None:
        if not out:
            return
        if self.ser is None:
            self.back += out
            return
        self._drain_back()  # room in the pty's buffer first: nothing else reads the master end
        self.ser.write(out)
        self._drain_back()

    def _drain_back(self) -> None:
        if self.master < 0:
            return
        while select.select([self.master], [], [], 0)[0]:
            b = os.read(self.master, 4096)
            if not b:
                return
            self.back += b

    @property
    def events(self) -> list[Event]:
        return self.dev.events

    def close(self) -> None:
        if self.ser is not None:
            self.ser.close()
            self.ser = None
        for fd in (self.master, self.slave):
            if fd >= 0:
                os.close(fd)
        self.master = self.slave = -1

    def __enter__(self) -> SerialRelay:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def alarm_timeline(events: list[Event]) -> list[tuple[float, str]]:
    """(t, level name) at every change of the level the device shows, from its display events."""
    out: list[tuple[float, str]] = []
    for e in events:
        if e.kind == "display":
            lv = str(e.data["level"])
            if not out or out[-1][1] != lv:
                out.append((e.t, lv))
    return out

"""The DSP side of the co-simulation: the firmware on QEMU netduinoplus2 (the target build configured at boot
with the scenario's preset) or the host build (libpfcw through ctypes), behind one interface.

    dsp.start()                      boot (QEMU: wait for READY)
    dsp.send(chunk, t_ms)            one camera frame's link bytes (ending in FRAME_END); returns that frame's
                                     FRAME_ACK fields, or None when the chunk held no FRAME_END
    dsp.hmi_bytes_so_far()           everything the firmware has sent on its HMI UART
    dsp.reset()                      a cold start (the fault dsp_reset): a fresh QEMU or a fresh app state
    dsp.pin(core)                    QEMU's threads on one core (QEMU only; a parallel run hands cores out)
    dsp.pause()                      nothing to send for a while (waiting for the FPGA stage): QEMU is stopped
                                     (SIGSTOP) so its SysTick wake-ups leave the core to the RTL; the next
                                     send/stop/reset resumes it (host: nothing to do)
    dsp.stop()                       STOP; returns the exit code (host: 0)

t_ms is the frame's scenario time: the host build takes it as its local clock; the target keeps its own
(SysTick) unless the link carries TICK messages (docs/dsp-link.md). Until TICK exists the target is built with
a watchdog of 600 s so a slow emulated UART never trips it (as tests/test_fw_qemu.py does).

Per frame the QEMU side waits for the frame's FRAME_ACK and then for the HMI frames it announces
(FRAME_ACK.hmi_frames; every HMI frame is delimited by two 0x00), so each frame's HMI bytes are known exactly
and the relay can send them at that frame's time.
"""

from __future__ import annotations

import fcntl
import os
import signal
import struct
import termios
import time
from pathlib import Path
from typing import Any, Protocol

from golden.fixed import app_q as A
from golden.fixed import link_q as L

REPO = Path(__file__).resolve().parents[2]
COSIM_BUILD = REPO / "build" / "fw" / "cosim"
HAS_TICK = hasattr(L, "T_TICK")  # helper D's time-stepped clock (docs/dsp-link.md)
WATCHDOG_EXTRA = "" if HAS_TICK else "-DPFCW_APP_TEST_WATCHDOG_MS=600000"


class DspError(RuntimeError):
    """The DSP did not answer as the link protocol says (no READY, no FRAME_ACK, bad exit)."""


class Dsp(Protocol):
    name: str

    def start(self) -> dict[str, int]: ...
    def send(self, chunk: bytes, t_ms: int, *, ack: str = "required") -> dict[str, int] | None: ...
    def hmi_bytes_so_far(self) -> bytes: ...
    def reset(self) -> None: ...
    def pause(self) -> None: ...
    def stop(self) -> int: ...
    def close(self) -> None: ...


def _frame_acks(replies: list[tuple[int, int, dict[str, int]] | None]) -> list[dict[str, int]]:
    return [r[2] for r in replies if r is not None and r[0] == L.T_FRAME_ACK]


class _InProcessDsp:
    """A DSP run in this process (host build or twin): the frame loop is the same, only the app differs.
    Subclasses boot the app in _boot() and say how to feed it and drain its UARTs."""

    name = "in-process"

    def __init__(self, cfg: A.AppConfig, profile: int = 0) -> None:
        self.cfg = cfg
        self.profile = profile
        self.app: Any = None
        self.hmi = bytearray()
        self.tx = bytearray()

    def _boot(self) -> None:
        raise NotImplementedError

    def _rx(self, chunk: bytes, t_ms: int, pos: int) -> int:
        raise NotImplementedError

    def _hmi_drain(self) -> bytes:
        raise NotImplementedError

    def _tx_drain(self) -> bytes:
        raise NotImplementedError

    def start(self) -> dict[str, int]:
        self._boot()
        self.tx += self._tx_drain()
        return {}

    def send(self, chunk: bytes, t_ms: int, *, ack: str = "required") -> dict[str, int] | None:
        pos, before = 0, len(_frame_acks(L.split_replies(bytes(self.tx))))
        while pos < len(chunk):
            pos += self._rx(chunk, t_ms, pos)
        self.hmi += self._hmi_drain()
        self.tx += self._tx_drain()
        acks = _frame_acks(L.split_replies(bytes(self.tx)))
        return acks[-1] if len(acks) > before else None

    def hmi_bytes_so_far(self) -> bytes:
        return bytes(self.hmi)

    def reset(self) -> None:
        self.start()

    def pause(self) -> None:
        pass

    def stop(self) -> int:
        return 0

    def close(self) -> None:
        self.app = None


class DspHost(_InProcessDsp):
    """The host build of the firmware (the same C, compiled for this machine): no cycle counts."""

    name = "host"

    def _boot(self) -> None:
        from sim.fw import api
        from sim.fw.host import library

        self.app = api.CApp(library(), self.profile)
        st = self.app.configure(self.cfg.to_bytes())
        if st != A.CFG_OK:
            raise DspError(f"pfcw_app_configure refused the scenario's configuration: status {st}")

    def _rx(self, chunk: bytes, t_ms: int, pos: int) -> int:
        return int(self.app.rx(chunk, t_ms, pos)[1])

    def _hmi_drain(self) -> bytes:
        return bytes(self.app.hmi_drain())

    def _tx_drain(self) -> bytes:
        return bytes(self.app.tx_drain())


class DspTwin(_InProcessDsp):
    """Golden's bit-true DSP twin (golden/fixed/app_q.py), the firmware's specification, as the DSP."""

    name = "twin"

    def _boot(self) -> None:
        self.app = A.App()
        A.init(self.app, self.profile)
        if A.configure(self.app, self.cfg) != A.CFG_OK:
            raise DspError("the twin refused the scenario's configuration")

    def _rx(self, chunk: bytes, t_ms: int, pos: int) -> int:
        return int(A.rx(self.app, chunk, t_ms, pos)[1])

    def _hmi_drain(self) -> bytes:
        return bytes(A.hmi_drain(self.app))

    def _tx_drain(self) -> bytes:
        return bytes(A.tx_drain(self.app))


def build_target(cfg: A.AppConfig, out_dir: Path = COSIM_BUILD) -> Path:
    """The target ELF with the scenario's preset (as sim/fw/pipeline.build_preset_target), in its own folder."""
    from sim.fw import pipeline

    return pipeline.build_preset_target(cfg, out_dir, extra=WATCHDOG_EXTRA)


def boost_io_thread(pid: int, nice: int = -5) -> bool:
    """Raise the priority of QEMU's main thread (its I/O loop; on Linux a nice value is per thread, and the
    main thread's id is the pid) when allowed. The emulated USART takes one byte per main-loop wake-up, so on a
    loaded host the link runs at the pace that thread gets scheduled; it sleeps between bytes, so this costs
    others little. The vCPU thread keeps its nice value. False when not permitted."""
    import os

    try:
        os.setpriority(os.PRIO_PROCESS, pid, nice)
    except (OSError, AttributeError):
        return False
    return True


class DspQemu:
    """The target build on QEMU netduinoplus2, -icount shift=0 by default: FRAME_ACK.cycles then counts SysTick
    at 168 MHz with 1 ns of virtual time per instruction, i.e. 0.168 x the instructions of the frame."""

    name = "qemu"

    def __init__(self, cfg: A.AppConfig, *, icount: bool = True, timeout_s: float = 120.0,
                 elf: Path | None = None) -> None:
        self.cfg = cfg
        self.icount = icount
        self.timeout_s = timeout_s
        self.elf = elf
        self.q: Any = None
        self.seq = 0  # link seq for STOP
        self.hmi_prefix = b""  # HMI bytes of QEMU instances before the last reset
        self.acks_seen = 0
        self.paused = False
        self.paused_s = 0.0  # wall time QEMU spent stopped
        self._paused_at = 0.0
        self.core: int | None = None  # the core QEMU's threads are pinned to (pin())

    def start(self) -> dict[str, int]:
        from sim.fw.qemu import QemuError, QemuFirmware

        if self.elf is None:
            self.elf = build_target(self.cfg)
        try:
            self.q = QemuFirmware(self.elf, icount=self.icount, build=False, timeout_s=self.timeout_s)
            ready = self.q.wait_ready(30.0)
        except QemuError as e:
            raise DspError(str(e)) from None
        boost_io_thread(self.q.proc.pid)
        self.acks_seen = 0
        self.paused = False
        if self.core is not None:
            self.pin(self.core)
        return ready

    def pin(self, core: int) -> bool:
        """Both of QEMU's threads (the I/O loop and the vCPU) on one core. Every link byte is a hand-off
        between them (the I/O thread puts it in the USART's one-byte register, the vCPU's interrupt takes it): on one
        core a hand-off is a local wake-up (the I/O thread, sleeping between bytes and at a higher priority,
        preempts the vCPU at once) instead of a cross-core one, and QEMU takes at most that core. Measured here
        at a load of 5 with the polling firmware of the time (12 frames, 257 kB, 3 runs each): 12-17 kB/s and 48 us
        of QEMU CPU a byte against 10-13 kB/s and 55-66 us unpinned. False when not permitted."""
        self.core = core
        if self.q is None or self.q.proc.poll() is not None:
            return False
        pid = self.q.proc.pid
        try:
            for t in os.listdir(f"/proc/{pid}/task"):
                os.sched_setaffinity(int(t), {core})
        except (OSError, AttributeError, ValueError):
            return False
        return True

    def pause(self) -> None:
        """Stop QEMU (SIGSTOP) while the chain has nothing for it. The firmware sleeps in WFI when idle, but QEMU
        still wakes for its SysTick every ms of guest time; stopped, it takes nothing from the RTL harness the
        DSP stage is waiting for. Only between frames, when every byte sent was taken and answered (send()
        returns after the FRAME_ACK and the frame's HMI bytes), so nothing is in flight. The guest cannot tell:
        with -icount its clock is its instruction count, and the app's clock is the link's TICK time."""
        if self.q is None or self.paused or self.q.proc.poll() is not None:
            return
        os.kill(self.q.proc.pid, signal.SIGSTOP)
        self.paused = True
        self._paused_at = time.monotonic()

    def _resume(self) -> None:
        if not self.paused:
            return
        self.paused = False
        self.paused_s += time.monotonic() - self._paused_at
        if self.q is not None and self.q.proc.poll() is None:
            os.kill(self.q.proc.pid, signal.SIGCONT)

    def _acks(self) -> list[dict[str, int]]:
        return _frame_acks(self.q.replies())

    def _unread(self) -> int:
        """Link bytes QEMU has not taken off its socket yet (TIOCOUTQ/SIOCOUTQ on our end): the emulated
        USART takes one byte at a time as the firmware reads it, so 0 means the firmware has (almost) all."""
        buf = fcntl.ioctl(self.q.socks["link"].fileno(), termios.TIOCOUTQ, struct.pack("i", 0))
        return int(struct.unpack("i", buf)[0])

    def _drain(self, limit_s: float) -> None:
        end = time.monotonic() + limit_s
        while self._unread() > 0 and time.monotonic() < end and self.q.proc.poll() is None:
            time.sleep(0.002)

    def _settle(self, quiet_s: float = 0.02, limit_s: float = 0.5) -> None:
        """Until the HMI output holds only whole frames (two 0x00 each) and has been quiet for quiet_s."""
        end = time.monotonic() + limit_s
        last, since = -1, time.monotonic()
        while time.monotonic() < end:
            d = self.q.hmi_bytes()
            if len(d) != last:
                last, since = len(d), time.monotonic()
            elif time.monotonic() - since >= quiet_s and d.count(0) % 2 == 0:
                return
            time.sleep(0.002)

    def send(self, chunk: bytes, t_ms: int, *, ack: str = "required") -> dict[str, int] | None:
        """ack: "required" (a frame ending in FRAME_END: no FRAME_ACK is an error), "maybe" (a frame the fault
        injector changed: its FRAME_END may be gone) or "none" (TICKs only)."""
        if not chunk:
            return None
        self._resume()
        z0 = self.q.hmi_bytes().count(0)
        self.q.send(chunk)
        want = self.acks_seen + 1
        if ack != "required":
            self._drain(self.timeout_s)
            if ack == "none" or not self.q.link.wait_for(
                    lambda d: len(_frame_acks(L.split_replies(d))) >= want, 0.3):
                self._settle()
                return None
        elif not self.q.link.wait_for(lambda d: len(_frame_acks(L.split_replies(d))) >= want, self.timeout_s):
            raise DspError(f"no FRAME_ACK within {self.timeout_s:.0f} s for the frame at {t_ms} ms "
                           f"({len(chunk)} link bytes)")
        got = self._acks()[want - 1]
        self.acks_seen = want
        # QEMU writes the HMI bytes (USART2) before the FRAME_ACK (USART1), so they are on their way already:
        # FRAME_ACK.hmi_frames of them at least (a TICK's own HMI frames come first), each with two 0x00
        need = z0 + 2 * int(got["hmi_frames"])
        self.q.hmi.wait_for(lambda d: d.count(0) >= need, 10.0)
        self._settle(0.005, 0.2)
        return got

    def hmi_bytes_so_far(self) -> bytes:
        return self.hmi_prefix + self.q.hmi_bytes()

    def reset(self) -> None:
        self._resume()
        self.hmi_prefix = self.hmi_bytes_so_far()
        self.q.close()
        self.start()

    def stop(self) -> int:
        from sim.fw.qemu import QemuError

        self._resume()
        try:
            return int(self.q.stop(self.seq))
        except QemuError as e:
            raise DspError(str(e)) from None

    def close(self) -> None:
        if self.q is not None:
            self._resume()  # SIGKILL ends a stopped process too; SIGCONT first so no stopped QEMU is ever left
            self.q.close()


def make_dsp(kind: str, cfg: A.AppConfig, *, icount: bool = True) -> Dsp:
    if kind == "host":
        return DspHost(cfg)
    if kind == "qemu":
        return DspQemu(cfg, icount=icount)
    if kind == "twin":
        return DspTwin(cfg)
    raise ValueError(f"unknown --dsp {kind!r}: use qemu (the target firmware in QEMU), host (the host build) or "
                     "twin (golden's bit-true DSP twin)")

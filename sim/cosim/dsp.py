"""The DSP side of the co-simulation: the firmware on QEMU netduinoplus2 (the target build configured at boot
with the scenario's preset) or the host build (libpfcw through ctypes), behind one interface.

    dsp.start()                      boot (QEMU: wait for READY)
    dsp.send(chunk, t_ms)            one camera frame's link bytes (ending in FRAME_END); returns that frame's
                                     FRAME_ACK fields, or None when the chunk held no FRAME_END
    dsp.hmi_bytes_so_far()           everything the firmware has sent on its HMI UART
    dsp.reset()                      a cold start (the fault dsp_reset): a fresh QEMU or a fresh app state
    dsp.stop()                       STOP; returns the exit code (host: 0)

t_ms is the frame's scenario time: the host build takes it as its local clock; the target keeps its own
(SysTick) unless the link carries TICK messages (docs/dsp-link.md). Until TICK exists the target is built with
a watchdog of 600 s so a slow emulated UART never trips it (as tests/test_fw_qemu.py does).

Per frame the QEMU side waits for the frame's FRAME_ACK and then for the HMI frames it announces
(FRAME_ACK.hmi_frames; every HMI frame is delimited by two 0x00), so each frame's HMI bytes are known exactly
and the relay can send them at that frame's time.
"""

from __future__ import annotations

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
    def send(self, chunk: bytes, t_ms: int, *, ack_required: bool = True) -> dict[str, int] | None: ...
    def hmi_bytes_so_far(self) -> bytes: ...
    def reset(self) -> None: ...
    def stop(self) -> int: ...
    def close(self) -> None: ...


def _frame_acks(replies: list[tuple[int, int, dict[str, int]] | None]) -> list[dict[str, int]]:
    return [r[2] for r in replies if r is not None and r[0] == L.T_FRAME_ACK]


class DspHost:
    """The host build of the firmware (the same C, compiled for this machine): no cycle counts."""

    name = "host"

    def __init__(self, cfg: A.AppConfig, profile: int = 0) -> None:
        self.cfg = cfg
        self.profile = profile
        self.app: Any = None
        self.hmi = bytearray()
        self.tx = bytearray()

    def start(self) -> dict[str, int]:
        from sim.fw import api
        from sim.fw.host import library

        self.app = api.CApp(library(), self.profile)
        st = self.app.configure(self.cfg.to_bytes())
        if st != A.CFG_OK:
            raise DspError(f"pfcw_app_configure refused the scenario's configuration: status {st}")
        self.tx += self.app.tx_drain()
        return {}

    def send(self, chunk: bytes, t_ms: int, *, ack_required: bool = True) -> dict[str, int] | None:
        pos, before = 0, len(_frame_acks(L.split_replies(bytes(self.tx))))
        while pos < len(chunk):
            _, n = self.app.rx(chunk, t_ms, pos)
            pos += n
        self.hmi += self.app.hmi_drain()
        self.tx += self.app.tx_drain()
        acks = _frame_acks(L.split_replies(bytes(self.tx)))
        return acks[-1] if len(acks) > before else None

    def hmi_bytes_so_far(self) -> bytes:
        return bytes(self.hmi)

    def reset(self) -> None:
        self.start()

    def stop(self) -> int:
        return 0

    def close(self) -> None:
        self.app = None


def build_target(cfg: A.AppConfig) -> Path:
    """The target ELF with the scenario's preset (as sim/fw/pipeline.build_preset_target), in its own folder."""
    from sim.fw import pipeline

    return pipeline.build_preset_target(cfg, COSIM_BUILD, extra=WATCHDOG_EXTRA)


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
        self.hmi_frames = 0  # HMI frames announced by FRAME_ACKs since boot
        self.hmi_prefix = b""  # HMI bytes of QEMU instances before the last reset
        self.acks_seen = 0

    def start(self) -> dict[str, int]:
        from sim.fw.qemu import QemuError, QemuFirmware

        if self.elf is None:
            self.elf = build_target(self.cfg)
        try:
            self.q = QemuFirmware(self.elf, icount=self.icount, build=False, timeout_s=self.timeout_s)
            ready = self.q.wait_ready(30.0)
        except QemuError as e:
            raise DspError(str(e)) from None
        self.hmi_frames = 0
        self.acks_seen = 0
        return ready

    def _acks(self) -> list[dict[str, int]]:
        return _frame_acks(self.q.replies())

    def send(self, chunk: bytes, t_ms: int, *, ack_required: bool = True) -> dict[str, int] | None:
        """ack_required False: the chunk may legitimately get no FRAME_ACK (its FRAME_END was corrupted on the
        link, or there was none); the wait is then bounded by the UART's time for the chunk."""
        if not chunk:
            return None
        self.q.send(chunk)
        want = self.acks_seen + 1
        wait = self.timeout_s if ack_required else 5.0 + len(chunk) / 10_000
        ok = self.q.link.wait_for(lambda d: len(_frame_acks(L.split_replies(d))) >= want, wait)
        if not ok:
            if ack_required:
                raise DspError(f"no FRAME_ACK within {wait:.0f} s for the frame at {t_ms} ms "
                               f"({len(chunk)} link bytes)")
            return None
        ack = self._acks()[want - 1]
        self.acks_seen = want
        self.hmi_frames += int(ack["hmi_frames"])
        need = 2 * self.hmi_frames
        end = time.monotonic() + 10.0
        while self.q.hmi_bytes().count(0) < need and time.monotonic() < end:
            self.q.hmi.wait_for(lambda d: d.count(0) >= need, 0.5)
        return ack

    def hmi_bytes_so_far(self) -> bytes:
        return self.hmi_prefix + self.q.hmi_bytes()

    def reset(self) -> None:
        self.hmi_prefix = self.hmi_bytes_so_far()
        self.q.close()
        self.start()

    def stop(self) -> int:
        from sim.fw.qemu import QemuError

        try:
            return int(self.q.stop(self.seq))
        except QemuError as e:
            raise DspError(str(e)) from None

    def close(self) -> None:
        if self.q is not None:
            self.q.close()


def make_dsp(kind: str, cfg: A.AppConfig, *, icount: bool = True) -> Dsp:
    if kind == "host":
        return DspHost(cfg)
    if kind == "qemu":
        return DspQemu(cfg, icount=icount)
    raise ValueError(f"unknown --dsp {kind!r}: use qemu (the target firmware in QEMU) or host (the host build)")

"""The target firmware (build/fw/stm32f405/pfcw.elf) on QEMU's netduinoplus2 (STM32F405), two-way.

USART1 (the FPGA link, in and replies out) and USART2 (the HMI, out) are unix-socket chardevs, server side,
wait=on: QEMU starts the CPU only once both are connected, so nothing the firmware sends is lost. The firmware
sends READY on USART1 when its receiver is on; only then does the host send (bytes before it would be dropped).
The run ends with STOP: the firmware exits through semihosting with its self-test result as the exit code.

    with QemuFirmware() as q:       # builds with `make -C firmware target` when stale
        q.wait_ready()
        q.send_frames(chunks)       # one chunk per camera frame; waits for each FRAME_ACK (flow control)
        code = q.stop()             # STOP, then QEMU's exit code
        q.hmi_bytes(), q.replies()
"""

from __future__ import annotations

import fcntl
import os
import shutil
import socket
import subprocess
import tempfile
import threading
import time
from pathlib import Path
from types import TracebackType

from golden.fixed import link_q as L

REPO = Path(__file__).resolve().parents[2]
ELF = REPO / "build" / "fw" / "stm32f405" / "pfcw.elf"


class QemuError(RuntimeError):
    """QEMU or the firmware did not behave (missing tool, no READY, no FRAME_ACK, no exit)."""


def tools_missing() -> list[str]:
    return [t for t in ("qemu-system-arm", "arm-none-eabi-gcc") if shutil.which(t) is None]


def make_target(goal: str = "target", build: Path | None = None,
                extra_cflags: str = "") -> subprocess.CompletedProcess[str]:
    """`make -C firmware <goal>` for the target build, one builder at a time (pytest -n 2 runs the QEMU and the
    no-float tests side by side, and both build into build/fw/stm32f405); build: another BUILD folder (its ELF
    is build/stm32f405/pfcw.elf), extra_cflags: TGT_EXTRA_CFLAGS (test builds)."""
    lock_path = REPO / "build" / "fw" / "stm32f405.lock"
    lock_path.parent.mkdir(parents=True, exist_ok=True)
    cmd = ["make", "-C", str(REPO / "firmware"), f"BUILD={build or REPO / 'build' / 'fw'}", goal]
    if extra_cflags:
        cmd.insert(-1, f"TGT_EXTRA_CFLAGS={extra_cflags}")
    with open(lock_path, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return subprocess.run(cmd, capture_output=True, text=True, check=False)


def build_target() -> Path:
    r = make_target("target")
    if r.returncode != 0:
        raise QemuError(f"make -C firmware target failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return ELF


class _Reader(threading.Thread):
    """Everything that arrives on a socket, until EOF."""

    def __init__(self, sock: socket.socket) -> None:
        super().__init__(daemon=True)
        self.sock = sock
        self.data = bytearray()
        self.cond = threading.Condition()
        self.eof = False

    def run(self) -> None:
        while True:
            try:
                b = self.sock.recv(65536)
            except OSError:
                b = b""
            with self.cond:
                if not b:
                    self.eof = True
                    self.cond.notify_all()
                    return
                self.data += b
                self.cond.notify_all()

    def wait_for(self, pred: object, timeout: float) -> bool:
        end = time.monotonic() + timeout
        with self.cond:
            while not pred(bytes(self.data)):  # type: ignore[operator]
                left = end - time.monotonic()
                if left <= 0 or self.eof:
                    return bool(pred(bytes(self.data)))  # type: ignore[operator]
                self.cond.wait(min(left, 0.1))
        return True


class QemuFirmware:
    def __init__(self, elf: Path | None = None, *, icount: bool = False, build: bool = True,
                 timeout_s: float = 60.0) -> None:
        missing = tools_missing()
        if missing:
            raise QemuError(f"missing {', '.join(missing)} (apt-get install gcc-arm-none-eabi "
                            f"libnewlib-arm-none-eabi qemu-system-arm; make setup does it)")
        self.elf = elf or (build_target() if build else ELF)
        self.timeout_s = timeout_s
        self.tmp = tempfile.mkdtemp(prefix="pfcw-qemu-")
        self.paths = {n: os.path.join(self.tmp, f"{n}.sock") for n in ("link", "hmi")}
        cmd = ["qemu-system-arm", "-M", "netduinoplus2", "-display", "none", "-monitor", "none",
               "-kernel", str(self.elf), "-semihosting-config", "enable=on,target=native"]
        if icount:
            cmd += ["-icount", "shift=0"]
        for n, p in self.paths.items():
            cmd += ["-chardev", f"socket,id={n},path={p},server=on,wait=on"]
        cmd += ["-serial", "chardev:link", "-serial", "chardev:hmi"]
        self.cmd = cmd
        self.proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.socks: dict[str, socket.socket] = {}
        for n in ("link", "hmi"):  # QEMU opens and waits on them in command-line order
            self.socks[n] = self._connect(self.paths[n])
        self.link = _Reader(self.socks["link"])
        self.hmi = _Reader(self.socks["hmi"])
        self.link.start()
        self.hmi.start()
        self.ready: dict[str, int] | None = None
        self.exit_code: int | None = None

    def _connect(self, path: str) -> socket.socket:
        end = time.monotonic() + 10.0
        while True:
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                s.connect(path)
                return s
            except (FileNotFoundError, ConnectionRefusedError):
                s.close()
                if self.proc.poll() is not None or time.monotonic() > end:
                    err = self.proc.stderr.read().decode(errors="replace") if self.proc.stderr else ""
                    raise QemuError(f"QEMU did not open {path}: {err}") from None
                time.sleep(0.02)

    def replies(self) -> list[tuple[int, int, dict[str, int]] | None]:
        return L.split_replies(bytes(self.link.data))

    def hmi_bytes(self) -> bytes:
        return bytes(self.hmi.data)

    def wait_ready(self, timeout_s: float = 10.0) -> dict[str, int]:
        def has_ready(d: bytes) -> bool:
            return any(r is not None and r[0] == L.T_READY for r in L.split_replies(d))
        if not self.link.wait_for(has_ready, timeout_s):
            raise QemuError("the firmware sent no READY")
        r = next(r for r in self.replies() if r is not None and r[0] == L.T_READY)
        self.ready = r[2]
        return r[2]

    def _acks(self, d: bytes) -> int:
        return sum(1 for r in L.split_replies(d) if r is not None and r[0] == L.T_FRAME_ACK)

    def send(self, data: bytes) -> None:
        self.socks["link"].sendall(data)

    def send_frames(self, chunks: list[bytes], window: int = 2) -> None:
        """Each chunk ends with a FRAME_END; at most `window` frames are sent ahead of their FRAME_ACKs."""
        base = self._acks(bytes(self.link.data))
        for i, chunk in enumerate(chunks):
            if i >= window:
                want = base + i - window + 1
                if not self.link.wait_for(lambda d, w=want: self._acks(d) >= w, self.timeout_s):
                    raise QemuError(f"no FRAME_ACK for frame {i - window} within {self.timeout_s} s")
            self.send(chunk)
        want = base + len(chunks)
        if not self.link.wait_for(lambda d: self._acks(d) >= want, self.timeout_s):
            raise QemuError("the last FRAME_ACKs did not come")

    def stop(self, seq: int = 0) -> int:
        self.send(L.put_frame(L.T_STOP, seq & 0xFF, L.pack(L.STOP, magic=L.STOP_MAGIC)))
        try:
            self.exit_code = self.proc.wait(self.timeout_s)
        except subprocess.TimeoutExpired:
            raise QemuError("the firmware did not exit after STOP") from None
        self.hmi.join(5.0)
        self.link.join(5.0)
        return self.exit_code

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(5.0)
        for s in self.socks.values():
            s.close()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self) -> QemuFirmware:
        return self

    def __exit__(self, t: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None) -> None:
        self.close()

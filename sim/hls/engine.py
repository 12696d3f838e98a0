"""Run the HLS C locator (hls/*.c) in C simulation on an RGB array.

`run_hls_locator(rgb, config, state)` returns the same files golden's `stage_files` gives (every stage tap in
its vector file format, and records.bin) and the next locator state, so any golden comparison or CLI path can
swap engines. The shared library is built with hls/Makefile on first use, and rebuilt when a source under
hls/ or the generated formats header is newer than it.
"""

from __future__ import annotations

import ctypes
import fcntl
import subprocess
from functools import cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from golden.locate import frame_monitor as FM
from golden.locate.config import LocatorConfig
from golden.locate.pipeline import LocatorState, check_frame

REPO = Path(__file__).resolve().parents[2]
HLS_DIR = REPO / "hls"
BUILD_DIR = REPO / "build" / "hls"
FORMATS_HEADER = REPO / "firmware" / "include" / "pfcw_formats.h"
LIBRARY = "libpl_hls.so"
CSIM = "pl_csim"


class HlsBuildError(RuntimeError):
    """hls/ did not build; the message carries the compiler output."""


class HlsLocatorError(ValueError):
    """The C locator refused its inputs; `status` is pl_sim_run's code (1 size, 2 registers, 3 argument)."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


def _sources() -> list[Path]:
    return [*HLS_DIR.glob("*.c"), *HLS_DIR.glob("*.h"), HLS_DIR / "Makefile", FORMATS_HEADER]


def _stale(build_dir: Path) -> bool:
    outputs = [build_dir / LIBRARY, build_dir / CSIM]
    if not all(p.is_file() for p in outputs):
        return True
    newest = max(p.stat().st_mtime for p in _sources())
    return min(p.stat().st_mtime for p in outputs) < newest


def build(build_dir: Path = BUILD_DIR, force: bool = False) -> Path:
    """Build the csim executable and the shared library into build_dir if stale; returns build_dir."""
    build_dir.mkdir(parents=True, exist_ok=True)
    # one builder at a time (pytest -n 2 starts two sessions at once)
    with open(build_dir / ".build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if force or _stale(build_dir):
            r = subprocess.run(["make", "-C", str(HLS_DIR), f"BUILD={build_dir}", *(["-B"] if force else [])],
                               capture_output=True, text=True, check=False)
            if r.returncode != 0:
                raise HlsBuildError(f"make -C hls failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return build_dir


def csim_executable() -> Path:
    return build() / CSIM


@cache
def _library() -> ctypes.CDLL:
    lib = ctypes.CDLL(str(build() / LIBRARY))
    u8p, u32p, i32p = ctypes.POINTER(ctypes.c_uint8), ctypes.POINTER(ctypes.c_uint32), ctypes.POINTER(ctypes.c_int32)
    lib.pl_sim_run.argtypes = [u8p, ctypes.c_uint32, ctypes.c_uint32, u32p, ctypes.c_uint32, ctypes.c_uint32,
                               ctypes.c_int32, u32p, i32p, u8p, u8p, ctypes.c_uint32, u32p, ctypes.c_char_p,
                               ctypes.c_uint32]
    lib.pl_sim_run.restype = ctypes.c_int
    lib.pl_sim_monitor_words.argtypes = [u32p, u32p]
    lib.pl_sim_monitor_words.restype = None
    lib.pl_sim_monitor_reset.argtypes = []
    lib.pl_sim_monitor_reset.restype = None
    for name in ("pl_sim_tap_file", "pl_sim_field_name"):
        getattr(lib, name).argtypes = [ctypes.c_uint32]
        getattr(lib, name).restype = ctypes.c_char_p
    for name in ("pl_sim_tap_count", "pl_sim_reg_words", "pl_sim_msg_bytes_max"):
        getattr(lib, name).restype = ctypes.c_uint32
    return lib


def tap_files() -> list[str]:
    """Tap file names in the order of the C library's planes."""
    lib = _library()
    return [lib.pl_sim_tap_file(i).decode() for i in range(lib.pl_sim_tap_count())]


def register_words() -> int:
    """Words in the C side's register image."""
    return int(_library().pl_sim_reg_words())


def register_fields() -> list[str]:
    """The C side's register fields, in its order."""
    lib, out = _library(), []
    while (name := lib.pl_sim_field_name(len(out))) is not None:
        out.append(name.decode())
    return out


def _run(rgb: NDArray[np.uint8], words: list[int], state: LocatorState,
         taps: NDArray[np.uint8] | None) -> tuple[bytes, LocatorState]:
    lib = _library()
    h, w = rgb.shape[:2]
    src = np.ascontiguousarray(rgb)
    regs = (ctypes.c_uint32 * len(words))(*words)
    cap = lib.pl_sim_msg_bytes_max()
    msg = (ctypes.c_uint8 * cap)()
    msg_len, frame_out, prev_out = ctypes.c_uint32(), ctypes.c_uint32(), ctypes.c_int32()
    err = ctypes.create_string_buffer(512)
    prev = -1 if state.prev_mean_edge is None else state.prev_mean_edge
    u8p = ctypes.POINTER(ctypes.c_uint8)
    tap_ptr = taps.ctypes.data_as(u8p) if taps is not None else None
    rc = lib.pl_sim_run(src.ctypes.data_as(u8p), w, h, regs, len(words), state.frame_number, prev,
                        ctypes.byref(frame_out), ctypes.byref(prev_out), tap_ptr, msg, cap, ctypes.byref(msg_len),
                        err, len(err))
    if rc != 0:
        raise HlsLocatorError(rc, err.value.decode())
    return bytes(msg[:msg_len.value]), LocatorState(frame_out.value, prev_out.value)


def _pgm(plane: NDArray[np.uint8]) -> bytes:
    h, w = plane.shape
    return f"P5\n{w} {h}\n255\n".encode() + plane.tobytes()


def _pbm(plane: NDArray[np.uint8]) -> bytes:
    h, w = plane.shape
    return f"P4\n{w} {h}\n".encode() + np.packbits(plane, axis=1).tobytes()


def run_hls_locator(rgb: NDArray[np.uint8], config: LocatorConfig | None = None,
                    state: LocatorState | None = None) -> tuple[dict[str, bytes], LocatorState]:
    """Every stage tap (vector file name -> bytes, as golden.vectors.stage_files) and records.bin of one
    frame, and the state after it."""
    rgb = check_frame(rgb)
    cfg = LocatorConfig() if config is None else config
    st = LocatorState() if state is None else state
    h, w = rgb.shape[:2]
    names = tap_files()
    planes = np.empty((len(names), h, w), np.uint8)
    msg, new_state = _run(rgb, cfg.to_words(), st, planes)
    files = {n: _pgm(p) if n.endswith(".pgm") else _pbm(p) for n, p in zip(names, planes, strict=True)}
    files["records.bin"] = msg
    return files, new_state


def hls_records_bytes(rgb: NDArray[np.uint8], config: LocatorConfig | None = None,
                      state: LocatorState | None = None, words: list[int] | None = None) -> tuple[bytes, LocatorState]:
    """Only the wire bytes (no taps: the fast path). `words` overrides the register image, unchecked, so
    that tests can hand the C side images golden would refuse."""
    rgb = check_frame(rgb)
    regs = (LocatorConfig() if config is None else config).to_words() if words is None else list(words)
    return _run(rgb, regs, LocatorState() if state is None else state, None)


def read_monitor() -> FM.VideoStatus:
    """The HLS frame monitor's status after the last frame run in this process (its MONITOR and SIGNATURE
    registers), as FRAME_END's video fields; NONE before any frame ended or was aborted since reset_monitor."""
    mon, sig = ctypes.c_uint32(), ctypes.c_uint32()
    _library().pl_sim_monitor_words(ctypes.byref(mon), ctypes.byref(sig))
    return FM.from_registers(mon.value, sig.value)


def reset_monitor() -> None:
    """The monitor's reset (a new camera stream in this process)."""
    _library().pl_sim_monitor_reset()

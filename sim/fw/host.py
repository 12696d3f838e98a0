"""The firmware's portable core built for this machine (firmware/Makefile `host`), loaded with ctypes.

`library()` builds build/fw/host/libpfcw.so when any firmware source, header or the Makefile is newer, then
loads it once per process. Argument and result types are declared by the caller (each test module declares
the functions it drives), so this module knows nothing of the modules inside.
"""

from __future__ import annotations

import ctypes
import fcntl
import subprocess
from functools import cache
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
FW_DIR = REPO / "firmware"
BUILD_DIR = REPO / "build" / "fw"


class FirmwareBuildError(RuntimeError):
    """firmware/ did not build; the message carries the compiler output."""


def _sources() -> list[Path]:
    return [*FW_DIR.glob("src/*.[ch]"), *FW_DIR.glob("include/*.h"), FW_DIR / "Makefile"]


def build(variant: str = "host", force: bool = False) -> Path:
    """Build a variant (`host` or `host-san`) if stale; returns the path of its libpfcw.so."""
    out = BUILD_DIR / variant / "libpfcw.so"
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / ".build.lock", "w") as lock:  # pytest -n 2: one builder at a time
        fcntl.flock(lock, fcntl.LOCK_EX)
        stale = not out.is_file() or out.stat().st_mtime < max(p.stat().st_mtime for p in _sources())
        if force or stale:
            r = subprocess.run(["make", "-C", str(FW_DIR), f"BUILD={BUILD_DIR}", variant, *(["-B"] if force else [])],
                               capture_output=True, text=True, check=False)
            if r.returncode != 0:
                raise FirmwareBuildError(f"make -C firmware {variant} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return out


@cache
def library() -> ctypes.CDLL:
    """The host build, loaded (declare argtypes/restype on the functions you call)."""
    return ctypes.CDLL(str(build("host")))

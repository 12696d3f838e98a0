"""The HLS frame monitor (hls/frame_monitor.c, called by the HLS top beside the grey stage) in C simulation
against golden/locate/frame_monitor.py: the MONITOR and SIGNATURE words after each frame hold golden's
monitor() on random and rendered frames (sizes down to 1 x 1, the widest frame, black and white), golden's
aborted status for a frame the core refuses; its parts (the 24-bit CRC update, the 8-step divide) against
zlib and floor division."""

from __future__ import annotations

import ctypes
import zlib

import numpy as np
import pytest

from golden.camera import preset
from golden.formats import TABLE
from golden.locate import frame_monitor as FM
from golden.locate.config import LocatorConfig
from golden.locate.pipeline import LocatorState, records_bytes
from sim.hls.engine import HlsLocatorError, _library, hls_records_bytes
from sim.scene import Effects, Scene, Vehicle, render


@pytest.fixture(scope="module")
def lib() -> ctypes.CDLL:
    lib = _library()
    u32p = ctypes.POINTER(ctypes.c_uint32)
    lib.pl_sim_monitor_words.argtypes = [u32p, u32p]
    lib.pl_sim_monitor_words.restype = None
    lib.pl_sim_monitor_reset.argtypes = []
    lib.pl_sim_monitor_reset.restype = None
    lib.pl_mon_crc_pixel.argtypes = [ctypes.c_uint32, ctypes.c_uint8, ctypes.c_uint8, ctypes.c_uint8]
    lib.pl_mon_crc_pixel.restype = ctypes.c_uint32
    lib.pl_mon_divide.argtypes = [ctypes.c_uint32, ctypes.c_uint32]
    lib.pl_mon_divide.restype = ctypes.c_uint8
    lib.pl_sim_monitor_reset()
    return lib


def _field(word: int, name: str) -> int:
    f = TABLE.field(name)
    return (word & f.mask) >> f.lsb


def status(lib: ctypes.CDLL) -> tuple[FM.VideoStatus, int]:
    """The registers as FRAME_END's video fields, and mon_frames."""
    mon, sig = ctypes.c_uint32(), ctypes.c_uint32()
    lib.pl_sim_monitor_words(ctypes.byref(mon), ctypes.byref(sig))
    m = mon.value
    video = (FM.MONITOR if _field(m, "mon_valid") else 0) | (FM.ABORTED if _field(m, "mon_aborted") else 0)
    return FM.VideoStatus(video, _field(m, "mon_luma"), _field(sig.value, "mon_signature")), _field(m, "mon_frames")


def test_crc_pixel_is_zlibs_crc_of_the_three_bytes(lib: ctypes.CDLL) -> None:
    rng = np.random.default_rng(1)
    for _ in range(2000):
        r, g, b = (int(v) for v in rng.integers(0, 256, 3))
        prev = int(rng.integers(0, 2**32))
        # zlib.crc32(data, value): the register before the pixel is ~value (init and final xor 0xFFFFFFFF)
        want = ~zlib.crc32(bytes([r, g, b]), ~prev & 0xFFFFFFFF) & 0xFFFFFFFF
        assert lib.pl_mon_crc_pixel(prev, r, g, b) == want


def test_divide_is_floor_over_the_whole_range(lib: ctypes.CDLL) -> None:
    rng = np.random.default_rng(2)
    n_max = TABLE.param("MAX_WIDTH") * TABLE.param("MAX_HEIGHT")  # the largest frame: the widest sum
    cases = [(0, 1), (255, 1), (254, 1), (255 * n_max, n_max), (255 * n_max - 1, n_max), (n_max - 1, n_max)]
    for _ in range(5000):
        n = int(rng.integers(1, n_max + 1))
        cases.append((int(rng.integers(0, 255 * n + 1)), n))
    for s, n in cases:
        assert lib.pl_mon_divide(s, n) == s // n, (s, n)


def rendered() -> list[np.ndarray]:
    out = []
    for range_m, seed, effects in ((10.0, 1, {}), (25.0, 2, {"night": True})):
        fr = render(Scene(camera=preset("eyeq3"), vehicles=(Vehicle(range_m, plate_text="A123456"),),
                          effects=Effects(noise_sigma=2.0, **effects), seed=seed))
        out.append(fr.image)
    return out


def test_monitor_words_are_golden_after_each_frame(lib: ctypes.CDLL) -> None:
    lib.pl_sim_monitor_reset()
    assert status(lib) == (FM.NONE, 0), "reset: no status"
    rng = np.random.default_rng(3)
    frames = [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for w, h in [(24, 16), (1, 1), (1, 7), (9, 1),
                                                                           (4096, 4), (33, 17)]]
    frames += [np.zeros((16, 24, 3), np.uint8), np.full((48, 64, 3), 255, np.uint8), *rendered()]
    for k, f in enumerate(frames, start=1):
        hls_records_bytes(f)
        assert status(lib) == (FM.monitor(f), k), f"frame {k} {f.shape}"


def test_records_stay_golden_beside_the_monitor(lib: ctypes.CDLL) -> None:
    state = LocatorState()
    for f in rendered():
        want, next_state = records_bytes(f, LocatorConfig(), state)
        got, got_state = hls_records_bytes(f, LocatorConfig(), state)
        assert (got, got_state) == (want, next_state)
        state = next_state


def test_refused_frame_is_an_aborted_frame(lib: ctypes.CDLL) -> None:
    """A frame the core refuses (bad register image here; in the RTL a refused FRAME_SIZE): golden's aborted
    status, counted; the next frame is monitored again; the repeated frame repeats its signature."""
    lib.pl_sim_monitor_reset()
    f = np.random.default_rng(4).integers(0, 256, (12, 20, 3), dtype=np.uint8)
    hls_records_bytes(f)
    assert status(lib) == (FM.monitor(f), 1)
    bad = LocatorConfig().to_words()
    bad[0] |= 1 << 31  # a stray bit: PL_BAD_REGISTERS
    with pytest.raises(HlsLocatorError):
        hls_records_bytes(f, words=bad)
    assert status(lib) == (FM.ABORTED_FRAME, 2)
    hls_records_bytes(f)
    hls_records_bytes(f)
    assert status(lib) == (FM.monitor(f), 4)


def test_engine_read_monitor_is_golden_after_the_fast_path() -> None:
    """What the co-simulation's HLS engine reads after each frame (no taps) is golden's status."""
    from sim.hls import engine as E
    rng = np.random.default_rng(7)
    E.reset_monitor()
    assert E.read_monitor() == FM.NONE
    for shape in ((48, 64, 3), (1, 1, 3), (30, 17, 3)):
        f = rng.integers(0, 256, shape, dtype=np.uint8)
        E.hls_records_bytes(f)
        assert E.read_monitor() == FM.monitor(f), shape

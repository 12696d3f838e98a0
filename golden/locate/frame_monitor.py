"""The FPGA side's frame monitor: per camera frame the video status FRAME_END carries to the DSP
(docs/dsp-link.md, "Video status"; golden/formats/dsp/link.yaml link_frame_end, link_video).

- aborted: the locator aborted the frame (a line packet of the wrong length, too many or too few lines:
  docs/registers.md ERRORS); the monitor then reports nothing else (luma and signature 0).
- mean_luma: floor of the mean of the grey image (stage 1, golden/locate/grey.py) over the frame: a covered lens
  or a dark sensor gives a black frame.
- signature: CRC-32 (zlib, the link's CRC) of the frame's RGB888 bytes row by row: a frozen camera or a stuck
  frame buffer repeats it exactly, any changed pixel changes it (sensor noise makes two live frames differ).

This is the specification of the FPGA side's monitor, which the RTL and the HLS C implement bit for bit:
rtl/pl_frame_monitor.v beside the grey stage of rtl/pl_top.v (a luma adder and a pixel counter, a CRC-32 over
the three bytes of a pixel per clock, an 8-step divide for the mean at the frame's end) and
hls/frame_monitor.c in the HLS top, with the status in the read-only registers MONITOR and SIGNATURE
(docs/registers.md; MONITOR's bits 1..0 are the link_video bits). sim/rtl/engine.read_monitor gives the RTL's
status per harness frame as a VideoStatus. The co-simulation's packer (sim/cosim/chain.py) still calls this
function for every FPGA engine until it takes the engine's status instead (docs/cosim.md "Faults").
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from golden.formats import TABLE
from golden.locate.grey import grey

_V = TABLE.enum("link_video")
MONITOR, ABORTED = _V.value("monitor"), _V.value("aborted")


@dataclass(frozen=True)
class VideoStatus:
    """FRAME_END's video, mean_luma and signature fields."""

    video: int
    mean_luma: int
    signature: int

    def fields(self) -> dict[str, int]:
        return {"video": self.video, "mean_luma": self.mean_luma, "signature": self.signature}


NONE = VideoStatus(0, 0, 0)  # no monitor: the DSP makes no video checks
ABORTED_FRAME = VideoStatus(MONITOR | ABORTED, 0, 0)


def monitor(rgb: NDArray[np.uint8]) -> VideoStatus:
    """The status of a well-formed frame, (H, W, 3) RGB888."""
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8 or rgb.size == 0:
        raise ValueError(f"frame must be a non-empty H x W x 3 uint8 array, got {rgb.shape} {rgb.dtype}")
    h, w = rgb.shape[:2]
    luma = int(grey(rgb).sum(dtype=np.uint64)) // (h * w)
    return VideoStatus(MONITOR, luma, zlib.crc32(np.ascontiguousarray(rgb).data))


def from_registers(monitor_word: int, signature_word: int) -> VideoStatus:
    """The status the RTL and HLS monitors latch in their MONITOR and SIGNATURE registers, as FRAME_END's
    fields (MONITOR's mon_valid and mon_aborted are the link_video bits)."""
    def field(word: int, name: str) -> int:
        f = TABLE.field(name)
        return (word & f.mask) >> f.lsb

    valid, aborted = field(monitor_word, "mon_valid"), field(monitor_word, "mon_aborted")
    video = (MONITOR if valid else 0) | (ABORTED if aborted else 0)
    return VideoStatus(video, field(monitor_word, "mon_luma"), field(signature_word, "mon_signature"))

"""Bit-exact twin of rtl/boards/common/tpg_plates.v: the board's test pattern, frame by frame.

    background  grey g = 48 + 2 * (((x >> 3) ^ (y >> 3)) & 7) in 8 x 8 blocks; RGB = (g, g + 4, g + 8)
    plate A     light (224, 224, 216), a_chars characters, a_h rows, top row a_y; left column a_x0 in frame
                0, then a_dx further right each frame, back to a_x0 when it would pass a_xmax
    plate B     yellow (232, 200, 40), b_chars characters, b_h rows, fixed at (b_x, b_y); A over B
    characters  dark (24, 24, 32) strokes one pixel wide in cells of 8 columns (5 glyph + 3 gap) inside a
                3-pixel margin: a plate is 8 * chars + 3 columns wide; character c shows glyph c & 3 (H, E, 1,
                O) over the text line of plate height - 6 rows

`TpgParams` holds the Verilog parameters of tpg_plates / ulx3s_top by the same names (upper case there);
`BOARD` is ulx3s_top's defaults (640 x 480, checked against the Verilog by tests/test_rtl_board.py) and
`SIM` the small frame the board test simulates.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import NDArray

LIGHT = (224, 224, 216)
YELLOW = (232, 200, 40)
DARK = (24, 24, 32)


@dataclass(frozen=True)
class TpgParams:
    frame_w: int = 640
    frame_h: int = 480
    a_chars: int = 7
    a_h: int = 17
    a_y: int = 200
    a_x0: int = 40
    a_xmax: int = 540
    a_dx: int = 4
    b_chars: int = 5
    b_h: int = 13
    b_x: int = 400
    b_y: int = 330

    def __post_init__(self) -> None:
        if not (1 <= self.frame_w <= 8191 and 1 <= self.frame_h <= 8191):
            raise ValueError(f"frame size {self.frame_w} x {self.frame_h} outside 1..8191")
        if min(self.a_chars, self.b_chars) < 1 or min(self.a_h, self.b_h) < 7:
            raise ValueError("plates need at least 1 character and 7 rows")
        if self.a_xmax < self.a_x0 or self.a_dx < 0:
            raise ValueError("plate A needs a_x0 <= a_xmax and a_dx >= 0")

    def verilog_parameters(self) -> dict[str, int]:
        """The ulx3s_top parameters (FRAME_W, A_CHARS, ...) for this pattern."""
        return {k.upper(): v for k, v in asdict(self).items()}

    def plate_a_x(self, frame: int) -> int:
        """Plate A's left column in frame `frame` (0 = the first frame after reset)."""
        x = self.a_x0
        for _ in range(frame):
            x = x + self.a_dx if x + self.a_dx <= self.a_xmax else self.a_x0
        return x


BOARD = TpgParams()
SIM = TpgParams(frame_w=128, frame_h=48, a_chars=6, a_h=15, a_y=6, a_x0=8, a_xmax=70, a_dx=5,
                b_chars=4, b_h=11, b_x=80, b_y=30)


def _strokes(rx: NDArray[np.int64], ry: NDArray[np.int64], chars: int, ph: int) -> NDArray[np.bool_]:
    """Character strokes at plate-relative (rx, ry) (both >= 0 inside the plate)."""
    ux, vy = rx - 3, ry - 3
    ch = ph - 6
    in_text = (ux >= 0) & (ux < 8 * chars - 3) & (vy >= 0) & (vy < ch)
    u = ux & 7
    g = (ux >> 3) & 3
    top, mid, bot = vy == 0, vy == (ch >> 1), vy == ch - 1
    glyph = np.select([g == 0, g == 1, g == 2],
                      [(u == 0) | (u == 4) | mid, (u == 0) | top | mid | bot, u == 2],
                      (u == 0) | (u == 4) | top | bot)
    return in_text & (u < 5) & glyph


def render_frame(p: TpgParams, frame: int) -> NDArray[np.uint8]:
    """Frame `frame` of the pattern as (H, W, 3) RGB uint8."""
    y, x = np.mgrid[0:p.frame_h, 0:p.frame_w].astype(np.int64)
    g = 48 + 2 * (((x >> 3) ^ (y >> 3)) & 7)
    img = np.stack([g, g + 4, g + 8], axis=-1)
    xa = p.plate_a_x(frame)
    for x0, y0, chars, ph, colour in ((p.b_x, p.b_y, p.b_chars, p.b_h, YELLOW),
                                      (xa, p.a_y, p.a_chars, p.a_h, LIGHT)):
        rx, ry = x - x0, y - y0
        inside = (rx >= 0) & (rx < 8 * chars + 3) & (ry >= 0) & (ry < ph)
        dark = inside & _strokes(rx, ry, chars, ph)
        img[inside & ~dark] = colour
        img[dark] = DARK
    return img.astype(np.uint8)

"""Plate-contrast channels: one signed grey-level image in which the plate stands out from the body.

Grey alone is a poor choice for coloured plates (a blue plate on a grey bumper differs by ~30 levels in
grey, by ~140 in B - (R + G) / 2), so the DSP tries a few cheap channels, keeps the best, and turns it so
that the plate is the bright side:

  GREY          (R + 2G + B) / 4   white plates; the only channel of a grey input
  BLUE_YELLOW   B - (R + G) / 2    blue plates (high) and yellow plates (low, hence the sign flip)
  GREEN         G - (R + B) / 2    Chinese new-energy plates
  FLAT_BY       GREY + k * BLUE_YELLOW, k fitted so that the plate's two colours (background and
  FLAT_GREEN    GREY + k * GREEN    characters, hence also the rim line) map to one level

FLAT channels matter for accuracy: a Chinese plate has a white (or black) rim line about 2 mm inside its
edge, which a colour channel sees as surround; the band of plate colour outside it is a partial pixel on
50-300 px plates, so the border would come out at the rim, up to 2 px inside. With rim and characters at
the background level the border is one clean step. k is the regression slope of grey on the colour
channel over the plate interior, k = -cov / var: the two colour clusters lie on one line, and its slope is
the mix that makes them equal. k is negative where background and characters come in the same order in grey
and in the colour channel (black characters on green), positive otherwise (white on blue, black on yellow).

Score = (median(interior) - 80th percentile of the ROI frame, plate side up) * (1 - share of interior
pixels farther than half the contrast from the interior median) * weight.
- The percentile sees the most plate-like part of the surround: a FLAT channel makes a white body as bright
  as the plate, and a median over a frame that also holds a black grille would not notice.
- The share penalises channels in which characters remain.
- The weight is 2 for every channel built on colour: shadows, recesses and tyres are nearly neutral, so a
  colour channel keeps them on the surround side, while in grey a dark recess around a blue plate looks
  like more plate. Grey has to be twice as good to win (white plates, where colour has no contrast).
Levels are medians of regular subsamples (a 512-bin histogram in firmware), so the characters, well under
half of the interior, do not move them. All channels are shifts and adds on 8-bit inputs (int16 in
firmware, k in Q8).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np
from numpy.typing import NDArray

from golden.formats import TABLE
from golden.plate.linefit import median

# the level medians' target sample count: the firmware's and the fixed twin's (golden/formats/dsp/corners.yaml)
LEVEL_SAMPLES = float(TABLE.const("CORNERS_LEVEL_SAMPLES"))

F32 = NDArray[np.float32]


class Channel(IntEnum):
    GREY = 0
    BLUE_YELLOW = 1
    GREEN = 2
    FLAT_BY = 3
    FLAT_GREEN = 4


COLOUR_WEIGHT = 2.0  # a channel built on colour counts this much more than grey
SURROUND_PERCENTILE = 80.0  # the surround level a channel is scored against (plate side up)
_FLAT_BASE = {Channel.FLAT_BY: Channel.BLUE_YELLOW, Channel.FLAT_GREEN: Channel.GREEN}
_K_RANGE = (0.2, 5.0)  # |k| outside this is not a two-colour plate (k < 0: background and characters in the
# same order in grey and colour, e.g. black on green; |k| near 4: dark green characters on white)
_MIN_COLOUR_SPREAD = 8.0  # grey levels (std of the colour channel over the interior) needed to fit k


_WEIGHTS = {  # every channel is a fixed mix of R, G, B
    Channel.GREY: (0.25, 0.5, 0.25),
    Channel.BLUE_YELLOW: (-0.5, -0.5, 1.0),
    Channel.GREEN: (-0.5, 1.0, -0.5),
}


def channel_weights(channel: Channel, k: float = 0.0) -> NDArray[np.float32]:
    """The (R, G, B) weights of a channel; k is the mix of a FLAT channel."""
    if channel in _FLAT_BASE:
        return np.asarray(_WEIGHTS[Channel.GREY], np.float32) + np.float32(k) * np.asarray(
            _WEIGHTS[_FLAT_BASE[channel]], np.float32)
    return np.asarray(_WEIGHTS[channel], np.float32)


def channel_image(img: NDArray[np.uint8], channel: Channel, k: float = 0.0) -> F32:
    """A channel of an (H, W, 3) RGB or (H, W) grey image, as float32 grey levels; k is the mix of a FLAT
    channel."""
    if img.ndim != 3:
        if channel != Channel.GREY:
            raise ValueError(f"a grey image has only the GREY channel, not {channel.name}")
        return img.astype(np.float32)
    return img.astype(np.float32) @ channel_weights(channel, k)


@dataclass(frozen=True)
class ContrastChannel:
    channel: Channel
    sign: int  # +1 if the plate is brighter than its surround in `channel`, -1 otherwise
    plate_level: float  # median of the plate interior, sign applied (the plate is the bright side)
    surround_level: float  # median of the ROI's outer frame, sign applied
    mix: float = 0.0  # k of a FLAT channel
    score: float = 0.0

    def image(self, roi: NDArray[np.uint8]) -> F32:
        """sign * channel over the ROI: the plate is the bright side."""
        img = channel_image(roi, self.channel, self.mix)
        return img if self.sign > 0 else -img

    @property
    def contrast(self) -> float:
        return self.plate_level - self.surround_level


def rank_contrast_channels(roi: NDArray[np.uint8], inner: tuple[int, int, int, int],
                           frame_px: int) -> list[ContrastChannel]:
    """The candidate channels over the ROI, best score first (see the module docstring).

    inner = (r0, r1, c0, c1), inclusive rows and columns of the ROI that lie surely on the plate (the
    middle of the candidate box); frame_px is the thickness of the ROI border taken as the surround.
    """
    h, w = roi.shape[:2]
    r0, r1, c0, c1 = inner
    f = max(1, min(frame_px, (min(h, w) - 1) // 2))
    # levels from about LEVEL_SAMPLES samples each (a regular subsampling, as the firmware does)
    step_in = max(1, int(np.sqrt((r1 - r0 + 1) * (c1 - c0 + 1) / LEVEL_SAMPLES)))
    inner_px = roi[r0:r1 + 1:step_in, c0:c1 + 1:step_in]
    step_fr = max(1, int(np.sqrt(2 * f * (h + w) / LEVEL_SAMPLES)))
    strips = [roi[:f:step_fr, ::step_fr], roi[h - f::step_fr, ::step_fr],
              roi[f:h - f:step_fr, :f:step_fr], roi[f:h - f:step_fr, w - f::step_fr]]
    ring_px = np.concatenate([s_.reshape(-1, *roi.shape[2:]) for s_ in strips if s_.size])
    chans = [Channel.GREY] if roi.ndim == 2 else [Channel.GREY, Channel.BLUE_YELLOW, Channel.GREEN]
    samples = {ch: (channel_image(inner_px, ch).ravel(), channel_image(ring_px[:, None], ch).ravel())
               for ch in chans}
    cands: list[tuple[Channel, float, NDArray[np.float32], NDArray[np.float32]]] = [
        (ch, 0.0, *samples[ch]) for ch in chans]
    if roi.ndim == 3:
        g_in = samples[Channel.GREY][0].astype(np.float64)
        for flat, colour in _FLAT_BASE.items():
            x_in = samples[colour][0].astype(np.float64)
            var = float(x_in.var())
            if var < _MIN_COLOUR_SPREAD ** 2:
                continue
            k = -float(((g_in - g_in.mean()) * (x_in - x_in.mean())).mean()) / var
            if _K_RANGE[0] <= abs(k) <= _K_RANGE[1]:
                kk = np.float32(k)
                cands.append((flat, k, samples[Channel.GREY][0] + kk * samples[colour][0],
                              samples[Channel.GREY][1] + kk * samples[colour][1]))
    out = []
    for ch, k, inside, ring in cands:
        p, q = median(inside), median(ring)
        c = abs(p - q)
        sign = 1 if p >= q else -1
        # the score uses the most plate-like fifth of the surround: a white body next to the plate counts
        # against a channel in which white looks like plate, even if a black grille fills the rest
        oriented = sign * ring
        kq = min(oriented.size - 1, int(SURROUND_PERCENTILE / 100.0 * oriented.size))
        worst = float(np.partition(oriented, kq)[kq])
        far = float(np.mean(np.abs(inside - p) > 0.5 * c)) if c > 0 else 1.0
        weight = 1.0 if ch == Channel.GREY else COLOUR_WEIGHT
        score = max(0.0, sign * p - worst) * (1.0 - far) * weight
        out.append(ContrastChannel(ch, sign, sign * p, sign * q, k, score))
    out.sort(key=lambda c: -c.score)  # stable: grey, tried first, wins ties
    return out

"""Sub-pixel border points along scan lines, coarse to fine.

A scan line is a 1-D profile sampled from outside the plate inwards, in a channel where the plate is bright
(golden.plate.channels), after the characters have been closed away (golden.plate.morph).

Coarse: splits e of the scan line into "surround, then plate", scored by the two-box response
    h(e) = mean(p[e : e + L]) - mean(p[e - L : e])
at a scale L of about a fifth of the plate height. It compares the plate with its *local* surround (a
shadow band above a plate differs from the body below it), and each box averages over detail (a rim, a
darker band of the plate). The innermost strong split wins, not the strongest: a bright bumper, lamp or
chrome strip beyond a dark gap can out-score the plate's own border, but it lies farther out; and a split
only counts if its outer box looks like surround, so the edge of a character the closing left behind
(plate on both sides) does not.
Fine: in a band around the coarse position or the previous pass's line, the outermost local maximum of
the central difference (p[k+1] - p[k-1]) / 2 that is strong (a quarter of the strongest there, and above
an absolute floor) and leads into plate level (two samples on, or three, the profile is above the
plate/surround midpoint; the third for a rim line just inside the edge that the closing did not fill): the
plate's outer border, not a rim line or a darker band just inside it, is the edge the range
is measured on, while a step from the body onto a dark plate holder is not a border of the plate. Then the
centroid of the forward differences g[j] = p[j+1] - p[j] (at j + 1/2) over the run of positive ones
around it, at most `half_window` each side. For an unblurred, area-sampled step the centroid is exact (a
pixel of coverage f gives the differences f and 1 - f, whose centroid is the edge); for symmetric blur it
is unbiased. Firmware: g in int16, sums in int32, one division per point.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

F64 = NDArray[np.float64]
AHEAD_SLACK = 1  # "leads into plate level": two samples on, or one more (a thin rim line may follow the border)
Levels = NDArray[np.float32] | NDArray[np.int16]  # a channel image: float reference or int16 firmware


def sample_profiles(img: Levels, fixed: NDArray[np.intp], start: NDArray[np.intp], length: int,
                    vertical: bool, step: int) -> Levels:
    """Profiles of `length` samples: along columns `fixed` (vertical) or rows `fixed`, from index `start`
    moving by `step` (+1 or -1). Samples beyond the ROI repeat its border value, which creates no step."""
    h, w = img.shape
    k = start[:, None] + step * np.arange(length)[None, :]
    along, across = (h, w) if vertical else (w, h)
    if k.size and (k.min() < 0 or k.max() >= along):
        k = np.clip(k, 0, along - 1)
    if fixed.size and (fixed.min() < 0 or fixed.max() >= across):
        fixed = np.clip(fixed, 0, across - 1)
    return img[k, fixed[:, None]] if vertical else img[fixed[:, None], k]


def box_step(profiles: Levels, scale: int, lo: int, hi: int | NDArray[np.intp], rel: float = 0.6,
             outside_max: float = np.inf) -> tuple[NDArray[np.intp], F64]:
    """Per profile (outside first), the innermost split e in [lo, hi] (between samples e - 1 and e) at which
    the two-box response h(e) = mean(p[e : e + scale]) - mean(p[e - scale : e]) has a local maximum of at
    least rel times its largest value over [lo, hi] and the outer box's mean is <= outside_max (it looks
    like surround, not like more plate); returns e and h(e) (0 where no split qualifies).
    hi may differ per profile. Needs scale <= lo <= hi and hi + scale <= profile length."""
    n, length = profiles.shape
    his = np.broadcast_to(np.asarray(hi, dtype=np.intp), (n,))
    top = int(his.max()) if n else lo
    if not (1 <= scale <= lo <= int(his.min(initial=lo)) and top + scale <= length):
        raise ValueError(f"box_step: need 1 <= {scale} <= lo <= hi, hi + scale <= {length}; got {lo}, {hi}")
    c = np.zeros((n, length + 1))
    np.cumsum(profiles, axis=1, dtype=np.float64, out=c[:, 1:])
    e = np.arange(lo, top + 1)
    outside = (c[:, e] - c[:, e - scale]) / scale
    # one division of exact integer sums (int16 profiles): equal responses tie exactly, as in firmware
    resp = ((c[:, e + scale] - c[:, e]) - (c[:, e] - c[:, e - scale])) / scale
    valid = e[None, :] <= his[:, None]
    resp = np.where(valid, resp, -np.inf)
    peak = np.ones_like(resp, dtype=bool)
    peak[:, 1:] &= resp[:, 1:] >= resp[:, :-1]
    peak[:, :-1] &= resp[:, :-1] > resp[:, 1:]
    strong = peak & valid & (resp >= rel * resp.max(axis=1, keepdims=True)) & (outside <= outside_max)
    best = resp.shape[1] - 1 - np.argmax(strong[:, ::-1], axis=1)
    rows = np.arange(n)
    return e[best], np.where(strong[rows, best], resp[rows, best], 0.0)


def refine_step(profiles: Levels, expected: F64, radius: float, min_strength: float,
                inside_level: float = -np.inf, rel_strength: float = 0.25,
                half_window: int = 2) -> tuple[NDArray[np.bool_], F64]:
    """Sub-pixel border near an expected position (in samples from the profile start, which is outside the
    plate) on each profile: whether one was found and its position. The border is the outermost local
    maximum of the central difference within `radius` of the expected position among those reaching
    min_strength and rel_strength times the strongest one within the radius and leading into the plate:
    the profile two (or up to AHEAD_SLACK more) samples further in is >= inside_level (peaks on the
    profile's ends do not count)."""
    n, length = profiles.shape
    p = profiles.astype(np.float64)
    g = p[:, 1:] - p[:, :-1]  # g[:, j] sits at j + 1/2
    d = np.full((n, length), -np.inf)
    d[:, 1:-1] = 0.5 * (g[:, 1:] + g[:, :-1])  # d[:, k] sits at sample k
    k = np.arange(length)[None, :]
    peak = np.zeros((n, length), dtype=bool)
    peak[:, 2:-2] = (d[:, 2:-2] > d[:, 1:-3]) & (d[:, 2:-2] >= d[:, 3:-1])
    dist = np.abs(k - expected[:, None])
    ahead = np.full((n, length), -np.inf)
    ahead[:, :-2] = p[:, 2:]
    for extra in range(1, AHEAD_SLACK + 1):  # a thin rim line may follow the border: plate level a bit later
        ahead[:, :-2 - extra] = np.maximum(ahead[:, :-2 - extra], p[:, 2 + extra:])
    cand = np.where(peak & (dist <= radius) & (ahead >= inside_level), d, -np.inf)
    top = cand.max(axis=1)
    strong = cand >= np.maximum(min_strength, rel_strength * top)[:, None]
    i = np.argmax(strong, axis=1)
    rows = np.arange(n)
    found = strong[rows, i]
    # forward differences i - 1 (at i - 1/2) and i (at i + 1/2) straddle the peak sample i; grow the run
    # of positive ones outwards from them, at most half_window - 1 further on each side
    mg = g.shape[1]
    ii = np.clip(i, 1, mg - 1)
    pos = g > 0.0
    run = np.zeros_like(pos)
    run[rows, ii - 1] = pos[rows, ii - 1]
    run[rows, ii] = pos[rows, ii]
    grow_l, grow_r = run[rows, ii - 1].copy(), run[rows, ii].copy()
    for s in range(1, half_window):
        lk, rk = ii - 1 - s, ii + s
        grow_l &= (lk >= 0) & pos[rows, np.clip(lk, 0, mg - 1)]
        grow_r &= (rk <= mg - 1) & pos[rows, np.clip(rk, 0, mg - 1)]
        run[rows[grow_l], lk[grow_l]] = True
        run[rows[grow_r], rk[grow_r]] = True
    wgt = np.where(run, g, 0.0)
    total = wgt.sum(axis=1)
    found &= total > 0.0
    centre = (wgt * (np.arange(mg)[None, :] + 0.5)).sum(axis=1) / np.where(total > 0.0, total, 1.0)
    return found, np.where(found, centre, 0.0)

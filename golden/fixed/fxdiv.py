"""Wide normalised division, the bit-true twin of firmware/src/fxdiv.c (same names without the pfcw_ prefix).

fxmath.div_q needs |num| < 2^(62 - s) so that num << s stays inside int64. The pose solvers divide sums of
products (Q56 and wider) that do not leave that much headroom, so div_q_wide takes any int64 numerator: the C
runs a restoring long division on the magnitudes (one quotient bit per step, the remainder stays below the
divisor so doubling it never overflows uint64) and rounds on the final remainder. The result is the exact
quotient rounded, so the twin can state it on unbounded Python integers.
"""

from __future__ import annotations

from golden.fixed.fxmath import FX_DOMAIN, FxFlags, div_round, sat32


def div_q_wide(num: int, den: int, s: int, fl: FxFlags) -> int:
    """(num x 2^s) / den for any int64 num and den, s in 0..62: the exact quotient rounded to nearest, ties away
    from zero, saturated to int32 (FX_SATURATED); den == 0 -> 0 and FX_DIV_ZERO; s outside 0..62 -> 0, FX_DOMAIN."""
    if not 0 <= s <= 62:
        fl.set(FX_DOMAIN)
        return 0
    # div_round on the unbounded product is the exact rounded quotient; a quotient beyond int64 saturates there
    # first (FX_SATURATED) and sat32 then clamps it, as the C does in one step
    return sat32(div_round(num << s, den, fl), fl)

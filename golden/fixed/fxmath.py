"""Fixed-point primitives, the bit-true twin of firmware/src/fxmath.c (same names without the pfcw_ prefix).

Every primitive states its rounding and saturation. Flags are sticky: a primitive ORs FX_SATURATED,
FX_DIV_ZERO or FX_DOMAIN into the FxFlags it is given and never clears them, so a module runs a whole solve
and checks once (the Cortex-M Q flag works the same way). A flagged result is still a defined integer (the
clamped value, or 0), never a magic value: the flag, not the value, says it must not be used.

Python's >> is an arithmetic shift (floor), the same as gcc's >> on negative signed integers (C11 leaves it
implementation-defined; firmware/src/fxmath.c asserts it at compile time).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from golden.formats import TABLE

_FX = TABLE.enum("fx_status")
FX_OK = _FX.value("ok")
FX_SATURATED = _FX.value("saturated")
FX_DIV_ZERO = _FX.value("div_zero")
FX_DOMAIN = _FX.value("domain")

INT32_MIN, INT32_MAX = -(1 << 31), (1 << 31) - 1
INT64_MIN, INT64_MAX = -(1 << 63), (1 << 63) - 1


@dataclass
class FxFlags:
    """Sticky flags (pfcw_fx_flags_t): OR of FX_* values."""

    bits: int = FX_OK

    def set(self, flag: int) -> None:
        self.bits |= flag


def sat32(x: int, fl: FxFlags) -> int:
    """x clamped to int32; FX_SATURATED if it was outside."""
    if x > INT32_MAX:
        fl.set(FX_SATURATED)
        return INT32_MAX
    if x < INT32_MIN:
        fl.set(FX_SATURATED)
        return INT32_MIN
    return x


def sat64(x: int, fl: FxFlags) -> int:
    """x clamped to int64 (for sums of products that C accumulates with overflow checks)."""
    if x > INT64_MAX:
        fl.set(FX_SATURATED)
        return INT64_MAX
    if x < INT64_MIN:
        fl.set(FX_SATURATED)
        return INT64_MIN
    return x


def rshift_round(x: int, s: int) -> int:
    """x / 2^s rounded to nearest, ties towards +inf: (x + 2^(s-1)) >> s, on int64 (s in 0..62).

    x must satisfy x + 2^(s-1) <= INT64_MAX, which every caller's formats guarantee (|x| < 2^62)."""
    if s <= 0:
        return x
    return (x + (1 << (s - 1))) >> s


def mul_q(a: int, b: int, s: int, fl: FxFlags) -> int:
    """(a x b) / 2^s: int32 x int32 -> int64 product, rshift_round, saturated to int32."""
    return sat32(rshift_round(a * b, s), fl)


def div_round(num: int, den: int, fl: FxFlags) -> int:
    """num / den rounded to nearest, ties away from zero, on int64; den == 0 -> 0 with FX_DIV_ZERO.

    Computed on magnitudes (C: uint64), so INT64_MIN is fine for num and den."""
    if den == 0:
        fl.set(FX_DIV_ZERO)
        return 0
    n, d = abs(num), abs(den)
    q, r = divmod(n, d)
    if r >= d - r:  # 2r >= d without overflowing: the remainder is at least half the divisor
        q += 1
    return sat64(q if (num < 0) == (den < 0) else -q, fl)


def div_q(num: int, den: int, s: int, fl: FxFlags) -> int:
    """(num x 2^s) / den, rounded to nearest (ties away from zero), saturated to int32.

    num is int64 with |num| < 2^(62 - s), else FX_DOMAIN and 0 (the shift would overflow int64)."""
    if abs(num) >= 1 << (62 - s):
        fl.set(FX_DOMAIN)
        return 0
    return sat32(div_round(num << s, den, fl), fl)


def isqrt64(x: int, fl: FxFlags) -> int:
    """floor(sqrt(x)) for 0 <= x < 2^64 (uint64); x < 0 -> 0 with FX_DOMAIN."""
    if x < 0:
        fl.set(FX_DOMAIN)
        return 0
    return math.isqrt(x)


def sqrt_q(x: int, s: int, fl: FxFlags) -> int:
    """sqrt of a Q(s) value in Q(s): isqrt64(x << s), truncated (floor); x is int32 >= 0, s <= 32."""
    if x < 0:
        fl.set(FX_DOMAIN)
        return 0
    return isqrt64(x << s, fl)

"""Fixed-point angle primitives, the bit-true twin of firmware/src/fxtrig.c (same names without pfcw_).

atan2 by CORDIC in vectoring mode: the vector is first turned into the right half-plane (by pi, exactly), then
rotated by +-atan(2^-i), i = 0..FXTRIG_ITERATIONS-1, towards the x axis, summing the table's angles (Q30,
golden/formats/dsp/fxtrig.yaml). Each rotation is two arithmetic right shifts (floor) and two additions on
int64, so the vector's growth (the CORDIC gain, 1.647) stays inside int64 for inputs below 2^60. The shifts
floor, so the angle's error grows as the vector shortens: about 30 / |v| rad plus the table's 2^-31 per entry
(measured below 1e-7 rad for |v| >= 2^29; the tracker's plate normals are 2^30 long).
"""

from __future__ import annotations

from golden.fixed.fxmath import FX_DOMAIN, FxFlags
from golden.formats import TABLE

ITER = TABLE.const("FXTRIG_ITERATIONS")
PI_Q30 = 2 * TABLE.const("FXTRIG_HALF_PI_Q30")
ATAN_Q30 = tuple(TABLE.const(f"FXTRIG_ATAN_{i}") for i in range(ITER))
ANGLE_Q = TABLE.q("fxtrig_angle").frac_bits
INPUT_LIMIT = 1 << 60


def atan2_q30(y: int, x: int, fl: FxFlags) -> int:
    """atan2(y, x) in fxtrig_angle (Q30 rad, in [-pi, pi]) for integers of any common scale, |x|, |y| < 2^60.
    (0, 0) and inputs beyond the limit give 0 with FX_DOMAIN."""
    if (x == 0 and y == 0) or abs(x) >= INPUT_LIMIT or abs(y) >= INPUT_LIMIT:
        fl.set(FX_DOMAIN)
        return 0
    z = 0
    if x < 0:  # into the right half-plane: a rotation by pi is exact (negation)
        z = PI_Q30 if y >= 0 else -PI_Q30
        x, y = -x, -y
    for i in range(ITER):
        if y > 0:
            x, y, z = x + (y >> i), y - (x >> i), z + ATAN_Q30[i]
        elif y < 0:
            x, y, z = x - (y >> i), y + (x >> i), z - ATAN_Q30[i]
    return z


__all__ = ["ANGLE_Q", "ATAN_Q30", "PI_Q30", "atan2_q30"]

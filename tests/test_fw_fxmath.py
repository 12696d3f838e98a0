"""The fixed-point primitives: firmware/src/fxmath.c equals its twin golden/fixed/fxmath.py bit for bit, on
random arguments and on the edges of every range (where rounding, saturation and flags happen)."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

from golden.fixed import fxmath as fx
from sim.fw.harness import declare
from sim.fw.host import library

I32, I64, U64 = ctypes.c_int32, ctypes.c_int64, ctypes.c_uint64
FLAGS = ctypes.c_uint32
EDGES32 = [0, 1, -1, 2, -2, 3, -3, fx.INT32_MAX, fx.INT32_MIN, fx.INT32_MAX - 1, fx.INT32_MIN + 1, 1 << 15, -(1 << 15)]
EDGES64 = EDGES32 + [fx.INT64_MAX, fx.INT64_MIN, fx.INT64_MIN + 1, 1 << 62, -(1 << 62), (1 << 62) - 1]


@pytest.fixture(scope="module")
def c() -> ctypes.CDLL:
    lib = library()
    sig = {"pfcw_sat32": ([I64, ctypes.POINTER(FLAGS)], I32), "pfcw_rshift_round": ([I64, ctypes.c_int], I64),
           "pfcw_mul_q": ([I32, I32, ctypes.c_int, ctypes.POINTER(FLAGS)], I32),
           "pfcw_div_round": ([I64, I64, ctypes.POINTER(FLAGS)], I64),
           "pfcw_div_q": ([I64, I64, ctypes.c_int, ctypes.POINTER(FLAGS)], I32),
           "pfcw_isqrt64": ([U64], ctypes.c_uint32),
           "pfcw_sqrt_q": ([I32, ctypes.c_int, ctypes.POINTER(FLAGS)], I64)}
    return declare(lib, sig)


def _both(c_fn, py_fn, *args):  # type: ignore[no-untyped-def]
    """(C result, C flags) and (twin result, twin flags) of one call."""
    fl = FLAGS(0)
    got = c_fn(*args, ctypes.byref(fl))
    pf = fx.FxFlags()
    want = py_fn(*args, pf)
    return (got, fl.value), (want, pf.bits)


def _rand_i32(rng: np.random.Generator, n: int) -> list[int]:
    # log-uniform magnitudes: every bit length is as likely as any other
    bits = rng.integers(0, 32, n)
    return [int(v) for v in (rng.integers(0, 1 << 31, n) >> (31 - bits)) * rng.choice([-1, 1], n)]


def _rand_i64(rng: np.random.Generator, n: int) -> list[int]:
    bits = rng.integers(0, 64, n)
    mags = [int(rng.integers(0, 1 << 62)) * 2 + int(rng.integers(0, 2)) for _ in range(n)]
    return [max(fx.INT64_MIN, min(fx.INT64_MAX, (m >> (63 - b)) * s))
            for m, b, s in zip(mags, bits, rng.choice([-1, 1], n), strict=True)]


def test_mul_q_rounds_half_up_and_saturates(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(1)
    a, b = _rand_i32(rng, 4000) + EDGES32 * 13, _rand_i32(rng, 4000) + EDGES32 * 13
    shifts = [int(s) for s in rng.integers(0, 40, len(a))]
    for x, y, s in zip(a, b, shifts, strict=True):
        got, want = _both(c.pfcw_mul_q, fx.mul_q, x, y, s)
        assert got == want, (x, y, s)
    fl = fx.FxFlags()
    assert fx.mul_q(3, 1, 1, fl) == 2 and fx.mul_q(-3, 1, 1, fl) == -1 and fl.bits == fx.FX_OK  # ties up
    assert fx.mul_q(fx.INT32_MAX, fx.INT32_MAX, 0, fl) == fx.INT32_MAX and fl.bits == fx.FX_SATURATED


def test_div_round_is_nearest_ties_away_from_zero(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(2)
    nums, dens = _rand_i64(rng, 4000) + EDGES64 * 10, _rand_i64(rng, 4000) + EDGES64[::-1] * 10
    for n, d in zip(nums, dens, strict=True):
        got, want = _both(c.pfcw_div_round, fx.div_round, n, d)
        assert got == want, (n, d)
        if d and want[1] == fx.FX_OK:
            # within half a unit of the exact quotient, on the far side from zero at a tie
            assert abs(2 * (want[0] * d - n)) <= abs(d), (n, d)
    fl = fx.FxFlags()
    assert (fx.div_round(5, 2, fl), fx.div_round(-5, 2, fl), fx.div_round(7, -2, fl)) == (3, -3, -4)
    assert fx.div_round(fx.INT64_MIN, -1, fl) == fx.INT64_MAX and fl.bits == fx.FX_SATURATED
    fl = fx.FxFlags()
    assert fx.div_round(7, 0, fl) == 0 and fl.bits == fx.FX_DIV_ZERO


def test_div_q_flags_a_numerator_too_wide_for_its_shift(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(3)
    nums = _rand_i64(rng, 4000) + EDGES64 * 10
    dens = _rand_i32(rng, 4000) + EDGES64[::-1] * 10
    shifts = [int(s) for s in rng.integers(0, 40, len(nums))]
    for n, d, s in zip(nums, dens, shifts, strict=True):
        got, want = _both(c.pfcw_div_q, fx.div_q, n, d, s)
        assert got == want, (n, d, s)
    fl = fx.FxFlags()
    assert fx.div_q(1 << 40, 3, 30, fl) == 0 and fl.bits == fx.FX_DOMAIN
    fl = fx.FxFlags()
    assert fx.div_q(1, 3, 16, fl) == round(65536 / 3) and fl.bits == fx.FX_OK


def test_isqrt64_is_the_exact_floor(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(4)
    xs = [int(v) for v in rng.integers(0, 1 << 63, 3000, dtype=np.uint64)] + [(1 << 64) - 1, 0, 1, 2, 3, 4]
    xs += [k * k + d for k in (1 << 31, (1 << 32) - 1, 12345) for d in (-1, 0, 1) if 0 <= k * k + d < 1 << 64]
    for x in xs:
        assert c.pfcw_isqrt64(x) == math.isqrt(x) == fx.isqrt64(x, fx.FxFlags()), x


def test_sqrt_q_and_sat32_match(c: ctypes.CDLL) -> None:
    rng = np.random.default_rng(5)
    for x, s in zip(_rand_i32(rng, 3000) + EDGES32, [int(v) for v in rng.integers(0, 33, 3000 + len(EDGES32))],
                    strict=True):
        got, want = _both(c.pfcw_sqrt_q, fx.sqrt_q, x, s)
        assert got == want, (x, s)
    for x in _rand_i64(rng, 3000) + EDGES64:
        got, want = _both(c.pfcw_sat32, fx.sat32, x)
        assert got == want, x
    for x, s in zip(_rand_i64(rng, 2000), [int(v) for v in rng.integers(0, 62, 2000)], strict=True):
        x = max(min(x, (1 << 62) - 1), -(1 << 62))  # the stated range
        assert c.pfcw_rshift_round(x, s) == fx.rshift_round(x, s), (x, s)

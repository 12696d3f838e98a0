/* Fixed-point primitives; see pfcw_fxmath.h and the twin golden/fixed/fxmath.py. */
#include "pfcw_fxmath.h"

/* The twins rely on >> of a negative value being an arithmetic shift (floor), as gcc does. */
_Static_assert((-1 >> 1) == -1, "arithmetic right shift required");
_Static_assert((-3 >> 1) == -2, "arithmetic right shift required");

int32_t pfcw_sat32(int64_t x, pfcw_fx_flags_t *fl)
{
    if (x > INT32_MAX) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return INT32_MAX;
    }
    if (x < INT32_MIN) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return INT32_MIN;
    }
    return (int32_t)x;
}

int64_t pfcw_rshift_round(int64_t x, int s)
{
    if (s <= 0) {
        return x;
    }
    return (x + ((int64_t)1 << (s - 1))) >> s;
}

int32_t pfcw_mul_q(int32_t a, int32_t b, int s, pfcw_fx_flags_t *fl)
{
    return pfcw_sat32(pfcw_rshift_round((int64_t)a * (int64_t)b, s), fl);
}

static uint64_t magnitude(int64_t v)
{
    /* -(INT64_MIN) overflows int64; in uint64 it is exact */
    return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
}

int64_t pfcw_div_round(int64_t num, int64_t den, pfcw_fx_flags_t *fl)
{
    if (den == 0) {
        *fl |= PFCW_FX_STATUS_DIV_ZERO;
        return 0;
    }
    uint64_t n = magnitude(num);
    uint64_t d = magnitude(den);
    uint64_t q = n / d;
    uint64_t r = n % d;
    if (r >= d - r) { /* 2r >= d without overflowing */
        q++;
    }
    if ((num < 0) == (den < 0)) {
        if (q > (uint64_t)INT64_MAX) {
            *fl |= PFCW_FX_STATUS_SATURATED;
            return INT64_MAX;
        }
        return (int64_t)q;
    }
    if (q > (uint64_t)INT64_MAX + 1u) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return INT64_MIN;
    }
    return q == (uint64_t)INT64_MAX + 1u ? INT64_MIN : -(int64_t)q;
}

int32_t pfcw_div_q(int64_t num, int64_t den, int s, pfcw_fx_flags_t *fl)
{
    if (magnitude(num) >= ((uint64_t)1 << (62 - s))) {
        *fl |= PFCW_FX_STATUS_DOMAIN;
        return 0;
    }
    /* |num| < 2^(62-s): the shift stays inside int64; shift the magnitude to keep it defined for num < 0 */
    int64_t shifted = num < 0 ? -(int64_t)(magnitude(num) << s) : (int64_t)((uint64_t)num << s);
    return pfcw_sat32(pfcw_div_round(shifted, den, fl), fl);
}

uint32_t pfcw_isqrt64(uint64_t x)
{
    /* bit by bit, most significant result bit first: 32 iterations, no multiply, exact floor */
    uint64_t res = 0;
    uint64_t bit = (uint64_t)1 << 62;
    while (bit > x) {
        bit >>= 2;
    }
    while (bit != 0) {
        if (x >= res + bit) {
            x -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return (uint32_t)res;
}

int64_t pfcw_sqrt_q(int32_t x, int s, pfcw_fx_flags_t *fl)
{
    if (x < 0) {
        *fl |= PFCW_FX_STATUS_DOMAIN;
        return 0;
    }
    return (int64_t)pfcw_isqrt64((uint64_t)x << s);
}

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
    uint64_t q, r;
    /* the same floor quotient and remainder by the cheapest exact means: 32-bit division when both fit, the
     * 64/32 long division when the quotient fits 32 bits, else the 64-bit one (libgcc) */
    if ((d >> 32) == 0 && (n >> 32) < d) {
        uint32_t r32;
        if ((n >> 32) == 0) {
            q = (uint32_t)n / (uint32_t)d;
            r32 = (uint32_t)n - (uint32_t)q * (uint32_t)d;
        } else {
            q = pfcw_udiv64_32((uint32_t)(n >> 32), (uint32_t)n, (uint32_t)d, &r32);
        }
        r = r32;
    } else {
        q = n / d;
        r = n % d;
    }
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

/* floor(sqrt(x)) of x < 2^32 by Newton's iteration from above: r0 = ((x >> k) + 2^k) / 2 + 1 >= sqrt(x) (the
 * mean of x / 2^k and 2^k, k = half the bit length: at most 6 % high); while the next iterate is smaller the
 * current one is above floor(sqrt(x)), and the first that is not smaller is it (every iterate stays >= it) */
static uint32_t isqrt32(uint32_t x)
{
    if (x == 0) {
        return 0;
    }
    const int k = (32 - __builtin_clz(x)) / 2;
    uint32_t r = (((x >> k) + ((uint32_t)1 << k)) >> 1) + 1u; /* < 2^17: r + x / r < 2^18 */
    for (;;) {
        const uint32_t next = (r + x / r) >> 1;
        if (next >= r) {
            return r;
        }
        r = next;
    }
}

uint32_t pfcw_isqrt64(uint64_t x)
{
    if ((x >> 32) == 0) {
        return isqrt32((uint32_t)x);
    }
    /* Zimmermann's Karatsuba square root, one step on 16-bit digits: x 4^t (t = clz / 2) has its top two bits
     * not both zero; s' = isqrt of its top 32 bits (>= 2^30, so s' >= 2^15), r' the remainder (<= 2 s'); q, u
     * = divmod(r' 2^16 + a1, 2 s') taken as divmod((r' 2^15 + a1 / 2), s') (< 2^32); s = s' 2^16 + q, one
     * less if u 2^16 + a0 < q^2. floor(sqrt(x 4^t)) >> t = floor(sqrt(x)). */
    const int t = __builtin_clzll(x) >> 1;
    const uint64_t y = x << (2 * t);
    const uint32_t hi = (uint32_t)(y >> 32), a1 = (uint32_t)(y >> 16) & 0xFFFFu, a0 = (uint32_t)y & 0xFFFFu;
    const uint32_t s1 = isqrt32(hi), r1 = hi - s1 * s1;
    const uint32_t m = (r1 << 15) + (a1 >> 1);
    const uint32_t q = m / s1;
    const uint32_t u = ((m - q * s1) << 1) | (a1 & 1u); /* < 2 s' < 2^17 */
    uint64_t s = ((uint64_t)s1 << 16) + q;
    if ((((uint64_t)u << 16) | a0) < (uint64_t)q * q) {
        s--;
    }
    return (uint32_t)(s >> t);
}

int64_t pfcw_sqrt_q(int32_t x, int s, pfcw_fx_flags_t *fl)
{
    if (x < 0) {
        *fl |= PFCW_FX_STATUS_DOMAIN;
        return 0;
    }
    return (int64_t)pfcw_isqrt64((uint64_t)x << s);
}

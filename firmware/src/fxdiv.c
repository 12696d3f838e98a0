/* Wide normalised division; see pfcw_fxdiv.h and the twin golden/fixed/fxdiv.py. */
#include "pfcw_fxdiv.h"

static uint64_t magnitude(int64_t v)
{
    /* -(INT64_MIN) overflows int64; in uint64 it is exact */
    return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
}

int32_t pfcw_div_q_wide(int64_t num, int64_t den, int s, pfcw_fx_flags_t *fl)
{
    if (s < 0 || s > 62) {
        *fl |= PFCW_FX_STATUS_DOMAIN;
        return 0;
    }
    if (den == 0) {
        *fl |= PFCW_FX_STATUS_DIV_ZERO;
        return 0;
    }
    const int negative = (num < 0) != (den < 0);
    const uint64_t d = magnitude(den);
    /* the largest magnitude an int32 result may take: 2^31 - 1, or 2^31 when negative */
    const uint64_t limit = negative ? (uint64_t)1 << 31 : ((uint64_t)1 << 31) - 1u;
    uint64_t q = magnitude(num) / d;
    uint64_t r = magnitude(num) % d;
    if (q > limit) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return negative ? INT32_MIN : INT32_MAX;
    }
    /* long division in chunks: each step shifts the remainder left by as many bits k as it has free (r < d <=
     * 2^63 leaves at least one), takes the next k quotient bits with one native division, and keeps the
     * remainder; q << k is tested against the int32 limit first, so it never overflows */
    int left = s;
    while (left > 0 && r != 0) {
        /* k = min(left, leading zeros of r): r < 2^(64 - clz) and r < d <= 2^63, so k >= 1; one clz instead of
         * a bit-by-bit count (up to 62 shifts and compares a chunk) */
        const int z = __builtin_clzll(r);
        const int k = z < left ? z : left;
        if (q > (limit >> k)) {
            *fl |= PFCW_FX_STATUS_SATURATED;
            return negative ? INT32_MIN : INT32_MAX;
        }
        const uint64_t rs = r << k;
        q = (q << k) | (rs / d);
        r = rs % d;
        left -= k;
    }
    if (left > 0) { /* exact so far: the remaining bits are zeros */
        if (q > (limit >> left)) {
            *fl |= PFCW_FX_STATUS_SATURATED;
            return negative ? INT32_MIN : INT32_MAX;
        }
        q <<= left;
    }
    /* round to nearest, ties away from zero: 2r >= d, tested as r >= d - r so it cannot overflow */
    if (r >= d - r) {
        q++;
    }
    if (q > limit) {
        *fl |= PFCW_FX_STATUS_SATURATED;
        return negative ? INT32_MIN : INT32_MAX;
    }
    return negative ? (int32_t)(-(int64_t)q) : (int32_t)q;
}

/* Fixed-point primitives; the bit-true twin is golden/fixed/fxmath.py (same names without pfcw_).
 * Flags are sticky: each primitive ORs PFCW_FX_STATUS_* bits into *fl and never clears them. A flagged result
 * is a defined integer (the clamped value, or 0); the flag says it must not be used. */
#ifndef PFCW_FXMATH_H
#define PFCW_FXMATH_H

#include <stdint.h>

#include "pfcw_formats.h"

typedef uint32_t pfcw_fx_flags_t; /* OR of pfcw_fx_status_t values */

/* x clamped to int32 (FX_SATURATED if outside). */
int32_t pfcw_sat32(int64_t x, pfcw_fx_flags_t *fl);
/* x / 2^s, round to nearest, ties towards +inf, s in 0..62; needs x + 2^(s-1) <= INT64_MAX. */
int64_t pfcw_rshift_round(int64_t x, int s);
/* (a * b) / 2^s: int64 product, rshift_round, saturated to int32. */
int32_t pfcw_mul_q(int32_t a, int32_t b, int s, pfcw_fx_flags_t *fl);
/* num / den, round to nearest, ties away from zero; den == 0 -> 0 and FX_DIV_ZERO; saturates to int64. */
int64_t pfcw_div_round(int64_t num, int64_t den, pfcw_fx_flags_t *fl);
/* (num * 2^s) / den, round to nearest (ties away), saturated to int32; |num| >= 2^(62-s) -> 0, FX_DOMAIN. */
int32_t pfcw_div_q(int64_t num, int64_t den, int s, pfcw_fx_flags_t *fl);
/* floor(sqrt(x)) of a uint64. */
uint32_t pfcw_isqrt64(uint64_t x);
/* (hi 2^32 + lo) / d for hi < d (the quotient fits 32 bits), exact, with 32-bit divisions only (Knuth's
 * algorithm D on 16-bit digits, the divisor normalised; Hacker's Delight divlu); *rem the remainder. The 64/32
 * division the Cortex-M4 lacks: what div_round does when the quotient fits, and what corners.c inlines. */
static inline uint32_t pfcw_udiv64_32(uint32_t hi, uint32_t lo, uint32_t d, uint32_t *rem)
{
    const uint32_t b = 65536u;
    const int s = __builtin_clz(d); /* d > hi >= 0 */
    const uint32_t vn = d << s, vn1 = vn >> 16, vn0 = vn & 0xFFFFu;
    const uint32_t un32 = (hi << s) | ((lo >> 1) >> (31 - s)); /* lo >> (32 - s), defined for s = 0 */
    const uint32_t un10 = lo << s, un1 = un10 >> 16, un0 = un10 & 0xFFFFu;
    uint32_t q1 = un32 / vn1, rhat = un32 - q1 * vn1;
    while (q1 >= b || q1 * vn0 > b * rhat + un1) {
        q1--;
        rhat += vn1;
        if (rhat >= b) {
            break;
        }
    }
    const uint32_t un21 = un32 * b + un1 - q1 * vn; /* mod 2^32: the partial remainder is below vn */
    uint32_t q0 = un21 / vn1;
    rhat = un21 - q0 * vn1;
    while (q0 >= b || q0 * vn0 > b * rhat + un0) {
        q0--;
        rhat += vn1;
        if (rhat >= b) {
            break;
        }
    }
    const uint32_t q = q1 * b + q0;
    *rem = lo - q * d; /* the remainder is below d < 2^32: exact mod 2^32 */
    return q;
}
/* sqrt of a Q(s) int32 in Q(s): floor(sqrt(x * 2^s)), s in 0..32; x < 0 -> 0 and FX_DOMAIN. */
int64_t pfcw_sqrt_q(int32_t x, int s, pfcw_fx_flags_t *fl);

#endif /* PFCW_FXMATH_H */

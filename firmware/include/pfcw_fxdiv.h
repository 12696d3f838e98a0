/* Wide normalised division; the bit-true twin is golden/fixed/fxdiv.py (same names without pfcw_). */
#ifndef PFCW_FXDIV_H
#define PFCW_FXDIV_H

#include <stdint.h>

#include "pfcw_fxmath.h"

/* (num * 2^s) / den for any int64 num, den and s in 0..62: exact quotient, round to nearest, ties away from
 * zero, saturated to int32 (FX_SATURATED); den == 0 -> 0 and FX_DIV_ZERO; s outside 0..62 -> 0, FX_DOMAIN. */
int32_t pfcw_div_q_wide(int64_t num, int64_t den, int s, pfcw_fx_flags_t *fl);

#endif /* PFCW_FXDIV_H */

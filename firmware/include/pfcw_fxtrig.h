/* Fixed-point angle primitives; the bit-true twin is golden/fixed/fxtrig.py (same names without pfcw_). */
#ifndef PFCW_FXTRIG_H
#define PFCW_FXTRIG_H

#include <stdint.h>

#include "pfcw_fxmath.h"

/* atan2(y, x) in fxtrig_angle (Q30 rad, [-pi, pi]) by CORDIC, for |x|, |y| < 2^60 of any common scale;
 * (0, 0) or larger inputs give 0 and FX_DOMAIN. */
int64_t pfcw_atan2_q30(int64_t y, int64_t x, pfcw_fx_flags_t *fl);

#endif /* PFCW_FXTRIG_H */

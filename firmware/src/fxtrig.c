/* Fixed-point angle primitives; see pfcw_fxtrig.h and the twin golden/fixed/fxtrig.py. */
#include "pfcw_fxtrig.h"

#define ITER ((int)PFCW_FXTRIG_ITERATIONS)
#define LIMIT ((int64_t)1 << 60)

_Static_assert(PFCW_FXTRIG_ITERATIONS == 30, "the table below lists 30 entries");
_Static_assert(PFCW_FXTRIG_ATAN_0 < ((uint32_t)1 << 30), "atan(2^-i) in Q30 fits int32");

/* atan(2^-i) in Q30, from the formats table (golden/formats/dsp/fxtrig.yaml); every entry <= atan(1) < 2^30, so
 * int32 (half the flash of int64 entries) */
static const int32_t atan_q30[ITER] = {
    PFCW_FXTRIG_ATAN_0, PFCW_FXTRIG_ATAN_1, PFCW_FXTRIG_ATAN_2, PFCW_FXTRIG_ATAN_3, PFCW_FXTRIG_ATAN_4,
    PFCW_FXTRIG_ATAN_5, PFCW_FXTRIG_ATAN_6, PFCW_FXTRIG_ATAN_7, PFCW_FXTRIG_ATAN_8, PFCW_FXTRIG_ATAN_9,
    PFCW_FXTRIG_ATAN_10, PFCW_FXTRIG_ATAN_11, PFCW_FXTRIG_ATAN_12, PFCW_FXTRIG_ATAN_13, PFCW_FXTRIG_ATAN_14,
    PFCW_FXTRIG_ATAN_15, PFCW_FXTRIG_ATAN_16, PFCW_FXTRIG_ATAN_17, PFCW_FXTRIG_ATAN_18, PFCW_FXTRIG_ATAN_19,
    PFCW_FXTRIG_ATAN_20, PFCW_FXTRIG_ATAN_21, PFCW_FXTRIG_ATAN_22, PFCW_FXTRIG_ATAN_23, PFCW_FXTRIG_ATAN_24,
    PFCW_FXTRIG_ATAN_25, PFCW_FXTRIG_ATAN_26, PFCW_FXTRIG_ATAN_27, PFCW_FXTRIG_ATAN_28, PFCW_FXTRIG_ATAN_29,
};

int64_t pfcw_atan2_q30(int64_t y, int64_t x, pfcw_fx_flags_t *fl)
{
    if ((x == 0 && y == 0) || x >= LIMIT || x <= -LIMIT || y >= LIMIT || y <= -LIMIT) {
        *fl |= PFCW_FX_STATUS_DOMAIN;
        return 0;
    }
    int64_t z = 0;
    if (x < 0) { /* into the right half-plane: a rotation by pi is exact */
        z = y >= 0 ? 2 * (int64_t)PFCW_FXTRIG_HALF_PI_Q30 : -2 * (int64_t)PFCW_FXTRIG_HALF_PI_Q30;
        x = -x;
        y = -y;
    }
    for (int i = 0; i < ITER; i++) {
        /* arithmetic shifts (floor), as the twin's >>; fxmath.c asserts gcc's >> is one */
        int64_t xs = x >> i, ys = y >> i;
        if (y > 0) {
            x += ys;
            y -= xs;
            z += atan_q30[i];
        } else if (y < 0) {
            x -= ys;
            y += xs;
            z -= atan_q30[i];
        }
    }
    return z;
}

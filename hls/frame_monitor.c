/* The frame monitor beside the grey stage; mirrors rtl/pl_frame_monitor.v function by function (crc_pixel,
 * the running sums on ce, the 8-step divide, the latch, the abort) and rtl/pl_regs.v's register words.
 *
 * Widths: the sum of W * H greys is at most 255 * MAX_WIDTH * MAX_HEIGHT, the count at most
 * MAX_WIDTH * MAX_HEIGHT, and the divide's first divisor count << 7 at most 2^7 * MAX_WIDTH * MAX_HEIGHT:
 * all three fit 32 bits for the table's sizes (checked below), so no step wraps or saturates. */
#include "frame_monitor.h"

#if (255ull * PFCW_MAX_WIDTH * PFCW_MAX_HEIGHT > 0xFFFFFFFFull) || \
    (128ull * PFCW_MAX_WIDTH * PFCW_MAX_HEIGHT > 0xFFFFFFFFull)
#error "frame monitor: the luma sum or the divisor of a MAX_WIDTH x MAX_HEIGHT frame does not fit 32 bits"
#endif

/* 0x04C11DB7 bit-reversed: zlib's CRC-32 runs least significant bit first */
#define PL_MON_CRC_POLY 0xEDB88320u

void pl_mon_reset(pl_mon_status_t *st) {
    st->valid = 0;
    st->aborted = 0;
    st->luma = 0;
    st->frames = 0;
    st->signature = 0;
}

void pl_mon_clear(pl_mon_acc_t *acc) {
    acc->crc = 0xFFFFFFFFu;
    acc->sum = 0;
    acc->count = 0;
}

uint32_t pl_mon_crc_pixel(uint32_t crc, uint8_t r, uint8_t g, uint8_t b) {
    /* bit i of {B, G, R} is the i-th bit on the wire: the bit-serial loop, which HLS (like synthesis of the
     * Verilog function) unrolls into the parallel XOR matrix */
    const uint32_t d = (uint32_t)r | (uint32_t)g << 8 | (uint32_t)b << 16;
    uint32_t x = crc;
crc_bits:
    for (uint32_t i = 0; i < 24u; i++) {
#pragma HLS UNROLL
        x = ((x ^ (d >> i)) & 1u) ? (x >> 1) ^ PL_MON_CRC_POLY : x >> 1;
    }
    return x;
}

void pl_mon_row(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint8_t *grey, uint32_t n,
                pl_mon_acc_t *acc) {
    uint32_t crc = acc->crc, sum = acc->sum, count = acc->count;
mon_px:
    for (uint32_t x = 0; x < n; x++) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = PFCW_MAX_WIDTH
        crc = pl_mon_crc_pixel(crc, r[x], g[x], b[x]);
        sum += grey[x]; /* < 2^32 (see above) */
        count++;
    }
    acc->crc = crc;
    acc->sum = sum;
    acc->count = count;
}

uint8_t pl_mon_divide(uint32_t sum, uint32_t count) {
    /* restoring division, quotient bit 7 first: the quotient is < 256 because every grey is <= 255, so
     * eight steps with the divisor count << k for bit k decide it; truncates (floor), as golden's // */
    uint32_t rem = sum, den = count << 7, quo = 0;
div_steps:
    for (uint32_t k = 0; k < 8u; k++) {
#pragma HLS PIPELINE II = 1
        const uint32_t ge = rem >= den;
        if (ge) rem -= den;
        den >>= 1;
        quo = quo << 1 | ge;
    }
    return (uint8_t)quo;
}

void pl_mon_end(const pl_mon_acc_t *acc, pl_mon_status_t *st) {
    st->luma = pl_mon_divide(acc->sum, acc->count);
    st->signature = ~acc->crc;
    st->valid = 1;
    st->aborted = 0;
    st->frames = (uint16_t)(st->frames + 1u); /* wraps at 2^16, as the register */
}

void pl_mon_abort(pl_mon_status_t *st) {
    st->luma = 0;
    st->signature = 0;
    st->valid = 1;
    st->aborted = 1;
    st->frames = (uint16_t)(st->frames + 1u);
}

void pl_mon_words(const pl_mon_status_t *st, uint32_t *monitor, uint32_t *signature) {
    *monitor = ((uint32_t)st->valid << PFCW_MON_VALID_LSB & PFCW_MON_VALID_MASK) |
               ((uint32_t)st->aborted << PFCW_MON_ABORTED_LSB & PFCW_MON_ABORTED_MASK) |
               ((uint32_t)st->luma << PFCW_MON_LUMA_LSB & PFCW_MON_LUMA_MASK) |
               ((uint32_t)st->frames << PFCW_MON_FRAMES_LSB & PFCW_MON_FRAMES_MASK);
    *signature = (uint32_t)st->signature << PFCW_MON_SIGNATURE_LSB & PFCW_MON_SIGNATURE_MASK;
}

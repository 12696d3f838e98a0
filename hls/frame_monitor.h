/* The frame monitor (golden/locate/frame_monitor.py; rtl/pl_frame_monitor.v, function by function): per frame
 * the video status FRAME_END carries to the DSP, in the registers MONITOR and SIGNATURE (docs/registers.md):
 * aborted, mean_luma = floor(sum of the stage-1 grey / (W * H)), signature = zlib CRC-32 of the RGB888 bytes. */
#ifndef PL_FRAME_MONITOR_H
#define PL_FRAME_MONITOR_H

#include <stdint.h>

#include "pl_hls.h"

/* The running sums of the frame in flight (hardware: crc_reg, sum_reg, cnt_reg, restarted by clr). */
typedef struct {
    uint32_t crc;   /* CRC-32 register before the final xor: 0xFFFFFFFF at the frame start */
    uint32_t sum;   /* sum of grey, < 256 * MAX_WIDTH * MAX_HEIGHT */
    uint32_t count; /* pixels, <= MAX_WIDTH * MAX_HEIGHT */
} pl_mon_acc_t;

/* The latched status (hardware: the mon_* registers, cleared by reset only). */
typedef struct {
    uint8_t valid;      /* 1: the fields hold the last frame's status */
    uint8_t aborted;    /* the last frame was aborted: luma and signature 0 */
    uint8_t luma;       /* mean grey of the last frame, floor */
    uint16_t frames;    /* frames monitored since reset (ended or aborted), wraps */
    uint32_t signature; /* CRC-32 of the last frame's RGB888 bytes */
} pl_mon_status_t;

/* rst: no status yet */
void pl_mon_reset(pl_mon_status_t *st);

/* clr, before a frame: restart the running sums */
void pl_mon_clear(pl_mon_acc_t *acc);

/* zlib's CRC-32 register after the three bytes R, G, B of one pixel (hardware: crc_pixel) */
uint32_t pl_mon_crc_pixel(uint32_t crc, uint8_t r, uint8_t g, uint8_t b);

/* One row: the R, G, B planes entering the grey stage and the grey leaving it, n pixels. */
void pl_mon_row(const uint8_t *r, const uint8_t *g, const uint8_t *b, const uint8_t *grey, uint32_t n,
                pl_mon_acc_t *acc);

/* floor(sum / count) by the hardware's 8-step restoring divide; needs count >= 1 and sum < 256 * count. */
uint8_t pl_mon_divide(uint32_t sum, uint32_t count);

/* The frame's last pixel went through: divide and latch (valid, not aborted, luma, signature, one more frame). */
void pl_mon_end(const pl_mon_acc_t *acc, pl_mon_status_t *st);

/* The frame was aborted (or refused at its start): latch aborted, luma and signature 0, one more frame. */
void pl_mon_abort(pl_mon_status_t *st);

/* The status as the MONITOR and SIGNATURE register words (field positions from the formats table). */
void pl_mon_words(const pl_mon_status_t *st, uint32_t *monitor, uint32_t *signature);

#endif

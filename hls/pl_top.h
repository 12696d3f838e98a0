/* The plate locator's streaming top: RGB pixels in raster order in, the frame's record message out. */
#ifndef PL_TOP_H
#define PL_TOP_H

#include <stdint.h>

#include "config.h"
#include "frame_monitor.h"
#include "pl_hls.h"

/* One frame. `pixels` is read once, in raster order; `regs` is the register image (sampled at the first
 * pixel); `state` is read at the start (frame number, previous mean edge) and written at the end. On
 * PL_OK, msg holds *msg_words little-endian words of header, records and trailer. On an error nothing is
 * sent and the state is unchanged; *cfg_err says what was wrong with the registers. `mon` is the frame
 * monitor's status (MONITOR, SIGNATURE), kept from frame to frame like `state`: on PL_OK it holds this
 * frame's, on an error an aborted status. */
pl_status_t pl_top(const pl_rgb_t pixels[], uint32_t width, uint32_t height, const uint32_t regs[PL_REG_WORDS],
                   pl_state_t *state, uint32_t msg[PL_MSG_WORDS_MAX], uint32_t *msg_words,
                   pl_config_error_t *cfg_err, pl_mon_status_t *mon);

#ifndef __SYNTHESIS__
/* C simulation only: every stage tap as one byte per pixel (masks 0/1), W * H each, in this order. */
typedef enum {
    PL_TAP_GREY,
    PL_TAP_EDGE,
    PL_TAP_BLUE,
    PL_TAP_YELLOW,
    PL_TAP_GREEN,
    PL_TAP_WHITE,
    PL_TAP_PLATE_COLOUR,
    PL_TAP_EDGE_BIN,
    PL_TAP_CLOSED,
    PL_TAP_OPENED,
    PL_TAP_CANDIDATE,
    PL_TAP_COUNT
} pl_tap_t;

/* Where the next pl_top call writes its taps (PL_TAP_COUNT planes of width * height bytes), or 0 for none. */
void pl_set_taps(uint8_t *planes);
#endif

#endif

/* Streaming top: RGB pixels in raster order in, the frame's record message out, no frame buffer.
 *
 * The frame runs as row steps t = 0 .. height + lag - 1 (the steps past the last row are the vertical
 * blanking, in which the stages flush). Every step calls every stage once; each stage is a loop of one pixel
 * per iteration over its row, keeps its own line buffers, and knows from t which of its rows is due:
 *   input (grey, colour)   row t
 *   edges, closing         row t - 1        (Sobel needs the row below)
 *   opening                row t - open_h   (erosion, then dilation: open_h - 1 rows below)
 *   colour gate            row t - colour_dil
 *   candidate, labeller    row t - lag,     lag = max(open_h, colour_dil)
 * The candidate and labeller stages hold the rows that arrive early (opened, gate, edge, colour) in align
 * stores of PL_ALIGN_ROWS rows. Within a row, each stage's column latency (Sobel 1, closing close_gap,
 * opening open_w - 1, gate colour_dil) runs out in the row's horizontal blanking inside the stage's loop.
 * The rows between the stages are channels with one producer and one consumer, so the step body is a
 * dataflow region: in hardware all stages run at once, one pixel per clock. */
#include "pl_top.h"

#include "colour.h"
#include "components.h"
#include "edges.h"
#include "frame_monitor.h"
#include "grey.h"
#include "morph.h"
#include "records.h"

#ifndef __SYNTHESIS__
#include <string.h>

static uint8_t *tap_planes;

void pl_set_taps(uint8_t *planes) { tap_planes = planes; }

static void tap_row(pl_tap_t tap, uint32_t y, const uint8_t *row, uint32_t w, uint32_t h) {
    if (tap_planes) memcpy(tap_planes + ((size_t)tap * h + y) * w, row, w);
}

static void tap_colour_row(uint32_t y, const uint8_t *colour, uint32_t w, uint32_t h) {
    if (!tap_planes) return;
    for (uint32_t i = 0; i <= PFCW_NUM_COLOURS; i++) {
        uint8_t *dst = tap_planes + ((size_t)(PL_TAP_BLUE + i) * h + y) * w;
        for (uint32_t x = 0; x < w; x++) dst[x] = colour[x] >> i & 1u;
    }
}
#endif

/* Stage 1 and 2 at row step t: read row t from the pixel stream (one pixel per iteration) and give its
 * grey, colour words and plate-colour bits; the frame monitor beside the grey stage takes the row's pixels
 * and greys into its running sums. */
static void input_row(const pl_rgb_t *pixels, uint32_t t, uint32_t w, uint32_t h, const pl_config_t *cfg,
                      uint8_t *grey, uint8_t *colour, uint8_t *plate, pl_mon_acc_t *mon_acc) {
    /* the R, G, B planes of one row: in hardware the three bytes of each pixel as it passes */
    static uint8_t r[PFCW_MAX_WIDTH], g[PFCW_MAX_WIDTH], b[PFCW_MAX_WIDTH];
    if (t >= h) return;
    pl_split_row(pixels + (size_t)t * w, r, g, b, w);
    pl_grey_row(r, g, b, grey, w);
    pl_colour_row(r, g, b, cfg, colour, plate, w);
    pl_mon_row(r, g, b, grey, w, mon_acc);
}

pl_status_t pl_top(const pl_rgb_t pixels[], uint32_t width, uint32_t height, const uint32_t regs[PL_REG_WORDS],
                   pl_state_t *state, uint32_t msg[PL_MSG_WORDS_MAX], uint32_t *msg_words,
                   pl_config_error_t *cfg_err, pl_mon_status_t *mon) {
    *msg_words = 0;
    /* a frame refused at its start is an aborted frame to the monitor, as in the RTL (err_frame_size) */
    if (width < 1 || width > PFCW_MAX_WIDTH || height < 1 || height > PFCW_MAX_HEIGHT) {
        pl_mon_abort(mon);
        return PL_BAD_SIZE;
    }
    /* registers are sampled once, at the first pixel */
    pl_config_t cfg;
    if (pl_config_unpack(regs, &cfg, cfg_err) != PL_CFG_OK) {
        pl_mon_abort(mon);
        return PL_BAD_REGISTERS;
    }

    const uint32_t w = width, h = height;
    const uint32_t lag = pl_candidate_lag(cfg.open_h, cfg.colour_dil);
    uint8_t adaptive;
    const uint8_t thr = pl_edge_threshold(&cfg, state, &adaptive);
    uint32_t edge_sum = 0;

    /* the row channels between the stages (ping-pong buffers in hardware) */
    static uint8_t grey_row[PFCW_MAX_WIDTH], colour_row[PFCW_MAX_WIDTH], plate_row[PFCW_MAX_WIDTH];
    static uint8_t edge_row[PFCW_MAX_WIDTH], bin_row[PFCW_MAX_WIDTH], closed_row[PFCW_MAX_WIDTH];
    static uint8_t opened_row[PFCW_MAX_WIDTH], gate_row[PFCW_MAX_WIDTH], cand_row[PFCW_MAX_WIDTH];

    pl_mon_acc_t mon_acc;
    pl_mon_clear(&mon_acc);
    pl_components_begin();
rows:
    for (uint32_t t = 0; t < h + lag; t++) {
#pragma HLS LOOP_TRIPCOUNT min = 2 max = PFCW_MAX_HEIGHT + PFCW_MAX_OPEN_H
#pragma HLS DATAFLOW
        input_row(pixels, t, w, h, &cfg, grey_row, colour_row, plate_row, &mon_acc);
        pl_edges_row(grey_row, t, w, h, thr, edge_row, bin_row, &edge_sum);
        pl_close_row(bin_row, w, cfg.close_gap, closed_row);
        int opened = pl_open_row(closed_row, t, w, h, cfg.open_h, cfg.open_w, opened_row);
        pl_gate_row(plate_row, t, w, h, cfg.colour_dil, cfg.colour_gate, gate_row);
        int candidate = pl_candidate_row(opened_row, gate_row, t, w, h, &cfg, cand_row);
        pl_components_row(cand_row, edge_row, colour_row, t, w, h, lag, thr);
#ifndef __SYNTHESIS__
        if (t < h) {
            tap_row(PL_TAP_GREY, t, grey_row, w, h);
            tap_colour_row(t, colour_row, w, h);
        }
        if (t >= 1 && t <= h) {
            tap_row(PL_TAP_EDGE, t - 1u, edge_row, w, h);
            tap_row(PL_TAP_EDGE_BIN, t - 1u, bin_row, w, h);
            tap_row(PL_TAP_CLOSED, t - 1u, closed_row, w, h);
        }
        if (opened) tap_row(PL_TAP_OPENED, t - cfg.open_h, opened_row, w, h);
        if (candidate) tap_row(PL_TAP_CANDIDATE, t - lag, cand_row, w, h);
#else
        (void)opened;
        (void)candidate;
#endif
    }

    /* the monitor's divide and latch, and the frame's message, in the blanking after the last row */
    pl_mon_end(&mon_acc, mon);
    pl_frame_info_t info;
    info.frame_number = state->frame_number;
    info.width = w;
    info.height = h;
    info.threshold = thr;
    info.mean_edge = pl_mean_edge(edge_sum, w, h);
    info.adaptive = adaptive;
    *msg_words = pl_records_message(&cfg, &info, msg);

    state->frame_number = state->frame_number + 1u; /* wraps at 2^32 */
    state->prev_valid = 1;
    state->prev_mean_edge = info.mean_edge;
    return PL_OK;
}

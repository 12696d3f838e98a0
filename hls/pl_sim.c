/* C-simulation harness: argument checks and messages the hardware has no room for. */
#include "pl_sim.h"

#include <stdio.h>
#include <string.h>

#include "config.h"
#include "pl_top.h"

_Static_assert(sizeof(pl_rgb_t) == 3, "pl_rgb_t must be the 3 bytes of a raw RGB pixel");

static const char *const TAP_FILES[PL_TAP_COUNT] = {
    [PL_TAP_GREY] = "grey.pgm",
    [PL_TAP_EDGE] = "edge.pgm",
    [PL_TAP_BLUE] = "colour_blue.pbm",
    [PL_TAP_YELLOW] = "colour_yellow.pbm",
    [PL_TAP_GREEN] = "colour_green.pbm",
    [PL_TAP_WHITE] = "colour_white.pbm",
    [PL_TAP_PLATE_COLOUR] = "plate_colour.pbm",
    [PL_TAP_EDGE_BIN] = "edge_bin.pbm",
    [PL_TAP_CLOSED] = "closed.pbm",
    [PL_TAP_OPENED] = "opened.pbm",
    [PL_TAP_CANDIDATE] = "candidate.pbm",
};

/* the monitor's registers: reset status at load, as after a hardware reset */
static pl_mon_status_t sim_mon;

void pl_sim_monitor_words(uint32_t *monitor, uint32_t *signature) { pl_mon_words(&sim_mon, monitor, signature); }

void pl_sim_monitor_reset(void) { pl_mon_reset(&sim_mon); }

uint32_t pl_sim_tap_count(void) { return PL_TAP_COUNT; }

const char *pl_sim_tap_file(uint32_t tap) { return tap < PL_TAP_COUNT ? TAP_FILES[tap] : 0; }

uint32_t pl_sim_reg_words(void) { return PL_REG_WORDS; }

const char *pl_sim_field_name(uint32_t field) { return field < PL_FIELD_COUNT ? pl_config_field_name(field) : 0; }

uint32_t pl_sim_msg_bytes_max(void) { return 4u * PL_MSG_WORDS_MAX; }

static void describe(const pl_config_error_t *e, char *err, uint32_t cap) {
    switch (e->status) {
    case PL_CFG_STRAY_BITS:
        snprintf(err, cap, "register %s (offset 0x%02x) has bits 0x%08x set outside its fields; write them as 0",
                 pl_config_register_name(e->word), 4u * e->word, e->bits);
        break;
    case PL_CFG_RANGE:
        snprintf(err, cap, "register field '%s' = %u is out of range; valid values are %u..%u",
                 pl_config_field_name(e->field), e->value, pl_config_field_min(e->field),
                 pl_config_field_max(e->field));
        break;
    case PL_CFG_ORDER:
        snprintf(err, cap, "register field '%s' = %u must not exceed '%s'", pl_config_field_name(e->field), e->value,
                 pl_config_field_name(e->other));
        break;
    default:
        snprintf(err, cap, "register image rejected");
    }
}

int pl_sim_run(const uint8_t *rgb, uint32_t width, uint32_t height, const uint32_t *regs, uint32_t n_regs,
               uint32_t frame_in, int32_t prev_in, uint32_t *frame_out, int32_t *prev_out, uint8_t *taps,
               uint8_t *msg, uint32_t msg_cap, uint32_t *msg_len, char *err, uint32_t err_cap) {
    static uint32_t words[PL_MSG_WORDS_MAX];
    if (err_cap) err[0] = 0;
    *msg_len = 0;
    if (n_regs != PL_REG_WORDS) {
        snprintf(err, err_cap, "register image must have %u words (offsets 0x00..0x%02x), got %u", PL_REG_WORDS,
                 4u * (PL_REG_WORDS - 1u), n_regs);
        return PL_SIM_BAD_ARGUMENT;
    }
    if (prev_in < -1 || prev_in > 255) {
        snprintf(err, err_cap, "previous mean edge must be -1 (reset) or 0..255, got %d", prev_in);
        return PL_SIM_BAD_ARGUMENT;
    }
    if (msg_cap < pl_sim_msg_bytes_max()) {
        snprintf(err, err_cap, "message buffer of %u bytes, need %u", msg_cap, pl_sim_msg_bytes_max());
        return PL_SIM_BAD_ARGUMENT;
    }
    pl_state_t st = {frame_in, prev_in >= 0, (uint8_t)(prev_in >= 0 ? prev_in : 0)};
    pl_config_error_t ce;
    uint32_t n = 0;
    pl_set_taps(taps);
    pl_status_t s = pl_top((const pl_rgb_t *)rgb, width, height, regs, &st, words, &n, &ce, &sim_mon);
    pl_set_taps(0);
    if (s == PL_BAD_SIZE) {
        snprintf(err, err_cap, "frame size %u x %u outside 1..%u x 1..%u (MAX_WIDTH x MAX_HEIGHT)", width, height,
                 PFCW_MAX_WIDTH, PFCW_MAX_HEIGHT);
        return PL_SIM_BAD_SIZE;
    }
    if (s == PL_BAD_REGISTERS) {
        describe(&ce, err, err_cap);
        return PL_SIM_BAD_REGISTERS;
    }
    for (uint32_t i = 0; i < n; i++) /* little-endian on any host */
        for (uint32_t k = 0; k < 4; k++) msg[4u * i + k] = (uint8_t)(words[i] >> (8u * k));
    *msg_len = 4u * n;
    *frame_out = st.frame_number;
    *prev_out = st.prev_mean_edge;
    return PL_SIM_OK;
}

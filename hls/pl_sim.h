/* C-simulation harness around pl_top (not synthesised): one call per frame with plain arrays, the stage
 * taps, the message as bytes and errors as text. Used by the csim executable and, through ctypes, by
 * sim/hls/engine.py. */
#ifndef PL_SIM_H
#define PL_SIM_H

#include <stdint.h>

/* pl_sim_run results */
enum {
    PL_SIM_OK = 0,
    PL_SIM_BAD_SIZE = 1,      /* width / height out of range */
    PL_SIM_BAD_REGISTERS = 2, /* the register image is invalid (message names the register or field) */
    PL_SIM_BAD_ARGUMENT = 3,  /* wrong word count, state out of range, buffer too small */
};

/* Run one frame. rgb: width * height * 3 bytes, R G B per pixel, row-major. regs: n_regs words.
 * State in: frame_in, prev_in (-1 after reset, else 0..255); out: *frame_out, *prev_out. taps: 0 or
 * pl_sim_tap_count() planes of width * height bytes (grey, edge, colour masks, ... as pl_sim_tap_file
 * names them). msg: the wire bytes, *msg_len of them. On an error, err holds a one-line message. */
int pl_sim_run(const uint8_t *rgb, uint32_t width, uint32_t height, const uint32_t *regs, uint32_t n_regs,
               uint32_t frame_in, int32_t prev_in, uint32_t *frame_out, int32_t *prev_out, uint8_t *taps,
               uint8_t *msg, uint32_t msg_cap, uint32_t *msg_len, char *err, uint32_t err_cap);

/* The frame monitor's status after the last pl_sim_run that reached the core (a frame, or one it refused for
 * its size or registers) as the MONITOR and SIGNATURE register words; kept across runs like the hardware's
 * registers, back to the reset status by pl_sim_monitor_reset. */
void pl_sim_monitor_words(uint32_t *monitor, uint32_t *signature);
void pl_sim_monitor_reset(void);

uint32_t pl_sim_tap_count(void);
/* the vector file name of tap i (golden/vectors.py), e.g. "grey.pgm", "colour_blue.pbm" */
const char *pl_sim_tap_file(uint32_t tap);
uint32_t pl_sim_reg_words(void);
/* register field i in table order (0 past the last): lets the tests check the C list against golden's */
const char *pl_sim_field_name(uint32_t field);
uint32_t pl_sim_msg_bytes_max(void);

#endif

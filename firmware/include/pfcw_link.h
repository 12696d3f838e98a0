/* The FPGA/host -> DSP link (docs/dsp-link.md): byte-stuffed frames with CRC-32, parsed byte by byte, and the
 * FPGA record stream checks (docs/record-layout.md, in golden/locate/records.py's order).
 * Bit-true twin: golden/fixed/link_q.py (same names without pfcw_link_). */
#ifndef PFCW_LINK_H
#define PFCW_LINK_H

#include <stdint.h>

#include "pfcw_formats.h"

#define PFCW_LINK_MAX_BODY (PFCW_MSG_LINK_HEADER_BYTES + PFCW_LINK_MAX_PAYLOAD + PFCW_LINK_CRC_BYTES)
#define PFCW_LINK_MIN_BODY (PFCW_MSG_LINK_HEADER_BYTES + PFCW_LINK_CRC_BYTES)
/* a wire frame of n payload bytes takes at most this many bytes (every byte escaped, two delimiters) */
#define PFCW_LINK_WIRE_MAX(n) (2u * (PFCW_MSG_LINK_HEADER_BYTES + (n) + PFCW_LINK_CRC_BYTES) + 2u)

/* Every byte and every outcome is counted: nothing the parser drops goes unseen. */
typedef struct pfcw_link_counters {
    uint32_t bytes_in;
    uint32_t unsynced_bytes; /* before the first delimiter */
    uint32_t idle;           /* empty frames (two delimiters in a row) */
    uint32_t frames_ok;
    uint32_t errors;                       /* frames rejected, all kinds */
    uint32_t by_status[PFCW_LINK_STATUS_BAD_STREAM + 1]; /* per pfcw_link_status_t (ok and pending unused) */
    uint32_t by_stream[PFCW_STREAM_BAD_RECORD + 1];      /* RECORDS stream statuses (ok included) */
    uint32_t seq_gaps; /* frames missing between two valid ones (by seq), rejected ones included */
} pfcw_link_counters_t;

/* The last decoded message; payload points into the parser's buffer, valid until the next feed. */
typedef struct pfcw_link_msg {
    uint8_t type; /* pfcw_link_type_t */
    uint8_t seq;
    uint16_t length;
    const uint8_t *payload;
    pfcw_stream_status_t stream_status; /* RECORDS only: OK or the first failing check */
} pfcw_link_msg_t;

typedef struct pfcw_link_rx {
    uint8_t buf[PFCW_LINK_MAX_BODY]; /* unstuffed body of the current candidate */
    uint32_t len;
    uint8_t synced;
    uint8_t esc;      /* the previous byte was an escape */
    uint8_t framing;  /* an illegal escape in this candidate */
    uint8_t overflow; /* this candidate outgrew buf: dropped whole at its delimiter */
    uint8_t have_seq;
    uint8_t next_seq;
    pfcw_link_msg_t msg;
    pfcw_link_counters_t count;
} pfcw_link_rx_t;

typedef struct pfcw_frame_header {
    uint16_t version, header_bytes, record_bytes, flags;
    uint32_t frame_number;
    uint16_t width, height, record_count, passed_count, component_count;
    uint8_t threshold, mean_edge;
    uint32_t top_runs;
} pfcw_frame_header_t;

typedef struct pfcw_record {
    uint16_t x0, y0, x1, y1, first_x, top_run_count;
    uint32_t area, run_count, edge_count, edge_sum, transitions;
    uint32_t blue_count, yellow_count, green_count, white_count, colour_count, reserved;
    uint64_t sum_x, sum_y;
} pfcw_record_t;

typedef struct pfcw_link_roi {
    uint32_t frame_number;
    uint16_t candidate, x0, y0, w, h;
    const uint8_t *rgb; /* w x h x 3 bytes, row by row */
} pfcw_link_roi_t;

typedef struct pfcw_link_own_motion {
    uint16_t speed; /* Q format LINK_SPEED (PFCW_Q_LINK_SPEED_FRAC_BITS) */
    int16_t yaw_rate, accel;
    uint16_t valid;
} pfcw_link_own_motion_t;

typedef struct pfcw_link_warn_inject {
    uint8_t level, reason, valid;
    uint16_t ttc_ms, range_cm;
    int16_t closing_cms;
    uint16_t track_id;
} pfcw_link_warn_inject_t;

/* CRC-32/ISO-HDLC (zlib), continuing from crc (0 to start: the pre- and post-inversion are inside). */
uint32_t pfcw_link_crc32(const uint8_t *data, uint32_t n, uint32_t crc);

void pfcw_link_rx_init(pfcw_link_rx_t *rx);
/* One byte in. PENDING until a delimiter ends a non-empty candidate; then OK (rx->msg is the message) or the
 * error, counted. Resynchronisation: every 0x00 starts a new candidate. */
pfcw_link_status_t pfcw_link_feed(pfcw_link_rx_t *rx, uint8_t byte);
/* pfcw_link_feed over data[n] until a status other than PENDING (or the end): *consumed bytes were taken. The
 * same statuses, messages, counters and state as byte by byte, for any cut of the stream into calls; runs of
 * ordinary bytes and escape pairs inside a candidate are unstuffed in bulk (the receive path of pfcw_app_rx). */
pfcw_link_status_t pfcw_link_feed_n(pfcw_link_rx_t *rx, const uint8_t *data, uint32_t n, uint32_t *consumed);
/* The checks of an unstuffed body in order (docs/dsp-link.md); fills *msg; counts nothing. */
pfcw_link_status_t pfcw_link_decode_body(const uint8_t *body, uint32_t n, pfcw_link_msg_t *msg);

/* The record stream checks of golden/locate/records.py's unpack(), in its order. */
pfcw_stream_status_t pfcw_link_records_check(const uint8_t *p, uint32_t n);
/* Field readers for a stream that passed the checks. */
void pfcw_link_records_header(const uint8_t *p, pfcw_frame_header_t *h);
void pfcw_link_records_record(const uint8_t *p, uint32_t i, pfcw_record_t *r);
/* Payload readers for messages decoded OK. */
void pfcw_link_read_roi(const uint8_t *p, pfcw_link_roi_t *roi);
void pfcw_link_read_own_motion(const uint8_t *p, pfcw_link_own_motion_t *m);
void pfcw_link_read_warn_inject(const uint8_t *p, pfcw_link_warn_inject_t *w);
void pfcw_link_read_frame_end(const uint8_t *p, uint32_t *frame_number, uint32_t *time_ms);
/* FRAME_END's video status (link_video bits, mean luma, signature: the FPGA frame monitor's). */
void pfcw_link_read_frame_video(const uint8_t *p, uint8_t *video, uint8_t *mean_luma, uint32_t *signature);
/* TICK's time (scenario ms). */
uint32_t pfcw_link_read_tick(const uint8_t *p);

/* One wire frame into out[cap]; *written its length. BAD_LENGTH if n > LINK_MAX_PAYLOAD or it does not fit. */
pfcw_link_status_t pfcw_link_put_frame(uint8_t *out, uint32_t cap, uint8_t type, uint8_t seq,
                                       const uint8_t *payload, uint32_t n, uint32_t *written);

/* The ROI the sender cuts for a candidate box (inclusive, inside the width x height frame): the corners
 * module's rule, pfcw_corners_roi, as origin and size. Returns 0, or 1 when the box is not inside the frame or
 * the corners module refuses it (too small): then the outputs are 0. */
int pfcw_link_roi_rect(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, uint32_t width, uint32_t height,
                       uint32_t *rx0, uint32_t *ry0, uint32_t *w, uint32_t *h);

#endif /* PFCW_LINK_H */

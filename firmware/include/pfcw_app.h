/* The DSP's per-frame main loop, portable (docs/dsp-link.md): link bytes in -> messages -> the pipeline, one
 * call per stage in pfcw_app_process_frame -> HMI frames out (USART2) and FRAME_ACK replies (USART1).
 * Which stages are integrated is APP_STAGES_INTEGRATED (also in READY.stages); the warn stage's output comes on
 * the link (WARN_INJECT) until that stage is integrated. A watchdog raises FAULT NO_CAMERA_FRAMES when no
 * FRAME_END came for APP_WATCHDOG_MS of local time and clears it with the next frame.
 * Bit-true twin: golden/fixed/app_q.py (same names without pfcw_app_). */
#ifndef PFCW_APP_H
#define PFCW_APP_H

#include <stdint.h>

#include "pfcw_formats.h"
#include "pfcw_hmi.h"
#include "pfcw_link.h"

#define PFCW_APP_TX_BYTES (PFCW_APP_TX_FRAMES * PFCW_LINK_WIRE_MAX(PFCW_MSG_LINK_FRAME_ACK_BYTES))

typedef enum pfcw_app_event {
    PFCW_APP_EVENT_NONE = 0,  /* every byte consumed, nothing to drain */
    PFCW_APP_EVENT_FRAME = 1, /* a frame was processed: drain the HMI and TX buffers */
    PFCW_APP_EVENT_STOP = 2,  /* STOP received: the run is over */
} pfcw_app_event_t;

typedef struct pfcw_app_counters {
    uint32_t frames;              /* FRAME_END processed */
    uint32_t records_ok;          /* RECORDS that passed the stream checks */
    uint32_t records_bad;         /* RECORDS rejected (link counters say why) */
    uint32_t frames_unterminated; /* a frame's FRAME_END never came (the next RECORDS began a frame) */
    uint32_t number_mismatch;
    uint32_t rois_ok;
    uint32_t rois_rejected; /* no RECORDS, other frame, bad candidate, repeated, or not around the box */
    uint32_t rois_dropped;  /* beyond LINK_MAX_ROIS in a frame */
    uint32_t rois_missing;  /* records of a processed frame without an ROI */
    uint32_t own_motion;    /* OWN_MOTION messages taken */
    uint32_t no_warn;       /* frames without WARN_INJECT */
    uint32_t time_jumps;
    uint32_t watchdog_trips;
    uint32_t hmi_dropped; /* HMI frames that did not fit the output buffer */
    uint32_t tx_dropped;  /* replies that did not fit the TX buffer */
} pfcw_app_counters_t;

typedef struct pfcw_app {
    pfcw_link_rx_t rx;
    pfcw_hmi_stream_t hmi;
    pfcw_hmi_out_t hmi_out;
    uint8_t tx[PFCW_APP_TX_BYTES];
    uint32_t tx_len;
    uint8_t tx_seq;
    /* the frame in progress */
    uint8_t have_records;
    uint8_t have_warn;
    uint8_t rois_taken;
    uint16_t frame_status; /* app_frame bits so far */
    pfcw_frame_header_t hdr;
    pfcw_record_t records[PFCW_MAX_RECORDS];
    uint8_t roi_seen[(PFCW_MAX_RECORDS + 7u) / 8u];
    pfcw_link_warn_inject_t warn;
    /* kept across frames */
    uint8_t have_own;
    pfcw_link_own_motion_t own;
    /* time: HMI time is ms since the first frame, never decreasing */
    uint8_t have_frame;
    uint8_t watchdog_fault;
    uint32_t last_frame_raw_ms; /* FRAME_END time of the last frame */
    uint32_t last_frame_local;  /* local clock at the last frame */
    uint64_t frame_t;           /* last frame's time on the HMI time line (frame steps added) */
    uint64_t hmi_t;             /* last time given to the HMI stream */
    uint32_t frame_cycles;      /* cycles spent on the frame in progress (cycles() deltas) */
    uint32_t cycle_mark;
    uint32_t (*cycles)(void);   /* the port's cycle counter, or 0 (host build: FRAME_ACK.cycles = 0) */
    uint16_t selftest;
    uint8_t stopped;
    pfcw_app_counters_t count;
} pfcw_app_t;

/* Boot self-test, using *scratch as work space (known answers of the CRCs, the HMI protocol's worked example, a link loopback, int64
 * arithmetic): 0 or the app_selftest bits that failed. */
uint16_t pfcw_app_selftest(pfcw_app_t *scratch);
/* Resets everything, runs the self-test and queues READY in the TX buffer. profile: HMI_PROFILE_*. */
void pfcw_app_init(pfcw_app_t *a, uint8_t profile, uint32_t (*cycles)(void));
/* Link bytes in, at local time now_ms. Returns at the first FRAME or STOP event (*consumed says how far it
 * got) or when everything is consumed (NONE). */
pfcw_app_event_t pfcw_app_rx(pfcw_app_t *a, const uint8_t *data, uint32_t n, uint32_t now_ms, uint32_t *consumed);
/* The watchdog and, while it holds a fault, the HMI timers (heartbeats go on). Call it when idle. Returns
 * FRAME when it produced HMI bytes. */
pfcw_app_event_t pfcw_app_tick(pfcw_app_t *a, uint32_t now_ms);
/* The pipeline for the frame in progress, run at its FRAME_END: one call per stage (see app.c). */
void pfcw_app_process_frame(pfcw_app_t *a, uint32_t frame_number, uint32_t time_ms, uint32_t now_ms);

/* Output and state, for ports and tests: the drains copy up to cap bytes and clear the buffer. */
uint32_t pfcw_app_hmi_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap);
uint32_t pfcw_app_tx_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap);
void pfcw_app_get_counters(const pfcw_app_t *a, pfcw_app_counters_t *c, pfcw_link_counters_t *link);
uint32_t pfcw_app_size(void);

#endif /* PFCW_APP_H */

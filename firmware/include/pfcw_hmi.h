/* The DSP end of the HMI serial protocol (docs/hmi-protocol.md): frame encoder and the send policy of
 * golden's HmiStream (sim/scenarios/hmi_stream.py): CONFIG at start, HEARTBEAT at k x 100 ms, ALERT_STATE
 * when its state changes and every HMI_ALERT_REPEAT_MS while the level is not NONE, FAULT on entering and leaving
 * a fault; one sequence counter over all frames. No ACK is read: CONFIG, FAULT and an ALERT_STATE change go out
 * HMI_ALERT_COPIES times back to back (same seq, same bytes) in place of retransmissions.
 * Bit-true twin: golden/fixed/hmi_q.py (same names without pfcw_hmi_). Times are ms of frame time. */
#ifndef PFCW_HMI_H
#define PFCW_HMI_H

#include <stdint.h>

#include "pfcw_formats.h"

/* The warning stage's output in HMI units. A measurement outside its field's range is sent as not valid,
 * as golden's to_fixed does (rounding to these units is the producer's job). */
typedef struct pfcw_hmi_warn {
    uint8_t level;       /* pfcw_hmi_level_t: 0..3 */
    uint8_t reason;      /* golden.warn.Reason value; with level FAULT it names the FAULT code */
    uint8_t ttc_valid;   /* 0 or 1 */
    uint8_t range_valid; /* 0 or 1 */
    uint32_t ttc_ms;     /* > 65535: not valid */
    uint32_t range_cm;   /* > 65535: not valid */
    int32_t closing_cms; /* used only when track_id != 0; outside int16: not valid */
    uint16_t track_id;   /* 0: no track */
} pfcw_hmi_warn_t;

/* Output bytes, appended frame by frame; the caller drains (len = 0) after each call. */
typedef struct pfcw_hmi_out {
    uint8_t buf[PFCW_HMI_OUT_BYTES];
    uint32_t len;
    uint32_t frames;  /* frames appended since the last drain */
    uint32_t dropped; /* frames that did not fit since the last drain */
} pfcw_hmi_out_t;

typedef struct pfcw_hmi_stream {
    uint8_t profile; /* HMI_PROFILE_* */
    uint8_t seq;     /* seq of the next frame */
    uint8_t started;
    uint8_t have_alert;
    uint8_t repeat_armed; /* next_repeat_ms is finite */
    uint8_t fault;        /* active FAULT code, 0 none */
    uint16_t status;      /* hmi_dsp_status bits for the heartbeats */
    uint64_t t_ms;        /* time of the last update */
    uint64_t hb_k;        /* index of the next heartbeat, due at hb_k x period */
    uint64_t next_repeat_ms;
    uint8_t alert[PFCW_MSG_HMI_ALERT_STATE_BYTES]; /* payload of the current alert */
    uint32_t frames_sent;    /* frames that used a seq (copies count once) */
    uint32_t frames_dropped; /* frames of which no copy fitted */
} pfcw_hmi_stream_t;

/* CRC-16/CCITT-FALSE (poly 0x1021, no reflection, no final xor), continuing from crc (0xFFFF to start). */
uint16_t pfcw_hmi_crc16(const uint8_t *data, uint32_t n, uint16_t crc);
/* One wire frame (0x00, stuffed body, 0x00) of type/seq/payload appended to out; OVERFLOW if it does not fit
 * (then nothing is appended), BAD_INPUT if n > HMI_MAX_PAYLOAD. */
pfcw_hmi_status_t pfcw_hmi_put_frame(pfcw_hmi_out_t *out, uint8_t type, uint8_t seq, const uint8_t *payload,
                                     uint32_t n);
/* The payloads, little-endian as in the formats table. */
void pfcw_hmi_pack_heartbeat(uint8_t p[PFCW_MSG_HMI_HEARTBEAT_BYTES], uint32_t uptime_ms, uint16_t status);
void pfcw_hmi_pack_fault(uint8_t p[PFCW_MSG_HMI_FAULT_BYTES], uint8_t code, uint8_t active, uint16_t detail);
void pfcw_hmi_pack_config(uint8_t p[PFCW_MSG_HMI_CONFIG_BYTES], uint8_t profile);
/* ALERT_STATE for a level (NONE after a fault) under a profile, validity by the field ranges. */
void pfcw_hmi_pack_alert(uint8_t p[PFCW_MSG_HMI_ALERT_STATE_BYTES], uint8_t level, uint8_t profile,
                         const pfcw_hmi_warn_t *w);

void pfcw_hmi_out_clear(pfcw_hmi_out_t *out);
/* profile: HMI_PROFILE_*; BAD_INPUT for another value (the stream is then left unusable: started = 0xFF). */
pfcw_hmi_status_t pfcw_hmi_stream_init(pfcw_hmi_stream_t *s, uint8_t profile);
/* Heartbeats and alert repeats due up to until_ms, in time order, with the state as last updated. Calling it
 * between updates changes nothing on the wire: the next update would send the same frames. */
pfcw_hmi_status_t pfcw_hmi_stream_timers(pfcw_hmi_stream_t *s, uint64_t until_ms, pfcw_hmi_out_t *out);
/* The warning output at frame time t_ms (not decreasing): CONFIG first time, timers, FAULT changes, alert. */
pfcw_hmi_status_t pfcw_hmi_stream_update(pfcw_hmi_stream_t *s, uint64_t t_ms, const pfcw_hmi_warn_t *w,
                                         pfcw_hmi_out_t *out);

#endif /* PFCW_HMI_H */

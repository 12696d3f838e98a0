/* HMI frame encoder and HmiStream send policy; see pfcw_hmi.h and the twin golden/fixed/hmi_q.py. */
#include "pfcw_hmi.h"

#include <string.h>

#define HMI_DELIM 0x00u
#define HMI_ESC 0x7Du
#define HMI_ESC_XOR 0x20u
#define HMI_CRC_BYTES 2u
#define HMI_MAX_BODY (PFCW_MSG_HMI_BODY_HEAD_BYTES + PFCW_HMI_MAX_PAYLOAD + HMI_CRC_BYTES)

/* ALERT_STATE valid bits and the bytes that make its "state" (an immediate send when they change) */
#define ALERT_TTC 0x01u
#define ALERT_RANGE 0x02u
#define ALERT_SPEED 0x04u
#define ALERT_TRACK 0x08u

_Static_assert(2u * HMI_MAX_BODY + 2u == PFCW_HMI_MAX_WIRE, "HMI_MAX_WIRE must be the stuffed worst case");
/* one update: CONFIG, two FAULTs and an alert change, each in copies, plus a heartbeat and a repeat */
_Static_assert(PFCW_HMI_OUT_BYTES >= (4u * PFCW_HMI_ALERT_COPIES + 2u) * PFCW_HMI_MAX_WIRE,
               "HMI output buffer too small for one update");
_Static_assert(PFCW_HMI_ALERT_COPIES >= 1u, "at least one copy of a frame");

static void put_u16(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
}

static void put_u32(uint8_t *p, uint32_t v)
{
    put_u16(p, v & 0xFFFFu);
    put_u16(p + 2, v >> 16);
}

uint16_t pfcw_hmi_crc16(const uint8_t *data, uint32_t n, uint16_t crc)
{
    /* bitwise, not a table: 256 x 2 bytes of flash saved; the HMI sends a few hundred bytes a second */
    uint32_t c = crc;
    for (uint32_t i = 0; i < n; i++) {
        c ^= (uint32_t)data[i] << 8;
        for (int b = 0; b < 8; b++) {
            c = (c & 0x8000u) ? ((c << 1) ^ 0x1021u) : (c << 1);
        }
        c &= 0xFFFFu;
    }
    return (uint16_t)c;
}

pfcw_hmi_status_t pfcw_hmi_put_frame(pfcw_hmi_out_t *out, uint8_t type, uint8_t seq, const uint8_t *payload,
                                     uint32_t n)
{
    if (n > PFCW_HMI_MAX_PAYLOAD) {
        return PFCW_HMI_STATUS_BAD_INPUT;
    }
    uint8_t body[HMI_MAX_BODY];
    body[PFCW_MSG_HMI_BODY_HEAD_VERSION_OFFSET] = (uint8_t)PFCW_HMI_VERSION;
    body[PFCW_MSG_HMI_BODY_HEAD_TYPE_OFFSET] = type;
    body[PFCW_MSG_HMI_BODY_HEAD_SEQ_OFFSET] = seq;
    body[PFCW_MSG_HMI_BODY_HEAD_LENGTH_OFFSET] = (uint8_t)n;
    if (n) {
        memcpy(body + PFCW_MSG_HMI_BODY_HEAD_BYTES, payload, n);
    }
    uint32_t len = PFCW_MSG_HMI_BODY_HEAD_BYTES + n;
    put_u16(body + len, pfcw_hmi_crc16(body, len, 0xFFFFu));
    len += HMI_CRC_BYTES;

    /* size first, so that a frame is appended whole or not at all */
    uint32_t wire = 2;
    for (uint32_t i = 0; i < len; i++) {
        wire += (body[i] == HMI_DELIM || body[i] == HMI_ESC) ? 2u : 1u;
    }
    if (wire > PFCW_HMI_OUT_BYTES - out->len) {
        out->dropped++;
        return PFCW_HMI_STATUS_OVERFLOW;
    }
    uint8_t *w = out->buf + out->len;
    *w++ = HMI_DELIM;
    for (uint32_t i = 0; i < len; i++) {
        if (body[i] == HMI_DELIM || body[i] == HMI_ESC) {
            *w++ = HMI_ESC;
            *w++ = (uint8_t)(body[i] ^ HMI_ESC_XOR);
        } else {
            *w++ = body[i];
        }
    }
    *w = HMI_DELIM;
    out->len += wire;
    out->frames++;
    return PFCW_HMI_STATUS_OK;
}

void pfcw_hmi_pack_heartbeat(uint8_t p[PFCW_MSG_HMI_HEARTBEAT_BYTES], uint32_t uptime_ms, uint16_t status)
{
    put_u32(p + PFCW_MSG_HMI_HEARTBEAT_UPTIME_MS_OFFSET, uptime_ms);
    put_u16(p + PFCW_MSG_HMI_HEARTBEAT_STATUS_OFFSET, status);
}

void pfcw_hmi_pack_fault(uint8_t p[PFCW_MSG_HMI_FAULT_BYTES], uint8_t code, uint8_t active, uint16_t detail)
{
    p[PFCW_MSG_HMI_FAULT_CODE_OFFSET] = code;
    p[PFCW_MSG_HMI_FAULT_ACTIVE_OFFSET] = active;
    put_u16(p + PFCW_MSG_HMI_FAULT_DETAIL_OFFSET, detail);
}

void pfcw_hmi_pack_config(uint8_t p[PFCW_MSG_HMI_CONFIG_BYTES], uint8_t profile)
{
    p[PFCW_MSG_HMI_CONFIG_PROFILE_OFFSET] = profile;
    p[PFCW_MSG_HMI_CONFIG_VOLUME_PCT_OFFSET] = (uint8_t)PFCW_HMI_CONFIG_VOLUME_PCT;
    p[PFCW_MSG_HMI_CONFIG_BRIGHTNESS_PCT_OFFSET] = (uint8_t)PFCW_HMI_CONFIG_BRIGHTNESS_PCT;
    p[PFCW_MSG_HMI_CONFIG_FLAGS_OFFSET] = (uint8_t)PFCW_HMI_CONFIG_FLAGS;
}

static uint32_t alarm_ids(uint8_t level, uint8_t profile)
{
    if (level == PFCW_HMI_LEVEL_PRELIMINARY) {
        return profile == PFCW_HMI_PROFILE_FMVSS127 ? PFCW_HMI_ALARM_FMVSS127_PRELIMINARY
                                                    : PFCW_HMI_ALARM_PAPER_PRELIMINARY;
    }
    if (level == PFCW_HMI_LEVEL_COLLISION) {
        return profile == PFCW_HMI_PROFILE_FMVSS127 ? PFCW_HMI_ALARM_FMVSS127_COLLISION
                                                    : PFCW_HMI_ALARM_PAPER_COLLISION;
    }
    return 0;
}

void pfcw_hmi_pack_alert(uint8_t p[PFCW_MSG_HMI_ALERT_STATE_BYTES], uint8_t level, uint8_t profile,
                         const pfcw_hmi_warn_t *w)
{
    /* a field out of its range is "not valid", never clamped: a clamped TTC would look like a real one */
    uint32_t valid = 0;
    uint32_t ttc = 0;
    uint32_t range = 0;
    int32_t speed = 0;
    uint32_t track = 0;
    if (w->ttc_valid && w->ttc_ms <= 0xFFFFu) {
        valid |= ALERT_TTC;
        ttc = w->ttc_ms;
    }
    if (w->range_valid && w->range_cm <= 0xFFFFu) {
        valid |= ALERT_RANGE;
        range = w->range_cm;
    }
    if (w->track_id != 0) {
        valid |= ALERT_TRACK;
        track = w->track_id;
        if (w->closing_cms >= INT16_MIN && w->closing_cms <= INT16_MAX) {
            valid |= ALERT_SPEED;
            speed = w->closing_cms;
        }
    }
    uint32_t ids = alarm_ids(level, profile);
    p[PFCW_MSG_HMI_ALERT_STATE_LEVEL_OFFSET] = level;
    p[PFCW_MSG_HMI_ALERT_STATE_VALID_OFFSET] = (uint8_t)valid;
    put_u16(p + PFCW_MSG_HMI_ALERT_STATE_TTC_MS_OFFSET, ttc);
    put_u16(p + PFCW_MSG_HMI_ALERT_STATE_RANGE_CM_OFFSET, range);
    put_u16(p + PFCW_MSG_HMI_ALERT_STATE_CLOSING_SPEED_CMS_OFFSET, (uint32_t)speed & 0xFFFFu);
    put_u16(p + PFCW_MSG_HMI_ALERT_STATE_TRACK_ID_OFFSET, track);
    p[PFCW_MSG_HMI_ALERT_STATE_VOICE_OFFSET] = (uint8_t)(ids & 0xFFu);
    p[PFCW_MSG_HMI_ALERT_STATE_FLASH_OFFSET] = (uint8_t)((ids >> 8) & 0xFFu);
    p[PFCW_MSG_HMI_ALERT_STATE_TONE_OFFSET] = (uint8_t)((ids >> 16) & 0xFFu);
    p[PFCW_MSG_HMI_ALERT_STATE_FLAGS_OFFSET] = 0;
}

void pfcw_hmi_out_clear(pfcw_hmi_out_t *out)
{
    out->len = 0;
    out->frames = 0;
    out->dropped = 0;
}

pfcw_hmi_status_t pfcw_hmi_stream_init(pfcw_hmi_stream_t *s, uint8_t profile)
{
    memset(s, 0, sizeof(*s));
    s->profile = profile;
    s->status = (uint16_t)PFCW_HMI_DSP_STATUS_CAMERA_OK;
    if (profile != PFCW_HMI_PROFILE_PAPER && profile != PFCW_HMI_PROFILE_FMVSS127) {
        s->started = 0xFFu;
        return PFCW_HMI_STATUS_BAD_INPUT;
    }
    return PFCW_HMI_STATUS_OK;
}

static pfcw_hmi_status_t send(pfcw_hmi_stream_t *s, pfcw_hmi_out_t *out, uint8_t type, const uint8_t *p,
                              uint32_t n)
{
    pfcw_hmi_status_t st = pfcw_hmi_put_frame(out, type, s->seq, p, n);
    if (st == PFCW_HMI_STATUS_OK) {
        s->seq = (uint8_t)(s->seq + 1u);
        s->frames_sent++;
    } else {
        s->frames_dropped++;
    }
    return st;
}

static pfcw_hmi_status_t worse(pfcw_hmi_status_t a, pfcw_hmi_status_t b)
{
    return a != PFCW_HMI_STATUS_OK ? a : b;
}

/* A frame the device must not miss (CONFIG, FAULT, an ALERT_STATE change): HMI_ALERT_COPIES copies with one seq;
 * the device acts on the first that arrives and takes the rest as retransmissions whose ACK was lost. The stream
 * reads no ACKs, so the copies stand in for the retransmissions. A copy that does not fit is dropped (out->dropped);
 * the seq is used when at least one went out. */
static pfcw_hmi_status_t send_copies(pfcw_hmi_stream_t *s, pfcw_hmi_out_t *out, uint8_t type, const uint8_t *p,
                                     uint32_t n)
{
    pfcw_hmi_status_t st = PFCW_HMI_STATUS_OK;
    uint32_t sent = 0;
    for (uint32_t i = 0; i < PFCW_HMI_ALERT_COPIES; i++) {
        pfcw_hmi_status_t c = pfcw_hmi_put_frame(out, type, s->seq, p, n);
        sent += c == PFCW_HMI_STATUS_OK ? 1u : 0u;
        st = worse(st, c);
    }
    if (sent) {
        s->seq = (uint8_t)(s->seq + 1u);
        s->frames_sent++;
    } else {
        s->frames_dropped++;
    }
    return st;
}

pfcw_hmi_status_t pfcw_hmi_stream_timers(pfcw_hmi_stream_t *s, uint64_t until_ms, pfcw_hmi_out_t *out)
{
    if (s->started == 0xFFu) {
        return PFCW_HMI_STATUS_BAD_INPUT;
    }
    pfcw_hmi_status_t st = PFCW_HMI_STATUS_OK;
    for (;;) {
        uint64_t t_hb = s->hb_k * PFCW_HMI_HEARTBEAT_PERIOD_MS;
        uint64_t t_next = (s->repeat_armed && s->next_repeat_ms < t_hb) ? s->next_repeat_ms : t_hb;
        if (t_next > until_ms) {
            return st;
        }
        /* a heartbeat and a repeat due together: the heartbeat first, as golden's <= does */
        if (!s->repeat_armed || t_hb <= s->next_repeat_ms) {
            uint8_t p[PFCW_MSG_HMI_HEARTBEAT_BYTES];
            pfcw_hmi_pack_heartbeat(p, (uint32_t)(t_hb & 0xFFFFFFFFu), s->status);
            st = worse(st, send(s, out, PFCW_HMI_TYPE_HEARTBEAT, p, sizeof(p)));
            s->hb_k++;
        } else {
            st = worse(st, send(s, out, PFCW_HMI_TYPE_ALERT_STATE, s->alert, sizeof(s->alert)));
            s->next_repeat_ms += PFCW_HMI_ALERT_REPEAT_MS;
        }
    }
}

static uint8_t fault_of_reason(uint8_t reason)
{
    switch (reason) {
    case PFCW_HMI_REASON_NO_FRAMES:
        return (uint8_t)PFCW_HMI_FAULT_NO_CAMERA_FRAMES;
    case PFCW_HMI_REASON_FROZEN_FRAMES:
        return (uint8_t)PFCW_HMI_FAULT_FROZEN_FRAMES;
    case PFCW_HMI_REASON_IMPLAUSIBLE:
        return (uint8_t)PFCW_HMI_FAULT_IMPLAUSIBLE;
    case PFCW_HMI_REASON_LINK_ERROR:
        return (uint8_t)PFCW_HMI_FAULT_LINK_ERROR;
    case PFCW_HMI_REASON_CAMERA_BLOCKED:
        return (uint8_t)PFCW_HMI_FAULT_CAMERA_BLOCKED;
    case PFCW_HMI_REASON_VIDEO_ERROR:
        return (uint8_t)PFCW_HMI_FAULT_VIDEO_ERROR;
    default:
        return 0; /* a FAULT level for another reason has no FAULT code: golden sends level NONE only */
    }
}

static int alert_state_differs(const uint8_t *a, const uint8_t *b)
{
    static const uint8_t at[] = {PFCW_MSG_HMI_ALERT_STATE_LEVEL_OFFSET, PFCW_MSG_HMI_ALERT_STATE_VOICE_OFFSET,
                                 PFCW_MSG_HMI_ALERT_STATE_FLASH_OFFSET, PFCW_MSG_HMI_ALERT_STATE_TONE_OFFSET,
                                 PFCW_MSG_HMI_ALERT_STATE_FLAGS_OFFSET};
    for (uint32_t i = 0; i < sizeof at; i++) {
        if (a[at[i]] != b[at[i]]) {
            return 1;
        }
    }
    return 0;
}

pfcw_hmi_status_t pfcw_hmi_stream_update(pfcw_hmi_stream_t *s, uint64_t t_ms, const pfcw_hmi_warn_t *w,
                                         pfcw_hmi_out_t *out)
{
    if (s->started == 0xFFu || w->level > PFCW_HMI_LEVEL_FAULT || (s->started && t_ms < s->t_ms)) {
        return PFCW_HMI_STATUS_BAD_INPUT;
    }
    pfcw_hmi_status_t st = PFCW_HMI_STATUS_OK;
    if (!s->started) {
        s->started = 1;
        s->t_ms = t_ms;
        uint8_t p[PFCW_MSG_HMI_CONFIG_BYTES];
        pfcw_hmi_pack_config(p, s->profile);
        st = worse(st, send_copies(s, out, PFCW_HMI_TYPE_CONFIG, p, sizeof(p)));
    }
    st = worse(st, pfcw_hmi_stream_timers(s, t_ms, out));
    s->t_ms = t_ms;

    uint8_t fault = w->level == PFCW_HMI_LEVEL_FAULT ? fault_of_reason(w->reason) : 0;
    if (fault != s->fault) {
        uint8_t p[PFCW_MSG_HMI_FAULT_BYTES];
        if (s->fault) {
            pfcw_hmi_pack_fault(p, s->fault, 0, 0);
            st = worse(st, send_copies(s, out, PFCW_HMI_TYPE_FAULT, p, sizeof(p)));
        }
        if (fault) {
            pfcw_hmi_pack_fault(p, fault, 1, 0);
            st = worse(st, send_copies(s, out, PFCW_HMI_TYPE_FAULT, p, sizeof(p)));
        }
        s->fault = fault;
    }
    uint8_t level = w->level == PFCW_HMI_LEVEL_FAULT ? (uint8_t)PFCW_HMI_LEVEL_NONE : w->level;
    uint8_t a[PFCW_MSG_HMI_ALERT_STATE_BYTES];
    pfcw_hmi_pack_alert(a, level, s->profile, w);

    uint32_t status = fault ? 0u : PFCW_HMI_DSP_STATUS_CAMERA_OK;
    if (w->track_id) {
        status |= PFCW_HMI_DSP_STATUS_TARGET_TRACKED;
    }
    if (fault) {
        status |= PFCW_HMI_DSP_STATUS_FAULT_ACTIVE;
    }
    if (level != PFCW_HMI_LEVEL_NONE) {
        status |= PFCW_HMI_DSP_STATUS_ALERT_ACTIVE;
    }
    s->status = (uint16_t)status;

    int changed = !s->have_alert || alert_state_differs(a, s->alert);
    memcpy(s->alert, a, sizeof(a));
    s->have_alert = 1;
    if (changed) {
        st = worse(st, send_copies(s, out, PFCW_HMI_TYPE_ALERT_STATE, a, sizeof(a)));
        s->repeat_armed = level != PFCW_HMI_LEVEL_NONE;
        s->next_repeat_ms = t_ms + PFCW_HMI_ALERT_REPEAT_MS;
    } else if (level == PFCW_HMI_LEVEL_NONE) {
        s->repeat_armed = 0;
    }
    return st;
}

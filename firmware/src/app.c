/* The per-frame main loop; see pfcw_app.h and the twin golden/fixed/app_q.py. */
#include "pfcw_app.h"

#include <string.h>

#include "pfcw_fxmath.h"

_Static_assert(PFCW_LINK_MAX_ROIS <= PFCW_MAX_RECORDS, "more ROIs than candidates");
_Static_assert(PFCW_APP_STAGES_INTEGRATED < (1u << 16), "READY.stages is a u16");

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

static uint32_t now_cycles(const pfcw_app_t *a)
{
    return a->cycles ? a->cycles() : 0u;
}

/* ------------------------------------------------------------------------------------------- self-test */

static const uint8_t hmi_example[] = {0x00, 0x01, 0x12, 0x05, 0x06, 0xe8, 0x03, 0x7d, 0x20,
                                      0x7d, 0x20, 0x01, 0x7d, 0x20, 0xe7, 0xa9, 0x00};

uint16_t pfcw_app_selftest(pfcw_app_t *scratch)
{
    uint32_t fail = PFCW_APP_SELFTEST_OK;
    static const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    if (pfcw_hmi_crc16(check, 9, 0xFFFFu) != 0x29B1u) {
        fail |= PFCW_APP_SELFTEST_CRC16;
    }
    if (pfcw_link_crc32(check, 9, 0) != 0xCBF43926u) {
        fail |= PFCW_APP_SELFTEST_CRC32;
    }
    uint8_t hb[PFCW_MSG_HMI_HEARTBEAT_BYTES];
    pfcw_hmi_pack_heartbeat(hb, 1000u, (uint16_t)PFCW_HMI_DSP_STATUS_CAMERA_OK);
    pfcw_hmi_out_clear(&scratch->hmi_out);
    if (pfcw_hmi_put_frame(&scratch->hmi_out, PFCW_HMI_TYPE_HEARTBEAT, 5, hb, sizeof(hb)) != PFCW_HMI_STATUS_OK ||
        scratch->hmi_out.len != sizeof(hmi_example) ||
        memcmp(scratch->hmi_out.buf, hmi_example, sizeof(hmi_example)) != 0) {
        fail |= PFCW_APP_SELFTEST_HMI_EXAMPLE;
    }
    pfcw_hmi_out_clear(&scratch->hmi_out);

    /* a FRAME_END whose bytes need escaping (0x00 and 0x7D), through the encoder and the parser */
    uint8_t fe[PFCW_MSG_LINK_FRAME_END_BYTES] = {0x7D, 0x00, 0x12, 0x34, 0x00, 0x7D, 0x7D, 0x01};
    uint32_t n = 0;
    pfcw_link_status_t st = pfcw_link_put_frame(scratch->tx, sizeof(scratch->tx), PFCW_LINK_TYPE_FRAME_END, 0x7D,
                                                fe, sizeof(fe), &n);
    pfcw_link_rx_init(&scratch->rx);
    pfcw_link_status_t got = PFCW_LINK_STATUS_PENDING;
    for (uint32_t i = 0; st == PFCW_LINK_STATUS_OK && i < n; i++) {
        pfcw_link_status_t s = pfcw_link_feed(&scratch->rx, scratch->tx[i]);
        got = s != PFCW_LINK_STATUS_PENDING ? s : got;
    }
    uint32_t fn = 0;
    uint32_t t = 0;
    if (got == PFCW_LINK_STATUS_OK) {
        pfcw_link_read_frame_end(scratch->rx.msg.payload, &fn, &t);
    }
    if (got != PFCW_LINK_STATUS_OK || scratch->rx.msg.seq != 0x7D || fn != 0x3412007Du || t != 0x017D7D00u) {
        fail |= PFCW_APP_SELFTEST_LINK_LOOPBACK;
    }

    /* int64 products, rounding and the integer root: where a compiler or its runtime could go wrong */
    pfcw_fx_flags_t fl = 0;
    if (pfcw_mul_q(-3, 1, 1, &fl) != -1 || pfcw_mul_q(46341, 46341, 0, &fl) != INT32_MAX ||
        fl != PFCW_FX_STATUS_SATURATED || pfcw_div_round(-7, 2, &fl) != -4 ||
        pfcw_isqrt64(UINT64_C(0xFFFFFFFE00000001)) != 0xFFFFFFFFu || pfcw_rshift_round(-INT64_C(5), 1) != -2) {
        fail |= PFCW_APP_SELFTEST_FXMATH;
    }
    return (uint16_t)fail;
}

/* ------------------------------------------------------------------------------------------- replies */

static void reply(pfcw_app_t *a, uint8_t type, const uint8_t *p, uint32_t n)
{
    uint32_t w = 0;
    if (pfcw_link_put_frame(a->tx + a->tx_len, PFCW_APP_TX_BYTES - a->tx_len, type, a->tx_seq, p, n, &w) !=
        PFCW_LINK_STATUS_OK) {
        a->count.tx_dropped++;
        return;
    }
    a->tx_len += w;
    a->tx_seq = (uint8_t)(a->tx_seq + 1u);
}

static void reset_frame(pfcw_app_t *a)
{
    a->have_records = 0;
    a->have_warn = 0;
    a->rois_taken = 0;
    a->frame_status = PFCW_APP_FRAME_OK;
    memset(a->roi_seen, 0, sizeof(a->roi_seen));
}

void pfcw_app_init(pfcw_app_t *a, uint8_t profile, uint32_t (*cycles)(void))
{
    memset(a, 0, sizeof(*a));
    uint16_t selftest = pfcw_app_selftest(a); /* a is the work space: it is cleared again below */
    memset(a, 0, sizeof(*a));
    a->selftest = selftest;
    a->cycles = cycles;
    pfcw_link_rx_init(&a->rx);
    if (pfcw_hmi_stream_init(&a->hmi, profile) != PFCW_HMI_STATUS_OK) {
        pfcw_hmi_stream_init(&a->hmi, (uint8_t)PFCW_HMI_PROFILE_PAPER); /* the paper profile, not silence */
    }
    reset_frame(a);
    uint8_t p[PFCW_MSG_LINK_READY_BYTES];
    put_u16(p + PFCW_MSG_LINK_READY_FW_VERSION_OFFSET, PFCW_APP_FW_VERSION);
    put_u16(p + PFCW_MSG_LINK_READY_TABLE_VERSION_OFFSET, PFCW_TABLE_VERSION);
    put_u16(p + PFCW_MSG_LINK_READY_STAGES_OFFSET, PFCW_APP_STAGES_INTEGRATED);
    put_u16(p + PFCW_MSG_LINK_READY_SELFTEST_OFFSET, a->selftest);
    put_u32(p + PFCW_MSG_LINK_READY_MAX_PAYLOAD_OFFSET, PFCW_LINK_MAX_PAYLOAD);
    reply(a, PFCW_LINK_TYPE_READY, p, sizeof(p));
}

/* ---------------------------------------------------------------------------------------- the stages */

/* records (integrated): the stream checks ran when RECORDS arrived; here the frame is checked whole */
static void stage_records(pfcw_app_t *a, uint32_t frame_number)
{
    if (!a->have_records) {
        a->frame_status |= PFCW_APP_FRAME_NO_RECORDS;
    } else if (a->hdr.frame_number != frame_number) {
        a->frame_status |= PFCW_APP_FRAME_NUMBER_MISMATCH;
        a->count.number_mismatch++;
    }
}

/* rank (not integrated): every record stays a candidate, in record order */
static void stage_rank(pfcw_app_t *a)
{
    (void)a;
}

/* corners (not integrated): each ROI was checked and counted on arrival (on_roi); here the records left
 * without one are counted */
static void stage_corners(pfcw_app_t *a)
{
    if (a->have_records && a->hdr.record_count > a->rois_taken) {
        a->count.rois_missing += (uint32_t)(a->hdr.record_count - a->rois_taken);
    }
}

/* pose, track, ttc (not integrated): nothing is computed; the warn output below carries their result */
static void stage_pose(pfcw_app_t *a)
{
    (void)a;
}

static void stage_track(pfcw_app_t *a)
{
    (void)a;
}

static void stage_ttc(pfcw_app_t *a)
{
    (void)a;
}

/* warn (not integrated): the host's WARN_INJECT for this frame, else level NONE without a track */
static void stage_warn(pfcw_app_t *a, pfcw_hmi_warn_t *w)
{
    memset(w, 0, sizeof(*w));
    if (!a->have_warn) {
        a->frame_status |= PFCW_APP_FRAME_NO_WARN;
        a->count.no_warn++;
        return;
    }
    w->level = a->warn.level;
    w->reason = a->warn.reason;
    w->ttc_valid = (uint8_t)(a->warn.valid & 1u);
    w->range_valid = (uint8_t)((a->warn.valid >> 1) & 1u);
    w->ttc_ms = a->warn.ttc_ms;
    w->range_cm = a->warn.range_cm;
    w->closing_cms = a->warn.closing_cms;
    w->track_id = a->warn.track_id;
}

static void hmi_update(pfcw_app_t *a, uint64_t t, const pfcw_hmi_warn_t *w)
{
    uint32_t before = a->hmi_out.dropped;
    (void)pfcw_hmi_stream_update(&a->hmi, t, w, &a->hmi_out); /* t never decreases, w is in range: never refused */
    if (a->hmi_out.dropped != before) {
        a->count.hmi_dropped += a->hmi_out.dropped - before;
        a->frame_status |= PFCW_APP_FRAME_HMI_OVERFLOW;
    }
    a->hmi_t = t;
}

/* hmi (integrated): the frame's time on the HMI time line: the last frame's plus the frame time step (ms since
 * the first frame, never backwards) */
static void stage_hmi(pfcw_app_t *a, uint32_t time_ms, const pfcw_hmi_warn_t *w)
{
    if (!a->have_frame) {
        a->have_frame = 1;
        a->frame_t = 0;
    } else {
        uint32_t d = time_ms - a->last_frame_raw_ms;
        /* behind (more than 2^31 ms ahead reads as behind), or a step the watchdog would have caught: a camera
         * restart or a bad time, not time passing; following it could mean millions of heartbeats */
        if (d > PFCW_APP_MAX_FRAME_STEP_MS) {
            a->frame_status |= PFCW_APP_FRAME_TIME_JUMP;
            a->count.time_jumps++;
        } else {
            a->frame_t += d;
        }
    }
    a->last_frame_raw_ms = time_ms;
    /* after a watchdog stall the HMI time line is ahead of the frames: it waits for them, then both go on */
    a->frame_t = a->frame_t > a->hmi_t ? a->frame_t : a->hmi_t;
    hmi_update(a, a->frame_t, w);
}

void pfcw_app_process_frame(pfcw_app_t *a, uint32_t frame_number, uint32_t time_ms, uint32_t now_ms)
{
    pfcw_hmi_warn_t w;
    if (a->watchdog_fault) {
        a->watchdog_fault = 0;
        a->frame_status |= PFCW_APP_FRAME_WATCHDOG_RECOVERED;
    }
    stage_records(a, frame_number);
    stage_rank(a);
    stage_corners(a);
    stage_pose(a);
    stage_track(a);
    stage_ttc(a);
    stage_warn(a, &w);
    stage_hmi(a, time_ms, &w);
    a->last_frame_local = now_ms;
    a->count.frames++;

    uint32_t c = now_cycles(a);
    a->frame_cycles += c - a->cycle_mark;
    a->cycle_mark = c;
    uint8_t p[PFCW_MSG_LINK_FRAME_ACK_BYTES];
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_FRAME_NUMBER_OFFSET, frame_number);
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_CYCLES_OFFSET, a->frame_cycles);
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_RX_ERRORS_OFFSET, a->rx.count.errors);
    put_u16(p + PFCW_MSG_LINK_FRAME_ACK_HMI_FRAMES_OFFSET, a->hmi_out.frames & 0xFFFFu);
    put_u16(p + PFCW_MSG_LINK_FRAME_ACK_STATUS_OFFSET, a->frame_status);
    reply(a, PFCW_LINK_TYPE_FRAME_ACK, p, sizeof(p));
    a->frame_cycles = 0;
    reset_frame(a);
}

/* ---------------------------------------------------------------------------------------- messages */

static void begin_frame(pfcw_app_t *a)
{
    if (a->have_records) {
        a->count.frames_unterminated++;
    }
    reset_frame(a);
}

static void on_records(pfcw_app_t *a, const uint8_t *p)
{
    begin_frame(a);
    pfcw_link_records_header(p, &a->hdr);
    for (uint32_t i = 0; i < a->hdr.record_count; i++) { /* <= MAX_RECORDS: the stream checks passed */
        pfcw_link_records_record(p, i, &a->records[i]);
    }
    a->have_records = 1;
    a->count.records_ok++;
}

static void on_roi(pfcw_app_t *a, const uint8_t *p)
{
    pfcw_link_roi_t roi;
    pfcw_link_read_roi(p, &roi);
    uint32_t k = roi.candidate;
    if (!a->have_records || roi.frame_number != a->hdr.frame_number || k >= a->hdr.record_count ||
        (a->roi_seen[k / 8u] >> (k % 8u)) & 1u) {
        a->count.rois_rejected++;
        a->frame_status |= PFCW_APP_FRAME_ROI_REJECTED;
        return;
    }
    if (a->rois_taken >= PFCW_LINK_MAX_ROIS) {
        a->count.rois_dropped++;
        a->frame_status |= PFCW_APP_FRAME_ROI_REJECTED;
        return;
    }
    const pfcw_record_t *r = &a->records[k];
    uint32_t x1 = (uint32_t)roi.x0 + roi.w - 1u;
    uint32_t y1 = (uint32_t)roi.y0 + roi.h - 1u;
    if (x1 >= a->hdr.width || y1 >= a->hdr.height || roi.x0 > r->x0 || roi.y0 > r->y0 || x1 < r->x1 || y1 < r->y1) {
        a->count.rois_rejected++;
        a->frame_status |= PFCW_APP_FRAME_ROI_REJECTED;
        return;
    }
    a->roi_seen[k / 8u] = (uint8_t)(a->roi_seen[k / 8u] | (1u << (k % 8u)));
    a->rois_taken++;
    a->count.rois_ok++;
    /* corners (not integrated): the ROI would be searched here, while its pixels are in the link buffer */
}

static pfcw_app_event_t on_message(pfcw_app_t *a, uint32_t now_ms)
{
    const pfcw_link_msg_t *m = &a->rx.msg;
    switch (m->type) {
    case PFCW_LINK_TYPE_RECORDS:
        on_records(a, m->payload);
        return PFCW_APP_EVENT_NONE;
    case PFCW_LINK_TYPE_ROI:
        on_roi(a, m->payload);
        return PFCW_APP_EVENT_NONE;
    case PFCW_LINK_TYPE_OWN_MOTION:
        pfcw_link_read_own_motion(m->payload, &a->own);
        a->have_own = 1;
        a->count.own_motion++;
        return PFCW_APP_EVENT_NONE;
    case PFCW_LINK_TYPE_WARN_INJECT:
        pfcw_link_read_warn_inject(m->payload, &a->warn);
        a->have_warn = 1;
        return PFCW_APP_EVENT_NONE;
    case PFCW_LINK_TYPE_FRAME_END: {
        uint32_t fn = 0;
        uint32_t t = 0;
        pfcw_link_read_frame_end(m->payload, &fn, &t);
        pfcw_app_process_frame(a, fn, t, now_ms);
        return PFCW_APP_EVENT_FRAME;
    }
    case PFCW_LINK_TYPE_STOP:
        a->stopped = 1;
        return PFCW_APP_EVENT_STOP;
    default:
        return PFCW_APP_EVENT_NONE; /* the parser passes host -> DSP types only */
    }
}

pfcw_app_event_t pfcw_app_rx(pfcw_app_t *a, const uint8_t *data, uint32_t n, uint32_t now_ms, uint32_t *consumed)
{
    if (a->stopped) {
        *consumed = n;
        return PFCW_APP_EVENT_STOP;
    }
    a->cycle_mark = now_cycles(a);
    pfcw_app_event_t ev = PFCW_APP_EVENT_NONE;
    uint32_t i = 0;
    while (i < n && ev == PFCW_APP_EVENT_NONE) {
        pfcw_link_status_t st = pfcw_link_feed(&a->rx, data[i++]);
        if (st == PFCW_LINK_STATUS_OK) {
            ev = on_message(a, now_ms);
        } else if (st == PFCW_LINK_STATUS_BAD_STREAM) {
            begin_frame(a); /* a rejected RECORDS still starts a frame: it has no candidates */
            a->count.records_bad++;
        }
    }
    *consumed = i;
    a->frame_cycles += now_cycles(a) - a->cycle_mark;
    return ev;
}

pfcw_app_event_t pfcw_app_tick(pfcw_app_t *a, uint32_t now_ms)
{
    /* armed by the first frame: before it the HMI device's own start-up timeout shows the fault */
    if (!a->have_frame || a->stopped) {
        return PFCW_APP_EVENT_NONE;
    }
    uint32_t quiet = now_ms - a->last_frame_local;
    if (!a->watchdog_fault && quiet < PFCW_APP_WATCHDOG_MS) {
        return PFCW_APP_EVENT_NONE;
    }
    /* the HMI time line goes on at the local clock's pace from the last frame */
    uint64_t t = a->frame_t + quiet;
    t = t > a->hmi_t ? t : a->hmi_t;
    uint32_t before = a->hmi_out.len;
    if (!a->watchdog_fault) {
        a->watchdog_fault = 1;
        a->count.watchdog_trips++;
        pfcw_hmi_warn_t w;
        memset(&w, 0, sizeof(w));
        w.level = (uint8_t)PFCW_HMI_LEVEL_FAULT;
        w.reason = (uint8_t)PFCW_HMI_REASON_NO_FRAMES;
        hmi_update(a, t, &w);
    } else {
        uint32_t dropped = a->hmi_out.dropped;
        (void)pfcw_hmi_stream_timers(&a->hmi, t, &a->hmi_out);
        a->count.hmi_dropped += a->hmi_out.dropped - dropped;
        a->hmi_t = t;
    }
    return a->hmi_out.len != before ? PFCW_APP_EVENT_FRAME : PFCW_APP_EVENT_NONE;
}

uint32_t pfcw_app_hmi_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap)
{
    uint32_t n = a->hmi_out.len < cap ? a->hmi_out.len : cap;
    memcpy(dst, a->hmi_out.buf, n);
    if (n == a->hmi_out.len) {
        pfcw_hmi_out_clear(&a->hmi_out);
    } else { /* a small dst takes the bytes in pieces: nothing is lost */
        memmove(a->hmi_out.buf, a->hmi_out.buf + n, a->hmi_out.len - n);
        a->hmi_out.len -= n;
    }
    return n;
}

uint32_t pfcw_app_tx_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap)
{
    uint32_t n = a->tx_len < cap ? a->tx_len : cap;
    memcpy(dst, a->tx, n);
    memmove(a->tx, a->tx + n, a->tx_len - n);
    a->tx_len -= n;
    return n;
}

void pfcw_app_get_counters(const pfcw_app_t *a, pfcw_app_counters_t *c, pfcw_link_counters_t *link)
{
    *c = a->count;
    *link = a->rx.count;
}

uint32_t pfcw_app_size(void)
{
    return (uint32_t)sizeof(pfcw_app_t);
}

/* FPGA/host -> DSP link parser and record stream checks; see pfcw_link.h and the twin golden/fixed/link_q.py. */
#include "pfcw_link.h"

#include <stddef.h>
#include <string.h>

#include "pfcw_corners.h" /* the ROI rule */
#include "pfcw_hmi.h"     /* the warn-inject level range */

#define LINK_DELIM 0x00u
#define LINK_ESC 0x7Du
#define LINK_ESC_XOR 0x20u

#define OWN_MOTION_VALID_MASK 0x0007u
#define WARN_VALID_MASK 0x03u
#define FRAME_FLAGS_KNOWN \
    (PFCW_FLAG_RECORD_OVERFLOW | PFCW_FLAG_LABEL_OVERFLOW | PFCW_FLAG_THR_ADAPTIVE | PFCW_FLAG_COLOUR_GATE)

_Static_assert(PFCW_LINK_MAX_PAYLOAD == PFCW_MSG_LINK_ROI_BYTES + 3u * PFCW_LINK_ROI_MAX_PIXELS,
               "LINK_MAX_PAYLOAD must be the largest ROI");
_Static_assert(PFCW_LINK_MAX_PAYLOAD >= PFCW_HDR_BYTES + PFCW_MAX_RECORDS * PFCW_REC_BYTES + PFCW_TRL_BYTES,
               "a full RECORDS stream must fit one link frame");
_Static_assert(PFCW_LINK_MAX_PAYLOAD <= 0xFFFFu, "the length field is a u16");

static uint32_t get_u16(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8);
}

static uint32_t get_u32(const uint8_t *p)
{
    return get_u16(p) | (get_u16(p + 2) << 16);
}

static int16_t get_s16(const uint8_t *p)
{
    uint32_t v = get_u16(p);
    /* two's complement by arithmetic, not by a conversion that C11 leaves implementation-defined */
    return (int16_t)(v >= 0x8000u ? (int32_t)v - 0x10000 : (int32_t)v);
}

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

/* The word-wise loops below read and write the link bytes as uint32_t through a 4-byte memcpy at any alignment:
 * the builtin, which -ffreestanding does not imply, so that it is one unaligned LDR/STR on the Cortex-M4 and not a
 * call. The CRC takes such a word as four bytes low byte first: the byte order of both builds (x86-64 host,
 * Cortex-M4). */
#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "link.c reads the CRC's words little-endian"
#endif

static uint32_t load_word(const uint8_t *p)
{
    uint32_t w;
    __builtin_memcpy(&w, p, sizeof(w));
    return w;
}

static void store_word(uint8_t *p, uint32_t w)
{
    __builtin_memcpy(p, &w, sizeof(w));
}

/* reflected 0x04C11DB7 (0xEDB88320), four bits at a time: entry i is i shifted through four steps. The 1 KB
 * eight-bit table would save ~31k instructions a four-candidate frame (the link CRC and the RECORDS stream CRC,
 * ~9.6 KB) but costs 888 B more image, and the flash budget (64 KB) is the harder limit today */
static const uint32_t crc_nibble[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
    0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu, 0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu,
};
#define CRC_STEP(c)                                                                                                    \
    do {                                                                                                               \
        (c) = ((c) >> 4) ^ crc_nibble[(c) & 0xFu];                                                                     \
        (c) = ((c) >> 4) ^ crc_nibble[(c) & 0xFu];                                                                     \
    } while (0)

uint32_t pfcw_link_crc32(const uint8_t *data, uint32_t n, uint32_t crc)
{
    uint32_t c = ~crc;
    const uint8_t *p = data;
    /* four bytes a step: xor-ing the word into the register low byte first is four byte steps' xors at once */
    uint32_t k = n >> 2;
    if (k != 0) {
        do { /* a test at the bottom: -Os keeps the loop as written */
            c ^= load_word(p);
            p += 4;
            CRC_STEP(c);
            CRC_STEP(c);
            CRC_STEP(c);
            CRC_STEP(c);
        } while (--k != 0);
    }
    for (k = n & 3u; k != 0; k--) {
        c ^= *p++;
        CRC_STEP(c);
    }
    return ~c;
}

void pfcw_link_rx_init(pfcw_link_rx_t *rx)
{
    memset(rx, 0, sizeof(*rx));
    rx->msg.stream_status = PFCW_STREAM_OK;
}

pfcw_stream_status_t pfcw_link_records_check(const uint8_t *p, uint32_t n)
{
    if (n >= 4 && get_u32(p + PFCW_HDR_MAGIC_OFFSET) != PFCW_STREAM_MAGIC) {
        return PFCW_STREAM_BAD_MAGIC;
    }
    if (n < PFCW_HDR_BYTES) {
        return PFCW_STREAM_TRUNCATED;
    }
    if (get_u16(p + PFCW_HDR_VERSION_OFFSET) != PFCW_STREAM_VERSION) {
        return PFCW_STREAM_BAD_VERSION;
    }
    if (get_u16(p + PFCW_HDR_HEADER_BYTES_OFFSET) != PFCW_HDR_BYTES ||
        get_u16(p + PFCW_HDR_RECORD_BYTES_OFFSET) != PFCW_REC_BYTES) {
        return PFCW_STREAM_BAD_LENGTH;
    }
    uint32_t rc = get_u16(p + PFCW_HDR_RECORD_COUNT_OFFSET);
    uint32_t total = PFCW_HDR_BYTES + rc * PFCW_REC_BYTES + PFCW_TRL_BYTES; /* < 2^23: no overflow */
    if (n < total) {
        return PFCW_STREAM_TRUNCATED;
    }
    if (n > total) {
        return PFCW_STREAM_BAD_LENGTH;
    }
    const uint8_t *t = p + total - PFCW_TRL_BYTES;
    if (get_u32(t + PFCW_TRL_TRAILER_MAGIC_OFFSET) != PFCW_STREAM_TRAILER_MAGIC) {
        return PFCW_STREAM_BAD_MAGIC;
    }
    if (get_u32(t + PFCW_TRL_TOTAL_BYTES_OFFSET) != total) {
        return PFCW_STREAM_BAD_LENGTH;
    }
    if (pfcw_link_crc32(p, total - 4u, 0) != get_u32(t + PFCW_TRL_CRC32_OFFSET)) {
        return PFCW_STREAM_BAD_CRC;
    }
    pfcw_frame_header_t h;
    pfcw_link_records_header(p, &h);
    for (uint32_t i = 0; i < rc; i++) {
        if (get_u32(p + PFCW_HDR_BYTES + i * PFCW_REC_BYTES + PFCW_REC_RESERVED_OFFSET) != 0) {
            return PFCW_STREAM_BAD_RECORD;
        }
    }
    if (h.width < 1 || h.width > PFCW_MAX_WIDTH || h.height < 1 || h.height > PFCW_MAX_HEIGHT) {
        return PFCW_STREAM_BAD_RECORD;
    }
    if (h.flags & ~FRAME_FLAGS_KNOWN) {
        return PFCW_STREAM_BAD_RECORD;
    }
    if (!(h.record_count <= h.passed_count && h.passed_count <= h.component_count &&
          h.component_count <= PFCW_LABELS_MAX) ||
        h.record_count > PFCW_MAX_RECORDS) {
        return PFCW_STREAM_BAD_RECORD;
    }
    for (uint32_t i = 0; i < rc; i++) {
        pfcw_record_t r;
        pfcw_link_records_record(p, i, &r);
        if (!(r.x0 <= r.first_x && r.first_x <= r.x1 && r.x1 < h.width && r.y0 <= r.y1 && r.y1 < h.height)) {
            return PFCW_STREAM_BAD_RECORD;
        }
        uint64_t box = (uint64_t)(r.x1 - r.x0 + 1u) * (uint64_t)(r.y1 - r.y0 + 1u);
        if (r.area < 1 || r.area > box) {
            return PFCW_STREAM_BAD_RECORD;
        }
        const uint32_t counts[9] = {r.run_count,    r.edge_count,  r.transitions,  r.blue_count,   r.yellow_count,
                                    r.green_count,  r.white_count, r.colour_count, r.top_run_count};
        for (int k = 0; k < 9; k++) {
            if (counts[k] > r.area) {
                return PFCW_STREAM_BAD_RECORD;
            }
        }
        uint64_t a = r.area;
        if ((uint64_t)r.edge_sum > 255u * a) {
            return PFCW_STREAM_BAD_RECORD;
        }
        if (!(r.x0 * a <= r.sum_x && r.sum_x <= r.x1 * a && r.y0 * a <= r.sum_y && r.sum_y <= r.y1 * a)) {
            return PFCW_STREAM_BAD_RECORD;
        }
    }
    return PFCW_STREAM_OK;
}

/* pfcw_frame_header_t is the header's bytes after its magic, pfcw_record_t a record's bytes, field by field in
 * the stream's order and sizes with no padding, and both builds are little-endian as the stream (asserted above):
 * one memcpy reads them (190 + 68 bytes of field-by-field code less on the target). */
#define HDR_FIELD(f, F)                                                                                  \
    _Static_assert(offsetof(pfcw_frame_header_t, f) + PFCW_HDR_VERSION_OFFSET == PFCW_HDR_##F##_OFFSET && \
                       sizeof(((pfcw_frame_header_t *)0)->f) == PFCW_HDR_##F##_SIZE,                    \
                   "pfcw_frame_header_t is the header's bytes")
#define REC_FIELD(f, F)                                                                                      \
    _Static_assert(offsetof(pfcw_record_t, f) == PFCW_REC_##F##_OFFSET &&                                    \
                       sizeof(((pfcw_record_t *)0)->f) == PFCW_REC_##F##_SIZE,                              \
                   "pfcw_record_t is the record's bytes")
_Static_assert(PFCW_HDR_MAGIC_OFFSET == 0 && PFCW_HDR_VERSION_OFFSET == PFCW_HDR_MAGIC_SIZE, "magic, then the fields");
_Static_assert(sizeof(pfcw_frame_header_t) == PFCW_HDR_BYTES - PFCW_HDR_VERSION_OFFSET, "no padding");
HDR_FIELD(version, VERSION);
HDR_FIELD(header_bytes, HEADER_BYTES);
HDR_FIELD(record_bytes, RECORD_BYTES);
HDR_FIELD(flags, FLAGS);
HDR_FIELD(frame_number, FRAME_NUMBER);
HDR_FIELD(width, WIDTH);
HDR_FIELD(height, HEIGHT);
HDR_FIELD(record_count, RECORD_COUNT);
HDR_FIELD(passed_count, PASSED_COUNT);
HDR_FIELD(component_count, COMPONENT_COUNT);
HDR_FIELD(threshold, THRESHOLD);
HDR_FIELD(mean_edge, MEAN_EDGE);
HDR_FIELD(top_runs, TOP_RUNS);
_Static_assert(sizeof(pfcw_record_t) == PFCW_REC_BYTES, "no padding");
REC_FIELD(x0, X0);
REC_FIELD(y0, Y0);
REC_FIELD(x1, X1);
REC_FIELD(y1, Y1);
REC_FIELD(first_x, FIRST_X);
REC_FIELD(top_run_count, TOP_RUN_COUNT);
REC_FIELD(area, AREA);
REC_FIELD(run_count, RUN_COUNT);
REC_FIELD(edge_count, EDGE_COUNT);
REC_FIELD(edge_sum, EDGE_SUM);
REC_FIELD(transitions, TRANSITIONS);
REC_FIELD(blue_count, BLUE_COUNT);
REC_FIELD(yellow_count, YELLOW_COUNT);
REC_FIELD(green_count, GREEN_COUNT);
REC_FIELD(white_count, WHITE_COUNT);
REC_FIELD(colour_count, COLOUR_COUNT);
REC_FIELD(reserved, RESERVED);
REC_FIELD(sum_x, SUM_X);
REC_FIELD(sum_y, SUM_Y);

void pfcw_link_records_header(const uint8_t *p, pfcw_frame_header_t *h)
{
    memcpy(h, p + PFCW_HDR_VERSION_OFFSET, sizeof(*h));
}

void pfcw_link_records_record(const uint8_t *p, uint32_t i, pfcw_record_t *r)
{
    memcpy(r, p + PFCW_HDR_BYTES + i * PFCW_REC_BYTES, sizeof(*r));
}

void pfcw_link_read_roi(const uint8_t *p, pfcw_link_roi_t *roi)
{
    roi->frame_number = get_u32(p + PFCW_MSG_LINK_ROI_FRAME_NUMBER_OFFSET);
    roi->candidate = (uint16_t)get_u16(p + PFCW_MSG_LINK_ROI_CANDIDATE_OFFSET);
    roi->x0 = (uint16_t)get_u16(p + PFCW_MSG_LINK_ROI_X0_OFFSET);
    roi->y0 = (uint16_t)get_u16(p + PFCW_MSG_LINK_ROI_Y0_OFFSET);
    roi->w = (uint16_t)get_u16(p + PFCW_MSG_LINK_ROI_W_OFFSET);
    roi->h = (uint16_t)get_u16(p + PFCW_MSG_LINK_ROI_H_OFFSET);
    roi->rgb = p + PFCW_MSG_LINK_ROI_BYTES;
}

void pfcw_link_read_own_motion(const uint8_t *p, pfcw_link_own_motion_t *m)
{
    m->speed = (uint16_t)get_u16(p + PFCW_MSG_LINK_OWN_MOTION_SPEED_OFFSET);
    m->yaw_rate = get_s16(p + PFCW_MSG_LINK_OWN_MOTION_YAW_RATE_OFFSET);
    m->accel = get_s16(p + PFCW_MSG_LINK_OWN_MOTION_ACCEL_OFFSET);
    m->valid = (uint16_t)get_u16(p + PFCW_MSG_LINK_OWN_MOTION_VALID_OFFSET);
}

void pfcw_link_read_warn_inject(const uint8_t *p, pfcw_link_warn_inject_t *w)
{
    w->level = p[PFCW_MSG_LINK_WARN_INJECT_LEVEL_OFFSET];
    w->reason = p[PFCW_MSG_LINK_WARN_INJECT_REASON_OFFSET];
    w->valid = p[PFCW_MSG_LINK_WARN_INJECT_VALID_OFFSET];
    w->ttc_ms = (uint16_t)get_u16(p + PFCW_MSG_LINK_WARN_INJECT_TTC_MS_OFFSET);
    w->range_cm = (uint16_t)get_u16(p + PFCW_MSG_LINK_WARN_INJECT_RANGE_CM_OFFSET);
    w->closing_cms = get_s16(p + PFCW_MSG_LINK_WARN_INJECT_CLOSING_CMS_OFFSET);
    w->track_id = (uint16_t)get_u16(p + PFCW_MSG_LINK_WARN_INJECT_TRACK_ID_OFFSET);
}

void pfcw_link_read_frame_end(const uint8_t *p, uint32_t *frame_number, uint32_t *time_ms)
{
    *frame_number = get_u32(p + PFCW_MSG_LINK_FRAME_END_FRAME_NUMBER_OFFSET);
    *time_ms = get_u32(p + PFCW_MSG_LINK_FRAME_END_TIME_MS_OFFSET);
}

void pfcw_link_read_frame_video(const uint8_t *p, uint8_t *video, uint8_t *mean_luma, uint32_t *signature)
{
    *video = p[PFCW_MSG_LINK_FRAME_END_VIDEO_OFFSET];
    *mean_luma = p[PFCW_MSG_LINK_FRAME_END_MEAN_LUMA_OFFSET];
    *signature = get_u32(p + PFCW_MSG_LINK_FRAME_END_SIGNATURE_OFFSET);
}

uint32_t pfcw_link_read_tick(const uint8_t *p)
{
    return get_u32(p + PFCW_MSG_LINK_TICK_TIME_MS_OFFSET);
}

static uint32_t fixed_size(uint8_t type)
{
    switch (type) {
    case PFCW_LINK_TYPE_OWN_MOTION:
        return PFCW_MSG_LINK_OWN_MOTION_BYTES;
    case PFCW_LINK_TYPE_FRAME_END:
        return PFCW_MSG_LINK_FRAME_END_BYTES;
    case PFCW_LINK_TYPE_WARN_INJECT:
        return PFCW_MSG_LINK_WARN_INJECT_BYTES;
    case PFCW_LINK_TYPE_STOP:
        return PFCW_MSG_LINK_STOP_BYTES;
    case PFCW_LINK_TYPE_TICK:
        return PFCW_MSG_LINK_TICK_BYTES;
    default:
        return 0;
    }
}

static pfcw_link_status_t check_roi(const uint8_t *p, uint32_t n)
{
    if (n < PFCW_MSG_LINK_ROI_BYTES) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    pfcw_link_roi_t r;
    pfcw_link_read_roi(p, &r);
    uint64_t pixels = (uint64_t)r.w * r.h;
    if ((uint64_t)n != PFCW_MSG_LINK_ROI_BYTES + 3u * pixels) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    if (r.w < 1 || r.h < 1 || pixels > PFCW_LINK_ROI_MAX_PIXELS || (uint32_t)r.x0 + r.w > PFCW_MAX_WIDTH ||
        (uint32_t)r.y0 + r.h > PFCW_MAX_HEIGHT || get_u16(p + PFCW_MSG_LINK_ROI_RESERVED_OFFSET) != 0) {
        return PFCW_LINK_STATUS_BAD_VALUE;
    }
    return PFCW_LINK_STATUS_OK;
}

static pfcw_link_status_t check_own_motion(const uint8_t *p)
{
    pfcw_link_own_motion_t m;
    pfcw_link_read_own_motion(p, &m);
    /* one encoding per message, as in the HMI protocol: a value without its validity flag is 0 */
    if ((m.valid & ~OWN_MOTION_VALID_MASK) || (!(m.valid & 1u) && m.speed) || (!(m.valid & 2u) && m.yaw_rate) ||
        (!(m.valid & 4u) && m.accel)) {
        return PFCW_LINK_STATUS_BAD_VALUE;
    }
    return PFCW_LINK_STATUS_OK;
}

static pfcw_link_status_t check_warn_inject(const uint8_t *p)
{
    pfcw_link_warn_inject_t w;
    pfcw_link_read_warn_inject(p, &w);
    if (w.level > PFCW_HMI_LEVEL_FAULT || (w.valid & ~WARN_VALID_MASK) ||
        p[PFCW_MSG_LINK_WARN_INJECT_RESERVED_OFFSET] != 0 || (!(w.valid & 1u) && w.ttc_ms) ||
        (!(w.valid & 2u) && w.range_cm) || (w.track_id == 0 && w.closing_cms != 0)) {
        return PFCW_LINK_STATUS_BAD_VALUE;
    }
    return PFCW_LINK_STATUS_OK;
}

static pfcw_link_status_t check_frame_end(const uint8_t *p)
{
    uint8_t v = 0;
    uint8_t luma = 0;
    uint32_t sig = 0;
    pfcw_link_read_frame_video(p, &v, &luma, &sig);
    const uint32_t known = (uint32_t)PFCW_LINK_VIDEO_MONITOR | (uint32_t)PFCW_LINK_VIDEO_ABORTED;
    /* one encoding per message: the monitor's fields are 0 when it did not run or the frame was aborted */
    int measured = v == (uint8_t)PFCW_LINK_VIDEO_MONITOR;
    if ((v & ~known) || ((v & PFCW_LINK_VIDEO_ABORTED) && !(v & PFCW_LINK_VIDEO_MONITOR)) ||
        get_u16(p + PFCW_MSG_LINK_FRAME_END_RESERVED_OFFSET) != 0 || (!measured && (luma || sig))) {
        return PFCW_LINK_STATUS_BAD_VALUE;
    }
    return PFCW_LINK_STATUS_OK;
}

pfcw_link_status_t pfcw_link_decode_body(const uint8_t *body, uint32_t n, pfcw_link_msg_t *msg)
{
    msg->stream_status = PFCW_STREAM_OK;
    if (n < PFCW_LINK_MIN_BODY) {
        return PFCW_LINK_STATUS_TOO_SHORT;
    }
    uint32_t plen = n - PFCW_LINK_MIN_BODY;
    msg->type = body[PFCW_MSG_LINK_HEADER_TYPE_OFFSET];
    msg->seq = body[PFCW_MSG_LINK_HEADER_SEQ_OFFSET];
    msg->length = (uint16_t)get_u16(body + PFCW_MSG_LINK_HEADER_LENGTH_OFFSET);
    msg->payload = body + PFCW_MSG_LINK_HEADER_BYTES;
    if (pfcw_link_crc32(body, n - PFCW_LINK_CRC_BYTES, 0) != get_u32(body + n - PFCW_LINK_CRC_BYTES)) {
        return PFCW_LINK_STATUS_BAD_CRC;
    }
    if (body[PFCW_MSG_LINK_HEADER_VERSION_OFFSET] != PFCW_LINK_VERSION) {
        return PFCW_LINK_STATUS_BAD_VERSION;
    }
    if (msg->length != plen) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    uint8_t t = msg->type;
    if (t != PFCW_LINK_TYPE_RECORDS && t != PFCW_LINK_TYPE_ROI && fixed_size(t) == 0) {
        return PFCW_LINK_STATUS_UNKNOWN_TYPE;
    }
    uint32_t want = fixed_size(t);
    if (want && plen != want) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    if (t == PFCW_LINK_TYPE_ROI) {
        pfcw_link_status_t st = check_roi(msg->payload, plen);
        if (st != PFCW_LINK_STATUS_OK) {
            return st;
        }
    }
    if (body[PFCW_MSG_LINK_HEADER_FLAGS_OFFSET] != 0) {
        return PFCW_LINK_STATUS_BAD_VALUE;
    }
    switch (t) {
    case PFCW_LINK_TYPE_RECORDS:
        msg->stream_status = pfcw_link_records_check(msg->payload, plen);
        return msg->stream_status == PFCW_STREAM_OK ? PFCW_LINK_STATUS_OK : PFCW_LINK_STATUS_BAD_STREAM;
    case PFCW_LINK_TYPE_OWN_MOTION:
        return check_own_motion(msg->payload);
    case PFCW_LINK_TYPE_WARN_INJECT:
        return check_warn_inject(msg->payload);
    case PFCW_LINK_TYPE_FRAME_END:
        return check_frame_end(msg->payload);
    case PFCW_LINK_TYPE_STOP:
        return get_u32(msg->payload) == PFCW_LINK_STOP_MAGIC ? PFCW_LINK_STATUS_OK : PFCW_LINK_STATUS_BAD_VALUE;
    default:
        return PFCW_LINK_STATUS_OK;
    }
}

static pfcw_link_status_t end_candidate(pfcw_link_rx_t *rx)
{
    pfcw_link_status_t st;
    if (rx->overflow) {
        st = PFCW_LINK_STATUS_TOO_LONG;
    } else if (rx->framing || rx->esc) {
        st = PFCW_LINK_STATUS_FRAMING; /* an escape right before the delimiter is illegal too */
    } else if (rx->len == 0) {
        rx->count.idle++;
        return PFCW_LINK_STATUS_PENDING;
    } else {
        st = pfcw_link_decode_body(rx->buf, rx->len, &rx->msg);
    }
    _Static_assert(PFCW_LINK_STATUS_BAD_STREAM >= PFCW_LINK_STATUS_BAD_LENGTH, "BAD_STREAM is a trusted frame");
    if (st == PFCW_LINK_STATUS_OK || st >= PFCW_LINK_STATUS_BAD_LENGTH) {
        /* CRC and version passed: the seq can be trusted (a gap of 0 adds nothing); a RECORDS frame that reached
         * the stream checks (OK or BAD_STREAM, both in here) counts their status */
        if (rx->msg.type == PFCW_LINK_TYPE_RECORDS &&
            (st == PFCW_LINK_STATUS_OK || st == PFCW_LINK_STATUS_BAD_STREAM)) {
            rx->count.by_stream[rx->msg.stream_status]++;
        }
        if (rx->have_seq) {
            rx->count.seq_gaps += (uint32_t)((rx->msg.seq - rx->next_seq) & 0xFF);
        }
        rx->have_seq = 1;
        rx->next_seq = (uint8_t)(rx->msg.seq + 1u);
    }
    if (st == PFCW_LINK_STATUS_OK) {
        rx->count.frames_ok++;
    } else {
        rx->count.errors++;
        rx->count.by_status[st]++;
    }
    return st;
}

pfcw_link_status_t pfcw_link_feed(pfcw_link_rx_t *rx, uint8_t byte)
{
    rx->count.bytes_in++;
    if (byte == LINK_DELIM) {
        pfcw_link_status_t st = rx->synced ? end_candidate(rx) : PFCW_LINK_STATUS_PENDING;
        rx->synced = 1;
        rx->len = 0;
        rx->esc = rx->framing = rx->overflow = 0;
        return st;
    }
    if (!rx->synced) {
        rx->count.unsynced_bytes++;
        return PFCW_LINK_STATUS_PENDING;
    }
    if (rx->overflow || rx->framing) {
        return PFCW_LINK_STATUS_PENDING; /* the candidate is lost already: wait for its delimiter */
    }
    uint8_t b = byte;
    if (rx->esc) {
        rx->esc = 0;
        if (byte != (LINK_DELIM ^ LINK_ESC_XOR) && byte != (LINK_ESC ^ LINK_ESC_XOR)) {
            rx->framing = 1;
            return PFCW_LINK_STATUS_PENDING;
        }
        b = (uint8_t)(byte ^ LINK_ESC_XOR);
    } else if (byte == LINK_ESC) {
        rx->esc = 1;
        return PFCW_LINK_STATUS_PENDING;
    }
    if (rx->len >= PFCW_LINK_MAX_BODY) {
        rx->overflow = 1;
        return PFCW_LINK_STATUS_PENDING;
    }
    rx->buf[rx->len++] = b;
    return PFCW_LINK_STATUS_PENDING;
}

/* Nonzero when one of the word's four bytes is a delimiter (0x00) or an escape (0x7D), i.e. when w or
 * w ^ 0x7D7D7D7D has a zero byte. */
#if defined(__ARM_FEATURE_SIMD32)
#include <arm_acle.h>
static uint32_t has_special(uint32_t w)
{
    /* UQSUB8 per byte: 1 - x saturated at 0 is 1 exactly where x is 0 */
    return __uqsub8(0x01010101u, w) | __uqsub8(0x01010101u, w ^ 0x7D7D7D7Du);
}
#else
static uint32_t has_special(uint32_t w)
{
    /* (x - 0x01010101) & ~x & 0x80808080 is nonzero exactly when a byte of x is 0: a borrow only starts at a
     * zero byte */
    uint32_t e = w ^ 0x7D7D7D7Du;
    return (((w - 0x01010101u) & ~w) | ((e - 0x01010101u) & ~e)) & 0x80808080u;
}
#endif

/* The two legal escape pairs as the little-endian u16 of their bytes (ESC first) */
#define PAIR_DELIM (LINK_ESC | ((LINK_DELIM ^ LINK_ESC_XOR) << 8))
#define PAIR_ESC (LINK_ESC | ((LINK_ESC ^ LINK_ESC_XOR) << 8))

/* What pfcw_link_feed does to a candidate's ordinary bytes and legal escape pairs, without its per-byte state:
 * unstuffs src[n] into dst until a delimiter, an illegal escape or an escape cut off by the end, which it leaves
 * to pfcw_link_feed. n must be at most the room left in the buffer: a wire byte gives at most one body byte, so
 * the body bytes always fit and none of them can overflow. Returns the wire bytes taken, *got the body bytes.
 * The loops count down in do-while form: -Os keeps them as written (a test at the bottom, no jump back to a
 * test at the top). Not inlined: inside pfcw_link_feed_n -Os runs out of registers and spills the loop bounds
 * (4.5k instructions a four-candidate frame more). */
__attribute__((noinline)) static uint32_t unstuff_run(const uint8_t *src, uint32_t n, uint8_t *dst, uint32_t *got)
{
    const uint8_t *s = src;
    const uint8_t *const end = src + n;
    uint8_t *d = dst;
    for (;;) {
        /* ordinary bytes four at a time: the ROI pixels are long runs of them */
        uint32_t k = (uint32_t)(end - s) >> 2;
        if (k != 0) {
            do {
                uint32_t w = load_word(s);
                if (has_special(w)) {
                    break;
                }
                store_word(d, w);
                s += 4;
                d += 4;
            } while (--k != 0);
        }
        /* the rest of the run byte by byte */
        while (s != end && *s != LINK_DELIM && *s != LINK_ESC) {
            *d++ = *s++;
        }
        /* then escape pairs: the RECORDS stream's zero bytes come in runs of them */
        k = (uint32_t)(end - s) >> 1;
        if (k != 0) {
            do {
                uint32_t pair = (uint32_t)s[0] | ((uint32_t)s[1] << 8);
                if (pair != PAIR_DELIM && pair != PAIR_ESC) {
                    break;
                }
                *d++ = (uint8_t)((pair >> 8) ^ LINK_ESC_XOR);
                s += 2;
            } while (--k != 0);
        }
        /* a delimiter, an illegal or a cut escape: the state machine's */
        if (s == end || *s == LINK_DELIM || *s == LINK_ESC) {
            break;
        }
    }
    *got = (uint32_t)(d - dst);
    return (uint32_t)(s - src);
}

pfcw_link_status_t pfcw_link_feed_n(pfcw_link_rx_t *rx, const uint8_t *data, uint32_t n, uint32_t *consumed)
{
    /* pfcw_link_feed's result byte for byte: inside a candidate, runs of ordinary bytes and escape pairs are
     * unstuffed in bulk; every other byte (delimiters, the escapes a run leaves, the byte that finds the buffer
     * full, all bytes before the first delimiter or of a candidate lost already) goes through pfcw_link_feed */
    uint32_t i = 0;
    while (i < n) {
        if (rx->synced && !rx->esc && !rx->framing && !rx->overflow) {
            uint32_t room = PFCW_LINK_MAX_BODY - rx->len;
            uint32_t left = n - i;
            uint32_t got = 0;
            uint32_t k = unstuff_run(data + i, left < room ? left : room, rx->buf + rx->len, &got);
            rx->len += got;
            rx->count.bytes_in += k;
            i += k;
            if (i == n) {
                break;
            }
        }
        pfcw_link_status_t st = pfcw_link_feed(rx, data[i++]);
        if (st != PFCW_LINK_STATUS_PENDING) {
            *consumed = i;
            return st;
        }
    }
    *consumed = n;
    return PFCW_LINK_STATUS_PENDING;
}

pfcw_link_status_t pfcw_link_put_frame(uint8_t *out, uint32_t cap, uint8_t type, uint8_t seq,
                                       const uint8_t *payload, uint32_t n, uint32_t *written)
{
    *written = 0;
    if (n > PFCW_LINK_MAX_PAYLOAD) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    uint8_t head[PFCW_MSG_LINK_HEADER_BYTES];
    head[PFCW_MSG_LINK_HEADER_VERSION_OFFSET] = (uint8_t)PFCW_LINK_VERSION;
    head[PFCW_MSG_LINK_HEADER_TYPE_OFFSET] = type;
    head[PFCW_MSG_LINK_HEADER_SEQ_OFFSET] = seq;
    head[PFCW_MSG_LINK_HEADER_FLAGS_OFFSET] = 0;
    put_u16(head + PFCW_MSG_LINK_HEADER_LENGTH_OFFSET, n);
    uint8_t crc[PFCW_LINK_CRC_BYTES];
    put_u32(crc, pfcw_link_crc32(payload, n, pfcw_link_crc32(head, sizeof(head), 0)));
    const uint8_t *parts[3] = {head, payload, crc};
    const uint32_t sizes[3] = {sizeof(head), n, sizeof(crc)};
    uint32_t k = 0;
    if (cap < 1) {
        return PFCW_LINK_STATUS_BAD_LENGTH;
    }
    out[k++] = LINK_DELIM;
    for (int part = 0; part < 3; part++) {
        for (uint32_t i = 0; i < sizes[part]; i++) {
            uint8_t b = parts[part][i];
            int special = b == LINK_DELIM || b == LINK_ESC;
            if (k + (special ? 2u : 1u) + 1u > cap) { /* + 1: the closing delimiter */
                return PFCW_LINK_STATUS_BAD_LENGTH;
            }
            if (special) {
                out[k++] = LINK_ESC;
                out[k++] = (uint8_t)(b ^ LINK_ESC_XOR);
            } else {
                out[k++] = b;
            }
        }
    }
    out[k++] = LINK_DELIM;
    *written = k;
    return PFCW_LINK_STATUS_OK;
}

int pfcw_link_roi_rect(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, uint32_t width, uint32_t height,
                       uint32_t *rx0, uint32_t *ry0, uint32_t *w, uint32_t *h)
{
    *rx0 = *ry0 = *w = *h = 0;
    if (x0 > x1 || y0 > y1 || x1 >= width || y1 >= height || width > PFCW_MAX_WIDTH || height > PFCW_MAX_HEIGHT) {
        return 1;
    }
    /* the corners module's rule: the ROI it will accept is the one it defines */
    pfcw_corners_rect_t r;
    if (pfcw_corners_roi((int32_t)x0, (int32_t)y0, (int32_t)x1, (int32_t)y1, (int32_t)width, (int32_t)height,
                         &r) != PFCW_CORNERS_STATUS_OK) {
        return 1;
    }
    *rx0 = (uint32_t)r.x0;
    *ry0 = (uint32_t)r.y0;
    *w = (uint32_t)(r.x1 - r.x0 + 1);
    *h = (uint32_t)(r.y1 - r.y0 + 1);
    return 0;
}

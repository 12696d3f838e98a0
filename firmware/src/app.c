/* The per-frame main loop; see pfcw_app.h and the twin golden/fixed/app_q.py. */
#include "pfcw_app.h"

#include <string.h>

#include "pfcw_fxmath.h"

/* A build with -DPFCW_APP_PRESET and -I<dir> holding a generated pfcw_app_preset.h (sim/fw/pipeline.py
 * write_preset: `static const uint8_t pfcw_app_preset[]`, a pfcw_app_config_t's bytes from golden's camera,
 * plate and default parameters) configures itself in pfcw_app_init: the target has no other way to get its
 * configuration (the link has no configuration message). The default builds have none. */
#ifdef PFCW_APP_PRESET
#include "pfcw_app_preset.h"
#endif

/* A test build fed over QEMU's slow emulated UART by a loaded host may see more than the table's watchdog
 * time between two frames that a camera would deliver 33 ms apart; such a build raises the limit so that a
 * byte-for-byte comparison with the twin (which runs on frame times only) is not at the host's mercy. */
#ifdef PFCW_APP_TEST_WATCHDOG_MS
#define APP_WATCHDOG_MS ((uint32_t)(PFCW_APP_TEST_WATCHDOG_MS))
#else
#define APP_WATCHDOG_MS PFCW_APP_WATCHDOG_MS
#endif

/* What FRAME_ACK.cycles reports (app_cycles): the total unless a bench build says a stage */
#ifndef PFCW_APP_BENCH_STAGE
#define PFCW_APP_BENCH_STAGE PFCW_APP_CYCLES_TOTAL
#endif
_Static_assert(PFCW_APP_BENCH_STAGE >= PFCW_APP_CYCLES_TOTAL && PFCW_APP_BENCH_STAGE <= PFCW_APP_CYCLES_CLASSIFY,
               "PFCW_APP_BENCH_STAGE is an app_cycles value");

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
    uint32_t used = 0;
    if (st == PFCW_LINK_STATUS_OK) { /* the frame whole, as pfcw_app_rx takes it: OK at its last byte */
        got = pfcw_link_feed_n(&scratch->rx, scratch->tx, n, &used);
    }
    uint32_t fn = 0;
    uint32_t t = 0;
    if (got == PFCW_LINK_STATUS_OK) {
        pfcw_link_read_frame_end(scratch->rx.msg.payload, &fn, &t);
    }
    if (got != PFCW_LINK_STATUS_OK || used != n || scratch->rx.msg.seq != 0x7D || fn != 0x3412007Du ||
        t != 0x017D7D00u) {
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
    a->n_plates = 0;
    a->frozen = 0;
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
#ifdef PFCW_APP_PRESET
    {
        pfcw_app_config_t c;
        _Static_assert(sizeof(pfcw_app_preset) == sizeof(c), "preset is a pfcw_app_config_t");
        memcpy(&c, pfcw_app_preset, sizeof(c)); /* little-endian int32 fields, as the target */
        (void)pfcw_app_configure(a, &c);         /* refused: FRAME_ACK says not_configured */
    }
#endif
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

/* rank (integrated): each ROI's candidate was scored on arrival (on_roi); here the frame's plates are selected
 * as golden.detect.dsp_side does (rank_candidates' selection of up to RANK_RANK_FACTOR x APP_MAX_PLATES, the IoU
 * merge, at most APP_MAX_PLATES), in rank's order. The candidates are in record order, so ties go to the lower
 * record as in golden. */
static void stage_rank(pfcw_app_t *a)
{
    a->n_plates = 0;
    if (!a->have_records || a->rois_taken == 0) {
        return;
    }
    int32_t n = pfcw_rank_plates(a->score, (int32_t)a->rois_taken, (int32_t)PFCW_APP_MAX_PLATES, a->plates);
    a->n_plates = n > 0 ? n : 0; /* -1 cannot happen: rois_taken <= LINK_MAX_ROIS, APP_MAX_PLATES >= 1 */
    a->count.plates += (uint32_t)a->n_plates;
}

/* corners (integrated, inside rank): each ROI's corners were fitted by pfcw_rank_score on arrival (on_roi); here
 * the records left without an ROI are counted */
static void stage_corners(pfcw_app_t *a)
{
    if (a->have_records && a->hdr.record_count > a->rois_taken) {
        a->count.rois_missing += (uint32_t)(a->hdr.record_count - a->rois_taken);
    }
}

/* The frame's time on the HMI time line (ms since the first frame, never backwards): the last frame's plus the
 * frame time step. Also the tracker's and the warning machine's time (x 1000 us), so that a time jump, which
 * the HMI time line does not follow, shows there as a repeated time (refused, stage_failed). */
static void stage_time(pfcw_app_t *a, uint32_t time_ms)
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
}

/* golden plate_width_px on the Q16 corners: the mean of the top (TL-TR) and bottom (BL-BR) edge lengths.
 * Differences of corners_coord values (|c| <= 2^31) squared in uint64 (each < 2^62, the sum < 2^63), the
 * integer root of a Q32 sum is Q16; the mean rounds half up. Result track_px Q16 (the same 16 fraction bits). */
static uint32_t edge_q16(const int32_t *c, int i, int j)
{
    int64_t dx = (int64_t)c[2 * j] - c[2 * i];
    int64_t dy = (int64_t)c[2 * j + 1] - c[2 * i + 1];
    uint64_t s = (uint64_t)(dx * dx) + (uint64_t)(dy * dy);
    return pfcw_isqrt64(s); /* floor of the root */
}

static int32_t width_q16(const int32_t c[8], pfcw_fx_flags_t *fl)
{
    _Static_assert(PFCW_Q_CORNERS_COORD_FRAC_BITS == PFCW_Q_TRACK_PX_FRAC_BITS, "width_px in corners' format");
    /* two edges < 2^32 each summed in int64, halved with rounding; saturated (flagged) past int32, which a frame
     * of at most 2^14 px never reaches */
    return pfcw_sat32(pfcw_rshift_round((int64_t)edge_q16(c, 0, 1) + edge_q16(c, 3, 2), 1), fl);
}

/* pose (integrated): IPPE on the corners of each plate rank selected, in rank's order (a plate without fitted
 * corners has no pose, as in golden), corners_coord Q16 -> pose_px Q8 by a rounding shift; the plate size of
 * the classified type (or the config's). A solve that is OK gives one measurement:
 * the better candidate, and the second where it is OK in front of the camera (golden measurements_from_poses:
 * a finite error and T_z > 0). Returns the measurement count. */
static uint32_t stage_pose(pfcw_app_t *a)
{
    uint32_t n = 0;
    if (!a->have_records) {
        return 0;
    }
    for (int32_t j = 0; j < a->n_plates; j++) {
        const pfcw_app_cand_t *cd = &a->cand[a->plates[j]];
        const pfcw_rank_score_t *sc = &a->score[a->plates[j]];
        if (!sc->fitted || sc->corners.status != (int32_t)PFCW_CORNERS_STATUS_OK) {
            continue;
        }
        const int32_t *corners = sc->corners.corners;
        pfcw_pose_plate_t plate = a->cfg.plate;
        uint32_t key = a->cfg.plate_key;
        if (a->cfg.use_classify) { /* no type, no size: dropped, as golden drops a plate without a size */
            if (cd->plate < 0 || pfcw_classify_plate_size(cd->plate, &plate) != PFCW_CLASSIFY_STATUS_OK) {
                continue;
            }
            key = (uint32_t)cd->plate + 1u; /* 0 is the tracker's unknown key */
        }
        int32_t q8[8];
        for (int i = 0; i < 8; i++) { /* |c| < 2^31 Q16 -> Q8: 8 bits fewer, always fits */
            q8[i] = (int32_t)pfcw_rshift_round(corners[i],
                                               (int)(PFCW_Q_CORNERS_COORD_FRAC_BITS - PFCW_Q_POSE_PX_FRAC_BITS));
        }
        pfcw_pose_result_t pr;
        if (pfcw_pose_ippe(q8, &a->cfg.cam, &plate, &pr) != PFCW_POSE_STATUS_OK) {
            continue;
        }
        a->count.poses_ok++;
        if (n >= PFCW_TRACK_MAX_MEASUREMENTS) {
            a->count.meas_dropped++;
            a->frame_status |= PFCW_APP_FRAME_MEAS_DROPPED;
            continue;
        }
        pfcw_plate_meas_t *m = &a->meas[n];
        memset(m, 0, sizeof(*m));
        m->key = key;
        pfcw_fx_flags_t wfl = 0;
        m->width_px = width_q16(corners, &wfl);
        m->n_cand = 0;
        for (uint32_t c = 0; c < 2; c++) {
            const pfcw_pose_cand_t *pc = &pr.cand[c];
            if (pc->status != (int32_t)PFCW_POSE_STATUS_OK || pc->t[2] <= 0) {
                continue;
            }
            int32_t R[3][3];
            for (int i = 0; i < 9; i++) {
                R[i / 3][i % 3] = pc->r[i];
            }
            uint32_t fl = 0;
            pfcw_track_cand_from_pose((const int32_t(*)[3])R, pc->t, pc->err, &a->cfg.track, &m->cand[m->n_cand],
                                      &fl);
            m->n_cand++;
        }
        /* a measurement the tracker would refuse (and with it the whole frame) is not made: no candidate in
         * front, or no width */
        if (m->n_cand > 0 && m->width_px > 0) {
            n++;
        }
    }
    return n;
}

/* track (integrated): t_us = HMI time line ms x 1000 (exact in int64). A refused update (time not increasing
 * after a time jump) leaves no tracks this frame; TABLE_FULL still gives the tracks updated. */
static void stage_track(pfcw_app_t *a, int64_t t_us, uint32_t n_meas)
{
    uint32_t fl = 0;
    uint32_t n_out = 0;
    pfcw_track_status_t st = pfcw_track_update(&a->tracker, t_us, a->meas, n_meas, &a->cfg.track, a->tracks, &n_out,
                                               &fl);
    if (st == PFCW_TRACK_STATUS_OK || st == PFCW_TRACK_STATUS_TABLE_FULL) {
        a->n_tracks = n_out;
    } else {
        a->n_tracks = 0;
    }
    if (st != PFCW_TRACK_STATUS_OK) {
        a->frame_status |= PFCW_APP_FRAME_STAGE_FAILED;
        a->count.stage_failures++;
    }
}

/* Q conversions of the link's own motion (LINK_SPEED Q8, LINK_YAW_RATE Q12, LINK_ACCEL Q8) into warn's
 * (warn_speed Q16, warn_yaw_rate Q24, warn_accel Q16): left shifts, exact (16-bit fields, at most 2^28). */
static void own_motion(const pfcw_app_t *a, pfcw_own_motion_t *o)
{
    o->speed_mps = (int32_t)a->own.speed *
                   (int32_t)(1u << (PFCW_Q_WARN_SPEED_FRAC_BITS - PFCW_Q_LINK_SPEED_FRAC_BITS));
    o->yaw_rate_rps = (int32_t)a->own.yaw_rate *
                      (int32_t)(1u << (PFCW_Q_WARN_YAW_RATE_FRAC_BITS - PFCW_Q_LINK_YAW_RATE_FRAC_BITS));
    o->accel_mps2 = (int32_t)a->own.accel *
                    (int32_t)(1u << (PFCW_Q_WARN_ACCEL_FRAC_BITS - PFCW_Q_LINK_ACCEL_FRAC_BITS));
}

/* Q16 (ttc_time s, track_pos m, track_speed m/s) x scale (1000 ms, 100 cm, 100 cm/s) -> integer units: int64
 * product (|x| < 2^31, scale <= 1000), rounding shift by 16. */
static int64_t q16_to_units(int32_t x, int32_t scale)
{
    return pfcw_rshift_round((int64_t)x * scale, 16);
}

/* ttc, warn (integrated): the threat of the live tracks, its TTCs, one state machine tick; then the output in
 * HMI units (golden AlertState.from_si: ms, cm, cm/s; a negative TTC or range, or range INF, is not valid). */
static void stage_warn(pfcw_app_t *a, int64_t t_us, pfcw_hmi_warn_t *w)
{
    _Static_assert(PFCW_Q_TTC_TIME_FRAC_BITS == 16 && PFCW_Q_TRACK_POS_FRAC_BITS == 16, "q16_to_units");
    memset(w, 0, sizeof(*w));
    if (a->configured) {
        pfcw_own_motion_t own;
        own_motion(a, &own);
        pfcw_camera_health_t health = {1u, a->frozen, 1u}; /* see pfcw_app.h: frozen from the signature */
        int32_t idx = -1;
        const pfcw_track_state_t *threat = 0;
        const pfcw_ttc_result_t *ttc = 0;
        if (pfcw_warn_select_threat(a->tracks, a->n_tracks, &own, &a->cfg.warn, &idx) == PFCW_WARN_STATUS_OK &&
            idx >= 0) {
            threat = &a->tracks[idx];
            if (pfcw_ttc_for_track(threat, &a->cfg.warn.ttc, &a->ttc) == PFCW_TTC_CALL_OK) {
                ttc = &a->ttc;
            }
        }
        pfcw_warn_output_t *o = &a->warn_out;
        if (pfcw_warn_update(&a->warn_state, t_us, threat, &own, &health, ttc, &a->cfg.warn, o) ==
            PFCW_WARN_STATUS_OK) {
            w->level = (uint8_t)o->level;
            w->reason = (uint8_t)o->reason;
            if (o->ttc_valid && o->ttc_s >= 0) {
                w->ttc_valid = 1;
                w->ttc_ms = (uint32_t)q16_to_units(o->ttc_s, 1000); /* < 2^31 x 1000 / 2^16: fits */
            }
            if (o->range_m != PFCW_WARN_METRIC_INF && o->range_m >= 0) {
                w->range_valid = 1;
                w->range_cm = (uint32_t)q16_to_units(o->range_m, 100);
            }
            if (o->track_id) {
                w->closing_cms = (int32_t)q16_to_units(o->closing_speed_mps, 100); /* |x| < 2^31 x 100 / 2^16 */
                w->track_id = (uint16_t)(o->track_id > 0xFFFFu ? 0xFFFFu : o->track_id);
            }
        } else {
            a->frame_status |= PFCW_APP_FRAME_STAGE_FAILED;
            a->count.stage_failures++;
        }
    }
    if (a->have_warn) { /* test mode: the host's output replaces the stage's */
        a->frame_status |= PFCW_APP_FRAME_INJECTED;
        memset(w, 0, sizeof(*w));
        w->level = a->warn.level;
        w->reason = a->warn.reason;
        w->ttc_valid = (uint8_t)(a->warn.valid & 1u);
        w->range_valid = (uint8_t)((a->warn.valid >> 1) & 1u);
        w->ttc_ms = a->warn.ttc_ms;
        w->range_cm = a->warn.range_cm;
        w->closing_cms = a->warn.closing_cms;
        w->track_id = a->warn.track_id;
    } else if (!a->configured) {
        a->frame_status |= PFCW_APP_FRAME_NO_WARN;
        a->count.no_warn++;
    }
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

/* hmi (integrated): the frame's warning at its time on the HMI time line (stage_time) */
static void stage_hmi(pfcw_app_t *a, const pfcw_hmi_warn_t *w)
{
    hmi_update(a, a->frame_t, w);
}

/* The local clock: the latest TICK once one came (a time-stepped co-simulation), else the port's. */
static uint32_t local_ms(const pfcw_app_t *a, uint32_t now_ms)
{
    return a->have_tick ? a->tick_ms : now_ms;
}

/* The frame's video and link health: returns its app fault cause (an HMI_REASON_*, 0 good) and sets the
 * frozen flag for the warn stage. Aborted and black frames and frames with link errors count towards their app
 * fault; a frozen frame (signature equal to the previous frame's) is the warn stage's (golden's frozen rule). */
static uint8_t stage_video(pfcw_app_t *a, uint8_t video, uint8_t luma, uint32_t sig)
{
    uint32_t errs = a->rx.count.errors + a->rx.count.seq_gaps;
    int link_bad = errs != a->link_mark;
    a->link_mark = errs;
    uint8_t cause = 0;
    if (video & PFCW_LINK_VIDEO_ABORTED) {
        cause = (uint8_t)PFCW_HMI_REASON_VIDEO_ERROR;
        a->have_sig = 0;
    } else if (video & PFCW_LINK_VIDEO_MONITOR) {
        if (luma < PFCW_APP_BLACK_LUMA) {
            cause = (uint8_t)PFCW_HMI_REASON_CAMERA_BLOCKED;
        } else if (a->have_sig && sig == a->prev_sig) { /* black frames repeat trivially: blocked, not frozen */
            a->frame_status |= PFCW_APP_FRAME_VIDEO_BAD;
            a->frozen = 1;
        }
        a->have_sig = 1;
        a->prev_sig = sig;
    }
    if (cause) {
        a->frame_status |= PFCW_APP_FRAME_VIDEO_BAD;
    }
    if (link_bad) {
        a->frame_status |= PFCW_APP_FRAME_LINK_BAD;
        a->count.link_bad++;
        cause = cause ? cause : (uint8_t)PFCW_HMI_REASON_LINK_ERROR;
    }
    if (a->frame_status & PFCW_APP_FRAME_VIDEO_BAD) {
        a->count.video_bad++;
    }
    return cause;
}

/* App faults: APP_FAULT_FRAMES frames in a row with the same cause raise it, APP_FAULT_CLEAR_FRAMES good frames
 * in a row clear it (another bad cause keeps the active one). */
static void stage_fault(pfcw_app_t *a, uint8_t cause)
{
    if (cause) {
        a->bad_run = cause == a->bad_cause ? a->bad_run + 1u : 1u;
        a->bad_cause = cause;
        a->good_run = 0;
        if (!a->fault && a->bad_run >= PFCW_APP_FAULT_FRAMES) {
            a->fault = cause;
            a->count.fault_trips++;
        }
    } else {
        a->bad_run = 0;
        a->bad_cause = 0;
        if (a->fault && ++a->good_run >= PFCW_APP_FAULT_CLEAR_FRAMES) {
            a->fault = 0;
            a->good_run = 0;
        }
    }
    if (a->fault) {
        a->frame_status |= PFCW_APP_FRAME_FAULT;
    }
}

void pfcw_app_process_frame(pfcw_app_t *a, uint32_t frame_number, uint32_t time_ms, uint32_t now_ms, uint8_t video,
                            uint8_t luma, uint32_t sig)
{
    pfcw_hmi_warn_t w;
    /* FRAME_ACK.hmi_frames: this frame's own frames, not those of a TICK before it that the caller may or may
     * not have drained yet (the heartbeats run at every TICK) */
    uint32_t hmi_frames0 = a->hmi_out.frames;
    if (a->watchdog_fault) {
        a->watchdog_fault = 0;
        a->frame_status |= PFCW_APP_FRAME_WATCHDOG_RECOVERED;
    }
    stage_records(a, frame_number);
    stage_time(a, time_ms);
    stage_fault(a, stage_video(a, video, luma, sig));
    int64_t t_us = (int64_t)a->frame_t * 1000; /* < 2^63: frame_t is ms since the first frame */
    uint32_t c0 = now_cycles(a);
    stage_rank(a);
    a->stage_cycles[PFCW_APP_CYCLES_CORNERS] += now_cycles(a) - c0;
    stage_corners(a);
    c0 = now_cycles(a);
    if (a->configured) {
        /* a flagged frame or an active fault: no measurements, the tracks coast (and age out by the tracker's
         * rules) */
        uint32_t n = (a->frame_status & (PFCW_APP_FRAME_VIDEO_BAD | PFCW_APP_FRAME_FAULT)) ? 0u : stage_pose(a);
        uint32_t c1 = now_cycles(a);
        a->stage_cycles[PFCW_APP_CYCLES_POSE] += c1 - c0;
        c0 = c1;
        stage_track(a, t_us, n);
    } else {
        a->frame_status |= PFCW_APP_FRAME_NOT_CONFIGURED;
    }
    stage_warn(a, t_us, &w);
    a->stage_cycles[PFCW_APP_CYCLES_TRACK_WARN] += now_cycles(a) - c0;
    if (a->fault) { /* the app fault replaces the warn stage's output: no warning can start during it */
        memset(&w, 0, sizeof(w));
        w.level = (uint8_t)PFCW_HMI_LEVEL_FAULT;
        w.reason = a->fault;
    }
    stage_hmi(a, &w);
    a->last_frame_local = local_ms(a, now_ms);
    a->count.frames++;

    uint32_t c = now_cycles(a);
    a->frame_cycles += c - a->cycle_mark;
    a->cycle_mark = c;
    uint8_t p[PFCW_MSG_LINK_FRAME_ACK_BYTES];
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_FRAME_NUMBER_OFFSET, frame_number);
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_CYCLES_OFFSET,
            PFCW_APP_BENCH_STAGE == PFCW_APP_CYCLES_TOTAL ? a->frame_cycles : a->stage_cycles[PFCW_APP_BENCH_STAGE]);
    put_u32(p + PFCW_MSG_LINK_FRAME_ACK_RX_ERRORS_OFFSET, a->rx.count.errors);
    put_u16(p + PFCW_MSG_LINK_FRAME_ACK_HMI_FRAMES_OFFSET, (a->hmi_out.frames - hmi_frames0) & 0xFFFFu);
    put_u16(p + PFCW_MSG_LINK_FRAME_ACK_STATUS_OFFSET, a->frame_status);
    reply(a, PFCW_LINK_TYPE_FRAME_ACK, p, sizeof(p));
    a->frame_cycles = 0;
    memset(a->stage_cycles, 0, sizeof(a->stage_cycles));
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
        pfcw_record_t r;
        pfcw_link_records_record(p, i, &r);
        pfcw_app_record_t *d = &a->records[i];
        d->x0 = r.x0;
        d->y0 = r.y0;
        d->x1 = r.x1;
        d->y1 = r.y1;
        d->area = r.area;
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
    const pfcw_app_record_t *r = &a->records[k];
    uint32_t x1 = (uint32_t)roi.x0 + roi.w - 1u;
    uint32_t y1 = (uint32_t)roi.y0 + roi.h - 1u;
    if (x1 >= a->hdr.width || y1 >= a->hdr.height || roi.x0 > r->x0 || roi.y0 > r->y0 || x1 < r->x1 || y1 < r->y1) {
        a->count.rois_rejected++;
        a->frame_status |= PFCW_APP_FRAME_ROI_REJECTED;
        return;
    }
    a->roi_seen[k / 8u] = (uint8_t)(a->roi_seen[k / 8u] | (1u << (k % 8u)));
    /* rank and corners (integrated): the candidate is scored now, while its pixels are in the link buffer; the
     * candidates are kept in record order */
    uint32_t pos = a->rois_taken;
    while (pos > 0 && a->cand[pos - 1u].record > k) {
        a->cand[pos] = a->cand[pos - 1u];
        a->score[pos] = a->score[pos - 1u];
        pos--;
    }
    pfcw_app_cand_t *cd = &a->cand[pos];
    pfcw_rank_score_t *sc = &a->score[pos];
    cd->record = k;
    cd->plate = -1;
    const uint8_t *px = p + PFCW_MSG_LINK_ROI_BYTES;
    int32_t pixel_count = r->area > (uint32_t)INT32_MAX ? INT32_MAX : (int32_t)r->area;
    uint32_t c0 = now_cycles(a);
    pfcw_rank_status_t rs = pfcw_rank_score(px, roi.x0, roi.y0, roi.w, roi.h, (int32_t)(3u * roi.w),
                                            (int32_t)a->hdr.width, (int32_t)a->hdr.height, (int32_t)r->x0,
                                            (int32_t)r->y0, (int32_t)r->x1, (int32_t)r->y1, pixel_count, &a->work, sc);
    uint32_t c1 = now_cycles(a);
    a->stage_cycles[PFCW_APP_CYCLES_CORNERS] += c1 - c0;
    if (sc->fitted && sc->corners.status == (int32_t)PFCW_CORNERS_STATUS_OK) {
        a->count.corners_ok++;
    }
    /* classify: the type of each candidate rank may select (the plate decision), while the pixels are here: on
     * the fitted quad with the camera (true aspect), else on the plate box (golden dsp_side) */
    if (rs == PFCW_RANK_STATUS_OK && sc->plate && a->configured && a->cfg.use_classify) {
        int fit_ok = sc->fitted && sc->corners.status == (int32_t)PFCW_CORNERS_STATUS_OK;
        if (pfcw_classify_plate(px, roi.x0, roi.y0, roi.w, roi.h, (int32_t)(3u * roi.w),
                                fit_ok ? sc->corners.corners : 0, fit_ok ? 0 : sc->box, a->cfg.region, &a->cfg.cam,
                                &a->classify_res) == PFCW_CLASSIFY_STATUS_OK) {
            cd->plate = a->classify_res.plate;
            a->count.classify_ok++;
        }
    }
    a->stage_cycles[PFCW_APP_CYCLES_CLASSIFY] += now_cycles(a) - c1;
    a->rois_taken++;
    a->count.rois_ok++;
}

/* The local clock becomes the TICK's time. The first TICK restarts the watchdog's quiet time (the port's clock
 * it replaces is unrelated); a step backwards or longer than APP_MAX_FRAME_STEP_MS is a time jump (counted): the
 * clock is re-based so that the quiet time carries over, as a frame time jump does not move the HMI time line
 * (a jump of hours would otherwise mean millions of heartbeats). */
static void on_tick(pfcw_app_t *a, uint32_t t)
{
    if (!a->have_tick) {
        a->last_frame_local = t;
    } else {
        uint32_t d = t - a->tick_ms;
        if (d > PFCW_APP_MAX_FRAME_STEP_MS) {
            a->last_frame_local += d;
            a->count.time_jumps++;
        }
    }
    a->have_tick = 1;
    a->tick_ms = t;
    a->count.ticks++;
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
        uint8_t video = 0;
        uint8_t luma = 0;
        uint32_t sig = 0;
        pfcw_link_read_frame_end(m->payload, &fn, &t);
        pfcw_link_read_frame_video(m->payload, &video, &luma, &sig);
        pfcw_app_process_frame(a, fn, t, now_ms, video, luma, sig);
        return PFCW_APP_EVENT_FRAME;
    }
    case PFCW_LINK_TYPE_TICK:
        on_tick(a, pfcw_link_read_tick(m->payload));
        return pfcw_app_tick(a, now_ms); /* the watchdog at the new time: FRAME when it sent HMI bytes */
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
        /* up to and including the byte that ends a candidate, as pfcw_link_feed byte by byte (the twin's rx) */
        uint32_t used = 0;
        pfcw_link_status_t st = pfcw_link_feed_n(&a->rx, data + i, n - i, &used);
        i += used;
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
    uint32_t quiet = local_ms(a, now_ms) - a->last_frame_local;
    if (!a->watchdog_fault && quiet < APP_WATCHDOG_MS) {
        /* on the local clock (TICK's or the port's) the heartbeats keep their time between frames too: a camera
         * dropout must not fall silent until the watchdog trips, or the device would take it for a dead line
         * (HMI_LINE_SILENCE_MS). hmi_t stays: the frames' time line is the camera's. */
        uint32_t len0 = a->hmi_out.len;
        uint32_t dropped = a->hmi_out.dropped;
        (void)pfcw_hmi_stream_timers(&a->hmi, a->frame_t + quiet, &a->hmi_out);
        a->count.hmi_dropped += a->hmi_out.dropped - dropped;
        return a->hmi_out.len != len0 ? PFCW_APP_EVENT_FRAME : PFCW_APP_EVENT_NONE;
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
        /* frames that arrive broken are a link fault, not a camera's */
        int broken = a->rx.count.errors + a->rx.count.seq_gaps != a->link_mark;
        w.reason = (uint8_t)(broken ? PFCW_HMI_REASON_LINK_ERROR : PFCW_HMI_REASON_NO_FRAMES);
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

pfcw_app_config_status_t pfcw_app_configure(pfcw_app_t *a, const pfcw_app_config_t *c)
{
    if (a == 0 || c == 0) {
        return PFCW_APP_CONFIG_STATUS_NULL_ARG;
    }
    const int32_t max_f = (int32_t)(PFCW_POSE_MAX_FOCAL_PX << PFCW_Q_POSE_CAM_FRAC_BITS);
    if (c->cam.fx <= 0 || c->cam.fy <= 0 || c->cam.fx > max_f || c->cam.fy > max_f) {
        return PFCW_APP_CONFIG_STATUS_BAD_CAMERA;
    }
    const int32_t max_p = (int32_t)(PFCW_POSE_MAX_PLATE_M << PFCW_Q_POSE_PLATE_FRAC_BITS);
    if (c->plate.width <= 0 || c->plate.height <= 0 || c->plate.width > max_p || c->plate.height > max_p) {
        return PFCW_APP_CONFIG_STATUS_BAD_PLATE;
    }
    if (c->use_classify > 1u) {
        return PFCW_APP_CONFIG_STATUS_BAD_CLASSIFY;
    }
    if (!pfcw_track_config_ok(&c->track)) {
        return PFCW_APP_CONFIG_STATUS_BAD_TRACK;
    }
    if (!pfcw_warn_config_ok(&c->warn)) {
        return PFCW_APP_CONFIG_STATUS_BAD_WARN;
    }
    a->cfg = *c;
    a->configured = 1;
    pfcw_track_init(&a->tracker);
    pfcw_warn_init(&a->warn_state);
    a->n_tracks = 0;
    memset(&a->warn_out, 0, sizeof(a->warn_out));
    return PFCW_APP_CONFIG_STATUS_OK;
}

uint32_t pfcw_app_get_pipeline(const pfcw_app_t *a, pfcw_warn_output_t *warn, pfcw_track_state_t *tracks)
{
    *warn = a->warn_out;
    memcpy(tracks, a->tracks, a->n_tracks * sizeof(a->tracks[0]));
    return a->n_tracks;
}

uint32_t pfcw_app_config_size(void)
{
    return (uint32_t)sizeof(pfcw_app_config_t);
}

uint32_t pfcw_app_size(void)
{
    return (uint32_t)sizeof(pfcw_app_t);
}

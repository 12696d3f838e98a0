/* The DSP's per-frame main loop, portable (docs/dsp-link.md): link bytes in -> messages -> the pipeline, one
 * call per stage in pfcw_app_process_frame -> HMI frames out (USART2) and FRAME_ACK replies (USART1).
 * Which stages are integrated is APP_STAGES_INTEGRATED (also in READY.stages): all of them. Rank and corners
 * run on each ROI as it arrives (pfcw_rank_score, which fits the corners itself; then classify of the
 * candidates the plate decision accepts, when the config says so, while the pixels are in the link buffer); at
 * FRAME_END pfcw_rank_plates selects the frame's plates (golden.detect.dsp_side: selection, IoU merge, at most
 * APP_MAX_PLATES) and pose (IPPE), track, ttc, warn run on those only, in the selected order; then hmi.
 * The pipeline past corners needs pfcw_app_configure (camera intrinsics, plate, tracker and warning
 * parameters); the link has no configuration message, so the port or the host calls it. Camera health: the
 * record stream carries no pixels, so frame_received = 1 at every FRAME_END, frame_frozen = FRAME_END's signature
 * equal to the previous frame's, measurement_plausible = 1; missing frames are the watchdog's. Own motion: the last
 * OWN_MOTION (0 until one came). WARN_INJECT stays as a test mode: it replaces the warn stage's output for its
 * frame. A watchdog raises FAULT NO_CAMERA_FRAMES when no FRAME_END came for APP_WATCHDOG_MS of local time and
 * clears it with the next frame. Local time is the port's clock until the first TICK, then the latest TICK's
 * (a time-stepped co-simulation clock). FRAME_END's video status (the FPGA frame monitor) and the link's error
 * counters give the app faults (video error, camera blocked, link error: APP_FAULT_FRAMES bad frames raise one,
 * APP_FAULT_CLEAR_FRAMES good ones clear it) and the warn stage's frozen-frame input. Corners are assumed undistorted (a camera without lens distortion, or a
 * rectified image): no undistortion stage.
 * Bit-true twin: golden/fixed/app_q.py (same names without pfcw_app_). */
#ifndef PFCW_APP_H
#define PFCW_APP_H

#include <stdint.h>

#include "pfcw_classify.h"
#include "pfcw_corners.h"
#include "pfcw_formats.h"
#include "pfcw_hmi.h"
#include "pfcw_link.h"
#include "pfcw_pose.h"
#include "pfcw_rank.h"
#include "pfcw_track.h"
#include "pfcw_ttc.h"
#include "pfcw_warn.h"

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
    uint32_t corners_ok;  /* ROIs whose corners were found (status OK) */
    uint32_t poses_ok;    /* candidates whose pose solve was OK (measurements) */
    uint32_t meas_dropped; /* measurements beyond TRACK_MAX_MEASUREMENTS */
    uint32_t stage_failures; /* track or warn calls that returned a failure status */
    uint32_t classify_ok;    /* plate candidates whose plate type was found (use_classify) */
    uint32_t plates;         /* plates selected by rank (pfcw_rank_plates), over all frames */
    uint32_t ticks;          /* TICK messages taken (the co-simulation clock) */
    uint32_t video_bad;      /* frames the video status flagged (aborted, black, frozen) */
    uint32_t link_bad;       /* frames with link errors or seq gaps since the previous FRAME_END */
    uint32_t fault_trips;    /* app faults raised (video error, camera blocked, link error) */
} pfcw_app_counters_t;

/* Everything the pipeline past corners needs. use_classify = 1: each candidate's plate type from
 * pfcw_classify_plate (with its corners and the camera, in `region`), its size from pfcw_classify_plate_size,
 * tracker key = type + 1; a candidate whose type is not found is dropped (golden: no size, no pose). 0: the
 * plate and plate_key below for every candidate (golden's plate_prior). */
typedef struct pfcw_app_config {
    pfcw_pose_camera_t cam;    /* intrinsics, pose_cam Q16 px */
    pfcw_pose_plate_t plate;   /* plate width, height, pose_plate Q24 m (use_classify = 0) */
    uint32_t plate_key;        /* tracker key id of every measurement, 0 = unknown (use_classify = 0) */
    int32_t region;            /* pfcw_plates_region_t for classify */
    uint32_t use_classify;     /* 0 or 1 */
    pfcw_track_config_t track; /* tracker parameters and the camera mounting (track_config) */
    pfcw_warn_config_t warn;   /* warning parameters, with the TTC ones (warn_config) */
} pfcw_app_config_t;

/* One ROI's candidate, scored when the ROI arrived (its pixels live only in the link buffer); its rank score
 * (with the kept corner result) is in pfcw_app_t.score at the same index. */
typedef struct pfcw_app_cand {
    uint32_t record;     /* index in the frame's RECORDS */
    int32_t plate;       /* pfcw_plates_key_t from classify, -1 = none (not run or not found) */
} pfcw_app_cand_t;

/* What the app keeps of a record: its box (frame px, inclusive) and pixel count. */
typedef struct pfcw_app_record {
    uint16_t x0, y0, x1, y1;
    uint32_t area;
} pfcw_app_record_t;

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
    pfcw_app_record_t records[PFCW_MAX_RECORDS];
    uint8_t roi_seen[(PFCW_MAX_RECORDS + 7u) / 8u];
    pfcw_link_warn_inject_t warn;
    /* rois_taken candidates, in record order (ties in rank's selection go to the lower record, as golden's) */
    pfcw_app_cand_t cand[PFCW_LINK_MAX_ROIS];
    pfcw_rank_score_t score[PFCW_LINK_MAX_ROIS];
    int32_t plates[PFCW_LINK_MAX_ROIS]; /* n_plates indices into cand / score, in rank's order */
    int32_t n_plates;
    /* the pipeline's memory and work space (kept across frames) */
    uint8_t configured;
    pfcw_app_config_t cfg;
    pfcw_rank_work_t work; /* the one work area: rank's character search and corner fits (a union) */
    pfcw_classify_result_t classify_res;
    pfcw_tracker_t tracker;
    pfcw_track_state_t tracks[PFCW_TRACK_MAX_TRACKS];
    pfcw_plate_meas_t meas[PFCW_TRACK_MAX_MEASUREMENTS];
    pfcw_warn_state_t warn_state;
    pfcw_warn_output_t warn_out; /* the last warn stage output (for tests and the bench) */
    pfcw_ttc_result_t ttc;
    uint32_t n_tracks;
    /* kept across frames */
    uint8_t have_own;
    pfcw_link_own_motion_t own;
    /* time: HMI time is ms since the first frame, never decreasing */
    uint8_t have_frame;
    uint8_t watchdog_fault;
    uint8_t have_tick;          /* a TICK came: the local clock is tick_ms from now on, the port's is ignored */
    uint32_t tick_ms;
    /* video and link health (pfcw_app.c stage_video, stage_fault) */
    uint8_t have_sig;           /* prev_sig is the previous frame's signature */
    uint8_t frozen;             /* this frame repeats the previous one (the warn stage's health input) */
    uint8_t fault;              /* active app fault: an HMI_REASON_* value, 0 none */
    uint8_t bad_cause;          /* cause of the current run of bad frames */
    uint32_t prev_sig;
    uint32_t bad_run;           /* consecutive frames with bad_cause */
    uint32_t good_run;          /* consecutive good frames while a fault is active */
    uint32_t link_mark;         /* link errors + seq gaps at the previous FRAME_END */
    uint32_t last_frame_raw_ms; /* FRAME_END time of the last frame */
    uint32_t last_frame_local;  /* local clock at the last frame */
    uint64_t frame_t;           /* last frame's time on the HMI time line (frame steps added) */
    uint64_t hmi_t;             /* last time given to the HMI stream */
    uint32_t frame_cycles;      /* cycles spent on the frame in progress (cycles() deltas) */
    uint32_t cycle_mark;
    uint32_t stage_cycles[PFCW_APP_CYCLES_CLASSIFY + 1]; /* this frame's cycles per app_cycles value (index 0
                                                          * unused: frame_cycles) */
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
/* The watchdog and the HMI timers: while the watchdog holds a fault, and with the TICK clock also before it trips
 * (heartbeats go on between frames). Call it when idle. Returns FRAME when it produced HMI bytes. */
pfcw_app_event_t pfcw_app_tick(pfcw_app_t *a, uint32_t now_ms);
/* The pipeline for the frame in progress, run at its FRAME_END: one call per stage (see app.c). video, luma,
 * sig: FRAME_END's video status (link_video bits; 0, 0, 0: no frame monitor, no video checks). */
void pfcw_app_process_frame(pfcw_app_t *a, uint32_t frame_number, uint32_t time_ms, uint32_t now_ms, uint8_t video,
                            uint8_t luma, uint32_t sig);
/* Takes the configuration (checked whole first; on failure nothing changes) and resets the tracker and the
 * warning state. Call after pfcw_app_init (which clears it). */
pfcw_app_config_status_t pfcw_app_configure(pfcw_app_t *a, const pfcw_app_config_t *c);
/* The last frame's warn stage output and live tracks (tests, bench): copies, returns the track count. */
uint32_t pfcw_app_get_pipeline(const pfcw_app_t *a, pfcw_warn_output_t *warn, pfcw_track_state_t *tracks);
uint32_t pfcw_app_config_size(void);

/* Output and state, for ports and tests: the drains copy up to cap bytes and clear the buffer. */
uint32_t pfcw_app_hmi_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap);
uint32_t pfcw_app_tx_drain(pfcw_app_t *a, uint8_t *dst, uint32_t cap);
void pfcw_app_get_counters(const pfcw_app_t *a, pfcw_app_counters_t *c, pfcw_link_counters_t *link);
uint32_t pfcw_app_size(void);

#endif /* PFCW_APP_H */

/* Sub-pixel plate corners from a candidate's region of interest, in fixed point; the bit-true twin is
 * golden/fixed/corners_q.py (same names without pfcw_corners_), the float reference golden/plate/corners.py.
 *
 * The DSP gets, per candidate record, the ROI pixels (RGB888 rows: the candidate box grown by the margins of
 * pfcw_corners_roi, clipped to the frame), the ROI's origin, the box and the frame size. Formats
 * (golden/formats/dsp/corners.yaml, docs/dsp-formats.md): corners Q16 frame pixels (corners_coord), line
 * normals Q30 (corners_unit), line offsets and RMS Q16 pixels (corners_dist), levels Q8 (corners_level).
 * No heap, no floating point; all buffers live in the caller's pfcw_corners_work_t. */
#ifndef PFCW_CORNERS_H
#define PFCW_CORNERS_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"

/* The ROI of a candidate box: inclusive frame rectangle and the margins it was grown by. */
typedef struct pfcw_corners_rect {
    int32_t x0, y0, x1, y1;
    int32_t mx, my;
} pfcw_corners_rect_t;

/* The result, laid out as the corners_result message (every field int32, in this order). */
typedef struct pfcw_corners_result {
    int32_t status;      /* pfcw_corners_status_t */
    int32_t channel;     /* pfcw_corners_channel_t of the channel that produced the result */
    int32_t contrast;    /* plate - surround level there, corners_level (Q8) */
    int32_t corners[8];  /* TL x, y, TR, BR, BL: frame pixels, corners_coord (Q16); 0 unless fitted */
    int32_t lines[12];   /* top, right, bottom, left: a, b (Q30), c (Q16), a x + b y + c > 0 inside */
    int32_t scanned[4];  /* per side (top, right, bottom, left): scan lines of the fine pass */
    int32_t points[4];   /* border points found on them */
    int32_t inliers[4];  /* points the trimmed fit kept */
    int32_t rms[4];      /* RMS residual of the inliers, corners_dist (Q16) */
    int32_t quality;     /* corners_quality (Q16), 0..1 */
    int32_t fx_flags;    /* pfcw_fx_status_t bits OR-ed over the run */
} pfcw_corners_result_t;

/* The work area: one int16 plane of the largest ROI (the closed channel), in the same memory the level samples
 * being selected (while no plane is needed), line buffers for the closing and the profiles, the fine passes' scan
 * lines; the ROI pixels are read where they are. Give it static storage. */
typedef struct pfcw_corners_work {
    union {
        int16_t plane[PFCW_CORNERS_MAX_ROI_PIXELS];
        int32_t sort[PFCW_CORNERS_MAX_SAMPLES]; /* channel values in corners_level (Q8) */
    } u;
    /* the closing's two line buffers (halves), one profile (whole) */
    int16_t line[2 * (PFCW_CORNERS_MAX_ROI_W > PFCW_CORNERS_MAX_ROI_H ? PFCW_CORNERS_MAX_ROI_W
                                                                       : PFCW_CORNERS_MAX_ROI_H)];
    struct {                                           /* the fine passes' scan lines (here, not on the stack) */
        int32_t pos[4][PFCW_CORNERS_MAX_LINES];      /* scan lines per side */
        int32_t expected[4][PFCW_CORNERS_MAX_LINES]; /* where the side's line crosses them (corners_coord) */
        int32_t xs[PFCW_CORNERS_MAX_LINES], ys[PFCW_CORNERS_MAX_LINES]; /* one side's border points */
        int32_t rows[PFCW_CORNERS_MAX_LINES];        /* EU band: the rows that show it ... */
        int32_t start[2][PFCW_CORNERS_MAX_LINES];    /* ... and where their profiles start and end */
    } scan;
} pfcw_corners_work_t;

/* ROI of the box (x0, y0, x1, y1; frame pixels, inclusive) in a frame_w x frame_h frame: the box clipped to
 * the frame, grown by max(CORNERS_MIN_MARGIN_PX, ceil(margin x size)), clipped again. Returns OK, BAD_INPUT
 * (box not ordered, frame size outside 1..MAX_WIDTH x 1..MAX_HEIGHT, roi NULL), OUT_OF_IMAGE (no overlap)
 * or TOO_SMALL (clipped box below CORNERS_MIN_BOX_W x _H); *roi is (0, 0, -1, -1, 0, 0) unless OK. */
pfcw_corners_status_t pfcw_corners_roi(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t frame_w,
                                       int32_t frame_h, pfcw_corners_rect_t *roi);

/* The plate's four corners near the box. rgb: the ROI's top-left pixel (R, G, B bytes), rows `stride` bytes
 * apart (>= 3 roi_w); the ROI (roi_x0, roi_y0, roi_w, roi_h) must be pfcw_corners_roi of the box (else
 * BAD_INPUT) and within CORNERS_MAX_ROI_W x _H, _PIXELS (else TOO_LARGE). Fills *out (also on failure:
 * status, channel, contrast and the counts reached) and returns out->status. */
pfcw_corners_status_t pfcw_corners_extract(const uint8_t *rgb, int32_t roi_x0, int32_t roi_y0, int32_t roi_w,
                                           int32_t roi_h, int32_t stride, int32_t box_x0, int32_t box_y0,
                                           int32_t box_x1, int32_t box_y1, int32_t frame_w, int32_t frame_h,
                                           pfcw_corners_work_t *work, pfcw_corners_result_t *out);

/* sizeof(pfcw_corners_work_t) and sizeof(pfcw_corners_result_t), for hosts that allocate them (ctypes). */
size_t pfcw_corners_work_size(void);
size_t pfcw_corners_result_size(void);

#endif /* PFCW_CORNERS_H */

/* Character-row evidence of a plate candidate, in integers: the bit-true twin is golden/fixed/charrow_q.py (same
 * names without pfcw_charrow_), the float reference golden/plate/charrow.py (char_row, band_transitions,
 * stroke_extrema). Part of the rank module (golden/formats/dsp/rank.yaml: RANK_* constants, rank_count Q16,
 * the rank_charrow message and status enum).
 *
 * Input: the RGB888 pixels of a ROI around the candidate box (as golden.plate.rank grows it: the box grown by
 * ceil(0.15 w) and ceil(0.5 h), clipped to the frame), read where they are; grey is (R + 2G + B) >> 2, formed on
 * the fly. Only the search image (the grey, or f x f block means of boxes taller than 2 RANK_MAX_SEARCH_HEIGHT)
 * and the labelling state live in the caller's work area. No heap, no floating point. */
#ifndef PFCW_CHARROW_H
#define PFCW_CHARROW_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"

/* The result, laid out as the rank_charrow message (every field int32, in this order). */
typedef struct pfcw_charrow {
    int32_t status;      /* pfcw_rank_charrow_status_t */
    int32_t n_chars;     /* members of the best row, 0: none */
    int32_t x0, y0, x1, y1; /* the row's bounding box, ROI pixels, inclusive; 0, 0, -1, -1 without a row */
    int32_t height;      /* median member height, px, rank_count (Q16) */
    int32_t polarity;    /* +1 characters brighter than the plate, -1 darker, 0 no row */
    int32_t transitions; /* median binary transitions per middle row of the box, rank_count (Q16) */
    int32_t factor;      /* block-mean factor of the search (1: full resolution) */
    int32_t labels;      /* most provisional labels any binary image needed */
} pfcw_charrow_t;

/* Per provisional label: bounding box (x1, y1: one past the last column and row) and pixel count (merged into
 * the root at the end of a labelling; the search image's coordinates and areas fit 16 bits), and its union-find
 * parent (towards the component's earliest label). */
typedef struct pfcw_charrow_stat {
    uint16_t x0, y0, x1, y1;
    uint16_t area, parent;
} pfcw_charrow_stat_t;

/* Segments one row of the search image can hold: it is cut into runs of alternating polarity. */
#define PFCW_CHARROW_MAX_SEGS (PFCW_RANK_MAX_ROI_W + 1)

/* The work area (23 KB with the table's sizes, 8 KB of it the search image). Give it static storage. */
typedef struct pfcw_charrow_work {
    union {                                            /* never at the same time: */
        uint8_t img[PFCW_RANK_MAX_SEARCH_PIXELS];      /* the search image, */
        uint32_t planes[PFCW_RANK_MAX_SEARCH_PIXELS / 4]; /* or, where they fit, the thresholds' mask planes */
        uint16_t counts[PFCW_MAX_HEIGHT];              /* per-row counts of a band, for the median (before it) */
    } u;
    pfcw_charrow_stat_t stat[PFCW_RANK_MAX_LABELS + 1];
    union {
        uint16_t run[2][2 * PFCW_CHARROW_MAX_SEGS + 1]; /* while labelling, for the upper and the current row:
                                                         * run i is pixels [i] .. [i + 1] - 1, its label at
                                                         * [i + PFCW_CHARROW_MAX_SEGS + 1] (dark, bright
                                                         * alternate) */
        struct {                                       /* then: character-like components, the kept ones */
            uint16_t blobs[PFCW_RANK_MAX_LABELS];
            uint16_t tmp[PFCW_RANK_MAX_LABELS];        /* the largest ones (more than RANK_MAX_BLOBS) */
        } sel;
    } v;
    uint32_t hist[256];                                /* a grey histogram, or grey -> mask bits (planes) */
} pfcw_charrow_work_t;

/* char_row of the ROI's grey around the box (x0, y0, x1, y1: ROI pixels, inclusive). rgb: the ROI's top-left
 * pixel, rows `stride` bytes apart (>= 3 w). Returns and stores out->status: OK, BAD_INPUT (NULL pointer, box
 * not ordered or not inside the ROI, w or h < 1, stride < 3 w), TOO_LARGE (ROI beyond MAX_WIDTH x MAX_HEIGHT,
 * search image wider than RANK_MAX_ROI_W or larger than RANK_MAX_SEARCH_PIXELS), TOO_MANY_LABELS. */
pfcw_rank_charrow_status_t pfcw_charrow_row(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                            int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                                            pfcw_charrow_work_t *work, pfcw_charrow_t *out);

/* band_transitions and stroke_extrema of the grey of a w x h RGB box (rank_count, Q16, in *value; 0 for boxes
 * below 4 x 2). Return OK, or BAD_INPUT (NULL pointer, w or h < 1 or beyond MAX_WIDTH / MAX_HEIGHT,
 * stride < 3 w). */
pfcw_rank_charrow_status_t pfcw_charrow_band_transitions(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                                         pfcw_charrow_work_t *work, int32_t *value);
pfcw_rank_charrow_status_t pfcw_charrow_stroke_extrema(const uint8_t *rgb, int32_t w, int32_t h, int32_t stride,
                                                       pfcw_charrow_work_t *work, int32_t *value);

/* sizeof(pfcw_charrow_work_t) and sizeof(pfcw_charrow_t), for hosts that allocate them (ctypes). */
size_t pfcw_charrow_work_size(void);
size_t pfcw_charrow_result_size(void);

#endif /* PFCW_CHARROW_H */

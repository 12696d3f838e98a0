/* Rank of the FPGA plate candidates in fixed point (evidence terms, the plate decision, the weighted total and
 * the selection); the bit-true twin is golden/fixed/rank_q.py (same names without pfcw_rank_), the float
 * reference golden/plate/rank.py with golden/plate/colour.py. The character row and the stroke counts are
 * pfcw_charrow.h. Formats (golden/formats/dsp/rank.yaml): terms and totals rank_score (Q16), logarithms and
 * exponents rank_log (Q30), parameters per mille (RANK_*_PM). No heap, no floating point. */
#ifndef PFCW_RANK_H
#define PFCW_RANK_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_charrow.h"
#include "pfcw_corners.h"
#include "pfcw_formats.h"

/* rank._ramp of num / den (den > 0, |num| < 2^40, den < 2^25) between none_pm and full_pm per mille, Q16. */
int32_t pfcw_rank_ramp(int64_t num, int64_t den, int32_t none_pm, int32_t full_pm);

/* rank._chars_evidence of a row of n members, Q16. */
int32_t pfcw_rank_chars_evidence(int32_t n);

/* ln(p / q), Q30, for p >= q > 0, p < 2^32; 0 outside that domain. */
int64_t pfcw_rank_ln_ratio(int64_t p, int64_t q);

/* exp(-y) for y >= 0 in Q30, as Q30 (0 for y < 0). */
int64_t pfcw_rank_exp_neg(int64_t y);

/* rank._range_evidence of pw / ph against RANK_ASPECT_LO/HI_PM, Q16; pw, ph in 1 .. 4096 (else 0). */
int32_t pfcw_rank_aspect(int32_t pw, int32_t ph);

/* golden.plate.colour class (pfcw_rank_colour_class_t) of one pixel, and of n packed RGB pixels into out. */
pfcw_rank_colour_class_t pfcw_rank_classify(int32_t r, int32_t g, int32_t b);
void pfcw_rank_classify_pixels(const uint8_t *rgb, int32_t n, uint8_t *out);

/* Class counts over the middle of a pw x ph plate box (rows ph / 5 .. ph - ph / 5, columns pw / 10 ..
 * pw - pw / 10), counts[PFCW_RANK_COLOUR_CLASS_*]; counts[6] = pixels counted. Returns 0, or -1 for NULL
 * pointers, pw or ph < 1 or stride < 3 pw (counts untouched). */
int32_t pfcw_rank_colour_counts(const uint8_t *rgb, int32_t pw, int32_t ph, int32_t stride, int32_t counts[7]);

/* The weighted total of the six terms (char_row, border, colour, transitions, aspect, fill; Q16), Q16. */
int32_t pfcw_rank_total(const int32_t terms[6]);

/* The plate decision on the char_row evidence (Q16): 1 if at least RANK_MIN_CHAR_PM, else 0. */
int32_t pfcw_rank_is_plate(int32_t e_char);

/* rank_candidates' selection over n candidates (n <= MAX_RECORDS): those with plate[i] != 0, best total
 * first (ties: lower index), total >= max(min_score, rel_threshold x best), at most max_plates, as indices into
 * order[]. Returns the count, or -1 (NULL pointer, n outside 0 .. MAX_RECORDS, max_plates < 1). */
int32_t pfcw_rank_select(const int32_t *totals, const int32_t *plate, int32_t n, int32_t max_plates, int32_t *order);

/* One candidate's score, laid out as the rank_score message (int32 fields) followed by the kept corner result
 * (corners_result); the corner result is all zero when fitted == 0. */
typedef struct pfcw_rank_score {
    int32_t status;      /* pfcw_rank_status_t */
    int32_t total;       /* rank_score (Q16) */
    int32_t terms[6];    /* char_row, border, colour, transitions, aspect, fill (Q16) */
    int32_t n_chars;     /* members of the character row */
    int32_t plate;       /* the plate decision */
    int32_t box[4];      /* plate box x0, y0, x1, y1: frame pixels, inclusive (0, 0, -1, -1 unless OK) */
    int32_t fitted;      /* 1: corners holds a fit attempt */
    int32_t strokes;     /* a small box's stroke count (rank_count), else 0 */
    pfcw_corners_result_t corners;
} pfcw_rank_score_t;

/* The work area of pfcw_rank_score: the character search's or the corner fit's. A union: each call into charrow
 * or corners leaves nothing in its work area that the score needs afterwards (results are copied out), so the two
 * never live at the same time (23 KB with the table's sizes instead of 46 KB). Give it static storage. */
typedef union pfcw_rank_work {
    pfcw_charrow_work_t charrow;
    pfcw_corners_work_t corners;
} pfcw_rank_work_t;

/* golden.plate.rank.score_candidate of the box (x0, y0, x1, y1: frame pixels, inclusive) in a frame_w x frame_h
 * frame, with the record's pixel count (-1: none), reading only the window of pixels given: win is its top-left
 * pixel, at (wx0, wy0) in the frame, ww x wh pixels, rows `stride` bytes apart. On the link the window is the
 * candidate's pfcw_corners_roi rectangle (everything the score reads lies inside it on the vector suite).
 * Differs from golden in one step: no retry of a small box's failed fit with a wider margin (pfcw_corners_extract
 * takes pfcw_corners_roi's ROI only). Fills *out and returns out->status (pfcw_rank_status_t). */
pfcw_rank_status_t pfcw_rank_score(const uint8_t *win, int32_t wx0, int32_t wy0, int32_t ww, int32_t wh,
                                   int32_t stride, int32_t frame_w, int32_t frame_h, int32_t x0, int32_t y0,
                                   int32_t x1, int32_t y1, int32_t pixel_count, pfcw_rank_work_t *work,
                                   pfcw_rank_score_t *out);

/* golden.detect.dsp_side's plates of a frame from its n scores (n <= MAX_RECORDS): pfcw_rank_select of
 * up to RANK_RANK_FACTOR x max_plates, then each skipped whose box (the fitted corners' bounding box, else the
 * plate box) overlaps a kept one by IoU >= RANK_SAME_PLATE_IOU_PM, until max_plates; record indices into
 * order[], in golden's order. Returns the count, or -1 (NULL pointer, n or max_plates outside their range). */
int32_t pfcw_rank_plates(const pfcw_rank_score_t *scores, int32_t n, int32_t max_plates, int32_t *order);

/* sizeof(pfcw_rank_work_t) and sizeof(pfcw_rank_score_t), for hosts that allocate them (ctypes). */
size_t pfcw_rank_work_size(void);
size_t pfcw_rank_score_size(void);

#endif /* PFCW_RANK_H */

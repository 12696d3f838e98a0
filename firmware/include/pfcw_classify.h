/* Plate type from the plate's colours and shape, in fixed point; the bit-true twin is golden/fixed/classify_q.py
 * (same names without pfcw_classify_), the float reference golden/plate/classify.py (classify_plate).
 *
 * The DSP calls it per plate with the ROI pixels (RGB888 rows, the pfcw_corners_roi rectangle of the candidate
 * box), the fitted corners (TL, TR, BR, BL x, y in corners_coord, Q16 frame px, from pfcw_corners_extract) or,
 * without corners, the plate box (frame px, inclusive), the region (pfcw_plates_region_t) and optionally the
 * camera (pfcw_pose_camera_t, pose_cam Q16 px; no distortion: golden undistorts the corners first when its
 * camera has some, the eyeq3 / hd / narrow presets have none). The plate types are the generated plates_*
 * constants (golden/formats/dsp/plates.yaml, from golden/plates.py). Formats: golden/formats/dsp/classify.yaml.
 * No heap, no floating point, no work area (192 samples are classified as they are read). */
#ifndef PFCW_CLASSIFY_H
#define PFCW_CLASSIFY_H

#include <stddef.h>
#include <stdint.h>

#include "pfcw_formats.h"
#include "pfcw_pose.h"

/* The result, laid out as the classify_result message (every field int32, in this order). On a failure every
 * field but status and fx_flags is 0. */
typedef struct pfcw_classify_result {
    int32_t status;     /* pfcw_classify_status_t */
    int32_t plate;      /* pfcw_plates_key_t of the winner */
    int32_t confidence; /* classify_conf (Q16), 0..1 */
    int32_t samples;    /* grid points inside the ROI */
    int32_t background; /* pfcw_classify_pixel_t of the background */
    int32_t bg_count;   /* samples of that class */
    int32_t character;  /* pfcw_classify_pixel_t of the characters */
    int32_t char_count; /* samples of that class (0: no character colour) */
    int32_t log_aspect; /* classify_log (Q24): ln(measured width / height) */
    int32_t candidates; /* plate types scored */
    int32_t posterior;  /* classify_conf (Q16): the winner's share of the scores */
    int32_t fx_flags;   /* pfcw_fx_status_t bits OR-ed over the run */
} pfcw_classify_result_t;

/* The plate type of the quad `corners` (8 int32, Q16; NULL: use `box`, 4 int32 x0, y0, x1, y1) from the ROI
 * pixels: rgb is the ROI's top-left pixel (frame position roi_x0, roi_y0), rows `stride` bytes apart (>= 3
 * roi_w), roi_w x roi_h within CORNERS_MAX_ROI_W x _H. cam (may be NULL) is used with corners only: the true
 * rectangle aspect (sigma classify_sigma_camera_pm) instead of the mean side lengths (classify_sigma_quad_pm).
 * Fills *out (unless NULL) and returns out->status: ok, bad_input, out_of_image, degenerate or no_candidate. */
pfcw_classify_status_t pfcw_classify_plate(const uint8_t *rgb, int32_t roi_x0, int32_t roi_y0, int32_t roi_w,
                                           int32_t roi_h, int32_t stride, const int32_t *corners,
                                           const int32_t *box, int32_t region, const pfcw_pose_camera_t *cam,
                                           pfcw_classify_result_t *out);

/* The classify_pixel class of n RGB888 pixels (golden.plate.colour.classify_pixels); bad_input if a pointer is
 * NULL with n > 0, else ok. */
pfcw_classify_status_t pfcw_classify_pixels(uint32_t n, const uint8_t *rgb, uint8_t *classes);

/* The physical size of a plate type (pose_plate, Q24 m) for pfcw_pose_ippe; bad_input for an unknown key. */
pfcw_classify_status_t pfcw_classify_plate_size(int32_t plate, pfcw_pose_plate_t *out);

/* sizeof(pfcw_classify_result_t), for hosts that allocate it (ctypes). */
size_t pfcw_classify_result_size(void);

#endif /* PFCW_CLASSIFY_H */

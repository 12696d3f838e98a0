/* Plate pose from four ideal pixel corners in fixed point: IPPE (the default solver, both candidates) and the
 * seed paper's closed form (one candidate).
 * The bit-true twin is golden/fixed/pose_q.py (same names without pfcw_); the float references are
 * golden/pose/ippe.py, golden/pose/paper.py and golden/pose/validate.py. Formats (golden/formats/dsp/pose.yaml):
 *   corners  int32[8] u0 v0 u1 v1 u2 v2 u3 v3 (TL, TR, BR, BL), pose_px Q8 px, |u|, |v| <= PFCW_POSE_MAX_ABS_PX
 *   camera   fx, fy, cx, cy in pose_cam Q16 px, 0 < fx, fy <= PFCW_POSE_MAX_FOCAL_PX; rays beyond
 *            |x|, |y| <= PFCW_POSE_MAX_RAY give overflow
 *   plate    width, height in pose_plate Q24 m, 0 < size <= PFCW_POSE_MAX_PLATE_M
 *   result   R pose_rot Q30 (row-major, plate -> camera), T pose_t Q23 m, err pose_err Q12 px
 * No heap, no floating point; every failure is a status, never a value. */
#ifndef PFCW_POSE_H
#define PFCW_POSE_H

#include <stdint.h>

#include "pfcw_formats.h"
#include "pfcw_fxmath.h"

typedef struct {
    int32_t fx, fy, cx, cy; /* pose_cam Q16 px */
} pfcw_pose_camera_t;

typedef struct {
    int32_t width, height; /* pose_plate Q24 m */
} pfcw_pose_plate_t;

typedef struct {
    int32_t status; /* pfcw_pose_status_t: ok, behind_camera, overflow (a projection beyond 8 focal
                     * lengths off axis) or no_candidate */
    int32_t err;    /* RMS reprojection error, pose_err Q12 px; 0 unless status is ok */
    int32_t r[9];   /* R row-major, pose_rot Q30 */
    int32_t t[3];   /* T, pose_t Q23 m */
} pfcw_pose_cand_t;

/* The layout of message pose_result (PFCW_MSG_POSE_RESULT_*, checked by _Static_assert in pose.c). On a failed
 * solve both candidates carry the solve's status, R = I, T = 0, err = 0, and flags holds the sticky fx flags
 * raised before the failure. */
typedef struct {
    int32_t status;          /* pfcw_pose_status_t of the solve */
    pfcw_fx_flags_t flags;   /* sticky fx_status bits */
    pfcw_pose_cand_t cand[2]; /* IPPE: the better candidate (lower reprojection error) first */
} pfcw_pose_result_t;

/* The exact quad tests of golden/pose/validate.py on Q8 pixels (corners within PFCW_POSE_MAX_ABS_PX, else
 * bad_input): ok, collinear, wrong_order, non_convex or edge_on, the first failing test in golden's order. */
pfcw_pose_status_t pfcw_pose_classify_quad(const int32_t corners[8]);

/* Both IPPE poses of the plate; returns out->status (bad_input and nothing written if out is null). */
pfcw_pose_status_t pfcw_pose_ippe(const int32_t corners[8], const pfcw_pose_camera_t *cam,
                                  const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out);

/* n solves, corners[8 * i ...] -> out[i], one camera and plate for all; bad_input if a pointer is null
 * (with n > 0), else ok (each row's own status is in out[i].status). For benches and the tests. */
pfcw_pose_status_t pfcw_pose_ippe_batch(uint32_t n, const int32_t *corners, const pfcw_pose_camera_t *cam,
                                        const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out);

/* The paper's pose (golden/pose/paper.py) in cand[0], cand[1] no_candidate (R = I, T = 0, err = 0); the solve
 * is behind_camera when the pose puts a corner at z <= 0, overflow when its reprojection leaves the range. */
pfcw_pose_status_t pfcw_pose_paper(const int32_t corners[8], const pfcw_pose_camera_t *cam,
                                   const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out);

/* n paper solves, as pfcw_pose_ippe_batch. */
pfcw_pose_status_t pfcw_pose_paper_batch(uint32_t n, const int32_t *corners, const pfcw_pose_camera_t *cam,
                                         const pfcw_pose_plate_t *plate, pfcw_pose_result_t *out);

#endif /* PFCW_POSE_H */

# pose: plate pose from four ideal pixel corners in fixed point (golden/fixed/pose_q.py, firmware/src/pose.c).
# Float references: golden/pose/ippe.py (default solver, both candidates), golden/pose/paper.py, validate.py.
q_formats:
  - {name: pose_px, type: s32, frac_bits: 8, unit: "px", meaning: "input corners and pixel coordinates (1/256 px, as corners_px); |u|, |v| <= pose_max_abs_px"}
  - {name: pose_cam, type: s32, frac_bits: 16, unit: "px", meaning: "intrinsics fx, fy, cx, cy (0 < fx, fy <= pose_max_focal_px)"}
  - {name: pose_plate, type: s32, frac_bits: 24, unit: "m", meaning: "plate width and height (0 < size <= pose_max_plate_m)"}
  - {name: pose_ray, type: s32, frac_bits: 28, unit: "1", meaning: "normalised image coordinates x = (u - cx) / fx, y = (v - cy) / fy; |x|, |y| <= pose_max_ray"}
  - {name: pose_hom, type: s32, frac_bits: 28, unit: "1/m or 1", meaning: "IPPE: homography entries, the Jacobian J, B and A = B^-1 J (1/m, or unitless for the centre's image and B)"}
  - {name: pose_ratio, type: s32, frac_bits: 29, unit: "1", meaning: "paper solver: depth ratios t_i / t5 (0..2), the centre ray p5 and e = a1 p1 - p5"}
  - {name: pose_rot, type: s32, frac_bits: 30, unit: "1", meaning: "rotation entries (plate -> camera), unit vectors, the paper solver's diagonal crossing parameters s, u (0..1)"}
  - {name: pose_len, type: s32, frac_bits: 28, unit: "m", meaning: "plate-frame lengths after rotation (R P_plate), algebraic residuals"}
  - {name: pose_t, type: s32, frac_bits: 23, unit: "m", meaning: "translation T (plate centre in the camera frame): range +-256 m"}
  - {name: pose_res, type: s32, frac_bits: 12, unit: "px", meaning: "per-corner reprojection residuals; their squares sum in int64 Q24"}
  - {name: pose_err, type: s32, frac_bits: 12, unit: "px", meaning: "RMS reprojection error over the four corners (floor of the integer square root)"}
enums:
  - name: pose_status
    meaning: "status of a pose solve (and of each IPPE candidate); values 0-7 are golden.pose.common.PoseStatus"
    values:
      - {name: ok, value: 0, meaning: "solved; the outputs are valid"}
      - {name: bad_input, value: 1, meaning: "a corner beyond pose_max_abs_px, fx or fy outside (0, pose_max_focal_px], a plate size outside (0, pose_max_plate_m], or a null pointer"}
      - {name: wrong_order, value: 2, meaning: "diagonal cross product D <= 0: corners not TL, TR, BR, BL clockwise on screen, or the plate's back"}
      - {name: non_convex, value: 3, meaning: "the diagonals do not cross strictly inside the quad (also a corner behind the camera)"}
      - {name: collinear, value: 4, meaning: "three corners on one line: (cross)^2 <= COLLINEAR_SIN^2 |b - a|^2 |c - a|^2, exactly (pose_collinear_sin_pow10)"}
      - {name: behind_camera, value: 5, meaning: "the solution puts a plate corner at z <= 0 (for IPPE: both candidates do)"}
      - {name: edge_on, value: 6, meaning: "diagonals meet at under 3 deg: the plate is seen edge-on"}
      - {name: no_convergence, value: 7, meaning: "an iterative refinement did not converge (golden refine only; never returned by the firmware)"}
      - {name: overflow, value: 8, meaning: "a ray beyond pose_max_ray, or an intermediate left its fixed-point range (a sticky fx flag, in flags)"}
      - {name: no_candidate, value: 9, meaning: "candidate slot only: it holds no pose (the paper solver's second slot: R = I, T = 0, err = 0)"}
dsp_constants:
  - {name: pose_max_abs_px, value: 4096, meaning: "largest |u|, |v| of a corner in pixels: keeps the exact quad tests inside int64 and 128-bit products"}
  - {name: pose_max_focal_px, value: 16384, meaning: "largest fx, fy in pixels: keeps the reprojection residuals' products inside int64"}
  - {name: pose_max_ray, value: 1, meaning: "largest |x|, |y| of a normalised ray (45 deg off axis): every IPPE product stays inside int64"}
  - {name: pose_max_plate_m, value: 2, meaning: "largest plate width or height in metres"}
  - {name: pose_collinear_sin_pow10, value: 6, meaning: "COLLINEAR_SIN of golden/pose/validate.py is 10^-6: the test is cross^2 * 10^12 <= |b - a|^2 |c - a|^2, exact"}
  - {name: pose_edge_on_sin2_q32, value: 11764140, meaning: "EDGE_ON_SIN^2 of golden/pose/validate.py (sin^2 3 deg) in Q32, rounded"}
  - {name: pose_edge_on_q, value: 32, meaning: "fractional bits of pose_edge_on_sin2_q32"}
messages:
  - name: pose_result
    meaning: "pfcw_pose_result_t, one solve: status, sticky flags, two candidates (IPPE: better first; paper: one, the second no_candidate)"
    bytes: 120
    fields:
      - {name: status, offset: 0, type: s32, meaning: "pose_status of the solve"}
      - {name: flags, offset: 4, type: u32, meaning: "sticky fx_status flags raised during the solve"}
      - {name: c0_status, offset: 8, type: s32, meaning: "candidate 0: ok, behind_camera or overflow (a projected corner beyond 8 focal lengths off axis)"}
      - {name: c0_err, offset: 12, type: s32, meaning: "candidate 0: RMS reprojection error, pose_err (0 unless its status is ok)"}
      - {name: c0_r00, offset: 16, type: s32, meaning: "candidate 0: R[0][0], pose_rot"}
      - {name: c0_r01, offset: 20, type: s32, meaning: "candidate 0: R[0][1], pose_rot"}
      - {name: c0_r02, offset: 24, type: s32, meaning: "candidate 0: R[0][2], pose_rot"}
      - {name: c0_r10, offset: 28, type: s32, meaning: "candidate 0: R[1][0], pose_rot"}
      - {name: c0_r11, offset: 32, type: s32, meaning: "candidate 0: R[1][1], pose_rot"}
      - {name: c0_r12, offset: 36, type: s32, meaning: "candidate 0: R[1][2], pose_rot"}
      - {name: c0_r20, offset: 40, type: s32, meaning: "candidate 0: R[2][0], pose_rot"}
      - {name: c0_r21, offset: 44, type: s32, meaning: "candidate 0: R[2][1], pose_rot"}
      - {name: c0_r22, offset: 48, type: s32, meaning: "candidate 0: R[2][2], pose_rot"}
      - {name: c0_tx, offset: 52, type: s32, meaning: "candidate 0: T x, pose_t"}
      - {name: c0_ty, offset: 56, type: s32, meaning: "candidate 0: T y, pose_t"}
      - {name: c0_tz, offset: 60, type: s32, meaning: "candidate 0: T z, pose_t"}
      - {name: c1_status, offset: 64, type: s32, meaning: "candidate 1: ok, behind_camera or overflow (a projected corner beyond 8 focal lengths off axis)"}
      - {name: c1_err, offset: 68, type: s32, meaning: "candidate 1: RMS reprojection error, pose_err (0 unless its status is ok)"}
      - {name: c1_r00, offset: 72, type: s32, meaning: "candidate 1: R[0][0], pose_rot"}
      - {name: c1_r01, offset: 76, type: s32, meaning: "candidate 1: R[0][1], pose_rot"}
      - {name: c1_r02, offset: 80, type: s32, meaning: "candidate 1: R[0][2], pose_rot"}
      - {name: c1_r10, offset: 84, type: s32, meaning: "candidate 1: R[1][0], pose_rot"}
      - {name: c1_r11, offset: 88, type: s32, meaning: "candidate 1: R[1][1], pose_rot"}
      - {name: c1_r12, offset: 92, type: s32, meaning: "candidate 1: R[1][2], pose_rot"}
      - {name: c1_r20, offset: 96, type: s32, meaning: "candidate 1: R[2][0], pose_rot"}
      - {name: c1_r21, offset: 100, type: s32, meaning: "candidate 1: R[2][1], pose_rot"}
      - {name: c1_r22, offset: 104, type: s32, meaning: "candidate 1: R[2][2], pose_rot"}
      - {name: c1_tx, offset: 108, type: s32, meaning: "candidate 1: T x, pose_t"}
      - {name: c1_ty, offset: 112, type: s32, meaning: "candidate 1: T y, pose_t"}
      - {name: c1_tz, offset: 116, type: s32, meaning: "candidate 1: T z, pose_t"}

/* Generated from golden/formats/table.yaml by golden/formats/generate.py; do not edit. */
#ifndef PFCW_FORMATS_H
#define PFCW_FORMATS_H

#include <stdint.h>

/* formats table version */
#define PFCW_TABLE_VERSION UINT32_C(1)
/* widest frame the locator accepts (pixels); line buffers are this deep */
#define PFCW_MAX_WIDTH UINT32_C(4096)
/* tallest frame the locator accepts (rows) */
#define PFCW_MAX_HEIGHT UINT32_C(4096)
/* records one frame can carry; the record_limit register is at most this */
#define PFCW_MAX_RECORDS UINT32_C(128)
/* provisional-label table size: top runs of the candidate mask that get a label */
#define PFCW_LABELS_MAX UINT32_C(1024)
/* longest horizontal gap the closing can fill (pixels of delay) */
#define PFCW_MAX_CLOSE_GAP UINT32_C(63)
/* tallest opening rectangle (rows; 2*(MAX_OPEN_H-1) one-bit line buffers) */
#define PFCW_MAX_OPEN_H UINT32_C(7)
/* widest opening rectangle (pixels) */
#define PFCW_MAX_OPEN_W UINT32_C(15)
/* largest colour-gate dilation radius (2*r one-bit line buffers) */
#define PFCW_MAX_COLOUR_DIL UINT32_C(7)
/* grey weight of R (grey = (WR*R + WG*G + WB*B + 2^(S-1)) >> S) */
#define PFCW_GREY_WR UINT32_C(77)
/* grey weight of G */
#define PFCW_GREY_WG UINT32_C(150)
/* grey weight of B */
#define PFCW_GREY_WB UINT32_C(29)
/* grey shift S; WR + WG + WB = 2^S so white stays 255 */
#define PFCW_GREY_SHIFT UINT32_C(8)
/* edge = min(255, |Sobel-x| >> EDGE_SHIFT) */
#define PFCW_EDGE_SHIFT UINT32_C(1)
/* colour classes, in bit order blue, yellow, green, white (golden/plates.py) */
#define PFCW_NUM_COLOURS UINT32_C(4)
/* CTRL: stage switches */
#define PFCW_REG_CTRL_OFFSET UINT32_C(0)
/* CTRL reset word */
#define PFCW_REG_CTRL_RESET UINT32_C(0x2f)
/* CTRL[3:0] colour_enable (rw): classes OR-ed into the plate-colour mask: bit 0 blue, 1 yellow, 2 green, 3 white */
#define PFCW_COLOUR_ENABLE_LSB UINT32_C(0)
#define PFCW_COLOUR_ENABLE_WIDTH UINT32_C(4)
#define PFCW_COLOUR_ENABLE_MASK UINT32_C(0xf)
#define PFCW_COLOUR_ENABLE_RESET UINT32_C(0xf)
#define PFCW_COLOUR_ENABLE_MIN UINT32_C(0)
#define PFCW_COLOUR_ENABLE_MAX UINT32_C(15)
/* CTRL[4:4] colour_gate (rw): 1: candidate mask AND dilated plate-colour mask; 0: colour is only counted per component */
#define PFCW_COLOUR_GATE_LSB UINT32_C(4)
#define PFCW_COLOUR_GATE_WIDTH UINT32_C(1)
#define PFCW_COLOUR_GATE_MASK UINT32_C(0x10)
#define PFCW_COLOUR_GATE_RESET UINT32_C(0x0)
#define PFCW_COLOUR_GATE_MIN UINT32_C(0)
#define PFCW_COLOUR_GATE_MAX UINT32_C(1)
/* CTRL[5:5] thr_adaptive (rw): 1: edge threshold from the previous frame's mean edge; 0: always thr_fixed */
#define PFCW_THR_ADAPTIVE_LSB UINT32_C(5)
#define PFCW_THR_ADAPTIVE_WIDTH UINT32_C(1)
#define PFCW_THR_ADAPTIVE_MASK UINT32_C(0x20)
#define PFCW_THR_ADAPTIVE_RESET UINT32_C(0x1)
#define PFCW_THR_ADAPTIVE_MIN UINT32_C(0)
#define PFCW_THR_ADAPTIVE_MAX UINT32_C(1)
/* COLOUR_BLUE: blue: B >= blue_min and B - max(R,G) >= blue_dom */
#define PFCW_REG_COLOUR_BLUE_OFFSET UINT32_C(4)
/* COLOUR_BLUE reset word */
#define PFCW_REG_COLOUR_BLUE_RESET UINT32_C(0x2846)
/* COLOUR_BLUE[7:0] blue_min (rw): lowest B */
#define PFCW_BLUE_MIN_LSB UINT32_C(0)
#define PFCW_BLUE_MIN_WIDTH UINT32_C(8)
#define PFCW_BLUE_MIN_MASK UINT32_C(0xff)
#define PFCW_BLUE_MIN_RESET UINT32_C(0x46)
#define PFCW_BLUE_MIN_MIN UINT32_C(0)
#define PFCW_BLUE_MIN_MAX UINT32_C(255)
/* COLOUR_BLUE[15:8] blue_dom (rw): lowest B - max(R,G) */
#define PFCW_BLUE_DOM_LSB UINT32_C(8)
#define PFCW_BLUE_DOM_WIDTH UINT32_C(8)
#define PFCW_BLUE_DOM_MASK UINT32_C(0xff00)
#define PFCW_BLUE_DOM_RESET UINT32_C(0x28)
#define PFCW_BLUE_DOM_MIN UINT32_C(1)
#define PFCW_BLUE_DOM_MAX UINT32_C(255)
/* COLOUR_YELLOW: yellow: min(R,G) >= yellow_min and min(R,G) - B >= yellow_dom */
#define PFCW_REG_COLOUR_YELLOW_OFFSET UINT32_C(8)
/* COLOUR_YELLOW reset word */
#define PFCW_REG_COLOUR_YELLOW_RESET UINT32_C(0x3c64)
/* COLOUR_YELLOW[7:0] yellow_min (rw): lowest min(R,G) */
#define PFCW_YELLOW_MIN_LSB UINT32_C(0)
#define PFCW_YELLOW_MIN_WIDTH UINT32_C(8)
#define PFCW_YELLOW_MIN_MASK UINT32_C(0xff)
#define PFCW_YELLOW_MIN_RESET UINT32_C(0x64)
#define PFCW_YELLOW_MIN_MIN UINT32_C(0)
#define PFCW_YELLOW_MIN_MAX UINT32_C(255)
/* COLOUR_YELLOW[15:8] yellow_dom (rw): lowest min(R,G) - B */
#define PFCW_YELLOW_DOM_LSB UINT32_C(8)
#define PFCW_YELLOW_DOM_WIDTH UINT32_C(8)
#define PFCW_YELLOW_DOM_MASK UINT32_C(0xff00)
#define PFCW_YELLOW_DOM_RESET UINT32_C(0x3c)
#define PFCW_YELLOW_DOM_MIN UINT32_C(1)
#define PFCW_YELLOW_DOM_MAX UINT32_C(255)
/* COLOUR_GREEN: green: G >= green_min and G - max(R,B) >= green_dom */
#define PFCW_REG_COLOUR_GREEN_OFFSET UINT32_C(12)
/* COLOUR_GREEN reset word */
#define PFCW_REG_COLOUR_GREEN_RESET UINT32_C(0x1e5a)
/* COLOUR_GREEN[7:0] green_min (rw): lowest G */
#define PFCW_GREEN_MIN_LSB UINT32_C(0)
#define PFCW_GREEN_MIN_WIDTH UINT32_C(8)
#define PFCW_GREEN_MIN_MASK UINT32_C(0xff)
#define PFCW_GREEN_MIN_RESET UINT32_C(0x5a)
#define PFCW_GREEN_MIN_MIN UINT32_C(0)
#define PFCW_GREEN_MIN_MAX UINT32_C(255)
/* COLOUR_GREEN[15:8] green_dom (rw): lowest G - max(R,B) */
#define PFCW_GREEN_DOM_LSB UINT32_C(8)
#define PFCW_GREEN_DOM_WIDTH UINT32_C(8)
#define PFCW_GREEN_DOM_MASK UINT32_C(0xff00)
#define PFCW_GREEN_DOM_RESET UINT32_C(0x1e)
#define PFCW_GREEN_DOM_MIN UINT32_C(1)
#define PFCW_GREEN_DOM_MAX UINT32_C(255)
/* COLOUR_WHITE: white: min(R,G,B) >= white_min and max(R,G,B) - min(R,G,B) <= white_spread */
#define PFCW_REG_COLOUR_WHITE_OFFSET UINT32_C(16)
/* COLOUR_WHITE reset word */
#define PFCW_REG_COLOUR_WHITE_RESET UINT32_C(0x2896)
/* COLOUR_WHITE[7:0] white_min (rw): lowest min(R,G,B) */
#define PFCW_WHITE_MIN_LSB UINT32_C(0)
#define PFCW_WHITE_MIN_WIDTH UINT32_C(8)
#define PFCW_WHITE_MIN_MASK UINT32_C(0xff)
#define PFCW_WHITE_MIN_RESET UINT32_C(0x96)
#define PFCW_WHITE_MIN_MIN UINT32_C(0)
#define PFCW_WHITE_MIN_MAX UINT32_C(255)
/* COLOUR_WHITE[15:8] white_spread (rw): highest max(R,G,B) - min(R,G,B) */
#define PFCW_WHITE_SPREAD_LSB UINT32_C(8)
#define PFCW_WHITE_SPREAD_WIDTH UINT32_C(8)
#define PFCW_WHITE_SPREAD_MASK UINT32_C(0xff00)
#define PFCW_WHITE_SPREAD_RESET UINT32_C(0x28)
#define PFCW_WHITE_SPREAD_MIN UINT32_C(0)
#define PFCW_WHITE_SPREAD_MAX UINT32_C(255)
/* EDGE_THR: edge binarisation: edge_bin = edge >= thr */
#define PFCW_REG_EDGE_THR_OFFSET UINT32_C(20)
/* EDGE_THR reset word */
#define PFCW_REG_EDGE_THR_RESET UINT32_C(0x602028)
/* EDGE_THR[7:0] thr_fixed (rw): thr when thr_adaptive = 0, and on the first frame after reset */
#define PFCW_THR_FIXED_LSB UINT32_C(0)
#define PFCW_THR_FIXED_WIDTH UINT32_C(8)
#define PFCW_THR_FIXED_MASK UINT32_C(0xff)
#define PFCW_THR_FIXED_RESET UINT32_C(0x28)
#define PFCW_THR_FIXED_MIN UINT32_C(1)
#define PFCW_THR_FIXED_MAX UINT32_C(255)
/* EDGE_THR[15:8] thr_min (rw): lower clamp of the adaptive thr (>= 1 keeps the zero border out of edge_bin) */
#define PFCW_THR_MIN_LSB UINT32_C(8)
#define PFCW_THR_MIN_WIDTH UINT32_C(8)
#define PFCW_THR_MIN_MASK UINT32_C(0xff00)
#define PFCW_THR_MIN_RESET UINT32_C(0x20)
#define PFCW_THR_MIN_MIN UINT32_C(1)
#define PFCW_THR_MIN_MAX UINT32_C(255)
/* EDGE_THR[23:16] thr_max (rw): upper clamp of the adaptive thr; thr_min <= thr_max */
#define PFCW_THR_MAX_LSB UINT32_C(16)
#define PFCW_THR_MAX_WIDTH UINT32_C(8)
#define PFCW_THR_MAX_MASK UINT32_C(0xff0000)
#define PFCW_THR_MAX_RESET UINT32_C(0x60)
#define PFCW_THR_MAX_MIN UINT32_C(1)
#define PFCW_THR_MAX_MAX UINT32_C(255)
/* EDGE_ADAPT: adaptive thr = clamp((mean_edge_prev * thr_gain) >> thr_shift, thr_min, thr_max) */
#define PFCW_REG_EDGE_ADAPT_OFFSET UINT32_C(24)
/* EDGE_ADAPT reset word */
#define PFCW_REG_EDGE_ADAPT_RESET UINT32_C(0x450)
/* EDGE_ADAPT[7:0] thr_gain (rw): gain K */
#define PFCW_THR_GAIN_LSB UINT32_C(0)
#define PFCW_THR_GAIN_WIDTH UINT32_C(8)
#define PFCW_THR_GAIN_MASK UINT32_C(0xff)
#define PFCW_THR_GAIN_RESET UINT32_C(0x50)
#define PFCW_THR_GAIN_MIN UINT32_C(0)
#define PFCW_THR_GAIN_MAX UINT32_C(255)
/* EDGE_ADAPT[11:8] thr_shift (rw): shift S */
#define PFCW_THR_SHIFT_LSB UINT32_C(8)
#define PFCW_THR_SHIFT_WIDTH UINT32_C(4)
#define PFCW_THR_SHIFT_MASK UINT32_C(0xf00)
#define PFCW_THR_SHIFT_RESET UINT32_C(0x4)
#define PFCW_THR_SHIFT_MIN UINT32_C(0)
#define PFCW_THR_SHIFT_MAX UINT32_C(15)
/* MORPH: candidate morphology: close horizontal gaps, then open with an open_h x open_w rectangle */
#define PFCW_REG_MORPH_OFFSET UINT32_C(28)
/* MORPH reset word */
#define PFCW_REG_MORPH_RESET UINT32_C(0x35414)
/* MORPH[5:0] close_gap (rw): fill row gaps of at most this many zeros between two edge pixels (0: no closing) */
#define PFCW_CLOSE_GAP_LSB UINT32_C(0)
#define PFCW_CLOSE_GAP_WIDTH UINT32_C(6)
#define PFCW_CLOSE_GAP_MASK UINT32_C(0x3f)
#define PFCW_CLOSE_GAP_RESET UINT32_C(0x14)
#define PFCW_CLOSE_GAP_MIN UINT32_C(0)
#define PFCW_CLOSE_GAP_MAX UINT32_C(63)
/* MORPH[10:8] open_h (rw): opening rows M */
#define PFCW_OPEN_H_LSB UINT32_C(8)
#define PFCW_OPEN_H_WIDTH UINT32_C(3)
#define PFCW_OPEN_H_MASK UINT32_C(0x700)
#define PFCW_OPEN_H_RESET UINT32_C(0x4)
#define PFCW_OPEN_H_MIN UINT32_C(1)
#define PFCW_OPEN_H_MAX UINT32_C(7)
/* MORPH[15:12] open_w (rw): opening columns K */
#define PFCW_OPEN_W_LSB UINT32_C(12)
#define PFCW_OPEN_W_WIDTH UINT32_C(4)
#define PFCW_OPEN_W_MASK UINT32_C(0xf000)
#define PFCW_OPEN_W_RESET UINT32_C(0x5)
#define PFCW_OPEN_W_MIN UINT32_C(1)
#define PFCW_OPEN_W_MAX UINT32_C(15)
/* MORPH[18:16] colour_dil (rw): colour-gate dilation radius r: (2r+1) x (2r+1) square */
#define PFCW_COLOUR_DIL_LSB UINT32_C(16)
#define PFCW_COLOUR_DIL_WIDTH UINT32_C(3)
#define PFCW_COLOUR_DIL_MASK UINT32_C(0x70000)
#define PFCW_COLOUR_DIL_RESET UINT32_C(0x3)
#define PFCW_COLOUR_DIL_MIN UINT32_C(0)
#define PFCW_COLOUR_DIL_MAX UINT32_C(7)
/* ROI_X: candidate pixels must have roi_x0 <= x <= roi_x1 */
#define PFCW_REG_ROI_X_OFFSET UINT32_C(32)
/* ROI_X reset word */
#define PFCW_REG_ROI_X_RESET UINT32_C(0xfff0000)
/* ROI_X[11:0] roi_x0 (rw): first column */
#define PFCW_ROI_X0_LSB UINT32_C(0)
#define PFCW_ROI_X0_WIDTH UINT32_C(12)
#define PFCW_ROI_X0_MASK UINT32_C(0xfff)
#define PFCW_ROI_X0_RESET UINT32_C(0x0)
#define PFCW_ROI_X0_MIN UINT32_C(0)
#define PFCW_ROI_X0_MAX UINT32_C(4095)
/* ROI_X[27:16] roi_x1 (rw): last column (inclusive); roi_x0 <= roi_x1 */
#define PFCW_ROI_X1_LSB UINT32_C(16)
#define PFCW_ROI_X1_WIDTH UINT32_C(12)
#define PFCW_ROI_X1_MASK UINT32_C(0xfff0000)
#define PFCW_ROI_X1_RESET UINT32_C(0xfff)
#define PFCW_ROI_X1_MIN UINT32_C(0)
#define PFCW_ROI_X1_MAX UINT32_C(4095)
/* ROI_Y: candidate pixels must have roi_y0 <= y <= roi_y1 */
#define PFCW_REG_ROI_Y_OFFSET UINT32_C(36)
/* ROI_Y reset word */
#define PFCW_REG_ROI_Y_RESET UINT32_C(0xfff0000)
/* ROI_Y[11:0] roi_y0 (rw): first row */
#define PFCW_ROI_Y0_LSB UINT32_C(0)
#define PFCW_ROI_Y0_WIDTH UINT32_C(12)
#define PFCW_ROI_Y0_MASK UINT32_C(0xfff)
#define PFCW_ROI_Y0_RESET UINT32_C(0x0)
#define PFCW_ROI_Y0_MIN UINT32_C(0)
#define PFCW_ROI_Y0_MAX UINT32_C(4095)
/* ROI_Y[27:16] roi_y1 (rw): last row (inclusive); roi_y0 <= roi_y1 */
#define PFCW_ROI_Y1_LSB UINT32_C(16)
#define PFCW_ROI_Y1_WIDTH UINT32_C(12)
#define PFCW_ROI_Y1_MASK UINT32_C(0xfff0000)
#define PFCW_ROI_Y1_RESET UINT32_C(0xfff)
#define PFCW_ROI_Y1_MIN UINT32_C(0)
#define PFCW_ROI_Y1_MAX UINT32_C(4095)
/* SIZE_W: emitted components have min_w <= x1 - x0 + 1 <= max_w */
#define PFCW_REG_SIZE_W_OFFSET UINT32_C(40)
/* SIZE_W reset word */
#define PFCW_REG_SIZE_W_RESET UINT32_C(0x1000000c)
/* SIZE_W[12:0] min_w (rw): narrowest bbox */
#define PFCW_MIN_W_LSB UINT32_C(0)
#define PFCW_MIN_W_WIDTH UINT32_C(13)
#define PFCW_MIN_W_MASK UINT32_C(0x1fff)
#define PFCW_MIN_W_RESET UINT32_C(0xc)
#define PFCW_MIN_W_MIN UINT32_C(1)
#define PFCW_MIN_W_MAX UINT32_C(4096)
/* SIZE_W[28:16] max_w (rw): widest bbox; min_w <= max_w */
#define PFCW_MAX_W_LSB UINT32_C(16)
#define PFCW_MAX_W_WIDTH UINT32_C(13)
#define PFCW_MAX_W_MASK UINT32_C(0x1fff0000)
#define PFCW_MAX_W_RESET UINT32_C(0x1000)
#define PFCW_MAX_W_MIN UINT32_C(1)
#define PFCW_MAX_W_MAX UINT32_C(4096)
/* SIZE_H: emitted components have min_h <= y1 - y0 + 1 <= max_h */
#define PFCW_REG_SIZE_H_OFFSET UINT32_C(44)
/* SIZE_H reset word */
#define PFCW_REG_SIZE_H_RESET UINT32_C(0x2000004)
/* SIZE_H[12:0] min_h (rw): lowest bbox */
#define PFCW_MIN_H_LSB UINT32_C(0)
#define PFCW_MIN_H_WIDTH UINT32_C(13)
#define PFCW_MIN_H_MASK UINT32_C(0x1fff)
#define PFCW_MIN_H_RESET UINT32_C(0x4)
#define PFCW_MIN_H_MIN UINT32_C(1)
#define PFCW_MIN_H_MAX UINT32_C(4096)
/* SIZE_H[28:16] max_h (rw): tallest bbox; min_h <= max_h */
#define PFCW_MAX_H_LSB UINT32_C(16)
#define PFCW_MAX_H_WIDTH UINT32_C(13)
#define PFCW_MAX_H_MASK UINT32_C(0x1fff0000)
#define PFCW_MAX_H_RESET UINT32_C(0x200)
#define PFCW_MAX_H_MIN UINT32_C(1)
#define PFCW_MAX_H_MAX UINT32_C(4096)
/* SIZE_AREA: emitted components have at least min_area pixels */
#define PFCW_REG_SIZE_AREA_OFFSET UINT32_C(48)
/* SIZE_AREA reset word */
#define PFCW_REG_SIZE_AREA_RESET UINT32_C(0x40)
/* SIZE_AREA[23:0] min_area (rw): fewest pixels */
#define PFCW_MIN_AREA_LSB UINT32_C(0)
#define PFCW_MIN_AREA_WIDTH UINT32_C(24)
#define PFCW_MIN_AREA_MASK UINT32_C(0xffffff)
#define PFCW_MIN_AREA_RESET UINT32_C(0x40)
#define PFCW_MIN_AREA_MIN UINT32_C(1)
#define PFCW_MIN_AREA_MAX UINT32_C(16777215)
/* LIMITS: record budget and shape limit */
#define PFCW_REG_LIMITS_OFFSET UINT32_C(52)
/* LIMITS reset word */
#define PFCW_REG_LIMITS_RESET UINT32_C(0x1080)
/* LIMITS[7:0] record_limit (rw): most records per frame (<= MAX_RECORDS); more sets RECORD_OVERFLOW */
#define PFCW_RECORD_LIMIT_LSB UINT32_C(0)
#define PFCW_RECORD_LIMIT_WIDTH UINT32_C(8)
#define PFCW_RECORD_LIMIT_MASK UINT32_C(0xff)
#define PFCW_RECORD_LIMIT_RESET UINT32_C(0x80)
#define PFCW_RECORD_LIMIT_MIN UINT32_C(1)
#define PFCW_RECORD_LIMIT_MAX UINT32_C(128)
/* LIMITS[15:8] min_aspect (rw): emitted components have 16 * width >= min_aspect * height (aspect in 1/16; 0: off) */
#define PFCW_MIN_ASPECT_LSB UINT32_C(8)
#define PFCW_MIN_ASPECT_WIDTH UINT32_C(8)
#define PFCW_MIN_ASPECT_MASK UINT32_C(0xff00)
#define PFCW_MIN_ASPECT_RESET UINT32_C(0x10)
#define PFCW_MIN_ASPECT_MIN UINT32_C(0)
#define PFCW_MIN_ASPECT_MAX UINT32_C(255)
/* ID: identification (read only) */
#define PFCW_REG_ID_OFFSET UINT32_C(64)
/* ID reset word */
#define PFCW_REG_ID_RESET UINT32_C(0x504c0001)
/* ID[15:0] id_version (ro): register-map version (= table_version) */
#define PFCW_ID_VERSION_LSB UINT32_C(0)
#define PFCW_ID_VERSION_WIDTH UINT32_C(16)
#define PFCW_ID_VERSION_MASK UINT32_C(0xffff)
#define PFCW_ID_VERSION_RESET UINT32_C(0x1)
#define PFCW_ID_VERSION_MIN UINT32_C(1)
#define PFCW_ID_VERSION_MAX UINT32_C(1)
/* ID[31:16] id_magic (ro): 'PL' (plate locator) */
#define PFCW_ID_MAGIC_LSB UINT32_C(16)
#define PFCW_ID_MAGIC_WIDTH UINT32_C(16)
#define PFCW_ID_MAGIC_MASK UINT32_C(0xffff0000)
#define PFCW_ID_MAGIC_RESET UINT32_C(0x504c)
#define PFCW_ID_MAGIC_MIN UINT32_C(20556)
#define PFCW_ID_MAGIC_MAX UINT32_C(20556)
/* STATUS: last completed frame (read only; same values as its stream header) */
#define PFCW_REG_STATUS_OFFSET UINT32_C(68)
/* STATUS reset word */
#define PFCW_REG_STATUS_RESET UINT32_C(0x0)
/* STATUS[7:0] status_flags (ro): header flags */
#define PFCW_STATUS_FLAGS_LSB UINT32_C(0)
#define PFCW_STATUS_FLAGS_WIDTH UINT32_C(8)
#define PFCW_STATUS_FLAGS_MASK UINT32_C(0xff)
#define PFCW_STATUS_FLAGS_RESET UINT32_C(0x0)
#define PFCW_STATUS_FLAGS_MIN UINT32_C(0)
#define PFCW_STATUS_FLAGS_MAX UINT32_C(255)
/* STATUS[15:8] status_thr (ro): threshold used */
#define PFCW_STATUS_THR_LSB UINT32_C(8)
#define PFCW_STATUS_THR_WIDTH UINT32_C(8)
#define PFCW_STATUS_THR_MASK UINT32_C(0xff00)
#define PFCW_STATUS_THR_RESET UINT32_C(0x0)
#define PFCW_STATUS_THR_MIN UINT32_C(0)
#define PFCW_STATUS_THR_MAX UINT32_C(255)
/* STATUS[23:16] status_records (ro): records emitted */
#define PFCW_STATUS_RECORDS_LSB UINT32_C(16)
#define PFCW_STATUS_RECORDS_WIDTH UINT32_C(8)
#define PFCW_STATUS_RECORDS_MASK UINT32_C(0xff0000)
#define PFCW_STATUS_RECORDS_RESET UINT32_C(0x0)
#define PFCW_STATUS_RECORDS_MIN UINT32_C(0)
#define PFCW_STATUS_RECORDS_MAX UINT32_C(128)
/* FRAME_COUNT: frames completed since reset (read only, wraps) */
#define PFCW_REG_FRAME_COUNT_OFFSET UINT32_C(72)
/* FRAME_COUNT reset word */
#define PFCW_REG_FRAME_COUNT_RESET UINT32_C(0x0)
/* FRAME_COUNT[31:0] frame_count (ro): frame number the next frame gets */
#define PFCW_FRAME_COUNT_LSB UINT32_C(0)
#define PFCW_FRAME_COUNT_WIDTH UINT32_C(32)
#define PFCW_FRAME_COUNT_MASK UINT32_C(0xffffffff)
#define PFCW_FRAME_COUNT_RESET UINT32_C(0x0)
#define PFCW_FRAME_COUNT_MIN UINT32_C(0)
#define PFCW_FRAME_COUNT_MAX UINT32_C(4294967295)
/* record stream version */
#define PFCW_STREAM_VERSION UINT32_C(1)
/* header magic, bytes 'PFCL' */
#define PFCW_STREAM_MAGIC UINT32_C(0x4c434650)
/* trailer magic, bytes 'PFCE' */
#define PFCW_STREAM_TRAILER_MAGIC UINT32_C(0x45434650)
/* bytes in the header */
#define PFCW_HDR_BYTES UINT32_C(32)
/* header magic (u32): 0x4C434650, the bytes 'PFCL' */
#define PFCW_HDR_MAGIC_OFFSET UINT32_C(0)
#define PFCW_HDR_MAGIC_SIZE UINT32_C(4)
/* header version (u16): stream version */
#define PFCW_HDR_VERSION_OFFSET UINT32_C(4)
#define PFCW_HDR_VERSION_SIZE UINT32_C(2)
/* header header_bytes (u16): size of this header */
#define PFCW_HDR_HEADER_BYTES_OFFSET UINT32_C(6)
#define PFCW_HDR_HEADER_BYTES_SIZE UINT32_C(2)
/* header record_bytes (u16): size of one record */
#define PFCW_HDR_RECORD_BYTES_OFFSET UINT32_C(8)
#define PFCW_HDR_RECORD_BYTES_SIZE UINT32_C(2)
/* header flags (u16): frame flags (see flags) */
#define PFCW_HDR_FLAGS_OFFSET UINT32_C(10)
#define PFCW_HDR_FLAGS_SIZE UINT32_C(2)
/* header frame_number (u32): frames since reset, from 0, wraps at 2^32 */
#define PFCW_HDR_FRAME_NUMBER_OFFSET UINT32_C(12)
#define PFCW_HDR_FRAME_NUMBER_SIZE UINT32_C(4)
/* header width (u16): frame width W */
#define PFCW_HDR_WIDTH_OFFSET UINT32_C(16)
#define PFCW_HDR_WIDTH_SIZE UINT32_C(2)
/* header height (u16): frame height H */
#define PFCW_HDR_HEIGHT_OFFSET UINT32_C(18)
#define PFCW_HDR_HEIGHT_SIZE UINT32_C(2)
/* header record_count (u16): records that follow (<= record_limit) */
#define PFCW_HDR_RECORD_COUNT_OFFSET UINT32_C(20)
#define PFCW_HDR_RECORD_COUNT_SIZE UINT32_C(2)
/* header passed_count (u16): labelled components passing the size filters */
#define PFCW_HDR_PASSED_COUNT_OFFSET UINT32_C(22)
#define PFCW_HDR_PASSED_COUNT_SIZE UINT32_C(2)
/* header component_count (u16): labelled components (<= LABELS_MAX) */
#define PFCW_HDR_COMPONENT_COUNT_OFFSET UINT32_C(24)
#define PFCW_HDR_COMPONENT_COUNT_SIZE UINT32_C(2)
/* header threshold (u8): edge threshold used for this frame */
#define PFCW_HDR_THRESHOLD_OFFSET UINT32_C(26)
#define PFCW_HDR_THRESHOLD_SIZE UINT32_C(1)
/* header mean_edge (u8): floor(sum of edge / (W*H)) of this frame */
#define PFCW_HDR_MEAN_EDGE_OFFSET UINT32_C(27)
#define PFCW_HDR_MEAN_EDGE_SIZE UINT32_C(1)
/* header top_runs (u32): top runs of the candidate mask (may exceed LABELS_MAX) */
#define PFCW_HDR_TOP_RUNS_OFFSET UINT32_C(28)
#define PFCW_HDR_TOP_RUNS_SIZE UINT32_C(4)
/* bytes in the record */
#define PFCW_REC_BYTES UINT32_C(72)
/* record x0 (u16): bbox first column */
#define PFCW_REC_X0_OFFSET UINT32_C(0)
#define PFCW_REC_X0_SIZE UINT32_C(2)
/* record y0 (u16): bbox first row (row of the first pixel) */
#define PFCW_REC_Y0_OFFSET UINT32_C(2)
#define PFCW_REC_Y0_SIZE UINT32_C(2)
/* record x1 (u16): bbox last column (inclusive) */
#define PFCW_REC_X1_OFFSET UINT32_C(4)
#define PFCW_REC_X1_SIZE UINT32_C(2)
/* record y1 (u16): bbox last row (inclusive) */
#define PFCW_REC_Y1_OFFSET UINT32_C(6)
#define PFCW_REC_Y1_SIZE UINT32_C(2)
/* record first_x (u16): column of the first pixel in raster order (in row y0) */
#define PFCW_REC_FIRST_X_OFFSET UINT32_C(8)
#define PFCW_REC_FIRST_X_SIZE UINT32_C(2)
/* record top_run_count (u16): top runs of the component (labels it used) */
#define PFCW_REC_TOP_RUN_COUNT_OFFSET UINT32_C(10)
#define PFCW_REC_TOP_RUN_COUNT_SIZE UINT32_C(2)
/* record area (u32): pixels */
#define PFCW_REC_AREA_OFFSET UINT32_C(12)
#define PFCW_REC_AREA_SIZE UINT32_C(4)
/* record run_count (u32): horizontal runs of the candidate mask */
#define PFCW_REC_RUN_COUNT_OFFSET UINT32_C(16)
#define PFCW_REC_RUN_COUNT_SIZE UINT32_C(4)
/* record edge_count (u32): pixels with edge_bin = 1 */
#define PFCW_REC_EDGE_COUNT_OFFSET UINT32_C(20)
#define PFCW_REC_EDGE_COUNT_SIZE UINT32_C(4)
/* record edge_sum (u32): sum of edge strength */
#define PFCW_REC_EDGE_SUM_OFFSET UINT32_C(24)
#define PFCW_REC_EDGE_SUM_SIZE UINT32_C(4)
/* record transitions (u32): pixels with edge_bin = 1 whose left neighbour has edge_bin = 0 */
#define PFCW_REC_TRANSITIONS_OFFSET UINT32_C(28)
#define PFCW_REC_TRANSITIONS_SIZE UINT32_C(4)
/* record blue_count (u32): pixels in the blue mask */
#define PFCW_REC_BLUE_COUNT_OFFSET UINT32_C(32)
#define PFCW_REC_BLUE_COUNT_SIZE UINT32_C(4)
/* record yellow_count (u32): pixels in the yellow mask */
#define PFCW_REC_YELLOW_COUNT_OFFSET UINT32_C(36)
#define PFCW_REC_YELLOW_COUNT_SIZE UINT32_C(4)
/* record green_count (u32): pixels in the green mask */
#define PFCW_REC_GREEN_COUNT_OFFSET UINT32_C(40)
#define PFCW_REC_GREEN_COUNT_SIZE UINT32_C(4)
/* record white_count (u32): pixels in the white mask */
#define PFCW_REC_WHITE_COUNT_OFFSET UINT32_C(44)
#define PFCW_REC_WHITE_COUNT_SIZE UINT32_C(4)
/* record colour_count (u32): pixels in the plate-colour mask (enabled classes OR-ed) */
#define PFCW_REC_COLOUR_COUNT_OFFSET UINT32_C(48)
#define PFCW_REC_COLOUR_COUNT_SIZE UINT32_C(4)
/* record reserved (u32): 0 (aligns the sums) */
#define PFCW_REC_RESERVED_OFFSET UINT32_C(52)
#define PFCW_REC_RESERVED_SIZE UINT32_C(4)
/* record sum_x (u64): sum of x over the pixels (< 2^36) */
#define PFCW_REC_SUM_X_OFFSET UINT32_C(56)
#define PFCW_REC_SUM_X_SIZE UINT32_C(8)
/* record sum_y (u64): sum of y over the pixels (< 2^36) */
#define PFCW_REC_SUM_Y_OFFSET UINT32_C(64)
#define PFCW_REC_SUM_Y_SIZE UINT32_C(8)
/* bytes in the trailer */
#define PFCW_TRL_BYTES UINT32_C(12)
/* trailer trailer_magic (u32): 0x45434650, the bytes 'PFCE' */
#define PFCW_TRL_TRAILER_MAGIC_OFFSET UINT32_C(0)
#define PFCW_TRL_TRAILER_MAGIC_SIZE UINT32_C(4)
/* trailer total_bytes (u32): header + records + trailer */
#define PFCW_TRL_TOTAL_BYTES_OFFSET UINT32_C(4)
#define PFCW_TRL_TOTAL_BYTES_SIZE UINT32_C(4)
/* trailer crc32 (u32): CRC-32 of every byte before this field */
#define PFCW_TRL_CRC32_OFFSET UINT32_C(8)
#define PFCW_TRL_CRC32_SIZE UINT32_C(4)
/* header flag bit 0: passed_count > record_limit: only the first record_limit were sent */
#define PFCW_FLAG_RECORD_OVERFLOW UINT32_C(1)
/* header flag bit 1: top_runs > LABELS_MAX: components with a top run past the table are missing */
#define PFCW_FLAG_LABEL_OVERFLOW UINT32_C(2)
/* header flag bit 2: threshold came from the previous frame's mean edge */
#define PFCW_FLAG_THR_ADAPTIVE UINT32_C(4)
/* header flag bit 3: candidate mask was gated by the dilated plate-colour mask */
#define PFCW_FLAG_COLOUR_GATE UINT32_C(8)

/* Stream decoder status; golden raises StreamError with the same codes. */
typedef enum pfcw_stream_status {
    PFCW_STREAM_OK = 0,
    PFCW_STREAM_TRUNCATED = 1,
    PFCW_STREAM_BAD_MAGIC = 2,
    PFCW_STREAM_BAD_VERSION = 3,
    PFCW_STREAM_BAD_LENGTH = 4,
    PFCW_STREAM_BAD_CRC = 5,
    PFCW_STREAM_BAD_RECORD = 6,
} pfcw_stream_status_t;


/* sticky flags of the fixed-point primitives, OR-ed into a pfcw_fx_flags_t as they happen (like the Cortex-M Q flag) */
typedef enum pfcw_fx_status {
    PFCW_FX_STATUS_OK = 0, /* no flag */
    PFCW_FX_STATUS_SATURATED = 1, /* a result was clamped to its destination type's range */
    PFCW_FX_STATUS_DIV_ZERO = 2, /* a division by zero: the result is 0 and must not be used */
    PFCW_FX_STATUS_DOMAIN = 4, /* an argument outside the primitive's stated range: the result is 0 */
} pfcw_fx_status_t;

#endif /* PFCW_FORMATS_H */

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
/* ERRORS: malformed video input (read only; cleared by reset only) */
#define PFCW_REG_ERRORS_OFFSET UINT32_C(76)
/* ERRORS reset word */
#define PFCW_REG_ERRORS_RESET UINT32_C(0x0)
/* ERRORS[0:0] err_long_line (ro): last aborted frame: no tlast on pixel frame_width - 1 of a line (line too long, or tlast missing) */
#define PFCW_ERR_LONG_LINE_LSB UINT32_C(0)
#define PFCW_ERR_LONG_LINE_WIDTH UINT32_C(1)
#define PFCW_ERR_LONG_LINE_MASK UINT32_C(0x1)
#define PFCW_ERR_LONG_LINE_RESET UINT32_C(0x0)
#define PFCW_ERR_LONG_LINE_MIN UINT32_C(0)
#define PFCW_ERR_LONG_LINE_MAX UINT32_C(1)
/* ERRORS[1:1] err_short_line (ro): last aborted frame: tlast before pixel frame_width - 1 (line too short) */
#define PFCW_ERR_SHORT_LINE_LSB UINT32_C(1)
#define PFCW_ERR_SHORT_LINE_WIDTH UINT32_C(1)
#define PFCW_ERR_SHORT_LINE_MASK UINT32_C(0x2)
#define PFCW_ERR_SHORT_LINE_RESET UINT32_C(0x0)
#define PFCW_ERR_SHORT_LINE_MIN UINT32_C(0)
#define PFCW_ERR_SHORT_LINE_MAX UINT32_C(1)
/* ERRORS[2:2] err_sof_mid (ro): last aborted frame: tuser inside the frame (also a frame cut short); that beat starts the next frame */
#define PFCW_ERR_SOF_MID_LSB UINT32_C(2)
#define PFCW_ERR_SOF_MID_WIDTH UINT32_C(1)
#define PFCW_ERR_SOF_MID_MASK UINT32_C(0x4)
#define PFCW_ERR_SOF_MID_RESET UINT32_C(0x0)
#define PFCW_ERR_SOF_MID_MIN UINT32_C(0)
#define PFCW_ERR_SOF_MID_MAX UINT32_C(1)
/* ERRORS[3:3] err_frame_size (ro): last aborted frame: FRAME_SIZE invalid at its start (0, or above the synthesised MAX_WIDTH / MAX_HEIGHT) */
#define PFCW_ERR_FRAME_SIZE_LSB UINT32_C(3)
#define PFCW_ERR_FRAME_SIZE_WIDTH UINT32_C(1)
#define PFCW_ERR_FRAME_SIZE_MASK UINT32_C(0x8)
#define PFCW_ERR_FRAME_SIZE_RESET UINT32_C(0x0)
#define PFCW_ERR_FRAME_SIZE_MIN UINT32_C(0)
#define PFCW_ERR_FRAME_SIZE_MAX UINT32_C(1)
/* ERRORS[4:4] err_orphan (ro): pixels arrived outside a frame and were dropped (the rest of an aborted frame, a stream joined mid-frame) */
#define PFCW_ERR_ORPHAN_LSB UINT32_C(4)
#define PFCW_ERR_ORPHAN_WIDTH UINT32_C(1)
#define PFCW_ERR_ORPHAN_MASK UINT32_C(0x10)
#define PFCW_ERR_ORPHAN_RESET UINT32_C(0x0)
#define PFCW_ERR_ORPHAN_MIN UINT32_C(0)
#define PFCW_ERR_ORPHAN_MAX UINT32_C(1)
/* ERRORS[31:16] err_aborts (ro): frames aborted since reset (wraps) */
#define PFCW_ERR_ABORTS_LSB UINT32_C(16)
#define PFCW_ERR_ABORTS_WIDTH UINT32_C(16)
#define PFCW_ERR_ABORTS_MASK UINT32_C(0xffff0000)
#define PFCW_ERR_ABORTS_RESET UINT32_C(0x0)
#define PFCW_ERR_ABORTS_MIN UINT32_C(0)
#define PFCW_ERR_ABORTS_MAX UINT32_C(65535)
/* FRAME_SIZE: size of the incoming frames, sampled at each frame's first pixel */
#define PFCW_REG_FRAME_SIZE_OFFSET UINT32_C(80)
/* FRAME_SIZE reset word */
#define PFCW_REG_FRAME_SIZE_RESET UINT32_C(0x0)
/* FRAME_SIZE[12:0] frame_width (rw): W; 0 (the reset value): every frame is refused until the DSP writes the size */
#define PFCW_FRAME_WIDTH_LSB UINT32_C(0)
#define PFCW_FRAME_WIDTH_WIDTH UINT32_C(13)
#define PFCW_FRAME_WIDTH_MASK UINT32_C(0x1fff)
#define PFCW_FRAME_WIDTH_RESET UINT32_C(0x0)
#define PFCW_FRAME_WIDTH_MIN UINT32_C(0)
#define PFCW_FRAME_WIDTH_MAX UINT32_C(4096)
/* FRAME_SIZE[28:16] frame_height (rw): H; 0: every frame is refused */
#define PFCW_FRAME_HEIGHT_LSB UINT32_C(16)
#define PFCW_FRAME_HEIGHT_WIDTH UINT32_C(13)
#define PFCW_FRAME_HEIGHT_MASK UINT32_C(0x1fff0000)
#define PFCW_FRAME_HEIGHT_RESET UINT32_C(0x0)
#define PFCW_FRAME_HEIGHT_MIN UINT32_C(0)
#define PFCW_FRAME_HEIGHT_MAX UINT32_C(4096)
/* MONITOR: frame monitor: video status of the last frame (read only; cleared by reset only) */
#define PFCW_REG_MONITOR_OFFSET UINT32_C(84)
/* MONITOR reset word */
#define PFCW_REG_MONITOR_RESET UINT32_C(0x0)
/* MONITOR[0:0] mon_valid (ro): 1: the monitor fields hold the last frame's status (0 from reset until a frame ends or is aborted) */
#define PFCW_MON_VALID_LSB UINT32_C(0)
#define PFCW_MON_VALID_WIDTH UINT32_C(1)
#define PFCW_MON_VALID_MASK UINT32_C(0x1)
#define PFCW_MON_VALID_RESET UINT32_C(0x0)
#define PFCW_MON_VALID_MIN UINT32_C(0)
#define PFCW_MON_VALID_MAX UINT32_C(1)
/* MONITOR[1:1] mon_aborted (ro): the last frame was aborted (ERRORS gives the cause): mon_luma and SIGNATURE are 0 */
#define PFCW_MON_ABORTED_LSB UINT32_C(1)
#define PFCW_MON_ABORTED_WIDTH UINT32_C(1)
#define PFCW_MON_ABORTED_MASK UINT32_C(0x2)
#define PFCW_MON_ABORTED_RESET UINT32_C(0x0)
#define PFCW_MON_ABORTED_MIN UINT32_C(0)
#define PFCW_MON_ABORTED_MAX UINT32_C(1)
/* MONITOR[15:8] mon_luma (ro): floor(sum of grey / (W * H)) of the last frame: a covered lens or a dark sensor reads low */
#define PFCW_MON_LUMA_LSB UINT32_C(8)
#define PFCW_MON_LUMA_WIDTH UINT32_C(8)
#define PFCW_MON_LUMA_MASK UINT32_C(0xff00)
#define PFCW_MON_LUMA_RESET UINT32_C(0x0)
#define PFCW_MON_LUMA_MIN UINT32_C(0)
#define PFCW_MON_LUMA_MAX UINT32_C(255)
/* MONITOR[31:16] mon_frames (ro): frames monitored since reset, ended or aborted (wraps): a change says a new status is latched */
#define PFCW_MON_FRAMES_LSB UINT32_C(16)
#define PFCW_MON_FRAMES_WIDTH UINT32_C(16)
#define PFCW_MON_FRAMES_MASK UINT32_C(0xffff0000)
#define PFCW_MON_FRAMES_RESET UINT32_C(0x0)
#define PFCW_MON_FRAMES_MIN UINT32_C(0)
#define PFCW_MON_FRAMES_MAX UINT32_C(65535)
/* SIGNATURE: frame monitor: signature of the last frame (read only; latched with MONITOR) */
#define PFCW_REG_SIGNATURE_OFFSET UINT32_C(88)
/* SIGNATURE reset word */
#define PFCW_REG_SIGNATURE_RESET UINT32_C(0x0)
/* SIGNATURE[31:0] mon_signature (ro): CRC-32 (zlib) of the last frame's RGB888 bytes, row by row: a frozen camera repeats it; 0 if aborted */
#define PFCW_MON_SIGNATURE_LSB UINT32_C(0)
#define PFCW_MON_SIGNATURE_WIDTH UINT32_C(32)
#define PFCW_MON_SIGNATURE_MASK UINT32_C(0xffffffff)
#define PFCW_MON_SIGNATURE_RESET UINT32_C(0x0)
#define PFCW_MON_SIGNATURE_MIN UINT32_C(0)
#define PFCW_MON_SIGNATURE_MAX UINT32_C(4294967295)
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

/* ---- DSP side: fixed-point formats, sizes, link messages (golden/formats/dsp/) ---- */
/* s32, unit 1: confidence and background share, 0..1 */
#define PFCW_Q_CLASSIFY_CONF_FRAC_BITS UINT32_C(16)
#define PFCW_Q_CLASSIFY_CONF_ONE UINT32_C(65536)
/* s32, unit 1: natural logs (of aspect ratios, lengths) and the score exponents E = 0.5 (ln(a / a_p) / sigma)^2 + d^2 / (4 sigma_c^2) (int64 where a sum) */
#define PFCW_Q_CLASSIFY_LOG_FRAC_BITS UINT32_C(24)
#define PFCW_Q_CLASSIFY_LOG_ONE UINT32_C(16777216)
/* s32, unit 1: exp(-E) terms, the ln series' z and the posterior's denominator (int64: a sum of up to plates_count terms <= 1) */
#define PFCW_Q_CLASSIFY_EXP_FRAC_BITS UINT32_C(30)
#define PFCW_Q_CLASSIFY_EXP_ONE UINT32_C(1073741824)
/* s32, unit grey level: channel levels: plate and surround medians, contrast, the level samples (exact for GREY, BLUE_YELLOW, GREEN; FLAT rounded) */
#define PFCW_Q_CORNERS_LEVEL_FRAC_BITS UINT32_C(8)
#define PFCW_Q_CORNERS_LEVEL_ONE UINT32_C(256)
/* s32, unit px: border points (ROI coordinates, |x| < 2^11 px): 12 bits keep the line-fit moments of 64 points (n sum x^2 < 2^58) inside int64 */
#define PFCW_Q_CORNERS_POINT_FRAC_BITS UINT32_C(12)
#define PFCW_Q_CORNERS_POINT_ONE UINT32_C(4096)
/* s32, unit px: corners (ROI coordinates inside, frame coordinates in the result; within +-CORNERS_MAX_COORD), line crossings of the scan lines, side lengths, search band */
#define PFCW_Q_CORNERS_COORD_FRAC_BITS UINT32_C(16)
#define PFCW_Q_CORNERS_COORD_ONE UINT32_C(65536)
/* s32, unit 1: line normals (a, b), a^2 + b^2 = 1; cosines of the angle limits */
#define PFCW_Q_CORNERS_UNIT_FRAC_BITS UINT32_C(30)
#define PFCW_Q_CORNERS_UNIT_ONE UINT32_C(1073741824)
/* s32, unit px: line offsets c (a x + b y + c), residuals, RMS, trimming thresholds */
#define PFCW_Q_CORNERS_DIST_FRAC_BITS UINT32_C(16)
#define PFCW_Q_CORNERS_DIST_ONE UINT32_C(65536)
/* s32, unit 1: mix k of a FLAT channel (GREY + k x colour) */
#define PFCW_Q_CORNERS_MIX_FRAC_BITS UINT32_C(24)
#define PFCW_Q_CORNERS_MIX_ONE UINT32_C(16777216)
/* s32, unit 1: fit quality 0..1 (inlier share x straightness x contrast) */
#define PFCW_Q_CORNERS_QUALITY_FRAC_BITS UINT32_C(16)
#define PFCW_Q_CORNERS_QUALITY_ONE UINT32_C(65536)
/* s32, unit rad: CORDIC angles and the atan table (atan2 results are int64 in this format: |angle| <= pi) */
#define PFCW_Q_FXTRIG_ANGLE_FRAC_BITS UINT32_C(30)
#define PFCW_Q_FXTRIG_ANGLE_ONE UINT32_C(1073741824)
/* u16, unit m/s: own speed from CAN, >= 0 (0..255.996 m/s) */
#define PFCW_Q_LINK_SPEED_FRAC_BITS UINT32_C(8)
#define PFCW_Q_LINK_SPEED_ONE UINT32_C(256)
/* s16, unit rad/s: own yaw rate from CAN, > 0 turning left (+-8 rad/s) */
#define PFCW_Q_LINK_YAW_RATE_FRAC_BITS UINT32_C(12)
#define PFCW_Q_LINK_YAW_RATE_ONE UINT32_C(4096)
/* s16, unit m/s^2: own longitudinal acceleration from CAN (+-128 m/s^2) */
#define PFCW_Q_LINK_ACCEL_FRAC_BITS UINT32_C(8)
#define PFCW_Q_LINK_ACCEL_ONE UINT32_C(256)
/* s32, unit px: input corners and pixel coordinates (1/256 px, as corners_px); |u|, |v| <= pose_max_abs_px */
#define PFCW_Q_POSE_PX_FRAC_BITS UINT32_C(8)
#define PFCW_Q_POSE_PX_ONE UINT32_C(256)
/* s32, unit px: intrinsics fx, fy, cx, cy (0 < fx, fy <= pose_max_focal_px) */
#define PFCW_Q_POSE_CAM_FRAC_BITS UINT32_C(16)
#define PFCW_Q_POSE_CAM_ONE UINT32_C(65536)
/* s32, unit m: plate width and height (0 < size <= pose_max_plate_m) */
#define PFCW_Q_POSE_PLATE_FRAC_BITS UINT32_C(24)
#define PFCW_Q_POSE_PLATE_ONE UINT32_C(16777216)
/* s32, unit 1: normalised image coordinates x = (u - cx) / fx, y = (v - cy) / fy; |x|, |y| <= pose_max_ray */
#define PFCW_Q_POSE_RAY_FRAC_BITS UINT32_C(28)
#define PFCW_Q_POSE_RAY_ONE UINT32_C(268435456)
/* s32, unit 1/m or 1: IPPE: homography entries, the Jacobian J, B and A = B^-1 J (1/m, or unitless for the centre's image and B) */
#define PFCW_Q_POSE_HOM_FRAC_BITS UINT32_C(28)
#define PFCW_Q_POSE_HOM_ONE UINT32_C(268435456)
/* s32, unit 1: paper solver: depth ratios t_i / t5 (0..2), the centre ray p5 and e = a1 p1 - p5 */
#define PFCW_Q_POSE_RATIO_FRAC_BITS UINT32_C(29)
#define PFCW_Q_POSE_RATIO_ONE UINT32_C(536870912)
/* s32, unit 1: rotation entries (plate -> camera), unit vectors, the paper solver's diagonal crossing parameters s, u (0..1) */
#define PFCW_Q_POSE_ROT_FRAC_BITS UINT32_C(30)
#define PFCW_Q_POSE_ROT_ONE UINT32_C(1073741824)
/* s32, unit m: plate-frame lengths after rotation (R P_plate), algebraic residuals */
#define PFCW_Q_POSE_LEN_FRAC_BITS UINT32_C(28)
#define PFCW_Q_POSE_LEN_ONE UINT32_C(268435456)
/* s32, unit m: translation T (plate centre in the camera frame): range +-256 m */
#define PFCW_Q_POSE_T_FRAC_BITS UINT32_C(23)
#define PFCW_Q_POSE_T_ONE UINT32_C(8388608)
/* s32, unit px: per-corner reprojection residuals; their squares sum in int64 Q24 */
#define PFCW_Q_POSE_RES_FRAC_BITS UINT32_C(12)
#define PFCW_Q_POSE_RES_ONE UINT32_C(4096)
/* s32, unit px: RMS reprojection error over the four corners (floor of the integer square root) */
#define PFCW_Q_POSE_ERR_FRAC_BITS UINT32_C(12)
#define PFCW_Q_POSE_ERR_ONE UINT32_C(4096)
/* s32, unit 1: evidence terms and the weighted total, 0..1 */
#define PFCW_Q_RANK_SCORE_FRAC_BITS UINT32_C(16)
#define PFCW_Q_RANK_SCORE_ONE UINT32_C(65536)
/* s32, unit 1: natural logarithms and exponents of the aspect evidence (ln, exp(-y)) */
#define PFCW_Q_RANK_LOG_FRAC_BITS UINT32_C(30)
#define PFCW_Q_RANK_LOG_ONE UINT32_C(1073741824)
/* s32, unit 1: medians of per-row counts (transitions, turning points) and of blob heights (px): halves are exact */
#define PFCW_Q_RANK_COUNT_FRAC_BITS UINT32_C(16)
#define PFCW_Q_RANK_COUNT_ONE UINT32_C(65536)
/* s32, unit m: body-frame positions (+-32 km) */
#define PFCW_Q_TRACK_POS_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_POS_ONE UINT32_C(65536)
/* s32, unit m/s: body-frame speeds */
#define PFCW_Q_TRACK_SPEED_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_SPEED_ONE UINT32_C(65536)
/* s32, unit m/s^2: body-frame accelerations */
#define PFCW_Q_TRACK_ACCEL_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_ACCEL_ONE UINT32_C(65536)
/* s32, unit SI^2: variances and covariances of the position, speed and acceleration states (m^2, m^2/s^2, m^2/s, m^2/s^4); at most 2^14 on the TTC's input */
#define PFCW_Q_TRACK_VAR_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_VAR_ONE UINT32_C(65536)
/* s32, unit rad, rad/s: relative yaw and yaw rate */
#define PFCW_Q_TRACK_ANGLE_FRAC_BITS UINT32_C(24)
#define PFCW_Q_TRACK_ANGLE_ONE UINT32_C(16777216)
/* s32, unit rad^2: yaw variance */
#define PFCW_Q_TRACK_ANGLE_VAR_FRAC_BITS UINT32_C(24)
#define PFCW_Q_TRACK_ANGLE_VAR_ONE UINT32_C(16777216)
/* s32, unit nat: IPPE hypothesis log-likelihood ratio */
#define PFCW_Q_TRACK_SCORE_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_SCORE_ONE UINT32_C(65536)
/* s32, unit px: image widths and their noise */
#define PFCW_Q_TRACK_PX_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_PX_ONE UINT32_C(65536)
/* s32, unit 1/s, 1/s^2: scale filters' closing rate and closing acceleration over depth */
#define PFCW_Q_TRACK_RATE_FRAC_BITS UINT32_C(24)
#define PFCW_Q_TRACK_RATE_ONE UINT32_C(16777216)
/* s32, unit 1/s^2, 1/s^3, 1/s^4: their variances and covariance (saturate at 8) */
#define PFCW_Q_TRACK_RATE_VAR_FRAC_BITS UINT32_C(28)
#define PFCW_Q_TRACK_RATE_VAR_ONE UINT32_C(268435456)
/* s32, unit SI^2: the filters' own covariances (position, speed, acceleration; scale filters in scaled depth m) */
#define PFCW_Q_TRACK_COV_FRAC_BITS UINT32_C(20)
#define PFCW_Q_TRACK_COV_ONE UINT32_C(1048576)
/* s32, unit rad^2, rad^2/s, rad^2/s^2: the yaw filters' covariances */
#define PFCW_Q_TRACK_YAW_COV_FRAC_BITS UINT32_C(28)
#define PFCW_Q_TRACK_YAW_COV_ONE UINT32_C(268435456)
/* s32, unit 1: rotation entries, unit vectors, relative noise, forgetting factor */
#define PFCW_Q_TRACK_RATIO_FRAC_BITS UINT32_C(30)
#define PFCW_Q_TRACK_RATIO_ONE UINT32_C(1073741824)
/* s32, unit 1 or SI: dimensionless gains, chi^2 values, process noise densities */
#define PFCW_Q_TRACK_GAIN_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_GAIN_ONE UINT32_C(65536)
/* s32, unit s: frame interval (< 2 s) */
#define PFCW_Q_TRACK_DT_FRAC_BITS UINT32_C(30)
#define PFCW_Q_TRACK_DT_ONE UINT32_C(1073741824)
/* s32, unit px^2, frames: learnt width noise: weighted sum of px^2 samples and its weight */
#define PFCW_Q_TRACK_NOISE_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TRACK_NOISE_ONE UINT32_C(65536)
/* s32, unit s: TTCs and their sigmas */
#define PFCW_Q_TTC_TIME_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TTC_TIME_ONE UINT32_C(65536)
/* s32, unit 1/s, 1/s^2: closing rates (1/TTC), relative acceleration over range, their sigmas; clamped to +-2^30 (64/s) */
#define PFCW_Q_TTC_RATE_FRAC_BITS UINT32_C(24)
#define PFCW_Q_TTC_RATE_ONE UINT32_C(16777216)
/* s32, unit 1: dimensionless factors (sigmas multipliers) */
#define PFCW_Q_TTC_GAIN_FRAC_BITS UINT32_C(16)
#define PFCW_Q_TTC_GAIN_ONE UINT32_C(65536)
/* s32, unit 1: weights and correlation coefficients in [-1, 1] */
#define PFCW_Q_TTC_RATIO_FRAC_BITS UINT32_C(30)
#define PFCW_Q_TTC_RATIO_ONE UINT32_C(1073741824)
/* s32, unit SI: model parameters (m, s, m/s, m/s^2, gains) */
#define PFCW_Q_WARN_PARAM_FRAC_BITS UINT32_C(16)
#define PFCW_Q_WARN_PARAM_ONE UINT32_C(65536)
/* s32, unit metric's: metric values and rule thresholds (s, 1, g, m) */
#define PFCW_Q_WARN_METRIC_FRAC_BITS UINT32_C(16)
#define PFCW_Q_WARN_METRIC_ONE UINT32_C(65536)
/* s32, unit m/s: own speed (clamped to [0, 2^24] = 256 m/s) */
#define PFCW_Q_WARN_SPEED_FRAC_BITS UINT32_C(16)
#define PFCW_Q_WARN_SPEED_ONE UINT32_C(65536)
/* s32, unit rad/s: own yaw rate */
#define PFCW_Q_WARN_YAW_RATE_FRAC_BITS UINT32_C(24)
#define PFCW_Q_WARN_YAW_RATE_ONE UINT32_C(16777216)
/* s32, unit m/s^2: own acceleration */
#define PFCW_Q_WARN_ACCEL_FRAC_BITS UINT32_C(16)
#define PFCW_Q_WARN_ACCEL_ONE UINT32_C(65536)
/* firmware version in READY (2: the DSP pipeline integrated; 3: rank integrated; 4: TICK clock, video and link faults) */
#define PFCW_APP_FW_VERSION UINT32_C(4)
/* no FRAME_END for this long (local clock: TICK or SysTick) -> FAULT NO_CAMERA_FRAMES; cleared by the next frame. 4.5 frame periods at 30 frames/s: the fault reaches the HMI within 200 ms of the first missing frame */
#define PFCW_APP_WATCHDOG_MS UINT32_C(150)
/* a frame whose mean luma (FRAME_END.mean_luma) is below this is black (lens covered, sensor dark): camera blocked */
#define PFCW_APP_BLACK_LUMA UINT32_C(16)
/* consecutive bad frames (aborted, black, link errors) that raise the app fault (video error, camera blocked, link error) */
#define PFCW_APP_FAULT_FRAMES UINT32_C(3)
/* consecutive good frames that clear an app fault */
#define PFCW_APP_FAULT_CLEAR_FRAMES UINT32_C(3)
/* a longer frame time step is a time jump, not time passing (it would have tripped the watchdog): the HMI time line does not follow it */
#define PFCW_APP_MAX_FRAME_STEP_MS UINT32_C(1000)
/* replies (READY, FRAME_ACK) the TX buffer holds until the port drains it; more are dropped and counted */
#define PFCW_APP_TX_FRAMES UINT32_C(4)
/* app_stage bits integrated in this build (all) */
#define PFCW_APP_STAGES_INTEGRATED UINT32_C(255)
/* plates per frame rank selects for pose and tracking (golden.detect.dsp_side max_plates) */
#define PFCW_APP_MAX_PLATES UINT32_C(4)
/* sample grid: points along the plate (golden GRID[0]) ... */
#define PFCW_CLASSIFY_GRID_U UINT32_C(24)
/* ... and across it (GRID[1]) */
#define PFCW_CLASSIFY_GRID_V UINT32_C(8)
/* grid from this / 1000 of the width ... */
#define PFCW_CLASSIFY_U_LO_PM UINT32_C(100)
/* ... to this / 1000 (both included, evenly spaced) */
#define PFCW_CLASSIFY_U_HI_PM UINT32_C(900)
/* grid from this / 1000 of the height ... */
#define PFCW_CLASSIFY_V_LO_PM UINT32_C(150)
/* ... to this / 1000 */
#define PFCW_CLASSIFY_V_HI_PM UINT32_C(850)
/* dark: max(R, G, B) below this */
#define PFCW_CLASSIFY_DARK_MAX UINT32_C(60)
/* white: max at least this ... */
#define PFCW_CLASSIFY_WHITE_MIN UINT32_C(100)
/* ... and chroma below this or below max / classify_white_rel_inv */
#define PFCW_CLASSIFY_WHITE_CHROMA UINT32_C(30)
/* WHITE_REL = 1 / this (0.2) */
#define PFCW_CLASSIFY_WHITE_REL_INV UINT32_C(5)
/* yellow hue band, degrees, lower bound included */
#define PFCW_CLASSIFY_YELLOW_LO_DEG UINT32_C(30)
/* upper bound excluded */
#define PFCW_CLASSIFY_YELLOW_HI_DEG UINT32_C(72)
/* green hue band */
#define PFCW_CLASSIFY_GREEN_LO_DEG UINT32_C(72)
/* upper bound excluded */
#define PFCW_CLASSIFY_GREEN_HI_DEG UINT32_C(175)
/* blue hue band */
#define PFCW_CLASSIFY_BLUE_LO_DEG UINT32_C(190)
/* upper bound excluded */
#define PFCW_CLASSIFY_BLUE_HI_DEG UINT32_C(265)
/* background vote: twice COLOURED_WEIGHT (1.5) per coloured pixel ... */
#define PFCW_CLASSIFY_COLOURED_WEIGHT_X2 UINT32_C(3)
/* ... and twice 1 per white pixel */
#define PFCW_CLASSIFY_WHITE_WEIGHT_X2 UINT32_C(2)
/* confidence factor min(1, share / this / 1000) */
#define PFCW_CLASSIFY_SHARE_FULL_PM UINT32_C(500)
/* ln-aspect sigma x 1000: corners without a camera (ASPECT_SIGMA_QUAD) */
#define PFCW_CLASSIFY_SIGMA_QUAD_PM UINT32_C(200)
/* ... corners with a camera (ASPECT_SIGMA_CAMERA) */
#define PFCW_CLASSIFY_SIGMA_CAMERA_PM UINT32_C(100)
/* ... a box (ASPECT_SIGMA_BOX) */
#define PFCW_CLASSIFY_SIGMA_BOX_PM UINT32_C(350)
/* character colour RGB distance scale (CHAR_SIGMA) */
#define PFCW_CLASSIFY_CHAR_SIGMA UINT32_C(60)
/* ln 2 in classify_exp (Q30), rounded */
#define PFCW_CLASSIFY_LN2_Q30 UINT32_C(744261118)
/* ln(m), m in [1, 2): 2 atanh(z), z = (m - 1) / (m + 1) < 1/3, odd powers to z^13 (error < 1e-8) */
#define PFCW_CLASSIFY_LN_TERMS UINT32_C(7)
/* exp(-r), r in [0, ln 2): Taylor terms to r^12 / 12! (error < 1e-10) */
#define PFCW_CLASSIFY_EXP_TERMS UINT32_C(12)
/* |ln(measured / nominal aspect)| is clamped to this (classify_log, 8: a factor 2981, where every likelihood is 0 anyway) so the squares stay in int64 */
#define PFCW_CLASSIFY_MAX_LOG_Q24 UINT32_C(134217728)
/* rectangle_aspect rays fx (x, y, 1) = (u - cx, (v - cy) fx / fy, fx) in corners_coord (Q16 px) below 2^this: their products with the normalised triangle areas (< 2^30) stay below 2^61 */
#define PFCW_CLASSIFY_RAY_MAX_BITS UINT32_C(30)
/* widest ROI the work area takes (pixels) */
#define PFCW_CORNERS_MAX_ROI_W UINT32_C(1024)
/* tallest ROI (rows) */
#define PFCW_CORNERS_MAX_ROI_H UINT32_C(1024)
/* largest ROI w x h: one int16 plane of this many pixels in the work area; = LINK_ROI_MAX_PIXELS, the largest ROI the link carries (a larger work area would be RAM no ROI can use; the work area is 23 KB in all) */
#define PFCW_CORNERS_MAX_ROI_PIXELS UINT32_C(8192)
/* level samples per set (plate interior, ROI frame; int32, in the plane's memory, free while the levels are taken: at most CORNERS_MAX_ROI_PIXELS / 2); a regular subsampling to about CORNERS_LEVEL_SAMPLES: the interior is a tenth of the box, the frame thin (the vector suite needs up to 1968) */
#define PFCW_CORNERS_MAX_SAMPLES UINT32_C(4096)
/* target sample count of the level medians (subsampling step floor(sqrt(area / this))) */
#define PFCW_CORNERS_LEVEL_SAMPLES UINT32_C(1500)
/* fine-pass scan lines per side at most (CornerParams.max_lines) */
#define PFCW_CORNERS_MAX_LINES UINT32_C(64)
/* coarse-outline scan lines per side at most */
#define PFCW_CORNERS_COARSE_MAX_LINES UINT32_C(24)
/* corners are clamped to +-this (corners_coord, 8192 px): keeps the quad checks' products inside int64; only lines of a wild fit get there, which the region check rejects */
#define PFCW_CORNERS_MAX_COORD UINT32_C(536870911)
/* ROI: box grown by ceil(this / 1000 of its width) left and right ... */
#define PFCW_CORNERS_MARGIN_X_PM UINT32_C(150)
/* ... and ceil(this / 1000 of its height) above and below ... */
#define PFCW_CORNERS_MARGIN_Y_PM UINT32_C(500)
/* ... at least this many pixels, clipped to the frame */
#define PFCW_CORNERS_MIN_MARGIN_PX UINT32_C(4)
/* narrower boxes (and fitted plates) are TOO_SMALL */
#define PFCW_CORNERS_MIN_BOX_W UINT32_C(8)
/* lower boxes (and fitted plates) are TOO_SMALL */
#define PFCW_CORNERS_MIN_BOX_H UINT32_C(3)
/* least plate - surround contrast (corners_level): 12 grey levels */
#define PFCW_CORNERS_MIN_CONTRAST UINT32_C(3072)
/* closing square: odd size near this / 1000 of the box height, at least 3 */
#define PFCW_CORNERS_CLOSING_FRAC_PM UINT32_C(150)
/* coarse two-box length: this / 1000 of the box height, at least 2 */
#define PFCW_CORNERS_BOX_FRAC_PM UINT32_C(200)
/* coarse split: response at least this / 1000 of the contrast ... */
#define PFCW_CORNERS_MIN_BOX_STEP_PM UINT32_C(300)
/* ... and its outer box no brighter than surround + this / 1000 of the contrast */
#define PFCW_CORNERS_SURROUND_FRAC_PM UINT32_C(450)
/* coarse split: a local maximum of at least this / 1000 of the profile's largest response */
#define PFCW_CORNERS_BOX_REL_PM UINT32_C(600)
/* coarse outline: share of the box width (top, bottom) and plate height (sides) scanned */
#define PFCW_CORNERS_COARSE_MIDDLE_PM UINT32_C(600)
/* coarse side start lines: support within max(1 px, this / 1000 of the plate height) */
#define PFCW_CORNERS_COARSE_TOL_PM UINT32_C(100)
/* a coarse top/bottom needs |b| >= 0.5, a side |a| >= 0.5 (within 60 degrees) */
#define PFCW_CORNERS_COARSE_MIN_NORMAL_Q30 UINT32_C(536870912)
/* fine border step: central difference at least this / 1000 of the contrast */
#define PFCW_CORNERS_STEP_ABS_PM UINT32_C(50)
/* ... and at least this / 256 of the strongest one in the band */
#define PFCW_CORNERS_REFINE_REL_Q8 UINT32_C(64)
/* plate level reached two samples on, or up to this many more */
#define PFCW_CORNERS_AHEAD_SLACK UINT32_C(1)
/* centroid over the run of positive differences, at most this many each side of the peak */
#define PFCW_CORNERS_HALF_WINDOW UINT32_C(2)
/* top/bottom: this / 1000 of the side not scanned near each corner */
#define PFCW_CORNERS_SKIP_TB_PM UINT32_C(60)
/* left/right: this / 1000 of the side not scanned near each corner */
#define PFCW_CORNERS_SKIP_LR_PM UINT32_C(150)
/* fine search band: at least this (corners_coord, 2 px) ... */
#define PFCW_CORNERS_BAND_PX_Q16 UINT32_C(131072)
/* ... and at least this / 1000 of the plate height */
#define PFCW_CORNERS_BAND_FRAC_PM UINT32_C(100)
/* trimming keeps residuals <= k x max(sigma, floor), k in Q8 (2.5) */
#define PFCW_CORNERS_TRIM_K_Q8 UINT32_C(640)
/* trim-and-refit rounds of the fine fits */
#define PFCW_CORNERS_TRIM_ITERATIONS UINT32_C(2)
/* trim-and-refit rounds of the coarse fits */
#define PFCW_CORNERS_COARSE_TRIM_ITERATIONS UINT32_C(1)
/* trimming sigma floor (corners_dist, 0.05 px) */
#define PFCW_CORNERS_SIGMA_FLOOR_Q16 UINT32_C(3277)
/* robust sigma = this / 2^16 x median |residual| (1.4826) */
#define PFCW_CORNERS_MAD_SIGMA_Q16 UINT32_C(97164)
/* fewest border points of a top or bottom fit */
#define PFCW_CORNERS_MIN_POINTS_TB UINT32_C(5)
/* fewest border points of a side fit (and of the coarse fits) */
#define PFCW_CORNERS_MIN_POINTS_LR UINT32_C(3)
/* channels tried: the best, then the runner-up if its score is at least half the best's */
#define PFCW_CORNERS_CHANNEL_TRIES UINT32_C(2)
/* cos 8 deg: top and bottom may differ in direction by at most 8 degrees ... */
#define PFCW_CORNERS_COS_CONVERGENCE_TB_Q30 UINT32_C(1063292242)
/* cos 15 deg: ... left and right by 15 */
#define PFCW_CORNERS_COS_CONVERGENCE_LR_Q30 UINT32_C(1037154959)
/* cos 35 deg: top/bottom within 35 degrees of horizontal (|b| >= this) */
#define PFCW_CORNERS_COS_TILT_TB_Q30 UINT32_C(879557810)
/* cos 40 deg: sides within 40 degrees of vertical (|a| >= this) */
#define PFCW_CORNERS_COS_TILT_LR_Q30 UINT32_C(822533958)
/* a side's RMS residual at most this (1 px) ... */
#define PFCW_CORNERS_MAX_RMS_Q16 UINT32_C(65536)
/* ... plus this / 1000 of the plate height */
#define PFCW_CORNERS_MAX_RMS_FRAC_PM UINT32_C(40)
/* mean width / mean height of the quad at least this / 256 ... */
#define PFCW_CORNERS_MIN_ASPECT_Q8 UINT32_C(256)
/* ... and at most this / 256 */
#define PFCW_CORNERS_MAX_ASPECT_Q8 UINT32_C(2048)
/* lines closer to parallel than asin(this / 2^30) = 1e-3 have no intersection */
#define PFCW_CORNERS_MIN_SIN_Q30 UINT32_C(1073742)
/* channel score weight of the colour channels (grey: 1) */
#define PFCW_CORNERS_COLOUR_WEIGHT UINT32_C(2)
/* channel score: plate level against this percentile of the ROI frame */
#define PFCW_CORNERS_SURROUND_PCT UINT32_C(80)
/* FLAT channel: |k| at least this / 1000 ... */
#define PFCW_CORNERS_K_MIN_PM UINT32_C(200)
/* ... and at most this / 1000 */
#define PFCW_CORNERS_K_MAX_PM UINT32_C(5000)
/* FLAT channel: std of the colour channel over the interior at least this (grey levels) */
#define PFCW_CORNERS_MIN_COLOUR_SPREAD UINT32_C(8)
/* FLAT refinement (step 4a): in a FLAT channel of at least this contrast (corners_level, 24 levels) ... */
#define PFCW_CORNERS_FLAT_MIN_CONTRAST UINT32_C(6144)
/* ... and a mix |k| at most this (corners_mix, 3.0) ... */
#define PFCW_CORNERS_FLAT_MAX_MIX_Q24 UINT32_C(50331648)
/* ... searched within this of the lines (corners_coord, 1.5 px), kept per side if it moves the side at most this far ... */
#define PFCW_CORNERS_FLAT_BAND_Q16 UINT32_C(98304)
/* ... and at least this / 1000 of the side's scan lines give inliers ... */
#define PFCW_CORNERS_FLAT_MIN_SHARE_PM UINT32_C(600)
/* ... and its RMS is at most the colour channel's plus this (corners_dist, 0.1 px) */
#define PFCW_CORNERS_FLAT_RMS_SLACK_Q16 UINT32_C(6554)
/* EU band (step 4b, white plates in GREY): a band pixel has |B - (R + G) / 2| at least this ... */
#define PFCW_CORNERS_EUBAND_MIN_COLOUR UINT32_C(25)
/* ... and at least half this percentile of the first three samples outside the side */
#define PFCW_CORNERS_EUBAND_PERCENTILE UINT32_C(90)
/* the run of band pixels is at least this / 1000 of the plate height ... */
#define PFCW_CORNERS_EUBAND_MIN_RUN_PM UINT32_C(120)
/* ... and at most this / 1000 */
#define PFCW_CORNERS_EUBAND_MAX_RUN_PM UINT32_C(600)
/* on at least this / 1000 of the side's scan lines */
#define PFCW_CORNERS_EUBAND_MIN_SHARE_PM UINT32_C(700)
/* the band's outer edge is refined within this many samples */
#define PFCW_CORNERS_EUBAND_HALF UINT32_C(3)
/* trim-and-refit rounds of the band's line */
#define PFCW_CORNERS_EUBAND_TRIM_ITERATIONS UINT32_C(3)
/* quality: straightness 1 / (1 + (rms / (0.3 px + 0.02 h))^2); 0.3 px in corners_dist */
#define PFCW_CORNERS_STRAIGHT_BASE_Q16 UINT32_C(19661)
/* ... and 0.02 of the plate height h */
#define PFCW_CORNERS_STRAIGHT_FRAC_PM UINT32_C(20)
/* CORDIC iterations (table entries) */
#define PFCW_FXTRIG_ITERATIONS UINT32_C(30)
/* pi / 2 in fxtrig_angle, rounded (pi is twice it: round(pi 2^30) is even) */
#define PFCW_FXTRIG_HALF_PI_Q30 UINT32_C(1686629713)
/* atan(2^-0) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_0 UINT32_C(843314857)
/* atan(2^-1) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_1 UINT32_C(497837829)
/* atan(2^-2) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_2 UINT32_C(263043837)
/* atan(2^-3) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_3 UINT32_C(133525159)
/* atan(2^-4) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_4 UINT32_C(67021687)
/* atan(2^-5) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_5 UINT32_C(33543516)
/* atan(2^-6) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_6 UINT32_C(16775851)
/* atan(2^-7) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_7 UINT32_C(8388437)
/* atan(2^-8) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_8 UINT32_C(4194283)
/* atan(2^-9) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_9 UINT32_C(2097149)
/* atan(2^-10) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_10 UINT32_C(1048576)
/* atan(2^-11) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_11 UINT32_C(524288)
/* atan(2^-12) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_12 UINT32_C(262144)
/* atan(2^-13) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_13 UINT32_C(131072)
/* atan(2^-14) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_14 UINT32_C(65536)
/* atan(2^-15) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_15 UINT32_C(32768)
/* atan(2^-16) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_16 UINT32_C(16384)
/* atan(2^-17) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_17 UINT32_C(8192)
/* atan(2^-18) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_18 UINT32_C(4096)
/* atan(2^-19) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_19 UINT32_C(2048)
/* atan(2^-20) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_20 UINT32_C(1024)
/* atan(2^-21) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_21 UINT32_C(512)
/* atan(2^-22) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_22 UINT32_C(256)
/* atan(2^-23) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_23 UINT32_C(128)
/* atan(2^-24) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_24 UINT32_C(64)
/* atan(2^-25) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_25 UINT32_C(32)
/* atan(2^-26) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_26 UINT32_C(16)
/* atan(2^-27) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_27 UINT32_C(8)
/* atan(2^-28) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_28 UINT32_C(4)
/* atan(2^-29) in fxtrig_angle, rounded */
#define PFCW_FXTRIG_ATAN_29 UINT32_C(2)
/* HMI protocol version byte */
#define PFCW_HMI_VERSION UINT32_C(1)
/* largest HMI payload */
#define PFCW_HMI_MAX_PAYLOAD UINT32_C(31)
/* largest HMI wire frame (delimiters included) */
#define PFCW_HMI_MAX_WIRE UINT32_C(76)
/* heartbeats at k x this (frame time) */
#define PFCW_HMI_HEARTBEAT_PERIOD_MS UINT32_C(100)
/* ALERT_STATE repeated this often while level != NONE (golden.hmi.protocol.ALERT_REPEAT_MS: a change lost to a line error arrives with a copy 100 ms later) */
#define PFCW_HMI_ALERT_REPEAT_MS UINT32_C(100)
/* every ALERT_STATE change, FAULT and CONFIG frame goes out this many times back to back, same seq and bytes (the device takes a copy as a retransmission whose ACK was lost): forward redundancy for the ACK + 3 retries of golden/hmi/transport.py the stream cannot do (it reads no ACKs); a 25-byte frame is lost with p ~ 0.18 at 1e-3 bit errors, all 4 copies with p ~ 1.1e-3; 4 x 25 B take 8.7 ms at 115200 baud */
#define PFCW_HMI_ALERT_COPIES UINT32_C(4)
/* device: no byte at all for this long -> link lost (a disconnect); longer than the DSP's longest normal gap between bytes (the 100 ms heartbeat period) with margin for the device's tick and the frame-time granularity; the disconnect is shown within 150 ms + one tick of the last byte, inside issue 8's 200 ms. Bytes that arrive but never form a valid frame: golden.hmi.protocol.LINK_TIMEOUT_MS */
#define PFCW_HMI_LINE_SILENCE_MS UINT32_C(150)
/* HMI output buffer, drained by the caller after every call */
#define PFCW_HMI_OUT_BYTES UINT32_C(2048)
/* CONFIG sent at start: volume */
#define PFCW_HMI_CONFIG_VOLUME_PCT UINT32_C(80)
/* CONFIG sent at start: brightness */
#define PFCW_HMI_CONFIG_BRIGHTNESS_PCT UINT32_C(100)
/* CONFIG sent at start: flags (VOICE_ENABLED) */
#define PFCW_HMI_CONFIG_FLAGS UINT32_C(1)
/* alarm profile paper (voice + flashing) */
#define PFCW_HMI_PROFILE_PAPER UINT32_C(0)
/* alarm profile fmvss127 (steady symbol + pulsed tone) */
#define PFCW_HMI_PROFILE_FMVSS127 UINT32_C(1)
/* golden.warn.Reason.NO_FRAMES -> FAULT code 1 NO_CAMERA_FRAMES */
#define PFCW_HMI_REASON_NO_FRAMES UINT32_C(16)
/* golden.warn.Reason.FROZEN_FRAMES -> FAULT code 2 */
#define PFCW_HMI_REASON_FROZEN_FRAMES UINT32_C(17)
/* golden.warn.Reason.IMPLAUSIBLE -> FAULT code 3 */
#define PFCW_HMI_REASON_IMPLAUSIBLE UINT32_C(18)
/* app fault (not a warn stage reason): FPGA -> DSP link frames rejected in APP_FAULT_FRAMES frames in a row -> FAULT code 4 LINK_ERROR */
#define PFCW_HMI_REASON_LINK_ERROR UINT32_C(19)
/* app fault: APP_FAULT_FRAMES black frames in a row -> FAULT code 5 CAMERA_BLOCKED */
#define PFCW_HMI_REASON_CAMERA_BLOCKED UINT32_C(20)
/* app fault: APP_FAULT_FRAMES aborted frames (malformed video lines) in a row -> FAULT code 7 VIDEO_ERROR */
#define PFCW_HMI_REASON_VIDEO_ERROR UINT32_C(21)
/* FAULT code */
#define PFCW_HMI_FAULT_NO_CAMERA_FRAMES UINT32_C(1)
/* FAULT code */
#define PFCW_HMI_FAULT_FROZEN_FRAMES UINT32_C(2)
/* FAULT code */
#define PFCW_HMI_FAULT_IMPLAUSIBLE UINT32_C(3)
/* FAULT code */
#define PFCW_HMI_FAULT_LINK_ERROR UINT32_C(4)
/* FAULT code */
#define PFCW_HMI_FAULT_CAMERA_BLOCKED UINT32_C(5)
/* FAULT code */
#define PFCW_HMI_FAULT_VIDEO_ERROR UINT32_C(7)
/* keep distance, AMBER_FLASH, no tone */
#define PFCW_HMI_ALARM_PAPER_PRELIMINARY UINT32_C(770)
/* brake, RED_FLASH, no tone */
#define PFCW_HMI_ALARM_PAPER_COLLISION UINT32_C(1027)
/* keep distance, AMBER_STEADY, no tone */
#define PFCW_HMI_ALARM_FMVSS127_PRELIMINARY UINT32_C(514)
/* no voice, RED_STEADY, FCW_PULSED */
#define PFCW_HMI_ALARM_FMVSS127_COLLISION UINT32_C(65792)
/* link protocol version (2: TICK, FRAME_END with the video status) */
#define PFCW_LINK_VERSION UINT32_C(2)
/* CRC-32 (zlib) after the payload, low byte first, over header and payload */
#define PFCW_LINK_CRC_BYTES UINT32_C(4)
/* largest ROI (w x h) the link buffer takes (below CORNERS_MAX_ROI_PIXELS: RAM beside the corners work area); the sender must not exceed it */
#define PFCW_LINK_ROI_MAX_PIXELS UINT32_C(8192)
/* largest payload: an ROI of LINK_ROI_MAX_PIXELS (a full RECORDS stream is 9260) */
#define PFCW_LINK_MAX_PAYLOAD UINT32_C(24592)
/* ROIs the DSP takes per frame; more are dropped and counted */
#define PFCW_LINK_MAX_ROIS UINT32_C(8)
/* STOP carries the bytes 'STOP' so that no corrupted frame ends a run */
#define PFCW_LINK_STOP_MAGIC UINT32_C(1347376211)
/* plate types in the table */
#define PFCW_PLATES_COUNT UINT32_C(8)
/* cn-blue: width, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_BLUE_WIDTH_Q24 UINT32_C(7381975)
/* cn-blue: height, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_BLUE_HEIGHT_Q24 UINT32_C(2348810)
/* cn-blue: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_CN_BLUE_LOG_ASPECT_Q24 UINT32_C(19212132)
/* cn-blue: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_BLUE_TOLERANCE_Q24 UINT32_C(0)
/* cn-blue: background R */
#define PFCW_PLATES_CN_BLUE_BG_R UINT32_C(10)
/* cn-blue: background G */
#define PFCW_PLATES_CN_BLUE_BG_G UINT32_C(60)
/* cn-blue: background B */
#define PFCW_PLATES_CN_BLUE_BG_B UINT32_C(180)
/* cn-blue: character R */
#define PFCW_PLATES_CN_BLUE_CHAR_R UINT32_C(245)
/* cn-blue: character G */
#define PFCW_PLATES_CN_BLUE_CHAR_G UINT32_C(245)
/* cn-blue: character B */
#define PFCW_PLATES_CN_BLUE_CHAR_B UINT32_C(245)
/* cn-blue: background class (blue, classify_pixel) */
#define PFCW_PLATES_CN_BLUE_COLOUR UINT32_C(1)
/* cn-blue: region (cn, plates_region) */
#define PFCW_PLATES_CN_BLUE_REGION UINT32_C(1)
/* cn-blue: character rows */
#define PFCW_PLATES_CN_BLUE_ROWS UINT32_C(1)
/* cn-blue: characters */
#define PFCW_PLATES_CN_BLUE_CHARACTERS UINT32_C(7)
/* cn-green: width, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_GREEN_WIDTH_Q24 UINT32_C(8053064)
/* cn-green: height, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_GREEN_HEIGHT_Q24 UINT32_C(2348810)
/* cn-green: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_CN_GREEN_LOG_ASPECT_Q24 UINT32_C(20671941)
/* cn-green: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_GREEN_TOLERANCE_Q24 UINT32_C(0)
/* cn-green: background R */
#define PFCW_PLATES_CN_GREEN_BG_R UINT32_C(80)
/* cn-green: background G */
#define PFCW_PLATES_CN_GREEN_BG_G UINT32_C(200)
/* cn-green: background B */
#define PFCW_PLATES_CN_GREEN_BG_B UINT32_C(120)
/* cn-green: character R */
#define PFCW_PLATES_CN_GREEN_CHAR_R UINT32_C(20)
/* cn-green: character G */
#define PFCW_PLATES_CN_GREEN_CHAR_G UINT32_C(20)
/* cn-green: character B */
#define PFCW_PLATES_CN_GREEN_CHAR_B UINT32_C(20)
/* cn-green: background class (green, classify_pixel) */
#define PFCW_PLATES_CN_GREEN_COLOUR UINT32_C(3)
/* cn-green: region (cn, plates_region) */
#define PFCW_PLATES_CN_GREEN_REGION UINT32_C(1)
/* cn-green: character rows */
#define PFCW_PLATES_CN_GREEN_ROWS UINT32_C(1)
/* cn-green: characters */
#define PFCW_PLATES_CN_GREEN_CHARACTERS UINT32_C(8)
/* cn-yellow: width, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_WIDTH_Q24 UINT32_C(7381975)
/* cn-yellow: height, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_HEIGHT_Q24 UINT32_C(2348810)
/* cn-yellow: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_CN_YELLOW_LOG_ASPECT_Q24 UINT32_C(19212132)
/* cn-yellow: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_TOLERANCE_Q24 UINT32_C(0)
/* cn-yellow: background R */
#define PFCW_PLATES_CN_YELLOW_BG_R UINT32_C(235)
/* cn-yellow: background G */
#define PFCW_PLATES_CN_YELLOW_BG_G UINT32_C(190)
/* cn-yellow: background B */
#define PFCW_PLATES_CN_YELLOW_BG_B UINT32_C(20)
/* cn-yellow: character R */
#define PFCW_PLATES_CN_YELLOW_CHAR_R UINT32_C(20)
/* cn-yellow: character G */
#define PFCW_PLATES_CN_YELLOW_CHAR_G UINT32_C(20)
/* cn-yellow: character B */
#define PFCW_PLATES_CN_YELLOW_CHAR_B UINT32_C(20)
/* cn-yellow: background class (yellow, classify_pixel) */
#define PFCW_PLATES_CN_YELLOW_COLOUR UINT32_C(2)
/* cn-yellow: region (cn, plates_region) */
#define PFCW_PLATES_CN_YELLOW_REGION UINT32_C(1)
/* cn-yellow: character rows */
#define PFCW_PLATES_CN_YELLOW_ROWS UINT32_C(1)
/* cn-yellow: characters */
#define PFCW_PLATES_CN_YELLOW_CHARACTERS UINT32_C(7)
/* cn-yellow-2row: width, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_2ROW_WIDTH_Q24 UINT32_C(7381975)
/* cn-yellow-2row: height, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_2ROW_HEIGHT_Q24 UINT32_C(3690988)
/* cn-yellow-2row: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_CN_YELLOW_2ROW_LOG_ASPECT_Q24 UINT32_C(11629080)
/* cn-yellow-2row: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_CN_YELLOW_2ROW_TOLERANCE_Q24 UINT32_C(0)
/* cn-yellow-2row: background R */
#define PFCW_PLATES_CN_YELLOW_2ROW_BG_R UINT32_C(235)
/* cn-yellow-2row: background G */
#define PFCW_PLATES_CN_YELLOW_2ROW_BG_G UINT32_C(190)
/* cn-yellow-2row: background B */
#define PFCW_PLATES_CN_YELLOW_2ROW_BG_B UINT32_C(20)
/* cn-yellow-2row: character R */
#define PFCW_PLATES_CN_YELLOW_2ROW_CHAR_R UINT32_C(20)
/* cn-yellow-2row: character G */
#define PFCW_PLATES_CN_YELLOW_2ROW_CHAR_G UINT32_C(20)
/* cn-yellow-2row: character B */
#define PFCW_PLATES_CN_YELLOW_2ROW_CHAR_B UINT32_C(20)
/* cn-yellow-2row: background class (yellow, classify_pixel) */
#define PFCW_PLATES_CN_YELLOW_2ROW_COLOUR UINT32_C(2)
/* cn-yellow-2row: region (cn, plates_region) */
#define PFCW_PLATES_CN_YELLOW_2ROW_REGION UINT32_C(1)
/* cn-yellow-2row: character rows */
#define PFCW_PLATES_CN_YELLOW_2ROW_ROWS UINT32_C(2)
/* cn-yellow-2row: characters */
#define PFCW_PLATES_CN_YELLOW_2ROW_CHARACTERS UINT32_C(7)
/* eu: width, pose_plate (Q24 m) */
#define PFCW_PLATES_EU_WIDTH_Q24 UINT32_C(8724152)
/* eu: height, pose_plate (Q24 m) */
#define PFCW_PLATES_EU_HEIGHT_Q24 UINT32_C(1845494)
/* eu: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_EU_LOG_ASPECT_Q24 UINT32_C(26060862)
/* eu: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_EU_TOLERANCE_Q24 UINT32_C(0)
/* eu: background R */
#define PFCW_PLATES_EU_BG_R UINT32_C(245)
/* eu: background G */
#define PFCW_PLATES_EU_BG_G UINT32_C(245)
/* eu: background B */
#define PFCW_PLATES_EU_BG_B UINT32_C(245)
/* eu: character R */
#define PFCW_PLATES_EU_CHAR_R UINT32_C(20)
/* eu: character G */
#define PFCW_PLATES_EU_CHAR_G UINT32_C(20)
/* eu: character B */
#define PFCW_PLATES_EU_CHAR_B UINT32_C(20)
/* eu: background class (white, classify_pixel) */
#define PFCW_PLATES_EU_COLOUR UINT32_C(4)
/* eu: region (eu, plates_region) */
#define PFCW_PLATES_EU_REGION UINT32_C(2)
/* eu: character rows */
#define PFCW_PLATES_EU_ROWS UINT32_C(1)
/* eu: characters */
#define PFCW_PLATES_EU_CHARACTERS UINT32_C(7)
/* jp: width, pose_plate (Q24 m) */
#define PFCW_PLATES_JP_WIDTH_Q24 UINT32_C(5536481)
/* jp: height, pose_plate (Q24 m) */
#define PFCW_PLATES_JP_HEIGHT_Q24 UINT32_C(2768241)
/* jp: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_JP_LOG_ASPECT_Q24 UINT32_C(11629080)
/* jp: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_JP_TOLERANCE_Q24 UINT32_C(0)
/* jp: background R */
#define PFCW_PLATES_JP_BG_R UINT32_C(245)
/* jp: background G */
#define PFCW_PLATES_JP_BG_G UINT32_C(245)
/* jp: background B */
#define PFCW_PLATES_JP_BG_B UINT32_C(245)
/* jp: character R */
#define PFCW_PLATES_JP_CHAR_R UINT32_C(20)
/* jp: character G */
#define PFCW_PLATES_JP_CHAR_G UINT32_C(80)
/* jp: character B */
#define PFCW_PLATES_JP_CHAR_B UINT32_C(40)
/* jp: background class (white, classify_pixel) */
#define PFCW_PLATES_JP_COLOUR UINT32_C(4)
/* jp: region (jp, plates_region) */
#define PFCW_PLATES_JP_REGION UINT32_C(3)
/* jp: character rows */
#define PFCW_PLATES_JP_ROWS UINT32_C(2)
/* jp: characters */
#define PFCW_PLATES_JP_CHARACTERS UINT32_C(7)
/* nhtsa: width, pose_plate (Q24 m) */
#define PFCW_PLATES_NHTSA_WIDTH_Q24 UINT32_C(5033165)
/* nhtsa: height, pose_plate (Q24 m) */
#define PFCW_PLATES_NHTSA_HEIGHT_Q24 UINT32_C(2516582)
/* nhtsa: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_NHTSA_LOG_ASPECT_Q24 UINT32_C(11629080)
/* nhtsa: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_NHTSA_TOLERANCE_Q24 UINT32_C(251658)
/* nhtsa: background R */
#define PFCW_PLATES_NHTSA_BG_R UINT32_C(245)
/* nhtsa: background G */
#define PFCW_PLATES_NHTSA_BG_G UINT32_C(245)
/* nhtsa: background B */
#define PFCW_PLATES_NHTSA_BG_B UINT32_C(245)
/* nhtsa: character R */
#define PFCW_PLATES_NHTSA_CHAR_R UINT32_C(20)
/* nhtsa: character G */
#define PFCW_PLATES_NHTSA_CHAR_G UINT32_C(20)
/* nhtsa: character B */
#define PFCW_PLATES_NHTSA_CHAR_B UINT32_C(20)
/* nhtsa: background class (white, classify_pixel) */
#define PFCW_PLATES_NHTSA_COLOUR UINT32_C(4)
/* nhtsa: region (test, plates_region) */
#define PFCW_PLATES_NHTSA_REGION UINT32_C(4)
/* nhtsa: character rows */
#define PFCW_PLATES_NHTSA_ROWS UINT32_C(1)
/* nhtsa: characters */
#define PFCW_PLATES_NHTSA_CHARACTERS UINT32_C(7)
/* us: width, pose_plate (Q24 m) */
#define PFCW_PLATES_US_WIDTH_Q24 UINT32_C(5117051)
/* us: height, pose_plate (Q24 m) */
#define PFCW_PLATES_US_HEIGHT_Q24 UINT32_C(2550137)
/* us: ln(width / height) of the float sizes, classify_log (Q24; equal aspects stay equal) */
#define PFCW_PLATES_US_LOG_ASPECT_Q24 UINT32_C(11684178)
/* us: size tolerance, pose_plate (Q24 m) */
#define PFCW_PLATES_US_TOLERANCE_Q24 UINT32_C(0)
/* us: background R */
#define PFCW_PLATES_US_BG_R UINT32_C(245)
/* us: background G */
#define PFCW_PLATES_US_BG_G UINT32_C(245)
/* us: background B */
#define PFCW_PLATES_US_BG_B UINT32_C(245)
/* us: character R */
#define PFCW_PLATES_US_CHAR_R UINT32_C(30)
/* us: character G */
#define PFCW_PLATES_US_CHAR_G UINT32_C(40)
/* us: character B */
#define PFCW_PLATES_US_CHAR_B UINT32_C(120)
/* us: background class (white, classify_pixel) */
#define PFCW_PLATES_US_COLOUR UINT32_C(4)
/* us: region (us, plates_region) */
#define PFCW_PLATES_US_REGION UINT32_C(5)
/* us: character rows */
#define PFCW_PLATES_US_ROWS UINT32_C(1)
/* us: characters */
#define PFCW_PLATES_US_CHARACTERS UINT32_C(7)
/* largest |u|, |v| of a corner in pixels: keeps the exact quad tests inside int64 and 128-bit products */
#define PFCW_POSE_MAX_ABS_PX UINT32_C(4096)
/* largest fx, fy in pixels: keeps the reprojection residuals' products inside int64 */
#define PFCW_POSE_MAX_FOCAL_PX UINT32_C(16384)
/* largest |x|, |y| of a normalised ray (45 deg off axis): every IPPE product stays inside int64 */
#define PFCW_POSE_MAX_RAY UINT32_C(1)
/* largest plate width or height in metres */
#define PFCW_POSE_MAX_PLATE_M UINT32_C(2)
/* COLLINEAR_SIN of golden/pose/validate.py is 10^-6: the test is cross^2 * 10^12 <= |b - a|^2 |c - a|^2, exact */
#define PFCW_POSE_COLLINEAR_SIN_POW10 UINT32_C(6)
/* EDGE_ON_SIN^2 of golden/pose/validate.py (sin^2 3 deg) in Q32, rounded */
#define PFCW_POSE_EDGE_ON_SIN2_Q32 UINT32_C(11764140)
/* fractional bits of pose_edge_on_sin2_q32 */
#define PFCW_POSE_EDGE_ON_Q UINT32_C(32)
/* RankParams.min_w: narrower clipped boxes are TOO_SMALL */
#define PFCW_RANK_MIN_W UINT32_C(8)
/* RankParams.min_h */
#define PFCW_RANK_MIN_H UINT32_C(4)
/* RankParams.small_w: narrower boxes take their character evidence from strokes */
#define PFCW_RANK_SMALL_W UINT32_C(44)
/* RankParams.oversize[0]: a box this many times wider than its character row ... */
#define PFCW_RANK_OVERSIZE_W_PM UINT32_C(1600)
/* ... or this many times taller is also fitted around the row */
#define PFCW_RANK_OVERSIZE_H_PM UINT32_C(3000)
/* RankParams.band_grow[0]: the row grown by ceil(this / 1000 of its width) ... */
#define PFCW_RANK_BAND_GROW_X_PM UINT32_C(100)
/* ... and ceil(this / 1000 of its height) */
#define PFCW_RANK_BAND_GROW_Y_PM UINT32_C(300)
/* RankParams.row_trust_height_px */
#define PFCW_RANK_ROW_TRUST_HEIGHT_PX UINT32_C(10)
/* RankParams.w_char, per mille (the weights' sum is the divisor of the total) */
#define PFCW_RANK_W_CHAR_PM UINT32_C(350)
/* RankParams.w_border, per mille */
#define PFCW_RANK_W_BORDER_PM UINT32_C(200)
/* RankParams.w_colour, per mille */
#define PFCW_RANK_W_COLOUR_PM UINT32_C(150)
/* RankParams.w_transitions, per mille */
#define PFCW_RANK_W_TRANSITIONS_PM UINT32_C(100)
/* RankParams.w_aspect, per mille */
#define PFCW_RANK_W_ASPECT_PM UINT32_C(100)
/* RankParams.w_fill, per mille */
#define PFCW_RANK_W_FILL_PM UINT32_C(100)
/* RankParams.aspect_range[0], per mille: box w / h of plates ... */
#define PFCW_RANK_ASPECT_LO_PM UINT32_C(1500)
/* ... aspect_range[1], per mille */
#define PFCW_RANK_ASPECT_HI_PM UINT32_C(6500)
/* rank._range_evidence spread (log distance), per mille */
#define PFCW_RANK_ASPECT_SPREAD_PM UINT32_C(350)
/* RankParams.chars_range: row members that count as full evidence ... */
#define PFCW_RANK_CHARS_LO UINT32_C(4)
/* ... up to this many */
#define PFCW_RANK_CHARS_HI UINT32_C(12)
/* rank._chars_evidence: each member missing or extra costs this per mille */
#define PFCW_RANK_CHARS_MISS_PM UINT32_C(400)
/* RankParams.transitions_none (per mille of a transition per row) */
#define PFCW_RANK_TRANSITIONS_NONE_PM UINT32_C(3000)
/* RankParams.transitions_full (per mille) */
#define PFCW_RANK_TRANSITIONS_FULL_PM UINT32_C(12000)
/* RankParams.small_strokes[0] (per mille of a turn per row) */
#define PFCW_RANK_SMALL_STROKES_NONE_PM UINT32_C(2000)
/* RankParams.small_strokes[1] */
#define PFCW_RANK_SMALL_STROKES_FULL_PM UINT32_C(6000)
/* RankParams.small_strokes_unfitted[0] */
#define PFCW_RANK_UNFITTED_STROKES_NONE_PM UINT32_C(4000)
/* RankParams.small_strokes_unfitted[1] */
#define PFCW_RANK_UNFITTED_STROKES_FULL_PM UINT32_C(10000)
/* colour term: plate-coloured share that is no evidence ... */
#define PFCW_RANK_COLOUR_NONE_PM UINT32_C(100)
/* ... and full evidence */
#define PFCW_RANK_COLOUR_FULL_PM UINT32_C(500)
/* fill term: component pixels over box area that is no evidence ... */
#define PFCW_RANK_FILL_NONE_PM UINT32_C(150)
/* ... and full evidence */
#define PFCW_RANK_FILL_FULL_PM UINT32_C(500)
/* RankParams.min_char: the plate decision, char_row evidence at least this */
#define PFCW_RANK_MIN_CHAR_PM UINT32_C(500)
/* rank_candidates min_score */
#define PFCW_RANK_MIN_SCORE_PM UINT32_C(350)
/* rank_candidates rel_threshold (of the best total) */
#define PFCW_RANK_REL_THRESHOLD_PM UINT32_C(500)
/* golden.detect.SAME_PLATE_IOU: a lower-ranked winner whose box overlaps a kept one this much (IoU) is a second record of it */
#define PFCW_RANK_SAME_PLATE_IOU_PM UINT32_C(500)
/* golden.detect.dsp_side ranks up to this many times max_plates before the overlap merge */
#define PFCW_RANK_RANK_FACTOR UINT32_C(4)
/* colour.DARK_MAX */
#define PFCW_RANK_DARK_MAX UINT32_C(60)
/* colour.WHITE_MIN */
#define PFCW_RANK_WHITE_MIN UINT32_C(100)
/* colour.WHITE_CHROMA */
#define PFCW_RANK_WHITE_CHROMA UINT32_C(30)
/* colour.WHITE_REL, per mille */
#define PFCW_RANK_WHITE_REL_PM UINT32_C(200)
/* colour.HUE_BANDS yellow [lo, hi) degrees */
#define PFCW_RANK_YELLOW_LO_DEG UINT32_C(30)
/* see RANK_YELLOW_LO_DEG */
#define PFCW_RANK_YELLOW_HI_DEG UINT32_C(72)
/* colour.HUE_BANDS green */
#define PFCW_RANK_GREEN_LO_DEG UINT32_C(72)
/* see RANK_GREEN_LO_DEG */
#define PFCW_RANK_GREEN_HI_DEG UINT32_C(175)
/* colour.HUE_BANDS blue */
#define PFCW_RANK_BLUE_LO_DEG UINT32_C(190)
/* see RANK_BLUE_LO_DEG */
#define PFCW_RANK_BLUE_HI_DEG UINT32_C(265)
/* ln 2 in rank_log (Q30), rounded */
#define PFCW_RANK_LN2_Q30 UINT32_C(744261118)
/* Taylor terms of exp(-r), 0 <= r < ln 2 (error below 2^-30) */
#define PFCW_RANK_EXP_TERMS UINT32_C(12)
/* widest character-search image (pixels, after the block means of tall boxes) */
#define PFCW_RANK_MAX_ROI_W UINT32_C(1024)
/* largest character-search image (uint8 plane in the work area): LINK_ROI_MAX_PIXELS, the largest ROI the link carries (the vector suite's photo candidates need up to 45570, a 294 x 155 one: TOO_LARGE here) */
#define PFCW_RANK_MAX_SEARCH_PIXELS UINT32_C(8192)
/* provisional labels per binary image (a new label at each pixel whose four earlier neighbours are background); stats are kept per provisional label; the vector suite needs up to 257 */
#define PFCW_RANK_MAX_LABELS UINT32_C(512)
/* charrow.N_LEVELS: thresholds evenly spaced between the box's 2nd and 98th grey percentiles */
#define PFCW_RANK_N_LEVELS UINT32_C(6)
/* lower percentile of the threshold spread */
#define PFCW_RANK_LEVEL_LO_PCT UINT32_C(2)
/* upper percentile of the threshold spread */
#define PFCW_RANK_LEVEL_HI_PCT UINT32_C(98)
/* charrow.MIN_HEIGHT_PX */
#define PFCW_RANK_MIN_HEIGHT_PX UINT32_C(5)
/* charrow.MIN_HEIGHT = num / den of the box height (0.2) */
#define PFCW_RANK_MIN_HEIGHT_NUM UINT32_C(1)
/* see RANK_MIN_HEIGHT_NUM */
#define PFCW_RANK_MIN_HEIGHT_DEN UINT32_C(5)
/* charrow.MAX_HEIGHT = num / den (1.3) */
#define PFCW_RANK_MAX_HEIGHT_NUM UINT32_C(13)
/* see RANK_MAX_HEIGHT_NUM */
#define PFCW_RANK_MAX_HEIGHT_DEN UINT32_C(10)
/* charrow.CENTRE_SLACK = num / den box heights (0.25) */
#define PFCW_RANK_CENTRE_SLACK_NUM UINT32_C(1)
/* see RANK_CENTRE_SLACK_NUM */
#define PFCW_RANK_CENTRE_SLACK_DEN UINT32_C(4)
/* charrow.MIN_WIDTH = num / den of the blob height (0.08) */
#define PFCW_RANK_MIN_WIDTH_NUM UINT32_C(2)
/* see RANK_MIN_WIDTH_NUM */
#define PFCW_RANK_MIN_WIDTH_DEN UINT32_C(25)
/* charrow.MAX_WIDTH = num / den (1.2) */
#define PFCW_RANK_MAX_WIDTH_NUM UINT32_C(6)
/* see RANK_MAX_WIDTH_NUM */
#define PFCW_RANK_MAX_WIDTH_DEN UINT32_C(5)
/* charrow.MIN_FILL = num / den of the blob's bounding box (0.12) */
#define PFCW_RANK_MIN_FILL_NUM UINT32_C(3)
/* see RANK_MIN_FILL_NUM */
#define PFCW_RANK_MIN_FILL_DEN UINT32_C(25)
/* charrow.HEIGHT_RATIO = num / den (1.33) */
#define PFCW_RANK_HEIGHT_RATIO_NUM UINT32_C(133)
/* see RANK_HEIGHT_RATIO_NUM */
#define PFCW_RANK_HEIGHT_RATIO_DEN UINT32_C(100)
/* charrow.PITCH_MIN = num / den character heights (0.4) */
#define PFCW_RANK_PITCH_MIN_NUM UINT32_C(2)
/* see RANK_PITCH_MIN_NUM */
#define PFCW_RANK_PITCH_MIN_DEN UINT32_C(5)
/* charrow.PITCH_MAX = num / den (1.6) */
#define PFCW_RANK_PITCH_MAX_NUM UINT32_C(8)
/* see RANK_PITCH_MAX_NUM */
#define PFCW_RANK_PITCH_MAX_DEN UINT32_C(5)
/* charrow.STEP_DY = num / den character heights (0.4) */
#define PFCW_RANK_STEP_DY_NUM UINT32_C(2)
/* see RANK_STEP_DY_NUM */
#define PFCW_RANK_STEP_DY_DEN UINT32_C(5)
/* charrow.MIN_MEDIAN_WIDTH = num / den (0.3) */
#define PFCW_RANK_MIN_MEDIAN_WIDTH_NUM UINT32_C(3)
/* see RANK_MIN_MEDIAN_WIDTH_NUM */
#define PFCW_RANK_MIN_MEDIAN_WIDTH_DEN UINT32_C(10)
/* charrow.MAX_BLOBS: character-like blobs kept per binary image (the largest) */
#define PFCW_RANK_MAX_BLOBS UINT32_C(64)
/* charrow.MIDDLE = num / den of the box height gives the transitions (0.5) */
#define PFCW_RANK_MIDDLE_NUM UINT32_C(1)
/* see RANK_MIDDLE_NUM */
#define PFCW_RANK_MIDDLE_DEN UINT32_C(2)
/* charrow.MIN_TRANSITIONS: fewer per middle row in every third of the box, no search */
#define PFCW_RANK_MIN_TRANSITIONS UINT32_C(3)
/* band_transitions: the Otsu classes' means differ by at least this (grey levels) */
#define PFCW_RANK_MIN_CONTRAST UINT32_C(20)
/* charrow.STROKE_REL = num / den of the 10..90 percentile spread (0.25) */
#define PFCW_RANK_STROKE_REL_NUM UINT32_C(1)
/* see RANK_STROKE_REL_NUM */
#define PFCW_RANK_STROKE_REL_DEN UINT32_C(4)
/* charrow.STROKE_MIN_LEVELS (grey levels) */
#define PFCW_RANK_STROKE_MIN_LEVELS UINT32_C(12)
/* stroke_extrema: lower percentile of the spread */
#define PFCW_RANK_STROKE_LO_PCT UINT32_C(10)
/* stroke_extrema: upper percentile of the spread */
#define PFCW_RANK_STROKE_HI_PCT UINT32_C(90)
/* charrow.MAX_SEARCH_HEIGHT: taller boxes are searched at 1 / (height // this) resolution */
#define PFCW_RANK_MAX_SEARCH_HEIGHT UINT32_C(40)
/* live tracks at most */
#define PFCW_TRACK_MAX_TRACKS UINT32_C(8)
/* plate measurements per frame at most */
#define PFCW_TRACK_MAX_MEASUREMENTS UINT32_C(8)
/* pi in track_angle (round(pi 2^24)), for folding yaws */
#define PFCW_TRACK_PI_Q24 UINT32_C(52707179)
/* longer frame intervals are clamped to this (flagged) */
#define PFCW_TRACK_DT_MAX_US UINT32_C(1000000)
/* a predicted plate nearer the camera than this (um, golden: 0.1 m) is outside the view */
#define PFCW_TRACK_MIN_DEPTH_UM UINT32_C(100000)
/* ttc_time placeholder of an infinite / not valid TTC or sigma (the status says which) */
#define PFCW_TTC_TIME_INF UINT32_C(2147483647)
/* ttc_rate: rates, accelerations and sigmas are clamped to +-this (64 1/s), so every product fits int64 */
#define PFCW_TTC_RATE_LIMIT UINT32_C(1073741824)
/* track_var: the range TTC clamps its variance inputs to this (2^10 m^2) */
#define PFCW_TTC_VAR_LIMIT UINT32_C(67108864)
/* largest max_ttc_s accepted (s) */
#define PFCW_TTC_MAX_TTC_LIMIT_S UINT32_C(64)
/* ranges at or below this (um) give bad_input for the scale and enhanced TTC (golden.ttc: 0.1 m) */
#define PFCW_TTC_MIN_RANGE_UM UINT32_C(100000)
/* rules per warning level */
#define PFCW_WARN_MAX_RULES UINT32_C(4)
/* metrics 1..8 (warn_reason values) */
#define PFCW_WARN_NUM_METRICS UINT32_C(8)
/* warn_metric: +-this stands for +-inf (a metric beyond it is clamped there) */
#define PFCW_WARN_METRIC_INF UINT32_C(2147483647)
/* warn_speed: speeds (own, lead, closing) are clamped to +-this (256 m/s) */
#define PFCW_WARN_SPEED_LIMIT UINT32_C(16777216)
/* track_pos: ranges in the warning models are clamped to this (4096 m) */
#define PFCW_WARN_RANGE_LIMIT UINT32_C(268435456)
/* warn_accel: accelerations (own, relative) are clamped to +-this (256 m/s^2) */
#define PFCW_WARN_ACCEL_LIMIT UINT32_C(16777216)
/* warn_param: the largest parameter value accepted (256 in SI units) */
#define PFCW_WARN_PARAM_LIMIT UINT32_C(16777216)
/* warn_param: the smallest deceleration (and g) accepted (1/16 m/s^2), which bounds every quotient */
#define PFCW_WARN_DIVISOR_MIN UINT32_C(4096)
/* the range-jump test clamps the time since the last frame to 2^this us (19 h) */
#define PFCW_WARN_DT_LIMIT_BITS UINT32_C(36)
/* track_accel: a required deceleration at or beyond 2^this (2^24 m/s^2) is infinite */
#define PFCW_WARN_DECEL_INF_BITS UINT32_C(40)
/* frozen and implausible frame counters stop at this */
#define PFCW_WARN_COUNT_LIMIT UINT32_C(1073741824)
/* message classify_result: pfcw_classify_result_t: every field int32, in this order (the tests compare it byte for byte with the twin) */
#define PFCW_MSG_CLASSIFY_RESULT_BYTES UINT32_C(48)
/* classify_result status (s32): classify_status */
#define PFCW_MSG_CLASSIFY_RESULT_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_CLASSIFY_RESULT_STATUS_SIZE UINT32_C(4)
/* classify_result plate (s32): plates_key of the winner (0 unless ok) */
#define PFCW_MSG_CLASSIFY_RESULT_PLATE_OFFSET UINT32_C(4)
#define PFCW_MSG_CLASSIFY_RESULT_PLATE_SIZE UINT32_C(4)
/* classify_result confidence (s32): classify_conf: min(1, share / 0.5) x posterior x sqrt(aspect likelihood) (0 unless ok) */
#define PFCW_MSG_CLASSIFY_RESULT_CONFIDENCE_OFFSET UINT32_C(8)
#define PFCW_MSG_CLASSIFY_RESULT_CONFIDENCE_SIZE UINT32_C(4)
/* classify_result samples (s32): grid points inside the ROI */
#define PFCW_MSG_CLASSIFY_RESULT_SAMPLES_OFFSET UINT32_C(12)
#define PFCW_MSG_CLASSIFY_RESULT_SAMPLES_SIZE UINT32_C(4)
/* classify_result background (s32): classify_pixel of the background vote's winner */
#define PFCW_MSG_CLASSIFY_RESULT_BACKGROUND_OFFSET UINT32_C(16)
#define PFCW_MSG_CLASSIFY_RESULT_BACKGROUND_SIZE UINT32_C(4)
/* classify_result bg_count (s32): samples of that class */
#define PFCW_MSG_CLASSIFY_RESULT_BG_COUNT_OFFSET UINT32_C(20)
#define PFCW_MSG_CLASSIFY_RESULT_BG_COUNT_SIZE UINT32_C(4)
/* classify_result character (s32): classify_pixel of the character class (the largest other clear class) */
#define PFCW_MSG_CLASSIFY_RESULT_CHARACTER_OFFSET UINT32_C(24)
#define PFCW_MSG_CLASSIFY_RESULT_CHARACTER_SIZE UINT32_C(4)
/* classify_result char_count (s32): samples of that class (0: no character colour, its likelihood is 1) */
#define PFCW_MSG_CLASSIFY_RESULT_CHAR_COUNT_OFFSET UINT32_C(28)
#define PFCW_MSG_CLASSIFY_RESULT_CHAR_COUNT_SIZE UINT32_C(4)
/* classify_result log_aspect (s32): classify_log: ln of the measured aspect (width / height) */
#define PFCW_MSG_CLASSIFY_RESULT_LOG_ASPECT_OFFSET UINT32_C(32)
#define PFCW_MSG_CLASSIFY_RESULT_LOG_ASPECT_SIZE UINT32_C(4)
/* classify_result candidates (s32): plate types scored */
#define PFCW_MSG_CLASSIFY_RESULT_CANDIDATES_OFFSET UINT32_C(36)
#define PFCW_MSG_CLASSIFY_RESULT_CANDIDATES_SIZE UINT32_C(4)
/* classify_result posterior (s32): classify_conf: the winner's share of the scores */
#define PFCW_MSG_CLASSIFY_RESULT_POSTERIOR_OFFSET UINT32_C(40)
#define PFCW_MSG_CLASSIFY_RESULT_POSTERIOR_SIZE UINT32_C(4)
/* classify_result fx_flags (s32): fx_status flags OR-ed over the run */
#define PFCW_MSG_CLASSIFY_RESULT_FX_FLAGS_OFFSET UINT32_C(44)
#define PFCW_MSG_CLASSIFY_RESULT_FX_FLAGS_SIZE UINT32_C(4)
/* message corners_result: pfcw_corners_result_t: every field int32, in this order (the tests compare it byte for byte with the twin) */
#define PFCW_MSG_CORNERS_RESULT_BYTES UINT32_C(164)
/* corners_result status (s32): corners_status */
#define PFCW_MSG_CORNERS_RESULT_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_CORNERS_RESULT_STATUS_SIZE UINT32_C(4)
/* corners_result channel (s32): corners_channel of the result (the channel that produced it) */
#define PFCW_MSG_CORNERS_RESULT_CHANNEL_OFFSET UINT32_C(4)
#define PFCW_MSG_CORNERS_RESULT_CHANNEL_SIZE UINT32_C(4)
/* corners_result contrast (s32): plate minus surround level in that channel (corners_level) */
#define PFCW_MSG_CORNERS_RESULT_CONTRAST_OFFSET UINT32_C(8)
#define PFCW_MSG_CORNERS_RESULT_CONTRAST_SIZE UINT32_C(4)
/* corners_result tl_x (s32): corner TL x, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_TL_X_OFFSET UINT32_C(12)
#define PFCW_MSG_CORNERS_RESULT_TL_X_SIZE UINT32_C(4)
/* corners_result tl_y (s32): corner TL y, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_TL_Y_OFFSET UINT32_C(16)
#define PFCW_MSG_CORNERS_RESULT_TL_Y_SIZE UINT32_C(4)
/* corners_result tr_x (s32): corner TR x, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_TR_X_OFFSET UINT32_C(20)
#define PFCW_MSG_CORNERS_RESULT_TR_X_SIZE UINT32_C(4)
/* corners_result tr_y (s32): corner TR y, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_TR_Y_OFFSET UINT32_C(24)
#define PFCW_MSG_CORNERS_RESULT_TR_Y_SIZE UINT32_C(4)
/* corners_result br_x (s32): corner BR x, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_BR_X_OFFSET UINT32_C(28)
#define PFCW_MSG_CORNERS_RESULT_BR_X_SIZE UINT32_C(4)
/* corners_result br_y (s32): corner BR y, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_BR_Y_OFFSET UINT32_C(32)
#define PFCW_MSG_CORNERS_RESULT_BR_Y_SIZE UINT32_C(4)
/* corners_result bl_x (s32): corner BL x, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_BL_X_OFFSET UINT32_C(36)
#define PFCW_MSG_CORNERS_RESULT_BL_X_SIZE UINT32_C(4)
/* corners_result bl_y (s32): corner BL y, frame pixels (corners_coord); 0 unless fitted */
#define PFCW_MSG_CORNERS_RESULT_BL_Y_OFFSET UINT32_C(40)
#define PFCW_MSG_CORNERS_RESULT_BL_Y_SIZE UINT32_C(4)
/* corners_result top_a (s32): top line a (corners_unit), frame coordinates, positive inside */
#define PFCW_MSG_CORNERS_RESULT_TOP_A_OFFSET UINT32_C(44)
#define PFCW_MSG_CORNERS_RESULT_TOP_A_SIZE UINT32_C(4)
/* corners_result top_b (s32): top line b (corners_unit) */
#define PFCW_MSG_CORNERS_RESULT_TOP_B_OFFSET UINT32_C(48)
#define PFCW_MSG_CORNERS_RESULT_TOP_B_SIZE UINT32_C(4)
/* corners_result top_c (s32): top line c (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_TOP_C_OFFSET UINT32_C(52)
#define PFCW_MSG_CORNERS_RESULT_TOP_C_SIZE UINT32_C(4)
/* corners_result right_a (s32): right line a (corners_unit), frame coordinates, positive inside */
#define PFCW_MSG_CORNERS_RESULT_RIGHT_A_OFFSET UINT32_C(56)
#define PFCW_MSG_CORNERS_RESULT_RIGHT_A_SIZE UINT32_C(4)
/* corners_result right_b (s32): right line b (corners_unit) */
#define PFCW_MSG_CORNERS_RESULT_RIGHT_B_OFFSET UINT32_C(60)
#define PFCW_MSG_CORNERS_RESULT_RIGHT_B_SIZE UINT32_C(4)
/* corners_result right_c (s32): right line c (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_RIGHT_C_OFFSET UINT32_C(64)
#define PFCW_MSG_CORNERS_RESULT_RIGHT_C_SIZE UINT32_C(4)
/* corners_result bottom_a (s32): bottom line a (corners_unit), frame coordinates, positive inside */
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_A_OFFSET UINT32_C(68)
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_A_SIZE UINT32_C(4)
/* corners_result bottom_b (s32): bottom line b (corners_unit) */
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_B_OFFSET UINT32_C(72)
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_B_SIZE UINT32_C(4)
/* corners_result bottom_c (s32): bottom line c (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_C_OFFSET UINT32_C(76)
#define PFCW_MSG_CORNERS_RESULT_BOTTOM_C_SIZE UINT32_C(4)
/* corners_result left_a (s32): left line a (corners_unit), frame coordinates, positive inside */
#define PFCW_MSG_CORNERS_RESULT_LEFT_A_OFFSET UINT32_C(80)
#define PFCW_MSG_CORNERS_RESULT_LEFT_A_SIZE UINT32_C(4)
/* corners_result left_b (s32): left line b (corners_unit) */
#define PFCW_MSG_CORNERS_RESULT_LEFT_B_OFFSET UINT32_C(84)
#define PFCW_MSG_CORNERS_RESULT_LEFT_B_SIZE UINT32_C(4)
/* corners_result left_c (s32): left line c (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_LEFT_C_OFFSET UINT32_C(88)
#define PFCW_MSG_CORNERS_RESULT_LEFT_C_SIZE UINT32_C(4)
/* corners_result scanned_top (s32): top: scan lines of the last fine pass */
#define PFCW_MSG_CORNERS_RESULT_SCANNED_TOP_OFFSET UINT32_C(92)
#define PFCW_MSG_CORNERS_RESULT_SCANNED_TOP_SIZE UINT32_C(4)
/* corners_result scanned_right (s32): right: scan lines of the last fine pass */
#define PFCW_MSG_CORNERS_RESULT_SCANNED_RIGHT_OFFSET UINT32_C(96)
#define PFCW_MSG_CORNERS_RESULT_SCANNED_RIGHT_SIZE UINT32_C(4)
/* corners_result scanned_bottom (s32): bottom: scan lines of the last fine pass */
#define PFCW_MSG_CORNERS_RESULT_SCANNED_BOTTOM_OFFSET UINT32_C(100)
#define PFCW_MSG_CORNERS_RESULT_SCANNED_BOTTOM_SIZE UINT32_C(4)
/* corners_result scanned_left (s32): left: scan lines of the last fine pass */
#define PFCW_MSG_CORNERS_RESULT_SCANNED_LEFT_OFFSET UINT32_C(104)
#define PFCW_MSG_CORNERS_RESULT_SCANNED_LEFT_SIZE UINT32_C(4)
/* corners_result points_top (s32): top: border points found on them */
#define PFCW_MSG_CORNERS_RESULT_POINTS_TOP_OFFSET UINT32_C(108)
#define PFCW_MSG_CORNERS_RESULT_POINTS_TOP_SIZE UINT32_C(4)
/* corners_result points_right (s32): right: border points found on them */
#define PFCW_MSG_CORNERS_RESULT_POINTS_RIGHT_OFFSET UINT32_C(112)
#define PFCW_MSG_CORNERS_RESULT_POINTS_RIGHT_SIZE UINT32_C(4)
/* corners_result points_bottom (s32): bottom: border points found on them */
#define PFCW_MSG_CORNERS_RESULT_POINTS_BOTTOM_OFFSET UINT32_C(116)
#define PFCW_MSG_CORNERS_RESULT_POINTS_BOTTOM_SIZE UINT32_C(4)
/* corners_result points_left (s32): left: border points found on them */
#define PFCW_MSG_CORNERS_RESULT_POINTS_LEFT_OFFSET UINT32_C(120)
#define PFCW_MSG_CORNERS_RESULT_POINTS_LEFT_SIZE UINT32_C(4)
/* corners_result inliers_top (s32): top: points kept by the trimmed fit */
#define PFCW_MSG_CORNERS_RESULT_INLIERS_TOP_OFFSET UINT32_C(124)
#define PFCW_MSG_CORNERS_RESULT_INLIERS_TOP_SIZE UINT32_C(4)
/* corners_result inliers_right (s32): right: points kept by the trimmed fit */
#define PFCW_MSG_CORNERS_RESULT_INLIERS_RIGHT_OFFSET UINT32_C(128)
#define PFCW_MSG_CORNERS_RESULT_INLIERS_RIGHT_SIZE UINT32_C(4)
/* corners_result inliers_bottom (s32): bottom: points kept by the trimmed fit */
#define PFCW_MSG_CORNERS_RESULT_INLIERS_BOTTOM_OFFSET UINT32_C(132)
#define PFCW_MSG_CORNERS_RESULT_INLIERS_BOTTOM_SIZE UINT32_C(4)
/* corners_result inliers_left (s32): left: points kept by the trimmed fit */
#define PFCW_MSG_CORNERS_RESULT_INLIERS_LEFT_OFFSET UINT32_C(136)
#define PFCW_MSG_CORNERS_RESULT_INLIERS_LEFT_SIZE UINT32_C(4)
/* corners_result rms_top (s32): top: RMS residual of the inliers (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_RMS_TOP_OFFSET UINT32_C(140)
#define PFCW_MSG_CORNERS_RESULT_RMS_TOP_SIZE UINT32_C(4)
/* corners_result rms_right (s32): right: RMS residual of the inliers (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_RMS_RIGHT_OFFSET UINT32_C(144)
#define PFCW_MSG_CORNERS_RESULT_RMS_RIGHT_SIZE UINT32_C(4)
/* corners_result rms_bottom (s32): bottom: RMS residual of the inliers (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_RMS_BOTTOM_OFFSET UINT32_C(148)
#define PFCW_MSG_CORNERS_RESULT_RMS_BOTTOM_SIZE UINT32_C(4)
/* corners_result rms_left (s32): left: RMS residual of the inliers (corners_dist) */
#define PFCW_MSG_CORNERS_RESULT_RMS_LEFT_OFFSET UINT32_C(152)
#define PFCW_MSG_CORNERS_RESULT_RMS_LEFT_SIZE UINT32_C(4)
/* corners_result quality (s32): corners_quality; 0 unless the quad was formed and is OK or OUT_OF_IMAGE */
#define PFCW_MSG_CORNERS_RESULT_QUALITY_OFFSET UINT32_C(156)
#define PFCW_MSG_CORNERS_RESULT_QUALITY_SIZE UINT32_C(4)
/* corners_result fx_flags (s32): fx_status flags OR-ed over the run (0 on every input the tests know) */
#define PFCW_MSG_CORNERS_RESULT_FX_FLAGS_OFFSET UINT32_C(160)
#define PFCW_MSG_CORNERS_RESULT_FX_FLAGS_SIZE UINT32_C(4)
/* message hmi_body_head: HMI frame body head; payload and CRC-16/CCITT-FALSE (low byte first) follow */
#define PFCW_MSG_HMI_BODY_HEAD_BYTES UINT32_C(4)
/* hmi_body_head version (u8): HMI_VERSION */
#define PFCW_MSG_HMI_BODY_HEAD_VERSION_OFFSET UINT32_C(0)
#define PFCW_MSG_HMI_BODY_HEAD_VERSION_SIZE UINT32_C(1)
/* hmi_body_head type (u8): hmi_type */
#define PFCW_MSG_HMI_BODY_HEAD_TYPE_OFFSET UINT32_C(1)
#define PFCW_MSG_HMI_BODY_HEAD_TYPE_SIZE UINT32_C(1)
/* hmi_body_head seq (u8): one counter over every frame sent */
#define PFCW_MSG_HMI_BODY_HEAD_SEQ_OFFSET UINT32_C(2)
#define PFCW_MSG_HMI_BODY_HEAD_SEQ_SIZE UINT32_C(1)
/* hmi_body_head length (u8): payload bytes */
#define PFCW_MSG_HMI_BODY_HEAD_LENGTH_OFFSET UINT32_C(3)
#define PFCW_MSG_HMI_BODY_HEAD_LENGTH_SIZE UINT32_C(1)
/* message hmi_alert_state: ALERT_STATE payload */
#define PFCW_MSG_HMI_ALERT_STATE_BYTES UINT32_C(14)
/* hmi_alert_state level (u8): 0 NONE, 1 PRELIMINARY, 2 COLLISION */
#define PFCW_MSG_HMI_ALERT_STATE_LEVEL_OFFSET UINT32_C(0)
#define PFCW_MSG_HMI_ALERT_STATE_LEVEL_SIZE UINT32_C(1)
/* hmi_alert_state valid (u8): bit 0 TTC, bit 1 range, bit 2 closing speed, bit 3 track id */
#define PFCW_MSG_HMI_ALERT_STATE_VALID_OFFSET UINT32_C(1)
#define PFCW_MSG_HMI_ALERT_STATE_VALID_SIZE UINT32_C(1)
/* hmi_alert_state ttc_ms (u16): 0 when not valid */
#define PFCW_MSG_HMI_ALERT_STATE_TTC_MS_OFFSET UINT32_C(2)
#define PFCW_MSG_HMI_ALERT_STATE_TTC_MS_SIZE UINT32_C(2)
/* hmi_alert_state range_cm (u16): 0 when not valid */
#define PFCW_MSG_HMI_ALERT_STATE_RANGE_CM_OFFSET UINT32_C(4)
#define PFCW_MSG_HMI_ALERT_STATE_RANGE_CM_SIZE UINT32_C(2)
/* hmi_alert_state closing_speed_cms (s16): 0 when not valid */
#define PFCW_MSG_HMI_ALERT_STATE_CLOSING_SPEED_CMS_OFFSET UINT32_C(6)
#define PFCW_MSG_HMI_ALERT_STATE_CLOSING_SPEED_CMS_SIZE UINT32_C(2)
/* hmi_alert_state track_id (u16): 0 when not valid */
#define PFCW_MSG_HMI_ALERT_STATE_TRACK_ID_OFFSET UINT32_C(8)
#define PFCW_MSG_HMI_ALERT_STATE_TRACK_ID_SIZE UINT32_C(2)
/* hmi_alert_state voice (u8): voice prompt id */
#define PFCW_MSG_HMI_ALERT_STATE_VOICE_OFFSET UINT32_C(10)
#define PFCW_MSG_HMI_ALERT_STATE_VOICE_SIZE UINT32_C(1)
/* hmi_alert_state flash (u8): flash pattern id */
#define PFCW_MSG_HMI_ALERT_STATE_FLASH_OFFSET UINT32_C(11)
#define PFCW_MSG_HMI_ALERT_STATE_FLASH_SIZE UINT32_C(1)
/* hmi_alert_state tone (u8): tone pattern id */
#define PFCW_MSG_HMI_ALERT_STATE_TONE_OFFSET UINT32_C(12)
#define PFCW_MSG_HMI_ALERT_STATE_TONE_SIZE UINT32_C(1)
/* hmi_alert_state flags (u8): bit 0 REPEAT_PROMPT, bit 1 SILENT (the DSP sends 0) */
#define PFCW_MSG_HMI_ALERT_STATE_FLAGS_OFFSET UINT32_C(13)
#define PFCW_MSG_HMI_ALERT_STATE_FLAGS_SIZE UINT32_C(1)
/* message hmi_heartbeat: HEARTBEAT payload */
#define PFCW_MSG_HMI_HEARTBEAT_BYTES UINT32_C(6)
/* hmi_heartbeat uptime_ms (u32): k x HMI_HEARTBEAT_PERIOD_MS, modulo 2^32 */
#define PFCW_MSG_HMI_HEARTBEAT_UPTIME_MS_OFFSET UINT32_C(0)
#define PFCW_MSG_HMI_HEARTBEAT_UPTIME_MS_SIZE UINT32_C(4)
/* hmi_heartbeat status (u16): hmi_dsp_status bits */
#define PFCW_MSG_HMI_HEARTBEAT_STATUS_OFFSET UINT32_C(4)
#define PFCW_MSG_HMI_HEARTBEAT_STATUS_SIZE UINT32_C(2)
/* message hmi_fault: FAULT payload */
#define PFCW_MSG_HMI_FAULT_BYTES UINT32_C(4)
/* hmi_fault code (u8): HMI_FAULT_* */
#define PFCW_MSG_HMI_FAULT_CODE_OFFSET UINT32_C(0)
#define PFCW_MSG_HMI_FAULT_CODE_SIZE UINT32_C(1)
/* hmi_fault active (u8): 1 active, 0 cleared */
#define PFCW_MSG_HMI_FAULT_ACTIVE_OFFSET UINT32_C(1)
#define PFCW_MSG_HMI_FAULT_ACTIVE_SIZE UINT32_C(1)
/* hmi_fault detail (u16): 0 (the stream sends none) */
#define PFCW_MSG_HMI_FAULT_DETAIL_OFFSET UINT32_C(2)
#define PFCW_MSG_HMI_FAULT_DETAIL_SIZE UINT32_C(2)
/* message hmi_config: CONFIG payload */
#define PFCW_MSG_HMI_CONFIG_BYTES UINT32_C(4)
/* hmi_config profile (u8): HMI_PROFILE_* */
#define PFCW_MSG_HMI_CONFIG_PROFILE_OFFSET UINT32_C(0)
#define PFCW_MSG_HMI_CONFIG_PROFILE_SIZE UINT32_C(1)
/* hmi_config volume_pct (u8): 1..100 */
#define PFCW_MSG_HMI_CONFIG_VOLUME_PCT_OFFSET UINT32_C(1)
#define PFCW_MSG_HMI_CONFIG_VOLUME_PCT_SIZE UINT32_C(1)
/* hmi_config brightness_pct (u8): 1..100 */
#define PFCW_MSG_HMI_CONFIG_BRIGHTNESS_PCT_OFFSET UINT32_C(2)
#define PFCW_MSG_HMI_CONFIG_BRIGHTNESS_PCT_SIZE UINT32_C(1)
/* hmi_config flags (u8): bit 0 VOICE_ENABLED */
#define PFCW_MSG_HMI_CONFIG_FLAGS_OFFSET UINT32_C(3)
#define PFCW_MSG_HMI_CONFIG_FLAGS_SIZE UINT32_C(1)
/* message link_header: every link frame's first bytes (unstuffed); payload and CRC-32 follow */
#define PFCW_MSG_LINK_HEADER_BYTES UINT32_C(6)
/* link_header version (u8): LINK_VERSION */
#define PFCW_MSG_LINK_HEADER_VERSION_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_HEADER_VERSION_SIZE UINT32_C(1)
/* link_header type (u8): link_type */
#define PFCW_MSG_LINK_HEADER_TYPE_OFFSET UINT32_C(1)
#define PFCW_MSG_LINK_HEADER_TYPE_SIZE UINT32_C(1)
/* link_header seq (u8): sender's sequence number, +1 per frame, wraps; gaps are counted as lost frames */
#define PFCW_MSG_LINK_HEADER_SEQ_OFFSET UINT32_C(2)
#define PFCW_MSG_LINK_HEADER_SEQ_SIZE UINT32_C(1)
/* link_header flags (u8): reserved, 0 */
#define PFCW_MSG_LINK_HEADER_FLAGS_OFFSET UINT32_C(3)
#define PFCW_MSG_LINK_HEADER_FLAGS_SIZE UINT32_C(1)
/* link_header length (u16): payload bytes */
#define PFCW_MSG_LINK_HEADER_LENGTH_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_HEADER_LENGTH_SIZE UINT32_C(2)
/* message link_roi: ROI payload head; w x h x 3 bytes of RGB888 follow, row by row (payload = 16 + 3 w h bytes) */
#define PFCW_MSG_LINK_ROI_BYTES UINT32_C(16)
/* link_roi frame_number (u32): frame_number of the RECORDS this ROI belongs to */
#define PFCW_MSG_LINK_ROI_FRAME_NUMBER_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_ROI_FRAME_NUMBER_SIZE UINT32_C(4)
/* link_roi candidate (u16): record index in that frame's RECORDS */
#define PFCW_MSG_LINK_ROI_CANDIDATE_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_ROI_CANDIDATE_SIZE UINT32_C(2)
/* link_roi x0 (u16): ROI first column in the frame */
#define PFCW_MSG_LINK_ROI_X0_OFFSET UINT32_C(6)
#define PFCW_MSG_LINK_ROI_X0_SIZE UINT32_C(2)
/* link_roi y0 (u16): ROI first row */
#define PFCW_MSG_LINK_ROI_Y0_OFFSET UINT32_C(8)
#define PFCW_MSG_LINK_ROI_Y0_SIZE UINT32_C(2)
/* link_roi w (u16): ROI width, 1..; w x h <= LINK_ROI_MAX_PIXELS */
#define PFCW_MSG_LINK_ROI_W_OFFSET UINT32_C(10)
#define PFCW_MSG_LINK_ROI_W_SIZE UINT32_C(2)
/* link_roi h (u16): ROI height, 1.. */
#define PFCW_MSG_LINK_ROI_H_OFFSET UINT32_C(12)
#define PFCW_MSG_LINK_ROI_H_SIZE UINT32_C(2)
/* link_roi reserved (u16): 0 */
#define PFCW_MSG_LINK_ROI_RESERVED_OFFSET UINT32_C(14)
#define PFCW_MSG_LINK_ROI_RESERVED_SIZE UINT32_C(2)
/* message link_own_motion: own vehicle motion, as from CAN */
#define PFCW_MSG_LINK_OWN_MOTION_BYTES UINT32_C(8)
/* link_own_motion speed (u16): Q format LINK_SPEED */
#define PFCW_MSG_LINK_OWN_MOTION_SPEED_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_OWN_MOTION_SPEED_SIZE UINT32_C(2)
/* link_own_motion yaw_rate (s16): Q format LINK_YAW_RATE */
#define PFCW_MSG_LINK_OWN_MOTION_YAW_RATE_OFFSET UINT32_C(2)
#define PFCW_MSG_LINK_OWN_MOTION_YAW_RATE_SIZE UINT32_C(2)
/* link_own_motion accel (s16): Q format LINK_ACCEL */
#define PFCW_MSG_LINK_OWN_MOTION_ACCEL_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_OWN_MOTION_ACCEL_SIZE UINT32_C(2)
/* link_own_motion valid (u16): bit 0 speed, bit 1 yaw rate, bit 2 accel; others reserved; a value not valid is 0 */
#define PFCW_MSG_LINK_OWN_MOTION_VALID_OFFSET UINT32_C(6)
#define PFCW_MSG_LINK_OWN_MOTION_VALID_SIZE UINT32_C(2)
/* message link_frame_end: end of one camera frame: the DSP runs its pipeline; with the FPGA frame monitor's video status (golden/locate/frame_monitor.py) */
#define PFCW_MSG_LINK_FRAME_END_BYTES UINT32_C(16)
/* link_frame_end frame_number (u32): as in the frame's RECORDS header */
#define PFCW_MSG_LINK_FRAME_END_FRAME_NUMBER_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_FRAME_END_FRAME_NUMBER_SIZE UINT32_C(4)
/* link_frame_end time_ms (u32): frame time, ms, modulo 2^32; drives the HMI stream */
#define PFCW_MSG_LINK_FRAME_END_TIME_MS_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_FRAME_END_TIME_MS_SIZE UINT32_C(4)
/* link_frame_end video (u8): link_video bits; others reserved 0 */
#define PFCW_MSG_LINK_FRAME_END_VIDEO_OFFSET UINT32_C(8)
#define PFCW_MSG_LINK_FRAME_END_VIDEO_SIZE UINT32_C(1)
/* link_frame_end mean_luma (u8): mean grey level of the frame (floor); 0 unless video says monitor and not aborted */
#define PFCW_MSG_LINK_FRAME_END_MEAN_LUMA_OFFSET UINT32_C(9)
#define PFCW_MSG_LINK_FRAME_END_MEAN_LUMA_SIZE UINT32_C(1)
/* link_frame_end reserved (u16): 0 */
#define PFCW_MSG_LINK_FRAME_END_RESERVED_OFFSET UINT32_C(10)
#define PFCW_MSG_LINK_FRAME_END_RESERVED_SIZE UINT32_C(2)
/* link_frame_end signature (u32): CRC-32 (zlib) of the frame's RGB888 bytes, row by row: a frozen camera repeats it; 0 unless video says monitor and not aborted */
#define PFCW_MSG_LINK_FRAME_END_SIGNATURE_OFFSET UINT32_C(12)
#define PFCW_MSG_LINK_FRAME_END_SIGNATURE_SIZE UINT32_C(4)
/* message link_tick: the co-simulation clock source (docs/dsp-link.md TICK): scenario time */
#define PFCW_MSG_LINK_TICK_BYTES UINT32_C(4)
/* link_tick time_ms (u32): scenario time, ms, modulo 2^32; the app's local clock from now on (the watchdog and the video faults run on it) */
#define PFCW_MSG_LINK_TICK_TIME_MS_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_TICK_TIME_MS_SIZE UINT32_C(4)
/* message link_warn_inject: the warning stage's output, sent by the host while that stage is not integrated (docs/dsp-link.md) */
#define PFCW_MSG_LINK_WARN_INJECT_BYTES UINT32_C(12)
/* link_warn_inject level (u8): 0 none, 1 preliminary, 2 collision, 3 fault */
#define PFCW_MSG_LINK_WARN_INJECT_LEVEL_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_WARN_INJECT_LEVEL_SIZE UINT32_C(1)
/* link_warn_inject reason (u8): golden.warn.Reason value */
#define PFCW_MSG_LINK_WARN_INJECT_REASON_OFFSET UINT32_C(1)
#define PFCW_MSG_LINK_WARN_INJECT_REASON_SIZE UINT32_C(1)
/* link_warn_inject valid (u8): bit 0 ttc_ms, bit 1 range_cm; others reserved; a value not valid is 0 */
#define PFCW_MSG_LINK_WARN_INJECT_VALID_OFFSET UINT32_C(2)
#define PFCW_MSG_LINK_WARN_INJECT_VALID_SIZE UINT32_C(1)
/* link_warn_inject reserved (u8): 0 */
#define PFCW_MSG_LINK_WARN_INJECT_RESERVED_OFFSET UINT32_C(3)
#define PFCW_MSG_LINK_WARN_INJECT_RESERVED_SIZE UINT32_C(1)
/* link_warn_inject ttc_ms (u16): time to collision, ms */
#define PFCW_MSG_LINK_WARN_INJECT_TTC_MS_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_WARN_INJECT_TTC_MS_SIZE UINT32_C(2)
/* link_warn_inject range_cm (u16): range, cm */
#define PFCW_MSG_LINK_WARN_INJECT_RANGE_CM_OFFSET UINT32_C(6)
#define PFCW_MSG_LINK_WARN_INJECT_RANGE_CM_SIZE UINT32_C(2)
/* link_warn_inject closing_cms (s16): closing speed, cm/s, > 0 closing; 0 when track_id is 0 */
#define PFCW_MSG_LINK_WARN_INJECT_CLOSING_CMS_OFFSET UINT32_C(8)
#define PFCW_MSG_LINK_WARN_INJECT_CLOSING_CMS_SIZE UINT32_C(2)
/* link_warn_inject track_id (u16): 0: no track */
#define PFCW_MSG_LINK_WARN_INJECT_TRACK_ID_OFFSET UINT32_C(10)
#define PFCW_MSG_LINK_WARN_INJECT_TRACK_ID_SIZE UINT32_C(2)
/* message link_stop: end of run */
#define PFCW_MSG_LINK_STOP_BYTES UINT32_C(4)
/* link_stop magic (u32): LINK_STOP_MAGIC */
#define PFCW_MSG_LINK_STOP_MAGIC_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_STOP_MAGIC_SIZE UINT32_C(4)
/* message link_ready: DSP -> host once at start, after the receiver is enabled */
#define PFCW_MSG_LINK_READY_BYTES UINT32_C(12)
/* link_ready fw_version (u16): APP_FW_VERSION */
#define PFCW_MSG_LINK_READY_FW_VERSION_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_READY_FW_VERSION_SIZE UINT32_C(2)
/* link_ready table_version (u16): formats TABLE_VERSION */
#define PFCW_MSG_LINK_READY_TABLE_VERSION_OFFSET UINT32_C(2)
#define PFCW_MSG_LINK_READY_TABLE_VERSION_SIZE UINT32_C(2)
/* link_ready stages (u16): bit i set: app_stage i is integrated (else its output comes on the link or is absent) */
#define PFCW_MSG_LINK_READY_STAGES_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_READY_STAGES_SIZE UINT32_C(2)
/* link_ready selftest (u16): 0 passed, else app_selftest bits that failed */
#define PFCW_MSG_LINK_READY_SELFTEST_OFFSET UINT32_C(6)
#define PFCW_MSG_LINK_READY_SELFTEST_SIZE UINT32_C(2)
/* link_ready max_payload (u32): LINK_MAX_PAYLOAD */
#define PFCW_MSG_LINK_READY_MAX_PAYLOAD_OFFSET UINT32_C(8)
#define PFCW_MSG_LINK_READY_MAX_PAYLOAD_SIZE UINT32_C(4)
/* message link_frame_ack: DSP -> host after each FRAME_END (the host may wait for it: flow control) */
#define PFCW_MSG_LINK_FRAME_ACK_BYTES UINT32_C(16)
/* link_frame_ack frame_number (u32): the FRAME_END's frame_number */
#define PFCW_MSG_LINK_FRAME_ACK_FRAME_NUMBER_OFFSET UINT32_C(0)
#define PFCW_MSG_LINK_FRAME_ACK_FRAME_NUMBER_SIZE UINT32_C(4)
/* link_frame_ack cycles (u32): SysTick cycles spent in the frame's processing (0 on the host build) */
#define PFCW_MSG_LINK_FRAME_ACK_CYCLES_OFFSET UINT32_C(4)
#define PFCW_MSG_LINK_FRAME_ACK_CYCLES_SIZE UINT32_C(4)
/* link_frame_ack rx_errors (u32): link frames rejected so far (all kinds) */
#define PFCW_MSG_LINK_FRAME_ACK_RX_ERRORS_OFFSET UINT32_C(8)
#define PFCW_MSG_LINK_FRAME_ACK_RX_ERRORS_SIZE UINT32_C(4)
/* link_frame_ack hmi_frames (u16): HMI frames produced for this frame */
#define PFCW_MSG_LINK_FRAME_ACK_HMI_FRAMES_OFFSET UINT32_C(12)
#define PFCW_MSG_LINK_FRAME_ACK_HMI_FRAMES_SIZE UINT32_C(2)
/* link_frame_ack status (u16): app_frame bits of this frame */
#define PFCW_MSG_LINK_FRAME_ACK_STATUS_OFFSET UINT32_C(14)
#define PFCW_MSG_LINK_FRAME_ACK_STATUS_SIZE UINT32_C(2)
/* message pose_result: pfcw_pose_result_t, one solve: status, sticky flags, two candidates (IPPE: better first; paper: one, the second no_candidate) */
#define PFCW_MSG_POSE_RESULT_BYTES UINT32_C(120)
/* pose_result status (s32): pose_status of the solve */
#define PFCW_MSG_POSE_RESULT_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_POSE_RESULT_STATUS_SIZE UINT32_C(4)
/* pose_result flags (u32): sticky fx_status flags raised during the solve */
#define PFCW_MSG_POSE_RESULT_FLAGS_OFFSET UINT32_C(4)
#define PFCW_MSG_POSE_RESULT_FLAGS_SIZE UINT32_C(4)
/* pose_result c0_status (s32): candidate 0: ok, behind_camera or overflow (a projected corner beyond 8 focal lengths off axis) */
#define PFCW_MSG_POSE_RESULT_C0_STATUS_OFFSET UINT32_C(8)
#define PFCW_MSG_POSE_RESULT_C0_STATUS_SIZE UINT32_C(4)
/* pose_result c0_err (s32): candidate 0: RMS reprojection error, pose_err (0 unless its status is ok) */
#define PFCW_MSG_POSE_RESULT_C0_ERR_OFFSET UINT32_C(12)
#define PFCW_MSG_POSE_RESULT_C0_ERR_SIZE UINT32_C(4)
/* pose_result c0_r00 (s32): candidate 0: R[0][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R00_OFFSET UINT32_C(16)
#define PFCW_MSG_POSE_RESULT_C0_R00_SIZE UINT32_C(4)
/* pose_result c0_r01 (s32): candidate 0: R[0][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R01_OFFSET UINT32_C(20)
#define PFCW_MSG_POSE_RESULT_C0_R01_SIZE UINT32_C(4)
/* pose_result c0_r02 (s32): candidate 0: R[0][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R02_OFFSET UINT32_C(24)
#define PFCW_MSG_POSE_RESULT_C0_R02_SIZE UINT32_C(4)
/* pose_result c0_r10 (s32): candidate 0: R[1][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R10_OFFSET UINT32_C(28)
#define PFCW_MSG_POSE_RESULT_C0_R10_SIZE UINT32_C(4)
/* pose_result c0_r11 (s32): candidate 0: R[1][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R11_OFFSET UINT32_C(32)
#define PFCW_MSG_POSE_RESULT_C0_R11_SIZE UINT32_C(4)
/* pose_result c0_r12 (s32): candidate 0: R[1][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R12_OFFSET UINT32_C(36)
#define PFCW_MSG_POSE_RESULT_C0_R12_SIZE UINT32_C(4)
/* pose_result c0_r20 (s32): candidate 0: R[2][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R20_OFFSET UINT32_C(40)
#define PFCW_MSG_POSE_RESULT_C0_R20_SIZE UINT32_C(4)
/* pose_result c0_r21 (s32): candidate 0: R[2][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R21_OFFSET UINT32_C(44)
#define PFCW_MSG_POSE_RESULT_C0_R21_SIZE UINT32_C(4)
/* pose_result c0_r22 (s32): candidate 0: R[2][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C0_R22_OFFSET UINT32_C(48)
#define PFCW_MSG_POSE_RESULT_C0_R22_SIZE UINT32_C(4)
/* pose_result c0_tx (s32): candidate 0: T x, pose_t */
#define PFCW_MSG_POSE_RESULT_C0_TX_OFFSET UINT32_C(52)
#define PFCW_MSG_POSE_RESULT_C0_TX_SIZE UINT32_C(4)
/* pose_result c0_ty (s32): candidate 0: T y, pose_t */
#define PFCW_MSG_POSE_RESULT_C0_TY_OFFSET UINT32_C(56)
#define PFCW_MSG_POSE_RESULT_C0_TY_SIZE UINT32_C(4)
/* pose_result c0_tz (s32): candidate 0: T z, pose_t */
#define PFCW_MSG_POSE_RESULT_C0_TZ_OFFSET UINT32_C(60)
#define PFCW_MSG_POSE_RESULT_C0_TZ_SIZE UINT32_C(4)
/* pose_result c1_status (s32): candidate 1: ok, behind_camera or overflow (a projected corner beyond 8 focal lengths off axis) */
#define PFCW_MSG_POSE_RESULT_C1_STATUS_OFFSET UINT32_C(64)
#define PFCW_MSG_POSE_RESULT_C1_STATUS_SIZE UINT32_C(4)
/* pose_result c1_err (s32): candidate 1: RMS reprojection error, pose_err (0 unless its status is ok) */
#define PFCW_MSG_POSE_RESULT_C1_ERR_OFFSET UINT32_C(68)
#define PFCW_MSG_POSE_RESULT_C1_ERR_SIZE UINT32_C(4)
/* pose_result c1_r00 (s32): candidate 1: R[0][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R00_OFFSET UINT32_C(72)
#define PFCW_MSG_POSE_RESULT_C1_R00_SIZE UINT32_C(4)
/* pose_result c1_r01 (s32): candidate 1: R[0][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R01_OFFSET UINT32_C(76)
#define PFCW_MSG_POSE_RESULT_C1_R01_SIZE UINT32_C(4)
/* pose_result c1_r02 (s32): candidate 1: R[0][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R02_OFFSET UINT32_C(80)
#define PFCW_MSG_POSE_RESULT_C1_R02_SIZE UINT32_C(4)
/* pose_result c1_r10 (s32): candidate 1: R[1][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R10_OFFSET UINT32_C(84)
#define PFCW_MSG_POSE_RESULT_C1_R10_SIZE UINT32_C(4)
/* pose_result c1_r11 (s32): candidate 1: R[1][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R11_OFFSET UINT32_C(88)
#define PFCW_MSG_POSE_RESULT_C1_R11_SIZE UINT32_C(4)
/* pose_result c1_r12 (s32): candidate 1: R[1][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R12_OFFSET UINT32_C(92)
#define PFCW_MSG_POSE_RESULT_C1_R12_SIZE UINT32_C(4)
/* pose_result c1_r20 (s32): candidate 1: R[2][0], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R20_OFFSET UINT32_C(96)
#define PFCW_MSG_POSE_RESULT_C1_R20_SIZE UINT32_C(4)
/* pose_result c1_r21 (s32): candidate 1: R[2][1], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R21_OFFSET UINT32_C(100)
#define PFCW_MSG_POSE_RESULT_C1_R21_SIZE UINT32_C(4)
/* pose_result c1_r22 (s32): candidate 1: R[2][2], pose_rot */
#define PFCW_MSG_POSE_RESULT_C1_R22_OFFSET UINT32_C(104)
#define PFCW_MSG_POSE_RESULT_C1_R22_SIZE UINT32_C(4)
/* pose_result c1_tx (s32): candidate 1: T x, pose_t */
#define PFCW_MSG_POSE_RESULT_C1_TX_OFFSET UINT32_C(108)
#define PFCW_MSG_POSE_RESULT_C1_TX_SIZE UINT32_C(4)
/* pose_result c1_ty (s32): candidate 1: T y, pose_t */
#define PFCW_MSG_POSE_RESULT_C1_TY_OFFSET UINT32_C(112)
#define PFCW_MSG_POSE_RESULT_C1_TY_SIZE UINT32_C(4)
/* pose_result c1_tz (s32): candidate 1: T z, pose_t */
#define PFCW_MSG_POSE_RESULT_C1_TZ_OFFSET UINT32_C(116)
#define PFCW_MSG_POSE_RESULT_C1_TZ_SIZE UINT32_C(4)
/* message rank_score: pfcw_rank_score_t without its corner result: every field int32, in this order */
#define PFCW_MSG_RANK_SCORE_BYTES UINT32_C(64)
/* rank_score status (s32): rank_status */
#define PFCW_MSG_RANK_SCORE_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_RANK_SCORE_STATUS_SIZE UINT32_C(4)
/* rank_score total (s32): weighted evidence (rank_score) */
#define PFCW_MSG_RANK_SCORE_TOTAL_OFFSET UINT32_C(4)
#define PFCW_MSG_RANK_SCORE_TOTAL_SIZE UINT32_C(4)
/* rank_score char_row (s32): char_row term (rank_score) */
#define PFCW_MSG_RANK_SCORE_CHAR_ROW_OFFSET UINT32_C(8)
#define PFCW_MSG_RANK_SCORE_CHAR_ROW_SIZE UINT32_C(4)
/* rank_score border (s32): border term: the kept fit's corners_quality, 0 unless OK */
#define PFCW_MSG_RANK_SCORE_BORDER_OFFSET UINT32_C(12)
#define PFCW_MSG_RANK_SCORE_BORDER_SIZE UINT32_C(4)
/* rank_score colour (s32): colour term (rank_score) */
#define PFCW_MSG_RANK_SCORE_COLOUR_OFFSET UINT32_C(16)
#define PFCW_MSG_RANK_SCORE_COLOUR_SIZE UINT32_C(4)
/* rank_score transitions (s32): transitions term (rank_score) */
#define PFCW_MSG_RANK_SCORE_TRANSITIONS_OFFSET UINT32_C(20)
#define PFCW_MSG_RANK_SCORE_TRANSITIONS_SIZE UINT32_C(4)
/* rank_score aspect (s32): aspect term (rank_score) */
#define PFCW_MSG_RANK_SCORE_ASPECT_OFFSET UINT32_C(24)
#define PFCW_MSG_RANK_SCORE_ASPECT_SIZE UINT32_C(4)
/* rank_score fill (s32): fill term (rank_score) */
#define PFCW_MSG_RANK_SCORE_FILL_OFFSET UINT32_C(28)
#define PFCW_MSG_RANK_SCORE_FILL_SIZE UINT32_C(4)
/* rank_score n_chars (s32): members of the character row */
#define PFCW_MSG_RANK_SCORE_N_CHARS_OFFSET UINT32_C(32)
#define PFCW_MSG_RANK_SCORE_N_CHARS_SIZE UINT32_C(4)
/* rank_score plate (s32): the plate decision, 0 or 1 */
#define PFCW_MSG_RANK_SCORE_PLATE_OFFSET UINT32_C(36)
#define PFCW_MSG_RANK_SCORE_PLATE_SIZE UINT32_C(4)
/* rank_score box_x0 (s32): plate box, frame pixels, inclusive */
#define PFCW_MSG_RANK_SCORE_BOX_X0_OFFSET UINT32_C(40)
#define PFCW_MSG_RANK_SCORE_BOX_X0_SIZE UINT32_C(4)
/* rank_score box_y0 (s32): plate box top */
#define PFCW_MSG_RANK_SCORE_BOX_Y0_OFFSET UINT32_C(44)
#define PFCW_MSG_RANK_SCORE_BOX_Y0_SIZE UINT32_C(4)
/* rank_score box_x1 (s32): plate box right */
#define PFCW_MSG_RANK_SCORE_BOX_X1_OFFSET UINT32_C(48)
#define PFCW_MSG_RANK_SCORE_BOX_X1_SIZE UINT32_C(4)
/* rank_score box_y1 (s32): plate box bottom */
#define PFCW_MSG_RANK_SCORE_BOX_Y1_OFFSET UINT32_C(52)
#define PFCW_MSG_RANK_SCORE_BOX_Y1_SIZE UINT32_C(4)
/* rank_score fitted (s32): 1 if the corner result below holds a fit attempt (its status says whether it fitted), 0 if none was made */
#define PFCW_MSG_RANK_SCORE_FITTED_OFFSET UINT32_C(56)
#define PFCW_MSG_RANK_SCORE_FITTED_SIZE UINT32_C(4)
/* rank_score strokes (s32): stroke count used by a small box (rank_count), 0 otherwise */
#define PFCW_MSG_RANK_SCORE_STROKES_OFFSET UINT32_C(60)
#define PFCW_MSG_RANK_SCORE_STROKES_SIZE UINT32_C(4)
/* message rank_charrow: pfcw_charrow_t: every field int32, in this order (the tests compare it byte for byte with the twin) */
#define PFCW_MSG_RANK_CHARROW_BYTES UINT32_C(44)
/* rank_charrow status (s32): rank_charrow_status */
#define PFCW_MSG_RANK_CHARROW_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_RANK_CHARROW_STATUS_SIZE UINT32_C(4)
/* rank_charrow n_chars (s32): members of the best row (0: none) */
#define PFCW_MSG_RANK_CHARROW_N_CHARS_OFFSET UINT32_C(4)
#define PFCW_MSG_RANK_CHARROW_N_CHARS_SIZE UINT32_C(4)
/* rank_charrow x0 (s32): row box, ROI pixels (0 .. -1 when there is no row) */
#define PFCW_MSG_RANK_CHARROW_X0_OFFSET UINT32_C(8)
#define PFCW_MSG_RANK_CHARROW_X0_SIZE UINT32_C(4)
/* rank_charrow y0 (s32): row box top */
#define PFCW_MSG_RANK_CHARROW_Y0_OFFSET UINT32_C(12)
#define PFCW_MSG_RANK_CHARROW_Y0_SIZE UINT32_C(4)
/* rank_charrow x1 (s32): row box right (inclusive) */
#define PFCW_MSG_RANK_CHARROW_X1_OFFSET UINT32_C(16)
#define PFCW_MSG_RANK_CHARROW_X1_SIZE UINT32_C(4)
/* rank_charrow y1 (s32): row box bottom (inclusive) */
#define PFCW_MSG_RANK_CHARROW_Y1_OFFSET UINT32_C(20)
#define PFCW_MSG_RANK_CHARROW_Y1_SIZE UINT32_C(4)
/* rank_charrow height (s32): median member height, px (rank_count) */
#define PFCW_MSG_RANK_CHARROW_HEIGHT_OFFSET UINT32_C(24)
#define PFCW_MSG_RANK_CHARROW_HEIGHT_SIZE UINT32_C(4)
/* rank_charrow polarity (s32): +1 characters brighter than the background, -1 darker, 0 no row */
#define PFCW_MSG_RANK_CHARROW_POLARITY_OFFSET UINT32_C(28)
#define PFCW_MSG_RANK_CHARROW_POLARITY_SIZE UINT32_C(4)
/* rank_charrow transitions (s32): median binary transitions per middle row of the box (rank_count) */
#define PFCW_MSG_RANK_CHARROW_TRANSITIONS_OFFSET UINT32_C(32)
#define PFCW_MSG_RANK_CHARROW_TRANSITIONS_SIZE UINT32_C(4)
/* rank_charrow factor (s32): search resolution divisor (1: full; height // RANK_MAX_SEARCH_HEIGHT) */
#define PFCW_MSG_RANK_CHARROW_FACTOR_OFFSET UINT32_C(36)
#define PFCW_MSG_RANK_CHARROW_FACTOR_SIZE UINT32_C(4)
/* rank_charrow labels (s32): most provisional labels any binary image needed (the work-area bound) */
#define PFCW_MSG_RANK_CHARROW_LABELS_OFFSET UINT32_C(40)
#define PFCW_MSG_RANK_CHARROW_LABELS_SIZE UINT32_C(4)
/* message track_state: one track after a frame (pfcw_track_state_t; golden TrackState minus the width history) */
#define PFCW_MSG_TRACK_STATE_BYTES UINT32_C(144)
/* track_state time_us (s64): frame time (us) */
#define PFCW_MSG_TRACK_STATE_TIME_US_OFFSET UINT32_C(0)
#define PFCW_MSG_TRACK_STATE_TIME_US_SIZE UINT32_C(8)
/* track_state age_us (s64): time since the track's first measurement (us) */
#define PFCW_MSG_TRACK_STATE_AGE_US_OFFSET UINT32_C(8)
#define PFCW_MSG_TRACK_STATE_AGE_US_SIZE UINT32_C(8)
/* track_state track_id (u32): 1, 2, ...; never reused */
#define PFCW_MSG_TRACK_STATE_TRACK_ID_OFFSET UINT32_C(16)
#define PFCW_MSG_TRACK_STATE_TRACK_ID_SIZE UINT32_C(4)
/* track_state confirmed (u32): 1 = confirmed (M of N) */
#define PFCW_MSG_TRACK_STATE_CONFIRMED_OFFSET UINT32_C(20)
#define PFCW_MSG_TRACK_STATE_CONFIRMED_SIZE UINT32_C(4)
/* track_state measured (u32): 1 = a measurement updated the track in this frame */
#define PFCW_MSG_TRACK_STATE_MEASURED_OFFSET UINT32_C(24)
#define PFCW_MSG_TRACK_STATE_MEASURED_SIZE UINT32_C(4)
/* track_state key (u32): plate key id (0 = unknown) */
#define PFCW_MSG_TRACK_STATE_KEY_OFFSET UINT32_C(28)
#define PFCW_MSG_TRACK_STATE_KEY_SIZE UINT32_C(4)
/* track_state age_frames (u32): frames since birth, birth frame = 1 */
#define PFCW_MSG_TRACK_STATE_AGE_FRAMES_OFFSET UINT32_C(32)
#define PFCW_MSG_TRACK_STATE_AGE_FRAMES_SIZE UINT32_C(4)
/* track_state hits (u32): frames with a measurement */
#define PFCW_MSG_TRACK_STATE_HITS_OFFSET UINT32_C(36)
#define PFCW_MSG_TRACK_STATE_HITS_SIZE UINT32_C(4)
/* track_state misses (u32): consecutive missed frames */
#define PFCW_MSG_TRACK_STATE_MISSES_OFFSET UINT32_C(40)
#define PFCW_MSG_TRACK_STATE_MISSES_SIZE UINT32_C(4)
/* track_state has_scale (u32): 1 = the scale-filter fields are valid */
#define PFCW_MSG_TRACK_STATE_HAS_SCALE_OFFSET UINT32_C(44)
#define PFCW_MSG_TRACK_STATE_HAS_SCALE_SIZE UINT32_C(4)
/* track_state x_m (s32): body x, the gap ahead, track_pos */
#define PFCW_MSG_TRACK_STATE_X_M_OFFSET UINT32_C(48)
#define PFCW_MSG_TRACK_STATE_X_M_SIZE UINT32_C(4)
/* track_state y_m (s32): body y (> 0 left), track_pos */
#define PFCW_MSG_TRACK_STATE_Y_M_OFFSET UINT32_C(52)
#define PFCW_MSG_TRACK_STATE_Y_M_SIZE UINT32_C(4)
/* track_state z_m (s32): body z, track_pos */
#define PFCW_MSG_TRACK_STATE_Z_M_OFFSET UINT32_C(56)
#define PFCW_MSG_TRACK_STATE_Z_M_SIZE UINT32_C(4)
/* track_state vx_mps (s32): dx/dt, track_speed */
#define PFCW_MSG_TRACK_STATE_VX_MPS_OFFSET UINT32_C(60)
#define PFCW_MSG_TRACK_STATE_VX_MPS_SIZE UINT32_C(4)
/* track_state ax_mps2 (s32): d2x/dt2, track_accel */
#define PFCW_MSG_TRACK_STATE_AX_MPS2_OFFSET UINT32_C(64)
#define PFCW_MSG_TRACK_STATE_AX_MPS2_SIZE UINT32_C(4)
/* track_state vy_mps (s32): dy/dt, track_speed */
#define PFCW_MSG_TRACK_STATE_VY_MPS_OFFSET UINT32_C(68)
#define PFCW_MSG_TRACK_STATE_VY_MPS_SIZE UINT32_C(4)
/* track_state yaw_rad (s32): lead's relative yaw, track_angle */
#define PFCW_MSG_TRACK_STATE_YAW_RAD_OFFSET UINT32_C(72)
#define PFCW_MSG_TRACK_STATE_YAW_RAD_SIZE UINT32_C(4)
/* track_state yaw_rate_rps (s32): its rate, track_angle */
#define PFCW_MSG_TRACK_STATE_YAW_RATE_RPS_OFFSET UINT32_C(76)
#define PFCW_MSG_TRACK_STATE_YAW_RATE_RPS_SIZE UINT32_C(4)
/* track_state var_x (s32): variance of x incl. the range bias budget, track_var (m^2) */
#define PFCW_MSG_TRACK_STATE_VAR_X_OFFSET UINT32_C(80)
#define PFCW_MSG_TRACK_STATE_VAR_X_SIZE UINT32_C(4)
/* track_state var_vx (s32): variance of vx, track_var (m^2/s^2) */
#define PFCW_MSG_TRACK_STATE_VAR_VX_OFFSET UINT32_C(84)
#define PFCW_MSG_TRACK_STATE_VAR_VX_SIZE UINT32_C(4)
/* track_state cov_x_vx (s32): covariance x-vx, track_var (m^2/s) */
#define PFCW_MSG_TRACK_STATE_COV_X_VX_OFFSET UINT32_C(88)
#define PFCW_MSG_TRACK_STATE_COV_X_VX_SIZE UINT32_C(4)
/* track_state var_ax (s32): variance of ax, track_var (m^2/s^4) */
#define PFCW_MSG_TRACK_STATE_VAR_AX_OFFSET UINT32_C(92)
#define PFCW_MSG_TRACK_STATE_VAR_AX_SIZE UINT32_C(4)
/* track_state var_y (s32): variance of y, track_var (m^2) */
#define PFCW_MSG_TRACK_STATE_VAR_Y_OFFSET UINT32_C(96)
#define PFCW_MSG_TRACK_STATE_VAR_Y_SIZE UINT32_C(4)
/* track_state var_yaw (s32): variance of yaw, track_angle_var (rad^2) */
#define PFCW_MSG_TRACK_STATE_VAR_YAW_OFFSET UINT32_C(100)
#define PFCW_MSG_TRACK_STATE_VAR_YAW_SIZE UINT32_C(4)
/* track_state yaw_score (s32): IPPE ambiguity evidence for the reported yaw, track_score (nats) */
#define PFCW_MSG_TRACK_STATE_YAW_SCORE_OFFSET UINT32_C(104)
#define PFCW_MSG_TRACK_STATE_YAW_SCORE_SIZE UINT32_C(4)
/* track_state camera_x_m (s32): body x of the camera that measured the widths, track_pos */
#define PFCW_MSG_TRACK_STATE_CAMERA_X_M_OFFSET UINT32_C(108)
#define PFCW_MSG_TRACK_STATE_CAMERA_X_M_SIZE UINT32_C(4)
/* track_state width_noise_px (s32): learnt width noise, track_px */
#define PFCW_MSG_TRACK_STATE_WIDTH_NOISE_PX_OFFSET UINT32_C(112)
#define PFCW_MSG_TRACK_STATE_WIDTH_NOISE_PX_SIZE UINT32_C(4)
/* track_state scale_rate_hz (s32): constant-velocity scale filter: closing rate to the camera, track_rate */
#define PFCW_MSG_TRACK_STATE_SCALE_RATE_HZ_OFFSET UINT32_C(116)
#define PFCW_MSG_TRACK_STATE_SCALE_RATE_HZ_SIZE UINT32_C(4)
/* track_state var_scale_rate (s32): its variance, track_rate_var */
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_RATE_OFFSET UINT32_C(120)
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_RATE_SIZE UINT32_C(4)
/* track_state scale_ca_rate_hz (s32): constant-acceleration scale filter: closing rate, track_rate */
#define PFCW_MSG_TRACK_STATE_SCALE_CA_RATE_HZ_OFFSET UINT32_C(124)
#define PFCW_MSG_TRACK_STATE_SCALE_CA_RATE_HZ_SIZE UINT32_C(4)
/* track_state var_scale_ca_rate (s32): its variance, track_rate_var */
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_CA_RATE_OFFSET UINT32_C(128)
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_CA_RATE_SIZE UINT32_C(4)
/* track_state scale_accel_hz2 (s32): closing acceleration over camera depth (1/s^2), track_rate */
#define PFCW_MSG_TRACK_STATE_SCALE_ACCEL_HZ2_OFFSET UINT32_C(132)
#define PFCW_MSG_TRACK_STATE_SCALE_ACCEL_HZ2_SIZE UINT32_C(4)
/* track_state var_scale_accel (s32): its variance, track_rate_var */
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_ACCEL_OFFSET UINT32_C(136)
#define PFCW_MSG_TRACK_STATE_VAR_SCALE_ACCEL_SIZE UINT32_C(4)
/* track_state cov_scale_ca_rate_accel (s32): covariance of the two, track_rate_var */
#define PFCW_MSG_TRACK_STATE_COV_SCALE_CA_RATE_ACCEL_OFFSET UINT32_C(140)
#define PFCW_MSG_TRACK_STATE_COV_SCALE_CA_RATE_ACCEL_SIZE UINT32_C(4)
/* message track_meas: one plate measurement (pfcw_plate_meas_t; golden PlateMeasurement) */
#define PFCW_MSG_TRACK_MEAS_BYTES UINT32_C(52)
/* track_meas key (u32): plate key id, 0 = unknown */
#define PFCW_MSG_TRACK_MEAS_KEY_OFFSET UINT32_C(0)
#define PFCW_MSG_TRACK_MEAS_KEY_SIZE UINT32_C(4)
/* track_meas n_cand (u32): IPPE candidates: 1 or 2 (cand1 unused with 1) */
#define PFCW_MSG_TRACK_MEAS_N_CAND_OFFSET UINT32_C(4)
#define PFCW_MSG_TRACK_MEAS_N_CAND_SIZE UINT32_C(4)
/* track_meas width_px (s32): image width of the plate, track_px (> 0) */
#define PFCW_MSG_TRACK_MEAS_WIDTH_PX_OFFSET UINT32_C(8)
#define PFCW_MSG_TRACK_MEAS_WIDTH_PX_SIZE UINT32_C(4)
/* track_meas cand0_tx_m (s32): candidate 0: plate centre in the camera frame, x, track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND0_TX_M_OFFSET UINT32_C(12)
#define PFCW_MSG_TRACK_MEAS_CAND0_TX_M_SIZE UINT32_C(4)
/* track_meas cand0_ty_m (s32): candidate 0: y, track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND0_TY_M_OFFSET UINT32_C(16)
#define PFCW_MSG_TRACK_MEAS_CAND0_TY_M_SIZE UINT32_C(4)
/* track_meas cand0_tz_m (s32): candidate 0: z (depth, > 0), track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND0_TZ_M_OFFSET UINT32_C(20)
#define PFCW_MSG_TRACK_MEAS_CAND0_TZ_M_SIZE UINT32_C(4)
/* track_meas cand0_yaw_rad (s32): candidate 0: the lead's yaw in the body frame, folded to [-pi/2, pi/2), track_angle */
#define PFCW_MSG_TRACK_MEAS_CAND0_YAW_RAD_OFFSET UINT32_C(24)
#define PFCW_MSG_TRACK_MEAS_CAND0_YAW_RAD_SIZE UINT32_C(4)
/* track_meas cand0_reproj_px (s32): candidate 0: RMS reprojection error, track_px (>= 0) */
#define PFCW_MSG_TRACK_MEAS_CAND0_REPROJ_PX_OFFSET UINT32_C(28)
#define PFCW_MSG_TRACK_MEAS_CAND0_REPROJ_PX_SIZE UINT32_C(4)
/* track_meas cand1_tx_m (s32): candidate 1: plate centre in the camera frame, x, track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND1_TX_M_OFFSET UINT32_C(32)
#define PFCW_MSG_TRACK_MEAS_CAND1_TX_M_SIZE UINT32_C(4)
/* track_meas cand1_ty_m (s32): candidate 1: y, track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND1_TY_M_OFFSET UINT32_C(36)
#define PFCW_MSG_TRACK_MEAS_CAND1_TY_M_SIZE UINT32_C(4)
/* track_meas cand1_tz_m (s32): candidate 1: z (depth, > 0), track_pos */
#define PFCW_MSG_TRACK_MEAS_CAND1_TZ_M_OFFSET UINT32_C(40)
#define PFCW_MSG_TRACK_MEAS_CAND1_TZ_M_SIZE UINT32_C(4)
/* track_meas cand1_yaw_rad (s32): candidate 1: the lead's yaw in the body frame, folded to [-pi/2, pi/2), track_angle */
#define PFCW_MSG_TRACK_MEAS_CAND1_YAW_RAD_OFFSET UINT32_C(44)
#define PFCW_MSG_TRACK_MEAS_CAND1_YAW_RAD_SIZE UINT32_C(4)
/* track_meas cand1_reproj_px (s32): candidate 1: RMS reprojection error, track_px (>= 0) */
#define PFCW_MSG_TRACK_MEAS_CAND1_REPROJ_PX_OFFSET UINT32_C(48)
#define PFCW_MSG_TRACK_MEAS_CAND1_REPROJ_PX_SIZE UINT32_C(4)
/* message track_config: tracker parameters and the camera (pfcw_track_config_t; golden TrackerConfig + Camera) */
#define PFCW_MSG_TRACK_CONFIG_BYTES UINT32_C(188)
/* track_config range_sigma_rel_at_ref (s32): golden TrackerConfig.range_sigma_rel_at_ref, track_ratio */
#define PFCW_MSG_TRACK_CONFIG_RANGE_SIGMA_REL_AT_REF_OFFSET UINT32_C(0)
#define PFCW_MSG_TRACK_CONFIG_RANGE_SIGMA_REL_AT_REF_SIZE UINT32_C(4)
/* track_config ref_range_m (s32): golden TrackerConfig.ref_range_m, track_pos */
#define PFCW_MSG_TRACK_CONFIG_REF_RANGE_M_OFFSET UINT32_C(4)
#define PFCW_MSG_TRACK_CONFIG_REF_RANGE_M_SIZE UINT32_C(4)
/* track_config range_sigma_min_m (s32): golden TrackerConfig.range_sigma_min_m, track_pos */
#define PFCW_MSG_TRACK_CONFIG_RANGE_SIGMA_MIN_M_OFFSET UINT32_C(8)
#define PFCW_MSG_TRACK_CONFIG_RANGE_SIGMA_MIN_M_SIZE UINT32_C(4)
/* track_config range_bias_sigmas (s32): golden TrackerConfig.range_bias_sigmas, track_gain */
#define PFCW_MSG_TRACK_CONFIG_RANGE_BIAS_SIGMAS_OFFSET UINT32_C(12)
#define PFCW_MSG_TRACK_CONFIG_RANGE_BIAS_SIGMAS_SIZE UINT32_C(4)
/* track_config bearing_sigma_rad (s32): golden TrackerConfig.bearing_sigma_rad, track_angle */
#define PFCW_MSG_TRACK_CONFIG_BEARING_SIGMA_RAD_OFFSET UINT32_C(16)
#define PFCW_MSG_TRACK_CONFIG_BEARING_SIGMA_RAD_SIZE UINT32_C(4)
/* track_config yaw_sigma_rad (s32): golden TrackerConfig.yaw_sigma_rad, track_angle */
#define PFCW_MSG_TRACK_CONFIG_YAW_SIGMA_RAD_OFFSET UINT32_C(20)
#define PFCW_MSG_TRACK_CONFIG_YAW_SIGMA_RAD_SIZE UINT32_C(4)
/* track_config yaw_ref_range_m (s32): golden TrackerConfig.yaw_ref_range_m, track_pos */
#define PFCW_MSG_TRACK_CONFIG_YAW_REF_RANGE_M_OFFSET UINT32_C(24)
#define PFCW_MSG_TRACK_CONFIG_YAW_REF_RANGE_M_SIZE UINT32_C(4)
/* track_config reproj_sigma_px (s32): golden TrackerConfig.reproj_sigma_px, track_px */
#define PFCW_MSG_TRACK_CONFIG_REPROJ_SIGMA_PX_OFFSET UINT32_C(28)
#define PFCW_MSG_TRACK_CONFIG_REPROJ_SIGMA_PX_SIZE UINT32_C(4)
/* track_config jerk_psd (s32): golden TrackerConfig.jerk_psd, track_gain (m^2/s^5) */
#define PFCW_MSG_TRACK_CONFIG_JERK_PSD_OFFSET UINT32_C(32)
#define PFCW_MSG_TRACK_CONFIG_JERK_PSD_SIZE UINT32_C(4)
/* track_config lateral_accel_psd (s32): golden TrackerConfig.lateral_accel_psd, track_gain (m^2/s^3) */
#define PFCW_MSG_TRACK_CONFIG_LATERAL_ACCEL_PSD_OFFSET UINT32_C(36)
#define PFCW_MSG_TRACK_CONFIG_LATERAL_ACCEL_PSD_SIZE UINT32_C(4)
/* track_config height_rate_psd (s32): golden TrackerConfig.height_rate_psd, track_gain (m^2/s) */
#define PFCW_MSG_TRACK_CONFIG_HEIGHT_RATE_PSD_OFFSET UINT32_C(40)
#define PFCW_MSG_TRACK_CONFIG_HEIGHT_RATE_PSD_SIZE UINT32_C(4)
/* track_config yaw_accel_psd (s32): golden TrackerConfig.yaw_accel_psd, track_angle (rad^2/s^3) */
#define PFCW_MSG_TRACK_CONFIG_YAW_ACCEL_PSD_OFFSET UINT32_C(44)
#define PFCW_MSG_TRACK_CONFIG_YAW_ACCEL_PSD_SIZE UINT32_C(4)
/* track_config init_speed_sigma_mps (s32): golden TrackerConfig.init_speed_sigma_mps, track_speed */
#define PFCW_MSG_TRACK_CONFIG_INIT_SPEED_SIGMA_MPS_OFFSET UINT32_C(48)
#define PFCW_MSG_TRACK_CONFIG_INIT_SPEED_SIGMA_MPS_SIZE UINT32_C(4)
/* track_config init_accel_sigma_mps2 (s32): golden TrackerConfig.init_accel_sigma_mps2, track_accel */
#define PFCW_MSG_TRACK_CONFIG_INIT_ACCEL_SIGMA_MPS2_OFFSET UINT32_C(52)
#define PFCW_MSG_TRACK_CONFIG_INIT_ACCEL_SIGMA_MPS2_SIZE UINT32_C(4)
/* track_config init_lateral_speed_sigma_mps (s32): golden TrackerConfig.init_lateral_speed_sigma_mps, track_speed */
#define PFCW_MSG_TRACK_CONFIG_INIT_LATERAL_SPEED_SIGMA_MPS_OFFSET UINT32_C(56)
#define PFCW_MSG_TRACK_CONFIG_INIT_LATERAL_SPEED_SIGMA_MPS_SIZE UINT32_C(4)
/* track_config init_yaw_rate_sigma_rps (s32): golden TrackerConfig.init_yaw_rate_sigma_rps, track_angle */
#define PFCW_MSG_TRACK_CONFIG_INIT_YAW_RATE_SIGMA_RPS_OFFSET UINT32_C(60)
#define PFCW_MSG_TRACK_CONFIG_INIT_YAW_RATE_SIGMA_RPS_SIZE UINT32_C(4)
/* track_config gate_chi2 (s32): golden TrackerConfig.gate_chi2, track_gain */
#define PFCW_MSG_TRACK_CONFIG_GATE_CHI2_OFFSET UINT32_C(64)
#define PFCW_MSG_TRACK_CONFIG_GATE_CHI2_SIZE UINT32_C(4)
/* track_config confirm_hits (u32): golden TrackerConfig.confirm_hits, M */
#define PFCW_MSG_TRACK_CONFIG_CONFIRM_HITS_OFFSET UINT32_C(68)
#define PFCW_MSG_TRACK_CONFIG_CONFIRM_HITS_SIZE UINT32_C(4)
/* track_config confirm_window (u32): golden TrackerConfig.confirm_window, N */
#define PFCW_MSG_TRACK_CONFIG_CONFIRM_WINDOW_OFFSET UINT32_C(72)
#define PFCW_MSG_TRACK_CONFIG_CONFIRM_WINDOW_SIZE UINT32_C(4)
/* track_config max_misses (u32): golden TrackerConfig.max_misses, K */
#define PFCW_MSG_TRACK_CONFIG_MAX_MISSES_OFFSET UINT32_C(76)
#define PFCW_MSG_TRACK_CONFIG_MAX_MISSES_SIZE UINT32_C(4)
/* track_config view_margin_px (s32): golden TrackerConfig.view_margin_px, track_px */
#define PFCW_MSG_TRACK_CONFIG_VIEW_MARGIN_PX_OFFSET UINT32_C(80)
#define PFCW_MSG_TRACK_CONFIG_VIEW_MARGIN_PX_SIZE UINT32_C(4)
/* track_config width_sigma_px (s32): golden TrackerConfig.width_sigma_px, track_px */
#define PFCW_MSG_TRACK_CONFIG_WIDTH_SIGMA_PX_OFFSET UINT32_C(84)
#define PFCW_MSG_TRACK_CONFIG_WIDTH_SIGMA_PX_SIZE UINT32_C(4)
/* track_config width_noise_prior_frames (u32): golden TrackerConfig.width_noise_prior_frames, frames */
#define PFCW_MSG_TRACK_CONFIG_WIDTH_NOISE_PRIOR_FRAMES_OFFSET UINT32_C(88)
#define PFCW_MSG_TRACK_CONFIG_WIDTH_NOISE_PRIOR_FRAMES_SIZE UINT32_C(4)
/* track_config width_noise_memory_frames (u32): golden TrackerConfig.width_noise_memory_frames, frames */
#define PFCW_MSG_TRACK_CONFIG_WIDTH_NOISE_MEMORY_FRAMES_OFFSET UINT32_C(92)
#define PFCW_MSG_TRACK_CONFIG_WIDTH_NOISE_MEMORY_FRAMES_SIZE UINT32_C(4)
/* track_config scale_cv_accel_psd (s32): golden TrackerConfig.scale_cv_accel_psd, track_gain (m^2/s^3) */
#define PFCW_MSG_TRACK_CONFIG_SCALE_CV_ACCEL_PSD_OFFSET UINT32_C(96)
#define PFCW_MSG_TRACK_CONFIG_SCALE_CV_ACCEL_PSD_SIZE UINT32_C(4)
/* track_config scale_jerk_psd (s32): golden TrackerConfig.scale_jerk_psd, track_gain (m^2/s^5) */
#define PFCW_MSG_TRACK_CONFIG_SCALE_JERK_PSD_OFFSET UINT32_C(100)
#define PFCW_MSG_TRACK_CONFIG_SCALE_JERK_PSD_SIZE UINT32_C(4)
/* track_config hyp_step_max (s32): golden TrackerConfig.hyp_step_max, track_score */
#define PFCW_MSG_TRACK_CONFIG_HYP_STEP_MAX_OFFSET UINT32_C(104)
#define PFCW_MSG_TRACK_CONFIG_HYP_STEP_MAX_SIZE UINT32_C(4)
/* track_config hyp_score_max (s32): golden TrackerConfig.hyp_score_max, track_score */
#define PFCW_MSG_TRACK_CONFIG_HYP_SCORE_MAX_OFFSET UINT32_C(108)
#define PFCW_MSG_TRACK_CONFIG_HYP_SCORE_MAX_SIZE UINT32_C(4)
/* track_config hyp_switch (s32): golden TrackerConfig.hyp_switch, track_score */
#define PFCW_MSG_TRACK_CONFIG_HYP_SWITCH_OFFSET UINT32_C(112)
#define PFCW_MSG_TRACK_CONFIG_HYP_SWITCH_SIZE UINT32_C(4)
/* track_config cam_r00 (s32): camera R_body_cam[0][0], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R00_OFFSET UINT32_C(116)
#define PFCW_MSG_TRACK_CONFIG_CAM_R00_SIZE UINT32_C(4)
/* track_config cam_r01 (s32): camera R_body_cam[0][1], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R01_OFFSET UINT32_C(120)
#define PFCW_MSG_TRACK_CONFIG_CAM_R01_SIZE UINT32_C(4)
/* track_config cam_r02 (s32): camera R_body_cam[0][2], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R02_OFFSET UINT32_C(124)
#define PFCW_MSG_TRACK_CONFIG_CAM_R02_SIZE UINT32_C(4)
/* track_config cam_r10 (s32): camera R_body_cam[1][0], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R10_OFFSET UINT32_C(128)
#define PFCW_MSG_TRACK_CONFIG_CAM_R10_SIZE UINT32_C(4)
/* track_config cam_r11 (s32): camera R_body_cam[1][1], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R11_OFFSET UINT32_C(132)
#define PFCW_MSG_TRACK_CONFIG_CAM_R11_SIZE UINT32_C(4)
/* track_config cam_r12 (s32): camera R_body_cam[1][2], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R12_OFFSET UINT32_C(136)
#define PFCW_MSG_TRACK_CONFIG_CAM_R12_SIZE UINT32_C(4)
/* track_config cam_r20 (s32): camera R_body_cam[2][0], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R20_OFFSET UINT32_C(140)
#define PFCW_MSG_TRACK_CONFIG_CAM_R20_SIZE UINT32_C(4)
/* track_config cam_r21 (s32): camera R_body_cam[2][1], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R21_OFFSET UINT32_C(144)
#define PFCW_MSG_TRACK_CONFIG_CAM_R21_SIZE UINT32_C(4)
/* track_config cam_r22 (s32): camera R_body_cam[2][2], track_ratio */
#define PFCW_MSG_TRACK_CONFIG_CAM_R22_OFFSET UINT32_C(148)
#define PFCW_MSG_TRACK_CONFIG_CAM_R22_SIZE UINT32_C(4)
/* track_config cam_t0 (s32): camera t_body_cam[0], track_pos */
#define PFCW_MSG_TRACK_CONFIG_CAM_T0_OFFSET UINT32_C(152)
#define PFCW_MSG_TRACK_CONFIG_CAM_T0_SIZE UINT32_C(4)
/* track_config cam_t1 (s32): camera t_body_cam[1], track_pos */
#define PFCW_MSG_TRACK_CONFIG_CAM_T1_OFFSET UINT32_C(156)
#define PFCW_MSG_TRACK_CONFIG_CAM_T1_SIZE UINT32_C(4)
/* track_config cam_t2 (s32): camera t_body_cam[2], track_pos */
#define PFCW_MSG_TRACK_CONFIG_CAM_T2_OFFSET UINT32_C(160)
#define PFCW_MSG_TRACK_CONFIG_CAM_T2_SIZE UINT32_C(4)
/* track_config cam_fx (s32): camera focal length x, track_px */
#define PFCW_MSG_TRACK_CONFIG_CAM_FX_OFFSET UINT32_C(164)
#define PFCW_MSG_TRACK_CONFIG_CAM_FX_SIZE UINT32_C(4)
/* track_config cam_fy (s32): track_px */
#define PFCW_MSG_TRACK_CONFIG_CAM_FY_OFFSET UINT32_C(168)
#define PFCW_MSG_TRACK_CONFIG_CAM_FY_SIZE UINT32_C(4)
/* track_config cam_cx (s32): track_px */
#define PFCW_MSG_TRACK_CONFIG_CAM_CX_OFFSET UINT32_C(172)
#define PFCW_MSG_TRACK_CONFIG_CAM_CX_SIZE UINT32_C(4)
/* track_config cam_cy (s32): track_px */
#define PFCW_MSG_TRACK_CONFIG_CAM_CY_OFFSET UINT32_C(176)
#define PFCW_MSG_TRACK_CONFIG_CAM_CY_SIZE UINT32_C(4)
/* track_config cam_width (u32): image width (px) */
#define PFCW_MSG_TRACK_CONFIG_CAM_WIDTH_OFFSET UINT32_C(180)
#define PFCW_MSG_TRACK_CONFIG_CAM_WIDTH_SIZE UINT32_C(4)
/* track_config cam_height (u32): image height (px) */
#define PFCW_MSG_TRACK_CONFIG_CAM_HEIGHT_OFFSET UINT32_C(184)
#define PFCW_MSG_TRACK_CONFIG_CAM_HEIGHT_SIZE UINT32_C(4)
/* message ttc_result: every TTC estimate of one track and the combined one (pfcw_ttc_result_t; golden TtcResult) */
#define PFCW_MSG_TTC_RESULT_BYTES UINT32_C(152)
/* ttc_result range_status (s32): (a) range / closing speed: ttc_status */
#define PFCW_MSG_TTC_RESULT_RANGE_STATUS_OFFSET UINT32_C(0)
#define PFCW_MSG_TTC_RESULT_RANGE_STATUS_SIZE UINT32_C(4)
/* ttc_result range_value_s (s32): (a) range / closing speed: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok */
#define PFCW_MSG_TTC_RESULT_RANGE_VALUE_S_OFFSET UINT32_C(4)
#define PFCW_MSG_TTC_RESULT_RANGE_VALUE_S_SIZE UINT32_C(4)
/* ttc_result range_sigma_s (s32): (a) range / closing speed: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok */
#define PFCW_MSG_TTC_RESULT_RANGE_SIGMA_S_OFFSET UINT32_C(8)
#define PFCW_MSG_TTC_RESULT_RANGE_SIGMA_S_SIZE UINT32_C(4)
/* ttc_result range_rate_hz (s32): (a) range / closing speed: closing rate, ttc_rate (0 without a rate) */
#define PFCW_MSG_TTC_RESULT_RANGE_RATE_HZ_OFFSET UINT32_C(12)
#define PFCW_MSG_TTC_RESULT_RANGE_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result range_rate_sigma_hz (s32): (a) range / closing speed: its 1-sigma, ttc_rate (only meaningful with has_rate) */
#define PFCW_MSG_TTC_RESULT_RANGE_RATE_SIGMA_HZ_OFFSET UINT32_C(16)
#define PFCW_MSG_TTC_RESULT_RANGE_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result range_has_rate (u32): (a) range / closing speed: 1 = the rate is a measurement usable for fusion (ok or no_closing) */
#define PFCW_MSG_TTC_RESULT_RANGE_HAS_RATE_OFFSET UINT32_C(20)
#define PFCW_MSG_TTC_RESULT_RANGE_HAS_RATE_SIZE UINT32_C(4)
/* ttc_result scale_status (s32): (b) scale change, referred to the body origin: ttc_status */
#define PFCW_MSG_TTC_RESULT_SCALE_STATUS_OFFSET UINT32_C(24)
#define PFCW_MSG_TTC_RESULT_SCALE_STATUS_SIZE UINT32_C(4)
/* ttc_result scale_value_s (s32): (b) scale change, referred to the body origin: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok */
#define PFCW_MSG_TTC_RESULT_SCALE_VALUE_S_OFFSET UINT32_C(28)
#define PFCW_MSG_TTC_RESULT_SCALE_VALUE_S_SIZE UINT32_C(4)
/* ttc_result scale_sigma_s (s32): (b) scale change, referred to the body origin: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok */
#define PFCW_MSG_TTC_RESULT_SCALE_SIGMA_S_OFFSET UINT32_C(32)
#define PFCW_MSG_TTC_RESULT_SCALE_SIGMA_S_SIZE UINT32_C(4)
/* ttc_result scale_rate_hz (s32): (b) scale change, referred to the body origin: closing rate, ttc_rate (0 without a rate) */
#define PFCW_MSG_TTC_RESULT_SCALE_RATE_HZ_OFFSET UINT32_C(36)
#define PFCW_MSG_TTC_RESULT_SCALE_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result scale_rate_sigma_hz (s32): (b) scale change, referred to the body origin: its 1-sigma, ttc_rate (only meaningful with has_rate) */
#define PFCW_MSG_TTC_RESULT_SCALE_RATE_SIGMA_HZ_OFFSET UINT32_C(40)
#define PFCW_MSG_TTC_RESULT_SCALE_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result scale_has_rate (u32): (b) scale change, referred to the body origin: 1 = the rate is a measurement usable for fusion (ok or no_closing) */
#define PFCW_MSG_TTC_RESULT_SCALE_HAS_RATE_OFFSET UINT32_C(44)
#define PFCW_MSG_TTC_RESULT_SCALE_HAS_RATE_SIZE UINT32_C(4)
/* ttc_result fused_status (s32): (a) and (b) fused: ttc_status */
#define PFCW_MSG_TTC_RESULT_FUSED_STATUS_OFFSET UINT32_C(48)
#define PFCW_MSG_TTC_RESULT_FUSED_STATUS_SIZE UINT32_C(4)
/* ttc_result fused_value_s (s32): (a) and (b) fused: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok */
#define PFCW_MSG_TTC_RESULT_FUSED_VALUE_S_OFFSET UINT32_C(52)
#define PFCW_MSG_TTC_RESULT_FUSED_VALUE_S_SIZE UINT32_C(4)
/* ttc_result fused_sigma_s (s32): (a) and (b) fused: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok */
#define PFCW_MSG_TTC_RESULT_FUSED_SIGMA_S_OFFSET UINT32_C(56)
#define PFCW_MSG_TTC_RESULT_FUSED_SIGMA_S_SIZE UINT32_C(4)
/* ttc_result fused_rate_hz (s32): (a) and (b) fused: closing rate, ttc_rate (0 without a rate) */
#define PFCW_MSG_TTC_RESULT_FUSED_RATE_HZ_OFFSET UINT32_C(60)
#define PFCW_MSG_TTC_RESULT_FUSED_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result fused_rate_sigma_hz (s32): (a) and (b) fused: its 1-sigma, ttc_rate (only meaningful with has_rate) */
#define PFCW_MSG_TTC_RESULT_FUSED_RATE_SIGMA_HZ_OFFSET UINT32_C(64)
#define PFCW_MSG_TTC_RESULT_FUSED_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result fused_has_rate (u32): (a) and (b) fused: 1 = the rate is a measurement usable for fusion (ok or no_closing) */
#define PFCW_MSG_TTC_RESULT_FUSED_HAS_RATE_OFFSET UINT32_C(68)
#define PFCW_MSG_TTC_RESULT_FUSED_HAS_RATE_SIZE UINT32_C(4)
/* ttc_result enhanced_status (s32): (c) enhanced TTC: ttc_status */
#define PFCW_MSG_TTC_RESULT_ENHANCED_STATUS_OFFSET UINT32_C(72)
#define PFCW_MSG_TTC_RESULT_ENHANCED_STATUS_SIZE UINT32_C(4)
/* ttc_result enhanced_value_s (s32): (c) enhanced TTC: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok */
#define PFCW_MSG_TTC_RESULT_ENHANCED_VALUE_S_OFFSET UINT32_C(76)
#define PFCW_MSG_TTC_RESULT_ENHANCED_VALUE_S_SIZE UINT32_C(4)
/* ttc_result enhanced_sigma_s (s32): (c) enhanced TTC: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok */
#define PFCW_MSG_TTC_RESULT_ENHANCED_SIGMA_S_OFFSET UINT32_C(80)
#define PFCW_MSG_TTC_RESULT_ENHANCED_SIGMA_S_SIZE UINT32_C(4)
/* ttc_result enhanced_rate_hz (s32): (c) enhanced TTC: closing rate, ttc_rate (0 without a rate) */
#define PFCW_MSG_TTC_RESULT_ENHANCED_RATE_HZ_OFFSET UINT32_C(84)
#define PFCW_MSG_TTC_RESULT_ENHANCED_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result enhanced_rate_sigma_hz (s32): (c) enhanced TTC: its 1-sigma, ttc_rate (only meaningful with has_rate) */
#define PFCW_MSG_TTC_RESULT_ENHANCED_RATE_SIGMA_HZ_OFFSET UINT32_C(88)
#define PFCW_MSG_TTC_RESULT_ENHANCED_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result enhanced_has_rate (u32): (c) enhanced TTC: 1 = the rate is a measurement usable for fusion (ok or no_closing) */
#define PFCW_MSG_TTC_RESULT_ENHANCED_HAS_RATE_OFFSET UINT32_C(92)
#define PFCW_MSG_TTC_RESULT_ENHANCED_HAS_RATE_SIZE UINT32_C(4)
/* ttc_result best_status (s32): the combination rule's choice: ttc_status */
#define PFCW_MSG_TTC_RESULT_BEST_STATUS_OFFSET UINT32_C(96)
#define PFCW_MSG_TTC_RESULT_BEST_STATUS_SIZE UINT32_C(4)
/* ttc_result best_value_s (s32): the combination rule's choice: TTC, ttc_time; PFCW_TTC_TIME_INF unless status is ok */
#define PFCW_MSG_TTC_RESULT_BEST_VALUE_S_OFFSET UINT32_C(100)
#define PFCW_MSG_TTC_RESULT_BEST_VALUE_S_SIZE UINT32_C(4)
/* ttc_result best_sigma_s (s32): the combination rule's choice: 1-sigma of the TTC, ttc_time; PFCW_TTC_TIME_INF unless ok */
#define PFCW_MSG_TTC_RESULT_BEST_SIGMA_S_OFFSET UINT32_C(104)
#define PFCW_MSG_TTC_RESULT_BEST_SIGMA_S_SIZE UINT32_C(4)
/* ttc_result best_rate_hz (s32): the combination rule's choice: closing rate, ttc_rate (0 without a rate) */
#define PFCW_MSG_TTC_RESULT_BEST_RATE_HZ_OFFSET UINT32_C(108)
#define PFCW_MSG_TTC_RESULT_BEST_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result best_rate_sigma_hz (s32): the combination rule's choice: its 1-sigma, ttc_rate (only meaningful with has_rate) */
#define PFCW_MSG_TTC_RESULT_BEST_RATE_SIGMA_HZ_OFFSET UINT32_C(112)
#define PFCW_MSG_TTC_RESULT_BEST_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result best_has_rate (u32): the combination rule's choice: 1 = the rate is a measurement usable for fusion (ok or no_closing) */
#define PFCW_MSG_TTC_RESULT_BEST_HAS_RATE_OFFSET UINT32_C(116)
#define PFCW_MSG_TTC_RESULT_BEST_HAS_RATE_SIZE UINT32_C(4)
/* ttc_result accel_significant (u32): 1 = |A| > accel_significance_sigma x its sigma */
#define PFCW_MSG_TTC_RESULT_ACCEL_SIGNIFICANT_OFFSET UINT32_C(120)
#define PFCW_MSG_TTC_RESULT_ACCEL_SIGNIFICANT_SIZE UINT32_C(4)
/* ttc_result accel_known (u32): 1 = accel_over_range and its sigma are estimates (else 0 and unknown) */
#define PFCW_MSG_TTC_RESULT_ACCEL_KNOWN_OFFSET UINT32_C(124)
#define PFCW_MSG_TTC_RESULT_ACCEL_KNOWN_SIZE UINT32_C(4)
/* ttc_result accel_over_range_hz2 (s32): A = closing acceleration / range, ttc_rate (1/s^2) */
#define PFCW_MSG_TTC_RESULT_ACCEL_OVER_RANGE_HZ2_OFFSET UINT32_C(128)
#define PFCW_MSG_TTC_RESULT_ACCEL_OVER_RANGE_HZ2_SIZE UINT32_C(4)
/* ttc_result accel_over_range_sigma_hz2 (s32): its 1-sigma, ttc_rate */
#define PFCW_MSG_TTC_RESULT_ACCEL_OVER_RANGE_SIGMA_HZ2_OFFSET UINT32_C(132)
#define PFCW_MSG_TTC_RESULT_ACCEL_OVER_RANGE_SIGMA_HZ2_SIZE UINT32_C(4)
/* ttc_result closing_rate_known (u32): 1 = closing_rate_hz and its sigma are estimates */
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_KNOWN_OFFSET UINT32_C(136)
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_KNOWN_SIZE UINT32_C(4)
/* ttc_result closing_rate_hz (s32): closing speed / range of the model best uses, ttc_rate */
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_HZ_OFFSET UINT32_C(140)
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_HZ_SIZE UINT32_C(4)
/* ttc_result closing_rate_sigma_hz (s32): its 1-sigma, ttc_rate */
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_SIGMA_HZ_OFFSET UINT32_C(144)
#define PFCW_MSG_TTC_RESULT_CLOSING_RATE_SIGMA_HZ_SIZE UINT32_C(4)
/* ttc_result flags (u32): fx_status sticky flags raised while computing */
#define PFCW_MSG_TTC_RESULT_FLAGS_OFFSET UINT32_C(148)
#define PFCW_MSG_TTC_RESULT_FLAGS_SIZE UINT32_C(4)
/* message ttc_config: TTC parameters in fixed point (pfcw_ttc_config_t; golden TtcConfig) */
#define PFCW_MSG_TTC_CONFIG_BYTES UINT32_C(16)
/* ttc_config max_ttc_s (s32): longer TTCs are NO_CLOSING, ttc_time; (0, TTC_MAX_TTC_LIMIT_S] */
#define PFCW_MSG_TTC_CONFIG_MAX_TTC_S_OFFSET UINT32_C(0)
#define PFCW_MSG_TTC_CONFIG_MAX_TTC_S_SIZE UINT32_C(4)
/* ttc_config accel_significance_sigma (s32): ttc_gain */
#define PFCW_MSG_TTC_CONFIG_ACCEL_SIGNIFICANCE_SIGMA_OFFSET UINT32_C(4)
#define PFCW_MSG_TTC_CONFIG_ACCEL_SIGNIFICANCE_SIGMA_SIZE UINT32_C(4)
/* ttc_config use_range (u32): 1 = fuse the range TTC */
#define PFCW_MSG_TTC_CONFIG_USE_RANGE_OFFSET UINT32_C(8)
#define PFCW_MSG_TTC_CONFIG_USE_RANGE_SIZE UINT32_C(4)
/* ttc_config use_scale (u32): 1 = fuse the scale TTC and use the constant-acceleration scale filter */
#define PFCW_MSG_TTC_CONFIG_USE_SCALE_OFFSET UINT32_C(12)
#define PFCW_MSG_TTC_CONFIG_USE_SCALE_SIZE UINT32_C(4)
/* message warn_output: the warning stage's output per tick (pfcw_warn_output_t; golden WarnOutput), what the HMI encoder reads */
#define PFCW_MSG_WARN_OUTPUT_BYTES UINT32_C(88)
/* warn_output time_us (s64): tick time (us) */
#define PFCW_MSG_WARN_OUTPUT_TIME_US_OFFSET UINT32_C(0)
#define PFCW_MSG_WARN_OUTPUT_TIME_US_SIZE UINT32_C(8)
/* warn_output level (u32): warn_level */
#define PFCW_MSG_WARN_OUTPUT_LEVEL_OFFSET UINT32_C(8)
#define PFCW_MSG_WARN_OUTPUT_LEVEL_SIZE UINT32_C(4)
/* warn_output reason (u32): warn_reason */
#define PFCW_MSG_WARN_OUTPUT_REASON_OFFSET UINT32_C(12)
#define PFCW_MSG_WARN_OUTPUT_REASON_SIZE UINT32_C(4)
/* warn_output held (u32): 1 = the level is kept only by its minimum hold time */
#define PFCW_MSG_WARN_OUTPUT_HELD_OFFSET UINT32_C(16)
#define PFCW_MSG_WARN_OUTPUT_HELD_SIZE UINT32_C(4)
/* warn_output track_id (u32): 0 = no track considered */
#define PFCW_MSG_WARN_OUTPUT_TRACK_ID_OFFSET UINT32_C(20)
#define PFCW_MSG_WARN_OUTPUT_TRACK_ID_SIZE UINT32_C(4)
/* warn_output in_path (u32): 1 = the track is in the own path */
#define PFCW_MSG_WARN_OUTPUT_IN_PATH_OFFSET UINT32_C(24)
#define PFCW_MSG_WARN_OUTPUT_IN_PATH_SIZE UINT32_C(4)
/* warn_output ttc_valid (u32): 1 = ttc_s is a valid TTC */
#define PFCW_MSG_WARN_OUTPUT_TTC_VALID_OFFSET UINT32_C(28)
#define PFCW_MSG_WARN_OUTPUT_TTC_VALID_SIZE UINT32_C(4)
/* warn_output ttc_s (s32): best TTC, ttc_time; PFCW_TTC_TIME_INF when not valid */
#define PFCW_MSG_WARN_OUTPUT_TTC_S_OFFSET UINT32_C(32)
#define PFCW_MSG_WARN_OUTPUT_TTC_S_SIZE UINT32_C(4)
/* warn_output range_m (s32): track range |x|, track_pos; PFCW_WARN_METRIC_INF without a track */
#define PFCW_MSG_WARN_OUTPUT_RANGE_M_OFFSET UINT32_C(36)
#define PFCW_MSG_WARN_OUTPUT_RANGE_M_SIZE UINT32_C(4)
/* warn_output closing_speed_mps (s32): track closing speed, track_speed; 0 without a track */
#define PFCW_MSG_WARN_OUTPUT_CLOSING_SPEED_MPS_OFFSET UINT32_C(40)
#define PFCW_MSG_WARN_OUTPUT_CLOSING_SPEED_MPS_SIZE UINT32_C(4)
/* warn_output metrics_valid (u32): 1 = the metrics were evaluated (else they are 0 and no rule was tested) */
#define PFCW_MSG_WARN_OUTPUT_METRICS_VALID_OFFSET UINT32_C(44)
#define PFCW_MSG_WARN_OUTPUT_METRICS_VALID_SIZE UINT32_C(4)
/* warn_output metric_ttc (s32): confident ttc, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_OFFSET UINT32_C(48)
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_SIZE UINT32_C(4)
/* warn_output metric_ttc_range (s32): confident ttc_range, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_RANGE_OFFSET UINT32_C(52)
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_RANGE_SIZE UINT32_C(4)
/* warn_output metric_ttc_scale (s32): confident ttc_scale, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_SCALE_OFFSET UINT32_C(56)
#define PFCW_MSG_WARN_OUTPUT_METRIC_TTC_SCALE_SIZE UINT32_C(4)
/* warn_output metric_ettc (s32): confident ettc, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_ETTC_OFFSET UINT32_C(60)
#define PFCW_MSG_WARN_OUTPUT_METRIC_ETTC_SIZE UINT32_C(4)
/* warn_output metric_berkeley_w (s32): confident berkeley_w, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_BERKELEY_W_OFFSET UINT32_C(64)
#define PFCW_MSG_WARN_OUTPUT_METRIC_BERKELEY_W_SIZE UINT32_C(4)
/* warn_output metric_iso_decel_g (s32): confident iso_decel_g, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_ISO_DECEL_G_OFFSET UINT32_C(68)
#define PFCW_MSG_WARN_OUTPUT_METRIC_ISO_DECEL_G_SIZE UINT32_C(4)
/* warn_output metric_mazda_margin_m (s32): confident mazda_margin_m, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_MAZDA_MARGIN_M_OFFSET UINT32_C(72)
#define PFCW_MSG_WARN_OUTPUT_METRIC_MAZDA_MARGIN_M_SIZE UINT32_C(4)
/* warn_output metric_honda_margin_m (s32): confident honda_margin_m, warn_metric (+-PFCW_WARN_METRIC_INF = +-inf) */
#define PFCW_MSG_WARN_OUTPUT_METRIC_HONDA_MARGIN_M_OFFSET UINT32_C(76)
#define PFCW_MSG_WARN_OUTPUT_METRIC_HONDA_MARGIN_M_SIZE UINT32_C(4)
/* warn_output flags (u32): fx_status sticky flags raised while computing */
#define PFCW_MSG_WARN_OUTPUT_FLAGS_OFFSET UINT32_C(80)
#define PFCW_MSG_WARN_OUTPUT_FLAGS_SIZE UINT32_C(4)
/* warn_output reserved (u32): 0 */
#define PFCW_MSG_WARN_OUTPUT_RESERVED_OFFSET UINT32_C(84)
#define PFCW_MSG_WARN_OUTPUT_RESERVED_SIZE UINT32_C(4)
/* message warn_own_motion: own motion from CAN (pfcw_own_motion_t; golden OwnMotion) */
#define PFCW_MSG_WARN_OWN_MOTION_BYTES UINT32_C(12)
/* warn_own_motion speed_mps (s32): own speed, warn_speed (>= 0) */
#define PFCW_MSG_WARN_OWN_MOTION_SPEED_MPS_OFFSET UINT32_C(0)
#define PFCW_MSG_WARN_OWN_MOTION_SPEED_MPS_SIZE UINT32_C(4)
/* warn_own_motion yaw_rate_rps (s32): yaw rate (> 0 turning left), warn_yaw_rate */
#define PFCW_MSG_WARN_OWN_MOTION_YAW_RATE_RPS_OFFSET UINT32_C(4)
#define PFCW_MSG_WARN_OWN_MOTION_YAW_RATE_RPS_SIZE UINT32_C(4)
/* warn_own_motion accel_mps2 (s32): longitudinal acceleration, warn_accel */
#define PFCW_MSG_WARN_OWN_MOTION_ACCEL_MPS2_OFFSET UINT32_C(8)
#define PFCW_MSG_WARN_OWN_MOTION_ACCEL_MPS2_SIZE UINT32_C(4)
/* message warn_health: camera health (pfcw_camera_health_t; golden CameraHealth) */
#define PFCW_MSG_WARN_HEALTH_BYTES UINT32_C(12)
/* warn_health frame_received (u32): 1 = a new camera frame arrived since the last update */
#define PFCW_MSG_WARN_HEALTH_FRAME_RECEIVED_OFFSET UINT32_C(0)
#define PFCW_MSG_WARN_HEALTH_FRAME_RECEIVED_SIZE UINT32_C(4)
/* warn_health frame_frozen (u32): 1 = that frame is identical to its predecessor */
#define PFCW_MSG_WARN_HEALTH_FRAME_FROZEN_OFFSET UINT32_C(4)
#define PFCW_MSG_WARN_HEALTH_FRAME_FROZEN_SIZE UINT32_C(4)
/* warn_health measurement_plausible (u32): 1 = the caller's own plausibility verdict on the frame's measurements */
#define PFCW_MSG_WARN_HEALTH_MEASUREMENT_PLAUSIBLE_OFFSET UINT32_C(8)
#define PFCW_MSG_WARN_HEALTH_MEASUREMENT_PLAUSIBLE_SIZE UINT32_C(4)
/* message warn_config: warning parameters in fixed point (pfcw_warn_config_t; golden WarnConfig) */
#define PFCW_MSG_WARN_CONFIG_BYTES UINT32_C(252)
/* warn_config mazda_a1_mps2 (s32): Mazda a1_mps2, warn_param */
#define PFCW_MSG_WARN_CONFIG_MAZDA_A1_MPS2_OFFSET UINT32_C(0)
#define PFCW_MSG_WARN_CONFIG_MAZDA_A1_MPS2_SIZE UINT32_C(4)
/* warn_config mazda_a2_mps2 (s32): Mazda a2_mps2, warn_param */
#define PFCW_MSG_WARN_CONFIG_MAZDA_A2_MPS2_OFFSET UINT32_C(4)
#define PFCW_MSG_WARN_CONFIG_MAZDA_A2_MPS2_SIZE UINT32_C(4)
/* warn_config mazda_tau1_s (s32): Mazda tau1_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_MAZDA_TAU1_S_OFFSET UINT32_C(8)
#define PFCW_MSG_WARN_CONFIG_MAZDA_TAU1_S_SIZE UINT32_C(4)
/* warn_config mazda_tau2_s (s32): Mazda tau2_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_MAZDA_TAU2_S_OFFSET UINT32_C(12)
#define PFCW_MSG_WARN_CONFIG_MAZDA_TAU2_S_SIZE UINT32_C(4)
/* warn_config mazda_d0_m (s32): Mazda d0_m, warn_param */
#define PFCW_MSG_WARN_CONFIG_MAZDA_D0_M_OFFSET UINT32_C(16)
#define PFCW_MSG_WARN_CONFIG_MAZDA_D0_M_SIZE UINT32_C(4)
/* warn_config honda_warn_gain_s (s32): Honda warn_gain_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_WARN_GAIN_S_OFFSET UINT32_C(20)
#define PFCW_MSG_WARN_CONFIG_HONDA_WARN_GAIN_S_SIZE UINT32_C(4)
/* warn_config honda_warn_offset_m (s32): Honda warn_offset_m, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_WARN_OFFSET_M_OFFSET UINT32_C(24)
#define PFCW_MSG_WARN_CONFIG_HONDA_WARN_OFFSET_M_SIZE UINT32_C(4)
/* warn_config honda_tau1_s (s32): Honda tau1_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_TAU1_S_OFFSET UINT32_C(28)
#define PFCW_MSG_WARN_CONFIG_HONDA_TAU1_S_SIZE UINT32_C(4)
/* warn_config honda_tau2_s (s32): Honda tau2_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_TAU2_S_OFFSET UINT32_C(32)
#define PFCW_MSG_WARN_CONFIG_HONDA_TAU2_S_SIZE UINT32_C(4)
/* warn_config honda_a1_mps2 (s32): Honda a1_mps2, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_A1_MPS2_OFFSET UINT32_C(36)
#define PFCW_MSG_WARN_CONFIG_HONDA_A1_MPS2_SIZE UINT32_C(4)
/* warn_config honda_a2_mps2 (s32): Honda a2_mps2, warn_param */
#define PFCW_MSG_WARN_CONFIG_HONDA_A2_MPS2_OFFSET UINT32_C(40)
#define PFCW_MSG_WARN_CONFIG_HONDA_A2_MPS2_SIZE UINT32_C(4)
/* warn_config berkeley_a_mps2 (s32): Berkeley a_mps2, warn_param */
#define PFCW_MSG_WARN_CONFIG_BERKELEY_A_MPS2_OFFSET UINT32_C(44)
#define PFCW_MSG_WARN_CONFIG_BERKELEY_A_MPS2_SIZE UINT32_C(4)
/* warn_config berkeley_tau_s (s32): Berkeley tau_s, warn_param */
#define PFCW_MSG_WARN_CONFIG_BERKELEY_TAU_S_OFFSET UINT32_C(48)
#define PFCW_MSG_WARN_CONFIG_BERKELEY_TAU_S_SIZE UINT32_C(4)
/* warn_config berkeley_d0_m (s32): Berkeley d0_m, warn_param */
#define PFCW_MSG_WARN_CONFIG_BERKELEY_D0_M_OFFSET UINT32_C(52)
#define PFCW_MSG_WARN_CONFIG_BERKELEY_D0_M_SIZE UINT32_C(4)
/* warn_config berkeley_braking_model (u32): warn_braking_model */
#define PFCW_MSG_WARN_CONFIG_BERKELEY_BRAKING_MODEL_OFFSET UINT32_C(56)
#define PFCW_MSG_WARN_CONFIG_BERKELEY_BRAKING_MODEL_SIZE UINT32_C(4)
/* warn_config iso_reaction_time_s (s32): ISO reaction time, warn_param */
#define PFCW_MSG_WARN_CONFIG_ISO_REACTION_TIME_S_OFFSET UINT32_C(60)
#define PFCW_MSG_WARN_CONFIG_ISO_REACTION_TIME_S_SIZE UINT32_C(4)
/* warn_config g_mps2 (s32): standard gravity (golden.warn.config.G_MPS2), warn_param */
#define PFCW_MSG_WARN_CONFIG_G_MPS2_OFFSET UINT32_C(64)
#define PFCW_MSG_WARN_CONFIG_G_MPS2_SIZE UINT32_C(4)
/* warn_config confidence_sigmas (s32): k of the confidence bounds, warn_param */
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_SIGMAS_OFFSET UINT32_C(68)
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_SIGMAS_SIZE UINT32_C(4)
/* warn_config confidence_max_ttc_sigma_s (s32): largest TTC sigma a rule may fire on, ttc_time */
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_MAX_TTC_SIGMA_S_OFFSET UINT32_C(72)
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_MAX_TTC_SIGMA_S_SIZE UINT32_C(4)
/* warn_config confidence_min_track_age_us (s32): no rule on a younger track (us) */
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_MIN_TRACK_AGE_US_OFFSET UINT32_C(76)
#define PFCW_MSG_WARN_CONFIG_CONFIDENCE_MIN_TRACK_AGE_US_SIZE UINT32_C(4)
/* warn_config in_path_lane_half_width_m (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_IN_PATH_LANE_HALF_WIDTH_M_OFFSET UINT32_C(80)
#define PFCW_MSG_WARN_CONFIG_IN_PATH_LANE_HALF_WIDTH_M_SIZE UINT32_C(4)
/* warn_config in_path_min_speed_mps (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_IN_PATH_MIN_SPEED_MPS_OFFSET UINT32_C(84)
#define PFCW_MSG_WARN_CONFIG_IN_PATH_MIN_SPEED_MPS_SIZE UINT32_C(4)
/* warn_config preliminary_n_rules (u32): rules of the preliminary level in use (<= WARN_MAX_RULES) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_N_RULES_OFFSET UINT32_C(88)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_N_RULES_SIZE UINT32_C(4)
/* warn_config preliminary_hold_us (s32): preliminary minimum hold (us) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_HOLD_US_OFFSET UINT32_C(92)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_HOLD_US_SIZE UINT32_C(4)
/* warn_config preliminary_rule0_metric (u32): preliminary rule 0: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_METRIC_OFFSET UINT32_C(96)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_METRIC_SIZE UINT32_C(4)
/* warn_config preliminary_rule0_enter (s32): preliminary rule 0: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_ENTER_OFFSET UINT32_C(100)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_ENTER_SIZE UINT32_C(4)
/* warn_config preliminary_rule0_leave (s32): preliminary rule 0: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_LEAVE_OFFSET UINT32_C(104)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE0_LEAVE_SIZE UINT32_C(4)
/* warn_config preliminary_rule1_metric (u32): preliminary rule 1: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_METRIC_OFFSET UINT32_C(108)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_METRIC_SIZE UINT32_C(4)
/* warn_config preliminary_rule1_enter (s32): preliminary rule 1: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_ENTER_OFFSET UINT32_C(112)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_ENTER_SIZE UINT32_C(4)
/* warn_config preliminary_rule1_leave (s32): preliminary rule 1: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_LEAVE_OFFSET UINT32_C(116)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE1_LEAVE_SIZE UINT32_C(4)
/* warn_config preliminary_rule2_metric (u32): preliminary rule 2: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_METRIC_OFFSET UINT32_C(120)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_METRIC_SIZE UINT32_C(4)
/* warn_config preliminary_rule2_enter (s32): preliminary rule 2: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_ENTER_OFFSET UINT32_C(124)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_ENTER_SIZE UINT32_C(4)
/* warn_config preliminary_rule2_leave (s32): preliminary rule 2: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_LEAVE_OFFSET UINT32_C(128)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE2_LEAVE_SIZE UINT32_C(4)
/* warn_config preliminary_rule3_metric (u32): preliminary rule 3: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_METRIC_OFFSET UINT32_C(132)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_METRIC_SIZE UINT32_C(4)
/* warn_config preliminary_rule3_enter (s32): preliminary rule 3: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_ENTER_OFFSET UINT32_C(136)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_ENTER_SIZE UINT32_C(4)
/* warn_config preliminary_rule3_leave (s32): preliminary rule 3: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_LEAVE_OFFSET UINT32_C(140)
#define PFCW_MSG_WARN_CONFIG_PRELIMINARY_RULE3_LEAVE_SIZE UINT32_C(4)
/* warn_config collision_n_rules (u32): rules of the collision level in use (<= WARN_MAX_RULES) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_N_RULES_OFFSET UINT32_C(144)
#define PFCW_MSG_WARN_CONFIG_COLLISION_N_RULES_SIZE UINT32_C(4)
/* warn_config collision_hold_us (s32): collision minimum hold (us) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_HOLD_US_OFFSET UINT32_C(148)
#define PFCW_MSG_WARN_CONFIG_COLLISION_HOLD_US_SIZE UINT32_C(4)
/* warn_config collision_rule0_metric (u32): collision rule 0: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_METRIC_OFFSET UINT32_C(152)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_METRIC_SIZE UINT32_C(4)
/* warn_config collision_rule0_enter (s32): collision rule 0: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_ENTER_OFFSET UINT32_C(156)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_ENTER_SIZE UINT32_C(4)
/* warn_config collision_rule0_leave (s32): collision rule 0: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_LEAVE_OFFSET UINT32_C(160)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE0_LEAVE_SIZE UINT32_C(4)
/* warn_config collision_rule1_metric (u32): collision rule 1: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_METRIC_OFFSET UINT32_C(164)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_METRIC_SIZE UINT32_C(4)
/* warn_config collision_rule1_enter (s32): collision rule 1: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_ENTER_OFFSET UINT32_C(168)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_ENTER_SIZE UINT32_C(4)
/* warn_config collision_rule1_leave (s32): collision rule 1: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_LEAVE_OFFSET UINT32_C(172)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE1_LEAVE_SIZE UINT32_C(4)
/* warn_config collision_rule2_metric (u32): collision rule 2: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_METRIC_OFFSET UINT32_C(176)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_METRIC_SIZE UINT32_C(4)
/* warn_config collision_rule2_enter (s32): collision rule 2: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_ENTER_OFFSET UINT32_C(180)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_ENTER_SIZE UINT32_C(4)
/* warn_config collision_rule2_leave (s32): collision rule 2: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_LEAVE_OFFSET UINT32_C(184)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE2_LEAVE_SIZE UINT32_C(4)
/* warn_config collision_rule3_metric (u32): collision rule 3: warn_reason (a metric) */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_METRIC_OFFSET UINT32_C(188)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_METRIC_SIZE UINT32_C(4)
/* warn_config collision_rule3_enter (s32): collision rule 3: fires beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_ENTER_OFFSET UINT32_C(192)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_ENTER_SIZE UINT32_C(4)
/* warn_config collision_rule3_leave (s32): collision rule 3: lets go beyond this, warn_metric */
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_LEAVE_OFFSET UINT32_C(196)
#define PFCW_MSG_WARN_CONFIG_COLLISION_RULE3_LEAVE_SIZE UINT32_C(4)
/* warn_config fault_frame_timeout_us (s32): FAULT when no frame for this long (us) */
#define PFCW_MSG_WARN_CONFIG_FAULT_FRAME_TIMEOUT_US_OFFSET UINT32_C(200)
#define PFCW_MSG_WARN_CONFIG_FAULT_FRAME_TIMEOUT_US_SIZE UINT32_C(4)
/* warn_config fault_frozen_frames (u32): FAULT after this many frozen frames */
#define PFCW_MSG_WARN_CONFIG_FAULT_FROZEN_FRAMES_OFFSET UINT32_C(204)
#define PFCW_MSG_WARN_CONFIG_FAULT_FROZEN_FRAMES_SIZE UINT32_C(4)
/* warn_config fault_implausible_frames (u32): FAULT after this many implausible frames */
#define PFCW_MSG_WARN_CONFIG_FAULT_IMPLAUSIBLE_FRAMES_OFFSET UINT32_C(208)
#define PFCW_MSG_WARN_CONFIG_FAULT_IMPLAUSIBLE_FRAMES_SIZE UINT32_C(4)
/* warn_config fault_recovery_us (s32): leave FAULT after this long without a fault sign (us) */
#define PFCW_MSG_WARN_CONFIG_FAULT_RECOVERY_US_OFFSET UINT32_C(212)
#define PFCW_MSG_WARN_CONFIG_FAULT_RECOVERY_US_SIZE UINT32_C(4)
/* warn_config fault_max_range_rate_mps (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_FAULT_MAX_RANGE_RATE_MPS_OFFSET UINT32_C(216)
#define PFCW_MSG_WARN_CONFIG_FAULT_MAX_RANGE_RATE_MPS_SIZE UINT32_C(4)
/* warn_config fault_range_jump_margin_m (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_FAULT_RANGE_JUMP_MARGIN_M_OFFSET UINT32_C(220)
#define PFCW_MSG_WARN_CONFIG_FAULT_RANGE_JUMP_MARGIN_M_SIZE UINT32_C(4)
/* warn_config fault_range_jump_rel (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_FAULT_RANGE_JUMP_REL_OFFSET UINT32_C(224)
#define PFCW_MSG_WARN_CONFIG_FAULT_RANGE_JUMP_REL_SIZE UINT32_C(4)
/* warn_config operating_min_speed_mps (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_OPERATING_MIN_SPEED_MPS_OFFSET UINT32_C(228)
#define PFCW_MSG_WARN_CONFIG_OPERATING_MIN_SPEED_MPS_SIZE UINT32_C(4)
/* warn_config operating_max_speed_mps (s32): warn_param */
#define PFCW_MSG_WARN_CONFIG_OPERATING_MAX_SPEED_MPS_OFFSET UINT32_C(232)
#define PFCW_MSG_WARN_CONFIG_OPERATING_MAX_SPEED_MPS_SIZE UINT32_C(4)
/* warn_config ttc_max_ttc_s (s32): TTC: longer TTCs are NO_CLOSING, ttc_time; (0, TTC_MAX_TTC_LIMIT_S] */
#define PFCW_MSG_WARN_CONFIG_TTC_MAX_TTC_S_OFFSET UINT32_C(236)
#define PFCW_MSG_WARN_CONFIG_TTC_MAX_TTC_S_SIZE UINT32_C(4)
/* warn_config ttc_accel_significance_sigma (s32): TTC: ttc_gain */
#define PFCW_MSG_WARN_CONFIG_TTC_ACCEL_SIGNIFICANCE_SIGMA_OFFSET UINT32_C(240)
#define PFCW_MSG_WARN_CONFIG_TTC_ACCEL_SIGNIFICANCE_SIGMA_SIZE UINT32_C(4)
/* warn_config ttc_use_range (u32): TTC: 1 = fuse the range TTC */
#define PFCW_MSG_WARN_CONFIG_TTC_USE_RANGE_OFFSET UINT32_C(244)
#define PFCW_MSG_WARN_CONFIG_TTC_USE_RANGE_SIZE UINT32_C(4)
/* warn_config ttc_use_scale (u32): TTC: 1 = fuse the scale TTC and use the constant-acceleration scale filter */
#define PFCW_MSG_WARN_CONFIG_TTC_USE_SCALE_OFFSET UINT32_C(248)
#define PFCW_MSG_WARN_CONFIG_TTC_USE_SCALE_SIZE UINT32_C(4)

/* the DSP pipeline's stages, one call each in pfcw_app_process_frame; bit i of READY.stages says stage i is integrated */
typedef enum pfcw_app_stage {
    PFCW_APP_STAGE_RECORDS = 0, /* record stream decode and checks (link.c): integrated */
    PFCW_APP_STAGE_RANK = 1, /* candidate ranking (rank.c: pfcw_rank_score per ROI on arrival, pfcw_rank_plates at FRAME_END, golden.detect.dsp_side): integrated */
    PFCW_APP_STAGE_CORNERS = 2, /* corners per ROI (corners.c, run by pfcw_rank_score when the ROI arrives): integrated */
    PFCW_APP_STAGE_POSE = 3, /* plate type (classify.c, when the config says use_classify; else the config's plate) and pose (pose.c IPPE) of the plates rank selected: integrated */
    PFCW_APP_STAGE_TRACK = 4, /* tracking (track.c): integrated */
    PFCW_APP_STAGE_TTC = 5, /* time to collision of the threat (ttc.c): integrated */
    PFCW_APP_STAGE_WARN = 6, /* threat selection and warning state machine (warn.c): integrated; WARN_INJECT overrides it (test mode) */
    PFCW_APP_STAGE_HMI = 7, /* HMI stream encoder (hmi.c): integrated */
} pfcw_app_stage_t;

/* per-frame status bits (FRAME_ACK.status) */
typedef enum pfcw_app_frame {
    PFCW_APP_FRAME_OK = 0, /* the frame was complete and consistent */
    PFCW_APP_FRAME_NO_RECORDS = 1, /* no valid RECORDS in this frame */
    PFCW_APP_FRAME_NUMBER_MISMATCH = 2, /* FRAME_END frame_number differs from the RECORDS header's */
    PFCW_APP_FRAME_ROI_REJECTED = 4, /* an ROI was rejected (candidate, frame or rectangle wrong) or dropped */
    PFCW_APP_FRAME_TIME_JUMP = 8, /* frame time went backwards or jumped more than APP_MAX_FRAME_STEP_MS ahead: the HMI kept its own time */
    PFCW_APP_FRAME_NO_WARN = 16, /* no warning output this frame (no WARN_INJECT): level NONE sent */
    PFCW_APP_FRAME_HMI_OVERFLOW = 32, /* HMI output buffer overflowed */
    PFCW_APP_FRAME_WATCHDOG_RECOVERED = 64, /* first frame after a watchdog fault */
    PFCW_APP_FRAME_NOT_CONFIGURED = 128, /* no app configuration (pfcw_app_configure): corners ran, pose/track/warn did not */
    PFCW_APP_FRAME_STAGE_FAILED = 256, /* a stage returned a failure status (track or warn time not increasing after a time jump, table full, ...): its output this frame is empty */
    PFCW_APP_FRAME_MEAS_DROPPED = 512, /* more plate measurements than TRACK_MAX_MEASUREMENTS: the lower-ranked plates' were dropped */
    PFCW_APP_FRAME_INJECTED = 1024, /* the warning output of this frame is the host's WARN_INJECT (test mode), not the warn stage's */
    PFCW_APP_FRAME_VIDEO_BAD = 2048, /* FRAME_END's video status flags the frame (aborted, black or frozen): its records give no measurements (the tracks coast) */
    PFCW_APP_FRAME_LINK_BAD = 4096, /* link frames were rejected or lost (errors or seq gaps) since the previous FRAME_END */
    PFCW_APP_FRAME_FAULT = 8192, /* an app fault (video error, camera blocked, link error) is active: the HMI shows it in place of the warn stage's output */
} pfcw_app_frame_t;

/* boot self-test failures (READY.selftest, semihosting exit code) */
typedef enum pfcw_app_selftest {
    PFCW_APP_SELFTEST_OK = 0, /* all passed */
    PFCW_APP_SELFTEST_CRC16 = 1, /* CRC-16/CCITT-FALSE check value 0x29B1 wrong */
    PFCW_APP_SELFTEST_CRC32 = 2, /* CRC-32 check value 0xCBF43926 wrong */
    PFCW_APP_SELFTEST_HMI_EXAMPLE = 4, /* the protocol document's worked HEARTBEAT example not reproduced */
    PFCW_APP_SELFTEST_LINK_LOOPBACK = 8, /* a link frame encoded and parsed back did not match */
    PFCW_APP_SELFTEST_FXMATH = 16, /* a fixed-point known answer wrong (int64 arithmetic) */
} pfcw_app_selftest_t;

/* pfcw_app_configure's result; on any failure the app keeps its previous configuration */
typedef enum pfcw_app_config_status {
    PFCW_APP_CONFIG_STATUS_OK = 0, /* taken: the tracker and the warning state are reset */
    PFCW_APP_CONFIG_STATUS_NULL_ARG = 1, /* a null pointer */
    PFCW_APP_CONFIG_STATUS_BAD_CAMERA = 2, /* fx, fy not in (0, POSE_MAX_FOCAL_PX] (pose_cam Q16) */
    PFCW_APP_CONFIG_STATUS_BAD_PLATE = 3, /* plate width or height not in (0, POSE_MAX_PLATE_M] (pose_plate Q24) */
    PFCW_APP_CONFIG_STATUS_BAD_TRACK = 4, /* pfcw_track_config_ok refused the tracker configuration */
    PFCW_APP_CONFIG_STATUS_BAD_WARN = 5, /* pfcw_warn_config_ok refused the warning configuration */
    PFCW_APP_CONFIG_STATUS_BAD_CLASSIFY = 6, /* use_classify not 0 or 1 */
} pfcw_app_config_status_t;

/* what FRAME_ACK.cycles counts: the build's PFCW_APP_BENCH_STAGE (-D, default total); sim/fw/bench.py builds one target per value */
typedef enum pfcw_app_cycles {
    PFCW_APP_CYCLES_TOTAL = 0, /* everything in pfcw_app_rx and the frame's processing (the default) */
    PFCW_APP_CYCLES_CORNERS = 1, /* pfcw_rank_score over the frame's ROIs (character row and corner fits) and pfcw_rank_plates */
    PFCW_APP_CYCLES_POSE = 2, /* the pose stage over the frame's candidates (IPPE, width, cand_from_pose) */
    PFCW_APP_CYCLES_TRACK_WARN = 3, /* pfcw_track_update, threat selection, TTC and the warning tick */
    PFCW_APP_CYCLES_CLASSIFY = 4, /* pfcw_classify_plate over the frame's plate candidates (rank's plate decision) */
} pfcw_app_cycles_t;

/* outcome of pfcw_classify_plate (golden.plate.classify.PlateClassifyError split by cause) */
typedef enum pfcw_classify_status {
    PFCW_CLASSIFY_STATUS_OK = 0, /* classified: plate, confidence valid */
    PFCW_CLASSIFY_STATUS_BAD_INPUT = 1, /* null pointer, region not a plates_region, ROI size or stride invalid, box not ordered, coordinate beyond CORNERS_MAX_COORD, fx or fy outside (0, POSE_MAX_FOCAL_PX] or (v - cy) fx / fy beyond classify_ray_max_bits */
    PFCW_CLASSIFY_STATUS_OUT_OF_IMAGE = 2, /* no sample point lies inside the ROI */
    PFCW_CLASSIFY_STATUS_DEGENERATE = 3, /* corners do not form a rectangle's image, zero height or zero width */
    PFCW_CLASSIFY_STATUS_NO_CANDIDATE = 4, /* the table has no plate type with this background colour (never with the built-in table) */
} pfcw_classify_status_t;

/* pixel colour class (golden.plate.colour.PixelClass) */
typedef enum pfcw_classify_pixel {
    PFCW_CLASSIFY_PIXEL_OTHER = 0, /* grey or a hue outside the bands */
    PFCW_CLASSIFY_PIXEL_BLUE = 1, /* hue in [classify_blue_lo_deg, classify_blue_hi_deg) */
    PFCW_CLASSIFY_PIXEL_YELLOW = 2, /* hue in [classify_yellow_lo_deg, classify_yellow_hi_deg) */
    PFCW_CLASSIFY_PIXEL_GREEN = 3, /* hue in [classify_green_lo_deg, classify_green_hi_deg) */
    PFCW_CLASSIFY_PIXEL_WHITE = 4, /* low chroma and max >= classify_white_min */
    PFCW_CLASSIFY_PIXEL_DARK = 5, /* max < classify_dark_max */
} pfcw_classify_pixel_t;

/* outcome of pfcw_corners_extract: golden.plate.corners.CornerStatus, plus the firmware's own input limits */
typedef enum pfcw_corners_status {
    PFCW_CORNERS_STATUS_OK = 0, /* four corners fitted and every check passed */
    PFCW_CORNERS_STATUS_BAD_INPUT = 1, /* null pointer, box not x0 <= x1, y0 <= y1, frame size outside 1..MAX, or the ROI given is not pfcw_corners_roi of the box */
    PFCW_CORNERS_STATUS_OUT_OF_IMAGE = 2, /* box does not overlap the frame, or a fitted corner lies outside it (corners kept) */
    PFCW_CORNERS_STATUS_TOO_SMALL = 3, /* box or fitted plate below the minimum size */
    PFCW_CORNERS_STATUS_LOW_CONTRAST = 4, /* no channel separates the plate from its surround */
    PFCW_CORNERS_STATUS_NO_EDGES = 5, /* too few border points on some side to fit a line */
    PFCW_CORNERS_STATUS_BAD_FIT = 6, /* a side too tilted or ragged, opposite sides far from parallel, or corners far outside the ROI */
    PFCW_CORNERS_STATUS_DEGENERATE_QUAD = 7, /* parallel sides, non-convex or not clockwise, or an implausible aspect ratio */
    PFCW_CORNERS_STATUS_TOO_LARGE = 8, /* the ROI exceeds CORNERS_MAX_ROI_W / _H / _PIXELS (the work area); golden has no such limit */
} pfcw_corners_status_t;

/* plate-contrast channel (golden.plate.channels.Channel) */
typedef enum pfcw_corners_channel {
    PFCW_CORNERS_CHANNEL_GREY = 0, /* (R + 2G + B) / 4 */
    PFCW_CORNERS_CHANNEL_BLUE_YELLOW = 1, /* B - (R + G) / 2 */
    PFCW_CORNERS_CHANNEL_GREEN = 2, /* G - (R + B) / 2 */
    PFCW_CORNERS_CHANNEL_FLAT_BY = 3, /* GREY + k BLUE_YELLOW */
    PFCW_CORNERS_CHANNEL_FLAT_GREEN = 4, /* GREY + k GREEN */
} pfcw_corners_channel_t;

/* sticky flags of the fixed-point primitives, OR-ed into a pfcw_fx_flags_t as they happen (like the Cortex-M Q flag) */
typedef enum pfcw_fx_status {
    PFCW_FX_STATUS_OK = 0, /* no flag */
    PFCW_FX_STATUS_SATURATED = 1, /* a result was clamped to its destination type's range */
    PFCW_FX_STATUS_DIV_ZERO = 2, /* a division by zero: the result is 0 and must not be used */
    PFCW_FX_STATUS_DOMAIN = 4, /* an argument outside the primitive's stated range: the result is 0 */
} pfcw_fx_status_t;

/* HMI message type byte (golden.hmi.protocol.MsgType) */
typedef enum pfcw_hmi_type {
    PFCW_HMI_TYPE_ALERT_STATE = 17, /* DSP -> device: the warning to show now */
    PFCW_HMI_TYPE_HEARTBEAT = 18, /* both ways, every HMI_HEARTBEAT_PERIOD_MS */
    PFCW_HMI_TYPE_FAULT = 19, /* DSP -> device: a fault became active or was cleared */
    PFCW_HMI_TYPE_ACK = 20, /* device -> DSP */
    PFCW_HMI_TYPE_CONFIG = 21, /* DSP -> device: alarm profile and levels */
} pfcw_hmi_type_t;

/* warning stage output level (golden.warn.WarnLevel); FAULT is sent as level NONE plus a FAULT message */
typedef enum pfcw_hmi_level {
    PFCW_HMI_LEVEL_NONE = 0, /* no warning */
    PFCW_HMI_LEVEL_PRELIMINARY = 1, /* keep distance */
    PFCW_HMI_LEVEL_COLLISION = 2, /* brake */
    PFCW_HMI_LEVEL_FAULT = 3, /* the warning function is unavailable */
} pfcw_hmi_level_t;

/* HEARTBEAT status bits sent by the DSP (golden.hmi.protocol.DspStatus) */
typedef enum pfcw_hmi_dsp_status {
    PFCW_HMI_DSP_STATUS_CAMERA_OK = 1, /* no fault */
    PFCW_HMI_DSP_STATUS_TARGET_TRACKED = 2, /* a track is considered */
    PFCW_HMI_DSP_STATUS_FAULT_ACTIVE = 4, /* a FAULT is active */
    PFCW_HMI_DSP_STATUS_ALERT_ACTIVE = 8, /* level is not NONE */
} pfcw_hmi_dsp_status_t;

/* result of an HMI stream call */
typedef enum pfcw_hmi_status {
    PFCW_HMI_STATUS_OK = 0, /* every due frame is in the output buffer */
    PFCW_HMI_STATUS_OVERFLOW = 1, /* the output buffer was full: frames dropped (counted), their seq not used */
    PFCW_HMI_STATUS_BAD_INPUT = 2, /* an input field out of range (level > 3, time going backwards): nothing sent */
} pfcw_hmi_status_t;

/* link message type byte (0x21.. : none equals 0x00, the escape 0x7D or the version) */
typedef enum pfcw_link_type {
    PFCW_LINK_TYPE_RECORDS = 33, /* host -> DSP: one frame's FPGA record stream (docs/record-layout.md), as is */
    PFCW_LINK_TYPE_ROI = 34, /* host -> DSP: one candidate's region of interest, RGB888 rows */
    PFCW_LINK_TYPE_OWN_MOTION = 35, /* host -> DSP: speed, yaw rate, acceleration (from CAN) */
    PFCW_LINK_TYPE_FRAME_END = 36, /* host -> DSP: the frame is complete; its time */
    PFCW_LINK_TYPE_WARN_INJECT = 37, /* host -> DSP: the warning stage's output for this frame, while that stage is not integrated */
    PFCW_LINK_TYPE_STOP = 38, /* host -> DSP: end of the run (QEMU: semihosting exit with the self-test result) */
    PFCW_LINK_TYPE_TICK = 39, /* host -> DSP: the co-simulation clock; from the first TICK on the app's local clock is the latest TICK's time */
    PFCW_LINK_TYPE_READY = 49, /* DSP -> host: the firmware is up and its receiver enabled */
    PFCW_LINK_TYPE_FRAME_ACK = 50, /* DSP -> host: a frame was processed; cycles and counters */
} pfcw_link_type_t;

/* FRAME_END.video bits: the FPGA frame monitor's verdict on the frame (golden/locate/frame_monitor.py) */
typedef enum pfcw_link_video {
    PFCW_LINK_VIDEO_MONITOR = 1, /* the frame monitor ran: mean_luma and signature are valid unless aborted (clear: no video checks, the fields are 0) */
    PFCW_LINK_VIDEO_ABORTED = 2, /* the locator aborted the frame (a line packet of the wrong length, too many or too few lines: docs/registers.md ERRORS); no RECORDS come for it; needs monitor */
} pfcw_link_video_t;

/* what the link parser made of the bytes so far (pfcw_link_feed); every error is also counted */
typedef enum pfcw_link_status {
    PFCW_LINK_STATUS_OK = 0, /* a message was decoded and is valid */
    PFCW_LINK_STATUS_PENDING = 1, /* no complete frame yet (or idle fill): feed more bytes */
    PFCW_LINK_STATUS_FRAMING = 2, /* an escape not followed by 0x20 or 0x5D */
    PFCW_LINK_STATUS_TOO_SHORT = 3, /* fewer unstuffed bytes than header + CRC */
    PFCW_LINK_STATUS_TOO_LONG = 4, /* more unstuffed bytes than the largest frame: dropped whole at its delimiter */
    PFCW_LINK_STATUS_BAD_CRC = 5, /* CRC-32 does not match */
    PFCW_LINK_STATUS_BAD_VERSION = 6, /* link version is not supported */
    PFCW_LINK_STATUS_BAD_LENGTH = 7, /* length field disagrees with the bytes present or with the type's size */
    PFCW_LINK_STATUS_UNKNOWN_TYPE = 8, /* type byte is not a host -> DSP message */
    PFCW_LINK_STATUS_BAD_VALUE = 9, /* a field out of range, a reserved bit set, a value without its validity flag not 0 */
    PFCW_LINK_STATUS_BAD_STREAM = 10, /* a RECORDS payload failed the record stream checks (stream_status says which) */
} pfcw_link_status_t;

/* plate type (golden.plates.PLATES key), in sorted key order */
typedef enum pfcw_plates_key {
    PFCW_PLATES_KEY_CN_BLUE = 0, /* cn-blue: China small car, blue */
    PFCW_PLATES_KEY_CN_GREEN = 1, /* cn-green: China new-energy small car, green */
    PFCW_PLATES_KEY_CN_YELLOW = 2, /* cn-yellow: China large vehicle, yellow, one row */
    PFCW_PLATES_KEY_CN_YELLOW_2ROW = 3, /* cn-yellow-2row: China large vehicle rear, yellow, two rows */
    PFCW_PLATES_KEY_EU = 4, /* eu: EU */
    PFCW_PLATES_KEY_JP = 5, /* jp: Japan */
    PFCW_PLATES_KEY_NHTSA = 6, /* nhtsa: NHTSA FCW target vehicle plate, 300 +- 15 x 150 +- 15 mm */
    PFCW_PLATES_KEY_US = 7, /* us: US 12 x 6 in */
} pfcw_plates_key_t;

/* region a plate type belongs to; generic: every region */
typedef enum pfcw_plates_region {
    PFCW_PLATES_REGION_GENERIC = 0, /* generic */
    PFCW_PLATES_REGION_CN = 1, /* cn */
    PFCW_PLATES_REGION_EU = 2, /* eu */
    PFCW_PLATES_REGION_JP = 3, /* jp */
    PFCW_PLATES_REGION_TEST = 4, /* test */
    PFCW_PLATES_REGION_US = 5, /* us */
} pfcw_plates_region_t;

/* status of a pose solve (and of each IPPE candidate); values 0-7 are golden.pose.common.PoseStatus */
typedef enum pfcw_pose_status {
    PFCW_POSE_STATUS_OK = 0, /* solved; the outputs are valid */
    PFCW_POSE_STATUS_BAD_INPUT = 1, /* a corner beyond pose_max_abs_px, fx or fy outside (0, pose_max_focal_px], a plate size outside (0, pose_max_plate_m], or a null pointer */
    PFCW_POSE_STATUS_WRONG_ORDER = 2, /* diagonal cross product D <= 0: corners not TL, TR, BR, BL clockwise on screen, or the plate's back */
    PFCW_POSE_STATUS_NON_CONVEX = 3, /* the diagonals do not cross strictly inside the quad (also a corner behind the camera) */
    PFCW_POSE_STATUS_COLLINEAR = 4, /* three corners on one line: (cross)^2 <= COLLINEAR_SIN^2 |b - a|^2 |c - a|^2, exactly (pose_collinear_sin_pow10) */
    PFCW_POSE_STATUS_BEHIND_CAMERA = 5, /* the solution puts a plate corner at z <= 0 (for IPPE: both candidates do) */
    PFCW_POSE_STATUS_EDGE_ON = 6, /* diagonals meet at under 3 deg: the plate is seen edge-on */
    PFCW_POSE_STATUS_NO_CONVERGENCE = 7, /* an iterative refinement did not converge (golden refine only; never returned by the firmware) */
    PFCW_POSE_STATUS_OVERFLOW = 8, /* a ray beyond pose_max_ray, or an intermediate left its fixed-point range (a sticky fx flag, in flags) */
    PFCW_POSE_STATUS_NO_CANDIDATE = 9, /* candidate slot only: it holds no pose (the paper solver's second slot: R = I, T = 0, err = 0) */
} pfcw_pose_status_t;

/* outcome of pfcw_charrow_row and the other character-row entry points */
typedef enum pfcw_rank_charrow_status {
    PFCW_RANK_CHARROW_STATUS_OK = 0, /* evidence computed (n_chars may be 0: no row) */
    PFCW_RANK_CHARROW_STATUS_BAD_INPUT = 1, /* null pointer, box not inside the ROI or not ordered, stride below 3 x width */
    PFCW_RANK_CHARROW_STATUS_TOO_LARGE = 2, /* the search image exceeds RANK_MAX_ROI_W / RANK_MAX_SEARCH_PIXELS (the work area) or the ROI the frame limits MAX_WIDTH / MAX_HEIGHT; golden has no such limit */
    PFCW_RANK_CHARROW_STATUS_TOO_MANY_LABELS = 3, /* a level's labelling needed more than RANK_MAX_LABELS provisional labels; golden has no such limit */
} pfcw_rank_charrow_status_t;

/* outcome of pfcw_rank_score: golden.plate.rank.RankStatus, plus the firmware's own limits */
typedef enum pfcw_rank_status {
    PFCW_RANK_STATUS_OK = 0, /* scored (the plate decision may be no) */
    PFCW_RANK_STATUS_BAD_INPUT = 1, /* NULL pointer, box not x0 <= x1, y0 <= y1, frame or window size invalid, window not inside the frame */
    PFCW_RANK_STATUS_OUT_OF_IMAGE = 2, /* box does not overlap the frame */
    PFCW_RANK_STATUS_TOO_SMALL = 3, /* box below RANK_MIN_W x RANK_MIN_H after clipping */
    PFCW_RANK_STATUS_OUTSIDE_WINDOW = 4, /* a region the score reads (character search ROI, a corner ROI, the fitted plate, the plate box) lies outside the pixels given; golden reads the whole frame */
    PFCW_RANK_STATUS_WORK_LIMIT = 5, /* the character search or a corner fit exceeded its work area (charrow TOO_LARGE / TOO_MANY_LABELS, corners TOO_LARGE) */
} pfcw_rank_status_t;

/* per-pixel colour class (golden.plate.colour.PixelClass) */
typedef enum pfcw_rank_colour_class {
    PFCW_RANK_COLOUR_CLASS_OTHER = 0, /* grey, or a hue outside the plate bands */
    PFCW_RANK_COLOUR_CLASS_BLUE = 1, /* hue in [190, 265) deg */
    PFCW_RANK_COLOUR_CLASS_YELLOW = 2, /* hue in [30, 72) deg */
    PFCW_RANK_COLOUR_CLASS_GREEN = 3, /* hue in [72, 175) deg */
    PFCW_RANK_COLOUR_CLASS_WHITE = 4, /* chroma below max(30, max / 5) and max >= 100 */
    PFCW_RANK_COLOUR_CLASS_DARK = 5, /* max < 60 */
} pfcw_rank_colour_class_t;

/* return status of pfcw_track_update */
typedef enum pfcw_track_status {
    PFCW_TRACK_STATUS_OK = 0, /* tracks updated */
    PFCW_TRACK_STATUS_NULL_ARG = 1, /* a required pointer was NULL: nothing changed */
    PFCW_TRACK_STATUS_BAD_CONFIG = 2, /* a configuration value is outside its stated range: nothing changed */
    PFCW_TRACK_STATUS_TIME_NOT_INCREASING = 3, /* the frame time is not after the previous frame: nothing changed */
    PFCW_TRACK_STATUS_TOO_MANY_MEASUREMENTS = 4, /* more than TRACK_MAX_MEASUREMENTS measurements: nothing changed */
    PFCW_TRACK_STATUS_BAD_MEASUREMENT = 5, /* a measurement with n_cand not 1 or 2, a depth <= 0 or a width <= 0: nothing changed */
    PFCW_TRACK_STATUS_TABLE_FULL = 6, /* tracks updated, but a new track found no free slot (TRACK_MAX_TRACKS) and was not created */
} pfcw_track_status_t;

/* status of one TTC estimate (golden.ttc.TtcStatus) */
typedef enum pfcw_ttc_status {
    PFCW_TTC_STATUS_OK = 0, /* valid TTC */
    PFCW_TTC_STATUS_NO_CLOSING = 1, /* not approaching (closing rate <= 1 / max_ttc_s): TTC infinite */
    PFCW_TTC_STATUS_NO_COLLISION = 2, /* approaching, but the relative deceleration ends the approach first (enhanced only) */
    PFCW_TTC_STATUS_TOO_FEW_SAMPLES = 3, /* no usable measurement of the rate (no scale filter, or a source switched off) */
    PFCW_TTC_STATUS_BAD_INPUT = 4, /* non-positive range */
} pfcw_ttc_status_t;

/* return status of the pfcw_ttc_* calls */
typedef enum pfcw_ttc_call {
    PFCW_TTC_CALL_OK = 0, /* result written */
    PFCW_TTC_CALL_NULL_ARG = 1, /* a pointer argument was NULL: nothing written */
    PFCW_TTC_CALL_BAD_CONFIG = 2, /* a configuration value is outside its stated range: nothing written */
} pfcw_ttc_call_t;

/* warning level (golden.warn.state.WarnLevel) */
typedef enum pfcw_warn_level {
    PFCW_WARN_LEVEL_NONE = 0, /* no warning */
    PFCW_WARN_LEVEL_PRELIMINARY = 1, /* preliminary warning */
    PFCW_WARN_LEVEL_COLLISION = 2, /* collision warning */
    PFCW_WARN_LEVEL_FAULT = 3, /* the system cannot warn */
} pfcw_warn_level_t;

/* why the level is what it is: a metric (golden.warn.config.Metric, same values) or a fault cause (golden.warn.state.Reason) */
typedef enum pfcw_warn_reason {
    PFCW_WARN_REASON_NONE = 0, /* no rule fired */
    PFCW_WARN_REASON_TTC = 1, /* metric ttc */
    PFCW_WARN_REASON_TTC_RANGE = 2, /* metric ttc_range */
    PFCW_WARN_REASON_TTC_SCALE = 3, /* metric ttc_scale */
    PFCW_WARN_REASON_ETTC = 4, /* metric ettc */
    PFCW_WARN_REASON_BERKELEY_W = 5, /* metric berkeley_w */
    PFCW_WARN_REASON_ISO_DECEL_G = 6, /* metric iso_decel_g */
    PFCW_WARN_REASON_MAZDA_MARGIN_M = 7, /* metric mazda_margin_m */
    PFCW_WARN_REASON_HONDA_MARGIN_M = 8, /* metric honda_margin_m */
    PFCW_WARN_REASON_NO_FRAMES = 16, /* no camera frame for fault.frame_timeout */
    PFCW_WARN_REASON_FROZEN_FRAMES = 17, /* consecutive frozen frames */
    PFCW_WARN_REASON_IMPLAUSIBLE = 18, /* consecutive implausible measurements */
} pfcw_warn_reason_t;

/* braking distance behind the Berkeley danger index */
typedef enum pfcw_warn_braking_model {
    PFCW_WARN_BRAKING_MODEL_HONDA = 0, /* Honda braking distance */
    PFCW_WARN_BRAKING_MODEL_MAZDA = 1, /* Mazda braking distance */
} pfcw_warn_braking_model_t;

/* return status of the pfcw_warn_* calls */
typedef enum pfcw_warn_status {
    PFCW_WARN_STATUS_OK = 0, /* output written */
    PFCW_WARN_STATUS_NULL_ARG = 1, /* a required pointer was NULL: nothing changed */
    PFCW_WARN_STATUS_BAD_CONFIG = 2, /* a configuration value is outside its stated range: nothing changed */
    PFCW_WARN_STATUS_TIME_NOT_INCREASING = 3, /* the tick time is not after the previous tick: nothing changed */
    PFCW_WARN_STATUS_TOO_MANY_TRACKS = 4, /* more tracks than TRACK_MAX_TRACKS: nothing written */
} pfcw_warn_status_t;

#endif /* PFCW_FORMATS_H */

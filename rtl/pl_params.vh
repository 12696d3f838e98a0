// Generated from golden/formats/table.yaml by golden/formats/generate.py; do not edit.
// Include inside a module body: localparams are module scoped.

// formats table version
localparam [31:0] PL_TABLE_VERSION = 32'd1;
// widest frame the locator accepts (pixels); line buffers are this deep
localparam [31:0] PL_MAX_WIDTH = 32'd4096;
// tallest frame the locator accepts (rows)
localparam [31:0] PL_MAX_HEIGHT = 32'd4096;
// records one frame can carry; the record_limit register is at most this
localparam [31:0] PL_MAX_RECORDS = 32'd128;
// provisional-label table size: top runs of the candidate mask that get a label
localparam [31:0] PL_LABELS_MAX = 32'd1024;
// longest horizontal gap the closing can fill (pixels of delay)
localparam [31:0] PL_MAX_CLOSE_GAP = 32'd63;
// tallest opening rectangle (rows; 2*(MAX_OPEN_H-1) one-bit line buffers)
localparam [31:0] PL_MAX_OPEN_H = 32'd7;
// widest opening rectangle (pixels)
localparam [31:0] PL_MAX_OPEN_W = 32'd15;
// largest colour-gate dilation radius (2*r one-bit line buffers)
localparam [31:0] PL_MAX_COLOUR_DIL = 32'd7;
// grey weight of R (grey = (WR*R + WG*G + WB*B + 2^(S-1)) >> S)
localparam [31:0] PL_GREY_WR = 32'd77;
// grey weight of G
localparam [31:0] PL_GREY_WG = 32'd150;
// grey weight of B
localparam [31:0] PL_GREY_WB = 32'd29;
// grey shift S; WR + WG + WB = 2^S so white stays 255
localparam [31:0] PL_GREY_SHIFT = 32'd8;
// edge = min(255, |Sobel-x| >> EDGE_SHIFT)
localparam [31:0] PL_EDGE_SHIFT = 32'd1;
// colour classes, in bit order blue, yellow, green, white (golden/plates.py)
localparam [31:0] PL_NUM_COLOURS = 32'd4;
// CTRL: stage switches
localparam [31:0] PL_REG_CTRL_OFFSET = 32'd0;
// CTRL reset word
localparam [31:0] PL_REG_CTRL_RESET = 32'h0000002F;
// CTRL[3:0] colour_enable (rw): classes OR-ed into the plate-colour mask: bit 0 blue, 1 yellow, 2 green, 3 white
localparam [31:0] PL_COLOUR_ENABLE_LSB = 32'd0;
localparam [31:0] PL_COLOUR_ENABLE_WIDTH = 32'd4;
localparam [31:0] PL_COLOUR_ENABLE_MASK = 32'h0000000F;
localparam [31:0] PL_COLOUR_ENABLE_RESET = 32'h0000000F;
localparam [31:0] PL_COLOUR_ENABLE_MIN = 32'd0;
localparam [31:0] PL_COLOUR_ENABLE_MAX = 32'd15;
// CTRL[4:4] colour_gate (rw): 1: candidate mask AND dilated plate-colour mask; 0: colour is only counted per component
localparam [31:0] PL_COLOUR_GATE_LSB = 32'd4;
localparam [31:0] PL_COLOUR_GATE_WIDTH = 32'd1;
localparam [31:0] PL_COLOUR_GATE_MASK = 32'h00000010;
localparam [31:0] PL_COLOUR_GATE_RESET = 32'h00000000;
localparam [31:0] PL_COLOUR_GATE_MIN = 32'd0;
localparam [31:0] PL_COLOUR_GATE_MAX = 32'd1;
// CTRL[5:5] thr_adaptive (rw): 1: edge threshold from the previous frame's mean edge; 0: always thr_fixed
localparam [31:0] PL_THR_ADAPTIVE_LSB = 32'd5;
localparam [31:0] PL_THR_ADAPTIVE_WIDTH = 32'd1;
localparam [31:0] PL_THR_ADAPTIVE_MASK = 32'h00000020;
localparam [31:0] PL_THR_ADAPTIVE_RESET = 32'h00000001;
localparam [31:0] PL_THR_ADAPTIVE_MIN = 32'd0;
localparam [31:0] PL_THR_ADAPTIVE_MAX = 32'd1;
// COLOUR_BLUE: blue: B >= blue_min and B - max(R,G) >= blue_dom
localparam [31:0] PL_REG_COLOUR_BLUE_OFFSET = 32'd4;
// COLOUR_BLUE reset word
localparam [31:0] PL_REG_COLOUR_BLUE_RESET = 32'h00002846;
// COLOUR_BLUE[7:0] blue_min (rw): lowest B
localparam [31:0] PL_BLUE_MIN_LSB = 32'd0;
localparam [31:0] PL_BLUE_MIN_WIDTH = 32'd8;
localparam [31:0] PL_BLUE_MIN_MASK = 32'h000000FF;
localparam [31:0] PL_BLUE_MIN_RESET = 32'h00000046;
localparam [31:0] PL_BLUE_MIN_MIN = 32'd0;
localparam [31:0] PL_BLUE_MIN_MAX = 32'd255;
// COLOUR_BLUE[15:8] blue_dom (rw): lowest B - max(R,G)
localparam [31:0] PL_BLUE_DOM_LSB = 32'd8;
localparam [31:0] PL_BLUE_DOM_WIDTH = 32'd8;
localparam [31:0] PL_BLUE_DOM_MASK = 32'h0000FF00;
localparam [31:0] PL_BLUE_DOM_RESET = 32'h00000028;
localparam [31:0] PL_BLUE_DOM_MIN = 32'd1;
localparam [31:0] PL_BLUE_DOM_MAX = 32'd255;
// COLOUR_YELLOW: yellow: min(R,G) >= yellow_min and min(R,G) - B >= yellow_dom
localparam [31:0] PL_REG_COLOUR_YELLOW_OFFSET = 32'd8;
// COLOUR_YELLOW reset word
localparam [31:0] PL_REG_COLOUR_YELLOW_RESET = 32'h00003C64;
// COLOUR_YELLOW[7:0] yellow_min (rw): lowest min(R,G)
localparam [31:0] PL_YELLOW_MIN_LSB = 32'd0;
localparam [31:0] PL_YELLOW_MIN_WIDTH = 32'd8;
localparam [31:0] PL_YELLOW_MIN_MASK = 32'h000000FF;
localparam [31:0] PL_YELLOW_MIN_RESET = 32'h00000064;
localparam [31:0] PL_YELLOW_MIN_MIN = 32'd0;
localparam [31:0] PL_YELLOW_MIN_MAX = 32'd255;
// COLOUR_YELLOW[15:8] yellow_dom (rw): lowest min(R,G) - B
localparam [31:0] PL_YELLOW_DOM_LSB = 32'd8;
localparam [31:0] PL_YELLOW_DOM_WIDTH = 32'd8;
localparam [31:0] PL_YELLOW_DOM_MASK = 32'h0000FF00;
localparam [31:0] PL_YELLOW_DOM_RESET = 32'h0000003C;
localparam [31:0] PL_YELLOW_DOM_MIN = 32'd1;
localparam [31:0] PL_YELLOW_DOM_MAX = 32'd255;
// COLOUR_GREEN: green: G >= green_min and G - max(R,B) >= green_dom
localparam [31:0] PL_REG_COLOUR_GREEN_OFFSET = 32'd12;
// COLOUR_GREEN reset word
localparam [31:0] PL_REG_COLOUR_GREEN_RESET = 32'h00001E5A;
// COLOUR_GREEN[7:0] green_min (rw): lowest G
localparam [31:0] PL_GREEN_MIN_LSB = 32'd0;
localparam [31:0] PL_GREEN_MIN_WIDTH = 32'd8;
localparam [31:0] PL_GREEN_MIN_MASK = 32'h000000FF;
localparam [31:0] PL_GREEN_MIN_RESET = 32'h0000005A;
localparam [31:0] PL_GREEN_MIN_MIN = 32'd0;
localparam [31:0] PL_GREEN_MIN_MAX = 32'd255;
// COLOUR_GREEN[15:8] green_dom (rw): lowest G - max(R,B)
localparam [31:0] PL_GREEN_DOM_LSB = 32'd8;
localparam [31:0] PL_GREEN_DOM_WIDTH = 32'd8;
localparam [31:0] PL_GREEN_DOM_MASK = 32'h0000FF00;
localparam [31:0] PL_GREEN_DOM_RESET = 32'h0000001E;
localparam [31:0] PL_GREEN_DOM_MIN = 32'd1;
localparam [31:0] PL_GREEN_DOM_MAX = 32'd255;
// COLOUR_WHITE: white: min(R,G,B) >= white_min and max(R,G,B) - min(R,G,B) <= white_spread
localparam [31:0] PL_REG_COLOUR_WHITE_OFFSET = 32'd16;
// COLOUR_WHITE reset word
localparam [31:0] PL_REG_COLOUR_WHITE_RESET = 32'h00002896;
// COLOUR_WHITE[7:0] white_min (rw): lowest min(R,G,B)
localparam [31:0] PL_WHITE_MIN_LSB = 32'd0;
localparam [31:0] PL_WHITE_MIN_WIDTH = 32'd8;
localparam [31:0] PL_WHITE_MIN_MASK = 32'h000000FF;
localparam [31:0] PL_WHITE_MIN_RESET = 32'h00000096;
localparam [31:0] PL_WHITE_MIN_MIN = 32'd0;
localparam [31:0] PL_WHITE_MIN_MAX = 32'd255;
// COLOUR_WHITE[15:8] white_spread (rw): highest max(R,G,B) - min(R,G,B)
localparam [31:0] PL_WHITE_SPREAD_LSB = 32'd8;
localparam [31:0] PL_WHITE_SPREAD_WIDTH = 32'd8;
localparam [31:0] PL_WHITE_SPREAD_MASK = 32'h0000FF00;
localparam [31:0] PL_WHITE_SPREAD_RESET = 32'h00000028;
localparam [31:0] PL_WHITE_SPREAD_MIN = 32'd0;
localparam [31:0] PL_WHITE_SPREAD_MAX = 32'd255;
// EDGE_THR: edge binarisation: edge_bin = edge >= thr
localparam [31:0] PL_REG_EDGE_THR_OFFSET = 32'd20;
// EDGE_THR reset word
localparam [31:0] PL_REG_EDGE_THR_RESET = 32'h00602028;
// EDGE_THR[7:0] thr_fixed (rw): thr when thr_adaptive = 0, and on the first frame after reset
localparam [31:0] PL_THR_FIXED_LSB = 32'd0;
localparam [31:0] PL_THR_FIXED_WIDTH = 32'd8;
localparam [31:0] PL_THR_FIXED_MASK = 32'h000000FF;
localparam [31:0] PL_THR_FIXED_RESET = 32'h00000028;
localparam [31:0] PL_THR_FIXED_MIN = 32'd1;
localparam [31:0] PL_THR_FIXED_MAX = 32'd255;
// EDGE_THR[15:8] thr_min (rw): lower clamp of the adaptive thr (>= 1 keeps the zero border out of edge_bin)
localparam [31:0] PL_THR_MIN_LSB = 32'd8;
localparam [31:0] PL_THR_MIN_WIDTH = 32'd8;
localparam [31:0] PL_THR_MIN_MASK = 32'h0000FF00;
localparam [31:0] PL_THR_MIN_RESET = 32'h00000020;
localparam [31:0] PL_THR_MIN_MIN = 32'd1;
localparam [31:0] PL_THR_MIN_MAX = 32'd255;
// EDGE_THR[23:16] thr_max (rw): upper clamp of the adaptive thr; thr_min <= thr_max
localparam [31:0] PL_THR_MAX_LSB = 32'd16;
localparam [31:0] PL_THR_MAX_WIDTH = 32'd8;
localparam [31:0] PL_THR_MAX_MASK = 32'h00FF0000;
localparam [31:0] PL_THR_MAX_RESET = 32'h00000060;
localparam [31:0] PL_THR_MAX_MIN = 32'd1;
localparam [31:0] PL_THR_MAX_MAX = 32'd255;
// EDGE_ADAPT: adaptive thr = clamp((mean_edge_prev * thr_gain) >> thr_shift, thr_min, thr_max)
localparam [31:0] PL_REG_EDGE_ADAPT_OFFSET = 32'd24;
// EDGE_ADAPT reset word
localparam [31:0] PL_REG_EDGE_ADAPT_RESET = 32'h00000450;
// EDGE_ADAPT[7:0] thr_gain (rw): gain K
localparam [31:0] PL_THR_GAIN_LSB = 32'd0;
localparam [31:0] PL_THR_GAIN_WIDTH = 32'd8;
localparam [31:0] PL_THR_GAIN_MASK = 32'h000000FF;
localparam [31:0] PL_THR_GAIN_RESET = 32'h00000050;
localparam [31:0] PL_THR_GAIN_MIN = 32'd0;
localparam [31:0] PL_THR_GAIN_MAX = 32'd255;
// EDGE_ADAPT[11:8] thr_shift (rw): shift S
localparam [31:0] PL_THR_SHIFT_LSB = 32'd8;
localparam [31:0] PL_THR_SHIFT_WIDTH = 32'd4;
localparam [31:0] PL_THR_SHIFT_MASK = 32'h00000F00;
localparam [31:0] PL_THR_SHIFT_RESET = 32'h00000004;
localparam [31:0] PL_THR_SHIFT_MIN = 32'd0;
localparam [31:0] PL_THR_SHIFT_MAX = 32'd15;
// MORPH: candidate morphology: close horizontal gaps, then open with an open_h x open_w rectangle
localparam [31:0] PL_REG_MORPH_OFFSET = 32'd28;
// MORPH reset word
localparam [31:0] PL_REG_MORPH_RESET = 32'h00035414;
// MORPH[5:0] close_gap (rw): fill row gaps of at most this many zeros between two edge pixels (0: no closing)
localparam [31:0] PL_CLOSE_GAP_LSB = 32'd0;
localparam [31:0] PL_CLOSE_GAP_WIDTH = 32'd6;
localparam [31:0] PL_CLOSE_GAP_MASK = 32'h0000003F;
localparam [31:0] PL_CLOSE_GAP_RESET = 32'h00000014;
localparam [31:0] PL_CLOSE_GAP_MIN = 32'd0;
localparam [31:0] PL_CLOSE_GAP_MAX = 32'd63;
// MORPH[10:8] open_h (rw): opening rows M
localparam [31:0] PL_OPEN_H_LSB = 32'd8;
localparam [31:0] PL_OPEN_H_WIDTH = 32'd3;
localparam [31:0] PL_OPEN_H_MASK = 32'h00000700;
localparam [31:0] PL_OPEN_H_RESET = 32'h00000004;
localparam [31:0] PL_OPEN_H_MIN = 32'd1;
localparam [31:0] PL_OPEN_H_MAX = 32'd7;
// MORPH[15:12] open_w (rw): opening columns K
localparam [31:0] PL_OPEN_W_LSB = 32'd12;
localparam [31:0] PL_OPEN_W_WIDTH = 32'd4;
localparam [31:0] PL_OPEN_W_MASK = 32'h0000F000;
localparam [31:0] PL_OPEN_W_RESET = 32'h00000005;
localparam [31:0] PL_OPEN_W_MIN = 32'd1;
localparam [31:0] PL_OPEN_W_MAX = 32'd15;
// MORPH[18:16] colour_dil (rw): colour-gate dilation radius r: (2r+1) x (2r+1) square
localparam [31:0] PL_COLOUR_DIL_LSB = 32'd16;
localparam [31:0] PL_COLOUR_DIL_WIDTH = 32'd3;
localparam [31:0] PL_COLOUR_DIL_MASK = 32'h00070000;
localparam [31:0] PL_COLOUR_DIL_RESET = 32'h00000003;
localparam [31:0] PL_COLOUR_DIL_MIN = 32'd0;
localparam [31:0] PL_COLOUR_DIL_MAX = 32'd7;
// ROI_X: candidate pixels must have roi_x0 <= x <= roi_x1
localparam [31:0] PL_REG_ROI_X_OFFSET = 32'd32;
// ROI_X reset word
localparam [31:0] PL_REG_ROI_X_RESET = 32'h0FFF0000;
// ROI_X[11:0] roi_x0 (rw): first column
localparam [31:0] PL_ROI_X0_LSB = 32'd0;
localparam [31:0] PL_ROI_X0_WIDTH = 32'd12;
localparam [31:0] PL_ROI_X0_MASK = 32'h00000FFF;
localparam [31:0] PL_ROI_X0_RESET = 32'h00000000;
localparam [31:0] PL_ROI_X0_MIN = 32'd0;
localparam [31:0] PL_ROI_X0_MAX = 32'd4095;
// ROI_X[27:16] roi_x1 (rw): last column (inclusive); roi_x0 <= roi_x1
localparam [31:0] PL_ROI_X1_LSB = 32'd16;
localparam [31:0] PL_ROI_X1_WIDTH = 32'd12;
localparam [31:0] PL_ROI_X1_MASK = 32'h0FFF0000;
localparam [31:0] PL_ROI_X1_RESET = 32'h00000FFF;
localparam [31:0] PL_ROI_X1_MIN = 32'd0;
localparam [31:0] PL_ROI_X1_MAX = 32'd4095;
// ROI_Y: candidate pixels must have roi_y0 <= y <= roi_y1
localparam [31:0] PL_REG_ROI_Y_OFFSET = 32'd36;
// ROI_Y reset word
localparam [31:0] PL_REG_ROI_Y_RESET = 32'h0FFF0000;
// ROI_Y[11:0] roi_y0 (rw): first row
localparam [31:0] PL_ROI_Y0_LSB = 32'd0;
localparam [31:0] PL_ROI_Y0_WIDTH = 32'd12;
localparam [31:0] PL_ROI_Y0_MASK = 32'h00000FFF;
localparam [31:0] PL_ROI_Y0_RESET = 32'h00000000;
localparam [31:0] PL_ROI_Y0_MIN = 32'd0;
localparam [31:0] PL_ROI_Y0_MAX = 32'd4095;
// ROI_Y[27:16] roi_y1 (rw): last row (inclusive); roi_y0 <= roi_y1
localparam [31:0] PL_ROI_Y1_LSB = 32'd16;
localparam [31:0] PL_ROI_Y1_WIDTH = 32'd12;
localparam [31:0] PL_ROI_Y1_MASK = 32'h0FFF0000;
localparam [31:0] PL_ROI_Y1_RESET = 32'h00000FFF;
localparam [31:0] PL_ROI_Y1_MIN = 32'd0;
localparam [31:0] PL_ROI_Y1_MAX = 32'd4095;
// SIZE_W: emitted components have min_w <= x1 - x0 + 1 <= max_w
localparam [31:0] PL_REG_SIZE_W_OFFSET = 32'd40;
// SIZE_W reset word
localparam [31:0] PL_REG_SIZE_W_RESET = 32'h1000000C;
// SIZE_W[12:0] min_w (rw): narrowest bbox
localparam [31:0] PL_MIN_W_LSB = 32'd0;
localparam [31:0] PL_MIN_W_WIDTH = 32'd13;
localparam [31:0] PL_MIN_W_MASK = 32'h00001FFF;
localparam [31:0] PL_MIN_W_RESET = 32'h0000000C;
localparam [31:0] PL_MIN_W_MIN = 32'd1;
localparam [31:0] PL_MIN_W_MAX = 32'd4096;
// SIZE_W[28:16] max_w (rw): widest bbox; min_w <= max_w
localparam [31:0] PL_MAX_W_LSB = 32'd16;
localparam [31:0] PL_MAX_W_WIDTH = 32'd13;
localparam [31:0] PL_MAX_W_MASK = 32'h1FFF0000;
localparam [31:0] PL_MAX_W_RESET = 32'h00001000;
localparam [31:0] PL_MAX_W_MIN = 32'd1;
localparam [31:0] PL_MAX_W_MAX = 32'd4096;
// SIZE_H: emitted components have min_h <= y1 - y0 + 1 <= max_h
localparam [31:0] PL_REG_SIZE_H_OFFSET = 32'd44;
// SIZE_H reset word
localparam [31:0] PL_REG_SIZE_H_RESET = 32'h02000004;
// SIZE_H[12:0] min_h (rw): lowest bbox
localparam [31:0] PL_MIN_H_LSB = 32'd0;
localparam [31:0] PL_MIN_H_WIDTH = 32'd13;
localparam [31:0] PL_MIN_H_MASK = 32'h00001FFF;
localparam [31:0] PL_MIN_H_RESET = 32'h00000004;
localparam [31:0] PL_MIN_H_MIN = 32'd1;
localparam [31:0] PL_MIN_H_MAX = 32'd4096;
// SIZE_H[28:16] max_h (rw): tallest bbox; min_h <= max_h
localparam [31:0] PL_MAX_H_LSB = 32'd16;
localparam [31:0] PL_MAX_H_WIDTH = 32'd13;
localparam [31:0] PL_MAX_H_MASK = 32'h1FFF0000;
localparam [31:0] PL_MAX_H_RESET = 32'h00000200;
localparam [31:0] PL_MAX_H_MIN = 32'd1;
localparam [31:0] PL_MAX_H_MAX = 32'd4096;
// SIZE_AREA: emitted components have at least min_area pixels
localparam [31:0] PL_REG_SIZE_AREA_OFFSET = 32'd48;
// SIZE_AREA reset word
localparam [31:0] PL_REG_SIZE_AREA_RESET = 32'h00000040;
// SIZE_AREA[23:0] min_area (rw): fewest pixels
localparam [31:0] PL_MIN_AREA_LSB = 32'd0;
localparam [31:0] PL_MIN_AREA_WIDTH = 32'd24;
localparam [31:0] PL_MIN_AREA_MASK = 32'h00FFFFFF;
localparam [31:0] PL_MIN_AREA_RESET = 32'h00000040;
localparam [31:0] PL_MIN_AREA_MIN = 32'd1;
localparam [31:0] PL_MIN_AREA_MAX = 32'd16777215;
// LIMITS: record budget and shape limit
localparam [31:0] PL_REG_LIMITS_OFFSET = 32'd52;
// LIMITS reset word
localparam [31:0] PL_REG_LIMITS_RESET = 32'h00001080;
// LIMITS[7:0] record_limit (rw): most records per frame (<= MAX_RECORDS); more sets RECORD_OVERFLOW
localparam [31:0] PL_RECORD_LIMIT_LSB = 32'd0;
localparam [31:0] PL_RECORD_LIMIT_WIDTH = 32'd8;
localparam [31:0] PL_RECORD_LIMIT_MASK = 32'h000000FF;
localparam [31:0] PL_RECORD_LIMIT_RESET = 32'h00000080;
localparam [31:0] PL_RECORD_LIMIT_MIN = 32'd1;
localparam [31:0] PL_RECORD_LIMIT_MAX = 32'd128;
// LIMITS[15:8] min_aspect (rw): emitted components have 16 * width >= min_aspect * height (aspect in 1/16; 0: off)
localparam [31:0] PL_MIN_ASPECT_LSB = 32'd8;
localparam [31:0] PL_MIN_ASPECT_WIDTH = 32'd8;
localparam [31:0] PL_MIN_ASPECT_MASK = 32'h0000FF00;
localparam [31:0] PL_MIN_ASPECT_RESET = 32'h00000010;
localparam [31:0] PL_MIN_ASPECT_MIN = 32'd0;
localparam [31:0] PL_MIN_ASPECT_MAX = 32'd255;
// ID: identification (read only)
localparam [31:0] PL_REG_ID_OFFSET = 32'd64;
// ID reset word
localparam [31:0] PL_REG_ID_RESET = 32'h504C0001;
// ID[15:0] id_version (ro): register-map version (= table_version)
localparam [31:0] PL_ID_VERSION_LSB = 32'd0;
localparam [31:0] PL_ID_VERSION_WIDTH = 32'd16;
localparam [31:0] PL_ID_VERSION_MASK = 32'h0000FFFF;
localparam [31:0] PL_ID_VERSION_RESET = 32'h00000001;
localparam [31:0] PL_ID_VERSION_MIN = 32'd1;
localparam [31:0] PL_ID_VERSION_MAX = 32'd1;
// ID[31:16] id_magic (ro): 'PL' (plate locator)
localparam [31:0] PL_ID_MAGIC_LSB = 32'd16;
localparam [31:0] PL_ID_MAGIC_WIDTH = 32'd16;
localparam [31:0] PL_ID_MAGIC_MASK = 32'hFFFF0000;
localparam [31:0] PL_ID_MAGIC_RESET = 32'h0000504C;
localparam [31:0] PL_ID_MAGIC_MIN = 32'd20556;
localparam [31:0] PL_ID_MAGIC_MAX = 32'd20556;
// STATUS: last completed frame (read only; same values as its stream header)
localparam [31:0] PL_REG_STATUS_OFFSET = 32'd68;
// STATUS reset word
localparam [31:0] PL_REG_STATUS_RESET = 32'h00000000;
// STATUS[7:0] status_flags (ro): header flags
localparam [31:0] PL_STATUS_FLAGS_LSB = 32'd0;
localparam [31:0] PL_STATUS_FLAGS_WIDTH = 32'd8;
localparam [31:0] PL_STATUS_FLAGS_MASK = 32'h000000FF;
localparam [31:0] PL_STATUS_FLAGS_RESET = 32'h00000000;
localparam [31:0] PL_STATUS_FLAGS_MIN = 32'd0;
localparam [31:0] PL_STATUS_FLAGS_MAX = 32'd255;
// STATUS[15:8] status_thr (ro): threshold used
localparam [31:0] PL_STATUS_THR_LSB = 32'd8;
localparam [31:0] PL_STATUS_THR_WIDTH = 32'd8;
localparam [31:0] PL_STATUS_THR_MASK = 32'h0000FF00;
localparam [31:0] PL_STATUS_THR_RESET = 32'h00000000;
localparam [31:0] PL_STATUS_THR_MIN = 32'd0;
localparam [31:0] PL_STATUS_THR_MAX = 32'd255;
// STATUS[23:16] status_records (ro): records emitted
localparam [31:0] PL_STATUS_RECORDS_LSB = 32'd16;
localparam [31:0] PL_STATUS_RECORDS_WIDTH = 32'd8;
localparam [31:0] PL_STATUS_RECORDS_MASK = 32'h00FF0000;
localparam [31:0] PL_STATUS_RECORDS_RESET = 32'h00000000;
localparam [31:0] PL_STATUS_RECORDS_MIN = 32'd0;
localparam [31:0] PL_STATUS_RECORDS_MAX = 32'd128;
// FRAME_COUNT: frames completed since reset (read only, wraps)
localparam [31:0] PL_REG_FRAME_COUNT_OFFSET = 32'd72;
// FRAME_COUNT reset word
localparam [31:0] PL_REG_FRAME_COUNT_RESET = 32'h00000000;
// FRAME_COUNT[31:0] frame_count (ro): frame number the next frame gets
localparam [31:0] PL_FRAME_COUNT_LSB = 32'd0;
localparam [31:0] PL_FRAME_COUNT_WIDTH = 32'd32;
localparam [31:0] PL_FRAME_COUNT_MASK = 32'hFFFFFFFF;
localparam [31:0] PL_FRAME_COUNT_RESET = 32'h00000000;
localparam [31:0] PL_FRAME_COUNT_MIN = 32'd0;
localparam [31:0] PL_FRAME_COUNT_MAX = 32'd4294967295;
// ERRORS: malformed video input (read only; cleared by reset only)
localparam [31:0] PL_REG_ERRORS_OFFSET = 32'd76;
// ERRORS reset word
localparam [31:0] PL_REG_ERRORS_RESET = 32'h00000000;
// ERRORS[0:0] err_long_line (ro): last aborted frame: no tlast on pixel frame_width - 1 of a line (line too long, or tlast missing)
localparam [31:0] PL_ERR_LONG_LINE_LSB = 32'd0;
localparam [31:0] PL_ERR_LONG_LINE_WIDTH = 32'd1;
localparam [31:0] PL_ERR_LONG_LINE_MASK = 32'h00000001;
localparam [31:0] PL_ERR_LONG_LINE_RESET = 32'h00000000;
localparam [31:0] PL_ERR_LONG_LINE_MIN = 32'd0;
localparam [31:0] PL_ERR_LONG_LINE_MAX = 32'd1;
// ERRORS[1:1] err_short_line (ro): last aborted frame: tlast before pixel frame_width - 1 (line too short)
localparam [31:0] PL_ERR_SHORT_LINE_LSB = 32'd1;
localparam [31:0] PL_ERR_SHORT_LINE_WIDTH = 32'd1;
localparam [31:0] PL_ERR_SHORT_LINE_MASK = 32'h00000002;
localparam [31:0] PL_ERR_SHORT_LINE_RESET = 32'h00000000;
localparam [31:0] PL_ERR_SHORT_LINE_MIN = 32'd0;
localparam [31:0] PL_ERR_SHORT_LINE_MAX = 32'd1;
// ERRORS[2:2] err_sof_mid (ro): last aborted frame: tuser inside the frame (also a frame cut short); that beat starts the next frame
localparam [31:0] PL_ERR_SOF_MID_LSB = 32'd2;
localparam [31:0] PL_ERR_SOF_MID_WIDTH = 32'd1;
localparam [31:0] PL_ERR_SOF_MID_MASK = 32'h00000004;
localparam [31:0] PL_ERR_SOF_MID_RESET = 32'h00000000;
localparam [31:0] PL_ERR_SOF_MID_MIN = 32'd0;
localparam [31:0] PL_ERR_SOF_MID_MAX = 32'd1;
// ERRORS[3:3] err_frame_size (ro): last aborted frame: FRAME_SIZE invalid at its start (0, or above the synthesised MAX_WIDTH / MAX_HEIGHT)
localparam [31:0] PL_ERR_FRAME_SIZE_LSB = 32'd3;
localparam [31:0] PL_ERR_FRAME_SIZE_WIDTH = 32'd1;
localparam [31:0] PL_ERR_FRAME_SIZE_MASK = 32'h00000008;
localparam [31:0] PL_ERR_FRAME_SIZE_RESET = 32'h00000000;
localparam [31:0] PL_ERR_FRAME_SIZE_MIN = 32'd0;
localparam [31:0] PL_ERR_FRAME_SIZE_MAX = 32'd1;
// ERRORS[4:4] err_orphan (ro): pixels arrived outside a frame and were dropped (the rest of an aborted frame, a stream joined mid-frame)
localparam [31:0] PL_ERR_ORPHAN_LSB = 32'd4;
localparam [31:0] PL_ERR_ORPHAN_WIDTH = 32'd1;
localparam [31:0] PL_ERR_ORPHAN_MASK = 32'h00000010;
localparam [31:0] PL_ERR_ORPHAN_RESET = 32'h00000000;
localparam [31:0] PL_ERR_ORPHAN_MIN = 32'd0;
localparam [31:0] PL_ERR_ORPHAN_MAX = 32'd1;
// ERRORS[31:16] err_aborts (ro): frames aborted since reset (wraps)
localparam [31:0] PL_ERR_ABORTS_LSB = 32'd16;
localparam [31:0] PL_ERR_ABORTS_WIDTH = 32'd16;
localparam [31:0] PL_ERR_ABORTS_MASK = 32'hFFFF0000;
localparam [31:0] PL_ERR_ABORTS_RESET = 32'h00000000;
localparam [31:0] PL_ERR_ABORTS_MIN = 32'd0;
localparam [31:0] PL_ERR_ABORTS_MAX = 32'd65535;
// FRAME_SIZE: size of the incoming frames, sampled at each frame's first pixel
localparam [31:0] PL_REG_FRAME_SIZE_OFFSET = 32'd80;
// FRAME_SIZE reset word
localparam [31:0] PL_REG_FRAME_SIZE_RESET = 32'h00000000;
// FRAME_SIZE[12:0] frame_width (rw): W; 0 (the reset value): every frame is refused until the DSP writes the size
localparam [31:0] PL_FRAME_WIDTH_LSB = 32'd0;
localparam [31:0] PL_FRAME_WIDTH_WIDTH = 32'd13;
localparam [31:0] PL_FRAME_WIDTH_MASK = 32'h00001FFF;
localparam [31:0] PL_FRAME_WIDTH_RESET = 32'h00000000;
localparam [31:0] PL_FRAME_WIDTH_MIN = 32'd0;
localparam [31:0] PL_FRAME_WIDTH_MAX = 32'd4096;
// FRAME_SIZE[28:16] frame_height (rw): H; 0: every frame is refused
localparam [31:0] PL_FRAME_HEIGHT_LSB = 32'd16;
localparam [31:0] PL_FRAME_HEIGHT_WIDTH = 32'd13;
localparam [31:0] PL_FRAME_HEIGHT_MASK = 32'h1FFF0000;
localparam [31:0] PL_FRAME_HEIGHT_RESET = 32'h00000000;
localparam [31:0] PL_FRAME_HEIGHT_MIN = 32'd0;
localparam [31:0] PL_FRAME_HEIGHT_MAX = 32'd4096;
// MONITOR: frame monitor: video status of the last frame (read only; cleared by reset only)
localparam [31:0] PL_REG_MONITOR_OFFSET = 32'd84;
// MONITOR reset word
localparam [31:0] PL_REG_MONITOR_RESET = 32'h00000000;
// MONITOR[0:0] mon_valid (ro): 1: the monitor fields hold the last frame's status (0 from reset until a frame ends or is aborted)
localparam [31:0] PL_MON_VALID_LSB = 32'd0;
localparam [31:0] PL_MON_VALID_WIDTH = 32'd1;
localparam [31:0] PL_MON_VALID_MASK = 32'h00000001;
localparam [31:0] PL_MON_VALID_RESET = 32'h00000000;
localparam [31:0] PL_MON_VALID_MIN = 32'd0;
localparam [31:0] PL_MON_VALID_MAX = 32'd1;
// MONITOR[1:1] mon_aborted (ro): the last frame was aborted (ERRORS gives the cause): mon_luma and SIGNATURE are 0
localparam [31:0] PL_MON_ABORTED_LSB = 32'd1;
localparam [31:0] PL_MON_ABORTED_WIDTH = 32'd1;
localparam [31:0] PL_MON_ABORTED_MASK = 32'h00000002;
localparam [31:0] PL_MON_ABORTED_RESET = 32'h00000000;
localparam [31:0] PL_MON_ABORTED_MIN = 32'd0;
localparam [31:0] PL_MON_ABORTED_MAX = 32'd1;
// MONITOR[15:8] mon_luma (ro): floor(sum of grey / (W * H)) of the last frame: a covered lens or a dark sensor reads low
localparam [31:0] PL_MON_LUMA_LSB = 32'd8;
localparam [31:0] PL_MON_LUMA_WIDTH = 32'd8;
localparam [31:0] PL_MON_LUMA_MASK = 32'h0000FF00;
localparam [31:0] PL_MON_LUMA_RESET = 32'h00000000;
localparam [31:0] PL_MON_LUMA_MIN = 32'd0;
localparam [31:0] PL_MON_LUMA_MAX = 32'd255;
// MONITOR[31:16] mon_frames (ro): frames monitored since reset, ended or aborted (wraps): a change says a new status is latched
localparam [31:0] PL_MON_FRAMES_LSB = 32'd16;
localparam [31:0] PL_MON_FRAMES_WIDTH = 32'd16;
localparam [31:0] PL_MON_FRAMES_MASK = 32'hFFFF0000;
localparam [31:0] PL_MON_FRAMES_RESET = 32'h00000000;
localparam [31:0] PL_MON_FRAMES_MIN = 32'd0;
localparam [31:0] PL_MON_FRAMES_MAX = 32'd65535;
// SIGNATURE: frame monitor: signature of the last frame (read only; latched with MONITOR)
localparam [31:0] PL_REG_SIGNATURE_OFFSET = 32'd88;
// SIGNATURE reset word
localparam [31:0] PL_REG_SIGNATURE_RESET = 32'h00000000;
// SIGNATURE[31:0] mon_signature (ro): CRC-32 (zlib) of the last frame's RGB888 bytes, row by row: a frozen camera repeats it; 0 if aborted
localparam [31:0] PL_MON_SIGNATURE_LSB = 32'd0;
localparam [31:0] PL_MON_SIGNATURE_WIDTH = 32'd32;
localparam [31:0] PL_MON_SIGNATURE_MASK = 32'hFFFFFFFF;
localparam [31:0] PL_MON_SIGNATURE_RESET = 32'h00000000;
localparam [31:0] PL_MON_SIGNATURE_MIN = 32'd0;
localparam [31:0] PL_MON_SIGNATURE_MAX = 32'd4294967295;
// record stream version
localparam [31:0] PL_STREAM_VERSION = 32'd1;
// header magic, bytes 'PFCL'
localparam [31:0] PL_STREAM_MAGIC = 32'h4C434650;
// trailer magic, bytes 'PFCE'
localparam [31:0] PL_STREAM_TRAILER_MAGIC = 32'h45434650;
// bytes in the header
localparam [31:0] PL_HDR_BYTES = 32'd32;
// header magic (u32): 0x4C434650, the bytes 'PFCL'
localparam [31:0] PL_HDR_MAGIC_OFFSET = 32'd0;
localparam [31:0] PL_HDR_MAGIC_SIZE = 32'd4;
// header version (u16): stream version
localparam [31:0] PL_HDR_VERSION_OFFSET = 32'd4;
localparam [31:0] PL_HDR_VERSION_SIZE = 32'd2;
// header header_bytes (u16): size of this header
localparam [31:0] PL_HDR_HEADER_BYTES_OFFSET = 32'd6;
localparam [31:0] PL_HDR_HEADER_BYTES_SIZE = 32'd2;
// header record_bytes (u16): size of one record
localparam [31:0] PL_HDR_RECORD_BYTES_OFFSET = 32'd8;
localparam [31:0] PL_HDR_RECORD_BYTES_SIZE = 32'd2;
// header flags (u16): frame flags (see flags)
localparam [31:0] PL_HDR_FLAGS_OFFSET = 32'd10;
localparam [31:0] PL_HDR_FLAGS_SIZE = 32'd2;
// header frame_number (u32): frames since reset, from 0, wraps at 2^32
localparam [31:0] PL_HDR_FRAME_NUMBER_OFFSET = 32'd12;
localparam [31:0] PL_HDR_FRAME_NUMBER_SIZE = 32'd4;
// header width (u16): frame width W
localparam [31:0] PL_HDR_WIDTH_OFFSET = 32'd16;
localparam [31:0] PL_HDR_WIDTH_SIZE = 32'd2;
// header height (u16): frame height H
localparam [31:0] PL_HDR_HEIGHT_OFFSET = 32'd18;
localparam [31:0] PL_HDR_HEIGHT_SIZE = 32'd2;
// header record_count (u16): records that follow (<= record_limit)
localparam [31:0] PL_HDR_RECORD_COUNT_OFFSET = 32'd20;
localparam [31:0] PL_HDR_RECORD_COUNT_SIZE = 32'd2;
// header passed_count (u16): labelled components passing the size filters
localparam [31:0] PL_HDR_PASSED_COUNT_OFFSET = 32'd22;
localparam [31:0] PL_HDR_PASSED_COUNT_SIZE = 32'd2;
// header component_count (u16): labelled components (<= LABELS_MAX)
localparam [31:0] PL_HDR_COMPONENT_COUNT_OFFSET = 32'd24;
localparam [31:0] PL_HDR_COMPONENT_COUNT_SIZE = 32'd2;
// header threshold (u8): edge threshold used for this frame
localparam [31:0] PL_HDR_THRESHOLD_OFFSET = 32'd26;
localparam [31:0] PL_HDR_THRESHOLD_SIZE = 32'd1;
// header mean_edge (u8): floor(sum of edge / (W*H)) of this frame
localparam [31:0] PL_HDR_MEAN_EDGE_OFFSET = 32'd27;
localparam [31:0] PL_HDR_MEAN_EDGE_SIZE = 32'd1;
// header top_runs (u32): top runs of the candidate mask (may exceed LABELS_MAX)
localparam [31:0] PL_HDR_TOP_RUNS_OFFSET = 32'd28;
localparam [31:0] PL_HDR_TOP_RUNS_SIZE = 32'd4;
// bytes in the record
localparam [31:0] PL_REC_BYTES = 32'd72;
// record x0 (u16): bbox first column
localparam [31:0] PL_REC_X0_OFFSET = 32'd0;
localparam [31:0] PL_REC_X0_SIZE = 32'd2;
// record y0 (u16): bbox first row (row of the first pixel)
localparam [31:0] PL_REC_Y0_OFFSET = 32'd2;
localparam [31:0] PL_REC_Y0_SIZE = 32'd2;
// record x1 (u16): bbox last column (inclusive)
localparam [31:0] PL_REC_X1_OFFSET = 32'd4;
localparam [31:0] PL_REC_X1_SIZE = 32'd2;
// record y1 (u16): bbox last row (inclusive)
localparam [31:0] PL_REC_Y1_OFFSET = 32'd6;
localparam [31:0] PL_REC_Y1_SIZE = 32'd2;
// record first_x (u16): column of the first pixel in raster order (in row y0)
localparam [31:0] PL_REC_FIRST_X_OFFSET = 32'd8;
localparam [31:0] PL_REC_FIRST_X_SIZE = 32'd2;
// record top_run_count (u16): top runs of the component (labels it used)
localparam [31:0] PL_REC_TOP_RUN_COUNT_OFFSET = 32'd10;
localparam [31:0] PL_REC_TOP_RUN_COUNT_SIZE = 32'd2;
// record area (u32): pixels
localparam [31:0] PL_REC_AREA_OFFSET = 32'd12;
localparam [31:0] PL_REC_AREA_SIZE = 32'd4;
// record run_count (u32): horizontal runs of the candidate mask
localparam [31:0] PL_REC_RUN_COUNT_OFFSET = 32'd16;
localparam [31:0] PL_REC_RUN_COUNT_SIZE = 32'd4;
// record edge_count (u32): pixels with edge_bin = 1
localparam [31:0] PL_REC_EDGE_COUNT_OFFSET = 32'd20;
localparam [31:0] PL_REC_EDGE_COUNT_SIZE = 32'd4;
// record edge_sum (u32): sum of edge strength
localparam [31:0] PL_REC_EDGE_SUM_OFFSET = 32'd24;
localparam [31:0] PL_REC_EDGE_SUM_SIZE = 32'd4;
// record transitions (u32): pixels with edge_bin = 1 whose left neighbour has edge_bin = 0
localparam [31:0] PL_REC_TRANSITIONS_OFFSET = 32'd28;
localparam [31:0] PL_REC_TRANSITIONS_SIZE = 32'd4;
// record blue_count (u32): pixels in the blue mask
localparam [31:0] PL_REC_BLUE_COUNT_OFFSET = 32'd32;
localparam [31:0] PL_REC_BLUE_COUNT_SIZE = 32'd4;
// record yellow_count (u32): pixels in the yellow mask
localparam [31:0] PL_REC_YELLOW_COUNT_OFFSET = 32'd36;
localparam [31:0] PL_REC_YELLOW_COUNT_SIZE = 32'd4;
// record green_count (u32): pixels in the green mask
localparam [31:0] PL_REC_GREEN_COUNT_OFFSET = 32'd40;
localparam [31:0] PL_REC_GREEN_COUNT_SIZE = 32'd4;
// record white_count (u32): pixels in the white mask
localparam [31:0] PL_REC_WHITE_COUNT_OFFSET = 32'd44;
localparam [31:0] PL_REC_WHITE_COUNT_SIZE = 32'd4;
// record colour_count (u32): pixels in the plate-colour mask (enabled classes OR-ed)
localparam [31:0] PL_REC_COLOUR_COUNT_OFFSET = 32'd48;
localparam [31:0] PL_REC_COLOUR_COUNT_SIZE = 32'd4;
// record reserved (u32): 0 (aligns the sums)
localparam [31:0] PL_REC_RESERVED_OFFSET = 32'd52;
localparam [31:0] PL_REC_RESERVED_SIZE = 32'd4;
// record sum_x (u64): sum of x over the pixels (< 2^36)
localparam [31:0] PL_REC_SUM_X_OFFSET = 32'd56;
localparam [31:0] PL_REC_SUM_X_SIZE = 32'd8;
// record sum_y (u64): sum of y over the pixels (< 2^36)
localparam [31:0] PL_REC_SUM_Y_OFFSET = 32'd64;
localparam [31:0] PL_REC_SUM_Y_SIZE = 32'd8;
// bytes in the trailer
localparam [31:0] PL_TRL_BYTES = 32'd12;
// trailer trailer_magic (u32): 0x45434650, the bytes 'PFCE'
localparam [31:0] PL_TRL_TRAILER_MAGIC_OFFSET = 32'd0;
localparam [31:0] PL_TRL_TRAILER_MAGIC_SIZE = 32'd4;
// trailer total_bytes (u32): header + records + trailer
localparam [31:0] PL_TRL_TOTAL_BYTES_OFFSET = 32'd4;
localparam [31:0] PL_TRL_TOTAL_BYTES_SIZE = 32'd4;
// trailer crc32 (u32): CRC-32 of every byte before this field
localparam [31:0] PL_TRL_CRC32_OFFSET = 32'd8;
localparam [31:0] PL_TRL_CRC32_SIZE = 32'd4;
// header flag bit 0: passed_count > record_limit: only the first record_limit were sent
localparam [31:0] PL_FLAG_RECORD_OVERFLOW = 32'd1;
// header flag bit 1: top_runs > LABELS_MAX: components with a top run past the table are missing
localparam [31:0] PL_FLAG_LABEL_OVERFLOW = 32'd2;
// header flag bit 2: threshold came from the previous frame's mean edge
localparam [31:0] PL_FLAG_THR_ADAPTIVE = 32'd4;
// header flag bit 3: candidate mask was gated by the dilated plate-colour mask
localparam [31:0] PL_FLAG_COLOUR_GATE = 32'd8;
// stream status: stream is well formed
localparam [31:0] PL_STREAM_OK = 32'd0;
// stream status: fewer bytes than the header announces
localparam [31:0] PL_STREAM_TRUNCATED = 32'd1;
// stream status: header or trailer magic is wrong
localparam [31:0] PL_STREAM_BAD_MAGIC = 32'h00000002;
// stream status: stream version is not supported
localparam [31:0] PL_STREAM_BAD_VERSION = 32'd3;
// stream status: sizes disagree: header_bytes, record_bytes, total_bytes or extra bytes
localparam [31:0] PL_STREAM_BAD_LENGTH = 32'd4;
// stream status: CRC-32 does not match
localparam [31:0] PL_STREAM_BAD_CRC = 32'd5;
// stream status: a field is out of range (bbox outside the frame, count above limit)
localparam [31:0] PL_STREAM_BAD_RECORD = 32'd6;

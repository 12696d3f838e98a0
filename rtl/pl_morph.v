// pl_morph: stage 4, the candidate mask's morphology (docs/locate-stages.md section 4), outside = 0 everywhere.
//
//   pl_close_rows  closed: row gaps of at most close_gap zeros between two edge_bin pixels become 1.
//                  A 64-bit delay line; the output for position p is final once the input is at p + close_gap.
//   pl_erode_rect  f(y, x) = 1 when the open_h x open_w rectangle with bottom-right corner (y, x) lies inside
//                  the image and inside `closed`: a 3-bit per-column count of consecutive ones (one line
//                  buffer) and a per-row count of columns whose count reaches open_h. No lag.
//   pl_dilate_rect out(y, x) = 1 when some f = 1 lies in rows y + a_r - (M-1) .. y + a_r and columns
//                  x + a_c - (K-1) .. x + a_c: a per-column distance to the last 1 (one line buffer) and a
//                  K-bit shift register masked at the row ends. The opening uses M = open_h, K = open_w,
//                  a_r = M - 1, a_c = K - 1 (every placement covering the pixel); the colour gate uses
//                  M = K = 2 r + 1, a_r = a_c = r (the square centred on the pixel).
//   pl_morph       closed -> opened: pl_close_rows, pl_erode_rect, pl_dilate_rect.
//
// The line buffers hold counts instead of open_h - 1 one-bit rows: 3 bits for the erosion and 4 bits for the
// dilation per column, whatever open_h is.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_close_rows #(
    parameter XW = 13,  // bits of x and width
    parameter YW = 16   // bits of y
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [5:0]    cfg_close_gap,
    input  wire          in_bit,
    input  wire [XW-1:0] in_x,
    input  wire          in_inside,  // (no in_y: the output position comes from pl_pos)
    input  wire          in_first,
    output wire          out_bit,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

reg [62:0] d_reg = 63'd0;   // bit k: the pixel k + 1 steps before the current one
reg [6:0]  zc_reg = 7'd0;   // zeros since the last 1 of this row (saturates at 64)
reg        seen_reg = 1'b0; // a 1 has been seen in this row

wire b = in_inside && in_bit;
wire row_start = (in_x == 0);
wire seen = seen_reg && !row_start;
wire [6:0] zc = row_start ? 7'd0 : zc_reg;
wire fill = b && seen && (zc != 0) && (zc <= {1'b0, cfg_close_gap});
// bits 1 .. zc: the gap being closed (a per-bit compare with zc, no 64-bit shift and subtract)
reg [63:0] fill_mask;
integer k;
always @(*) begin
    fill_mask[0] = 1'b0;
    for (k = 1; k < 64; k = k + 1) fill_mask[k] = fill && (zc >= k[6:0]);
end
wire [63:0] d_next = {d_reg, b} | fill_mask;  // bit k: the pixel k steps back, gaps filled

wire [XW-1:0] cx;
wire [YW-1:0] cy;
wire c_inside, c_first;
pl_pos #(.XW(XW), .YW(YW), .IW(2), .LW(7)) pos_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .lag({1'b0, cfg_close_gap}), .in_first(in_first),
    .x(cx), .y(cy), .idx(), .active(), .inimg(c_inside), .first(c_first), .xr(), .last_row()
);

always @(posedge clk) begin
    if (clr) begin
        d_reg    <= 63'd0;
        zc_reg   <= 7'd0;
        seen_reg <= 1'b0;
    end else if (ce) begin
        d_reg    <= d_next[62:0];
        seen_reg <= seen || b;
        zc_reg   <= b ? 7'd0 : ((zc == 7'd64) ? zc : zc + 1'b1);
    end
end

pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(c_inside && d_next[cfg_close_gap]),
    .in_x(cx), .in_y(cy), .in_inside(c_inside), .in_first(c_first),
    .out_val(out_bit), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule


module pl_erode_rect #(
    parameter MAX_WIDTH = 4096,  // line-buffer depth
    parameter XW = 13,           // bits of x and width
    parameter YW = 16,           // bits of y
    parameter AW = 12            // line-buffer address bits
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [2:0]    cfg_rows,  // M, 1..7
    input  wire [3:0]    cfg_cols,  // K, 1..15
    input  wire          in_bit,
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    output wire          out_bit,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

wire [2:0] q;                 // per column: consecutive ones ending in the previous row (saturates at 7)
reg       b1_reg = 1'b0;
reg [XW-1:0] x1_reg = 0;
reg [YW-1:0] y1_reg = 0;
reg       in1_reg = 1'b0, f1_reg = 1'b0;
reg [3:0] hc_reg = 4'd0;      // columns in a row whose count reaches M (saturates at 15)

wire top = (y1_reg == 0);
wire [2:0] vc_above = top ? 3'd0 : q;
wire [2:0] vc_new = b1_reg ? ((vc_above == 3'd7) ? vc_above : vc_above + 1'b1) : 3'd0;
wire [3:0] hc = (x1_reg == 0) ? 4'd0 : hc_reg;
// vc_new >= M and hc_new >= K with the line-buffer word q (a slow block-RAM output) one compare from the
// result: vc_new >= M <=> M = 0, or a 1 here and (q + 1 >= M, saturating: q >= M - 1; top row: M = 1); the
// count of the row (hc + 1 >= K) comes from registers alone
// m_ok[v] = (v + 1 >= M, or v = 7), a table of the configuration registered beside the data path: the
// test of q is then one table look-up (the configuration is set before the frame's clear)
reg [7:0] m_ok = 8'd0;
integer v;
always @(posedge clk) begin
    for (v = 0; v < 8; v = v + 1) m_ok[v] <= (v + 1 >= cfg_rows) || (v == 7);
end
wire vok = (cfg_rows == 3'd0) || (b1_reg && (top ? (cfg_rows == 3'd1) : m_ok[q]));
wire [3:0] hc_inc = (hc == 4'd15) ? hc : hc + 1'b1;
wire [3:0] hc_new = vok ? hc_inc : 4'd0;
wire f_ok = (cfg_cols == 4'd0) || (vok && (hc_inc >= cfg_cols));

pl_linebuf #(.DW(3), .DEPTH(MAX_WIDTH), .AW(AW), .XW(XW)) lb (
    .clk(clk), .ce(ce), .rd_x(in_x), .wr_x(x1_reg), .wr_data(vc_new), .q(q),
    .q_mem(), .q_fwd(), .q_fwd_sel()
);

always @(posedge clk) begin
    if (ce) begin
        b1_reg  <= in_inside && in_bit;
        x1_reg  <= in_x;
        y1_reg  <= in_y;
        in1_reg <= in_inside;
        f1_reg  <= in_first;
        hc_reg  <= hc_new;
    end
    if (clr) begin
        in1_reg <= 1'b0; f1_reg <= 1'b0; b1_reg <= 1'b0;
    end
end

pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(in1_reg && f_ok),
    .in_x(x1_reg), .in_y(y1_reg), .in_inside(in1_reg), .in_first(f1_reg),
    .out_val(out_bit), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule


module pl_dilate_rect #(
    parameter MAX_WIDTH = 4096,  // line-buffer depth
    parameter XW = 13,           // bits of x and width
    parameter YW = 16,           // bits of y
    parameter AW = 12            // line-buffer address bits
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [3:0]    cfg_rows,  // M, 1..15
    input  wire [3:0]    cfg_cols,  // K, 1..15
    input  wire [2:0]    cfg_ar,    // rows of lag (anchor), <= M - 1
    input  wire [3:0]    cfg_ac,    // columns of lag (anchor), <= K - 1
    input  wire          in_bit,
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    output wire          out_bit,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

wire [3:0] q;                  // per column: rows since the last 1 (saturates at 15)
reg       b1_reg = 1'b0;
reg [XW-1:0] x1_reg = 0;   // column of one step ago: the line buffer's write address
reg [YW-1:0] y1_reg = 0;
reg [13:0] sr_reg = 14'd0;     // bit j: the column j + 1 steps back is within M rows of a 1

wire top = (y1_reg == 0);
wire [3:0] d_above = top ? 4'd15 : q;
wire [3:0] d_new = b1_reg ? 4'd0 : ((d_above == 4'd15) ? d_above : d_above + 1'b1);
// d_new < M with the line-buffer word q (a slow block-RAM output) one table look-up from the result: a 1
// here (0 < M), else not the top row and q + 1 < M (q = 15 saturates: never below M <= 15). m_lt[v] =
// (v + 1 < M) is registered beside the data path (the configuration is set before the frame's clear).
reg [15:0] m_lt = 16'd0;
integer v;
always @(posedge clk) begin
    for (v = 0; v < 16; v = v + 1) m_lt[v] <= (v + 1 < cfg_rows);
end
wire [3:0] q_mem, q_fwd;
wire q_fwd_sel;
wire g = b1_reg ? (cfg_rows != 4'd0) : (!top && (q_fwd_sel ? m_lt[q_fwd] : m_lt[q_mem]));
wire [14:0] sr_new = {sr_reg, g};

pl_linebuf #(.DW(4), .DEPTH(MAX_WIDTH), .AW(AW), .XW(XW)) lb (
    .clk(clk), .ce(ce), .rd_x(in_x), .wr_x(x1_reg), .wr_data(d_new), .q(q),
    .q_mem(q_mem), .q_fwd(q_fwd), .q_fwd_sel(q_fwd_sel)
);

// position being computed: a_r rows and a_c columns behind the input, plus the line-buffer read
wire [XW-1:0] cx, c_xr;
wire [YW-1:0] cy;
wire c_inside, c_first;
// registered: width and the configuration are set before the frame's clear, and the lag is first used at
// in_first, steps later
reg [XW+3:0] lag = 0;
always @(posedge clk) lag <= cfg_ar * width + {{XW{1'b0}}, cfg_ac} + 1'b1;
pl_pos #(.XW(XW), .YW(YW), .IW(2), .LW(XW+4), .REG(1)) pos_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .lag(lag), .in_first(in_first),
    .x(cx), .y(cy), .idx(), .active(), .inimg(c_inside), .first(c_first), .xr(c_xr), .last_row()
);

// bit j of sr_new is column cx + a_c - j of the output's row; it counts when j < K and that column lies
// inside the row: j <= cx + a_c (not left of column 0) and j + (W - 1 - cx) >= a_c (not right of W - 1).
// j and a_c are below 16, so cx and W - 1 - cx (c_xr, a register of pl_pos) saturated at 15 decide the same,
// with 5-bit sums instead of full-width ones.
wire [4:0] left_sat = (|cx[XW-1:4]) ? 5'd15 : {1'b0, cx[3:0]};
wire [4:0] right_sat = (|c_xr[XW-1:4]) ? 5'd15 : {1'b0, c_xr[3:0]};
wire [31:0] k_cols = {28'd0, cfg_cols};
wire [31:0] a_cols = {28'd0, cfg_ac};
wire [31:0] left_room = {27'd0, left_sat} + a_cols;
wire [31:0] right_room = {27'd0, right_sat};
// the columns to the left (sr_reg, registers) apart from the current one (g, after the line buffer): g
// enters the result last
reg any_left;
integer j;
always @(*) begin
    any_left = 1'b0;
    for (j = 1; j < 15; j = j + 1) begin
        if (j < k_cols && j <= left_room && j + right_room >= a_cols && sr_new[j]) begin
            any_left = 1'b1;
        end
    end
end
wire use_here = (k_cols != 0) && (right_room >= a_cols);  // j = 0 (0 <= left_room always)

// one more register step before the output (the line buffer's block-RAM output goes into g, g into a
// flip-flop, nothing more in that clock); the output lags one step more, its position travels with it
wire a_g, a_left, a_here, a_inside, a_first;
wire [XW-1:0] a_x;
wire [YW-1:0] a_y;
pl_stage_reg #(.DW(3), .XW(XW), .YW(YW)) win_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val({g, c_inside && any_left, c_inside && use_here}),
    .in_x(cx), .in_y(cy), .in_inside(c_inside), .in_first(c_first),
    .out_val({a_g, a_left, a_here}), .out_x(a_x), .out_y(a_y), .out_inside(a_inside), .out_first(a_first)
);

always @(posedge clk) begin
    if (clr) begin
        sr_reg <= 14'd0;
    end else if (ce) begin
        sr_reg <= sr_new[13:0];
    end
    if (ce) begin
        b1_reg <= in_inside && in_bit;
        x1_reg <= in_x;
        y1_reg <= in_y;
    end
    if (clr) begin
        b1_reg <= 1'b0;
    end
end

pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(a_left || (a_here && a_g)),
    .in_x(a_x), .in_y(a_y), .in_inside(a_inside), .in_first(a_first),
    .out_val(out_bit), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule


module pl_morph #(
    parameter MAX_WIDTH = 4096,  // line-buffer depth
    parameter XW = 13,           // bits of x and width
    parameter YW = 16,           // bits of y
    parameter AW = 12            // line-buffer address bits
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [5:0]    cfg_close_gap,
    input  wire [2:0]    cfg_open_h,
    input  wire [3:0]    cfg_open_w,
    input  wire          in_bin,
    input  wire [XW-1:0] in_x,
    input  wire          in_inside,
    input  wire          in_first,
    output wire          closed_bit,
    output wire [XW-1:0] closed_x,
    output wire [YW-1:0] closed_y,
    output wire          closed_inside,
    output wire          closed_first,
    output wire          opened_bit,
    output wire [XW-1:0] opened_x,
    output wire [YW-1:0] opened_y,
    output wire          opened_inside,
    output wire          opened_first
);

wire f_bit, f_inside, f_first;
wire [XW-1:0] f_x;
wire [YW-1:0] f_y;

pl_close_rows #(.XW(XW), .YW(YW)) close_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .cfg_close_gap(cfg_close_gap),
    .in_bit(in_bin), .in_x(in_x), .in_inside(in_inside), .in_first(in_first),
    .out_bit(closed_bit), .out_x(closed_x), .out_y(closed_y), .out_inside(closed_inside),
    .out_first(closed_first)
);

pl_erode_rect #(.MAX_WIDTH(MAX_WIDTH), .XW(XW), .YW(YW), .AW(AW)) erode_inst (
    .clk(clk), .clr(clr), .ce(ce), .cfg_rows(cfg_open_h), .cfg_cols(cfg_open_w),
    .in_bit(closed_bit), .in_x(closed_x), .in_y(closed_y), .in_inside(closed_inside), .in_first(closed_first),
    .out_bit(f_bit), .out_x(f_x), .out_y(f_y), .out_inside(f_inside), .out_first(f_first)
);

pl_dilate_rect #(.MAX_WIDTH(MAX_WIDTH), .XW(XW), .YW(YW), .AW(AW)) dilate_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_rows({1'b0, cfg_open_h}), .cfg_cols(cfg_open_w), .cfg_ar(cfg_open_h - 1'b1), .cfg_ac(cfg_open_w - 1'b1),
    .in_bit(f_bit), .in_x(f_x), .in_y(f_y), .in_inside(f_inside), .in_first(f_first),
    .out_bit(opened_bit), .out_x(opened_x), .out_y(opened_y), .out_inside(opened_inside),
    .out_first(opened_first)
);

endmodule

`resetall

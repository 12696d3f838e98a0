// pl_edges: stage 3a, vertical-edge strength: edge = min(255, |Sobel-x| >> EDGE_SHIFT), 0 on the outermost
// rows and columns (docs/locate-stages.md section 3).
//
// Two grey line buffers (MAX_WIDTH x 8 bit, one read and one write port each) give a 3-pixel column per input
// pixel; a 3-column shift register of those columns is the window. The output for position p is computed
// when the input is at raster position p + W + 1 (row below, column right; the right neighbour of the last
// column is the first pixel of the row after next, which the border rule makes irrelevant); the Sobel then
// works on the window registered one step later.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_edges #(
    parameter MAX_WIDTH = 4096,  // deepest line buffer (pixels)
    parameter XW = 13,           // bits of x and width
    parameter YW = 16,           // bits of y
    parameter AW = 12            // line-buffer address bits, 2^AW >= MAX_WIDTH
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [7:0]    in_grey,
    input  wire [XW-1:0] in_x,
    input  wire          in_inside,  // (no in_y: the output position comes from pl_pos)
    input  wire          in_first,
    output wire [7:0]    out_edge,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

`include "pl_params.vh"

reg [7:0] p1_reg = 8'd0;
reg [XW-1:0] x1_reg = 0;   // column of one step ago: the line buffers' write address
// window columns: c1 = one step older than the current column, c2 = two steps older
reg [7:0] c1_t = 8'd0, c1_m = 8'd0, c1_b = 8'd0;
reg [7:0] c2_t = 8'd0, c2_m = 8'd0, c2_b = 8'd0;
// c3 = three steps older: the Sobel runs on the window one step later (c1 .. c3), all registers, so the
// line-buffer read (and its forwarding mux) is not followed by the Sobel in the same clock
reg [7:0] c3_t = 8'd0, c3_m = 8'd0, c3_b = 8'd0;

// current column (raster position of the input one step ago): top row y-2, middle y-1, bottom y
wire [7:0] c0_t, c0_m;
wire [7:0] c0_b = p1_reg;

// lb0 holds row y-1 (written with the pixel of one step ago), lb1 row y-2 (written with what lb0 held)
pl_linebuf #(.DW(8), .DEPTH(MAX_WIDTH), .AW(AW), .XW(XW)) lb0 (
    .clk(clk), .ce(ce), .rd_x(in_x), .wr_x(x1_reg), .wr_data(p1_reg), .q(c0_m),
    .q_mem(), .q_fwd(), .q_fwd_sel()
);
pl_linebuf #(.DW(8), .DEPTH(MAX_WIDTH), .AW(AW), .XW(XW)) lb1 (
    .clk(clk), .ce(ce), .rd_x(in_x), .wr_x(x1_reg), .wr_data(c0_m), .q(c0_t),
    .q_mem(), .q_fwd(), .q_fwd_sel()
);

always @(posedge clk) begin
    if (ce) begin
        p1_reg <= in_inside ? in_grey : 8'd0;
        x1_reg <= in_x;
        c1_t <= c0_t; c1_m <= c0_m; c1_b <= c0_b;
        c2_t <= c1_t; c2_m <= c1_m; c2_b <= c1_b;
        c3_t <= c2_t; c3_m <= c2_m; c3_b <= c2_b;
    end
end

// Sobel-x over the registered window: right column c1, left column c3
wire signed [11:0] sx = ($signed({4'd0, c1_t}) - $signed({4'd0, c3_t}))
                      + (($signed({4'd0, c1_m}) - $signed({4'd0, c3_m})) <<< 1)
                      + ($signed({4'd0, c1_b}) - $signed({4'd0, c3_b}));
wire [11:0] mag = sx[11] ? -sx : sx;
wire [11:0] mag_sh = mag >> PL_EDGE_SHIFT;
wire [7:0] edge_val = (mag_sh > 12'd255) ? 8'd255 : mag_sh[7:0];

// position being computed: lag W + 3 steps behind the input (W + 1 of window, 1 of line-buffer read, 1 of
// the registered window)
wire [XW-1:0] cx;
wire [YW-1:0] cy;
wire [XW-1:0] c_xr;
wire c_inside, c_first, c_last_row;
pl_pos #(.XW(XW), .YW(YW), .IW(2), .LW(XW+1), .REG(1)) pos_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .lag({1'b0, width} + {{(XW-1){1'b0}}, 2'd3}), .in_first(in_first),
    .x(cx), .y(cy), .idx(), .active(), .inimg(c_inside), .first(c_first), .xr(c_xr), .last_row(c_last_row)
);

wire border = (cx == 0) || (c_xr == 0) || (cy == 0) || c_last_row;

pl_stage_reg #(.DW(8), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val((c_inside && !border) ? edge_val : 8'd0),
    .in_x(cx), .in_y(cy), .in_inside(c_inside), .in_first(c_first),
    .out_val(out_edge), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule

`resetall

// pl_grey: stage 1, grey = (GREY_WR*R + GREY_WG*G + GREY_WB*B + 2^(GREY_SHIFT-1)) >> GREY_SHIFT.
// Two register stages (the three products, then their rounded sum: a multiplier block's delay and the
// routing to it leave no time for the adders in the same clock); pl_colour has two as well, so the grey and
// the colour classes of a pixel come out in the same step. The position (x, y, inside, first) travels with
// the pixel.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_grey #(
    parameter XW = 13,  // bits of x
    parameter YW = 16   // bits of y
) (
    input  wire          clk,
    input  wire          clr,       // between frames: clears the valid flags
    input  wire          ce,
    input  wire [23:0]   in_rgb,    // {B, G, R}: R in bits 7:0 (the AXI4-Stream byte order R, G, B)
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    output wire [7:0]    out_grey,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

`include "pl_params.vh"

localparam [15:0] WR = PL_GREY_WR[15:0];
localparam [15:0] WG = PL_GREY_WG[15:0];
localparam [15:0] WB = PL_GREY_WB[15:0];
localparam integer SH = PL_GREY_SHIFT;

initial begin
    if (PL_GREY_WR + PL_GREY_WG + PL_GREY_WB != (32'd1 << PL_GREY_SHIFT)) begin
        $error("Error: grey weights must sum to 2^GREY_SHIFT (instance %m)");
        $finish;
    end
end

wire [15:0] r = {8'd0, in_rgb[7:0]};
wire [15:0] g = {8'd0, in_rgb[15:8]};
wire [15:0] b = {8'd0, in_rgb[23:16]};
// the weights sum to 2^SH, so the sum stays below 2^(8+SH): 16 bits for SH = 8, and the grey is acc[SH+7:SH]
wire [15:0] pr, pg, pb;
wire [XW-1:0] p_x;
wire [YW-1:0] p_y;
wire p_inside, p_first;
pl_stage_reg #(.DW(48), .XW(XW), .YW(YW)) prod_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val({WR * r, WG * g, WB * b}),
    .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_first(in_first),
    .out_val({pr, pg, pb}), .out_x(p_x), .out_y(p_y), .out_inside(p_inside), .out_first(p_first)
);
wire [15:0] acc = pr + pg + pb + (16'd1 << (SH - 1));

pl_stage_reg #(.DW(8), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(p_inside ? acc[SH +: 8] : 8'd0),
    .in_x(p_x), .in_y(p_y), .in_inside(p_inside), .in_first(p_first),
    .out_val(out_grey), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule

`resetall

// pl_colour: stage 2, the four colour-class masks and the plate-colour mask (docs/locate-stages.md section 2).
// Differences are exact; "difference >= dom" uses a saturating subtract (dom >= 1 by the register ranges).
// Two register stages (the class bits, then the plate-colour OR), like pl_grey: a pixel's grey and colours
// come out in the same step.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_colour #(
    parameter XW = 13,  // bits of x
    parameter YW = 16   // bits of y
) (
    input  wire          clk,
    input  wire          clr,       // between frames: clears the valid flags
    input  wire          ce,
    input  wire [23:0]   in_rgb,    // {B, G, R}
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    input  wire [3:0]    cfg_colour_enable,
    input  wire [7:0]    cfg_blue_min,
    input  wire [7:0]    cfg_blue_dom,
    input  wire [7:0]    cfg_yellow_min,
    input  wire [7:0]    cfg_yellow_dom,
    input  wire [7:0]    cfg_green_min,
    input  wire [7:0]    cfg_green_dom,
    input  wire [7:0]    cfg_white_min,
    input  wire [7:0]    cfg_white_spread,
    output wire [3:0]    out_colours,  // bit 0 blue, 1 yellow, 2 green, 3 white
    output wire          out_plate,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first
);

wire [7:0] r = in_rgb[7:0];
wire [7:0] g = in_rgb[15:8];
wire [7:0] b = in_rgb[23:16];

// golden's tests use max / min of the channels and saturating differences (docs/locate-stages.md 2); each is
// rewritten as compares of one channel against another plus a threshold, all side by side, so the class
// bits are one add and one compare deep instead of a chain of max, min, subtract and compare:
//   sat(a - max(x, y)) >= d  <=>  d = 0 or (a >= x + d and a >= y + d)
//   min(x, y) >= m           <=>  x >= m and y >= m
//   max - min <= s           <=>  every channel <= every other channel + s
// (9-bit sums: no wrap)
function ge_plus(input [7:0] a, input [7:0] x, input [7:0] d);  // a >= x + d
    ge_plus = ({1'b0, a} >= ({1'b0, x} + {1'b0, d}));
endfunction
function le_plus(input [7:0] a, input [7:0] x, input [7:0] d);  // a <= x + d
    le_plus = ({1'b0, a} <= ({1'b0, x} + {1'b0, d}));
endfunction

wire blue   = (b >= cfg_blue_min)
            && ((cfg_blue_dom == 8'd0) || (ge_plus(b, r, cfg_blue_dom) && ge_plus(b, g, cfg_blue_dom)));
wire yellow = (r >= cfg_yellow_min) && (g >= cfg_yellow_min)
            && ((cfg_yellow_dom == 8'd0) || (ge_plus(r, b, cfg_yellow_dom) && ge_plus(g, b, cfg_yellow_dom)));
wire green  = (g >= cfg_green_min)
            && ((cfg_green_dom == 8'd0) || (ge_plus(g, r, cfg_green_dom) && ge_plus(g, b, cfg_green_dom)));
wire white  = (r >= cfg_white_min) && (g >= cfg_white_min) && (b >= cfg_white_min)
            && le_plus(g, r, cfg_white_spread) && le_plus(r, g, cfg_white_spread)
            && le_plus(b, r, cfg_white_spread) && le_plus(r, b, cfg_white_spread)
            && le_plus(b, g, cfg_white_spread) && le_plus(g, b, cfg_white_spread);
wire [3:0] cls = in_inside ? {white, green, yellow, blue} : 4'd0;

wire [3:0] k_cls;
wire [XW-1:0] k_x;
wire [YW-1:0] k_y;
wire k_inside, k_first;
pl_stage_reg #(.DW(4), .XW(XW), .YW(YW)) cls_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(cls),
    .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_first(in_first),
    .out_val(k_cls), .out_x(k_x), .out_y(k_y), .out_inside(k_inside), .out_first(k_first)
);

pl_stage_reg #(.DW(5), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val({|(k_cls & cfg_colour_enable), k_cls}),
    .in_x(k_x), .in_y(k_y), .in_inside(k_inside), .in_first(k_first),
    .out_val({out_plate, out_colours}), .out_x(out_x), .out_y(out_y), .out_inside(out_inside),
    .out_first(out_first)
);

endmodule

`resetall

// pl_colour: stage 2, the four colour-class masks and the plate-colour mask (docs/locate-stages.md section 2).
// Differences are exact; "difference >= dom" uses a saturating subtract (dom >= 1 by the register ranges).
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

function [7:0] max2(input [7:0] a, input [7:0] b);
    max2 = (a > b) ? a : b;
endfunction

function [7:0] min2(input [7:0] a, input [7:0] b);
    min2 = (a < b) ? a : b;
endfunction

// saturating a - b
function [7:0] subs(input [7:0] a, input [7:0] b);
    subs = (a > b) ? a - b : 8'd0;
endfunction

wire [7:0] r = in_rgb[7:0];
wire [7:0] g = in_rgb[15:8];
wire [7:0] b = in_rgb[23:16];
wire [7:0] max_rg = max2(r, g);
wire [7:0] min_rg = min2(r, g);
wire [7:0] lo = min2(min_rg, b);
wire [7:0] hi = max2(max_rg, b);

wire blue   = (b >= cfg_blue_min) && (subs(b, max_rg) >= cfg_blue_dom);
wire yellow = (min_rg >= cfg_yellow_min) && (subs(min_rg, b) >= cfg_yellow_dom);
wire green  = (g >= cfg_green_min) && (subs(g, max2(r, b)) >= cfg_green_dom);
wire white  = (lo >= cfg_white_min) && ((hi - lo) <= cfg_white_spread);
wire [3:0] cls = in_inside ? {white, green, yellow, blue} : 4'd0;

pl_stage_reg #(.DW(5), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val({|(cls & cfg_colour_enable), cls}),
    .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_first(in_first),
    .out_val({out_plate, out_colours}), .out_x(out_x), .out_y(out_y), .out_inside(out_inside),
    .out_first(out_first)
);

endmodule

`resetall

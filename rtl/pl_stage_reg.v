// pl_stage_reg: the register a stage ends with, a value and the raster position it belongs to.
//
// Every stage advances on the one clock enable ce, so a stage's output is its value registered together with
// (x, y, inside, first). clr (between frames) zeroes the value and the flags: the pipeline keeps the
// invariant "value = 0 where inside = 0" that the consumers rely on, and nothing from the last frame's flush
// can look like a pixel of the next frame.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_stage_reg #(
    parameter DW = 8,   // bits of the value
    parameter XW = 13,  // bits of x
    parameter YW = 16   // bits of y
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [DW-1:0] in_val,
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    output reg  [DW-1:0] out_val = {DW{1'b0}},
    output reg  [XW-1:0] out_x = {XW{1'b0}},
    output reg  [YW-1:0] out_y = {YW{1'b0}},
    output reg           out_inside = 1'b0,
    output reg           out_first = 1'b0
);

always @(posedge clk) begin
    if (clr) begin
        out_val    <= {DW{1'b0}};
        out_inside <= 1'b0;
        out_first  <= 1'b0;
    end else if (ce) begin
        out_val    <= in_val;
        out_inside <= in_inside;
        out_first  <= in_first;
    end
    // the position needs no clear: it means nothing while inside = 0
    if (ce) begin
        out_x <= in_x;
        out_y <= in_y;
    end
end

endmodule

`resetall

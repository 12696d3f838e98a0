// pl_binarise: stage 3b, edge_bin = edge >= thr, and the adaptive threshold's frame-to-frame state
// (docs/locate-stages.md section 3).
//
//   thr       = thr_fixed                                                if thr_adaptive = 0 or no previous frame
//             = clamp((prev_mean_edge * thr_gain) >> thr_shift, thr_min, thr_max)   otherwise
//   mean_edge = floor(sum of edge / (W * H))   (8-step restoring divide after the last edge pixel)
//
// State: prev_mean_edge and has_prev (hardware reset: none). commit copies this frame's mean into the state
// (the top pulses it once the frame's message is out, so an aborted frame leaves the state alone);
// st_load presets the state (test benches and a DSP restoring state).
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_binarise #(
    parameter XW = 13,  // bits of x and width
    parameter YW = 16   // bits of y
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          clr,        // frame start: clears the edge sum
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire          cfg_thr_adaptive,
    input  wire [7:0]    cfg_thr_fixed,
    input  wire [7:0]    cfg_thr_min,
    input  wire [7:0]    cfg_thr_max,
    input  wire [7:0]    cfg_thr_gain,
    input  wire [3:0]    cfg_thr_shift,
    input  wire [7:0]    in_edge,
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_first,
    output wire          out_bin,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first,
    output wire [7:0]    thr,           // threshold of this frame
    output wire          thr_adaptive,  // thr came from the previous frame's mean
    output reg  [7:0]    mean_edge = 8'd0,
    output reg           mean_valid = 1'b0,
    input  wire          commit,
    input  wire          st_load,
    input  wire          st_has_prev,
    input  wire [7:0]    st_prev_mean,
    output reg           has_prev = 1'b0,
    output reg  [7:0]    prev_mean = 8'd0
);

// the threshold in two registered steps (multiplier; shift, clamp and select): its inputs change only
// between frames (registers sampled at the frame start, commit, st_load), and thr is valid two clocks later,
// long before the first edge of a frame reaches a use
reg [15:0] prod = 16'd0;
always @(posedge clk) prod <= prev_mean * cfg_thr_gain;
wire [15:0] t_sh = prod >> cfg_thr_shift;
wire [7:0] t_lo = (t_sh < {8'd0, cfg_thr_min}) ? cfg_thr_min : ((t_sh > {8'd0, cfg_thr_max}) ? cfg_thr_max : t_sh[7:0]);
assign thr_adaptive = cfg_thr_adaptive && has_prev;
reg [7:0] thr_q = 8'd0;
always @(posedge clk) thr_q <= thr_adaptive ? t_lo : cfg_thr_fixed;
assign thr = thr_q;

reg [31:0] sum_reg = 32'd0;
reg [31:0] rem_reg = 32'd0;
reg [24:0] den_reg = 25'd0;
reg [2:0]  div_bit = 3'd0;   // the quotient bit the next divide step decides, 7 down to 0
reg        div_busy = 1'b0;

// width - 1 and height - 1 registered (set before the frame's clear, used from its first pixel on)
reg [XW-1:0] wm1 = 0;
reg [YW-1:0] hm1 = 0;
always @(posedge clk) begin
    wm1 <= width - 1'b1;
    hm1 <= {{(YW-XW){1'b0}}, height} - 1'b1;
end
wire last = in_inside && (in_x == wm1) && (in_y == hm1);
wire [31:0] sum_next = sum_reg + {24'd0, in_inside ? in_edge : 8'd0};
wire [31:0] den_sh = {7'd0, den_reg} << div_bit;

pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(in_inside && (in_edge >= thr)),
    .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_first(in_first),
    .out_val(out_bin), .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

always @(posedge clk) begin
    if (clr) begin
        sum_reg    <= 32'd0;
        div_busy   <= 1'b0;
        mean_valid <= 1'b0;
    end else begin
        if (ce) begin
            sum_reg <= sum_next;
            if (last) begin
                rem_reg   <= sum_next;
                den_reg   <= width * height;
                div_bit   <= 3'd7;
                div_busy  <= 1'b1;
                mean_edge <= 8'd0;
            end
        end
        if (div_busy && !(ce && last)) begin
            // quotient < 256 because every edge <= 255: 8 restoring steps, one bit per clock
            if (rem_reg >= den_sh) begin
                rem_reg <= rem_reg - den_sh;
                mean_edge[div_bit] <= 1'b1;
            end
            div_bit <= div_bit - 1'b1;
            if (div_bit == 3'd0) begin
                div_busy   <= 1'b0;
                mean_valid <= 1'b1;
            end
        end
    end
    if (rst) begin
        has_prev  <= 1'b0;
        prev_mean <= 8'd0;
    end else if (st_load) begin
        has_prev  <= st_has_prev;
        prev_mean <= st_prev_mean;
    end else if (commit) begin
        has_prev  <= 1'b1;
        prev_mean <= mean_edge;
    end
end

endmodule

`resetall

// pl_frame_monitor: the frame monitor (golden/locate/frame_monitor.py), the video status FRAME_END carries to
// the DSP (docs/dsp-link.md "Video status"), for the registers MONITOR and SIGNATURE (docs/registers.md):
//
//   aborted    the top aborted the frame (any ERRORS cause): luma and signature are then 0
//   mean_luma  floor(sum of the stage-1 grey over the frame / (W * H))
//   signature  CRC-32 (zlib: reflected 0x04C11DB7, init and xorout 0xFFFFFFFF) of the frame's RGB888 bytes in
//              raster order, R, G, B per pixel
//
// It sits beside the grey stage and advances on the pipeline's ce, one pixel per step: the CRC takes the
// pixel entering pl_grey (all 3 bytes in one clock: a 24-bit parallel update), the luma sum and the pixel
// count take the grey leaving it. The frame's last grey (its position is (W - 1, H - 1)) starts an 8-step
// restoring divide (the mean is < 256 because every grey is <= 255); when it ends, luma, signature and
// valid are latched together and mon_frames counts one more. An abort latches aborted at once (and stops a
// divide in flight: a frame that is aborted never reaches its last grey, so that only matters for a misuse).
// The pipeline has the whole flush (7 W + 128 steps) after the last pixel; the divide needs 9 clocks.
//
// clr (between frames) restarts the running sums; it leaves the latched results and the divide alone, so a
// result never depends on when the next frame starts. rst clears everything.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_frame_monitor #(
    parameter MAX_WIDTH = 0,   // widest frame; 0: PL_MAX_WIDTH (sizes the luma sum and the pixel count)
    parameter MAX_HEIGHT = 0,  // tallest frame; 0: PL_MAX_HEIGHT
    parameter XW = 13,         // bits of x and width
    parameter YW = 16          // bits of y
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    // the pixel entering the grey stage ({B, G, R}, R in bits 7:0): the signature
    input  wire [23:0]   in_rgb,
    input  wire          in_inside,
    // the grey stage's output: luma sum, pixel count, last pixel
    input  wire [7:0]    grey,
    input  wire [XW-1:0] grey_x,
    input  wire [YW-1:0] grey_y,
    input  wire          grey_inside,
    input  wire          in_abort,    // pulse: the frame in flight (or one refused at its start) is aborted
    // the latched status (MONITOR, SIGNATURE)
    output reg           mon_valid = 1'b0,
    output reg           mon_aborted = 1'b0,
    output reg  [7:0]    mon_luma = 8'd0,
    output reg  [15:0]   mon_frames = 16'd0,
    output reg  [31:0]   mon_signature = 32'd0
);

`include "pl_params.vh"

localparam integer MW = (MAX_WIDTH == 0) ? PL_MAX_WIDTH : MAX_WIDTH;
localparam integer MH = (MAX_HEIGHT == 0) ? PL_MAX_HEIGHT : MAX_HEIGHT;
// pixels per frame <= MW * MH <= 2^(clog2 MW + clog2 MH): NW bits hold the count (MW * MH itself included),
// SW bits the luma sum (< 256 * MW * MH); both from the exponents, so no 32-bit product can overflow
localparam integer NW = $clog2(MW) + $clog2(MH) + 1;
localparam integer SW = $clog2(MW) + $clog2(MH) + 8;
localparam integer DW = NW + 7;  // the divisor count << k for quotient bit k (k <= 7): SW bits as well

initial begin
    if (MW < 1 || MW > PL_MAX_WIDTH || MH < 1 || MH > PL_MAX_HEIGHT) begin
        $error("Error: MAX_WIDTH/MAX_HEIGHT must be 1..PL_MAX_WIDTH/PL_MAX_HEIGHT (instance %m)");
        $finish;
    end
end

// zlib's CRC-32 of the pixel's three bytes R, G, B, each least significant bit first (the reflected form):
// bit i of {B, G, R} is the i-th bit on the wire. Written as the bit-serial loop; synthesis flattens it into
// the parallel XOR matrix (each CRC bit an XOR of some of the 32 state and 24 data bits).
localparam [31:0] CRC_POLY = 32'hEDB88320;  // 0x04C11DB7 bit-reversed
function [31:0] crc_pixel(input [31:0] c, input [23:0] d);
    integer i;
    reg [31:0] x;
    begin
        x = c;
        for (i = 0; i < 24; i = i + 1) begin
            x = (x[0] ^ d[i]) ? ((x >> 1) ^ CRC_POLY) : (x >> 1);
        end
        crc_pixel = x;
    end
endfunction

// ---------------------------------------------------------------- running sums (on ce)
reg [31:0]   crc_reg = 32'hFFFFFFFF;
reg [SW-1:0] sum_reg = {SW{1'b0}};
reg [NW-1:0] cnt_reg = {NW{1'b0}};

// width - 1 and height - 1 registered (set before the frame's clear, used from its first grey on)
reg [XW-1:0] wm1 = 0;
reg [YW-1:0] hm1 = 0;
always @(posedge clk) begin
    wm1 <= width - 1'b1;
    hm1 <= {{(YW-XW){1'b0}}, height} - 1'b1;
end
wire last = ce && grey_inside && (grey_x == wm1) && (grey_y == hm1);
wire [SW-1:0] sum_next = sum_reg + {{(SW-8){1'b0}}, grey};
wire [NW-1:0] cnt_next = cnt_reg + 1'b1;

always @(posedge clk) begin
    if (clr) begin
        crc_reg <= 32'hFFFFFFFF;
        sum_reg <= {SW{1'b0}};
        cnt_reg <= {NW{1'b0}};
    end else if (ce) begin
        if (in_inside) crc_reg <= crc_pixel(crc_reg, in_rgb);
        if (grey_inside) begin
            sum_reg <= sum_next;
            cnt_reg <= cnt_next;
        end
    end
end

// ---------------------------------------------------------------- the divide and the latch
// restoring division of the sum by the pixel count, quotient bit 7 first: rem >= den << k decides bit k
reg [SW-1:0] rem_reg = {SW{1'b0}};
reg [DW-1:0] den_reg = {DW{1'b0}};   // count << k for the bit k of this step
reg [6:0]    quo_reg = 7'd0;         // quotient bits decided so far, shifted in from the right
reg [31:0]   sig_reg = 32'd0;        // the frame's signature, waiting for its mean
reg [2:0]    div_left = 3'd0;        // steps after this one
reg          div_busy = 1'b0;
wire         div_ge = (rem_reg >= den_reg);

always @(posedge clk) begin
    if (last) begin
        // the last grey is in sum_next; the CRC took the last pixel two steps ago
        rem_reg  <= sum_next;
        den_reg  <= {cnt_next, 7'd0};
        quo_reg  <= 7'd0;
        sig_reg  <= ~crc_reg;
        div_left <= 3'd7;
        div_busy <= 1'b1;
    end else if (div_busy) begin
        if (div_ge) rem_reg <= rem_reg - den_reg;
        den_reg  <= den_reg >> 1;
        quo_reg  <= {quo_reg[5:0], div_ge};
        div_left <= div_left - 1'b1;
        if (div_left == 3'd0) begin
            div_busy      <= 1'b0;
            mon_valid     <= 1'b1;
            mon_aborted   <= 1'b0;
            mon_luma      <= {quo_reg[6:0], div_ge};
            mon_signature <= sig_reg;
            mon_frames    <= mon_frames + 1'b1;
        end
    end
    if (in_abort) begin
        div_busy      <= 1'b0;
        mon_valid     <= 1'b1;
        mon_aborted   <= 1'b1;
        mon_luma      <= 8'd0;
        mon_signature <= 32'd0;
        mon_frames    <= mon_frames + 1'b1;
    end
    if (rst) begin
        div_busy      <= 1'b0;
        mon_valid     <= 1'b0;
        mon_aborted   <= 1'b0;
        mon_luma      <= 8'd0;
        mon_signature <= 32'd0;
        mon_frames    <= 16'd0;
    end
end

endmodule

`resetall

// pl_linebuf: one line buffer of the window stages: a value per column, read for the column the input shows
// now and written for the column it showed one step ago (one read and one write port: block RAM).
//
// q is what the buffer held for column rd_x, registered on ce. When the two columns are equal (only for a
// one-column frame, where a column's previous-row value is the one written in this very step) the write
// data is forwarded instead of the stale memory word.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_linebuf #(
    parameter DW = 8,            // bits per column
    parameter DEPTH = 4096,      // columns (MAX_WIDTH)
    parameter AW = 12,           // address bits, 2^AW >= DEPTH
    parameter XW = 13            // bits of a column number (x < DEPTH)
) (
    input  wire          clk,
    input  wire          ce,
    input  wire [XW-1:0] rd_x,
    input  wire [XW-1:0] wr_x,
    input  wire [DW-1:0] wr_data,
    output reg  [DW-1:0] q = {DW{1'b0}}
);

reg [DW-1:0] mem [0:DEPTH-1];

always @(posedge clk) begin
    if (ce) begin
        q <= (rd_x == wr_x) ? wr_data : mem[rd_x[AW-1:0]];
        mem[wr_x[AW-1:0]] <= wr_data;
    end
end

endmodule

`resetall

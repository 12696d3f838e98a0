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
    output wire [DW-1:0] q,
    // q's parts, for a consumer that decodes the memory word and the forwarded word apart and selects after
    // (the block-RAM output is the late one): q = q_fwd_sel ? q_fwd : q_mem
    output wire [DW-1:0] q_mem,
    output wire [DW-1:0] q_fwd,
    output wire          q_fwd_sel
);

reg [DW-1:0] mem [0:DEPTH-1];
// a plain registered read (yosys maps only that to block RAM; a mux in front of the read register makes the
// read asynchronous), the forwarding decision and the forwarded word registered beside it
reg [DW-1:0] mem_q = {DW{1'b0}};
reg [DW-1:0] fwd_q = {DW{1'b0}};
reg          fwd = 1'b0;

always @(posedge clk) begin
    if (ce) begin
        mem_q <= mem[rd_x[AW-1:0]];
        fwd   <= (rd_x == wr_x);
        fwd_q <= wr_data;
        mem[wr_x[AW-1:0]] <= wr_data;
    end
end

assign q = fwd ? fwd_q : mem_q;
assign q_mem = mem_q;
assign q_fwd = fwd_q;
assign q_fwd_sel = fwd;

endmodule

`resetall

// pl_ring: a ring buffer that re-times one stream of pl_candidate to the common read position.
//
// The stream writes its value at its own raster index (mod 2^RAW), counted from its in_first pulse, so a
// stream that starts late (a longer lag) still puts position p at address p; rd_data is the word at rd_addr,
// registered on ce (one write and one read port: block RAM). Nothing is written before the stream's first
// position, so a new frame does not overwrite the old one's tail with the idle values before it starts.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_ring #(
    parameter DW = 1,    // bits per position
    parameter RAW = 15   // address bits
) (
    input  wire           clk,
    input  wire           clr,
    input  wire           ce,
    input  wire           in_first,  // the stream shows position (0, 0) in this step
    input  wire [DW-1:0]  in_data,
    input  wire [RAW-1:0] rd_addr,
    output reg  [DW-1:0]  rd_data = {DW{1'b0}}
);

reg [DW-1:0] mem [0:(1<<RAW)-1];
reg [RAW-1:0] wc_reg = {RAW{1'b0}};
reg on_reg = 1'b0;

wire [RAW-1:0] wr_addr = in_first ? {RAW{1'b0}} : wc_reg;

always @(posedge clk) begin
    if (clr) begin
        on_reg <= 1'b0;
    end else if (ce && in_first) begin
        on_reg <= 1'b1;
    end
    if (ce) begin
        wc_reg <= wr_addr + 1'b1;
        if (on_reg || in_first) mem[wr_addr] <= in_data;
        rd_data <= mem[rd_addr];
    end
end

endmodule

`resetall

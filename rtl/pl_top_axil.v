// pl_top_axil: the plate locator as an IP block: pl_top with its registers on AXI4-Lite (pl_axil).
//
// Video in and records out are pl_top's AXI4-Stream ports (rtl/README.md); the registers are
// docs/registers.md on s_axil_* (byte addresses 0x00 .. 0xFF). What only tests need stays inside: the
// locator-state preset is tied off and the stage taps are left open. frame_busy is high from a frame's
// first pixel to the last byte of its message.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_top_axil #(
    parameter MAX_WIDTH = 0,   // widest frame; 0: PL_MAX_WIDTH from the formats table
    parameter MAX_HEIGHT = 0,  // tallest frame; 0: PL_MAX_HEIGHT
    parameter FIFO_AW = 6      // run FIFO of pl_components: 2^FIFO_AW run records
) (
    input  wire         clk,
    input  wire         rst,
    // video in
    input  wire [23:0]  s_axis_tdata,
    input  wire         s_axis_tvalid,
    output wire         s_axis_tready,
    input  wire         s_axis_tlast,
    input  wire         s_axis_tuser,
    // records out (bytes)
    output wire [7:0]   m_axis_tdata,
    output wire         m_axis_tvalid,
    input  wire         m_axis_tready,
    output wire         m_axis_tlast,
    // registers
    input  wire [7:0]   s_axil_awaddr,
    input  wire         s_axil_awvalid,
    output wire         s_axil_awready,
    input  wire [31:0]  s_axil_wdata,
    input  wire [3:0]   s_axil_wstrb,
    input  wire         s_axil_wvalid,
    output wire         s_axil_wready,
    output wire [1:0]   s_axil_bresp,
    output wire         s_axil_bvalid,
    input  wire         s_axil_bready,
    input  wire [7:0]   s_axil_araddr,
    input  wire         s_axil_arvalid,
    output wire         s_axil_arready,
    output wire [31:0]  s_axil_rdata,
    output wire [1:0]   s_axil_rresp,
    output wire         s_axil_rvalid,
    input  wire         s_axil_rready,
    output wire         frame_busy
);

wire bus_valid, bus_write, bus_rvalid;
wire [7:0] bus_addr;
wire [31:0] bus_wdata, bus_rdata;

pl_axil axil_inst (
    .clk(clk), .rst(rst),
    .s_axil_awaddr(s_axil_awaddr), .s_axil_awvalid(s_axil_awvalid), .s_axil_awready(s_axil_awready),
    .s_axil_wdata(s_axil_wdata), .s_axil_wstrb(s_axil_wstrb), .s_axil_wvalid(s_axil_wvalid),
    .s_axil_wready(s_axil_wready), .s_axil_bresp(s_axil_bresp), .s_axil_bvalid(s_axil_bvalid),
    .s_axil_bready(s_axil_bready), .s_axil_araddr(s_axil_araddr), .s_axil_arvalid(s_axil_arvalid),
    .s_axil_arready(s_axil_arready), .s_axil_rdata(s_axil_rdata), .s_axil_rresp(s_axil_rresp),
    .s_axil_rvalid(s_axil_rvalid), .s_axil_rready(s_axil_rready),
    .bus_valid(bus_valid), .bus_write(bus_write), .bus_addr(bus_addr), .bus_wdata(bus_wdata),
    .bus_rdata(bus_rdata), .bus_rvalid(bus_rvalid)
);

pl_top #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT), .FIFO_AW(FIFO_AW)) core_inst (
    .clk(clk), .rst(rst),
    .s_axis_tdata(s_axis_tdata), .s_axis_tvalid(s_axis_tvalid), .s_axis_tready(s_axis_tready),
    .s_axis_tlast(s_axis_tlast), .s_axis_tuser(s_axis_tuser),
    .m_axis_tdata(m_axis_tdata), .m_axis_tvalid(m_axis_tvalid), .m_axis_tready(m_axis_tready),
    .m_axis_tlast(m_axis_tlast),
    .bus_valid(bus_valid), .bus_write(bus_write), .bus_addr(bus_addr), .bus_wdata(bus_wdata),
    .bus_rdata(bus_rdata), .bus_rvalid(bus_rvalid),
    .st_load(1'b0), .st_frame_number(32'd0), .st_has_prev(1'b0), .st_prev_mean(8'd0),
    .frame_count(), .state_has_prev(), .state_prev_mean(), .frame_busy(frame_busy), .err_flags(), .err_frames(),
    .t_ce(), .t_x0(), .t_y0(), .t_in0(), .t_grey(), .t_colours(), .t_plate(), .t_x1(), .t_y1(), .t_in1(),
    .t_edge(), .t_x2(), .t_y2(), .t_in2(), .t_ebin(), .t_x3(), .t_y3(), .t_in3(), .t_closed(), .t_x4(),
    .t_y4(), .t_in4(), .t_opened(), .t_x5(), .t_y5(), .t_in5(), .t_cand()
);

endmodule

`resetall

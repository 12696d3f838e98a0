// synth_top: pl_top for resource and Fmax figures (sim/synth/flow.py, `make synth`), on five pins.
//
// pl_top has about 430 port bits (video, records, register bus, state preset, status, stage taps): more than
// a package has pins, and unplaced ports would make the figures meaningless. Here every input of pl_top
// comes from a register of a serial-in shift chain (sin) and every output goes into a register of a
// parallel-load shift chain (sload, sout), so nothing is optimised away, every path into and out of the core
// starts and ends at a flip-flop, and the design fits a 48-pin package. The taps are left open (a product
// leaves them open too). The chains cost NI + NO = 112 + 110 flip-flops and about 110 LUTs, included in the
// figures.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module synth_top #(
    parameter MAX_WIDTH = 1280,
    parameter MAX_HEIGHT = 960
) (
    input  wire clk,
    input  wire rst_in,
    input  wire sin,
    input  wire sload,
    output wire sout
);

localparam integer NI = 24 + 3 + 1 + 2 + 8 + 32 + 1 + 32 + 1 + 8;  // 112 input bits
localparam integer NO = 1 + 8 + 2 + 32 + 1 + 32 + 1 + 8 + 1 + 8 + 16;  // 110 output bits

reg rst = 1'b1;
reg [NI-1:0] ish = {NI{1'b0}};
reg [NO-1:0] osh = {NO{1'b0}};
always @(posedge clk) begin
    rst <= rst_in;
    ish <= {ish[NI-2:0], sin};
end

wire [23:0] s_axis_tdata   = ish[23:0];
wire        s_axis_tvalid  = ish[24];
wire        s_axis_tlast   = ish[25];
wire        s_axis_tuser   = ish[26];
wire        m_axis_tready  = ish[27];
wire        bus_valid      = ish[28];
wire        bus_write      = ish[29];
wire [7:0]  bus_addr       = ish[37:30];
wire [31:0] bus_wdata      = ish[69:38];
wire        st_load        = ish[70];
wire [31:0] st_frame_number = ish[102:71];
wire        st_has_prev    = ish[103];
wire [7:0]  st_prev_mean   = ish[111:104];

wire        s_axis_tready;
wire [7:0]  m_axis_tdata;
wire        m_axis_tvalid, m_axis_tlast;
wire [31:0] bus_rdata;
wire        bus_rvalid;
wire [31:0] frame_count;
wire        state_has_prev;
wire [7:0]  state_prev_mean;
wire        frame_busy;
wire [7:0]  err_flags;
wire [15:0] err_frames;

pl_top #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) core (
    .clk(clk), .rst(rst),
    .s_axis_tdata(s_axis_tdata), .s_axis_tvalid(s_axis_tvalid), .s_axis_tready(s_axis_tready),
    .s_axis_tlast(s_axis_tlast), .s_axis_tuser(s_axis_tuser),
    .m_axis_tdata(m_axis_tdata), .m_axis_tvalid(m_axis_tvalid), .m_axis_tready(m_axis_tready),
    .m_axis_tlast(m_axis_tlast),
    .bus_valid(bus_valid), .bus_write(bus_write), .bus_addr(bus_addr), .bus_wdata(bus_wdata),
    .bus_rdata(bus_rdata), .bus_rvalid(bus_rvalid),
    .st_load(st_load), .st_frame_number(st_frame_number), .st_has_prev(st_has_prev), .st_prev_mean(st_prev_mean),
    .frame_count(frame_count), .state_has_prev(state_has_prev), .state_prev_mean(state_prev_mean),
    .frame_busy(frame_busy), .err_flags(err_flags), .err_frames(err_frames),
    .t_ce(), .t_x0(), .t_y0(), .t_in0(), .t_grey(), .t_colours(), .t_plate(), .t_x1(), .t_y1(), .t_in1(),
    .t_edge(), .t_x2(), .t_y2(), .t_in2(), .t_ebin(), .t_x3(), .t_y3(), .t_in3(), .t_closed(), .t_x4(),
    .t_y4(), .t_in4(), .t_opened(), .t_x5(), .t_y5(), .t_in5(), .t_cand()
);

wire [NO-1:0] outs = {err_frames, err_flags, frame_busy, state_prev_mean, state_has_prev, frame_count, bus_rvalid,
                      bus_rdata, m_axis_tlast, m_axis_tvalid, m_axis_tdata, s_axis_tready};
always @(posedge clk) begin
    osh <= sload ? outs : {osh[NO-2:0], 1'b0};
end
assign sout = osh[NO-1];

endmodule

`resetall

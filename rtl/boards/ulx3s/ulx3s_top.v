// ulx3s_top: the plate locator on a ULX3S (ECP5 LFE5U-25F-6BG381C, 25 MHz oscillator, FT231X USB-UART).
//
//   tpg_plates (moving plate-like targets) -> pl_top (the plate locator) -> uart_tx -> ftdi_rxd (USB serial)
//
// Everything runs on the 25 MHz board clock (no PLL): a FRAME_W x FRAME_H frame takes FRAME_W * FRAME_H
// clocks plus the flush, and the record message of each frame goes out on the serial line in the documented
// wire format (docs/record-layout.md: header, records, trailer with CRC-32), 8N1 at 25 MHz / CLKS_PER_BIT
// baud; the next frame waits for the message (backpressure through tready). Read it with
// `python -m sim.boards.listen --port /dev/ttyUSB0`.
//
// After the power-on reset (and while FIRE1 = btn[1] is held) the top writes the FRAME_SIZE register, then
// starts the pattern. LEDs: led[5:0] = frame count bits 7..2, led[6] = a frame is in flight, led[7] = an
// input error was seen (pl_top ERRORS register, never expected here).
// Simulated by tests/test_rtl_board.py with a small frame and a fast serial line.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module ulx3s_top #(
    parameter FRAME_W = 640,
    parameter FRAME_H = 480,
    parameter CLKS_PER_BIT = 217,  // 115200 baud at 25 MHz
    parameter POR_BITS = 16,       // power-on reset: 2^POR_BITS clocks (2.6 ms at 25 MHz)
    // test pattern (rtl/boards/common/tpg_plates.v)
    parameter A_CHARS = 7,
    parameter A_H = 17,
    parameter A_Y = 200,
    parameter A_X0 = 40,
    parameter A_XMAX = 540,
    parameter A_DX = 4,
    parameter B_CHARS = 5,
    parameter B_H = 13,
    parameter B_X = 400,
    parameter B_Y = 330
) (
    input  wire       clk_25mhz,
    /* verilator lint_off UNUSEDSIGNAL */
    input  wire [6:0] btn,          // btn[0] PWR (active low), btn[1..6] active high; only FIRE1 is used
    /* verilator lint_on UNUSEDSIGNAL */
    output wire [7:0] led,
    output wire       ftdi_rxd,     // FPGA -> FT231X (the host's receive line)
    output wire       wifi_gpio0    // held high so the ESP32 does not take the FPGA's configuration over
);

wire clk = clk_25mhz;
assign wifi_gpio0 = 1'b1;

// ---------------------------------------------------------------- reset
reg [POR_BITS-1:0] por_reg = {POR_BITS{1'b0}};
reg [1:0] btn_sync = 2'b00;
reg rst = 1'b1;
always @(posedge clk) begin
    btn_sync <= {btn_sync[0], btn[1]};
    if (!(&por_reg)) por_reg <= por_reg + 1'b1;
    rst <= !(&por_reg) || btn_sync[1];
end

// ---------------------------------------------------------------- register init: FRAME_SIZE, then go
localparam [7:0] A_FRAME_SIZE = 8'h50;
reg init_done = 1'b0;
reg bus_valid = 1'b0;
always @(posedge clk) begin
    bus_valid <= 1'b0;
    if (rst) begin
        init_done <= 1'b0;
    end else if (!init_done) begin
        bus_valid <= 1'b1;
        init_done <= 1'b1;
    end
end
wire [31:0] bus_wdata = (FRAME_H << 16) | FRAME_W;

// ---------------------------------------------------------------- pattern -> locator -> UART
wire [23:0] v_tdata;
wire v_tvalid, v_tready, v_tlast, v_tuser;
tpg_plates #(
    .W(FRAME_W), .H(FRAME_H), .A_CHARS(A_CHARS), .A_H(A_H), .A_Y(A_Y), .A_X0(A_X0), .A_XMAX(A_XMAX),
    .A_DX(A_DX), .B_CHARS(B_CHARS), .B_H(B_H), .B_X(B_X), .B_Y(B_Y)
) tpg_inst (
    .clk(clk), .rst(rst), .en(init_done),
    .m_axis_tdata(v_tdata), .m_axis_tvalid(v_tvalid), .m_axis_tready(v_tready), .m_axis_tlast(v_tlast),
    .m_axis_tuser(v_tuser)
);

wire [7:0] r_tdata;
wire r_tvalid, r_tready;
/* verilator lint_off UNUSEDSIGNAL */
wire [31:0] frame_count;  // bits 7..2 drive LEDs
/* verilator lint_on UNUSEDSIGNAL */
wire frame_busy;
wire [7:0] err_flags;
pl_top #(.MAX_WIDTH(FRAME_W), .MAX_HEIGHT(FRAME_H)) locator_inst (
    .clk(clk), .rst(rst),
    .s_axis_tdata(v_tdata), .s_axis_tvalid(v_tvalid), .s_axis_tready(v_tready), .s_axis_tlast(v_tlast),
    .s_axis_tuser(v_tuser),
    .m_axis_tdata(r_tdata), .m_axis_tvalid(r_tvalid), .m_axis_tready(r_tready), .m_axis_tlast(),
    .bus_valid(bus_valid), .bus_write(1'b1), .bus_addr(A_FRAME_SIZE), .bus_wdata(bus_wdata), .bus_rdata(),
    .bus_rvalid(),
    .st_load(1'b0), .st_frame_number(32'd0), .st_has_prev(1'b0), .st_prev_mean(8'd0),
    .frame_count(frame_count), .state_has_prev(), .state_prev_mean(), .frame_busy(frame_busy),
    .err_flags(err_flags), .err_frames(),
    .t_ce(), .t_x0(), .t_y0(), .t_in0(), .t_grey(), .t_colours(), .t_plate(), .t_x1(), .t_y1(), .t_in1(),
    .t_edge(), .t_x2(), .t_y2(), .t_in2(), .t_ebin(), .t_x3(), .t_y3(), .t_in3(), .t_closed(), .t_x4(),
    .t_y4(), .t_in4(), .t_opened(), .t_x5(), .t_y5(), .t_in5(), .t_cand()
);

uart_tx #(.CLKS_PER_BIT(CLKS_PER_BIT)) uart_inst (
    .clk(clk), .rst(rst), .s_axis_tdata(r_tdata), .s_axis_tvalid(r_tvalid), .s_axis_tready(r_tready),
    .txd(ftdi_rxd)
);

assign led = {|err_flags, frame_busy, frame_count[7:2]};

endmodule

`resetall

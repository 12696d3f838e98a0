// tb_ulx3s: a plain-Verilog bench for ulx3s_top (the FuseSoC `sim` target, platefcw_pl.core): the small
// frame of sim/boards/tpg.py:SIM, a fast serial line, and an 8N1 receiver on ftdi_rxd that writes every
// received byte as two hex digits per line to uart_bytes.hex. It stops once FRAMES messages have been sent
// and the line is idle. tests/test_rtl_fusesoc.py runs it through FuseSoC and compares the bytes with golden;
// the cocotb bench (sim/boards/tb_ulx3s.py, tests/test_rtl_board.py) is the main check.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module tb_ulx3s;

localparam integer CPB = 4;      // clocks per bit
localparam integer FRAMES = 2;
localparam integer LIMIT = 200000;

reg clk = 1'b0;
always #20 clk = ~clk;  // 25 MHz

wire [7:0] led;
wire txd, gpio0;

ulx3s_top #(
    .FRAME_W(128), .FRAME_H(48), .CLKS_PER_BIT(CPB), .POR_BITS(4),
    .A_CHARS(6), .A_H(15), .A_Y(6), .A_X0(8), .A_XMAX(70), .A_DX(5),
    .B_CHARS(4), .B_H(11), .B_X(80), .B_Y(30)
) dut (
    .clk_25mhz(clk), .btn(7'd0), .led(led), .ftdi_rxd(txd), .wifi_gpio0(gpio0)
);

integer fd, i, n_bytes = 0, cycles = 0;
reg [7:0] byte_r;

// receiver: wait for a start bit, sample each bit in its middle
initial begin
    fd = $fopen("uart_bytes.hex", "w");
    forever begin
        @(negedge txd);
        repeat (CPB / 2) @(posedge clk);
        if (txd == 1'b0) begin
            for (i = 0; i < 8; i = i + 1) begin
                repeat (CPB) @(posedge clk);
                byte_r[i] = txd;
            end
            repeat (CPB) @(posedge clk);
            if (txd != 1'b1) $display("tb_ulx3s: framing error after byte %0d", n_bytes);
            $fdisplay(fd, "%02x", byte_r);
            n_bytes = n_bytes + 1;
        end
    end
end

always @(posedge clk) begin
    cycles <= cycles + 1;
    if (dut.frame_count == FRAMES && dut.uart_inst.bits_reg == 4'd0 && txd) begin
        $display("tb_ulx3s: %0d messages, %0d bytes, %0d cycles", FRAMES, n_bytes, cycles);
        $fclose(fd);
        $finish;
    end
    if (cycles == LIMIT) begin
        $display("tb_ulx3s: timeout after %0d cycles (%0d bytes)", cycles, n_bytes);
        $fclose(fd);
        $finish;
    end
end

endmodule

`resetall

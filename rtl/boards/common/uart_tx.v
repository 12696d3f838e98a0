// uart_tx: 8N1 serial transmitter with an AXI4-Stream byte input (idle line high, start bit 0, data LSB
// first, one stop bit 1). One byte is taken when tvalid and tready are both high; tready is high while the
// line is idle, so a byte stream is sent back to back (10 bit times per byte) and backpressure reaches the
// producer through tready.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module uart_tx #(
    parameter CLKS_PER_BIT = 217  // clock cycles per bit: 25 MHz / 115200 baud = 217 (+0.006 %)
) (
    input  wire       clk,
    input  wire       rst,
    input  wire [7:0] s_axis_tdata,
    input  wire       s_axis_tvalid,
    output wire       s_axis_tready,
    output wire       txd
);

localparam integer CW = ($clog2(CLKS_PER_BIT) < 1) ? 1 : $clog2(CLKS_PER_BIT);
localparam [CW-1:0] LAST_CLK = CLKS_PER_BIT - 1;

initial begin
    if (CLKS_PER_BIT < 2) begin
        $error("Error: uart_tx CLKS_PER_BIT must be at least 2 (instance %m)");
        $finish;
    end
end

// power-up values = reset values (the line idles high from configuration on)
reg [9:0]    sh_reg = 10'h3FF;  // {stop, data[7:0], start}, sent from bit 0
reg [3:0]    bits_reg = 4'd0;   // bits still to send (0: idle)
reg [CW-1:0] clk_reg = {CW{1'b0}};

assign s_axis_tready = (bits_reg == 4'd0);
assign txd = sh_reg[0];

always @(posedge clk) begin
    if (rst) begin
        sh_reg   <= 10'h3FF;
        bits_reg <= 4'd0;
        clk_reg  <= {CW{1'b0}};
    end else if (bits_reg == 4'd0) begin
        if (s_axis_tvalid) begin
            sh_reg   <= {1'b1, s_axis_tdata, 1'b0};
            bits_reg <= 4'd10;
            clk_reg  <= {CW{1'b0}};
        end
    end else if (clk_reg == LAST_CLK) begin
        clk_reg  <= {CW{1'b0}};
        sh_reg   <= {1'b1, sh_reg[9:1]};
        bits_reg <= bits_reg - 1'b1;
    end else begin
        clk_reg <= clk_reg + 1'b1;
    end
end

endmodule

`resetall

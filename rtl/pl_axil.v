// pl_axil: AXI4-Lite slave in front of pl_regs' simple bus (docs/registers.md, "The bus").
//
// One transaction at a time on the simple bus. Each address/data channel has a one-entry holding register,
// so AW and W may arrive in either order or in the same clock; a write goes to the bus once both are held
// and the previous write response has been taken, a read once its address is held and the previous read
// data has been taken: BVALID and RVALID wait for BREADY and RREADY as long as the master likes, and no
// channel's ready depends combinationally on its own valid. A write has priority over a read in the same
// clock (a write leaves the bus free in the next clock, so a read never waits more than one).
//
// BRESP is SLVERR when the write is refused: a partial WSTRB (registers are written as whole words), a
// read-only register or a hole, a bit outside the fields, a field outside its table range or an ordered
// pair out of order (pl_regcheck, the same check pl_regs applies). A refused write changes nothing.
// Reads always answer OKAY; holes and bits outside every field read 0. AxPROT is not used.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_axil (
    input  wire        clk,
    input  wire        rst,
    // AXI4-Lite slave (byte addresses of the 256-byte register window)
    input  wire [7:0]  s_axil_awaddr,
    input  wire        s_axil_awvalid,
    output wire        s_axil_awready,
    input  wire [31:0] s_axil_wdata,
    input  wire [3:0]  s_axil_wstrb,
    input  wire        s_axil_wvalid,
    output wire        s_axil_wready,
    output reg  [1:0]  s_axil_bresp = 2'b00,
    output reg         s_axil_bvalid = 1'b0,
    input  wire        s_axil_bready,
    input  wire [7:0]  s_axil_araddr,
    input  wire        s_axil_arvalid,
    output wire        s_axil_arready,
    output reg  [31:0] s_axil_rdata = 32'd0,
    output wire [1:0]  s_axil_rresp,
    output reg         s_axil_rvalid = 1'b0,
    input  wire        s_axil_rready,
    // simple bus to pl_regs
    output wire        bus_valid,
    output wire        bus_write,
    output wire [7:0]  bus_addr,
    output wire [31:0] bus_wdata,
    input  wire [31:0] bus_rdata,
    input  wire        bus_rvalid
);

localparam [1:0] RESP_OKAY = 2'b00, RESP_SLVERR = 2'b10;

reg        aw_full = 1'b0, w_full = 1'b0, ar_full = 1'b0, r_wait = 1'b0;
reg [7:0]  aw_addr = 8'd0, ar_addr = 8'd0;
reg [31:0] w_data = 32'd0;
reg [3:0]  w_strb = 4'd0;

assign s_axil_awready = !aw_full;
assign s_axil_wready  = !w_full;
assign s_axil_arready = !ar_full;
assign s_axil_rresp   = RESP_OKAY;

wire do_write = aw_full && w_full && !s_axil_bvalid;
wire do_read  = ar_full && !r_wait && !s_axil_rvalid && !do_write;

wire wr_ok;
pl_regcheck check_inst (.addr(aw_addr), .wdata(w_data), .ok(wr_ok));
wire strb_ok = (w_strb == 4'hF);

// a partial-strobe write never reaches the bank; the others do, and pl_regs drops the ones wr_ok refuses
assign bus_valid = (do_write && strb_ok) || do_read;
assign bus_write = do_write;
assign bus_addr  = do_write ? aw_addr : ar_addr;
assign bus_wdata = w_data;

always @(posedge clk) begin
    if (s_axil_awvalid && s_axil_awready) begin
        aw_full <= 1'b1;
        aw_addr <= s_axil_awaddr;
    end
    if (s_axil_wvalid && s_axil_wready) begin
        w_full <= 1'b1;
        w_data <= s_axil_wdata;
        w_strb <= s_axil_wstrb;
    end
    if (do_write) begin
        aw_full <= 1'b0;
        w_full <= 1'b0;
        s_axil_bvalid <= 1'b1;
        s_axil_bresp <= (strb_ok && wr_ok) ? RESP_OKAY : RESP_SLVERR;
    end else if (s_axil_bvalid && s_axil_bready) begin
        s_axil_bvalid <= 1'b0;
    end

    if (s_axil_arvalid && s_axil_arready) begin
        ar_full <= 1'b1;
        ar_addr <= s_axil_araddr;
    end
    if (do_read) begin
        ar_full <= 1'b0;
        r_wait <= 1'b1;
    end
    if (r_wait && bus_rvalid) begin
        r_wait <= 1'b0;
        s_axil_rvalid <= 1'b1;
        s_axil_rdata <= bus_rdata;
    end else if (s_axil_rvalid && s_axil_rready) begin
        s_axil_rvalid <= 1'b0;
    end

    if (rst) begin
        aw_full <= 1'b0;
        w_full <= 1'b0;
        ar_full <= 1'b0;
        r_wait <= 1'b0;
        s_axil_bvalid <= 1'b0;
        s_axil_rvalid <= 1'b0;
    end
end

endmodule

`resetall

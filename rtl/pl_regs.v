// pl_regs: the locator's register bank (docs/registers.md; offsets, fields and reset values from the
// generated pl_params.vh) on a simple bus: one access per clock when bus_valid; a write takes effect at once
// (the top samples the image at each frame's start), a read returns bus_rdata one clock later with
// bus_rvalid. Holes and bits outside every field read 0.
//
// A write that pl_regcheck refuses (a read-only register or a hole, a bit outside the fields, a field
// outside its valid range, an ordered pair out of order) is dropped whole: the bank only ever holds words
// golden accepts. pl_axil reports such a write as SLVERR.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_regs #(
    parameter N = 14                   // words in the register image (the top derives it from the table)
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          bus_valid,
    input  wire          bus_write,
    input  wire [7:0]    bus_addr,     // byte address, word aligned
    input  wire [31:0]   bus_wdata,
    output reg  [31:0]   bus_rdata = 32'd0,
    output reg           bus_rvalid = 1'b0,
    output wire [N*32-1:0] cfg_image,  // the register image (offsets 0x00 ..), word i in bits 32 i +: 32
    output wire [12:0]   cfg_frame_width,
    output wire [12:0]   cfg_frame_height,
    input  wire [7:0]    st_flags,
    input  wire [7:0]    st_thr,
    input  wire [7:0]    st_records,
    input  wire [31:0]   st_frame_count,
    input  wire [7:0]    st_err_flags,  // ERRORS bits 7:0, already in the table's bit positions
    input  wire [15:0]   st_err_aborts,
    input  wire          st_mon_valid,  // the frame monitor (MONITOR, SIGNATURE)
    input  wire          st_mon_aborted,
    input  wire [7:0]    st_mon_luma,
    input  wire [15:0]   st_mon_frames,
    input  wire [31:0]   st_mon_signature
);

`include "pl_params.vh"

initial begin
    // LIMITS is the image's last register (golden.locate.config.image_words)
    if (N != PL_REG_LIMITS_OFFSET / 4 + 1) begin
        $error("Error: N must be the %0d words of the register image (instance %m)", PL_REG_LIMITS_OFFSET / 4 + 1);
        $finish;
    end
end

function [31:0] wreset(input integer i);
    case (i * 4)
        PL_REG_CTRL_OFFSET:          wreset = PL_REG_CTRL_RESET;
        PL_REG_COLOUR_BLUE_OFFSET:   wreset = PL_REG_COLOUR_BLUE_RESET;
        PL_REG_COLOUR_YELLOW_OFFSET: wreset = PL_REG_COLOUR_YELLOW_RESET;
        PL_REG_COLOUR_GREEN_OFFSET:  wreset = PL_REG_COLOUR_GREEN_RESET;
        PL_REG_COLOUR_WHITE_OFFSET:  wreset = PL_REG_COLOUR_WHITE_RESET;
        PL_REG_EDGE_THR_OFFSET:      wreset = PL_REG_EDGE_THR_RESET;
        PL_REG_EDGE_ADAPT_OFFSET:    wreset = PL_REG_EDGE_ADAPT_RESET;
        PL_REG_MORPH_OFFSET:         wreset = PL_REG_MORPH_RESET;
        PL_REG_ROI_X_OFFSET:         wreset = PL_REG_ROI_X_RESET;
        PL_REG_ROI_Y_OFFSET:         wreset = PL_REG_ROI_Y_RESET;
        PL_REG_SIZE_W_OFFSET:        wreset = PL_REG_SIZE_W_RESET;
        PL_REG_SIZE_H_OFFSET:        wreset = PL_REG_SIZE_H_RESET;
        PL_REG_SIZE_AREA_OFFSET:     wreset = PL_REG_SIZE_AREA_RESET;
        PL_REG_LIMITS_OFFSET:        wreset = PL_REG_LIMITS_RESET;
        default:                     wreset = 32'd0;
    endcase
endfunction

reg [31:0] rw [0:N-1];
reg [31:0] frame_size_reg = PL_REG_FRAME_SIZE_RESET;
integer i;

initial begin
    for (i = 0; i < N; i = i + 1) rw[i] = wreset(i);
end

genvar gi;
generate
    for (gi = 0; gi < N; gi = gi + 1) begin : g_img
        assign cfg_image[32*gi +: 32] = rw[gi];
    end
endgenerate
assign cfg_frame_width = frame_size_reg[PL_FRAME_WIDTH_LSB +: PL_FRAME_WIDTH_WIDTH];
assign cfg_frame_height = frame_size_reg[PL_FRAME_HEIGHT_LSB +: PL_FRAME_HEIGHT_WIDTH];

wire wr_ok;
pl_regcheck check_inst (.addr(bus_addr), .wdata(bus_wdata), .ok(wr_ok));

wire [31:0] id_word = (PL_ID_VERSION_RESET << PL_ID_VERSION_LSB) | (PL_ID_MAGIC_RESET << PL_ID_MAGIC_LSB);
wire [31:0] status_word = ({24'd0, st_flags} << PL_STATUS_FLAGS_LSB) | ({24'd0, st_thr} << PL_STATUS_THR_LSB)
                        | ({24'd0, st_records} << PL_STATUS_RECORDS_LSB);
wire [31:0] errors_word = {24'd0, st_err_flags} | ({16'd0, st_err_aborts} << PL_ERR_ABORTS_LSB);
wire [31:0] monitor_word = ({31'd0, st_mon_valid} << PL_MON_VALID_LSB)
                         | ({31'd0, st_mon_aborted} << PL_MON_ABORTED_LSB)
                         | ({24'd0, st_mon_luma} << PL_MON_LUMA_LSB)
                         | ({16'd0, st_mon_frames} << PL_MON_FRAMES_LSB);
wire [31:0] signature_word = st_mon_signature << PL_MON_SIGNATURE_LSB;
wire [31:0] addr32 = {24'd0, bus_addr};

always @(posedge clk) begin
    bus_rvalid <= 1'b0;
    if (rst) begin
        for (i = 0; i < N; i = i + 1) rw[i] <= wreset(i);
        frame_size_reg <= PL_REG_FRAME_SIZE_RESET;
    end else if (bus_valid && bus_write) begin
        if (wr_ok) begin
            for (i = 0; i < N; i = i + 1) begin
                if (addr32 == i * 4) rw[i] <= bus_wdata;
            end
            if (addr32 == PL_REG_FRAME_SIZE_OFFSET) frame_size_reg <= bus_wdata;
        end
    end else if (bus_valid) begin
        bus_rvalid <= 1'b1;
        bus_rdata <= 32'd0;
        for (i = 0; i < N; i = i + 1) begin
            if (addr32 == i * 4) bus_rdata <= rw[i];
        end
        if (addr32 == PL_REG_ID_OFFSET) bus_rdata <= id_word;
        if (addr32 == PL_REG_STATUS_OFFSET) bus_rdata <= status_word;
        if (addr32 == PL_REG_FRAME_COUNT_OFFSET) bus_rdata <= st_frame_count;
        if (addr32 == PL_REG_ERRORS_OFFSET) bus_rdata <= errors_word;
        if (addr32 == PL_REG_FRAME_SIZE_OFFSET) bus_rdata <= frame_size_reg;
        if (addr32 == PL_REG_MONITOR_OFFSET) bus_rdata <= monitor_word;
        if (addr32 == PL_REG_SIGNATURE_OFFSET) bus_rdata <= signature_word;
    end
end

endmodule

`resetall

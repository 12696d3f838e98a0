// pl_pos: raster position of a stream that lags another stream by a runtime number of clock-enable steps.
//
// Every stage of the locator advances on one clock enable (ce). A stage whose output for position (0, 0) is
// computed `lag` ce steps after its input showed position (0, 0) uses this counter to know which position it
// is computing in the current step: (x, y), the raster index idx = y * width + x (mod 2^IW), inside (the
// position is a real pixel, y < height) and first (this is position (0, 0)). Positions keep counting past the
// last row (the flush rows after a frame, which every stage treats as outside the image = 0).
//
// REG = 1 (for lag >= 1 only): the outputs come straight from registers, the next step's position computed a
// step ahead, so the consumers' border and window tests start at a flip-flop; so do xr = width - 1 - x (the
// columns left to the row's end) and last_row = (y = height - 1). REG = 0 also allows lag = 0 (first =
// in_first in the same step).
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_pos #(
    parameter XW = 13,   // bits of x and width
    parameter YW = 16,   // bits of y (counts into the flush rows after the frame)
    parameter IW = 16,   // bits of the raster index (wraps)
    parameter LW = 20,   // bits of the lag
    parameter REG = 0    // 1: registered outputs (lag must be >= 1)
) (
    input  wire          clk,
    input  wire          clr,       // synchronous clear (between frames)
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [LW-1:0] lag,       // ce steps from in_first to this stream's position (0, 0)
    input  wire          in_first,  // the reference stream shows position (0, 0) in this step
    output wire [XW-1:0] x,
    output wire [YW-1:0] y,
    output wire [IW-1:0] idx,
    output wire          active,    // a position is defined in this step (the stream has started)
    output wire          inimg,
    output wire          first,
    output wire [XW-1:0] xr,        // width - 1 - x
    output wire          last_row   // y = height - 1
);

reg [LW-1:0] cnt_reg = 0;
reg          pending_reg = 1'b0;
reg          run_reg = 1'b0;
reg [XW-1:0] x_reg = 0;
reg [YW-1:0] y_reg = 0;
reg [IW-1:0] idx_reg = 0;

wire fire = (lag == 0) ? in_first : (pending_reg && cnt_reg == 0);
// the next ce step is position (0, 0): lag steps after in_first
wire fire_next = (in_first && lag == {{(LW-1){1'b0}}, 1'b1}) || (pending_reg && cnt_reg == {{(LW-1){1'b0}}, 1'b1});

// the combinational position (REG = 0) and its successor
wire          c_active = fire || run_reg;
wire [XW-1:0] c_x      = fire ? {XW{1'b0}} : x_reg;
wire [YW-1:0] c_y      = fire ? {YW{1'b0}} : y_reg;
wire [IW-1:0] c_idx    = fire ? {IW{1'b0}} : idx_reg;

// the registered position (REG = 1)
reg          r_first = 1'b0, r_active = 1'b0, r_inimg = 1'b0, r_last_row = 1'b0;
reg [XW-1:0] r_xr = 0;
wire         r_wrap = (r_xr == 0);
wire [YW-1:0] r_ynext = (&y_reg) ? y_reg : y_reg + 1'b1;
wire [XW-1:0] wm1 = width - 1'b1;
wire [YW-1:0] hm1 = {{(YW-XW){1'b0}}, height} - 1'b1;

assign first  = REG ? r_first  : fire;
assign active = REG ? r_active : c_active;
assign x      = REG ? x_reg    : c_x;
assign y      = REG ? y_reg    : c_y;
assign idx    = REG ? idx_reg  : c_idx;
assign inimg  = REG ? r_inimg  : (c_active && (c_y < {{(YW-XW){1'b0}}, height}));
assign xr     = REG ? r_xr     : wm1 - c_x;
assign last_row = REG ? r_last_row : (c_y == hm1);

always @(posedge clk) begin
    if (clr) begin
        pending_reg <= 1'b0;
        run_reg     <= 1'b0;
        cnt_reg     <= 0;
        r_first     <= 1'b0;
        r_active    <= 1'b0;
        r_inimg     <= 1'b0;
    end else if (ce) begin
        if (in_first && lag != 0) begin
            pending_reg <= 1'b1;
            cnt_reg     <= lag - 1'b1;
        end else if (pending_reg) begin
            if (cnt_reg == 0) begin
                pending_reg <= 1'b0;
            end else begin
                cnt_reg <= cnt_reg - 1'b1;
            end
        end
        if (REG) begin
            r_first <= fire_next;
            if (fire_next) begin
                r_active <= 1'b1;
                r_inimg  <= (height != 0);
                r_last_row <= (hm1 == 0);
                x_reg    <= 0;
                r_xr     <= wm1;
                y_reg    <= 0;
                idx_reg  <= 0;
            end else if (r_active) begin
                idx_reg <= idx_reg + 1'b1;
                if (r_wrap) begin
                    x_reg   <= 0;
                    r_xr    <= wm1;
                    y_reg   <= r_ynext;
                    r_inimg <= (r_ynext < {{(YW-XW){1'b0}}, height});
                    r_last_row <= (r_ynext == hm1);
                end else begin
                    x_reg <= x_reg + 1'b1;
                    r_xr  <= r_xr - 1'b1;
                end
            end
        end else if (c_active) begin
            run_reg <= 1'b1;
            idx_reg <= c_idx + 1'b1;
            if (c_x == width - 1'b1) begin
                x_reg <= 0;
                y_reg <= (&c_y) ? c_y : c_y + 1'b1;  // saturate: only the flush rows get there
            end else begin
                x_reg <= c_x + 1'b1;
                y_reg <= c_y;
            end
        end
    end
end

endmodule

`resetall

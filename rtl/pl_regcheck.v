// pl_regcheck: is a register write one the locator accepts (docs/registers.md)?
//
// A write is accepted when its address is an rw register, it sets no bit outside the register's fields and
// every field is inside its table range (min..max), with the ordered pairs in order (thr_min <= thr_max,
// roi_x0 <= roi_x1, roi_y0 <= roi_y1, min_w <= max_w, min_h <= max_h): exactly the register words that
// golden's LocatorConfig.from_words accepts, so the hardware never holds a configuration golden does not
// define. Combinational; pl_regs drops refused writes and pl_axil answers them with SLVERR.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_regcheck (
    input  wire [7:0]  addr,   // byte address
    input  wire [31:0] wdata,
    output reg         ok
);

`include "pl_params.vh"

// no bit outside `mask`
function only(input [31:0] w, input [31:0] mask);
    only = ((w & ~mask) == 32'd0);
endfunction

function [31:0] fval(input [31:0] w, input [31:0] mask, input [31:0] lsb);
    fval = (w & mask) >> lsb;
endfunction

function fok(input [31:0] w, input [31:0] mask, input [31:0] lsb, input [31:0] lo, input [31:0] hi);
    fok = (fval(w, mask, lsb) >= lo) && (fval(w, mask, lsb) <= hi);
endfunction

always @(*) begin
    case (addr)
        PL_REG_CTRL_OFFSET[7:0]:
            ok = only(wdata, PL_COLOUR_ENABLE_MASK | PL_COLOUR_GATE_MASK | PL_THR_ADAPTIVE_MASK)
              && fok(wdata, PL_COLOUR_ENABLE_MASK, PL_COLOUR_ENABLE_LSB, PL_COLOUR_ENABLE_MIN, PL_COLOUR_ENABLE_MAX)
              && fok(wdata, PL_COLOUR_GATE_MASK, PL_COLOUR_GATE_LSB, PL_COLOUR_GATE_MIN, PL_COLOUR_GATE_MAX)
              && fok(wdata, PL_THR_ADAPTIVE_MASK, PL_THR_ADAPTIVE_LSB, PL_THR_ADAPTIVE_MIN, PL_THR_ADAPTIVE_MAX);
        PL_REG_COLOUR_BLUE_OFFSET[7:0]:
            ok = only(wdata, PL_BLUE_MIN_MASK | PL_BLUE_DOM_MASK)
              && fok(wdata, PL_BLUE_MIN_MASK, PL_BLUE_MIN_LSB, PL_BLUE_MIN_MIN, PL_BLUE_MIN_MAX)
              && fok(wdata, PL_BLUE_DOM_MASK, PL_BLUE_DOM_LSB, PL_BLUE_DOM_MIN, PL_BLUE_DOM_MAX);
        PL_REG_COLOUR_YELLOW_OFFSET[7:0]:
            ok = only(wdata, PL_YELLOW_MIN_MASK | PL_YELLOW_DOM_MASK)
              && fok(wdata, PL_YELLOW_MIN_MASK, PL_YELLOW_MIN_LSB, PL_YELLOW_MIN_MIN, PL_YELLOW_MIN_MAX)
              && fok(wdata, PL_YELLOW_DOM_MASK, PL_YELLOW_DOM_LSB, PL_YELLOW_DOM_MIN, PL_YELLOW_DOM_MAX);
        PL_REG_COLOUR_GREEN_OFFSET[7:0]:
            ok = only(wdata, PL_GREEN_MIN_MASK | PL_GREEN_DOM_MASK)
              && fok(wdata, PL_GREEN_MIN_MASK, PL_GREEN_MIN_LSB, PL_GREEN_MIN_MIN, PL_GREEN_MIN_MAX)
              && fok(wdata, PL_GREEN_DOM_MASK, PL_GREEN_DOM_LSB, PL_GREEN_DOM_MIN, PL_GREEN_DOM_MAX);
        PL_REG_COLOUR_WHITE_OFFSET[7:0]:
            ok = only(wdata, PL_WHITE_MIN_MASK | PL_WHITE_SPREAD_MASK)
              && fok(wdata, PL_WHITE_MIN_MASK, PL_WHITE_MIN_LSB, PL_WHITE_MIN_MIN, PL_WHITE_MIN_MAX)
              && fok(wdata, PL_WHITE_SPREAD_MASK, PL_WHITE_SPREAD_LSB, PL_WHITE_SPREAD_MIN, PL_WHITE_SPREAD_MAX);
        PL_REG_EDGE_THR_OFFSET[7:0]:
            ok = only(wdata, PL_THR_FIXED_MASK | PL_THR_MIN_MASK | PL_THR_MAX_MASK)
              && fok(wdata, PL_THR_FIXED_MASK, PL_THR_FIXED_LSB, PL_THR_FIXED_MIN, PL_THR_FIXED_MAX)
              && fok(wdata, PL_THR_MIN_MASK, PL_THR_MIN_LSB, PL_THR_MIN_MIN, PL_THR_MIN_MAX)
              && fok(wdata, PL_THR_MAX_MASK, PL_THR_MAX_LSB, PL_THR_MAX_MIN, PL_THR_MAX_MAX)
              && (fval(wdata, PL_THR_MIN_MASK, PL_THR_MIN_LSB) <= fval(wdata, PL_THR_MAX_MASK, PL_THR_MAX_LSB));
        PL_REG_EDGE_ADAPT_OFFSET[7:0]:
            ok = only(wdata, PL_THR_GAIN_MASK | PL_THR_SHIFT_MASK)
              && fok(wdata, PL_THR_GAIN_MASK, PL_THR_GAIN_LSB, PL_THR_GAIN_MIN, PL_THR_GAIN_MAX)
              && fok(wdata, PL_THR_SHIFT_MASK, PL_THR_SHIFT_LSB, PL_THR_SHIFT_MIN, PL_THR_SHIFT_MAX);
        PL_REG_MORPH_OFFSET[7:0]:
            ok = only(wdata, PL_CLOSE_GAP_MASK | PL_OPEN_H_MASK | PL_OPEN_W_MASK | PL_COLOUR_DIL_MASK)
              && fok(wdata, PL_CLOSE_GAP_MASK, PL_CLOSE_GAP_LSB, PL_CLOSE_GAP_MIN, PL_CLOSE_GAP_MAX)
              && fok(wdata, PL_OPEN_H_MASK, PL_OPEN_H_LSB, PL_OPEN_H_MIN, PL_OPEN_H_MAX)
              && fok(wdata, PL_OPEN_W_MASK, PL_OPEN_W_LSB, PL_OPEN_W_MIN, PL_OPEN_W_MAX)
              && fok(wdata, PL_COLOUR_DIL_MASK, PL_COLOUR_DIL_LSB, PL_COLOUR_DIL_MIN, PL_COLOUR_DIL_MAX);
        PL_REG_ROI_X_OFFSET[7:0]:
            ok = only(wdata, PL_ROI_X0_MASK | PL_ROI_X1_MASK)
              && fok(wdata, PL_ROI_X0_MASK, PL_ROI_X0_LSB, PL_ROI_X0_MIN, PL_ROI_X0_MAX)
              && fok(wdata, PL_ROI_X1_MASK, PL_ROI_X1_LSB, PL_ROI_X1_MIN, PL_ROI_X1_MAX)
              && (fval(wdata, PL_ROI_X0_MASK, PL_ROI_X0_LSB) <= fval(wdata, PL_ROI_X1_MASK, PL_ROI_X1_LSB));
        PL_REG_ROI_Y_OFFSET[7:0]:
            ok = only(wdata, PL_ROI_Y0_MASK | PL_ROI_Y1_MASK)
              && fok(wdata, PL_ROI_Y0_MASK, PL_ROI_Y0_LSB, PL_ROI_Y0_MIN, PL_ROI_Y0_MAX)
              && fok(wdata, PL_ROI_Y1_MASK, PL_ROI_Y1_LSB, PL_ROI_Y1_MIN, PL_ROI_Y1_MAX)
              && (fval(wdata, PL_ROI_Y0_MASK, PL_ROI_Y0_LSB) <= fval(wdata, PL_ROI_Y1_MASK, PL_ROI_Y1_LSB));
        PL_REG_SIZE_W_OFFSET[7:0]:
            ok = only(wdata, PL_MIN_W_MASK | PL_MAX_W_MASK)
              && fok(wdata, PL_MIN_W_MASK, PL_MIN_W_LSB, PL_MIN_W_MIN, PL_MIN_W_MAX)
              && fok(wdata, PL_MAX_W_MASK, PL_MAX_W_LSB, PL_MAX_W_MIN, PL_MAX_W_MAX)
              && (fval(wdata, PL_MIN_W_MASK, PL_MIN_W_LSB) <= fval(wdata, PL_MAX_W_MASK, PL_MAX_W_LSB));
        PL_REG_SIZE_H_OFFSET[7:0]:
            ok = only(wdata, PL_MIN_H_MASK | PL_MAX_H_MASK)
              && fok(wdata, PL_MIN_H_MASK, PL_MIN_H_LSB, PL_MIN_H_MIN, PL_MIN_H_MAX)
              && fok(wdata, PL_MAX_H_MASK, PL_MAX_H_LSB, PL_MAX_H_MIN, PL_MAX_H_MAX)
              && (fval(wdata, PL_MIN_H_MASK, PL_MIN_H_LSB) <= fval(wdata, PL_MAX_H_MASK, PL_MAX_H_LSB));
        PL_REG_SIZE_AREA_OFFSET[7:0]:
            ok = only(wdata, PL_MIN_AREA_MASK)
              && fok(wdata, PL_MIN_AREA_MASK, PL_MIN_AREA_LSB, PL_MIN_AREA_MIN, PL_MIN_AREA_MAX);
        PL_REG_LIMITS_OFFSET[7:0]:
            ok = only(wdata, PL_RECORD_LIMIT_MASK | PL_MIN_ASPECT_MASK)
              && fok(wdata, PL_RECORD_LIMIT_MASK, PL_RECORD_LIMIT_LSB, PL_RECORD_LIMIT_MIN, PL_RECORD_LIMIT_MAX)
              && fok(wdata, PL_MIN_ASPECT_MASK, PL_MIN_ASPECT_LSB, PL_MIN_ASPECT_MIN, PL_MIN_ASPECT_MAX);
        PL_REG_FRAME_SIZE_OFFSET[7:0]:
            ok = only(wdata, PL_FRAME_WIDTH_MASK | PL_FRAME_HEIGHT_MASK)
              && fok(wdata, PL_FRAME_WIDTH_MASK, PL_FRAME_WIDTH_LSB, PL_FRAME_WIDTH_MIN, PL_FRAME_WIDTH_MAX)
              && fok(wdata, PL_FRAME_HEIGHT_MASK, PL_FRAME_HEIGHT_LSB, PL_FRAME_HEIGHT_MIN, PL_FRAME_HEIGHT_MAX);
        default:
            ok = 1'b0;  // a read-only register or no register
    endcase
end

endmodule

`resetall

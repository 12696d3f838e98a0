// pl_candidate: end of stage 4 and the feature alignment for stage 5 (docs/locate-stages.md sections 4-5).
//
//   candidate = opened AND gate (if colour_gate) AND roi
//
// The streams arrive with different lags (opened: about (open_h - 1) rows + close_gap + open_w columns behind
// the input; gate: colour_dil rows and columns; edges: one row; colours: none). Each is written into a ring
// buffer at its raster index, and all are read back at one position q that lags the input by the fixed
// D = 7 * W + 128 steps, more than any configuration's largest lag. edge_bin and transitions are recomputed
// from the delayed edge (edge >= thr; the left neighbour's edge_bin, 0 at x = 0).
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_candidate #(
    parameter XW = 13,   // bits of x and width
    parameter YW = 16,   // bits of y
    parameter RAW = 15   // ring address bits: 2^RAW > 7 * MAX_WIDTH + 128
) (
    input  wire          clk,
    input  wire          clr,
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    input  wire [7:0]    thr,
    input  wire          cfg_colour_gate,
    input  wire [3:0]    cfg_colour_enable,
    input  wire [11:0]   cfg_roi_x0,
    input  wire [11:0]   cfg_roi_x1,
    input  wire [11:0]   cfg_roi_y0,
    input  wire [11:0]   cfg_roi_y1,
    // colour classes (lag 0), the reference stream of the delay D
    input  wire [3:0]    col_bits,
    input  wire          col_first,
    // vertical-edge strength
    input  wire [7:0]    edge_val,
    input  wire          edge_first,
    // opened mask
    input  wire          open_bit,
    input  wire          open_first,
    // dilated plate-colour mask
    input  wire          gate_bit,
    input  wire          gate_first,
    // aligned output
    output wire          out_cand,
    output wire [7:0]    out_edge,
    output wire          out_ebin,
    output wire          out_trans,
    output wire [3:0]    out_colours,
    output wire          out_plate,
    output wire [XW-1:0] out_x,
    output wire [YW-1:0] out_y,
    output wire          out_inside,
    output wire          out_first,
    output wire          out_last
);

// read position q: D = 7 W + 128 steps behind the colour stream
wire [XW-1:0] qx;
wire [YW-1:0] qy;
wire [RAW-1:0] qi;
wire [XW-1:0] q_xr;
wire q_inside, q_first, q_last_row;
wire [XW+3:0] lag_d = 4'd7 * width + {{(XW-4){1'b0}}, 8'd128};
pl_pos #(.XW(XW), .YW(YW), .IW(RAW), .LW(XW+4), .REG(1)) pos_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .lag(lag_d), .in_first(col_first),
    .x(qx), .y(qy), .idx(qi), .active(), .inimg(q_inside), .first(q_first), .xr(q_xr), .last_row(q_last_row)
);
wire q_last = q_inside && (q_xr == 0) && q_last_row;

// each stream into its ring at its own raster index, all read back at q (registered with q's position)
wire [3:0] m_col;
wire [7:0] m_edge;
wire m_open, m_gate;
pl_ring #(.DW(4), .RAW(RAW)) ring_col (
    .clk(clk), .clr(clr), .ce(ce), .in_first(col_first), .in_data(col_bits), .rd_addr(qi), .rd_data(m_col)
);
pl_ring #(.DW(8), .RAW(RAW)) ring_edge (
    .clk(clk), .clr(clr), .ce(ce), .in_first(edge_first), .in_data(edge_val), .rd_addr(qi), .rd_data(m_edge)
);
pl_ring #(.DW(1), .RAW(RAW)) ring_open (
    .clk(clk), .clr(clr), .ce(ce), .in_first(open_first), .in_data(open_bit), .rd_addr(qi), .rd_data(m_open)
);
pl_ring #(.DW(1), .RAW(RAW)) ring_gate (
    .clk(clk), .clr(clr), .ce(ce), .in_first(gate_first), .in_data(gate_bit), .rd_addr(qi), .rd_data(m_gate)
);

wire t_last, t_inside, t_first;
wire [XW-1:0] t_x;
wire [YW-1:0] t_y;
pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) t_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(q_last), .in_x(qx), .in_y(qy), .in_inside(q_inside),
    .in_first(q_first), .out_val(t_last), .out_x(t_x), .out_y(t_y), .out_inside(t_inside), .out_first(t_first)
);
// the rings' block-RAM outputs go into registers before any logic (their clock-to-out and the routing from
// the blocks leave no time for the compares in the same clock); the position steps along
wire r_last, r_inside, r_first;
wire [XW-1:0] r_x;
wire [YW-1:0] r_y;
pl_stage_reg #(.DW(1), .XW(XW), .YW(YW)) r_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(t_last), .in_x(t_x), .in_y(t_y), .in_inside(t_inside),
    .in_first(t_first), .out_val(r_last), .out_x(r_x), .out_y(r_y), .out_inside(r_inside), .out_first(r_first)
);
reg [3:0] r_col = 4'd0;
reg [7:0] r_edge = 8'd0;
reg r_open = 1'b0, r_gate = 1'b0;
always @(posedge clk) begin
    if (ce) begin
        r_col  <= m_col;
        r_edge <= m_edge;
        r_open <= m_open;
        r_gate <= m_gate;
    end
end

wire in_roi = ({{(XW-12){1'b0}}, cfg_roi_x0} <= r_x) && (r_x <= {{(XW-12){1'b0}}, cfg_roi_x1})
           && ({{(YW-12){1'b0}}, cfg_roi_y0} <= r_y) && (r_y <= {{(YW-12){1'b0}}, cfg_roi_y1});
wire ebin = r_inside && (r_edge >= thr);
reg prev_ebin = 1'b0;
wire left_ebin = (r_x != 0) && prev_ebin;
always @(posedge clk) begin
    if (ce) prev_ebin <= ebin;
end

pl_stage_reg #(.DW(17), .XW(XW), .YW(YW)) out_reg (
    .clk(clk), .clr(clr), .ce(ce),
    .in_val({r_last, r_inside && |(r_col & cfg_colour_enable), r_inside ? r_col : 4'd0, ebin && !left_ebin,
             ebin, r_inside ? r_edge : 8'd0, r_inside && r_open && (r_gate || !cfg_colour_gate) && in_roi}),
    .in_x(r_x), .in_y(r_y), .in_inside(r_inside), .in_first(r_first),
    .out_val({out_last, out_plate, out_colours, out_trans, out_ebin, out_edge, out_cand}),
    .out_x(out_x), .out_y(out_y), .out_inside(out_inside), .out_first(out_first)
);

endmodule

`resetall

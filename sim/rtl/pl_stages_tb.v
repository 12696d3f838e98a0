// pl_stages_tb: every stage module of rtl/ side by side, for the per-module cocotb benches
// (sim/rtl/tb_<stage>.py, run from tests/test_rtl_modules.py).
//
// Why one wrapper and not one toplevel per module: a cocotb Verilator build costs tens of seconds, so the
// benches share one build (and Icarus one elaboration). Each bench drives its own stage's ports and leaves
// the others running on whatever they see. The raster position (in_x, in_y, in_inside, in_first), ce, clr
// and the frame size are shared: they are what pl_top would give every stage.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_stages_tb #(
    parameter MAX_WIDTH = 32,
    parameter MAX_HEIGHT = 64,  // the frame monitor's sums are sized for MAX_WIDTH x MAX_HEIGHT
    parameter AW = 5,       // clog2(MAX_WIDTH)
    parameter RAW = 9,      // ring address bits: 2^RAW > 7 MAX_WIDTH + 128
    parameter LABELS = 16,  // a small label table, so that a small frame can overflow it
    parameter LBW = 5,      // clog2(LABELS + 1)
    parameter FAW = 3       // a small run FIFO, so that the labeller back-pressures
) (
    input  wire          clk,
    input  wire          rst,
    input  wire          clr,
    input  wire          ce,
    input  wire [12:0]   width,
    input  wire [12:0]   height,
    input  wire [12:0]   in_x,
    input  wire [15:0]   in_y,
    input  wire          in_inside,
    input  wire          in_first,
    // ---- pl_grey and pl_colour
    input  wire [23:0]   rgb,
    output wire [7:0]    grey_val,
    output wire [12:0]   grey_x,
    output wire [15:0]   grey_y,
    output wire          grey_inside,
    input  wire [3:0]    colour_enable,
    input  wire [7:0]    blue_min, blue_dom, yellow_min, yellow_dom, green_min, green_dom, white_min,
    input  wire [7:0]    white_spread,
    output wire [3:0]    colour_val,
    output wire          colour_plate,
    output wire [12:0]   colour_x,
    output wire [15:0]   colour_y,
    output wire          colour_inside,
    // ---- pl_frame_monitor: rgb as it enters pl_grey, the grey as it leaves (grey_*)
    input  wire          mon_abort,
    output wire          mon_valid,
    output wire          mon_aborted,
    output wire [7:0]    mon_luma,
    output wire [15:0]   mon_frames,
    output wire [31:0]   mon_signature,
    // ---- pl_edges
    input  wire [7:0]    edges_in,
    output wire [7:0]    edges_val,
    output wire [12:0]   edges_x,
    output wire [15:0]   edges_y,
    output wire          edges_inside,
    // ---- pl_binarise
    input  wire [7:0]    bin_in,
    input  wire          thr_adaptive,
    input  wire [7:0]    thr_fixed, thr_min, thr_max, thr_gain,
    input  wire [3:0]    thr_shift,
    input  wire          commit,
    input  wire          st_load,
    input  wire          st_has_prev,
    input  wire [7:0]    st_prev_mean,
    output wire          bin_val,
    output wire [12:0]   bin_x,
    output wire [15:0]   bin_y,
    output wire          bin_inside,
    output wire [7:0]    bin_thr,
    output wire          bin_thr_adaptive,
    output wire [7:0]    bin_mean_edge,
    output wire          bin_mean_valid,
    output wire          bin_has_prev,
    output wire [7:0]    bin_prev_mean,
    // ---- pl_morph (closing, opening) and the colour gate (pl_dilate_rect on plate colour)
    input  wire          morph_in,
    input  wire [5:0]    close_gap,
    input  wire [2:0]    open_h,
    input  wire [3:0]    open_w,
    output wire          closed_val,
    output wire [12:0]   closed_x,
    output wire [15:0]   closed_y,
    output wire          closed_inside,
    output wire          opened_val,
    output wire [12:0]   opened_x,
    output wire [15:0]   opened_y,
    output wire          opened_inside,
    input  wire          gate_in,
    input  wire [2:0]    colour_dil,
    output wire          gate_val,
    output wire [12:0]   gate_x,
    output wire [15:0]   gate_y,
    output wire          gate_inside,
    // ---- pl_candidate: four streams, each with its own first position (in_first is the colour stream's)
    input  wire [3:0]    cand_col,
    input  wire [7:0]    cand_edge,
    input  wire          cand_edge_first,
    input  wire          cand_open,
    input  wire          cand_open_first,
    input  wire          cand_gate,
    input  wire          cand_gate_first,
    input  wire [7:0]    thr,
    input  wire          colour_gate,
    input  wire [11:0]   roi_x0, roi_x1, roi_y0, roi_y1,
    output wire          cand_val,
    output wire [7:0]    cand_out_edge,
    output wire          cand_out_ebin,
    output wire          cand_out_trans,
    output wire [3:0]    cand_out_colours,
    output wire          cand_out_plate,
    output wire [12:0]   cand_x,
    output wire [15:0]   cand_y,
    output wire          cand_inside,
    output wire          cand_last,
    // ---- pl_components: the aligned stream at the shared position
    input  wire          comp_cand,
    input  wire [7:0]    comp_edge,
    input  wire          comp_ebin,
    input  wire          comp_trans,
    input  wire [3:0]    comp_colours,
    input  wire          comp_plate,
    input  wire          comp_last,
    output wire          comp_ready,
    input  wire [31:0]   frame_number,
    input  wire          hdr_thr_adaptive,
    input  wire [7:0]    mean_edge,
    input  wire [12:0]   min_w, max_w, min_h, max_h,
    input  wire [23:0]   min_area,
    input  wire [7:0]    record_limit, min_aspect,
    output wire          comp_blk_valid,
    input  wire          comp_blk_ready,
    output wire [575:0]  comp_blk_data,
    output wire [6:0]    comp_blk_len,
    output wire          comp_blk_trailer,
    output wire          comp_done,
    // ---- pl_records
    input  wire          rec_blk_valid,
    output wire          rec_blk_ready,
    input  wire [575:0]  rec_blk_data,
    input  wire [6:0]    rec_blk_len,
    input  wire          rec_blk_trailer,
    output wire [7:0]    rec_tdata,
    output wire          rec_tvalid,
    input  wire          rec_tready,
    output wire          rec_tlast,
    output wire          rec_msg_done
);

pl_grey grey_inst (
    .clk(clk), .clr(clr), .ce(ce), .in_rgb(rgb), .in_x(in_x), .in_y(in_y), .in_inside(in_inside),
    .in_first(in_first), .out_grey(grey_val), .out_x(grey_x), .out_y(grey_y), .out_inside(grey_inside),
    .out_first()
);

pl_frame_monitor #(.MAX_WIDTH(MAX_WIDTH), .MAX_HEIGHT(MAX_HEIGHT)) monitor_inst (
    .clk(clk), .rst(rst), .clr(clr), .ce(ce), .width(width), .height(height), .in_rgb(rgb),
    .in_inside(in_inside), .grey(grey_val), .grey_x(grey_x), .grey_y(grey_y), .grey_inside(grey_inside),
    .in_abort(mon_abort), .mon_valid(mon_valid), .mon_aborted(mon_aborted), .mon_luma(mon_luma),
    .mon_frames(mon_frames), .mon_signature(mon_signature)
);

pl_colour colour_inst (
    .clk(clk), .clr(clr), .ce(ce), .in_rgb(rgb), .in_x(in_x), .in_y(in_y), .in_inside(in_inside),
    .in_first(in_first), .cfg_colour_enable(colour_enable), .cfg_blue_min(blue_min), .cfg_blue_dom(blue_dom),
    .cfg_yellow_min(yellow_min), .cfg_yellow_dom(yellow_dom), .cfg_green_min(green_min),
    .cfg_green_dom(green_dom), .cfg_white_min(white_min), .cfg_white_spread(white_spread),
    .out_colours(colour_val), .out_plate(colour_plate), .out_x(colour_x), .out_y(colour_y),
    .out_inside(colour_inside), .out_first()
);

pl_edges #(.MAX_WIDTH(MAX_WIDTH), .AW(AW)) edges_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .in_grey(edges_in), .in_x(in_x),
    .in_inside(in_inside), .in_first(in_first), .out_edge(edges_val), .out_x(edges_x), .out_y(edges_y),
    .out_inside(edges_inside), .out_first()
);

pl_binarise bin_inst (
    .clk(clk), .rst(rst), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_thr_adaptive(thr_adaptive), .cfg_thr_fixed(thr_fixed), .cfg_thr_min(thr_min), .cfg_thr_max(thr_max),
    .cfg_thr_gain(thr_gain), .cfg_thr_shift(thr_shift), .in_edge(bin_in), .in_x(in_x), .in_y(in_y),
    .in_inside(in_inside), .in_first(in_first), .out_bin(bin_val), .out_x(bin_x), .out_y(bin_y),
    .out_inside(bin_inside), .out_first(), .thr(bin_thr), .thr_adaptive(bin_thr_adaptive),
    .mean_edge(bin_mean_edge), .mean_valid(bin_mean_valid), .commit(commit), .st_load(st_load),
    .st_has_prev(st_has_prev), .st_prev_mean(st_prev_mean), .has_prev(bin_has_prev), .prev_mean(bin_prev_mean)
);

pl_morph #(.MAX_WIDTH(MAX_WIDTH), .AW(AW)) morph_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .cfg_close_gap(close_gap),
    .cfg_open_h(open_h), .cfg_open_w(open_w), .in_bin(morph_in), .in_x(in_x), .in_inside(in_inside),
    .in_first(in_first), .closed_bit(closed_val), .closed_x(closed_x), .closed_y(closed_y),
    .closed_inside(closed_inside), .closed_first(), .opened_bit(opened_val), .opened_x(opened_x),
    .opened_y(opened_y), .opened_inside(opened_inside), .opened_first()
);

pl_dilate_rect #(.MAX_WIDTH(MAX_WIDTH), .AW(AW)) gate_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_rows({colour_dil, 1'b1}), .cfg_cols({colour_dil, 1'b1}), .cfg_ar(colour_dil), .cfg_ac({1'b0, colour_dil}),
    .in_bit(gate_in), .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_first(in_first),
    .out_bit(gate_val), .out_x(gate_x), .out_y(gate_y), .out_inside(gate_inside), .out_first()
);

pl_candidate #(.RAW(RAW)) cand_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .thr(thr), .cfg_colour_gate(colour_gate),
    .cfg_colour_enable(colour_enable), .cfg_roi_x0(roi_x0), .cfg_roi_x1(roi_x1), .cfg_roi_y0(roi_y0),
    .cfg_roi_y1(roi_y1), .col_bits(cand_col), .col_first(in_first), .edge_val(cand_edge),
    .edge_first(cand_edge_first), .open_bit(cand_open), .open_first(cand_open_first), .gate_bit(cand_gate),
    .gate_first(cand_gate_first), .out_cand(cand_val), .out_edge(cand_out_edge), .out_ebin(cand_out_ebin),
    .out_trans(cand_out_trans), .out_colours(cand_out_colours), .out_plate(cand_out_plate), .out_x(cand_x),
    .out_y(cand_y), .out_inside(cand_inside), .out_first(), .out_last(cand_last)
);

pl_components #(.AW(AW), .LABELS(LABELS), .LBW(LBW), .FAW(FAW)) comp_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .in_cand(comp_cand), .in_edge(comp_edge),
    .in_ebin(comp_ebin), .in_trans(comp_trans), .in_colours(comp_colours), .in_plate(comp_plate),
    .in_x(in_x), .in_y(in_y), .in_inside(in_inside), .in_last(comp_last), .in_ready(comp_ready), .in_ready_next(),
    .frame_number(frame_number), .thr(thr), .thr_adaptive(hdr_thr_adaptive), .mean_edge(mean_edge),
    .mean_valid(1'b1), .cfg_colour_gate(colour_gate), .cfg_min_w(min_w), .cfg_max_w(max_w),
    .cfg_min_h(min_h), .cfg_max_h(max_h), .cfg_min_area(min_area), .cfg_record_limit(record_limit),
    .cfg_min_aspect(min_aspect), .blk_valid(comp_blk_valid), .blk_ready(comp_blk_ready),
    .blk_data(comp_blk_data), .blk_len(comp_blk_len), .blk_trailer(comp_blk_trailer), .busy(),
    .done(comp_done), .hdr_flags(), .hdr_records(), .hdr_top_runs(), .overflow_labels()
);

pl_records records_inst (
    .clk(clk), .rst(rst), .blk_valid(rec_blk_valid), .blk_ready(rec_blk_ready), .blk_data(rec_blk_data),
    .blk_len(rec_blk_len), .blk_trailer(rec_blk_trailer), .m_axis_tdata(rec_tdata), .m_axis_tvalid(rec_tvalid),
    .m_axis_tready(rec_tready), .m_axis_tlast(rec_tlast), .msg_done(rec_msg_done)
);

endmodule

`resetall

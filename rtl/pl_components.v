// pl_components: stages 5 and 6, 8-connected components of the candidate mask with their features, the
// label-table and record limits, and the end-of-frame emission in golden's order
// (docs/locate-stages.md sections 5-6, docs/record-layout.md).
//
// Front end (one pixel per ce step): horizontal runs of the candidate mask, each with its feature sums, go
// into a FIFO of RUN_FIFO_DEPTH run records. The top stops the pixel stream (ce) while the FIFO is full.
// Labeller (free running, a few clocks per run and per touching run of the row above): run-based one-pass
// labelling with union-find. The runs of the row above are kept in a run list (a, b, label). A run touching
// no run above is a top run and gets the next label (0, 1, ... in raster order); when the table is full it
// gets the POISON pseudo-label. A run touching several sets merges them into the smallest root (labels are
// numbered in raster order of top runs, so a set's root is its first top run), adding the accumulators;
// touching a poisoned run poisons the root. At the end of the frame the label table is scanned twice in
// label order: once to count (component_count, passed_count), once to emit the first record_limit passing
// non-poisoned roots. Header and records go to pl_records as little-endian byte vectors.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_components #(
    parameter XW = 13,              // bits of x and width
    parameter YW = 16,              // bits of y
    parameter AW = 12,              // run-list index bits: 2^AW >= MAX_WIDTH / 2 + 1
    parameter LABELS = 1024,        // label-table size (LABELS_MAX)
    parameter LBW = 11,             // label bits, 2^LBW > LABELS (POISON = LABELS)
    parameter FAW = 6               // run FIFO address bits (RUN_FIFO_DEPTH = 2^FAW)
) (
    input  wire          clk,
    input  wire          clr,        // frame start: empties the FIFO and the tables
    input  wire          ce,
    input  wire [XW-1:0] width,
    input  wire [XW-1:0] height,
    // aligned candidate stream
    input  wire          in_cand,
    input  wire [7:0]    in_edge,
    input  wire          in_ebin,
    input  wire          in_trans,
    input  wire [3:0]    in_colours,
    input  wire          in_plate,
    input  wire [XW-1:0] in_x,
    input  wire [YW-1:0] in_y,
    input  wire          in_inside,
    input  wire          in_last,
    output wire          in_ready,   // a run record can be pushed in this ce step
    output wire          in_ready_next,  // in_ready of the next clock (for a registered ce)
    // frame values for the header
    input  wire [31:0]   frame_number,
    input  wire [7:0]    thr,
    input  wire          thr_adaptive,
    input  wire [7:0]    mean_edge,
    input  wire          mean_valid,
    input  wire          cfg_colour_gate,
    input  wire [12:0]   cfg_min_w,
    input  wire [12:0]   cfg_max_w,
    input  wire [12:0]   cfg_min_h,
    input  wire [12:0]   cfg_max_h,
    input  wire [23:0]   cfg_min_area,
    input  wire [7:0]    cfg_record_limit,
    input  wire [7:0]    cfg_min_aspect,
    // blocks to the packer
    output reg           blk_valid = 1'b0,
    input  wire          blk_ready,
    output reg  [575:0]  blk_data = 576'd0,
    output reg  [6:0]    blk_len = 7'd0,
    output reg           blk_trailer = 1'b0,
    // status
    output reg           busy = 1'b0,      // a frame is being labelled or emitted
    output reg           done = 1'b0,      // pulse: the frame's last block went to the packer
    output reg  [7:0]    hdr_flags = 8'd0,
    output reg  [7:0]    hdr_records = 8'd0,
    output reg  [31:0]   hdr_top_runs = 32'd0,
    output wire          overflow_labels
);

`include "pl_params.vh"

localparam [LBW-1:0] POISON = LABELS;

// ---------------------------------------------------------------- run record layout
localparam R_Y = 0, R_A = 12, R_B = 24, R_LEN = 36, R_ECNT = 49, R_ESUM = 62, R_TRANS = 83, R_BLUE = 96,
           R_YEL = 109, R_GRN = 122, R_WHT = 135, R_PLATE = 148, R_SX = 161, R_SY = 186, R_EOF = 211,
           R_RUN = 212, RRW = 213;
// ---------------------------------------------------------------- accumulator layout
localparam A_X0 = 0, A_Y0 = 12, A_X1 = 24, A_Y1 = 36, A_FX = 48, A_TOP = 60, A_AREA = 71, A_RUNS = 103,
           A_ECNT = 135, A_ESUM = 167, A_TRANS = 199, A_BLUE = 231, A_YEL = 263, A_GRN = 295, A_WHT = 327,
           A_COL = 359, A_SX = 391, A_SY = 431, A_POI = 471, ACW = 472;

// ================================================================= front end: runs
reg        run_on = 1'b0;
reg [11:0] ra_reg = 12'd0;
reg [12:0] rlen = 0, recnt = 0, rtrans = 0, rblue = 0, ryel = 0, rgrn = 0, rwht = 0, rplate = 0;
reg [20:0] resum = 0;
reg [24:0] rsx = 0, rsy = 0;

wire pix = in_inside && in_cand;
wire cont = pix && run_on && (in_x != 0);
wire [12:0] n_len   = (cont ? rlen : 13'd0) + 1'b1;
wire [12:0] n_ecnt  = (cont ? recnt : 13'd0) + in_ebin;
wire [20:0] n_esum  = (cont ? resum : 21'd0) + in_edge;
wire [12:0] n_trans = (cont ? rtrans : 13'd0) + in_trans;
wire [12:0] n_blue  = (cont ? rblue : 13'd0) + in_colours[0];
wire [12:0] n_yel   = (cont ? ryel : 13'd0) + in_colours[1];
wire [12:0] n_grn   = (cont ? rgrn : 13'd0) + in_colours[2];
wire [12:0] n_wht   = (cont ? rwht : 13'd0) + in_colours[3];
wire [12:0] n_plate = (cont ? rplate : 13'd0) + in_plate;
wire [24:0] n_sx    = (cont ? rsx : 25'd0) + in_x;
wire [24:0] n_sy    = (cont ? rsy : 25'd0) + in_y[11:0];
wire [11:0] n_a     = cont ? ra_reg : in_x[11:0];
// width - 1 registered (set before the frame's clear, used from its first pixel on)
reg [XW-1:0] wm1 = 0;
always @(posedge clk) wm1 <= width - 1'b1;
wire row_end = (in_x == wm1);

reg  [RRW-1:0] push_rec;
reg            push;
always @(*) begin
    push = 1'b0;
    push_rec = {RRW{1'b0}};
    push_rec[R_Y +: 12] = in_y[11:0];
    if (in_inside && pix && row_end) begin
        push = 1'b1;
        push_rec[R_A +: 12] = n_a;
        push_rec[R_B +: 12] = in_x[11:0];
        push_rec[R_LEN +: 13] = n_len;  push_rec[R_ECNT +: 13] = n_ecnt; push_rec[R_ESUM +: 21] = n_esum;
        push_rec[R_TRANS +: 13] = n_trans; push_rec[R_BLUE +: 13] = n_blue; push_rec[R_YEL +: 13] = n_yel;
        push_rec[R_GRN +: 13] = n_grn; push_rec[R_WHT +: 13] = n_wht; push_rec[R_PLATE +: 13] = n_plate;
        push_rec[R_SX +: 25] = n_sx; push_rec[R_SY +: 25] = n_sy;
        push_rec[R_RUN] = 1'b1;
    end else if (in_inside && !pix && run_on) begin
        push = 1'b1;
        push_rec[R_A +: 12] = ra_reg;
        push_rec[R_B +: 12] = in_x[11:0] - 1'b1;
        push_rec[R_LEN +: 13] = rlen;  push_rec[R_ECNT +: 13] = recnt; push_rec[R_ESUM +: 21] = resum;
        push_rec[R_TRANS +: 13] = rtrans; push_rec[R_BLUE +: 13] = rblue; push_rec[R_YEL +: 13] = ryel;
        push_rec[R_GRN +: 13] = rgrn; push_rec[R_WHT +: 13] = rwht; push_rec[R_PLATE +: 13] = rplate;
        push_rec[R_SX +: 25] = rsx; push_rec[R_SY +: 25] = rsy;
        push_rec[R_RUN] = 1'b1;
    end
    if (in_last) begin
        push = 1'b1;
        push_rec[R_EOF] = 1'b1;
    end
end

always @(posedge clk) begin
    if (clr) begin
        run_on <= 1'b0;
    end else if (ce && in_inside) begin
        if (pix && !row_end) begin
            run_on <= 1'b1;
            ra_reg <= n_a;
            rlen <= n_len; recnt <= n_ecnt; resum <= n_esum; rtrans <= n_trans; rblue <= n_blue;
            ryel <= n_yel; rgrn <= n_grn; rwht <= n_wht; rplate <= n_plate; rsx <= n_sx; rsy <= n_sy;
        end else begin
            run_on <= 1'b0;
        end
    end
end

// ---------------------------------------------------------------- run FIFO
(* ram_style = "distributed" *) reg [RRW-1:0] fifo_mem [0:(1<<FAW)-1];
reg [FAW-1:0] fifo_wp = 0, fifo_rp = 0;
// the fill level is a register of its own, so that the next clock's room (in_ready_next) is a few gates
// after this step's push and pop (the top registers its clock enable from it) instead of two carry chains
reg [FAW:0]   fifo_count = 0;
wire          fifo_empty = (fifo_count == 0);
wire          fifo_pop;
wire          fifo_push = ce && push;
assign in_ready = !fifo_count[FAW];
// fill level after this clock <= 2^FAW - 1 (the clear empties the FIFO)
localparam [FAW:0] F_FULL = 1 << FAW;
wire up = fifo_push && !fifo_pop, down = fifo_pop && !fifo_push;
assign in_ready_next = clr || (fifo_count < F_FULL - 1'b1) || ((fifo_count == F_FULL - 1'b1) && !up)
                     || ((fifo_count == F_FULL) && down);

reg [RRW-1:0] R = {RRW{1'b0}};

always @(posedge clk) begin
    if (clr) begin
        fifo_wp <= 0;
        fifo_count <= 0;
    end else begin
        if (fifo_push) begin
            fifo_mem[fifo_wp] <= push_rec;
            fifo_wp <= fifo_wp + 1'b1;
        end
        if (up) fifo_count <= fifo_count + 1'b1;
        else if (down) fifo_count <= fifo_count - 1'b1;
    end
end

// ================================================================= labeller
reg [24+LBW-1:0] runs_mem [0:(1<<(AW+1))-1];   // {label, b, a} per run, two banks (rows y-1, y)
reg [LBW-1:0] parent_mem [0:LABELS-1];
reg [ACW-1:0] acc_mem [0:LABELS-1];

localparam S_IDLE = 5'd0, S_ROW = 5'd1, S_SCAN = 5'd2, S_SCAN2 = 5'd3, S_FIND = 5'd4, S_FIND2 = 5'd5,
           S_JOIN = 5'd6, S_M1 = 5'd7, S_M2 = 5'd8, S_ASSIGN = 5'd9, S_ADD = 5'd10, S_WRITE = 5'd11,
           S_C1 = 5'd12, S_C2 = 5'd13, S_HDR = 5'd14, S_HDRW = 5'd15, S_E1 = 5'd16, S_E2 = 5'd17,
           S_E3 = 5'd18, S_TRL = 5'd19, S_END = 5'd20, S_CW1 = 5'd21, S_CW2 = 5'd22, S_EW1 = 5'd23,
           S_EW2 = 5'd24, S_SCANW = 5'd25, S_M3 = 5'd26, S_ADD2 = 5'd27;
reg [4:0] state = S_IDLE;

reg        bank = 1'b0;
reg [11:0] cur_y = 12'd0;
reg        cur_y_ok = 1'b0;
reg [AW:0] cur_n = 0, prev_n = 0, pp = 0, k = 0;
reg [LBW-1:0] cur = 0, fl = 0, lab = 0, next_label = 0, mlo = 0, mhi = 0, par_q = 0, l = 0;
reg        cur_none = 1'b1, poison_flag = 1'b0;
reg [31:0] top_runs = 32'd0;
reg [24+LBW-1:0] runs_q = 0;
reg [ACW-1:0] acc_q = {ACW{1'b0}}, tmp = {ACW{1'b0}};
reg [15:0] comp_count = 16'd0, passed_count = 16'd0;
reg [7:0]  rec_count = 8'd0, emitted = 8'd0;

wire [11:0] r_y = R[R_Y +: 12];
wire [11:0] r_a = R[R_A +: 12];
wire [11:0] r_b = R[R_B +: 12];
wire [11:0] p_a = runs_q[0 +: 12];
wire [11:0] p_b = runs_q[12 +: 12];
wire [LBW-1:0] p_l = runs_q[24 +: LBW];
// the run above against the current run, registered (S_SCANW): a block-RAM output (runs_q) is slow, so it
// only goes through the compares in one clock and the scan's decision starts at flip-flops in the next
// against r_a - 1 and r_b + 1, registered when R is loaded (S_ROW, before any scan), so that the compare is
// one carry chain: p_b + 1 < r_a <=> r_a >= 1 and p_b < r_a - 1
reg sc_left = 1'b0, sc_right = 1'b0, sc_poison = 1'b0;
reg [LBW-1:0] sc_l = 0;
reg [12:0] ra_m1 = 13'd0, rb_p1 = 13'd0;
reg ra_nz = 1'b0;
always @(posedge clk) begin
    ra_m1     <= {1'b0, r_a} - 1'b1;
    ra_nz     <= (r_a != 12'd0);
    rb_p1     <= {1'b0, r_b} + 1'b1;
    sc_left   <= ra_nz && ({1'b0, p_b} < ra_m1);
    sc_right  <= ({1'b0, p_a} > rb_p1);
    sc_poison <= (p_l == POISON);
    sc_l      <= p_l;
end

assign overflow_labels = (top_runs > LABELS);

function [11:0] min12(input [11:0] a, input [11:0] b);
    min12 = (a < b) ? a : b;
endfunction
function [11:0] max12(input [11:0] a, input [11:0] b);
    max12 = (a > b) ? a : b;
endfunction

// accumulator of a new label from its first (top) run (the record without its EOF and RUN flags)
function [ACW-1:0] acc_init(input [R_EOF-1:0] r);
    begin
        acc_init = {ACW{1'b0}};
        acc_init[A_X0 +: 12] = r[R_A +: 12];
        acc_init[A_Y0 +: 12] = r[R_Y +: 12];
        acc_init[A_X1 +: 12] = r[R_B +: 12];
        acc_init[A_Y1 +: 12] = r[R_Y +: 12];
        acc_init[A_FX +: 12] = r[R_A +: 12];
        acc_init[A_TOP +: 11] = 11'd1;
        acc_init[A_AREA +: 32] = r[R_LEN +: 13];
        acc_init[A_RUNS +: 32] = 32'd1;
        acc_init[A_ECNT +: 32] = r[R_ECNT +: 13];
        acc_init[A_ESUM +: 32] = r[R_ESUM +: 21];
        acc_init[A_TRANS +: 32] = r[R_TRANS +: 13];
        acc_init[A_BLUE +: 32] = r[R_BLUE +: 13];
        acc_init[A_YEL +: 32] = r[R_YEL +: 13];
        acc_init[A_GRN +: 32] = r[R_GRN +: 13];
        acc_init[A_WHT +: 32] = r[R_WHT +: 13];
        acc_init[A_COL +: 32] = r[R_PLATE +: 13];
        acc_init[A_SX +: 40] = r[R_SX +: 25];
        acc_init[A_SY +: 40] = r[R_SY +: 25];
    end
endfunction

// a = surviving root (the smaller label), b = merged into it (a's first pixel comes first)
function [ACW-1:0] acc_merge(input [ACW-1:0] a, input [ACW-1:0] b);
    begin
        acc_merge = a;
        acc_merge[A_X0 +: 12] = min12(a[A_X0 +: 12], b[A_X0 +: 12]);
        acc_merge[A_X1 +: 12] = max12(a[A_X1 +: 12], b[A_X1 +: 12]);
        acc_merge[A_Y1 +: 12] = max12(a[A_Y1 +: 12], b[A_Y1 +: 12]);
        acc_merge[A_TOP +: 11] = a[A_TOP +: 11] + b[A_TOP +: 11];
        acc_merge[A_AREA +: 32] = a[A_AREA +: 32] + b[A_AREA +: 32];
        acc_merge[A_RUNS +: 32] = a[A_RUNS +: 32] + b[A_RUNS +: 32];
        acc_merge[A_ECNT +: 32] = a[A_ECNT +: 32] + b[A_ECNT +: 32];
        acc_merge[A_ESUM +: 32] = a[A_ESUM +: 32] + b[A_ESUM +: 32];
        acc_merge[A_TRANS +: 32] = a[A_TRANS +: 32] + b[A_TRANS +: 32];
        acc_merge[A_BLUE +: 32] = a[A_BLUE +: 32] + b[A_BLUE +: 32];
        acc_merge[A_YEL +: 32] = a[A_YEL +: 32] + b[A_YEL +: 32];
        acc_merge[A_GRN +: 32] = a[A_GRN +: 32] + b[A_GRN +: 32];
        acc_merge[A_WHT +: 32] = a[A_WHT +: 32] + b[A_WHT +: 32];
        acc_merge[A_COL +: 32] = a[A_COL +: 32] + b[A_COL +: 32];
        acc_merge[A_SX +: 40] = a[A_SX +: 40] + b[A_SX +: 40];
        acc_merge[A_SY +: 40] = a[A_SY +: 40] + b[A_SY +: 40];
        acc_merge[A_POI] = a[A_POI] | b[A_POI];
    end
endfunction

wire [ACW-1:0] run_acc = acc_init(R[R_EOF-1:0]);
// the same run added to an existing label: not a top run
wire [ACW-1:0] run_add = {poison_flag, run_acc[ACW-2:A_TOP+11], 11'd0, run_acc[A_TOP-1:0]};
// one merge for both uses (a merge of two labels, a run added to its label), registered before it is
// written back: acc_q is a block-RAM output, which leaves no time for the adders and the write in one clock
wire [ACW-1:0] merged = acc_merge(acc_q, (state == S_M2) ? tmp : run_add);
reg  [ACW-1:0] mres = {ACW{1'b0}};

// does the accumulator pass the size filters
wire [12:0] f_w = acc_q[A_X1 +: 12] - acc_q[A_X0 +: 12] + 1'b1;
wire [12:0] f_h = acc_q[A_Y1 +: 12] - acc_q[A_Y0 +: 12] + 1'b1;
// the size filter in two registered steps (block RAM output -> widths -> products and compares)
reg [12:0] fq_w = 13'd0, fq_h = 13'd0;
reg fq_area = 1'b0, fq_root = 1'b0, f_pass = 1'b0, f_root = 1'b0;
wire [20:0] fq_asp = cfg_min_aspect * fq_h;
always @(posedge clk) begin
    fq_w <= f_w;
    fq_h <= f_h;
    fq_area <= (acc_q[A_AREA +: 32] >= {8'd0, cfg_min_area});
    fq_root <= (par_q == l) && !acc_q[A_POI];
    f_pass <= fq_area && (cfg_min_w <= fq_w) && (fq_w <= cfg_max_w) && (cfg_min_h <= fq_h) && (fq_h <= cfg_max_h)
           && ({4'd0, fq_w, 4'd0} >= fq_asp);
    f_root <= fq_root;
end

// header and record byte vectors (little-endian, byte 0 in bits 7:0)
wire [15:0] flags = ((passed_count > {8'd0, rec_count}) ? PL_FLAG_RECORD_OVERFLOW[15:0] : 16'd0)
                  | (overflow_labels ? PL_FLAG_LABEL_OVERFLOW[15:0] : 16'd0)
                  | (thr_adaptive ? PL_FLAG_THR_ADAPTIVE[15:0] : 16'd0)
                  | (cfg_colour_gate ? PL_FLAG_COLOUR_GATE[15:0] : 16'd0);
reg [575:0] hdr_vec;
always @(*) begin
    hdr_vec = 576'd0;
    hdr_vec[8*PL_HDR_MAGIC_OFFSET +: 32] = PL_STREAM_MAGIC;
    hdr_vec[8*PL_HDR_VERSION_OFFSET +: 16] = PL_STREAM_VERSION[15:0];
    hdr_vec[8*PL_HDR_HEADER_BYTES_OFFSET +: 16] = PL_HDR_BYTES[15:0];
    hdr_vec[8*PL_HDR_RECORD_BYTES_OFFSET +: 16] = PL_REC_BYTES[15:0];
    hdr_vec[8*PL_HDR_FLAGS_OFFSET +: 16] = flags;
    hdr_vec[8*PL_HDR_FRAME_NUMBER_OFFSET +: 32] = frame_number;
    hdr_vec[8*PL_HDR_WIDTH_OFFSET +: 16] = width;
    hdr_vec[8*PL_HDR_HEIGHT_OFFSET +: 16] = height;
    hdr_vec[8*PL_HDR_RECORD_COUNT_OFFSET +: 16] = rec_count;
    hdr_vec[8*PL_HDR_PASSED_COUNT_OFFSET +: 16] = passed_count;
    hdr_vec[8*PL_HDR_COMPONENT_COUNT_OFFSET +: 16] = comp_count;
    hdr_vec[8*PL_HDR_THRESHOLD_OFFSET +: 8] = thr;
    hdr_vec[8*PL_HDR_MEAN_EDGE_OFFSET +: 8] = mean_edge;
    hdr_vec[8*PL_HDR_TOP_RUNS_OFFSET +: 32] = top_runs;
end
reg [575:0] rec_vec;
always @(*) begin
    rec_vec = 576'd0;
    rec_vec[8*PL_REC_X0_OFFSET +: 16] = acc_q[A_X0 +: 12];
    rec_vec[8*PL_REC_Y0_OFFSET +: 16] = acc_q[A_Y0 +: 12];
    rec_vec[8*PL_REC_X1_OFFSET +: 16] = acc_q[A_X1 +: 12];
    rec_vec[8*PL_REC_Y1_OFFSET +: 16] = acc_q[A_Y1 +: 12];
    rec_vec[8*PL_REC_FIRST_X_OFFSET +: 16] = acc_q[A_FX +: 12];
    rec_vec[8*PL_REC_TOP_RUN_COUNT_OFFSET +: 16] = acc_q[A_TOP +: 11];
    rec_vec[8*PL_REC_AREA_OFFSET +: 32] = acc_q[A_AREA +: 32];
    rec_vec[8*PL_REC_RUN_COUNT_OFFSET +: 32] = acc_q[A_RUNS +: 32];
    rec_vec[8*PL_REC_EDGE_COUNT_OFFSET +: 32] = acc_q[A_ECNT +: 32];
    rec_vec[8*PL_REC_EDGE_SUM_OFFSET +: 32] = acc_q[A_ESUM +: 32];
    rec_vec[8*PL_REC_TRANSITIONS_OFFSET +: 32] = acc_q[A_TRANS +: 32];
    rec_vec[8*PL_REC_BLUE_COUNT_OFFSET +: 32] = acc_q[A_BLUE +: 32];
    rec_vec[8*PL_REC_YELLOW_COUNT_OFFSET +: 32] = acc_q[A_YEL +: 32];
    rec_vec[8*PL_REC_GREEN_COUNT_OFFSET +: 32] = acc_q[A_GRN +: 32];
    rec_vec[8*PL_REC_WHITE_COUNT_OFFSET +: 32] = acc_q[A_WHT +: 32];
    rec_vec[8*PL_REC_COLOUR_COUNT_OFFSET +: 32] = acc_q[A_COL +: 32];
    rec_vec[8*PL_REC_SUM_X_OFFSET +: 64] = acc_q[A_SX +: 40];
    rec_vec[8*PL_REC_SUM_Y_OFFSET +: 64] = acc_q[A_SY +: 40];
end

wire new_row = !cur_y_ok || (r_y != cur_y);
assign fifo_pop = (state == S_IDLE) && !fifo_empty && !clr;

// one registered read port each for the label tables (block RAM): address and enable by state
reg [LBW-1:0] par_ra, acc_ra;
reg par_re, acc_re;
always @(*) begin
    par_ra = l;
    par_re = 1'b0;
    acc_ra = l;
    acc_re = 1'b0;
    case (state)
        S_FIND: begin
            par_ra = fl;
            par_re = 1'b1;
        end
        S_JOIN: begin
            acc_ra = (fl < cur) ? cur : fl;
            acc_re = !cur_none && (fl != cur);
        end
        S_M1: begin
            acc_ra = mlo;
            acc_re = 1'b1;
        end
        S_ASSIGN: begin
            acc_ra = cur;
            acc_re = !cur_none;
        end
        S_C1: begin
            par_re = (l != next_label);
            acc_re = (l != next_label);
        end
        S_E1: begin
            par_re = !(l == next_label || emitted == rec_count);
            acc_re = !(l == next_label || emitted == rec_count);
        end
        default: ;
    endcase
end
always @(posedge clk) begin
    if (par_re) par_q <= parent_mem[par_ra];
    if (acc_re) acc_q <= acc_mem[acc_ra];
end

always @(posedge clk) begin
    done <= 1'b0;
    case (state)
        S_IDLE: begin
            if (!fifo_empty) begin
                R <= fifo_mem[fifo_rp];
                fifo_rp <= fifo_rp + 1'b1;
                busy <= 1'b1;
                state <= S_ROW;
            end
        end
        S_ROW: begin
            cur_none <= 1'b1;
            poison_flag <= 1'b0;
            if (!R[R_RUN]) begin
                l <= 0;
                state <= S_C1;
            end else begin
                if (new_row) begin
                    bank   <= ~bank;
                    prev_n <= (cur_y_ok && r_y == cur_y + 1'b1) ? cur_n : {(AW+1){1'b0}};
                    cur_n  <= 0;
                    pp     <= 0;
                    k      <= 0;
                    cur_y  <= r_y;
                    cur_y_ok <= 1'b1;
                end else begin
                    k <= pp;
                end
                state <= S_SCAN;
            end
        end
        S_SCAN: begin
            if (k < prev_n) begin
                runs_q <= runs_mem[{~bank, k[AW-1:0]}];
                state <= S_SCANW;
            end else begin
                state <= S_ASSIGN;
            end
        end
        S_SCANW: state <= S_SCAN2;
        S_SCAN2: begin
            if (sc_left) begin
                pp <= k + 1'b1;
                k  <= k + 1'b1;
                state <= S_SCAN;
            end else if (sc_right) begin
                state <= S_ASSIGN;
            end else if (sc_poison) begin
                poison_flag <= 1'b1;
                k <= k + 1'b1;
                state <= S_SCAN;
            end else begin
                fl <= sc_l;
                state <= S_FIND;
            end
        end
        S_FIND: begin
            state <= S_FIND2;
        end
        S_FIND2: begin
            if (par_q == fl) begin
                state <= S_JOIN;
            end else begin
                fl <= par_q;
                state <= S_FIND;
            end
        end
        S_JOIN: begin
            if (cur_none) begin
                cur <= fl;
                cur_none <= 1'b0;
                k <= k + 1'b1;
                state <= S_SCAN;
            end else if (fl == cur) begin
                k <= k + 1'b1;
                state <= S_SCAN;
            end else begin
                mlo <= (fl < cur) ? fl : cur;
                mhi <= (fl < cur) ? cur : fl;
                state <= S_M1;
            end
        end
        S_M1: begin
            tmp <= acc_q;
            state <= S_M2;
        end
        S_M2: begin
            mres <= merged;
            state <= S_M3;
        end
        S_M3: begin
            acc_mem[mlo] <= mres;
            parent_mem[mhi] <= mlo;
            cur <= mlo;
            k <= k + 1'b1;
            state <= S_SCAN;
        end
        S_ASSIGN: begin
            if (cur_none) begin
                if (poison_flag) begin
                    lab <= POISON;
                end else begin
                    top_runs <= top_runs + 1'b1;
                    if (next_label < LABELS) begin
                        acc_mem[next_label] <= run_acc;
                        parent_mem[next_label] <= next_label;
                        lab <= next_label;
                        next_label <= next_label + 1'b1;
                    end else begin
                        lab <= POISON;
                    end
                end
                state <= S_WRITE;
            end else begin
                state <= S_ADD;
            end
        end
        S_ADD: begin
            mres <= merged;
            state <= S_ADD2;
        end
        S_ADD2: begin
            acc_mem[cur] <= mres;
            lab <= cur;
            state <= S_WRITE;
        end
        S_WRITE: begin
            runs_mem[{bank, cur_n[AW-1:0]}] <= {lab, r_b, r_a};
            cur_n <= cur_n + 1'b1;
            if (R[R_EOF]) begin
                l <= 0;
                state <= S_C1;
            end else begin
                state <= S_IDLE;
            end
        end
        // ---------------------------------------------------- end of frame: count
        S_C1: begin
            if (l == next_label) begin
                state <= S_HDR;
            end else begin
                state <= S_CW1;
            end
        end
        S_CW1: state <= S_CW2;
        S_CW2: state <= S_C2;
        S_C2: begin
            if (f_root) begin
                comp_count <= comp_count + 1'b1;
                if (f_pass) passed_count <= passed_count + 1'b1;
            end
            l <= l + 1'b1;
            state <= S_C1;
        end
        S_HDR: begin
            rec_count <= (passed_count > {8'd0, cfg_record_limit}) ? cfg_record_limit : passed_count[7:0];
            if (mean_valid) state <= S_HDRW;
        end
        S_HDRW: begin
            if (!blk_valid) begin
                blk_valid <= 1'b1;
                blk_data <= hdr_vec;
                blk_len <= PL_HDR_BYTES[6:0];
                blk_trailer <= 1'b0;
                hdr_flags <= flags[7:0];
                hdr_records <= rec_count;
                hdr_top_runs <= top_runs;
            end else if (blk_ready) begin
                blk_valid <= 1'b0;
                l <= 0;
                state <= S_E1;
            end
        end
        // ---------------------------------------------------- emit
        S_E1: begin
            if (l == next_label || emitted == rec_count) begin
                state <= S_TRL;
            end else begin
                state <= S_EW1;
            end
        end
        S_EW1: state <= S_EW2;
        S_EW2: state <= S_E2;
        S_E2: begin
            if (f_root && f_pass) begin
                blk_valid <= 1'b1;
                blk_data <= rec_vec;
                blk_len <= PL_REC_BYTES[6:0];
                blk_trailer <= 1'b0;
                state <= S_E3;
            end else begin
                l <= l + 1'b1;
                state <= S_E1;
            end
        end
        S_E3: begin
            if (blk_ready) begin
                blk_valid <= 1'b0;
                emitted <= emitted + 1'b1;
                l <= l + 1'b1;
                state <= S_E1;
            end
        end
        S_TRL: begin
            if (!blk_valid) begin
                blk_valid <= 1'b1;
                blk_trailer <= 1'b1;
                blk_len <= PL_TRL_BYTES[6:0];
            end else if (blk_ready) begin
                blk_valid <= 1'b0;
                blk_trailer <= 1'b0;
                done <= 1'b1;
                state <= S_END;
            end
        end
        default: begin  // S_END: wait for the next frame's clear
            busy <= 1'b0;
        end
    endcase
    if (clr) begin
        state <= S_IDLE;
        fifo_rp <= 0;
        busy <= 1'b0;
        blk_valid <= 1'b0;
        blk_trailer <= 1'b0;
        cur_y_ok <= 1'b0;
        cur_n <= 0;
        prev_n <= 0;
        next_label <= 0;
        top_runs <= 32'd0;
        comp_count <= 16'd0;
        passed_count <= 16'd0;
        emitted <= 8'd0;
    end
end

endmodule

`resetall

// pl_top: the FPGA plate locator (docs/locate-stages.md): RGB888 video in, one message of candidate records
// per frame out (docs/record-layout.md), registers on a simple bus (pl_regs; pl_top_axil puts them on
// AXI4-Lite).
//
// Video in: AXI4-Stream, tdata = {B, G, R} (R in bits 7:0), tuser[0] = start of frame, tlast = end of line.
// Records out: AXI4-Stream of bytes (pl_records). One pixel per clock while the run FIFO of pl_components has
// room; after the last pixel of a frame the core flushes its pipeline (7 W + 128 + a few clocks, tready low)
// and emits the message; the next frame is accepted when the message has been sent.
// Malformed input (a line shorter or longer than width, tuser in the middle of a frame, FRAME_SIZE invalid at
// the frame's start) aborts the frame: no message, the state and frame number stay, ERRORS shows the cause
// and counts the abort, and the core waits for the next tuser. Pixels outside a frame are dropped (the
// ERRORS orphan bit).
// Beside the grey stage the frame monitor (pl_frame_monitor) keeps each frame's mean grey and CRC-32 signature,
// or an aborted status, for the registers MONITOR and SIGNATURE.
// The t_* ports are the stage taps (each a stream position and its value, valid in a clock with ce = 1 and
// t_*_inside = 1) for the test benches; leave them open in a product.
`resetall
`timescale 1ns / 1ps
`default_nettype none

module pl_top #(
    parameter MAX_WIDTH = 0,   // widest frame; 0: PL_MAX_WIDTH from the formats table
    parameter MAX_HEIGHT = 0,  // tallest frame; 0: PL_MAX_HEIGHT
    parameter FIFO_AW = 6      // run FIFO of pl_components: 2^FIFO_AW run records
) (
    input  wire         clk,
    input  wire         rst,
    // video in
    input  wire [23:0]  s_axis_tdata,
    input  wire         s_axis_tvalid,
    output wire         s_axis_tready,
    input  wire         s_axis_tlast,
    input  wire         s_axis_tuser,
    // records out (bytes)
    output wire [7:0]   m_axis_tdata,
    output wire         m_axis_tvalid,
    input  wire         m_axis_tready,
    output wire         m_axis_tlast,
    // register bus
    input  wire         bus_valid,
    input  wire         bus_write,
    input  wire [7:0]   bus_addr,
    input  wire [31:0]  bus_wdata,
    output wire [31:0]  bus_rdata,
    output wire         bus_rvalid,
    // locator state preset (tests, and a DSP restoring state): frame number and previous mean edge
    input  wire         st_load,
    input  wire [31:0]  st_frame_number,
    input  wire         st_has_prev,
    input  wire [7:0]   st_prev_mean,
    output wire [31:0]  frame_count,
    output wire         state_has_prev,
    output wire [7:0]   state_prev_mean,
    output wire         frame_busy,
    output wire [7:0]   err_flags,
    output wire [15:0]  err_frames,
    // stage taps
    output wire         t_ce,
    output wire [12:0]  t_x0,   // grey and colour position
    output wire [15:0]  t_y0,
    output wire         t_in0,
    output wire [7:0]   t_grey,
    output wire [3:0]   t_colours,
    output wire         t_plate,
    output wire [12:0]  t_x1,   // edge position
    output wire [15:0]  t_y1,
    output wire         t_in1,
    output wire [7:0]   t_edge,
    output wire [12:0]  t_x2,   // edge_bin position
    output wire [15:0]  t_y2,
    output wire         t_in2,
    output wire         t_ebin,
    output wire [12:0]  t_x3,   // closed position
    output wire [15:0]  t_y3,
    output wire         t_in3,
    output wire         t_closed,
    output wire [12:0]  t_x4,   // opened position
    output wire [15:0]  t_y4,
    output wire         t_in4,
    output wire         t_opened,
    output wire [12:0]  t_x5,   // candidate position
    output wire [15:0]  t_y5,
    output wire         t_in5,
    output wire         t_cand
);

`include "pl_params.vh"

localparam integer MW = (MAX_WIDTH == 0) ? PL_MAX_WIDTH : MAX_WIDTH;
localparam integer MH = (MAX_HEIGHT == 0) ? PL_MAX_HEIGHT : MAX_HEIGHT;
localparam integer XW = 13;
localparam integer YW = 16;
localparam integer AW = ($clog2(MW) < 1) ? 1 : $clog2(MW);
localparam integer RAW = $clog2(7 * MW + 129);
localparam integer CAW = ($clog2(MW / 2 + 1) < 1) ? 1 : $clog2(MW / 2 + 1);  // run-list index bits
localparam integer LABELS = PL_LABELS_MAX;
localparam integer LBW = $clog2(LABELS + 1);

initial begin
    if (MW < 1 || MW > PL_MAX_WIDTH || MH < 1 || MH > PL_MAX_HEIGHT) begin
        $error("Error: MAX_WIDTH/MAX_HEIGHT must be 1..PL_MAX_WIDTH/PL_MAX_HEIGHT (instance %m)");
        $finish;
    end
end

// ---------------------------------------------------------------- registers
localparam integer IMG_WORDS = PL_REG_LIMITS_OFFSET / 4 + 1;
wire [IMG_WORDS*32-1:0] img;
wire [12:0] fs_w, fs_h;  // FRAME_SIZE
reg  [7:0] st_flags_reg = 8'd0, st_thr_reg = 8'd0, st_records_reg = 8'd0;
reg  [31:0] frame_count_reg = 32'd0;
reg  [7:0] err_flags_reg = 8'd0;
reg  [15:0] err_aborts_reg = 16'd0;
wire mon_valid, mon_aborted;  // the frame monitor's latched status (pl_frame_monitor, beside the grey stage)
wire [7:0] mon_luma;
wire [15:0] mon_frames;
wire [31:0] mon_signature;

pl_regs #(.N(IMG_WORDS)) regs_inst (
    .clk(clk), .rst(rst), .bus_valid(bus_valid), .bus_write(bus_write), .bus_addr(bus_addr),
    .bus_wdata(bus_wdata), .bus_rdata(bus_rdata), .bus_rvalid(bus_rvalid), .cfg_image(img),
    .cfg_frame_width(fs_w), .cfg_frame_height(fs_h), .st_flags(st_flags_reg), .st_thr(st_thr_reg),
    .st_records(st_records_reg), .st_frame_count(frame_count_reg), .st_err_flags(err_flags_reg),
    .st_err_aborts(err_aborts_reg), .st_mon_valid(mon_valid), .st_mon_aborted(mon_aborted),
    .st_mon_luma(mon_luma), .st_mon_frames(mon_frames), .st_mon_signature(mon_signature)
);

// the register image sampled at the start of a frame; a field is read at its table position
reg [IMG_WORDS*32-1:0] fimg = {IMG_WORDS*32{1'b0}};
reg [XW-1:0] width = 1, height = 1;
`define PL_FIELD(reg_off, f_lsb, f_width) fimg[8*(reg_off) + (f_lsb) +: (f_width)]
wire [3:0]  cfg_colour_enable = `PL_FIELD(PL_REG_CTRL_OFFSET, PL_COLOUR_ENABLE_LSB, PL_COLOUR_ENABLE_WIDTH);
wire        cfg_colour_gate   = `PL_FIELD(PL_REG_CTRL_OFFSET, PL_COLOUR_GATE_LSB, PL_COLOUR_GATE_WIDTH);
wire        cfg_thr_adaptive  = `PL_FIELD(PL_REG_CTRL_OFFSET, PL_THR_ADAPTIVE_LSB, PL_THR_ADAPTIVE_WIDTH);
wire [7:0]  cfg_blue_min      = `PL_FIELD(PL_REG_COLOUR_BLUE_OFFSET, PL_BLUE_MIN_LSB, PL_BLUE_MIN_WIDTH);
wire [7:0]  cfg_blue_dom      = `PL_FIELD(PL_REG_COLOUR_BLUE_OFFSET, PL_BLUE_DOM_LSB, PL_BLUE_DOM_WIDTH);
wire [7:0]  cfg_yellow_min    = `PL_FIELD(PL_REG_COLOUR_YELLOW_OFFSET, PL_YELLOW_MIN_LSB, PL_YELLOW_MIN_WIDTH);
wire [7:0]  cfg_yellow_dom    = `PL_FIELD(PL_REG_COLOUR_YELLOW_OFFSET, PL_YELLOW_DOM_LSB, PL_YELLOW_DOM_WIDTH);
wire [7:0]  cfg_green_min     = `PL_FIELD(PL_REG_COLOUR_GREEN_OFFSET, PL_GREEN_MIN_LSB, PL_GREEN_MIN_WIDTH);
wire [7:0]  cfg_green_dom     = `PL_FIELD(PL_REG_COLOUR_GREEN_OFFSET, PL_GREEN_DOM_LSB, PL_GREEN_DOM_WIDTH);
wire [7:0]  cfg_white_min     = `PL_FIELD(PL_REG_COLOUR_WHITE_OFFSET, PL_WHITE_MIN_LSB, PL_WHITE_MIN_WIDTH);
wire [7:0]  cfg_white_spread  = `PL_FIELD(PL_REG_COLOUR_WHITE_OFFSET, PL_WHITE_SPREAD_LSB, PL_WHITE_SPREAD_WIDTH);
wire [7:0]  cfg_thr_fixed     = `PL_FIELD(PL_REG_EDGE_THR_OFFSET, PL_THR_FIXED_LSB, PL_THR_FIXED_WIDTH);
wire [7:0]  cfg_thr_min       = `PL_FIELD(PL_REG_EDGE_THR_OFFSET, PL_THR_MIN_LSB, PL_THR_MIN_WIDTH);
wire [7:0]  cfg_thr_max       = `PL_FIELD(PL_REG_EDGE_THR_OFFSET, PL_THR_MAX_LSB, PL_THR_MAX_WIDTH);
wire [7:0]  cfg_thr_gain      = `PL_FIELD(PL_REG_EDGE_ADAPT_OFFSET, PL_THR_GAIN_LSB, PL_THR_GAIN_WIDTH);
wire [3:0]  cfg_thr_shift     = `PL_FIELD(PL_REG_EDGE_ADAPT_OFFSET, PL_THR_SHIFT_LSB, PL_THR_SHIFT_WIDTH);
wire [5:0]  cfg_close_gap     = `PL_FIELD(PL_REG_MORPH_OFFSET, PL_CLOSE_GAP_LSB, PL_CLOSE_GAP_WIDTH);
wire [2:0]  cfg_open_h        = `PL_FIELD(PL_REG_MORPH_OFFSET, PL_OPEN_H_LSB, PL_OPEN_H_WIDTH);
wire [3:0]  cfg_open_w        = `PL_FIELD(PL_REG_MORPH_OFFSET, PL_OPEN_W_LSB, PL_OPEN_W_WIDTH);
wire [2:0]  cfg_colour_dil    = `PL_FIELD(PL_REG_MORPH_OFFSET, PL_COLOUR_DIL_LSB, PL_COLOUR_DIL_WIDTH);
wire [11:0] cfg_roi_x0        = `PL_FIELD(PL_REG_ROI_X_OFFSET, PL_ROI_X0_LSB, PL_ROI_X0_WIDTH);
wire [11:0] cfg_roi_x1        = `PL_FIELD(PL_REG_ROI_X_OFFSET, PL_ROI_X1_LSB, PL_ROI_X1_WIDTH);
wire [11:0] cfg_roi_y0        = `PL_FIELD(PL_REG_ROI_Y_OFFSET, PL_ROI_Y0_LSB, PL_ROI_Y0_WIDTH);
wire [11:0] cfg_roi_y1        = `PL_FIELD(PL_REG_ROI_Y_OFFSET, PL_ROI_Y1_LSB, PL_ROI_Y1_WIDTH);
wire [12:0] cfg_min_w         = `PL_FIELD(PL_REG_SIZE_W_OFFSET, PL_MIN_W_LSB, PL_MIN_W_WIDTH);
wire [12:0] cfg_max_w         = `PL_FIELD(PL_REG_SIZE_W_OFFSET, PL_MAX_W_LSB, PL_MAX_W_WIDTH);
wire [12:0] cfg_min_h         = `PL_FIELD(PL_REG_SIZE_H_OFFSET, PL_MIN_H_LSB, PL_MIN_H_WIDTH);
wire [12:0] cfg_max_h         = `PL_FIELD(PL_REG_SIZE_H_OFFSET, PL_MAX_H_LSB, PL_MAX_H_WIDTH);
wire [23:0] cfg_min_area      = `PL_FIELD(PL_REG_SIZE_AREA_OFFSET, PL_MIN_AREA_LSB, PL_MIN_AREA_WIDTH);
wire [7:0]  cfg_record_limit  = `PL_FIELD(PL_REG_LIMITS_OFFSET, PL_RECORD_LIMIT_LSB, PL_RECORD_LIMIT_WIDTH);
wire [7:0]  cfg_min_aspect    = `PL_FIELD(PL_REG_LIMITS_OFFSET, PL_MIN_ASPECT_LSB, PL_MIN_ASPECT_WIDTH);
`undef PL_FIELD

// MW, MH <= 4096 (checked above), so 13 bits hold them
wire size_ok = (fs_w >= 13'd1) && (fs_w <= MW[12:0]) && (fs_h >= 13'd1) && (fs_h <= MH[12:0]);

// ERRORS bits 7:0 (cause of the last aborted frame, orphan pixels), at their table positions
localparam [7:0] E_LONG   = 8'd1 << PL_ERR_LONG_LINE_LSB;
localparam [7:0] E_SHORT  = 8'd1 << PL_ERR_SHORT_LINE_LSB;
localparam [7:0] E_SOF    = 8'd1 << PL_ERR_SOF_MID_LSB;
localparam [7:0] E_SIZE   = 8'd1 << PL_ERR_FRAME_SIZE_LSB;
localparam [7:0] E_ORPHAN = 8'd1 << PL_ERR_ORPHAN_LSB;

// ---------------------------------------------------------------- frame control
// Two halves. The input side (tstate, px, py) takes the AXI4-Stream beats, checks each against the frame's
// geometry (flags registered with px / py) and writes the good pixels into a two-entry input buffer; its
// tready depends on registers and on tuser only. The pipeline side steps every stage on one clock enable
// ce, itself a register: its next value comes from the next fill level of the input buffer, the next state
// and the run FIFO's next room, so ce reaches its thousands of loads straight from a flip-flop.
localparam T_IDLE = 2'd0, T_RUN = 2'd1, T_FLUSH = 2'd2, T_EMIT = 2'd3;
reg [1:0] tstate = T_IDLE;
reg [XW-1:0] px = 0;
reg [YW-1:0] py = 0;
reg [XW-1:0] wm1 = 0;     // width - 1 and height - 1 of the frame in flight
reg [YW-1:0] hm1 = 0;
reg at_origin = 1'b1;     // px = 0 and py = 0
reg line_end = 1'b0;      // px = width - 1
reg last_row = 1'b0;      // py = height - 1

wire comp_ready_next;
wire cand_last_step;
wire msg_done;
wire sof_mid = (tstate == T_RUN) && s_axis_tvalid && s_axis_tuser && !at_origin;
wire frame_end = line_end && last_row;

// the input buffer: two entries, room registered (a push never needs this clock's pop)
reg [23:0] ib_mem0 = 24'd0, ib_mem1 = 24'd0;
reg ib_wp = 1'b0, ib_rp = 1'b0;
reg [1:0] ib_fill = 2'd0;
reg ib_any = 1'b0;        // ib_fill != 0
reg ib_room = 1'b1;       // ib_fill != 2
reg ce_reg = 1'b0;
wire ce = ce_reg;

// idle: a start of frame waits for T_RUN, unless FRAME_SIZE is invalid (that frame is dropped from its SOF on)
assign s_axis_tready = (tstate == T_IDLE) ? !(s_axis_tuser && size_ok)
                     : (tstate == T_RUN) ? (ib_room && !sof_mid) : 1'b0;
wire accept = (tstate == T_RUN) && s_axis_tvalid && s_axis_tready;
wire bad_line = accept && (s_axis_tlast != line_end);
wire pix_ok = accept && !bad_line;
wire pop = ce && ib_any;
wire clr = rst || (tstate == T_IDLE);
wire commit = msg_done;

// an abort replaces the cause bits (the orphan bit stays) and counts; nothing else clears them but reset
reg [7:0] abort_cause;
always @(*) begin
    abort_cause = 8'd0;
    if (tstate == T_IDLE) abort_cause = E_SIZE;
    else if (sof_mid) abort_cause = E_SOF;
    else if (s_axis_tlast) abort_cause = E_SHORT;
    else abort_cause = E_LONG;
end
wire abort = ((tstate == T_IDLE) && s_axis_tvalid && s_axis_tuser && !size_ok) || sof_mid || bad_line;

reg [1:0] tstate_next;
always @(*) begin
    tstate_next = tstate;
    case (tstate)
        T_IDLE:  if (s_axis_tvalid && s_axis_tuser && size_ok) tstate_next = T_RUN;
        T_RUN:   if (sof_mid || bad_line) tstate_next = T_IDLE;
                 else if (pix_ok && frame_end) tstate_next = T_FLUSH;
        T_FLUSH: if (cand_last_step) tstate_next = T_EMIT;
        default: if (msg_done) tstate_next = T_IDLE;
    endcase
    if (rst) tstate_next = T_IDLE;
end
wire [1:0] ib_fill_next = clr ? 2'd0 : ib_fill + {1'b0, pix_ok} - {1'b0, pop};
// a step in the next clock: a buffered pixel while the frame runs, a pixel or a flush step after its last
// pixel, and always room in the run FIFO for what the step may push
wire ce_next = comp_ready_next && (((tstate_next == T_RUN) && (ib_fill_next != 2'd0)) || (tstate_next == T_FLUSH));

always @(posedge clk) begin
    tstate   <= tstate_next;
    ce_reg   <= ce_next;
    ib_fill  <= ib_fill_next;
    ib_any   <= (ib_fill_next != 2'd0);
    ib_room  <= (ib_fill_next != 2'd2);
    if (clr) begin
        ib_wp <= 1'b0;
        ib_rp <= 1'b0;
    end else begin
        if (pix_ok) begin
            if (ib_wp) ib_mem1 <= s_axis_tdata;
            else ib_mem0 <= s_axis_tdata;
            ib_wp <= !ib_wp;
        end
        if (pop) ib_rp <= !ib_rp;
    end
    case (tstate)
        T_IDLE: begin
            px <= 0;
            py <= 0;
            at_origin <= 1'b1;
            line_end <= (fs_w == 13'd1);
            last_row <= (fs_h == 13'd1);
            if (s_axis_tvalid && !s_axis_tuser) err_flags_reg <= err_flags_reg | E_ORPHAN;
            if (s_axis_tvalid && s_axis_tuser && size_ok) begin
                fimg   <= img;
                width  <= fs_w;
                height <= fs_h;
                wm1    <= fs_w - 1'b1;
                hm1    <= {{(YW-XW){1'b0}}, fs_h} - 1'b1;
            end
        end
        T_RUN: begin
            if (pix_ok) begin
                at_origin <= 1'b0;
                if (line_end) begin
                    px <= 0;
                    py <= py + 1'b1;
                    line_end <= (wm1 == 0);
                    last_row <= (py + 1'b1 == hm1);
                end else begin
                    px <= px + 1'b1;
                    line_end <= (px + 1'b1 == wm1);
                end
            end
        end
        default: ;
    endcase
    if (abort) begin
        err_flags_reg  <= (err_flags_reg & E_ORPHAN) | abort_cause;
        err_aborts_reg <= err_aborts_reg + 1'b1;
    end
    if (rst) begin
        ce_reg <= 1'b0;
        err_flags_reg <= 8'd0;
        err_aborts_reg <= 16'd0;
    end
end

// the pipeline side: the raster position of each ce step (pixels, then the flush steps past the last row)
reg [XW-1:0] qx = 0;
reg [YW-1:0] qy = 0;
reg q_origin = 1'b1;      // no step yet in this frame
always @(posedge clk) begin
    if (clr) begin
        qx <= 0;
        qy <= 0;
        q_origin <= 1'b1;
    end else if (ce) begin
        q_origin <= 1'b0;
        if (qx == wm1) begin
            qx <= 0;
            qy <= (&qy) ? qy : qy + 1'b1;  // saturate: only the flush rows get there
        end else begin
            qx <= qx + 1'b1;
        end
    end
end
wire [23:0] ib_head = ib_rp ? ib_mem1 : ib_mem0;

// frame-to-frame state and the status registers
wire [7:0] thr, mean_edge;
wire thr_adaptive, mean_valid;
wire [7:0] hdr_flags, hdr_records;
always @(posedge clk) begin
    if (rst) begin
        frame_count_reg <= 32'd0;
        st_flags_reg <= 8'd0;
        st_thr_reg <= 8'd0;
        st_records_reg <= 8'd0;
    end else if (st_load) begin
        frame_count_reg <= st_frame_number;
    end else if (commit) begin
        frame_count_reg <= frame_count_reg + 1'b1;
        st_flags_reg <= hdr_flags;
        st_thr_reg <= thr;
        st_records_reg <= hdr_records;
    end
end
assign frame_count = frame_count_reg;
assign frame_busy = (tstate != T_IDLE);
assign err_flags = err_flags_reg;
assign err_frames = err_aborts_reg;

// ---------------------------------------------------------------- pixel pipeline
// stage 0: the buffered pixel (or a flush step) and its position, registered
wire [23:0] in_rgb;
wire [XW-1:0] in_px;
wire [YW-1:0] in_py;
wire in_inside, in_first;
pl_stage_reg #(.DW(24), .XW(XW), .YW(YW)) in_reg (
    .clk(clk), .clr(clr), .ce(ce), .in_val(ib_any ? ib_head : 24'd0),
    .in_x(qx), .in_y(qy), .in_inside(ib_any), .in_first(ib_any && q_origin),
    .out_val(in_rgb), .out_x(in_px), .out_y(in_py), .out_inside(in_inside), .out_first(in_first)
);

wire [7:0] g_grey;
wire [XW-1:0] g_x;
wire [YW-1:0] g_y;
wire g_in, g_first;
pl_grey #(.XW(XW), .YW(YW)) grey_inst (
    .clk(clk), .clr(clr), .ce(ce), .in_rgb(in_rgb), .in_x(in_px), .in_y(in_py), .in_inside(in_inside), .in_first(in_first),
    .out_grey(g_grey), .out_x(g_x), .out_y(g_y), .out_inside(g_in), .out_first(g_first)
);

// the frame monitor: the pixel entering the grey stage (signature) and the grey leaving it (luma); every
// abort cause, a refused frame size included, gives an aborted status
pl_frame_monitor #(.MAX_WIDTH(MW), .MAX_HEIGHT(MH), .XW(XW), .YW(YW)) monitor_inst (
    .clk(clk), .rst(rst), .clr(clr), .ce(ce), .width(width), .height(height),
    .in_rgb(in_rgb), .in_inside(in_inside), .grey(g_grey), .grey_x(g_x), .grey_y(g_y), .grey_inside(g_in),
    .in_abort(abort), .mon_valid(mon_valid), .mon_aborted(mon_aborted), .mon_luma(mon_luma),
    .mon_frames(mon_frames), .mon_signature(mon_signature)
);

wire [3:0] c_col;
wire c_plate, c_in, c_first;
wire [XW-1:0] c_x;
wire [YW-1:0] c_y;
pl_colour #(.XW(XW), .YW(YW)) colour_inst (
    .clk(clk), .clr(clr), .ce(ce), .in_rgb(in_rgb), .in_x(in_px), .in_y(in_py), .in_inside(in_inside), .in_first(in_first),
    .cfg_colour_enable(cfg_colour_enable), .cfg_blue_min(cfg_blue_min), .cfg_blue_dom(cfg_blue_dom),
    .cfg_yellow_min(cfg_yellow_min), .cfg_yellow_dom(cfg_yellow_dom), .cfg_green_min(cfg_green_min),
    .cfg_green_dom(cfg_green_dom), .cfg_white_min(cfg_white_min), .cfg_white_spread(cfg_white_spread),
    .out_colours(c_col), .out_plate(c_plate), .out_x(c_x), .out_y(c_y), .out_inside(c_in), .out_first(c_first)
);

wire [7:0] e_edge;
wire [XW-1:0] e_x;
wire [YW-1:0] e_y;
wire e_in, e_first;
pl_edges #(.MAX_WIDTH(MW), .XW(XW), .YW(YW), .AW(AW)) edges_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .in_grey(g_grey), .in_x(g_x), .in_inside(g_in), .in_first(g_first),
    .out_edge(e_edge), .out_x(e_x), .out_y(e_y), .out_inside(e_in), .out_first(e_first)
);

wire b_bin, b_in, b_first;
wire [XW-1:0] b_x;
wire [YW-1:0] b_y;
pl_binarise #(.XW(XW), .YW(YW)) bin_inst (
    .clk(clk), .rst(rst), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_thr_adaptive(cfg_thr_adaptive), .cfg_thr_fixed(cfg_thr_fixed), .cfg_thr_min(cfg_thr_min),
    .cfg_thr_max(cfg_thr_max), .cfg_thr_gain(cfg_thr_gain), .cfg_thr_shift(cfg_thr_shift),
    .in_edge(e_edge), .in_x(e_x), .in_y(e_y), .in_inside(e_in), .in_first(e_first),
    .out_bin(b_bin), .out_x(b_x), .out_y(b_y), .out_inside(b_in), .out_first(b_first),
    .thr(thr), .thr_adaptive(thr_adaptive), .mean_edge(mean_edge), .mean_valid(mean_valid),
    .commit(commit), .st_load(st_load), .st_has_prev(st_has_prev), .st_prev_mean(st_prev_mean),
    .has_prev(state_has_prev), .prev_mean(state_prev_mean)
);

wire m_closed, m_cin, m_opened, m_oin, m_ofirst;
wire [XW-1:0] m_cx, m_ox;
wire [YW-1:0] m_cy, m_oy;
pl_morph #(.MAX_WIDTH(MW), .XW(XW), .YW(YW), .AW(AW)) morph_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_close_gap(cfg_close_gap), .cfg_open_h(cfg_open_h), .cfg_open_w(cfg_open_w),
    .in_bin(b_bin), .in_x(b_x), .in_inside(b_in), .in_first(b_first),
    .closed_bit(m_closed), .closed_x(m_cx), .closed_y(m_cy), .closed_inside(m_cin), .closed_first(),
    .opened_bit(m_opened), .opened_x(m_ox), .opened_y(m_oy), .opened_inside(m_oin), .opened_first(m_ofirst)
);

wire gt_bit, gt_first;
pl_dilate_rect #(.MAX_WIDTH(MW), .XW(XW), .YW(YW), .AW(AW)) gate_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .cfg_rows({cfg_colour_dil, 1'b1}), .cfg_cols({cfg_colour_dil, 1'b1}),
    .cfg_ar(cfg_colour_dil), .cfg_ac({1'b0, cfg_colour_dil}),
    .in_bit(c_plate), .in_x(c_x), .in_y(c_y), .in_inside(c_in), .in_first(c_first),
    .out_bit(gt_bit), .out_x(), .out_y(), .out_inside(), .out_first(gt_first)
);

wire a_cand, a_ebin, a_trans, a_plate, a_in, a_last;
wire [7:0] a_edge;
wire [3:0] a_col;
wire [XW-1:0] a_x;
wire [YW-1:0] a_y;
pl_candidate #(.XW(XW), .YW(YW), .RAW(RAW)) cand_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height), .thr(thr),
    .cfg_colour_gate(cfg_colour_gate), .cfg_colour_enable(cfg_colour_enable),
    .cfg_roi_x0(cfg_roi_x0), .cfg_roi_x1(cfg_roi_x1), .cfg_roi_y0(cfg_roi_y0), .cfg_roi_y1(cfg_roi_y1),
    .col_bits(c_col), .col_first(c_first), .edge_val(e_edge), .edge_first(e_first),
    .open_bit(m_opened), .open_first(m_ofirst), .gate_bit(gt_bit), .gate_first(gt_first),
    .out_cand(a_cand), .out_edge(a_edge), .out_ebin(a_ebin), .out_trans(a_trans), .out_colours(a_col),
    .out_plate(a_plate), .out_x(a_x), .out_y(a_y), .out_inside(a_in), .out_first(), .out_last(a_last)
);
assign cand_last_step = ce && a_last;

wire blk_valid, blk_ready, blk_trailer;
wire [575:0] blk_data;
wire [6:0] blk_len;
pl_components #(.XW(XW), .YW(YW), .AW(CAW), .LABELS(LABELS), .LBW(LBW), .FAW(FIFO_AW)) comp_inst (
    .clk(clk), .clr(clr), .ce(ce), .width(width), .height(height),
    .in_cand(a_cand), .in_edge(a_edge), .in_ebin(a_ebin), .in_trans(a_trans), .in_colours(a_col),
    .in_plate(a_plate), .in_x(a_x), .in_y(a_y), .in_inside(a_in), .in_last(a_last), .in_ready(),
    .in_ready_next(comp_ready_next),
    .frame_number(frame_count_reg), .thr(thr), .thr_adaptive(thr_adaptive), .mean_edge(mean_edge),
    .mean_valid(mean_valid), .cfg_colour_gate(cfg_colour_gate),
    .cfg_min_w(cfg_min_w), .cfg_max_w(cfg_max_w), .cfg_min_h(cfg_min_h), .cfg_max_h(cfg_max_h),
    .cfg_min_area(cfg_min_area), .cfg_record_limit(cfg_record_limit), .cfg_min_aspect(cfg_min_aspect),
    .blk_valid(blk_valid), .blk_ready(blk_ready), .blk_data(blk_data), .blk_len(blk_len),
    .blk_trailer(blk_trailer), .busy(), .done(), .hdr_flags(hdr_flags), .hdr_records(hdr_records),
    .hdr_top_runs(), .overflow_labels()
);

pl_records records_inst (
    .clk(clk), .rst(rst), .blk_valid(blk_valid), .blk_ready(blk_ready), .blk_data(blk_data),
    .blk_len(blk_len), .blk_trailer(blk_trailer),
    .m_axis_tdata(m_axis_tdata), .m_axis_tvalid(m_axis_tvalid), .m_axis_tready(m_axis_tready),
    .m_axis_tlast(m_axis_tlast), .msg_done(msg_done)
);

// ---------------------------------------------------------------- taps
assign t_ce = ce;
assign t_x0 = g_x;  assign t_y0 = g_y;  assign t_in0 = g_in;
assign t_grey = g_grey;  assign t_colours = c_col;  assign t_plate = c_plate;
assign t_x1 = e_x;  assign t_y1 = e_y;  assign t_in1 = e_in;  assign t_edge = e_edge;
assign t_x2 = b_x;  assign t_y2 = b_y;  assign t_in2 = b_in;  assign t_ebin = b_bin;
assign t_x3 = m_cx; assign t_y3 = m_cy; assign t_in3 = m_cin; assign t_closed = m_closed;
assign t_x4 = m_ox; assign t_y4 = m_oy; assign t_in4 = m_oin; assign t_opened = m_opened;
assign t_x5 = a_x;  assign t_y5 = a_y;  assign t_in5 = a_in;  assign t_cand = a_cand;

endmodule

`resetall

// tpg_plates: a test-pattern generator that draws plate-like targets for the plate locator, as an AXI4-Stream
// video source (tdata = {B, G, R}, tuser = start of frame, tlast = end of line), frame after frame.
//
// Its bit-exact twin is sim/boards/tpg.py (render_frame); change both together.
//
//   background  grey g = 48 + 2 * (((x >> 3) ^ (y >> 3)) & 7) in 8 x 8 blocks; RGB = (g, g + 4, g + 8)
//   plate A     light (224, 224, 216), A_CHARS characters, A_H rows, top row A_Y; it moves: its left column
//               is A_X0 in frame 0 and then A_DX further right each frame, back to A_X0 when it would pass
//               A_XMAX
//   plate B     yellow (232, 200, 40), B_CHARS characters, B_H rows, fixed at (B_X, B_Y); A is drawn over B
//   characters  dark (24, 24, 32) strokes one pixel wide in cells of 8 columns (5 glyph + 3 gap) inside a
//               margin of 3 pixels: a plate is 8 * CHARS + 3 columns wide; glyph c & 3 of the plate's
//               character c is an H, an E, a 1 or an O over the CH = plate height - 6 rows of the text line
`resetall
`timescale 1ns / 1ps
`default_nettype none

module tpg_plates #(
    parameter W = 640,         // frame width
    parameter H = 480,         // frame height
    parameter A_CHARS = 7,
    parameter A_H = 17,
    parameter A_Y = 200,
    parameter A_X0 = 40,
    parameter A_XMAX = 540,
    parameter A_DX = 4,
    parameter B_CHARS = 5,
    parameter B_H = 13,
    parameter B_X = 400,
    parameter B_Y = 330
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        en,            // start (and keep) producing pixels
    output reg  [23:0] m_axis_tdata = 24'd0,
    output reg         m_axis_tvalid = 1'b0,
    input  wire        m_axis_tready,
    output reg         m_axis_tlast = 1'b0,
    output reg         m_axis_tuser = 1'b0
);

localparam [12:0] A_W = 8 * A_CHARS + 3;   // plate widths
localparam [12:0] B_W = 8 * B_CHARS + 3;
localparam [12:0] A_TW = 8 * A_CHARS - 3;  // text widths and heights
localparam [12:0] B_TW = 8 * B_CHARS - 3;
localparam [12:0] A_CH = A_H - 6;
localparam [12:0] B_CH = B_H - 6;
localparam [12:0] A_Y13 = A_Y, A_H13 = A_H, B_X13 = B_X, B_Y13 = B_Y, B_H13 = B_H;
localparam [12:0] A_X013 = A_X0, A_XMAX13 = A_XMAX, A_DX13 = A_DX;
localparam [12:0] W_LAST = W - 1, H_LAST = H - 1;
localparam [7:0] BG_BASE = 8'd48;

initial begin
    if (W < 1 || W > 8191 || H < 1 || H > 8191 || A_CHARS < 1 || B_CHARS < 1 || A_H < 7 || B_H < 7
            || A_XMAX < A_X0 || A_DX < 0) begin
        $error("Error: tpg_plates parameters out of range (instance %m)");
        $finish;
    end
end

// glyph g (0: H, 1: E, 2: 1, 3: O) at column u (0..4) of the cell and row v of a text line of ch rows
function glyph(input [1:0] g, input [2:0] u, input [12:0] v, input [12:0] ch);
    reg top, mid, bot;
    begin
        top = (v == 13'd0);
        mid = (v == (ch >> 1));
        bot = (v == ch - 1'b1);
        case (g)
            2'd0: glyph = (u == 3'd0) || (u == 3'd4) || mid;
            2'd1: glyph = (u == 3'd0) || top || mid || bot;
            2'd2: glyph = (u == 3'd2);
            default: glyph = (u == 3'd0) || (u == 3'd4) || top || bot;
        endcase
    end
endfunction

// is (rx, ry), relative to a plate's top-left corner, a character stroke; tw = 8 * chars - 3 columns of text,
// ch = plate height - 6 rows of text
function stroke(input [12:0] rx, input [12:0] ry, input [12:0] tw, input [12:0] ch);
    reg [12:0] ux, vy;
    begin
        ux = rx - 13'd3;
        vy = ry - 13'd3;
        stroke = (rx >= 13'd3) && (ux < tw) && (ry >= 13'd3) && (vy < ch) && (ux[2:0] < 3'd5)
              && glyph(ux[4:3], ux[2:0], vy, ch);
    end
endfunction

reg [12:0] cx = 13'd0, cy = 13'd0;  // the pixel loaded next
reg [12:0] xa = A_X013;               // plate A's left column in the frame of (cx, cy)

wire [12:0] rax = cx - xa;
wire [12:0] ray = cy - A_Y13;
wire [12:0] rbx = cx - B_X13;
wire [12:0] rby = cy - B_Y13;
wire in_a = (cx >= xa) && (rax < A_W) && (cy >= A_Y13) && (ray < A_H13);
wire in_b = (cx >= B_X13) && (rbx < B_W) && (cy >= B_Y13) && (rby < B_H13);
wire [7:0] bg = BG_BASE + {4'd0, ((cx[5:3] ^ cy[5:3]) & 3'd7), 1'b0};

reg [23:0] pix;
always @(*) begin
    if (in_a) begin
        pix = stroke(rax, ray, A_TW, A_CH) ? {8'd32, 8'd24, 8'd24} : {8'd216, 8'd224, 8'd224};
    end else if (in_b) begin
        pix = stroke(rbx, rby, B_TW, B_CH) ? {8'd32, 8'd24, 8'd24} : {8'd40, 8'd200, 8'd232};
    end else begin
        pix = {bg + 8'd8, bg + 8'd4, bg};
    end
end

wire load = en && (!m_axis_tvalid || m_axis_tready);
wire last_col = (cx == W_LAST);
wire last_row = (cy == H_LAST);
wire [12:0] xa_next = xa + A_DX13;

always @(posedge clk) begin
    if (rst) begin
        cx <= 13'd0;
        cy <= 13'd0;
        xa <= A_X013;
        m_axis_tvalid <= 1'b0;
        m_axis_tuser <= 1'b0;
        m_axis_tlast <= 1'b0;
    end else begin
        if (m_axis_tvalid && m_axis_tready) m_axis_tvalid <= 1'b0;
        if (load) begin
            m_axis_tdata  <= pix;
            m_axis_tuser  <= (cx == 13'd0) && (cy == 13'd0);
            m_axis_tlast  <= last_col;
            m_axis_tvalid <= 1'b1;
            if (!last_col) begin
                cx <= cx + 1'b1;
            end else begin
                cx <= 13'd0;
                if (!last_row) begin
                    cy <= cy + 1'b1;
                end else begin
                    cy <= 13'd0;
                    xa <= (xa_next <= A_XMAX13) ? xa_next : A_X013;
                end
            end
        end
    end
end

endmodule

`resetall

# THE table: stage parameters, register fields, the FPGA -> DSP record stream, flag and status codes, and the
# DSP fixed-point formats. golden/formats/generate.py turns it into the C header, the Verilog include, Python
# constants and the Markdown tables in docs/; nothing else may restate these numbers by hand.
#
# Conventions: registers are 32-bit words at byte offsets (word aligned); a field is `lsb` + `width` bits;
# `min`/`max` are the valid values (inclusive) and writes outside them are a configuration error.
# Stream fields are little-endian; `type` is u8/u16/u32/u64 (s for signed); offsets are bytes from the start
# of their block (header, record or trailer).

table_version: 1

parameters:
  - {name: MAX_WIDTH, value: 4096, meaning: "widest frame the locator accepts (pixels); line buffers are this deep"}
  - {name: MAX_HEIGHT, value: 4096, meaning: "tallest frame the locator accepts (rows)"}
  - {name: MAX_RECORDS, value: 128, meaning: "records one frame can carry; the record_limit register is at most this"}
  - {name: LABELS_MAX, value: 1024, meaning: "provisional-label table size: top runs of the candidate mask that get a label"}
  - {name: MAX_CLOSE_GAP, value: 63, meaning: "longest horizontal gap the closing can fill (pixels of delay)"}
  - {name: MAX_OPEN_H, value: 7, meaning: "tallest opening rectangle (rows; 2*(MAX_OPEN_H-1) one-bit line buffers)"}
  - {name: MAX_OPEN_W, value: 15, meaning: "widest opening rectangle (pixels)"}
  - {name: MAX_COLOUR_DIL, value: 7, meaning: "largest colour-gate dilation radius (2*r one-bit line buffers)"}
  - {name: GREY_WR, value: 77, meaning: "grey weight of R (grey = (WR*R + WG*G + WB*B + 2^(S-1)) >> S)"}
  - {name: GREY_WG, value: 150, meaning: "grey weight of G"}
  - {name: GREY_WB, value: 29, meaning: "grey weight of B"}
  - {name: GREY_SHIFT, value: 8, meaning: "grey shift S; WR + WG + WB = 2^S so white stays 255"}
  - {name: EDGE_SHIFT, value: 1, meaning: "edge = min(255, |Sobel-x| >> EDGE_SHIFT)"}
  - {name: NUM_COLOURS, value: 4, meaning: "colour classes, in bit order blue, yellow, green, white (golden/plates.py)"}

registers:
  - name: CTRL
    offset: 0x00
    meaning: "stage switches"
    fields:
      - {name: colour_enable, lsb: 0, width: 4, reset: 15, access: rw, min: 0, max: 15,
         meaning: "classes OR-ed into the plate-colour mask: bit 0 blue, 1 yellow, 2 green, 3 white"}
      - {name: colour_gate, lsb: 4, width: 1, reset: 0, access: rw, min: 0, max: 1,
         meaning: "1: candidate mask AND dilated plate-colour mask; 0: colour is only counted per component"}
      - {name: thr_adaptive, lsb: 5, width: 1, reset: 1, access: rw, min: 0, max: 1,
         meaning: "1: edge threshold from the previous frame's mean edge; 0: always thr_fixed"}
  - name: COLOUR_BLUE
    offset: 0x04
    meaning: "blue: B >= blue_min and B - max(R,G) >= blue_dom"
    fields:
      - {name: blue_min, lsb: 0, width: 8, reset: 70, access: rw, min: 0, max: 255, meaning: "lowest B"}
      - {name: blue_dom, lsb: 8, width: 8, reset: 40, access: rw, min: 1, max: 255,
         meaning: "lowest B - max(R,G)"}
  - name: COLOUR_YELLOW
    offset: 0x08
    meaning: "yellow: min(R,G) >= yellow_min and min(R,G) - B >= yellow_dom"
    fields:
      - {name: yellow_min, lsb: 0, width: 8, reset: 100, access: rw, min: 0, max: 255, meaning: "lowest min(R,G)"}
      - {name: yellow_dom, lsb: 8, width: 8, reset: 60, access: rw, min: 1, max: 255,
         meaning: "lowest min(R,G) - B"}
  - name: COLOUR_GREEN
    offset: 0x0C
    meaning: "green: G >= green_min and G - max(R,B) >= green_dom"
    fields:
      - {name: green_min, lsb: 0, width: 8, reset: 90, access: rw, min: 0, max: 255, meaning: "lowest G"}
      - {name: green_dom, lsb: 8, width: 8, reset: 30, access: rw, min: 1, max: 255,
         meaning: "lowest G - max(R,B)"}
  - name: COLOUR_WHITE
    offset: 0x10
    meaning: "white: min(R,G,B) >= white_min and max(R,G,B) - min(R,G,B) <= white_spread"
    fields:
      - {name: white_min, lsb: 0, width: 8, reset: 150, access: rw, min: 0, max: 255, meaning: "lowest min(R,G,B)"}
      - {name: white_spread, lsb: 8, width: 8, reset: 40, access: rw, min: 0, max: 255,
         meaning: "highest max(R,G,B) - min(R,G,B)"}
  - name: EDGE_THR
    offset: 0x14
    meaning: "edge binarisation: edge_bin = edge >= thr"
    fields:
      - {name: thr_fixed, lsb: 0, width: 8, reset: 40, access: rw, min: 1, max: 255,
         meaning: "thr when thr_adaptive = 0, and on the first frame after reset"}
      - {name: thr_min, lsb: 8, width: 8, reset: 32, access: rw, min: 1, max: 255,
         meaning: "lower clamp of the adaptive thr (>= 1 keeps the zero border out of edge_bin)"}
      - {name: thr_max, lsb: 16, width: 8, reset: 96, access: rw, min: 1, max: 255,
         meaning: "upper clamp of the adaptive thr; thr_min <= thr_max"}
  - name: EDGE_ADAPT
    offset: 0x18
    meaning: "adaptive thr = clamp((mean_edge_prev * thr_gain) >> thr_shift, thr_min, thr_max)"
    fields:
      - {name: thr_gain, lsb: 0, width: 8, reset: 80, access: rw, min: 0, max: 255, meaning: "gain K"}
      - {name: thr_shift, lsb: 8, width: 4, reset: 4, access: rw, min: 0, max: 15, meaning: "shift S"}
  - name: MORPH
    offset: 0x1C
    meaning: "candidate morphology: close horizontal gaps, then open with an open_h x open_w rectangle"
    fields:
      - {name: close_gap, lsb: 0, width: 6, reset: 20, access: rw, min: 0, max: 63,
         meaning: "fill row gaps of at most this many zeros between two edge pixels (0: no closing)"}
      - {name: open_h, lsb: 8, width: 3, reset: 4, access: rw, min: 1, max: 7, meaning: "opening rows M"}
      - {name: open_w, lsb: 12, width: 4, reset: 5, access: rw, min: 1, max: 15, meaning: "opening columns K"}
      - {name: colour_dil, lsb: 16, width: 3, reset: 3, access: rw, min: 0, max: 7,
         meaning: "colour-gate dilation radius r: (2r+1) x (2r+1) square"}
  - name: ROI_X
    offset: 0x20
    meaning: "candidate pixels must have roi_x0 <= x <= roi_x1"
    fields:
      - {name: roi_x0, lsb: 0, width: 12, reset: 0, access: rw, min: 0, max: 4095, meaning: "first column"}
      - {name: roi_x1, lsb: 16, width: 12, reset: 4095, access: rw, min: 0, max: 4095,
         meaning: "last column (inclusive); roi_x0 <= roi_x1"}
  - name: ROI_Y
    offset: 0x24
    meaning: "candidate pixels must have roi_y0 <= y <= roi_y1"
    fields:
      - {name: roi_y0, lsb: 0, width: 12, reset: 0, access: rw, min: 0, max: 4095, meaning: "first row"}
      - {name: roi_y1, lsb: 16, width: 12, reset: 4095, access: rw, min: 0, max: 4095,
         meaning: "last row (inclusive); roi_y0 <= roi_y1"}
  - name: SIZE_W
    offset: 0x28
    meaning: "emitted components have min_w <= x1 - x0 + 1 <= max_w"
    fields:
      - {name: min_w, lsb: 0, width: 13, reset: 12, access: rw, min: 1, max: 4096, meaning: "narrowest bbox"}
      - {name: max_w, lsb: 16, width: 13, reset: 4096, access: rw, min: 1, max: 4096,
         meaning: "widest bbox; min_w <= max_w"}
  - name: SIZE_H
    offset: 0x2C
    meaning: "emitted components have min_h <= y1 - y0 + 1 <= max_h"
    fields:
      - {name: min_h, lsb: 0, width: 13, reset: 4, access: rw, min: 1, max: 4096, meaning: "lowest bbox"}
      - {name: max_h, lsb: 16, width: 13, reset: 512, access: rw, min: 1, max: 4096,
         meaning: "tallest bbox; min_h <= max_h"}
  - name: SIZE_AREA
    offset: 0x30
    meaning: "emitted components have at least min_area pixels"
    fields:
      - {name: min_area, lsb: 0, width: 24, reset: 64, access: rw, min: 1, max: 16777215,
         meaning: "fewest pixels"}
  - name: LIMITS
    offset: 0x34
    meaning: "record budget and shape limit"
    fields:
      - {name: record_limit, lsb: 0, width: 8, reset: 128, access: rw, min: 1, max: 128,
         meaning: "most records per frame (<= MAX_RECORDS); more sets RECORD_OVERFLOW"}
      - {name: min_aspect, lsb: 8, width: 8, reset: 16, access: rw, min: 0, max: 255,
         meaning: "emitted components have 16 * width >= min_aspect * height (aspect in 1/16; 0: off)"}
  - name: ID
    offset: 0x40
    meaning: "identification (read only)"
    fields:
      - {name: id_version, lsb: 0, width: 16, reset: 1, access: ro, min: 1, max: 1,
         meaning: "register-map version (= table_version)"}
      - {name: id_magic, lsb: 16, width: 16, reset: 0x504C, access: ro, min: 0x504C, max: 0x504C,
         meaning: "'PL' (plate locator)"}
  - name: STATUS
    offset: 0x44
    meaning: "last completed frame (read only; same values as its stream header)"
    fields:
      - {name: status_flags, lsb: 0, width: 8, reset: 0, access: ro, min: 0, max: 255, meaning: "header flags"}
      - {name: status_thr, lsb: 8, width: 8, reset: 0, access: ro, min: 0, max: 255, meaning: "threshold used"}
      - {name: status_records, lsb: 16, width: 8, reset: 0, access: ro, min: 0, max: 128,
         meaning: "records emitted"}
  - name: FRAME_COUNT
    offset: 0x48
    meaning: "frames completed since reset (read only, wraps)"
    fields:
      - {name: frame_count, lsb: 0, width: 32, reset: 0, access: ro, min: 0, max: 4294967295,
         meaning: "frame number the next frame gets"}
  # Malformed input aborts a frame (no message, state unchanged); nothing here is cleared by a read or a
  # write, so a DSP polling it sees a new abort as a change of err_aborts and its cause in bits 3..0.
  - name: ERRORS
    offset: 0x4C
    meaning: "malformed video input (read only; cleared by reset only)"
    fields:
      - {name: err_long_line, lsb: 0, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "last aborted frame: no tlast on pixel frame_width - 1 of a line (line too long, or tlast missing)"}
      - {name: err_short_line, lsb: 1, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "last aborted frame: tlast before pixel frame_width - 1 (line too short)"}
      - {name: err_sof_mid, lsb: 2, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "last aborted frame: tuser inside the frame (also a frame cut short); that beat starts the next frame"}
      - {name: err_frame_size, lsb: 3, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "last aborted frame: FRAME_SIZE invalid at its start (0, or above the synthesised MAX_WIDTH / MAX_HEIGHT)"}
      - {name: err_orphan, lsb: 4, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "pixels arrived outside a frame and were dropped (the rest of an aborted frame, a stream joined mid-frame)"}
      - {name: err_aborts, lsb: 16, width: 16, reset: 0, access: ro, min: 0, max: 65535,
         meaning: "frames aborted since reset (wraps)"}
  # The size golden reads from the frame array; AXI4-Stream video has no end-of-frame marker, so the hardware
  # must be told H before the end of a frame. Not configuration: outside the register image.
  - name: FRAME_SIZE
    offset: 0x50
    image: false
    meaning: "size of the incoming frames, sampled at each frame's first pixel"
    fields:
      - {name: frame_width, lsb: 0, width: 13, reset: 0, access: rw, min: 0, max: 4096,
         meaning: "W; 0 (the reset value): every frame is refused until the DSP writes the size"}
      - {name: frame_height, lsb: 16, width: 13, reset: 0, access: rw, min: 0, max: 4096,
         meaning: "H; 0: every frame is refused"}
  # The frame monitor (rtl/pl_frame_monitor.v, golden/locate/frame_monitor.py): the video status of the last
  # frame that ended or was aborted, latched together when its mean is divided out (a few clocks after the
  # frame's last pixel, long before its message ends). Bits 1..0 are the link_video bits of FRAME_END; a
  # register map without the monitor reads 0 here (a hole), which is "no monitor". Cleared by reset only.
  - name: MONITOR
    offset: 0x54
    meaning: "frame monitor: video status of the last frame (read only; cleared by reset only)"
    fields:
      - {name: mon_valid, lsb: 0, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "1: the monitor fields hold the last frame's status (0 from reset until a frame ends or is aborted)"}
      - {name: mon_aborted, lsb: 1, width: 1, reset: 0, access: ro, min: 0, max: 1,
         meaning: "the last frame was aborted (ERRORS gives the cause): mon_luma and SIGNATURE are 0"}
      - {name: mon_luma, lsb: 8, width: 8, reset: 0, access: ro, min: 0, max: 255,
         meaning: "floor(sum of grey / (W * H)) of the last frame: a covered lens or a dark sensor reads low"}
      - {name: mon_frames, lsb: 16, width: 16, reset: 0, access: ro, min: 0, max: 65535,
         meaning: "frames monitored since reset, ended or aborted (wraps): a change says a new status is latched"}
  - name: SIGNATURE
    offset: 0x58
    meaning: "frame monitor: signature of the last frame (read only; latched with MONITOR)"
    fields:
      - {name: mon_signature, lsb: 0, width: 32, reset: 0, access: ro, min: 0, max: 4294967295,
         meaning: "CRC-32 (zlib) of the last frame's RGB888 bytes, row by row: a frozen camera repeats it; 0 if aborted"}

stream:
  version: 1
  magic: 0x4C434650          # bytes "PFCL"
  trailer_magic: 0x45434650  # bytes "PFCE"
  crc: "CRC-32/ISO-HDLC (zlib.crc32: poly 0x04C11DB7 reflected, init and xorout 0xFFFFFFFF)"
  header:
    - {name: magic, offset: 0, type: u32, meaning: "0x4C434650, the bytes 'PFCL'"}
    - {name: version, offset: 4, type: u16, meaning: "stream version"}
    - {name: header_bytes, offset: 6, type: u16, meaning: "size of this header"}
    - {name: record_bytes, offset: 8, type: u16, meaning: "size of one record"}
    - {name: flags, offset: 10, type: u16, meaning: "frame flags (see flags)"}
    - {name: frame_number, offset: 12, type: u32, meaning: "frames since reset, from 0, wraps at 2^32"}
    - {name: width, offset: 16, type: u16, meaning: "frame width W"}
    - {name: height, offset: 18, type: u16, meaning: "frame height H"}
    - {name: record_count, offset: 20, type: u16, meaning: "records that follow (<= record_limit)"}
    - {name: passed_count, offset: 22, type: u16, meaning: "labelled components passing the size filters"}
    - {name: component_count, offset: 24, type: u16, meaning: "labelled components (<= LABELS_MAX)"}
    - {name: threshold, offset: 26, type: u8, meaning: "edge threshold used for this frame"}
    - {name: mean_edge, offset: 27, type: u8, meaning: "floor(sum of edge / (W*H)) of this frame"}
    - {name: top_runs, offset: 28, type: u32, meaning: "top runs of the candidate mask (may exceed LABELS_MAX)"}
  header_bytes: 32
  record:
    - {name: x0, offset: 0, type: u16, meaning: "bbox first column"}
    - {name: y0, offset: 2, type: u16, meaning: "bbox first row (row of the first pixel)"}
    - {name: x1, offset: 4, type: u16, meaning: "bbox last column (inclusive)"}
    - {name: y1, offset: 6, type: u16, meaning: "bbox last row (inclusive)"}
    - {name: first_x, offset: 8, type: u16, meaning: "column of the first pixel in raster order (in row y0)"}
    - {name: top_run_count, offset: 10, type: u16, meaning: "top runs of the component (labels it used)"}
    - {name: area, offset: 12, type: u32, meaning: "pixels"}
    - {name: run_count, offset: 16, type: u32, meaning: "horizontal runs of the candidate mask"}
    - {name: edge_count, offset: 20, type: u32, meaning: "pixels with edge_bin = 1"}
    - {name: edge_sum, offset: 24, type: u32, meaning: "sum of edge strength"}
    - {name: transitions, offset: 28, type: u32, meaning: "pixels with edge_bin = 1 whose left neighbour has edge_bin = 0"}
    - {name: blue_count, offset: 32, type: u32, meaning: "pixels in the blue mask"}
    - {name: yellow_count, offset: 36, type: u32, meaning: "pixels in the yellow mask"}
    - {name: green_count, offset: 40, type: u32, meaning: "pixels in the green mask"}
    - {name: white_count, offset: 44, type: u32, meaning: "pixels in the white mask"}
    - {name: colour_count, offset: 48, type: u32, meaning: "pixels in the plate-colour mask (enabled classes OR-ed)"}
    - {name: reserved, offset: 52, type: u32, meaning: "0 (aligns the sums)"}
    - {name: sum_x, offset: 56, type: u64, meaning: "sum of x over the pixels (< 2^36)"}
    - {name: sum_y, offset: 64, type: u64, meaning: "sum of y over the pixels (< 2^36)"}
  record_bytes: 72
  trailer:
    - {name: trailer_magic, offset: 0, type: u32, meaning: "0x45434650, the bytes 'PFCE'"}
    - {name: total_bytes, offset: 4, type: u32, meaning: "header + records + trailer"}
    - {name: crc32, offset: 8, type: u32, meaning: "CRC-32 of every byte before this field"}
  trailer_bytes: 12

flags:
  - {name: RECORD_OVERFLOW, bit: 0, meaning: "passed_count > record_limit: only the first record_limit were sent"}
  - {name: LABEL_OVERFLOW, bit: 1, meaning: "top_runs > LABELS_MAX: components with a top run past the table are missing"}
  - {name: THR_ADAPTIVE, bit: 2, meaning: "threshold came from the previous frame's mean edge"}
  - {name: COLOUR_GATE, bit: 3, meaning: "candidate mask was gated by the dilated plate-colour mask"}

stream_status:
  - {name: OK, value: 0, meaning: "stream is well formed"}
  - {name: TRUNCATED, value: 1, meaning: "fewer bytes than the header announces"}
  - {name: BAD_MAGIC, value: 2, meaning: "header or trailer magic is wrong"}
  - {name: BAD_VERSION, value: 3, meaning: "stream version is not supported"}
  - {name: BAD_LENGTH, value: 4, meaning: "sizes disagree: header_bytes, record_bytes, total_bytes or extra bytes"}
  - {name: BAD_CRC, value: 5, meaning: "CRC-32 does not match"}
  - {name: BAD_RECORD, value: 6, meaning: "a field is out of range (bbox outside the frame, count above limit)"}

# The DSP side's fixed-point formats, status enums, sizes and link messages live in dsp/<module>.yaml, one
# fragment per firmware module, appended here by the loader (golden/formats/__init__.py).
q_formats: []

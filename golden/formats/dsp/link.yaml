# link: the FPGA/host -> DSP link (docs/dsp-link.md; golden/fixed/link_q.py, firmware/src/link.c).
# Wire frame: 0x00 | stuff(header, payload, crc32) | 0x00, stuffing as the HMI protocol (0x00 -> 7D 20, 7D -> 7D 5D).
q_formats:
  - {name: LINK_SPEED, type: u16, frac_bits: 8, unit: "m/s", meaning: "own speed from CAN, >= 0 (0..255.996 m/s)"}
  - {name: LINK_YAW_RATE, type: s16, frac_bits: 12, unit: "rad/s", meaning: "own yaw rate from CAN, > 0 turning left (+-8 rad/s)"}
  - {name: LINK_ACCEL, type: s16, frac_bits: 8, unit: "m/s^2", meaning: "own longitudinal acceleration from CAN (+-128 m/s^2)"}
enums:
  - name: link_type
    meaning: "link message type byte (0x21.. : none equals 0x00, the escape 0x7D or the version)"
    values:
      - {name: records, value: 0x21, meaning: "host -> DSP: one frame's FPGA record stream (docs/record-layout.md), as is"}
      - {name: roi, value: 0x22, meaning: "host -> DSP: one candidate's region of interest, RGB888 rows"}
      - {name: own_motion, value: 0x23, meaning: "host -> DSP: speed, yaw rate, acceleration (from CAN)"}
      - {name: frame_end, value: 0x24, meaning: "host -> DSP: the frame is complete; its time"}
      - {name: warn_inject, value: 0x25, meaning: "host -> DSP: the warning stage's output for this frame, while that stage is not integrated"}
      - {name: stop, value: 0x26, meaning: "host -> DSP: end of the run (QEMU: semihosting exit with the self-test result)"}
      - {name: tick, value: 0x27, meaning: "host -> DSP: the co-simulation clock; from the first TICK on the app's local clock is the latest TICK's time"}
      - {name: ready, value: 0x31, meaning: "DSP -> host: the firmware is up and its receiver enabled"}
      - {name: frame_ack, value: 0x32, meaning: "DSP -> host: a frame was processed; cycles and counters"}
  - name: link_video
    meaning: "FRAME_END.video bits: the FPGA frame monitor's verdict on the frame (golden/locate/frame_monitor.py)"
    values:
      - {name: monitor, value: 1, meaning: "the frame monitor ran: mean_luma and signature are valid unless aborted (clear: no video checks, the fields are 0)"}
      - {name: aborted, value: 2, meaning: "the locator aborted the frame (a line packet of the wrong length, too many or too few lines: docs/registers.md ERRORS); no RECORDS come for it; needs monitor"}
  - name: link_status
    meaning: "what the link parser made of the bytes so far (pfcw_link_feed); every error is also counted"
    values:
      - {name: ok, value: 0, meaning: "a message was decoded and is valid"}
      - {name: pending, value: 1, meaning: "no complete frame yet (or idle fill): feed more bytes"}
      - {name: framing, value: 2, meaning: "an escape not followed by 0x20 or 0x5D"}
      - {name: too_short, value: 3, meaning: "fewer unstuffed bytes than header + CRC"}
      - {name: too_long, value: 4, meaning: "more unstuffed bytes than the largest frame: dropped whole at its delimiter"}
      - {name: bad_crc, value: 5, meaning: "CRC-32 does not match"}
      - {name: bad_version, value: 6, meaning: "link version is not supported"}
      - {name: bad_length, value: 7, meaning: "length field disagrees with the bytes present or with the type's size"}
      - {name: unknown_type, value: 8, meaning: "type byte is not a host -> DSP message"}
      - {name: bad_value, value: 9, meaning: "a field out of range, a reserved bit set, a value without its validity flag not 0"}
      - {name: bad_stream, value: 10, meaning: "a RECORDS payload failed the record stream checks (stream_status says which)"}
dsp_constants:
  - {name: LINK_VERSION, value: 2, meaning: "link protocol version (2: TICK, FRAME_END with the video status)"}
  - {name: LINK_CRC_BYTES, value: 4, meaning: "CRC-32 (zlib) after the payload, low byte first, over header and payload"}
  - {name: LINK_ROI_MAX_PIXELS, value: 8192, meaning: "largest ROI (w x h) the link buffer takes (below CORNERS_MAX_ROI_PIXELS: RAM beside the corners work area); the sender must not exceed it"}
  - {name: LINK_MAX_PAYLOAD, value: 24592, meaning: "largest payload: an ROI of LINK_ROI_MAX_PIXELS (a full RECORDS stream is 9260)"}
  - {name: LINK_MAX_ROIS, value: 8, meaning: "ROIs the DSP takes per frame; more are dropped and counted"}
  - {name: LINK_STOP_MAGIC, value: 0x504f5453, meaning: "STOP carries the bytes 'STOP' so that no corrupted frame ends a run"}
messages:
  - name: link_header
    meaning: "every link frame's first bytes (unstuffed); payload and CRC-32 follow"
    bytes: 6
    fields:
      - {name: version, offset: 0, type: u8, meaning: "LINK_VERSION"}
      - {name: type, offset: 1, type: u8, meaning: "link_type"}
      - {name: seq, offset: 2, type: u8, meaning: "sender's sequence number, +1 per frame, wraps; gaps are counted as lost frames"}
      - {name: flags, offset: 3, type: u8, meaning: "reserved, 0"}
      - {name: length, offset: 4, type: u16, meaning: "payload bytes"}
  - name: link_roi
    meaning: "ROI payload head; w x h x 3 bytes of RGB888 follow, row by row (payload = 16 + 3 w h bytes)"
    bytes: 16
    fields:
      - {name: frame_number, offset: 0, type: u32, meaning: "frame_number of the RECORDS this ROI belongs to"}
      - {name: candidate, offset: 4, type: u16, meaning: "record index in that frame's RECORDS"}
      - {name: x0, offset: 6, type: u16, meaning: "ROI first column in the frame"}
      - {name: y0, offset: 8, type: u16, meaning: "ROI first row"}
      - {name: w, offset: 10, type: u16, meaning: "ROI width, 1..; w x h <= LINK_ROI_MAX_PIXELS"}
      - {name: h, offset: 12, type: u16, meaning: "ROI height, 1.."}
      - {name: reserved, offset: 14, type: u16, meaning: "0"}
  - name: link_own_motion
    meaning: "own vehicle motion, as from CAN"
    bytes: 8
    fields:
      - {name: speed, offset: 0, type: u16, meaning: "Q format LINK_SPEED"}
      - {name: yaw_rate, offset: 2, type: s16, meaning: "Q format LINK_YAW_RATE"}
      - {name: accel, offset: 4, type: s16, meaning: "Q format LINK_ACCEL"}
      - {name: valid, offset: 6, type: u16, meaning: "bit 0 speed, bit 1 yaw rate, bit 2 accel; others reserved; a value not valid is 0"}
  - name: link_frame_end
    meaning: "end of one camera frame: the DSP runs its pipeline; with the FPGA frame monitor's video status (golden/locate/frame_monitor.py)"
    bytes: 16
    fields:
      - {name: frame_number, offset: 0, type: u32, meaning: "as in the frame's RECORDS header"}
      - {name: time_ms, offset: 4, type: u32, meaning: "frame time, ms, modulo 2^32; drives the HMI stream"}
      - {name: video, offset: 8, type: u8, meaning: "link_video bits; others reserved 0"}
      - {name: mean_luma, offset: 9, type: u8, meaning: "mean grey level of the frame (floor); 0 unless video says monitor and not aborted"}
      - {name: reserved, offset: 10, type: u16, meaning: "0"}
      - {name: signature, offset: 12, type: u32, meaning: "CRC-32 (zlib) of the frame's RGB888 bytes, row by row: a frozen camera repeats it; 0 unless video says monitor and not aborted"}
  - name: link_tick
    meaning: "the co-simulation clock source (docs/dsp-link.md TICK): scenario time"
    bytes: 4
    fields:
      - {name: time_ms, offset: 0, type: u32, meaning: "scenario time, ms, modulo 2^32; the app's local clock from now on (the watchdog and the video faults run on it)"}
  - name: link_warn_inject
    meaning: "the warning stage's output, sent by the host while that stage is not integrated (docs/dsp-link.md)"
    bytes: 12
    fields:
      - {name: level, offset: 0, type: u8, meaning: "0 none, 1 preliminary, 2 collision, 3 fault"}
      - {name: reason, offset: 1, type: u8, meaning: "golden.warn.Reason value"}
      - {name: valid, offset: 2, type: u8, meaning: "bit 0 ttc_ms, bit 1 range_cm; others reserved; a value not valid is 0"}
      - {name: reserved, offset: 3, type: u8, meaning: "0"}
      - {name: ttc_ms, offset: 4, type: u16, meaning: "time to collision, ms"}
      - {name: range_cm, offset: 6, type: u16, meaning: "range, cm"}
      - {name: closing_cms, offset: 8, type: s16, meaning: "closing speed, cm/s, > 0 closing; 0 when track_id is 0"}
      - {name: track_id, offset: 10, type: u16, meaning: "0: no track"}
  - name: link_stop
    meaning: "end of run"
    bytes: 4
    fields:
      - {name: magic, offset: 0, type: u32, meaning: "LINK_STOP_MAGIC"}
  - name: link_ready
    meaning: "DSP -> host once at start, after the receiver is enabled"
    bytes: 12
    fields:
      - {name: fw_version, offset: 0, type: u16, meaning: "APP_FW_VERSION"}
      - {name: table_version, offset: 2, type: u16, meaning: "formats TABLE_VERSION"}
      - {name: stages, offset: 4, type: u16, meaning: "bit i set: app_stage i is integrated (else its output comes on the link or is absent)"}
      - {name: selftest, offset: 6, type: u16, meaning: "0 passed, else app_selftest bits that failed"}
      - {name: max_payload, offset: 8, type: u32, meaning: "LINK_MAX_PAYLOAD"}
  - name: link_frame_ack
    meaning: "DSP -> host after each FRAME_END (the host may wait for it: flow control)"
    bytes: 16
    fields:
      - {name: frame_number, offset: 0, type: u32, meaning: "the FRAME_END's frame_number"}
      - {name: cycles, offset: 4, type: u32, meaning: "SysTick cycles spent in the frame's processing (0 on the host build)"}
      - {name: rx_errors, offset: 8, type: u32, meaning: "link frames rejected so far (all kinds)"}
      - {name: hmi_frames, offset: 12, type: u16, meaning: "HMI frames produced for this frame"}
      - {name: status, offset: 14, type: u16, meaning: "app_frame bits of this frame"}

# hmi: the DSP end of the HMI serial protocol (docs/hmi-protocol.md; golden/hmi/protocol.py is the spec,
# golden/fixed/hmi_q.py the integer twin of firmware/src/hmi.c; tests/test_fw_hmi.py checks these numbers
# against golden/hmi/protocol.py and golden/hmi/alarms.py).
enums:
  - name: hmi_type
    meaning: "HMI message type byte (golden.hmi.protocol.MsgType)"
    values:
      - {name: alert_state, value: 0x11, meaning: "DSP -> device: the warning to show now"}
      - {name: heartbeat, value: 0x12, meaning: "both ways, every HMI_HEARTBEAT_PERIOD_MS"}
      - {name: fault, value: 0x13, meaning: "DSP -> device: a fault became active or was cleared"}
      - {name: ack, value: 0x14, meaning: "device -> DSP"}
      - {name: config, value: 0x15, meaning: "DSP -> device: alarm profile and levels"}
  - name: hmi_level
    meaning: "warning stage output level (golden.warn.WarnLevel); FAULT is sent as level NONE plus a FAULT message"
    values:
      - {name: none, value: 0, meaning: "no warning"}
      - {name: preliminary, value: 1, meaning: "keep distance"}
      - {name: collision, value: 2, meaning: "brake"}
      - {name: fault, value: 3, meaning: "the warning function is unavailable"}
  - name: hmi_dsp_status
    meaning: "HEARTBEAT status bits sent by the DSP (golden.hmi.protocol.DspStatus)"
    values:
      - {name: camera_ok, value: 1, meaning: "no fault"}
      - {name: target_tracked, value: 2, meaning: "a track is considered"}
      - {name: fault_active, value: 4, meaning: "a FAULT is active"}
      - {name: alert_active, value: 8, meaning: "level is not NONE"}
  - name: hmi_status
    meaning: "result of an HMI stream call"
    values:
      - {name: ok, value: 0, meaning: "every due frame is in the output buffer"}
      - {name: overflow, value: 1, meaning: "the output buffer was full: frames dropped (counted), their seq not used"}
      - {name: bad_input, value: 2, meaning: "an input field out of range (level > 3, time going backwards): nothing sent"}
dsp_constants:
  - {name: HMI_VERSION, value: 1, meaning: "HMI protocol version byte"}
  - {name: HMI_MAX_PAYLOAD, value: 31, meaning: "largest HMI payload"}
  - {name: HMI_MAX_WIRE, value: 76, meaning: "largest HMI wire frame (delimiters included)"}
  - {name: HMI_HEARTBEAT_PERIOD_MS, value: 100, meaning: "heartbeats at k x this (frame time)"}
  - {name: HMI_ALERT_REPEAT_MS, value: 100, meaning: "ALERT_STATE repeated this often while level != NONE (golden.hmi.protocol.ALERT_REPEAT_MS: a change lost to a line error arrives with a copy 100 ms later)"}
  - {name: HMI_ALERT_COPIES, value: 4, meaning: "every ALERT_STATE change, FAULT and CONFIG frame goes out this many times back to back, same seq and bytes (the device takes a copy as a retransmission whose ACK was lost): forward redundancy for the ACK + 3 retries of golden/hmi/transport.py the stream cannot do (it reads no ACKs); a 25-byte frame is lost with p ~ 0.18 at 1e-3 bit errors, all 4 copies with p ~ 1.1e-3; 4 x 25 B take 8.7 ms at 115200 baud"}
  - {name: HMI_LINE_SILENCE_MS, value: 150, meaning: "device: no byte at all for this long -> link lost (a disconnect); longer than the DSP's longest normal gap between bytes (the 100 ms heartbeat period) with margin for the device's tick and the frame-time granularity; the disconnect is shown within 150 ms + one tick of the last byte, inside issue 8's 200 ms. Bytes that arrive but never form a valid frame: golden.hmi.protocol.LINK_TIMEOUT_MS"}
  - {name: HMI_OUT_BYTES, value: 2048, meaning: "HMI output buffer, drained by the caller after every call"}
  - {name: HMI_CONFIG_VOLUME_PCT, value: 80, meaning: "CONFIG sent at start: volume"}
  - {name: HMI_CONFIG_BRIGHTNESS_PCT, value: 100, meaning: "CONFIG sent at start: brightness"}
  - {name: HMI_CONFIG_FLAGS, value: 1, meaning: "CONFIG sent at start: flags (VOICE_ENABLED)"}
  - {name: HMI_PROFILE_PAPER, value: 0, meaning: "alarm profile paper (voice + flashing)"}
  - {name: HMI_PROFILE_FMVSS127, value: 1, meaning: "alarm profile fmvss127 (steady symbol + pulsed tone)"}
  - {name: HMI_REASON_NO_FRAMES, value: 16, meaning: "golden.warn.Reason.NO_FRAMES -> FAULT code 1 NO_CAMERA_FRAMES"}
  - {name: HMI_REASON_FROZEN_FRAMES, value: 17, meaning: "golden.warn.Reason.FROZEN_FRAMES -> FAULT code 2"}
  - {name: HMI_REASON_IMPLAUSIBLE, value: 18, meaning: "golden.warn.Reason.IMPLAUSIBLE -> FAULT code 3"}
  - {name: HMI_REASON_LINK_ERROR, value: 19, meaning: "app fault (not a warn stage reason): FPGA -> DSP link frames rejected in APP_FAULT_FRAMES frames in a row -> FAULT code 4 LINK_ERROR"}
  - {name: HMI_REASON_CAMERA_BLOCKED, value: 20, meaning: "app fault: APP_FAULT_FRAMES black frames in a row -> FAULT code 5 CAMERA_BLOCKED"}
  - {name: HMI_REASON_VIDEO_ERROR, value: 21, meaning: "app fault: APP_FAULT_FRAMES aborted frames (malformed video lines) in a row -> FAULT code 7 VIDEO_ERROR"}
  - {name: HMI_FAULT_NO_CAMERA_FRAMES, value: 1, meaning: "FAULT code"}
  - {name: HMI_FAULT_FROZEN_FRAMES, value: 2, meaning: "FAULT code"}
  - {name: HMI_FAULT_IMPLAUSIBLE, value: 3, meaning: "FAULT code"}
  - {name: HMI_FAULT_LINK_ERROR, value: 4, meaning: "FAULT code"}
  - {name: HMI_FAULT_CAMERA_BLOCKED, value: 5, meaning: "FAULT code"}
  - {name: HMI_FAULT_VIDEO_ERROR, value: 7, meaning: "FAULT code"}
  # alarm ids per (profile, level): voice | flash << 8 | tone << 16 (golden.hmi.alarms.ALARMS)
  - {name: HMI_ALARM_PAPER_PRELIMINARY, value: 0x000302, meaning: "keep distance, AMBER_FLASH, no tone"}
  - {name: HMI_ALARM_PAPER_COLLISION, value: 0x000403, meaning: "brake, RED_FLASH, no tone"}
  - {name: HMI_ALARM_FMVSS127_PRELIMINARY, value: 0x000202, meaning: "keep distance, AMBER_STEADY, no tone"}
  - {name: HMI_ALARM_FMVSS127_COLLISION, value: 0x010100, meaning: "no voice, RED_STEADY, FCW_PULSED"}
messages:
  - name: hmi_body_head
    meaning: "HMI frame body head; payload and CRC-16/CCITT-FALSE (low byte first) follow"
    bytes: 4
    fields:
      - {name: version, offset: 0, type: u8, meaning: "HMI_VERSION"}
      - {name: type, offset: 1, type: u8, meaning: "hmi_type"}
      - {name: seq, offset: 2, type: u8, meaning: "one counter over every frame sent"}
      - {name: length, offset: 3, type: u8, meaning: "payload bytes"}
  - name: hmi_alert_state
    meaning: "ALERT_STATE payload"
    bytes: 14
    fields:
      - {name: level, offset: 0, type: u8, meaning: "0 NONE, 1 PRELIMINARY, 2 COLLISION"}
      - {name: valid, offset: 1, type: u8, meaning: "bit 0 TTC, bit 1 range, bit 2 closing speed, bit 3 track id"}
      - {name: ttc_ms, offset: 2, type: u16, meaning: "0 when not valid"}
      - {name: range_cm, offset: 4, type: u16, meaning: "0 when not valid"}
      - {name: closing_speed_cms, offset: 6, type: s16, meaning: "0 when not valid"}
      - {name: track_id, offset: 8, type: u16, meaning: "0 when not valid"}
      - {name: voice, offset: 10, type: u8, meaning: "voice prompt id"}
      - {name: flash, offset: 11, type: u8, meaning: "flash pattern id"}
      - {name: tone, offset: 12, type: u8, meaning: "tone pattern id"}
      - {name: flags, offset: 13, type: u8, meaning: "bit 0 REPEAT_PROMPT, bit 1 SILENT (the DSP sends 0)"}
  - name: hmi_heartbeat
    meaning: "HEARTBEAT payload"
    bytes: 6
    fields:
      - {name: uptime_ms, offset: 0, type: u32, meaning: "k x HMI_HEARTBEAT_PERIOD_MS, modulo 2^32"}
      - {name: status, offset: 4, type: u16, meaning: "hmi_dsp_status bits"}
  - name: hmi_fault
    meaning: "FAULT payload"
    bytes: 4
    fields:
      - {name: code, offset: 0, type: u8, meaning: "HMI_FAULT_*"}
      - {name: active, offset: 1, type: u8, meaning: "1 active, 0 cleared"}
      - {name: detail, offset: 2, type: u16, meaning: "0 (the stream sends none)"}
  - name: hmi_config
    meaning: "CONFIG payload"
    bytes: 4
    fields:
      - {name: profile, offset: 0, type: u8, meaning: "HMI_PROFILE_*"}
      - {name: volume_pct, offset: 1, type: u8, meaning: "1..100"}
      - {name: brightness_pct, offset: 2, type: u8, meaning: "1..100"}
      - {name: flags, offset: 3, type: u8, meaning: "bit 0 VOICE_ENABLED"}

# app: the per-frame main loop (golden/fixed/app_q.py, firmware/src/app.c; docs/dsp-link.md).
enums:
  - name: app_stage
    meaning: "the DSP pipeline's stages, one call each in pfcw_app_process_frame; bit i of READY.stages says stage i is integrated"
    values:
      - {name: records, value: 0, meaning: "record stream decode and checks (link.c): integrated"}
      - {name: rank, value: 1, meaning: "candidate ranking (not integrated: every record is a candidate)"}
      - {name: corners, value: 2, meaning: "corners per ROI (not integrated: ROIs are checked and counted)"}
      - {name: pose, value: 3, meaning: "plate pose (not integrated)"}
      - {name: track, value: 4, meaning: "tracking (not integrated)"}
      - {name: ttc, value: 5, meaning: "time to collision (not integrated)"}
      - {name: warn, value: 6, meaning: "warning state machine (not integrated: its output comes in WARN_INJECT)"}
      - {name: hmi, value: 7, meaning: "HMI stream encoder (hmi.c): integrated"}
  - name: app_frame
    meaning: "per-frame status bits (FRAME_ACK.status)"
    values:
      - {name: ok, value: 0, meaning: "the frame was complete and consistent"}
      - {name: no_records, value: 1, meaning: "no valid RECORDS in this frame"}
      - {name: number_mismatch, value: 2, meaning: "FRAME_END frame_number differs from the RECORDS header's"}
      - {name: roi_rejected, value: 4, meaning: "an ROI was rejected (candidate, frame or rectangle wrong) or dropped"}
      - {name: time_jump, value: 8, meaning: "frame time went backwards or jumped more than APP_MAX_FRAME_STEP_MS ahead: the HMI kept its own time"}
      - {name: no_warn, value: 16, meaning: "no warning output this frame (no WARN_INJECT): level NONE sent"}
      - {name: hmi_overflow, value: 32, meaning: "HMI output buffer overflowed"}
      - {name: watchdog_recovered, value: 64, meaning: "first frame after a watchdog fault"}
  - name: app_selftest
    meaning: "boot self-test failures (READY.selftest, semihosting exit code)"
    values:
      - {name: ok, value: 0, meaning: "all passed"}
      - {name: crc16, value: 1, meaning: "CRC-16/CCITT-FALSE check value 0x29B1 wrong"}
      - {name: crc32, value: 2, meaning: "CRC-32 check value 0xCBF43926 wrong"}
      - {name: hmi_example, value: 4, meaning: "the protocol document's worked HEARTBEAT example not reproduced"}
      - {name: link_loopback, value: 8, meaning: "a link frame encoded and parsed back did not match"}
      - {name: fxmath, value: 16, meaning: "a fixed-point known answer wrong (int64 arithmetic)"}
dsp_constants:
  - {name: APP_FW_VERSION, value: 1, meaning: "firmware version in READY"}
  - {name: APP_WATCHDOG_MS, value: 1000, meaning: "no FRAME_END for this long (local clock) -> FAULT NO_CAMERA_FRAMES; cleared by the next frame"}
  - {name: APP_MAX_FRAME_STEP_MS, value: 1000, meaning: "a longer frame time step is a time jump, not time passing (it would have tripped the watchdog): the HMI time line does not follow it"}
  - {name: APP_TX_FRAMES, value: 4, meaning: "replies (READY, FRAME_ACK) the TX buffer holds until the port drains it; more are dropped and counted"}
  - {name: APP_STAGES_INTEGRATED, value: 0x81, meaning: "app_stage bits integrated in this build (records, hmi)"}

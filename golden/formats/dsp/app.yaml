# app: the per-frame main loop (golden/fixed/app_q.py, firmware/src/app.c; docs/dsp-link.md).
enums:
  - name: app_stage
    meaning: "the DSP pipeline's stages, one call each in pfcw_app_process_frame; bit i of READY.stages says stage i is integrated"
    values:
      - {name: records, value: 0, meaning: "record stream decode and checks (link.c): integrated"}
      - {name: rank, value: 1, meaning: "candidate ranking (rank.c: pfcw_rank_score per ROI on arrival, pfcw_rank_plates at FRAME_END, golden.detect.dsp_side): integrated"}
      - {name: corners, value: 2, meaning: "corners per ROI (corners.c, run by pfcw_rank_score when the ROI arrives): integrated"}
      - {name: pose, value: 3, meaning: "plate type (classify.c, when the config says use_classify; else the config's plate) and pose (pose.c IPPE) of the plates rank selected: integrated"}
      - {name: track, value: 4, meaning: "tracking (track.c): integrated"}
      - {name: ttc, value: 5, meaning: "time to collision of the threat (ttc.c): integrated"}
      - {name: warn, value: 6, meaning: "threat selection and warning state machine (warn.c): integrated; WARN_INJECT overrides it (test mode)"}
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
      - {name: not_configured, value: 128, meaning: "no app configuration (pfcw_app_configure): corners ran, pose/track/warn did not"}
      - {name: stage_failed, value: 256, meaning: "a stage returned a failure status (track or warn time not increasing after a time jump, table full, ...): its output this frame is empty"}
      - {name: meas_dropped, value: 512, meaning: "more plate measurements than TRACK_MAX_MEASUREMENTS: the lower-ranked plates' were dropped"}
      - {name: injected, value: 1024, meaning: "the warning output of this frame is the host's WARN_INJECT (test mode), not the warn stage's"}
      - {name: video_bad, value: 2048, meaning: "FRAME_END's video status flags the frame (aborted, black or frozen): its records give no measurements (the tracks coast)"}
      - {name: link_bad, value: 4096, meaning: "link frames were rejected or lost (errors or seq gaps) since the previous FRAME_END"}
      - {name: fault, value: 8192, meaning: "an app fault (video error, camera blocked, link error) is active: the HMI shows it in place of the warn stage's output"}
  - name: app_selftest
    meaning: "boot self-test failures (READY.selftest, semihosting exit code)"
    values:
      - {name: ok, value: 0, meaning: "all passed"}
      - {name: crc16, value: 1, meaning: "CRC-16/CCITT-FALSE check value 0x29B1 wrong"}
      - {name: crc32, value: 2, meaning: "CRC-32 check value 0xCBF43926 wrong"}
      - {name: hmi_example, value: 4, meaning: "the protocol document's worked HEARTBEAT example not reproduced"}
      - {name: link_loopback, value: 8, meaning: "a link frame encoded and parsed back did not match"}
      - {name: fxmath, value: 16, meaning: "a fixed-point known answer wrong (int64 arithmetic)"}
  - name: app_config_status
    meaning: "pfcw_app_configure's result; on any failure the app keeps its previous configuration"
    values:
      - {name: ok, value: 0, meaning: "taken: the tracker and the warning state are reset"}
      - {name: null_arg, value: 1, meaning: "a null pointer"}
      - {name: bad_camera, value: 2, meaning: "fx, fy not in (0, POSE_MAX_FOCAL_PX] (pose_cam Q16)"}
      - {name: bad_plate, value: 3, meaning: "plate width or height not in (0, POSE_MAX_PLATE_M] (pose_plate Q24)"}
      - {name: bad_track, value: 4, meaning: "pfcw_track_config_ok refused the tracker configuration"}
      - {name: bad_warn, value: 5, meaning: "pfcw_warn_config_ok refused the warning configuration"}
      - {name: bad_classify, value: 6, meaning: "use_classify not 0 or 1"}
  - name: app_cycles
    meaning: "what FRAME_ACK.cycles counts: the build's PFCW_APP_BENCH_STAGE (-D, default total); sim/fw/bench.py builds one target per value"
    values:
      - {name: total, value: 0, meaning: "everything in pfcw_app_rx and the frame's processing (the default)"}
      - {name: corners, value: 1, meaning: "pfcw_rank_score over the frame's ROIs (character row and corner fits) and pfcw_rank_plates"}
      - {name: pose, value: 2, meaning: "the pose stage over the frame's candidates (IPPE, width, cand_from_pose)"}
      - {name: track_warn, value: 3, meaning: "pfcw_track_update, threat selection, TTC and the warning tick"}
      - {name: classify, value: 4, meaning: "pfcw_classify_plate over the frame's plate candidates (rank's plate decision)"}
dsp_constants:
  - {name: APP_FW_VERSION, value: 4, meaning: "firmware version in READY (2: the DSP pipeline integrated; 3: rank integrated; 4: TICK clock, video and link faults)"}
  - {name: APP_WATCHDOG_MS, value: 150, meaning: "no FRAME_END for this long (local clock: TICK or SysTick) -> FAULT NO_CAMERA_FRAMES; cleared by the next frame. 4.5 frame periods at 30 frames/s: the fault reaches the HMI within 200 ms of the first missing frame"}
  - {name: APP_BLACK_LUMA, value: 16, meaning: "a frame whose mean luma (FRAME_END.mean_luma) is below this is black (lens covered, sensor dark): camera blocked"}
  - {name: APP_FAULT_FRAMES, value: 3, meaning: "consecutive bad frames (aborted, black, link errors) that raise the app fault (video error, camera blocked, link error)"}
  - {name: APP_FAULT_CLEAR_FRAMES, value: 3, meaning: "consecutive good frames that clear an app fault"}
  - {name: APP_MAX_FRAME_STEP_MS, value: 1000, meaning: "a longer frame time step is a time jump, not time passing (it would have tripped the watchdog): the HMI time line does not follow it"}
  - {name: APP_TX_FRAMES, value: 4, meaning: "replies (READY, FRAME_ACK) the TX buffer holds until the port drains it; more are dropped and counted"}
  - {name: APP_STAGES_INTEGRATED, value: 0xFF, meaning: "app_stage bits integrated in this build (all)"}
  - {name: APP_MAX_PLATES, value: 4, meaning: "plates per frame rank selects for pose and tracking (golden.detect.dsp_side max_plates)"}

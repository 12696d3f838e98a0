# fxtrig: fixed-point angle primitives (golden/fixed/fxtrig.py, firmware/src/fxtrig.c): atan2 by CORDIC.
# The table entries are atan(2^-i) in Q30, rounded to nearest: the C array and the twin both read them from here.
q_formats:
  - {name: fxtrig_angle, type: s32, frac_bits: 30, unit: "rad", meaning: "CORDIC angles and the atan table (atan2 results are int64 in this format: |angle| <= pi)"}
dsp_constants:
  - {name: FXTRIG_ITERATIONS, value: 30, meaning: "CORDIC iterations (table entries)"}
  - {name: FXTRIG_HALF_PI_Q30, value: 1686629713, meaning: "pi / 2 in fxtrig_angle, rounded (pi is twice it: round(pi 2^30) is even)"}
  - {name: FXTRIG_ATAN_0, value: 843314857, meaning: "atan(2^-0) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_1, value: 497837829, meaning: "atan(2^-1) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_2, value: 263043837, meaning: "atan(2^-2) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_3, value: 133525159, meaning: "atan(2^-3) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_4, value: 67021687, meaning: "atan(2^-4) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_5, value: 33543516, meaning: "atan(2^-5) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_6, value: 16775851, meaning: "atan(2^-6) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_7, value: 8388437, meaning: "atan(2^-7) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_8, value: 4194283, meaning: "atan(2^-8) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_9, value: 2097149, meaning: "atan(2^-9) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_10, value: 1048576, meaning: "atan(2^-10) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_11, value: 524288, meaning: "atan(2^-11) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_12, value: 262144, meaning: "atan(2^-12) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_13, value: 131072, meaning: "atan(2^-13) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_14, value: 65536, meaning: "atan(2^-14) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_15, value: 32768, meaning: "atan(2^-15) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_16, value: 16384, meaning: "atan(2^-16) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_17, value: 8192, meaning: "atan(2^-17) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_18, value: 4096, meaning: "atan(2^-18) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_19, value: 2048, meaning: "atan(2^-19) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_20, value: 1024, meaning: "atan(2^-20) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_21, value: 512, meaning: "atan(2^-21) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_22, value: 256, meaning: "atan(2^-22) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_23, value: 128, meaning: "atan(2^-23) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_24, value: 64, meaning: "atan(2^-24) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_25, value: 32, meaning: "atan(2^-25) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_26, value: 16, meaning: "atan(2^-26) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_27, value: 8, meaning: "atan(2^-27) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_28, value: 4, meaning: "atan(2^-28) in fxtrig_angle, rounded"}
  - {name: FXTRIG_ATAN_29, value: 2, meaning: "atan(2^-29) in fxtrig_angle, rounded"}

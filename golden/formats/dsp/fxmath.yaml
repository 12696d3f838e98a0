# fxmath: the integer primitives every DSP module builds on (golden/fixed/fxmath.py, firmware/src/fxmath.c).
enums:
  - name: fx_status
    meaning: "sticky flags of the fixed-point primitives, OR-ed into a pfcw_fx_flags_t as they happen (like the Cortex-M Q flag)"
    values:
      - {name: ok, value: 0, meaning: "no flag"}
      - {name: saturated, value: 1, meaning: "a result was clamped to its destination type's range"}
      - {name: div_zero, value: 2, meaning: "a division by zero: the result is 0 and must not be used"}
      - {name: domain, value: 4, meaning: "an argument outside the primitive's stated range: the result is 0"}

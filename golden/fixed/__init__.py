"""Bit-true integer twins of the DSP firmware, one module per firmware module (fxmath <-> firmware/src/fxmath.c,
pose_q <-> pose.c, ...). They are the specification of the firmware's every bit: the C must produce
byte-identical outputs on the same inputs, and each twin is measured against the float reference in golden/.

Integer rules (docs/dsp-formats.md): int32 storage, int32 x int32 -> int64 products, rounding shifts,
explicit saturation with sticky flags, normalised integer division, integer square roots.
"""

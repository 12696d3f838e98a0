#!/usr/bin/env bash
# Write pfcw.bin to an STM32F405 on an ST-LINK (st-flash, from the stlink tools) or, failing that, through
# openocd (interface/stlink.cfg + target/stm32f4x.cfg). Exits non-zero, saying what is missing, when neither
# tool is installed or no probe answers. Usage: flash.sh build/fw/stm32f405/pfcw.bin
set -euo pipefail
BIN=${1:?usage: flash.sh pfcw.bin}
ADDR=0x08000000
[[ -f $BIN ]] || { echo "flash-dsp: $BIN not found (make firmware builds it)" >&2; exit 2; }
if command -v st-flash >/dev/null; then
  if st-info --probe 2>/dev/null | grep -q "Found [1-9]"; then
    exec st-flash --reset write "$BIN" "$ADDR"
  fi
  echo "flash-dsp: st-flash is installed but no ST-LINK probe answers (st-info --probe); is the board connected?" >&2
fi
if command -v openocd >/dev/null; then
  if openocd -f interface/stlink.cfg -f target/stm32f4x.cfg -c "program $BIN $ADDR verify reset exit"; then
    exit 0
  fi
  echo "flash-dsp: openocd could not program the board (no probe, or not an STM32F4?)" >&2
  exit 1
fi
if ! command -v st-flash >/dev/null; then
  echo "flash-dsp: neither st-flash (apt-get install stlink-tools) nor openocd (apt-get install openocd) is installed" >&2
fi
exit 1

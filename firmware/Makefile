# DSP firmware builds. The portable core is every firmware/src/*.c (a new module needs no edit here); the ports
# (firmware/port/<board>/) hold what is board specific and are not part of the host library.
#   make -C firmware host        $(BUILD)/host/libpfcw.so: the core for ctypes tests (-Werror, -O2)
#   make -C firmware host-san    $(BUILD)/host-san/libpfcw.so: the same with ASan + UBSan (load with LD_PRELOAD
#                                of libasan, or link a harness against it; see sim/fw/host.py)
#   make -C firmware host-run    $(BUILD)/host{,-san}/pfcw_host: the app as a filter, link bytes in, HMI bytes out
#                                (port/host/main.c; the -san one is what the fuzz test runs)
#   make -C firmware target      $(BUILD)/stm32f405/pfcw.{elf,bin,map}, size.{json,txt} (Cortex-M4F, QEMU
#                                netduinoplus2 or a board)
#   make -C firmware target-objs $(BUILD)/stm32f405/obj/<module>.o, one per firmware/src/*.c (the no-float scan)
#   make -C firmware flash       write pfcw.bin to a connected STM32F405 with st-flash or openocd
ROOT   := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BUILD  ?= $(ROOT)/build/fw
SRC    := $(wildcard $(ROOT)/firmware/src/*.c)
HDR    := $(wildcard $(ROOT)/firmware/include/*.h) $(wildcard $(ROOT)/firmware/src/*.h)
WARN   := -Wall -Wextra -Werror -Wshadow -Wconversion -Wno-sign-conversion -Wstrict-prototypes -Wvla
CSTD   := -std=c11 -pedantic
INC    := -I$(ROOT)/firmware/include -I$(ROOT)/firmware/src
HOST_CFLAGS := $(CSTD) -O2 $(WARN) $(INC) -fPIC
SAN_CFLAGS  := $(CSTD) -O1 -g $(WARN) $(INC) -fPIC -fsanitize=address,undefined -fno-sanitize-recover=all \
               -fno-omit-frame-pointer
PYTHON ?= python3

# target: flags as in /work/shared/notes/toolchain.md; -std=gnu11 for the port only (inline asm, ranges in
# the vector table); the core stays C11
ARM       ?= arm-none-eabi-
TGT       := $(BUILD)/stm32f405
PORT      := $(ROOT)/firmware/port/stm32f405
PORT_SRC  := $(wildcard $(PORT)/*.c)
MCU       := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
# -mgeneral-regs-only: with the hard-float ABI gcc otherwise spills integers to s-registers (vpush, vldr/vstr):
# the FPU would then be part of the algorithm path (context saves in interrupts, an FPU that must be on)
# TGT_EXTRA_CFLAGS (empty): e.g. the built-in app configuration of the QEMU pipeline test (sim/fw/pipeline.py)
# -Os (flash) for every module: the image must stay under 64 KB (with corners and charrow at -O2 it is 69.9 KB;
# -O2 would save them ~14 % and ~11 % of their instructions). TGT_FAST lists modules built -O2 instead,
# e.g. make firmware TGT_FAST="corners charrow" for a speed-first build over the flash budget
TGT_FAST ?=
TGT_OPT = $(if $(filter $(TGT_FAST),$(basename $(notdir $<))),-O2,-Os)
TGT_CFLAGS := $(MCU) -mgeneral-regs-only -g -ffunction-sections -fdata-sections -ffreestanding -fstack-usage $(WARN) \
              $(INC) -I$(PORT) $(TGT_EXTRA_CFLAGS)
TGT_LDFLAGS := $(MCU) -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections \
               -T$(PORT)/stm32f405.ld -Wl,-Map=$(TGT)/pfcw.map -Wl,--no-warn-rwx-segments
TGT_OBJ   := $(patsubst $(ROOT)/firmware/src/%.c,$(TGT)/obj/%.o,$(SRC))
PORT_OBJ  := $(patsubst $(PORT)/%.c,$(TGT)/port/%.o,$(PORT_SRC))

.PHONY: all host host-san host-run target target-objs flash clean
all: host

host: $(BUILD)/host/libpfcw.so
host-san: $(BUILD)/host-san/libpfcw.so
host-run: $(BUILD)/host/pfcw_host $(BUILD)/host-san/pfcw_host

$(BUILD)/host/libpfcw.so: $(SRC) $(HDR) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(HOST_CFLAGS) -shared $(SRC) -o $@

$(BUILD)/host-san/libpfcw.so: $(SRC) $(HDR) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(SAN_CFLAGS) -shared $(SRC) -o $@

$(BUILD)/host/pfcw_host: $(SRC) $(HDR) $(ROOT)/firmware/port/host/main.c $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(CSTD) -O2 $(WARN) $(INC) $(SRC) $(ROOT)/firmware/port/host/main.c -o $@

$(BUILD)/host-san/pfcw_host: $(SRC) $(HDR) $(ROOT)/firmware/port/host/main.c $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(filter-out -fPIC,$(SAN_CFLAGS)) $(SRC) $(ROOT)/firmware/port/host/main.c -o $@

target: $(TGT)/pfcw.elf $(TGT)/pfcw.bin $(TGT)/size.json
target-objs: $(TGT_OBJ)

$(TGT)/obj/%.o: $(ROOT)/firmware/src/%.c $(HDR) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	$(ARM)gcc $(CSTD) $(TGT_OPT) $(TGT_CFLAGS) -c $< -o $@

$(TGT)/port/%.o: $(PORT)/%.c $(HDR) $(wildcard $(PORT)/*.h) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	$(ARM)gcc -std=gnu11 $(TGT_OPT) $(TGT_CFLAGS) -Wno-pedantic -c $< -o $@

$(TGT)/pfcw.elf: $(TGT_OBJ) $(PORT_OBJ) $(PORT)/stm32f405.ld
	$(ARM)gcc $(TGT_LDFLAGS) $(TGT_OBJ) $(PORT_OBJ) -o $@

$(TGT)/pfcw.bin: $(TGT)/pfcw.elf
	$(ARM)objcopy -O binary $< $@

$(TGT)/size.json: $(TGT)/pfcw.elf $(ROOT)/sim/fw/size_report.py
	$(ARM)size -A -d $< > $(TGT)/size-sections.txt
	$(PYTHON) $(ROOT)/sim/fw/size_report.py $(TGT)/size-sections.txt $(PORT)/stm32f405.ld $(TGT)/size.json $(TGT)/size.txt
	@cat $(TGT)/size.txt

flash: $(TGT)/pfcw.bin
	@bash $(ROOT)/firmware/port/stm32f405/flash.sh $(TGT)/pfcw.bin

clean:
	rm -rf $(BUILD)

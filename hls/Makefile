# C simulation of the HLS plate locator: `make -C hls` builds
#   $(BUILD)/pl_csim        the csim executable (reads a frame, writes every stage tap and records.bin)
#   $(BUILD)/libpl_hls.so   the same code as a shared library for ctypes (sim/hls/engine.py)
# Any warning fails the build (-Werror). Two warnings are off on purpose: HLS pragmas are unknown to gcc, and
# loop labels are how HLS names loops for directives.tcl, never goto targets.
ROOT   := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BUILD  ?= $(ROOT)/build/hls
CC     := gcc
# gcc 12's -O2 vectorises only loops it needs no scalar tail for; the elementwise stage loops have one
VECT   := -fvect-cost-model=dynamic
WARN   := -Wall -Wextra -Werror -Wno-unknown-pragmas -Wno-unused-label
CFLAGS := -std=c11 -O2 $(VECT) $(WARN) -fPIC -I$(ROOT)/firmware/include -MMD -MP

KERNEL := config grey colour edges morph components records frame_monitor pl_top
OBJ    := $(addprefix $(BUILD)/obj/,$(addsuffix .o,$(KERNEL) pl_sim))

.PHONY: all clean
all: $(BUILD)/pl_csim $(BUILD)/libpl_hls.so

$(BUILD)/obj/%.o: $(ROOT)/hls/%.c $(ROOT)/firmware/include/pfcw_formats.h $(ROOT)/hls/Makefile | $(BUILD)/obj
	$(CC) $(CFLAGS) -c $< -o $@

$(BUILD)/pl_csim: $(OBJ) $(BUILD)/obj/pl_csim.o
	$(CC) $^ -o $@

$(BUILD)/libpl_hls.so: $(OBJ)
	$(CC) -shared $^ -o $@

$(BUILD)/obj:
	mkdir -p $@

clean:
	rm -rf $(BUILD)

-include $(OBJ:.o=.d) $(BUILD)/obj/pl_csim.d

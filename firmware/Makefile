# DSP firmware builds. The portable core is every firmware/src/*.c (a new module needs no edit here).
#   make -C firmware host       $(BUILD)/host/libpfcw.so: the core for ctypes tests (-Werror, -O2)
#   make -C firmware host-san   $(BUILD)/host-san/libpfcw.so: the same with ASan + UBSan (load with LD_PRELOAD
#                               of libasan, or link a harness against it; see sim/fw/host.py)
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

.PHONY: all host host-san clean
all: host

host: $(BUILD)/host/libpfcw.so
host-san: $(BUILD)/host-san/libpfcw.so

$(BUILD)/host/libpfcw.so: $(SRC) $(HDR) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(HOST_CFLAGS) -shared $(SRC) -o $@

$(BUILD)/host-san/libpfcw.so: $(SRC) $(HDR) $(ROOT)/firmware/Makefile
	mkdir -p $(dir $@)
	gcc $(SAN_CFLAGS) -shared $(SRC) -o $@

clean:
	rm -rf $(BUILD)

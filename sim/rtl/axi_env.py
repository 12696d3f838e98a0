"""Test environment for rtl/pl_top_axil.v (used by sim/rtl/tb_top.py and sim/rtl/tb_axil.py).

LocatorEnv owns the clock and reset and three cocotbext-axi models on the DUT's ports: an AxiLiteMaster
(registers), an AxiStreamSource (video: one packet per line, tuser on the first pixel of a frame) and an
AxiStreamSink (record messages: one packet per message). Pause generators on them give input idle cycles,
output backpressure and AXI4-Lite channel stalls. `expect` + `check_messages` are the scoreboard against
golden bytes; `finish` is how every stream test ends: nothing left in the sink, no message half received.
"""

from __future__ import annotations

import itertools
import logging
import random
from collections.abc import Iterator

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, RisingEdge, SimTimeoutError, with_timeout
from cocotbext.axi import (
    AxiLiteBus,
    AxiLiteMaster,
    AxiResp,
    AxiStreamBus,
    AxiStreamFrame,
    AxiStreamSink,
    AxiStreamSource,
)

from golden.formats import TABLE
from golden.locate.config import LocatorConfig

REG = {r.name: r.offset for r in TABLE.registers}


def field_value(word: int, name: str) -> int:
    f = TABLE.field(name)
    return (word & f.mask) >> f.lsb


def frame_size_word(w: int, h: int) -> int:
    return w << TABLE.field("frame_width").lsb | h << TABLE.field("frame_height").lsb


# ---- pause patterns (1 = pause: source idle / sink not ready / channel stalled) -------------------------
def pattern(name: str, seed: int = 0) -> Iterator[int] | None:
    rng = random.Random(seed)
    if name == "none":
        return None
    if name == "alternate":
        return itertools.cycle([0, 1])
    if name == "random30":
        return (int(rng.random() < 0.3) for _ in itertools.count())
    if name == "random60":
        return (int(rng.random() < 0.6) for _ in itertools.count())
    if name == "bursts":  # long runs: a stalled camera line, a DMA that waits for a descriptor
        return itertools.cycle([0] * 24 + [1] * 9)
    raise ValueError(f"unknown pause pattern {name!r}")


def line_packets(rgb: np.ndarray) -> list[AxiStreamFrame]:
    """A frame as AXI4-Stream video: one packet (tlast at its end) per line, tuser on pixel (0, 0)."""
    h, w = rgb.shape[:2]
    px = rgb.astype(np.int64)
    data = (px[..., 0] | px[..., 1] << 8 | px[..., 2] << 16).tolist()
    return [AxiStreamFrame(data[y], tuser=[int(y == 0)] + [0] * (w - 1)) for y in range(h)]


class LocatorEnv:
    """One per cocotb test: it starts the clock and drives the bus handshakes (two would fight)."""

    def __init__(self, dut, seed: int = 1):
        self.dut = dut
        self.rng = random.Random(seed)
        self.expected: list[bytes] = []
        cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
        self.axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
        self.source = AxiStreamSource(AxiStreamBus.from_prefix(dut, "s_axis"), dut.clk, dut.rst, byte_lanes=1)
        self.sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis"), dut.clk, dut.rst)
        for log in (self.axil.write_if.log, self.axil.read_if.log, self.source.log, self.sink.log):
            log.setLevel(logging.WARNING)  # they log every transfer at INFO

    async def reset(self, cycles: int = 3) -> None:
        self.dut.rst.value = 1
        await ClockCycles(self.dut.clk, cycles)
        self.source.clear()  # what was queued before the reset is not sent after it
        self.dut.rst.value = 0
        await RisingEdge(self.dut.clk)

    # ---- registers ------------------------------------------------------------------------------------
    async def write(self, addr: int, value: int) -> AxiResp:
        return (await self.axil.write(addr, value.to_bytes(4, "little"))).resp

    async def read(self, addr: int) -> int:
        r = await self.axil.read(addr, 4)
        assert r.resp == AxiResp.OKAY, f"read of {addr:#04x} answered {r.resp!r}"
        return int.from_bytes(r.data, "little")

    async def configure(self, cfg: LocatorConfig, w: int, h: int) -> None:
        for i, word in enumerate(cfg.to_words()):
            assert await self.write(4 * i, word) == AxiResp.OKAY, f"image word {i} refused"
        assert await self.write(REG["FRAME_SIZE"], frame_size_word(w, h)) == AxiResp.OKAY

    # ---- streams --------------------------------------------------------------------------------------
    def set_patterns(self, idle: str = "none", backpressure: str = "none", seed: int = 0) -> None:
        for model, name, s in ((self.source, idle, seed), (self.sink, backpressure, seed + 1)):
            model.set_pause_generator(pattern(name, s))
            if name == "none":
                model.pause = False  # removing a generator leaves its last value in place

    async def send(self, packets: list[AxiStreamFrame]) -> None:
        for p in packets:
            await self.source.send(p)
        await self.source.wait()

    async def send_frame(self, rgb: np.ndarray) -> None:
        await self.send(line_packets(rgb))

    def expect(self, message: bytes) -> None:
        self.expected.append(message)

    async def check_messages(self, timeout_us: int = 2000) -> None:
        """Every expected message arrives, in order, byte for byte."""
        for i, want in enumerate(self.expected):
            try:
                got = bytes((await with_timeout(self.sink.recv(), timeout_us, "us")).tdata)
            except SimTimeoutError:
                raise AssertionError(f"message {i}: none within {timeout_us} us (hang?)") from None
            assert got == want, f"message {i}: rtl {len(got)} bytes != golden {len(want)} bytes"
        self.expected = []

    async def finish(self, quiet_cycles: int = 200) -> None:
        """The end of every stream test: the scoreboard matched and no byte came after the last message."""
        await self.check_messages()
        await ClockCycles(self.dut.clk, quiet_cycles)
        assert self.sink.empty(), "a message nobody expected"
        assert self.sink.idle() and not int(self.dut.m_axis_tvalid.value), "a message half sent"

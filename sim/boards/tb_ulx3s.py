"""cocotb bench for rtl/boards/ulx3s/ulx3s_top.v: the whole board design (test pattern -> plate locator ->
UART) with a small frame and a fast serial line. The bench only drives the 25 MHz clock and the buttons and
listens to the FPGA's serial output (ftdi_rxd) as the FT231X would: 8N1 bytes, split into messages and
decoded with golden's stream decoder, each compared with golden's message for the same frame of the
pattern's Python twin (sim/boards/tpg.py), the locator state carried from frame to frame.

Run from tests/test_rtl_board.py. Environment: BOARD_TPG (JSON of TpgParams fields, default tpg.SIM),
BOARD_CPB (clocks per bit, as built), BOARD_FRAMES (frames to check).
"""

from __future__ import annotations

import json
import os

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, Timer

from golden.locate.pipeline import LocatorState, records_bytes
from golden.locate.records import StreamError, unpack
from sim.boards.listen import MessageSplitter
from sim.boards.tpg import SIM, TpgParams, render_frame


class UartMonitor:
    """8N1 receiver on one line, sampling at mid-bit in clock cycles; collects whole messages."""

    def __init__(self, clk, line, clks_per_bit: int):
        self.clk, self.line, self.cpb = clk, line, clks_per_bit
        self.splitter = MessageSplitter()
        self.messages: list[bytes] = []
        self.bad: list[str] = []
        self.nbytes = 0

    async def run(self):
        while True:
            await FallingEdge(self.line)
            await ClockCycles(self.clk, self.cpb // 2)
            if int(self.line.value) != 0:
                self.bad.append("glitch: start bit not low at mid-bit")
                continue
            byte = 0
            for i in range(8):
                await ClockCycles(self.clk, self.cpb)
                byte |= int(self.line.value) << i
            await ClockCycles(self.clk, self.cpb)
            if int(self.line.value) != 1:
                self.bad.append(f"framing error after byte {self.nbytes}")
            self.nbytes += 1
            for msg, res in self.splitter.feed(bytes([byte])):
                if isinstance(res, StreamError):
                    self.bad.append(f"bad message: {res}")
                else:
                    self.messages.append(msg)


@cocotb.test()
async def board_frames_match_golden(dut):
    p = TpgParams(**json.loads(os.environ["BOARD_TPG"])) if os.environ.get("BOARD_TPG") else SIM
    cpb = int(os.environ.get("BOARD_CPB", "4"))
    frames = int(os.environ.get("BOARD_FRAMES", "3"))

    cocotb.start_soon(Clock(dut.clk_25mhz, 40, unit="ns").start())
    dut.btn.value = 0
    mon = UartMonitor(dut.clk_25mhz, dut.ftdi_rxd, cpb)
    cocotb.start_soon(mon.run())
    await Timer(1, unit="ns")
    assert int(dut.wifi_gpio0.value) == 1

    # every frame: pixels + flush (7 W + 128) + message bytes on the line, with a wide margin
    per_frame = p.frame_w * p.frame_h + 7 * p.frame_w + 4096 + 10 * cpb * (44 + 72 * 128)
    budget = frames * per_frame + (1 << 16)
    step = 1000
    for _ in range(0, budget, step):
        if len(mon.messages) >= frames or mon.bad:
            break
        await ClockCycles(dut.clk_25mhz, step)
    assert not mon.bad, mon.bad[:5]
    assert len(mon.messages) >= frames, f"timeout: {len(mon.messages)} of {frames} messages"
    assert mon.splitter.skipped == 0, f"{mon.splitter.skipped} bytes outside messages"

    state = LocatorState()
    for k in range(frames):
        want, state = records_bytes(render_frame(p, k), None, state)
        got = mon.messages[k]
        res = unpack(got)  # golden's decoder: magic, lengths, CRC, ranges
        assert res.header.frame_number == k
        first = next((i for i, (a, b) in enumerate(zip(got, want, strict=False)) if a != b),
                     min(len(got), len(want)))
        assert got == want, (f"frame {k}: {len(got)} bytes from the board, {len(want)} from golden; "
                             f"first difference at byte {first}")
        assert res == unpack(want)
        assert len(res.records) >= 1, f"frame {k}: no plate found"
        dut._log.info("frame %d: %d records, threshold %d, bboxes %s", k, len(res.records), res.header.threshold,
                      [(r.x0, r.y0, r.x1, r.y1) for r in res.records])
    # the LEDs show frame count bits 7..2 and no input error
    assert int(dut.led.value) >> 7 == 0

"""Bench for rtl/pl_records.v against golden/locate/records.py (pack): header, record and trailer blocks in,
the message out as an AXI4-Stream of bytes with tlast on the last CRC byte, byte-identical (total_bytes,
CRC-32), under output backpressure and with messages back to back."""

from __future__ import annotations

import cocotb
import numpy as np
from cocotb.triggers import FallingEdge

from golden.locate.config import LocatorConfig
from golden.locate.pipeline import LocatorState, locate_stages, records_bytes
from sim.rtl.stage_bench import StageBench


async def send_message(bench: StageBench, message: bytes, bp: float, what: str) -> None:
    """Offer the header and record blocks of `message` and the trailer request; read the bytes out."""
    dut = bench.dut
    n_rec = (len(message) - 44) // 72
    blocks = [message[:32]] + [message[32 + 72 * i:32 + 72 * (i + 1)] for i in range(n_rec)] + [None]
    out: list[int] = []
    last_at, done = [], 0
    for _ in range(40 * len(message) + 1000):
        # at a falling edge: what is offered and ready now is transferred at the next rising edge
        if blocks:
            b = blocks[0]
            bench.set(rec_blk_valid=1, rec_blk_trailer=b is None, rec_blk_len=0 if b is None else len(b),
                      rec_blk_data=0 if b is None else int.from_bytes(b, "little"))
        else:
            bench.set(rec_blk_valid=0)
        block_taken = bool(blocks) and bool(int(dut.rec_blk_ready.value))
        ready = bench.prng.random() >= bp
        dut.rec_tready.value = int(ready)
        if ready and int(dut.rec_tvalid.value):
            out.append(int(dut.rec_tdata.value))
            if int(dut.rec_tlast.value):
                last_at.append(len(out))
        await FallingEdge(dut.clk)
        if block_taken:
            blocks.pop(0)
        done += int(dut.rec_msg_done.value)
        if last_at and not blocks:
            break
    bench.set(rec_blk_valid=0, rec_tready=0)
    assert bytes(out) == message, f"{what}: {len(out)} bytes out, golden {len(message)}"
    assert last_at == [len(message)], f"{what}: tlast after bytes {last_at}"
    assert done == 1, f"{what}: msg_done pulsed {done} times"


@cocotb.test()
async def test_messages_are_golden_bytes(dut):
    bench = StageBench(dut, 10)
    await bench.reset()
    rng = np.random.default_rng(10)
    cfg = LocatorConfig(min_w=1, min_h=1, min_area=1, min_aspect=0, open_h=1, open_w=1, close_gap=2, thr_fixed=60)
    state = LocatorState(int(rng.integers(0, 2**32)), None)
    for k, bp in enumerate([0.0, 0.5, 0.9, 0.0]):  # state carried: frame numbers, adaptive thr
        frame = rng.integers(0, 256, (12, 20, 3), dtype=np.uint8)
        message, state = records_bytes(frame, cfg, state)
        await send_message(bench, message, bp, f"message {k}")
    empty, _ = locate_stages(np.zeros((4, 4, 3), np.uint8), cfg)
    assert empty.header.record_count == 0
    message, _ = records_bytes(np.zeros((4, 4, 3), np.uint8), cfg)
    await send_message(bench, message, 0.3, "no records")

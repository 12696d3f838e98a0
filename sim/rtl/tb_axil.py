"""cocotb bench for the register bus of rtl/pl_top_axil.v (rtl/pl_axil.v in front of rtl/pl_regs.v) with
cocotbext-axi's AxiLiteMaster: docs/registers.md as a specification. Run from tests/test_rtl_top.py.

The table (golden/formats/table.yaml) is the reference for every address, field, reset value and range.
"""

from __future__ import annotations

import random

import cocotb
from cocotb.triggers import ClockCycles, Combine, RisingEdge
from cocotbext.axi import AxiResp

from golden.formats import TABLE, Register, RegisterField
from golden.locate.config import LocatorConfig
from sim.rtl.axi_env import REG, LocatorEnv, frame_size_word, pattern
from sim.rtl.tb_top import line_packets, malformed, run_frames, small_config, small_plate

RW = [r for r in TABLE.registers if r.access == "rw"]
RO = [r for r in TABLE.registers if r.access == "ro"]
PAIRS = {"thr_min": "thr_max", "roi_x0": "roi_x1", "roi_y0": "roi_y1", "min_w": "max_w", "min_h": "max_h"}
HOLES = sorted(set(range(0, 256, 4)) - {r.offset for r in TABLE.registers})
RESET = {r.offset: r.reset_word for r in TABLE.registers}


def with_field(word: int, f: RegisterField, v: int) -> int:
    return (word & ~f.mask) | (v << f.lsb)


def valid_word(reg: Register, f: RegisterField, v: int) -> int:
    """reg's reset word with f = v, its ordered partner moved along so that the pair stays in order."""
    word = with_field(reg.reset_word, f, v)
    for lo, hi in PAIRS.items():
        if f.name in (lo, hi):
            other = TABLE.field(hi if f.name == lo else lo)
            ov = (word & other.mask) >> other.lsb
            if (f.name == lo and v > ov) or (f.name == hi and v < ov):
                word = with_field(word, other, v)
    return word


def random_config(rng: random.Random) -> LocatorConfig:
    v = {f.name: rng.randint(f.min, f.max) for f in TABLE.rw_fields}
    for lo, hi in PAIRS.items():
        v[lo], v[hi] = min(v[lo], v[hi]), max(v[lo], v[hi])
    return LocatorConfig(**v)


async def check_handshakes(dut) -> None:
    """AXI4-Lite rule the bench can see from outside: once BVALID / RVALID is up it stays up, with the same
    response and data, until the master takes it."""
    held_b = held_r = None
    while True:
        await RisingEdge(dut.clk)
        b = (int(dut.s_axil_bvalid.value), int(dut.s_axil_bresp.value))
        r = (int(dut.s_axil_rvalid.value), int(dut.s_axil_rdata.value), int(dut.s_axil_rresp.value))
        if held_b is not None:
            assert b == held_b, f"BVALID/BRESP changed before BREADY: {held_b} -> {b}"
        if held_r is not None:
            assert r == held_r, f"RVALID/RDATA changed before RREADY: {held_r} -> {r}"
        held_b = b if b[0] and not int(dut.s_axil_bready.value) else None
        held_r = r if r[0] and not int(dut.s_axil_rready.value) else None


async def started(dut, seed: int) -> LocatorEnv:
    env = LocatorEnv(dut, seed)
    await env.reset()
    cocotb.start_soon(check_handshakes(dut))
    return env


@cocotb.test()
async def test_reset_values_are_the_tables(dut):
    """Every register reads its table reset word after reset (FRAME_SIZE 0, ERRORS 0, ID 'PL' + version);
    holes read 0."""
    env = await started(dut, 1)
    for r in TABLE.registers:
        assert await env.read(r.offset) == r.reset_word, f"{r.name}: run make generate?"
    for a in HOLES:
        assert await env.read(a) == 0, f"hole {a:#04x}"


@cocotb.test()
async def test_every_rw_field_is_written_and_read_back(dut):
    """min, max and a value between of every rw field, FRAME_SIZE included, each answered OKAY."""
    env = await started(dut, 2)
    rng = random.Random(2)
    for r in RW:
        for f in r.fields:
            for v in sorted({f.min, f.max, rng.randint(f.min, f.max)}):
                word = valid_word(r, f, v)
                assert await env.write(r.offset, word) == AxiResp.OKAY, f"{f.name} = {v}"
                assert await env.read(r.offset) == word, f"{f.name} = {v}"
        assert await env.write(r.offset, r.reset_word) == AxiResp.OKAY


@cocotb.test()
async def test_writes_golden_refuses_are_slverr_and_change_nothing(dut):
    """A field outside min..max, an ordered pair out of order, a bit outside the fields, a partial WSTRB, an
    unaligned address, a hole: SLVERR, and the register keeps its value."""
    env = await started(dut, 3)

    async def refused(addr: int, data: bytes, what: str) -> None:
        word = addr & ~3
        before = await env.read(word)
        assert (await env.axil.write(addr, data)).resp == AxiResp.SLVERR, what
        assert await env.read(word) == before, f"{what}: the register changed"

    for r in RW:
        for f in r.fields:
            bad = [v for v in (f.min - 1, f.max + 1) if 0 <= v < 1 << f.width]
            for v in bad:
                await refused(r.offset, with_field(r.reset_word, f, v).to_bytes(4, "little"), f"{f.name} = {v}")
        used = sum(f.mask for f in r.fields)
        stray = next(b for b in range(32) if not used >> b & 1)
        await refused(r.offset, (r.reset_word | 1 << stray).to_bytes(4, "little"), f"{r.name} bit {stray}")
        await refused(r.offset, r.reset_word.to_bytes(4, "little")[:2], f"{r.name} half word")
    for lo, hi in PAIRS.items():
        flo, fhi = TABLE.field(lo), TABLE.field(hi)
        reg = next(r for r in RW if flo in r.fields)
        word = with_field(with_field(reg.reset_word, flo, 9), fhi, 8)
        await refused(reg.offset, word.to_bytes(4, "little"), f"{lo} > {hi}")
    await refused(REG["CTRL"] + 1, b"\x2f\x00\x00", "unaligned")
    for a in HOLES[:4] + HOLES[-2:]:
        assert await env.write(a, 0) == AxiResp.SLVERR, f"hole {a:#04x}"
        assert await env.read(a) == 0


@cocotb.test()
async def test_read_only_registers_ignore_writes(dut):
    """After a frame and an aborted frame (so STATUS, FRAME_COUNT, ERRORS, MONITOR and SIGNATURE are not zero)
    a write of any value to a read-only register (ID, STATUS, FRAME_COUNT, ERRORS, MONITOR, SIGNATURE) is
    SLVERR and the register reads as before."""
    env = await started(dut, 4)
    f = small_plate(33, 17, 4)
    await env.configure(small_config(), 33, 17)
    await env.send(malformed("long line", line_packets(f), 33))
    await run_frames(env, small_config(), [f])
    rng = random.Random(4)
    for r in RO:
        before = await env.read(r.offset)
        assert r.name == "ID" or before != r.reset_word, f"{r.name} still at its reset value"
        for value in (0, 0xFFFFFFFF, before ^ 0xFFFFFFFF, rng.getrandbits(32)):
            assert await env.write(r.offset, value) == AxiResp.SLVERR, r.name
            assert await env.read(r.offset) == before, f"{r.name} changed by a write of {value:#x}"
    await env.finish()


@cocotb.test()
async def test_backpressure_on_every_channel(dut):
    """AW, W and AR stall (the master's valid gaps) and B and R are back-pressured (ready low) in random and
    bursty patterns, with writes and reads in flight together: every response is right, no value is lost,
    BVALID/RVALID hold until taken (check_handshakes)."""
    env = await started(dut, 5)
    w, r = env.axil.write_if, env.axil.read_if
    rng = random.Random(5)
    for k, (stall, bp) in enumerate([("random30", "random60"), ("bursts", "alternate"), ("random60", "bursts")]):
        w.aw_channel.set_pause_generator(pattern(stall, 10 * k))
        w.w_channel.set_pause_generator(pattern(stall, 10 * k + 1))
        w.b_channel.set_pause_generator(pattern(bp, 10 * k + 2))
        r.ar_channel.set_pause_generator(pattern(stall, 10 * k + 3))
        r.r_channel.set_pause_generator(pattern(bp, 10 * k + 4))
        words = {4 * i: v for i, v in enumerate(random_config(rng).to_words())}
        words[REG["FRAME_SIZE"]] = frame_size_word(rng.randint(0, 4096), rng.randint(0, 4096))
        # writes of the image while FRAME_SIZE, ID and STATUS are being read
        reads = [REG["FRAME_SIZE"], REG["ID"], REG["STATUS"]] * 3
        before = await env.read(REG["FRAME_SIZE"])
        wr = [env.axil.init_write(a, v.to_bytes(4, "little")) for a, v in words.items() if a != REG["FRAME_SIZE"]]
        rd = [env.axil.init_read(a, 4) for a in reads]
        await Combine(*(e.wait() for e in wr + rd))
        assert all(e.data.resp == AxiResp.OKAY for e in wr + rd)
        want = {REG["FRAME_SIZE"]: before, REG["ID"]: RESET[REG["ID"]], REG["STATUS"]: RESET[REG["STATUS"]]}
        assert [int.from_bytes(e.data.data, "little") for e in rd] == [want[a] for a in reads]
        # then every value back, read while FRAME_SIZE is written
        fs = env.axil.init_write(REG["FRAME_SIZE"], words[REG["FRAME_SIZE"]].to_bytes(4, "little"))
        rd = [env.axil.init_read(a, 4) for a in words if a != REG["FRAME_SIZE"]]
        await Combine(fs.wait(), *(e.wait() for e in rd))
        assert [int.from_bytes(e.data.data, "little") for e in rd] == [v for a, v in words.items()
                                                                     if a != REG["FRAME_SIZE"]]
        assert await env.read(REG["FRAME_SIZE"]) == words[REG["FRAME_SIZE"]]
    await ClockCycles(dut.clk, 10)

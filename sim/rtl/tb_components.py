"""Bench for rtl/pl_components.v against golden/locate/components.py (find_components, select_records) and
the header/record layout of golden/locate/records.py (pack): the header block and every record block
byte-identical, in golden's order, then the trailer request and done. The wrapper's label table has 16
entries and its run FIFO 8, so small frames overflow the table and back-pressure the stream."""

from __future__ import annotations

import cocotb
import numpy as np
from cocotb.triggers import FallingEdge

from golden.locate.components import find_components, select_records
from golden.locate.config import LocatorConfig
from golden.locate.records import FrameFlag, FrameHeader, FrameResult, pack
from sim.rtl.stage_bench import StageBench
from sim.rtl.tb_candidate import transitions
from sim.rtl.tb_morph import blobs

LABELS = 16  # pl_stages_tb's LABELS
FILTER = ("min_w", "max_w", "min_h", "max_h", "min_area", "record_limit", "min_aspect")


def golden_message(cand, edge, ebin, colours, plate, cfg: LocatorConfig, frame_number: int, thr: int,
                   thr_adaptive: bool, mean: int) -> bytes:
    comps = find_components(cand, edge, ebin, colours, plate, labels_max=LABELS)
    records, passed = select_records(comps, cfg)
    flags = FrameFlag(0)
    if passed > len(records):
        flags |= FrameFlag.RECORD_OVERFLOW
    if comps.top_runs > LABELS:
        flags |= FrameFlag.LABEL_OVERFLOW
    if thr_adaptive:
        flags |= FrameFlag.THR_ADAPTIVE
    if cfg.colour_gate:
        flags |= FrameFlag.COLOUR_GATE
    h, w = cand.shape
    header = FrameHeader(int(flags), frame_number, w, h, len(records), passed, len(comps.components), thr, mean,
                         comps.top_runs)
    return pack(FrameResult(header, records))


async def run_components(bench: StageBench, cand: np.ndarray, cfg: LocatorConfig, what: str) -> tuple[bytes, int]:
    """One frame through pl_components: (header + record blocks as bytes, steps the full run FIFO held
    back). The trailer itself is pl_records' job."""
    dut, rng = bench.dut, bench.rng
    h, w = cand.shape
    thr, mean, fn, adaptive = int(rng.integers(1, 256)), int(rng.integers(0, 256)), int(rng.integers(0, 2**32)), \
        bool(rng.integers(0, 2))
    edge = rng.integers(0, 256, (h, w))
    ebin = edge >= thr
    trans = transitions(ebin)
    colours = rng.random((4, h, w)) < 0.4
    col = sum(colours[i].astype(np.int64) << i for i in range(4))
    plate = rng.random((h, w)) < 0.5
    bench.set(thr=thr, mean_edge=mean, frame_number=fn, hdr_thr_adaptive=adaptive, colour_gate=cfg.colour_gate,
              **{n: getattr(cfg, n) for n in FILTER})

    def drive(p: int, x: int, y: int, inside: bool) -> None:
        bench.set(comp_cand=inside and cand[y, x], comp_edge=edge[y, x], comp_ebin=ebin[y, x],
                  comp_trans=trans[y, x], comp_colours=col[y, x], comp_plate=plate[y, x], comp_last=p == w * h - 1)

    stalls = 0

    def ready() -> bool:
        nonlocal stalls
        ok = bool(int(dut.comp_ready.value))
        stalls += not ok
        return ok

    await bench.frame(w, h, drive, [], flush=False, ready=ready)
    bench.set(comp_last=0, comp_cand=0)
    blocks: list[bytes] = []
    for _ in range(20000):  # blocks, with the packer not always ready
        ready = bench.prng.random() < 0.6
        dut.comp_blk_ready.value = int(ready)
        taken = ready and int(dut.comp_blk_valid.value)
        trailer = taken and int(dut.comp_blk_trailer.value)
        if taken and not trailer:
            n = int(dut.comp_blk_len.value)
            blocks.append(int(dut.comp_blk_data.value).to_bytes(72, "little")[:n])
        await FallingEdge(dut.clk)
        if trailer:
            assert int(dut.comp_done.value), f"{what}: no done after the trailer request"
            break
    else:
        raise AssertionError(f"{what}: no trailer request (hang?)")
    dut.comp_blk_ready.value = 0
    want = golden_message(cand, edge, ebin, colours, plate, cfg, fn, thr, adaptive, mean)
    got = b"".join(blocks)
    assert [len(b) for b in blocks] == [32] + [72] * ((len(want) - 44) // 72), f"{what}: block sizes"
    assert got == want[:-12], f"{what}: blocks differ from golden (first at byte " \
        f"{next(i for i in range(len(got)) if got[i] != want[i])})"
    return got, stalls


@cocotb.test()
async def test_components_records_and_header_are_golden(dut):
    """Random blobs under random filters; an empty frame; a frame over the record limit."""
    bench = StageBench(dut, 8)
    await bench.reset()
    rng = bench.rng
    for k in range(4):
        cfg = LocatorConfig(min_w=int(rng.integers(1, 4)), min_h=int(rng.integers(1, 3)),
                            min_area=int(rng.integers(1, 6)), min_aspect=int(rng.integers(0, 20)),
                            max_w=int(rng.integers(8, 33)), max_h=int(rng.integers(4, 17)), colour_gate=k % 2)
        await run_components(bench, blobs(rng, 24, 16, 0.08), cfg, f"frame {k}")
    await run_components(bench, np.zeros((16, 24), bool), LocatorConfig(), "empty frame")
    cfg = LocatorConfig(min_w=1, min_h=1, min_area=1, min_aspect=0, record_limit=2)
    got, _ = await run_components(bench, blobs(rng, 24, 16, 0.05), cfg, "over the record limit")
    assert got[10] & FrameFlag.RECORD_OVERFLOW


@cocotb.test()
async def test_label_table_overflow_drops_components_as_golden(dut):
    """More top runs than the 16 labels: the components with a top run past the table are dropped whole,
    LABEL_OVERFLOW is set, top_runs counts them all; a dense mask keeps the run FIFO full."""
    bench = StageBench(dut, 9)
    await bench.reset()
    cfg = LocatorConfig(min_w=1, min_h=1, min_area=1, min_aspect=0)
    for k in range(3):
        got, stalls = await run_components(bench, bench.rng.random((16, 24)) < 0.3, cfg, f"overflow {k}")
        assert got[10] & FrameFlag.LABEL_OVERFLOW, f"overflow {k}: not an overflow frame"
        assert stalls, f"overflow {k}: the run FIFO never filled"

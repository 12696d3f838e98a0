"""Per-frame cost of the firmware's DSP pipeline on the Cortex-M4F, counted in QEMU (netduinoplus2,
-icount shift=0), against the budget (5 ms per frame at 168 MHz; flash < 64 KB, static RAM + worst-case stack < 64 KB).

With -icount shift=0 every guest instruction takes 1 ns of virtual time and SysTick runs on the 168 MHz
processor clock, so FRAME_ACK.cycles are 0.168 x the instructions executed. Reported: instructions and what
they would take at 168 MHz with one cycle per instruction (a floor: the real M4 needs more for loads, branches
and flash wait states). FRAME_ACK.cycles counts what the build's PFCW_APP_BENCH_STAGE says (app_cycles: total,
corners, classify, pose, track_warn), so the bench builds five targets (build/fw/bench/<stage>/), each configured at
boot with the short scenario's preset (sim/fw/pipeline.py), and runs the same link stream through each:

- the short scenario's first 24 frames (its preliminary and collision onsets), only the ROIs rank can select
  (sim/fw/pipeline.py plate_candidates_only: one real candidate a frame): warms the tracker up to a confirmed,
  warned track;
- then the same scenario with three more cars (adjacent lanes, 20 to 30 m ahead, moving with the own car) from
  its frame 24 on: the ROIs of the records that rank can select, looked for among all records of the frame (the
  link cut keeps the first LINK_MAX_ROIS records, clutter first here), up to LINK_MAX_ROIS: usually 4 distinct
  plates, each with its own ROI, so rank, classify and pose run on four plates and track + TTC + warn follow
  four targets; the 4-candidate rows are medians over the frames with exactly four from frame FOUR_FROM on
  (the three new tracks six frames old).

Each frame is preceded by a TICK of its time: the target's clock is the twin's whatever pace the host keeps.

Rows: corners, classify and pose (IPPE, width, cand_from_pose) per candidate, track + TTC + warn per frame,
the whole frame (link parsing of every byte included) for 1 and for 4 candidates; medians.

    python -m sim.fw.bench --json build/bench/fw.json     # also writes build/bench/fw.md
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from golden.fixed import corners_q as CQ
from golden.fixed import link_q as L
from golden.fixed import rank_q as RQ
from golden.formats import TABLE
from golden.locate import records as rec
from sim.fw import pipeline
from sim.fw.qemu import QemuFirmware

TICKS_PER_INSN = 0.168  # SysTick at 168 MHz, 1 ns per instruction
MHZ = 168
BUDGET_MS = 5.0
FLASH_BUDGET, RAM_BUDGET = 64 * 1024, 64 * 1024
_CYC = TABLE.enum("app_cycles")
STAGES = {s: _CYC.value(s) for s in ("total", "corners", "classify", "pose", "track_warn")}
REPO = Path(__file__).resolve().parents[2]
N_WARM, N_FOUR, FOUR_FROM = 24, 18, 30


def four_car_spec(spec: Any) -> Any:
    """The short scenario's lead car and three more in the adjacent lanes at constant gaps (4 plates a frame)."""
    v0 = spec.vehicles[0]
    extra = tuple(replace(v0, gap_m=g, lateral_m=lat, speed_mps=spec.own.speed_mps, colour_rgb=c, target=False)
                  for g, lat, c in ((20.0, -3.6, (40, 60, 150)), (25.0, 3.6, (60, 60, 60)),
                                    (30.0, -7.0, (230, 230, 230))))
    return replace(spec, name=f"{spec.name}-4cars", vehicles=(v0, *extra),
                   duration_s=(N_WARM + N_FOUR) / spec.fps + 0.01)


def _plate_rois(f: pipeline.FrameIn, rgb: Any) -> list[tuple[int, int, int, int, int, bytes]]:
    """The ROIs of every record of the frame that the twin's rank scores OK as a plate."""
    fr = rec.unpack(f.records)
    H, W = rgb.shape[:2]
    out = []
    for k, b in enumerate(fr.records):
        st, (x0, y0, x1, y1), _ = CQ.roi((b.x0, b.y0, b.x1, b.y1), W, H)
        if st != CQ.OK or (x1 - x0 + 1) * (y1 - y0 + 1) > pipeline.ROI_MAX_PIXELS:
            continue
        s = RQ.score(rgb, (b.x0, b.y0, b.x1, b.y1), min(int(b.area), 0x7FFFFFFF), (x0, y0, x1, y1))
        if s.status == RQ.RS_OK and s.plate and len(out) < pipeline.MAX_ROIS:
            out.append((k, x0, y0, x1 - x0 + 1, y1 - y0 + 1,
                        np.ascontiguousarray(rgb[y0:y1 + 1, x0:x1 + 1]).tobytes()))
    return out


def bench_recording() -> tuple[pipeline.Recording, Any]:
    spec = pipeline.short_spec()
    r = pipeline.plate_candidates_only(pipeline.record(spec), N_WARM)
    rois: dict[int, list[tuple[int, int, int, int, int, bytes]]] = {}

    def hook(f: pipeline.FrameIn, rgb: Any, state_in: Any, state_out: Any) -> None:
        if f.number >= N_WARM:
            rois[f.number] = _plate_rois(f, rgb)

    four = pipeline.record(four_car_spec(spec), on_frame=hook)
    frames = r.frames[:N_WARM] + [replace(f, rois=rois[f.number]) for f in four.frames[N_WARM:N_WARM + N_FOUR]]
    return replace(r, frames=frames), spec


def run() -> dict[str, Any]:
    r, spec = bench_recording()
    cfg = pipeline.spec_config(spec)
    # a TICK of the frame time before each frame: the target's clock is the twin's whatever pace the loaded host
    # keeps (the watchdog cannot trip on a slow host), so its HMI bytes are the twin's
    chunks, seq = [], 0
    for f in r.frames:
        c, seq = pipeline.pack_frame(f, seq, tick=True)
        chunks.append(c)
    n_cand = [len(f.rois) for f in r.frames]
    want = pipeline.run_twin(chunks, [f.time_ms for f in r.frames], cfg)
    cycles: dict[str, list[int]] = {}
    t0 = time.monotonic()
    for name, v in STAGES.items():
        out = REPO / "build" / "fw" / "bench" / name
        elf = pipeline.build_preset_target(cfg, out, extra=f"-DPFCW_APP_BENCH_STAGE={v}")
        with QemuFirmware(elf, icount=True, build=False, timeout_s=120.0) as q:
            q.wait_ready(30.0)
            q.send_frames(chunks, window=1)
            code = q.stop(seq)
            acks = [x[2] for x in q.replies() if x is not None and x[0] == L.T_FRAME_ACK]
            hmi = q.hmi_bytes()
        if code != 0 or len(acks) != len(chunks):
            raise RuntimeError(f"bench run {name} failed: exit code {code}, {len(acks)} of {len(chunks)} ACKs")
        if hmi != b"".join(want.hmi):
            raise RuntimeError(f"bench run {name}: HMI bytes differ from the twin's")
        cycles[name] = [int(a["cycles"]) for a in acks]
    wall = time.monotonic() - t0

    def ms(insns: float) -> float:
        return round(insns / (MHZ * 1e3), 3)

    def med(name: str, frames: list[int]) -> float:
        return float(np.median([cycles[name][k] / TICKS_PER_INSN for k in frames]))

    one = [k for k in range(10, N_WARM) if n_cand[k] == 1]
    four = [k for k in range(FOUR_FROM, len(r.frames)) if n_cand[k] == 4]
    def per_cand(name: str) -> float:
        return float(np.median([cycles[name][k] / TICKS_PER_INSN / n_cand[k] for k in one + four]))

    rows = [("rank score (character row, corner fits) + plates, per candidate", per_cand("corners")),
            ("plate type (classify), per candidate", per_cand("classify")),
            ("pose solve (IPPE + measurement), per candidate", per_cand("pose")),
            ("track + TTC + warn, per frame (1 candidate)", med("track_warn", one)),
            ("track + TTC + warn, per frame (4 candidates)", med("track_warn", four)),
            ("whole frame, 1 candidate (link parsing included)", med("total", one)),
            ("whole frame, 4 candidates (link parsing included)", med("total", four))]
    # the budget is the product image's (make firmware: no built-in configuration); the bench builds carry the
    # scenario's preset configuration on top, shown beside it
    from sim.fw.qemu import build_target
    size = json.loads((build_target().parent / "size.json").read_text())
    bench_size = json.loads((REPO / "build" / "fw" / "bench" / "total" / "stm32f405" / "size.json").read_text())
    ram = size["ram_static_bytes"] + size["stack_max_bytes"]
    whole4 = rows[-1][1]
    return {
        "bench": "fw", "machine": "qemu netduinoplus2 (STM32F405), -icount shift=0", "scenario": spec.name,
        "camera": spec.camera.name, "frames": len(chunks), "frames_1_candidate": len(one),
        "frames_4_candidates": len(four), "link_bytes": sum(map(len, chunks)), "wall_s": round(wall, 1),
        "rows": [{"what": w, "instructions": round(i), "ms_at_168mhz_cpi1": ms(i)} for w, i in rows],
        "budget": {"frame_ms": BUDGET_MS, "frame_4_candidates_ms": ms(whole4),
                   "frame_ok": ms(whole4) <= BUDGET_MS, "flash_bytes": size["flash_bytes"],
                   "flash_budget": FLASH_BUDGET, "flash_ok": size["flash_bytes"] < FLASH_BUDGET,
                   "flash_bench_build_bytes": bench_size["flash_bytes"],
                   "ram_static_bytes": size["ram_static_bytes"], "stack_max_bytes": size["stack_max_bytes"],
                   "ram_bytes": ram, "ram_budget": RAM_BUDGET, "ram_ok": ram < RAM_BUDGET,
                   "stack_bytes": size["stack_bytes"],
                   "sram_static_bytes": size["sram_static_bytes"], "ccm_bytes": size["ccm_bytes"]},
    }


def markdown(r: dict[str, Any]) -> str:
    b = r["budget"]
    lines = [f"## Firmware DSP pipeline per frame ({r['machine']})", "",
             f"Scenario {r['scenario']} ({r['camera']}), {r['frames']} frames, {r['link_bytes']} link bytes; "
             f"medians over {r['frames_1_candidate']} one-candidate and {r['frames_4_candidates']} "
             "four-candidate frames.", "",
             "| work | instructions | ms at 168 MHz, CPI 1 |", "|---|---|---|"]
    lines += [f"| {x['what']} | {x['instructions']} | {x['ms_at_168mhz_cpi1']} |" for x in r["rows"]]
    ok = {True: "yes", False: "**no**"}
    lines += ["", "| budget | used | limit | within |", "|---|---|---|---|",
              f"| frame, 4 candidates | {b['frame_4_candidates_ms']} ms | {b['frame_ms']} ms | {ok[b['frame_ok']]} |",
              f"| flash (make firmware; the bench's preset builds {b['flash_bench_build_bytes']} B) "
              f"| {b['flash_bytes']} B | {b['flash_budget']} B | {ok[b['flash_ok']]} |",
              f"| RAM: static {b['ram_static_bytes']} B (SRAM {b['sram_static_bytes']} B + CCM {b['ccm_bytes']} B) "
              f"+ worst-case stack {b['stack_max_bytes']} B | {b['ram_bytes']} B "
              f"| {b['ram_budget']} B | {ok[b['ram_ok']]} |", "",
              "Instructions from SysTick under -icount shift=0 (0.168 SysTick cycles per instruction); CPI 1 is a "
              "floor for the real part. Static RAM: the link buffer (LINK_MAX_PAYLOAD) and the one work area of "
              "rank and corners (sized by LINK_ROI_MAX_PIXELS) are most of it; the stack bound is the deepest "
              "call chain from -fstack-usage and the call graph plus an interrupt and a fault frame "
              f"(sim/fw/size_report.py; SRAM leaves {b['stack_bytes']} B for it). QEMU's netduinoplus2 does not "
              "model the CCM (an access faults), so nothing is placed there.", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    ap.add_argument("--json", required=True, help="output JSON (a .md beside it)")
    a = ap.parse_args(argv)
    r = run()
    out = Path(a.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(r, indent=2) + "\n")
    out.with_suffix(".md").write_text(markdown(r))
    print(markdown(r))


if __name__ == "__main__":
    main()

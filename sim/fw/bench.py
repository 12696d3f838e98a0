"""Per-frame cost of the firmware's app path on the Cortex-M4F, counted in QEMU (netduinoplus2, -icount shift=0).

With -icount shift=0 every guest instruction takes 1 ns of virtual time and SysTick runs on the 168 MHz
processor clock, so the firmware's FRAME_ACK.cycles (SysTick cycles spent inside pfcw_app_rx and the frame's
processing, the UART waits excluded) are 0.168 x the instructions executed. Reported: instructions per frame,
and what they would take at 168 MHz with one cycle per instruction (a floor: the real M4 needs more for loads,
branches and flash wait states). Frames vary in record count and ROI size; the bytes through the link parser
(CRC, unstuffing, checks) dominate while the corners...warn stages are not integrated.

    python -m sim.fw.bench --json build/bench/fw.json     # also writes build/bench/fw.md
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from golden.fixed import link_q as L
from golden.locate import records as rec
from sim.fw import linkgen
from sim.fw.qemu import QemuFirmware

TICKS_PER_INSN = 0.168  # SysTick at 168 MHz, 1 ns per instruction


def bench_frames(seed: int = 3) -> list[tuple[str, linkgen.LinkFrame]]:
    """Labelled frames: records only (0, 4, 16), and records with one ROI of growing size."""
    rng = np.random.default_rng(seed)
    out = []
    k, t = 0, 0
    cases = [("0 records", 0, None), ("4 records", 4, None), ("16 records", 16, None),
             ("4 records + ROI 32x16", 4, (32, 16)), ("4 records + ROI 64x24", 4, (64, 24)),
             ("4 records + ROI 96x40", 4, (96, 40))]
    for label, n, roi in cases:
        for _ in range(3):
            t += 33
            res = linkgen.random_records(rng, k, 320, 240, n, max_box=(20, 8))
            f = linkgen.LinkFrame(k, t, [(L.T_RECORDS, rec.pack(res))])
            if roi is not None and res.records:
                r = res.records[0]
                w, h = roi
                x0, y0 = max(0, min(r.x0, 320 - w)), max(0, min(r.y0, 240 - h))
                # an ROI of exactly this size around the box (the rule's own size varies with the box)
                r0 = rec.CandidateRecord(**{**vars(r), "x0": x0 + 2, "x1": x0 + 10, "first_x": x0 + 2,
                                            "y0": y0 + 2, "y1": y0 + 4, "sum_x": (x0 + 2) * r.area,
                                            "sum_y": (y0 + 2) * r.area})
                res = rec.FrameResult(res.header, (r0, *res.records[1:]))
                f.messages[0] = (L.T_RECORDS, rec.pack(res))
                f.messages.append((L.T_ROI, L.pack_roi(k, 0, x0, y0, w, h, bytes(rng.integers(
                    0, 256, 3 * w * h, dtype=np.uint8)))))
            f.messages.append((L.T_WARN_INJECT, linkgen.warn_payload(1, 1, 2500, 1800, 400, 1)))
            f.messages.append((L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=k, time_ms=t)))
            out.append((label, f))
            k += 1
    return out


def run(seed: int = 3) -> dict[str, object]:
    labelled = bench_frames(seed)
    chunks, seq = linkgen.chunks([f for _, f in labelled])
    t0 = time.monotonic()
    with QemuFirmware(icount=True, timeout_s=120.0) as q:
        q.wait_ready(30.0)
        q.send_frames(chunks, window=1)
        code = q.stop(seq)
        acks = [r[2] for r in q.replies() if r is not None and r[0] == L.T_FRAME_ACK]
    wall = time.monotonic() - t0
    if code != 0 or len(acks) != len(chunks):
        raise RuntimeError(f"bench run failed: exit code {code}, {len(acks)} of {len(chunks)} FRAME_ACKs")
    rows: dict[str, list[tuple[int, int]]] = {}
    for (label, _), chunk, ack in zip(labelled, chunks, acks, strict=True):
        rows.setdefault(label, []).append((len(chunk), int(ack["cycles"])))
    cases = []
    for label, vals in rows.items():
        nbytes = int(np.median([b for b, _ in vals]))
        ticks = int(np.median([c for _, c in vals]))
        insns = ticks / TICKS_PER_INSN
        cases.append({"case": label, "link_bytes": nbytes, "systick_cycles": ticks, "instructions": round(insns),
                      "instructions_per_byte": round(insns / max(nbytes, 1), 1),
                      "ms_at_168mhz_cpi1": round(insns / 168e3, 3)})
    return {"bench": "fw", "machine": "qemu netduinoplus2 (STM32F405), -icount shift=0", "frames": len(chunks),
            "wall_s": round(wall, 1), "cases": cases}


def markdown(r: dict[str, object]) -> str:
    lines = [f"## Firmware app path per frame ({r['machine']})", "",
             "| frame | link bytes | instructions | instructions/byte | ms at 168 MHz, CPI 1 |",
             "|---|---|---|---|---|"]
    for c in r["cases"]:  # type: ignore[attr-defined]
        lines.append(f"| {c['case']} | {c['link_bytes']} | {c['instructions']} | {c['instructions_per_byte']} | "
                     f"{c['ms_at_168mhz_cpi1']} |")
    lines += ["", "Instructions from SysTick under -icount shift=0 (0.168 SysTick cycles per instruction); "
              "stages integrated: records, hmi (corners..warn not yet).", ""]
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

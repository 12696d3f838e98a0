"""platefcw bench: measurements written as JSON plus a short Markdown table beside it.

Speeds are reported as ratios against a named baseline measured in the same run, because these machines
are noisy; absolute figures are given too, for the record.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from platefcw.common import positive_int, write_json


def _pose(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from golden.pose.bench import pose_bench_markdown, run_pose_bench

    kw: dict[str, Any] = {"seed": args.seed, "progress": not args.quiet}
    if args.n:
        kw["n_per_cell"] = args.n
    result = run_pose_bench(**kw)
    return result, pose_bench_markdown(result)


def _render(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.scene.bench import render_bench_markdown, run_render_bench

    kw: dict[str, Any] = {"progress": not args.quiet}
    if args.n:
        kw["frames"] = args.n
    result = run_render_bench(**kw)
    return result, render_bench_markdown(result)


def _locate(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.benches.locate import locate_bench_markdown, run_locate_bench

    kw: dict[str, Any] = {"seed": args.seed, "progress": not args.quiet}
    if args.n:
        kw["n_rendered"] = args.n
    result = run_locate_bench(**kw)
    return result, locate_bench_markdown(result)


def _hls(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.hls.bench import markdown, run_hls_bench

    result = run_hls_bench()
    return dict(result), markdown(result)


def _rtl(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.rtl.bench import markdown, run_bench

    result = run_bench()
    return dict(result), markdown(result)


def _sweep(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.sweeps.bench import markdown, run_sweep_bench

    kw: dict[str, Any] = {"progress": not args.quiet}
    if args.n:
        kw["n_trials"] = args.n
    result = run_sweep_bench(**kw)
    return result, markdown(result)


def _fw(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.fw.bench import markdown, run

    result = run()
    return result, markdown(result)


def _fwpose(args: argparse.Namespace) -> tuple[dict[str, Any], str]:
    from sim.fw.bench_pose import run_bench

    result = run_bench(args.n or 100_000, seed=args.seed)
    rows = ["| solver | fixed-point C quads/s | float numpy quads/s | C / float |", "|---|---:|---:|---:|"]
    for s in ("ippe", "paper"):
        q = result["quads_per_s"]
        rows.append(f"| {s} | {q[f'c-{s}']:,.0f} | {q[f'float-{s}']:,.0f} | {result[f'{s}_c_over_float']:.2f} |")
    return result, (f"Pose solve on the host, {result['n']} bench quads ({result['camera']}, {result['plate']}): "
                    "the firmware's fixed-point C (one quad per call in a C batch loop) against the golden float "
                    "reference (numpy, vectorised over the batch).\n\n" + "\n".join(rows) + "\n")


BENCHES: dict[str, tuple[Callable[[argparse.Namespace], tuple[dict[str, Any], str]], str]] = {
    "pose": (_pose, "pose solvers: range RMS error and rotation error by range band and corner noise, "
                    "ratio to the Cramer-Rao bound, speed against OpenCV's IPPE"),
    "render": (_render, "scene renderer: frames/s at 1280x960 against a cv2.GaussianBlur baseline"),
    "locate": (_locate, "plate location: recall, precision, corner error on rendered scenes (by plate width) "
                        "and ccpd-dev, false positives on plate-free scenes, speed of both sides"),
    "hls": (_hls, "HLS C-simulation frames/s at 1280x960 against the golden numpy stages, side by side"),
    "rtl": (_rtl, "RTL in the Verilator harness: cycles per frame vs W x H, last pixel -> last record latency, "
                  "simulation cycles/s"),
    "fw": (_fw, "DSP firmware in QEMU (netduinoplus2, -icount shift=0): instructions per stage and per frame "
                "(1 and 4 candidates) as ms at 168 MHz, flash and RAM, against the 5 ms / 64 KB budgets"),
    "fwpose": (_fwpose, "fixed-point pose solve (IPPE, paper) on the host: C quads/s against the float reference"),
    "sweep": (_sweep, "scenario sweep: trials/min in process and on LocalClusters of 1 and 2 workers (golden "
                      "engine, LVS cut to 2 s; --n trials, default 8)"),
}


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (JSON + Markdown)",
                       description="Run one benchmark; writes OUT.json and OUT.md.\n\n" + "\n".join(
                           f"  {k:8s} {v[1]}" for k, v in BENCHES.items()),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("which", choices=list(BENCHES), help="which benchmark")
    p.add_argument("--json", required=True, metavar="OUT.json", help="result file; the Markdown goes to OUT.md")
    p.add_argument("--n", type=positive_int, help="sample count (quads per cell, frames...): smaller is faster")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    fn, _ = BENCHES[args.which]
    t0 = time.perf_counter()
    result, markdown = fn(args)
    result["meta"] = {"bench": args.which, "seconds": round(time.perf_counter() - t0, 2),
                      "python": sys.version.split()[0], "machine": platform.machine(),
                      "processor": platform.processor() or platform.machine()}
    out = Path(args.json)
    write_json(out, result)
    md = out.with_suffix(".md")
    md.write_text(markdown, encoding="utf-8")
    print(f"wrote {out} and {md}", file=sys.stderr)
    return 0

"""Sweep throughput: trials per minute against the worker count, on this machine.

The same small sweep (n seeded trials of NCAP LVS started 40 m from the stopped car, so the whole pipeline
works, cut to duration_s) runs from empty output folders in this process (the baseline, OpenCV held to one
thread like a worker) and on LocalClusters of 1 and 2 workers. Reported per run: cluster start-up, the compute
phase (first trial sent -> last result stored), trials/min over the compute phase and over the whole wall time,
the speed-up against the baseline and against one worker. The sweep is planned once, so every run has the same
keys, and the tables of all runs must be identical (a worker that sees other code refuses its trials).
"""

from __future__ import annotations

import os
import platform
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sim.sweeps.report import write_report
from sim.sweeps.run import assign_keys, run_sweep
from sim.sweeps.spec import expand, sweep_from_dict


def bench_sweep_spec(n_trials: int, engine: str, duration_s: float) -> dict[str, Any]:
    return {"name": "bench-sweep", "base": "lvs", "trials": n_trials,
            "set": {"engine": engine, "duration_s": duration_s, "headway_m": 40.0},
            "description": f"NCAP LVS from 40 m, first {duration_s:g} s, {n_trials} seeded trials, {engine} engine"}


def run_sweep_bench(n_trials: int = 8, workers: Sequence[int] = (1, 2), engine: str = "golden",
                    duration_s: float = 2.0, progress: bool = False) -> dict[str, Any]:
    sweep = sweep_from_dict(bench_sweep_spec(n_trials, engine, duration_s))
    load0 = os.getloadavg()
    runs: list[dict[str, Any]] = []
    tables: list[bytes] = []
    import cv2

    codes: list[str] = []
    with tempfile.TemporaryDirectory(prefix="platefcw-sweep-bench-") as tmp:
        for w in [0, *workers]:
            for attempt in range(3):  # planned anew per run: sources edited meanwhile only re-key the trials
                plans = expand(sweep)
                assign_keys(plans)
                out = Path(tmp) / (f"workers-{w}" if w else "in-process") / str(attempt)
                threads = cv2.getNumThreads()
                if w == 0:
                    cv2.setNumThreads(1)  # as on a worker: the baseline is one trial on one core
                t0 = time.perf_counter()
                try:
                    stats = run_sweep(sweep, plans, out, in_process=w == 0, workers=w or None, progress=progress)
                finally:
                    cv2.setNumThreads(threads)
                wall = time.perf_counter() - t0
                if not stats.stale:
                    break
            if stats.failed or stats.stale or stats.computed != n_trials:
                raise RuntimeError(f"bench sweep did not run cleanly: {stats.to_json()}")
            write_report(sweep, plans, out, stats)
            tables.append((out / "trials.csv").read_bytes())
            codes.append(plans[0].code)
            frames = sum(int(r) for r in _column(out / "trials.csv", "frames"))
            runs.append({"mode": "in-process" if w == 0 else "LocalCluster", "workers": w or 1,
                         "trials": stats.computed, "frames": frames, "startup_s": round(stats.startup_s, 2),
                         "compute_s": round(stats.compute_s, 2), "wall_s": round(wall, 2),
                         "trials_per_min": round(60.0 * stats.computed / stats.compute_s, 2),
                         "trials_per_min_wall": round(60.0 * stats.computed / wall, 2),
                         "frames_per_s": round(frames / stats.compute_s, 2)})
    base = runs[0]["trials_per_min"]
    for r in runs:
        r["speedup_vs_in_process"] = round(r["trials_per_min"] / base, 3)
    one = next((r for r in runs if r["mode"] == "LocalCluster" and r["workers"] == 1), None)
    if one is not None:
        for r in runs:
            r["speedup_vs_1_worker"] = round(r["trials_per_min"] / one["trials_per_min"], 3)
    return {"sweep": sweep.description, "engine": engine, "camera": plans[0].spec.camera.name,
            "image_size": [plans[0].spec.camera.width, plans[0].spec.camera.height], "n_trials": n_trials,
            "duration_s": duration_s,
            "cpu_count": os.cpu_count(), "loadavg_before": [round(x, 2) for x in load0],
            "loadavg_after": [round(x, 2) for x in os.getloadavg()], "machine": platform.machine(),
            "code": codes, "tables_identical": all(t == tables[0] for t in tables) if len(set(codes)) == 1 else None,
            "runs": runs}


def _column(path: Path, name: str) -> list[str]:
    import csv

    with open(path, newline="", encoding="utf-8") as f:
        return [row[name] for row in csv.DictReader(f)]


def markdown(r: dict[str, Any]) -> str:
    lines = ["# Sweep throughput", "",
             f"{r['sweep']}, camera {r['camera']} {r['image_size'][0]}x{r['image_size'][1]}; {r['cpu_count']} CPU "
             f"cores; 1-minute load average before {r['loadavg_before'][0]}, after {r['loadavg_after'][0]} (other "
             "work on the machine takes its share of the cores: compare rows only under a steady load).",
             "", "| mode | workers | trials | start-up (s) | compute (s) | trials/min | trials/min incl. start-up | "
             "frames/s | vs in-process | vs 1 worker |", "|---|---|---|---|---|---|---|---|---|---|"]
    for x in r["runs"]:
        lines.append(f"| {x['mode']} | {x['workers']} | {x['trials']} | {x['startup_s']:.1f} | {x['compute_s']:.1f} | "
                     f"{x['trials_per_min']:.1f} | {x['trials_per_min_wall']:.1f} | {x['frames_per_s']:.1f} | "
                     f"{x['speedup_vs_in_process']:.2f} | {x.get('speedup_vs_1_worker', float('nan')):.2f} |")
    same = r["tables_identical"]
    lines += ["", "Tables identical across the runs: " + ("yes." if same else "NO." if same is not None else
                                                          f"not comparable, the sources changed between runs "
                                                          f"(code {', '.join(r['code'])}).")]
    return "\n".join(lines) + "\n"

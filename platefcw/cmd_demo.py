"""platefcw demo: the bundled default job (what `make demo` runs).

The NCAP LVS scenario end to end: the own car at 72.4 km/h towards a stopped car, every trial rendered at
the camera's resolution and run through the golden pipeline (locate -> corners -> type -> pose -> track ->
TTC -> warning -> HMI frames). The HMI frames of the first trial then go through a real pty to the HMI
device emulator running in another process (`platefcw hmi`), paced in real time; the device ACKs them and
writes its own log, timeline and WAV. Also: the pose solvers (paper, ippe, refine) side by side on the
same detected corners.

Writes into --out: <scenario>/ (the scenario report: summary.json, summary.md, plots.png, contact_sheet.png,
hmi.bin, timeline.csv, pose_solvers.png), hmi/ (the device's hmi_log.jsonl, hmi_timeline.png,
hmi_audio.wav), demo.json and demo.md. Exit code 0 when the demo ran (its verdict is printed; --strict: 1
when the scenario failed).
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import Any

from platefcw.common import positive_int


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("demo", help="run the LVS scenario end to end, HMI over a real pty, and write the report",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="build/demo", help="report folder (default build/demo)")
    p.add_argument("--scenario", default="lvs", metavar="NAME|SPEC.yaml", help="scenario to run (default lvs)")
    p.add_argument("--engine", choices=("golden", "hls", "truth"), default="golden",
                   help="corner engine: golden (the full pipeline, default) or truth (exact corners + noise)")
    p.add_argument("--trials", type=positive_int, help="seeded trials (default: the scenario's, 7 for lvs)")
    p.add_argument("--camera", metavar="PRESET|FILE", help="override the scenario's camera")
    p.add_argument("--no-hmi", action="store_true", help="skip the HMI emulator subprocess")
    p.add_argument("--strict", action="store_true", help="exit 1 when the scenario fails its criteria")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--workers", type=positive_int, default=min(2, os.cpu_count() or 1),
                   help="trials run in this many processes (default: up to 2); results do not depend on it")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from golden.camera import get_camera
    from sim.scenarios import resolve_specs, run_scenario, with_overrides, write_report
    from sim.scenarios.hmi_replay import replay_over_pty
    from sim.scenarios.pose_compare import band_table, compare_solvers, plot_solvers

    specs = resolve_specs(args.scenario)
    if len(specs) != 1:
        raise ValueError("the demo runs one scenario; give a name or a spec file, not all")
    spec = with_overrides(specs[0], trials=args.trials, engine=args.engine,
                          camera=get_camera(args.camera) if args.camera else None)
    out = Path(args.out)
    rep = out / spec.name
    print(f"demo: scenario {spec.name} ({spec.trials} trial(s), engine {spec.detection.engine}, camera "
          f"{spec.camera.name} {spec.camera.width}x{spec.camera.height}): {spec.description}", flush=True)
    res = run_scenario(spec, progress=not args.quiet, workers=args.workers)
    summary = write_report(res, rep)

    cmp = compare_solvers(res.trials[0], spec.camera)
    solvers = band_table(cmp)
    plot_solvers(rep / "pose_solvers.png", cmp, f"{spec.name}, trial 0: pose solvers on the same detected corners "
                 f"({spec.detection.engine} engine)")

    hmi: dict[str, Any] | None = None
    if not args.no_hmi:
        print("demo: HMI frames of trial 0 -> pty -> `platefcw hmi` in another process (real time)", flush=True)
        hmi = replay_over_pty(res.trials[0].hmi.frames, out / "hmi", spec.hmi_profile)
        log = [json.loads(line) for line in Path(hmi["device"]["log"]).read_text().splitlines()]
        hmi["device_levels"] = sorted({e["level"] for e in log if e["event"] == "display"})

    demo = {"scenario": spec.name, "passed": summary["passed"], "criteria": summary["criteria"],
            "warning_onsets": summary["warning_onsets"], "range_rms_pct": summary["range_rms_pct"],
            "pose_solvers": solvers, "hmi": hmi, "report": str(rep), "timing": summary["timing"]}
    (out / "demo.json").write_text(json.dumps(demo, indent=2) + "\n", encoding="utf-8")
    text = _markdown(demo, summary)
    (out / "demo.md").write_text(text, encoding="utf-8")
    print(text)
    return 1 if args.strict and not summary["passed"] else 0


def _markdown(d: dict[str, Any], s: dict[str, Any]) -> str:
    from sim.scenarios.report import summary_markdown

    lines = [summary_markdown(s), "## pose solvers on the same detected corners (trial 0)", "",
             "| solver | frames | failed | " + " | ".join(k.replace("rms_pct_", "RMS % ").replace("_", "-")
                                                      for k in d["pose_solvers"][0] if k.startswith("rms")) + " |",
             "|---" * (3 + sum(k.startswith("rms") for k in d["pose_solvers"][0])) + "|"]
    for r in d["pose_solvers"]:
        vals = ["-" if r[k] is None else f"{r[k]:.2f}" for k in r if k.startswith("rms")]
        lines.append(f"| {r['solver']} | {r['frames']} | {r['failed_frames']} | " + " | ".join(vals) + " |")
    rep = d["report"]
    lines += ["", "## where", "", f"- scenario report: {rep}/summary.md, {rep}/summary.json",
              f"- plots: {rep}/plots.png (range, closing speed, TTC, warning levels), {rep}/pose_solvers.png",
              f"- contact sheet: {rep}/contact_sheet.png", f"- HMI byte stream: {rep}/hmi.bin, {rep}/hmi_index.jsonl",
              f"- frame timeline: {rep}/timeline.csv"]
    h = d["hmi"]
    if h is not None:
        a, dev = h["acks"], h["device"]
        lines += [f"- HMI device (separate process on {h['port']}): {dev['log']}, {dev['plot']}, {dev['wav']} "
                  f"(voice: {dev['voice_backend']})",
                  f"- HMI link: {a['reliable_sent']} reliable frames sent, {a['acked']} ACKed, {a['naks']} NAKed, "
                  f"{a['unanswered']} unanswered, {a['retransmissions']} retransmissions; the device showed "
                  f"{', '.join(h['device_levels'])}"]
    lines += ["", f"**{d['scenario']}: {'PASSED' if d['passed'] else 'FAILED'}**"]
    return "\n".join(lines) + "\n"

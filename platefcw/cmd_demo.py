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

--fpga rtl|hls and/or --dsp qemu|host also run the first trial through the co-simulation chain (platefcw
cosim, docs/cosim.md): that FPGA side and DSP, the HMI bytes over a pty to the HMI device, compared byte for
byte with the golden-only run; its report goes to --out/cosim/<scenario>/ and into demo.md. The defaults
(golden, twin) are golden's own FPGA side and bit-true DSP twin: no chain run.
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
    p.add_argument("--fpga", choices=("golden", "rtl", "hls"), default="golden",
                   help="co-simulation FPGA side for trial 0: golden (default: no chain run), rtl (Verilator), hls")
    p.add_argument("--dsp", choices=("twin", "host", "qemu"), default="twin",
                   help="co-simulation DSP for trial 0: twin (default: no chain run), host (host build), qemu")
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

    cosim: dict[str, Any] | None = None
    if args.fpga != "golden" or args.dsp != "twin":
        from platefcw.cmd_cosim import cosim_scenario
        from sim.cosim.chain import ChainOptions
        from sim.scenarios import with_overrides as wo

        print(f"demo: trial 0 through the co-simulation chain: FPGA {args.fpga} -> DSP {args.dsp} -> pty -> HMI "
              "device", flush=True)
        cs = cosim_scenario(wo(spec, trials=1), ChainOptions(fpga=args.fpga, dsp=args.dsp, progress=not args.quiet),
                            out / "cosim" / spec.name)
        t0 = cs["trials"][0]
        cosim = {"report": str(out / "cosim" / spec.name), "passed": cs["passed"], "fpga": args.fpga,
                 "dsp": args.dsp, "hmi_equal": t0["hmi"]["equal"], "hmi_first_diff": t0["hmi"]["first_diff"],
                 "records_equal": t0["records"]["equal"], "warning_onsets": cs["warning_onsets"],
                 "latency_worst_ms": (t0["latency"]["worst_frame"] or {}).get("total_ms"),
                 "latency_budget_ms": t0["latency"]["budget_ms"]}

    demo = {"scenario": spec.name, "passed": summary["passed"], "criteria": summary["criteria"],
            "warning_onsets": summary["warning_onsets"], "range_rms_pct": summary["range_rms_pct"],
            "pose_solvers": solvers, "hmi": hmi, "report": str(rep), "timing": summary["timing"], "cosim": cosim}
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
    c = d.get("cosim")
    if c is not None:
        ons = ", ".join(f"{o['level'].lower()} TTC {o['ttc_true_s']} s" for o in c["warning_onsets"]) or "none"
        lines += [f"- co-simulation (FPGA {c['fpga']}, DSP {c['dsp']}, trial 0): {c['report']}/summary.md, "
                  f"{c['report']}/cosim.png; {'passed' if c['passed'] else 'FAILED'}; HMI bytes "
                  + ("equal to the golden-only run's" if c["hmi_equal"] else f"DIFFER: {c['hmi_first_diff']}")
                  + f"; records {'equal' if c['records_equal'] else 'DIFFER'}; device onsets {ons}; worst latency "
                  f"{c['latency_worst_ms']} ms (budget {c['latency_budget_ms']} ms)"]
    lines += ["", f"**{d['scenario']}: {'PASSED' if d['passed'] else 'FAILED'}**"]
    return "\n".join(lines) + "\n"

"""platefcw scenario: run scenarios through the golden pipeline and write their reports."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from platefcw.common import positive_int

HELP = """\
Run a built-in scenario (NAME), a scenario file (SPEC.yaml / .json, see docs/scenarios.md) or every built-in
one (all). Each scenario's seeded trials run frame by frame: kinematics -> render -> detection -> pose ->
track -> TTC -> warning -> HMI frames. Writes DIR/<scenario>/summary.json (scenario, passed, criteria,
warning_onsets), summary.md, plots.png, contact_sheet.png, hmi.bin + hmi_index.jsonl, timeline.csv and
hmi_device/ (the stream played to the HMI device emulator). Exit code 0 when every scenario passed, 1 when
any failed, 2 on bad input.

--engine truth uses the renderer's exact corners plus noise instead of the golden detector, to isolate
tracking and warning from plate location. --camera overrides the spec's camera (e.g. a 640 px wide camera
file for a quick look).
"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("scenario", help="run scenarios and write their reports (exit 1 if any failed)",
                       description=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", nargs="?", metavar="NAME|SPEC.yaml|all",
                   help="a built-in scenario name, a spec file, or all")
    p.add_argument("--report", default="build/scenarios", metavar="DIR",
                   help="report folder; one sub-folder per scenario (default build/scenarios)")
    p.add_argument("--trials", type=positive_int, help="number of seeded trials (default: the spec's)")
    p.add_argument("--engine", choices=("golden", "hls", "truth"),
                   help="corner engine (default: the spec's): golden (full pipeline), hls (the same with the HLS C "
                        "model as FPGA side: identical records, faster), truth (exact corners + noise)")
    p.add_argument("--camera", metavar="PRESET|FILE", help="override the spec's camera")
    p.add_argument("--list", action="store_true", help="list the built-in scenarios and exit")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--workers", type=positive_int, default=min(2, os.cpu_count() or 1),
                   help="trials run in this many processes (default: up to 2); results do not depend on it")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from golden.camera import get_camera
    from sim.scenarios import builtin_names, builtin_spec, resolve_specs, run_scenario, with_overrides, write_report

    if args.list:
        for name in builtin_names():
            s = builtin_spec(name)
            print(f"{name:24s} {s.description}")
        return 0
    if not args.scenario:
        raise ValueError("give a scenario: a built-in name (see --list), a spec file, or all")
    camera = get_camera(args.camera) if args.camera else None
    specs = [with_overrides(s, trials=args.trials, engine=args.engine, camera=camera)
             for s in resolve_specs(args.scenario)]
    root = Path(args.report)
    results = []
    for spec in specs:
        res = run_scenario(spec, progress=not args.quiet, workers=args.workers)
        summary = write_report(res, root / spec.name)
        results.append(summary)
        verdict = "passed" if summary["passed"] else "FAILED"
        onsets = ", ".join(f"{o['level'].lower()} t={o['time_s']:.2f} s TTC {_s(o['ttc_true_s'])}"
                           for o in summary["warning_onsets"] if o["trial"] == 0) or "no warning"
        print(f"{spec.name:24s} {verdict:7s} trial 0: {onsets}  ({summary['timing']['elapsed_s']:.1f} s)",
              flush=True)
        for c in summary["criteria"]:
            if not c["passed"]:
                print(f"    {c['name']}: required {c['required']}, measured {c['measured']}"
                      f"{'' if c['enforced'] else ' (informational)'}", flush=True)
    index = [{"scenario": s["scenario"], "passed": s["passed"]} for s in results]
    root.mkdir(parents=True, exist_ok=True)
    (root / "index.json").write_text(json.dumps(index, indent=2) + "\n", encoding="utf-8")
    failed = [s["scenario"] for s in results if not s["passed"]]
    print(f"report: {root}/index.json and one folder per scenario; "
          f"{len(results) - len(failed)} of {len(results)} passed"
          + (f"; failed: {', '.join(failed)}" if failed else ""), file=sys.stderr if failed else sys.stdout)
    return 1 if failed else 0


def _s(v: float | None) -> str:
    """A TTC from summary.json (None: infinite, nothing closing)."""
    return "inf" if v is None else f"{v:.2f} s"

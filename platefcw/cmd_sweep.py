"""platefcw sweep: run a scenario sweep on Dask distributed (or in process) and write its tables."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from platefcw.common import positive_int

HELP = """\
Run a sweep (docs/sweeps.md): base scenarios, axes to vary (speeds, headway, deceleration, plate, camera,
noise, pitch, engine, any scenario field by path) and seeded trials per point. Built-ins: fmvss127 (the FMVSS
No. 127 lead-vehicle grid), nhtsa (lvs, lvm, lvd x 7), no-alarm.

Every trial runs on Dask distributed: a LocalCluster of --workers single-threaded processes (default: one per
core), or the scheduler given by --scheduler; --in-process runs them here, one after another, with the same
results. Each result is stored in DIR/trials/<key>.json, the key a hash of the trial's resolved scenario and of
the code it runs: a killed sweep resumes where it stopped, a repeated one costs nothing. A failing trial is
retried once, then stored with its error and traceback.

Writes DIR/trials.csv (one row per trial; trials.parquet too with pyarrow), heat maps of the pass rate,
DIR/summary.md and summary.json with the failing trials, each with the command that replays it alone
(DIR/specs/<key>.yaml). Exit code 0 when every trial ran and every point met its rule, 1 otherwise, 2 on bad
input.
"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sweep", help="scenario sweeps on Dask distributed (resumable; exit 1 if any point failed)",
                       description=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sweep", nargs="?", metavar="SPEC.yaml|BUILTIN", help="a sweep file or a built-in sweep name")
    p.add_argument("--out", metavar="DIR", help="output folder (default build/sweeps/<sweep name>)")
    p.add_argument("--workers", type=positive_int, metavar="N",
                   help="LocalCluster worker processes, one thread each (default: the number of cores)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="use this running Dask scheduler and its workers")
    p.add_argument("--in-process", action="store_true", help="no Dask: run every trial in this process")
    p.add_argument("--engine", choices=("golden", "hls", "truth"),
                   help="detection engine for every trial (default: each base scenario's)")
    p.add_argument("--trials", type=positive_int, metavar="N", help="trials per point (default: the sweep's)")
    p.add_argument("--limit", type=positive_int, metavar="N", help="run at most N of the trials not yet done")
    p.add_argument("--retry-failed", action="store_true", help="run trials stored as failed again")
    p.add_argument("--report-only", action="store_true", help="run nothing: tables and summary from what is stored")
    p.add_argument("--list", action="store_true", help="list the built-in sweeps and exit")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from sim.sweeps import assign_keys, builtin_sweep_names, expand, resolve_sweep, run_sweep, write_report

    if args.list:
        for name in builtin_sweep_names():
            b = resolve_sweep(name)
            n = sum(g.points * g.trials for g in b.groups)
            print(f"{name:12s} {n:4d} trials  {b.description}")
        return 0
    if not args.sweep:
        raise ValueError("give a sweep: a built-in name (see --list) or a sweep .yaml file")
    if args.scheduler and args.in_process:
        raise ValueError("--scheduler and --in-process exclude each other")
    sweep = resolve_sweep(args.sweep, trials=args.trials)
    plans = expand(sweep, engine=args.engine)
    assign_keys(plans)
    out = Path(args.out) if args.out else Path("build/sweeps") / sweep.name
    points = len({p.point for p in plans})
    stats = None
    if args.report_only:
        from sim.sweeps.run import adopt_stored_plan

        now = {p.spec.detection.engine: p.code for p in plans}
        n = adopt_stored_plan(plans, out)
        then = {p.spec.detection.engine: p.code for p in plans}
        if n and then != now:
            print(f"report of stored results: {n} of {len(plans)} trials as planned in {out / 'sweep.json'} with "
                  f"code {then}; the code now is {now}", file=sys.stderr)
    else:
        where = ("in this process" if args.in_process else f"on the scheduler {args.scheduler}" if args.scheduler
                 else f"on a LocalCluster of {args.workers} workers" if args.workers
                 else "on a LocalCluster of one worker per core")
        print(f"sweep {sweep.name}: {points} points, {len(plans)} trials; running what is not done yet {where}; "
              f"results in {out}", file=sys.stderr, flush=True)
        stats = run_sweep(sweep, plans, out, in_process=args.in_process, workers=args.workers,
                          scheduler=args.scheduler, limit=args.limit, retry_failed=args.retry_failed,
                          progress=not args.quiet)
    s = write_report(sweep, plans, out, stats)
    t = s["totals"]
    if stats is not None:
        tpm = "" if stats.trials_per_min is None else f", {stats.trials_per_min:.1f} trials/min"
        print(f"ran {stats.to_run} ({stats.computed} ok, {stats.failed} failed, {stats.retried} retried), "
              f"{stats.cached} already done; {stats.elapsed_s:.1f} s{tpm}", flush=True)
    for g in s["groups"]:
        rate = "-" if g["pass_rate"] is None else f"{100 * g['pass_rate']:.0f} %"
        print(f"  {g['group']:28s} {g['passed']:4d}/{g['done']:<4d} trials passed ({rate}), "
              f"{g['points_passed']}/{g['points_judged']} points pass ({g['rule']})", flush=True)
    rate = "-" if t["pass_rate"] is None else f"{100 * t['pass_rate']:.1f} %"
    print(f"{sweep.name}: {t['passed']}/{t['done']} trials passed ({rate}), {t['errors']} errors, "
          f"{t['pending']} pending; {len(s['failing'])} failing trials listed with replay commands in "
          f"{out / 'summary.md'}", flush=True)
    if stats is not None and stats.stale:
        print(f"sweep: {stats.stale} trials were refused by workers running other code than planned (the sources "
              "changed while the sweep started); they are not stored: run the same command again",
              file=sys.stderr)
        return 1
    if stats is not None and stats.interrupted:
        print("sweep: interrupted; run the same command again to go on", file=sys.stderr)
        return 130
    bad = t["errors"] > 0 or t["points_passed"] < t["points_judged"]
    return 1 if bad else 0

"""Scenario sweeps at scale (docs/sweeps.md): a base scenario, axes to vary, seeded trials per point, run on
Dask distributed (or in this process) with every result stored under a hash of its resolved spec.

    from sim.sweeps import resolve_sweep, expand, run_sweep, write_report
    sweep = resolve_sweep("fmvss127")              # or a sweep .yaml file
    plans = expand(sweep, engine="truth")          # one TrialPlan per trial, each a whole scenario
    stats = run_sweep(sweep, plans, "build/sweeps/fmvss127", workers=2)   # resumable; cached trials cost nothing
    summary = write_report(sweep, plans, "build/sweeps/fmvss127")        # trials.csv, heat maps, summary.md

  spec.py     the sweep format: groups, named axes and scenario paths, ranges, trials and seeds; expansion
  keys.py     result keys: resolved spec + code fingerprint
  trial.py    one trial on a worker: scenario mapping in, JSON result out
  store.py    DIR/trials/<key>.json and DIR/specs/<key>.yaml, written atomically
  run.py      LocalCluster / existing scheduler / in-process execution, retry once, progress
  report.py   trials.csv (+ Parquet), heat maps, summary.md/.json with replay commands for failing trials
  bench.py    trials per minute against the worker count
  builtin/    fmvss127 (the FMVSS No. 127 lead-vehicle grid), nhtsa (lvs, lvm, lvd x 7), no-alarm
"""

from __future__ import annotations

from sim.sweeps.report import write_report
from sim.sweeps.run import RunStats, assign_keys, run_sweep
from sim.sweeps.spec import (
    SweepSpec,
    SweepSpecError,
    TrialPlan,
    builtin_sweep_names,
    expand,
    load_sweep,
    resolve_sweep,
    sweep_from_dict,
)

__all__ = ["RunStats", "SweepSpec", "SweepSpecError", "TrialPlan", "assign_keys", "builtin_sweep_names", "expand",
           "load_sweep", "resolve_sweep", "run_sweep", "sweep_from_dict", "write_report"]

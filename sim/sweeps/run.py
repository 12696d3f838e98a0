"""Runs a sweep's trials: on Dask distributed (a LocalCluster of single-threaded worker processes, or an
existing scheduler) or in this process, with the same results either way.

Before anything runs, every trial's scenario goes to DIR/specs/<key>.yaml and the plan to DIR/sweep.json.
Trials whose DIR/trials/<key>.json exists are done and cost nothing (a failed one too, unless retry_failed);
the rest run, each result written the moment it arrives, so a killed sweep resumes where it stopped. A trial
that raises (or whose worker dies) is run once more; if it fails again its error and traceback are stored as
its result (status "error") and it shows in every table: never dropped.
"""

from __future__ import annotations

import json
import logging
import os
import sys
import time
import traceback
import uuid
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from sim.sweeps.keys import RESULT_SCHEMA, code_fingerprint, trial_key
from sim.sweeps.spec import SweepSpec, TrialPlan
from sim.sweeps.store import TrialStore, write_atomic

TrialFn = Callable[[dict[str, Any]], dict[str, Any]]
MAX_ATTEMPTS = 2  # the first run and one retry


def default_trial_fn() -> TrialFn:
    from sim.sweeps.trial import run_payload

    return run_payload


def assign_keys(plans: Iterable[TrialPlan]) -> None:
    """Each trial's result key, from its resolved scenario and the code as it is now."""
    codes: dict[str, str] = {}
    for p in plans:
        e = p.spec.detection.engine
        if e not in codes:
            codes[e] = code_fingerprint(e)
        p.code = codes[e]
        p.key = trial_key(p.spec, p.code)


@dataclass
class RunStats:
    planned: int = 0  # trials in the sweep
    unique: int = 0  # distinct results (identical trials share one)
    cached: int = 0  # done before this run
    to_run: int = 0  # run this time (after --limit)
    computed: int = 0  # ended with a result this run
    failed: int = 0  # ended as an error this run (after the retry)
    retried: int = 0  # second attempts
    stale: int = 0  # refused by workers running other code than planned (not stored: run again)
    mode: str = ""
    workers: int = 0
    startup_s: float = 0.0  # starting or reaching the cluster
    compute_s: float = 0.0  # first trial sent -> last result stored
    elapsed_s: float = 0.0
    interrupted: bool = False
    computed_keys: list[str] = field(default_factory=list)

    @property
    def trials_per_min(self) -> float | None:
        n = self.computed + self.failed
        return 60.0 * n / self.compute_s if self.compute_s > 0 and n else None

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("computed_keys")
        d["trials_per_min"] = None if self.trials_per_min is None else round(self.trials_per_min, 2)
        for k in ("startup_s", "compute_s", "elapsed_s"):
            d[k] = round(d[k], 2)
        return d


class _Collector:
    """Takes each attempt's outcome; decides retry or final; stores the final record; keeps the counts."""

    def __init__(self, store: TrialStore, stats: RunStats, bar: Any) -> None:
        self.store = store
        self.stats = stats
        self.bar = bar
        self.attempts: dict[str, list[dict[str, Any]]] = {}
        self.t0 = time.perf_counter()  # reset when the first trial is sent
        self.t_last = self.t0  # the last final outcome

    def outcome(self, plan: TrialPlan, out: dict[str, Any] | None, error: str | None, tb: str | None,
                elapsed_s: float, worker: str = "", exc: BaseException | None = None) -> bool:
        """One attempt's outcome (out on success, else error and traceback). True when the trial is final."""
        from sim.sweeps.trial import CodeMismatch

        if isinstance(exc, CodeMismatch):  # not the trial's fault, nor a result of this code: keep nothing
            self.stats.stale += 1
            if self.stats.stale == 1:
                print(f"sweep: {error}; such trials are not stored, run the sweep again", file=sys.stderr)
            return True
        att = self.attempts.setdefault(plan.key, [])
        if out is not None:
            att.append({"status": "ok", "worker": out.get("worker", worker),
                        "elapsed_s": out.get("elapsed_s", round(elapsed_s, 3))})
            rec = {"schema": RESULT_SCHEMA, "key": plan.key, "status": "ok", "result": out["result"],
                   "attempts": att, "elapsed_s": att[-1]["elapsed_s"], "worker": att[-1]["worker"],
                   "code": plan.code}
            self.store.save(plan.key, rec)
            self.stats.computed += 1
            self.stats.computed_keys.append(plan.key)
            final = True
        else:
            att.append({"status": "error", "error": error, "traceback": tb, "worker": worker,
                        "elapsed_s": round(elapsed_s, 3)})
            final = len(att) >= MAX_ATTEMPTS
            if final:
                rec = {"schema": RESULT_SCHEMA, "key": plan.key, "status": "error", "result": None,
                       "error": error, "traceback": tb, "attempts": att, "elapsed_s": round(elapsed_s, 3),
                       "worker": worker, "code": plan.code}
                self.store.save(plan.key, rec)
                self.stats.failed += 1
                self.stats.computed_keys.append(plan.key)
                print(f"sweep: trial {plan.key} ({plan.group} {plan.label}, trial {plan.trial}) failed twice: "
                      f"{error}", file=sys.stderr)
            else:
                self.stats.retried += 1
        if final:
            self.t_last = time.perf_counter()
        if final and self.bar is not None:
            done = self.stats.computed + self.stats.failed
            rate = 60.0 * done / max(time.perf_counter() - self.t0, 1e-9)
            self.bar.set_postfix_str(f"done {self.stats.computed}, failed {self.stats.failed}, "
                                     f"retried {self.stats.retried}, {rate:.1f} trials/min", refresh=False)
            self.bar.update(1)
        return final


def _payload(plan: TrialPlan, on_worker: bool) -> dict[str, Any]:
    return {"key": plan.key, "scenario": plan.scenario, "code": plan.code, "engine": plan.spec.detection.engine,
            "check_code": on_worker, "single_thread": on_worker}


def _format_exc(e: BaseException) -> tuple[str, str]:
    return f"{type(e).__name__}: {e}", "".join(traceback.format_exception(type(e), e, e.__traceback__))


def _run_in_process(pending: list[TrialPlan], fn: TrialFn, col: _Collector) -> None:
    for plan in pending:
        final = False
        while not final:
            t0 = time.perf_counter()
            try:
                out = fn(_payload(plan, False))
            except Exception as e:  # noqa: BLE001 - every trial error is recorded, none stops the sweep
                msg, tb = _format_exc(e)
                final = col.outcome(plan, None, msg, tb, time.perf_counter() - t0, f"in-process pid {os.getpid()}",
                                    e)
            else:
                final = col.outcome(plan, out, None, None, time.perf_counter() - t0)


def _run_dask(pending: list[TrialPlan], fn: TrialFn, col: _Collector, stats: RunStats, workers: int,
              scheduler: str | None) -> None:
    from distributed import Client, LocalCluster, as_completed

    t0 = time.perf_counter()
    cluster = None
    if scheduler:
        client = Client(scheduler, timeout="30s")
        client.wait_for_workers(1, timeout=120)
        stats.mode = f"scheduler {scheduler}"
    else:
        # dashboard on a free port: None still binds 8787 (and warns when another cluster holds it)
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=logging.ERROR)
        client = Client(cluster)
        stats.mode = f"LocalCluster ({workers} worker processes, 1 thread each)"
    try:
        from sim.sweeps.trial import warm_up

        engines = sorted({p.spec.detection.engine for p in pending})
        client.run(warm_up, engines)  # imports and code fingerprints now, not in the first trials' time
        stats.workers = len(client.scheduler_info()["workers"])
        stats.startup_s = time.perf_counter() - t0
        col.t0 = col.t_last = time.perf_counter()
        token = uuid.uuid4().hex[:8]
        meta: dict[Any, tuple[TrialPlan, int, float]] = {}

        def submit(plan: TrialPlan, attempt: int) -> Any:
            f = client.submit(fn, _payload(plan, True), key=f"platefcw-trial-{plan.key}-a{attempt}-{token}",
                              pure=False)
            meta[f] = (plan, attempt, time.perf_counter())
            return f

        ac = as_completed([submit(p, 1) for p in pending])
        for fut in ac:
            plan, attempt, sent = meta.pop(fut)
            if fut.status == "finished":
                final = col.outcome(plan, fut.result(), None, None, time.perf_counter() - sent)
            else:
                exc: BaseException | None = None
                try:
                    exc = fut.exception()
                    msg = f"{type(exc).__name__}: {exc}"
                    tb = "".join(traceback.format_exception(type(exc), exc, fut.traceback()))
                except Exception as e:  # noqa: BLE001 - a cancelled or lost future has no exception to fetch
                    msg, tb = f"task {fut.status}: {type(e).__name__}: {e}", ""
                final = col.outcome(plan, None, msg, tb, time.perf_counter() - sent, "dask", exc)
            if not final:
                ac.add(submit(plan, attempt + 1))
            del fut
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def write_plan(sweep: SweepSpec, plans: list[TrialPlan], store: TrialStore) -> None:
    doc = {"sweep": sweep.name, "description": sweep.description, "source": sweep.source,
           "code": {p.spec.detection.engine: p.code for p in plans}, "spec": sweep.raw,
           "trials": [{"index": p.index, "key": p.key, "group": p.group, "point": p.point, "trial": p.trial,
                       "seed": p.seed, "axes": p.axes, "base": p.base} for p in plans]}
    write_atomic(store.root / "sweep.json", json.dumps(doc, indent=1, default=str) + "\n")


def adopt_stored_plan(plans: list[TrialPlan], out_dir: str | Path) -> int:
    """For a report of what is stored after the code changed: give each trial the key DIR/sweep.json recorded
    for it, where its stored scenario (DIR/specs/<key>.yaml) is exactly this trial's. Returns how many."""
    import yaml

    store = TrialStore(out_dir)
    p = store.root / "sweep.json"
    if not p.is_file():
        return 0
    doc = json.loads(p.read_text(encoding="utf-8"))
    rows = doc.get("trials", [])
    if len(rows) != len(plans):
        return 0
    codes = doc.get("code", {})
    n = 0
    for r, q in zip(rows, plans, strict=True):
        sp = store.spec_path(str(r.get("key")))
        if (r.get("group"), r.get("point"), r.get("trial")) != (q.group, q.point, q.trial) or not sp.is_file():
            continue
        if yaml.safe_load(sp.read_text(encoding="utf-8")) == q.scenario:
            q.key = r["key"]
            q.code = codes.get(q.spec.detection.engine, q.code)
            n += 1
    return n


def run_sweep(sweep: SweepSpec, plans: list[TrialPlan], out_dir: str | Path, *, in_process: bool = False,
              workers: int | None = None, scheduler: str | None = None, limit: int | None = None,
              retry_failed: bool = False, progress: bool = True, trial_fn: TrialFn | None = None) -> RunStats:
    """Run what is not done yet. plans need keys (assign_keys). Returns this run's counts and timing; on
    Ctrl-C the results so far are kept and stats.interrupted is set."""
    from tqdm import tqdm

    t_start = time.perf_counter()
    store = TrialStore(out_dir)
    if any(not p.key for p in plans):
        assign_keys(plans)
    for p in plans:
        store.write_spec(p.key, p.scenario)
    write_plan(sweep, plans, store)
    unique: dict[str, TrialPlan] = {}
    for p in plans:
        unique.setdefault(p.key, p)
    stats = RunStats(planned=len(plans), unique=len(unique))
    pending = []
    for key, p in unique.items():
        rec = store.load(key)
        if rec is None or (retry_failed and rec["status"] == "error"):
            pending.append(p)
    stats.cached = stats.unique - len(pending)
    if limit is not None:
        pending = pending[:limit]
    stats.to_run = len(pending)
    fn = trial_fn or default_trial_fn()
    n_workers = workers or os.cpu_count() or 1
    bar = tqdm(total=len(pending), desc=f"sweep {sweep.name}", unit="trial", file=sys.stderr, disable=not progress,
               dynamic_ncols=True, smoothing=0.05)
    col = _Collector(store, stats, bar)
    try:
        if not pending:
            stats.mode = "nothing to run"
        elif in_process:
            stats.mode, stats.workers = "in-process", 1
            col.t0 = col.t_last = time.perf_counter()
            _run_in_process(pending, fn, col)
        else:
            _run_dask(pending, fn, col, stats, n_workers, scheduler)
    except KeyboardInterrupt:
        stats.interrupted = True
    finally:
        bar.close()
        stats.compute_s = col.t_last - col.t0 if pending else 0.0
        stats.elapsed_s = time.perf_counter() - t_start
    return stats

"""One sweep trial, run wherever it is sent (a Dask worker or this process): scenario mapping in, JSON out.

run_payload validates the trial's scenario mapping, checks that this process runs the code the key was made
for, runs the one seeded trial through sim.scenarios.runner.run_trial and evaluates the scenario's criteria on
it. It raises on any failure: the caller records the error and its traceback and retries once.
"""

from __future__ import annotations

import math
import os
import time
from typing import Any

from sim.scenarios.criteria import all_passed, evaluate
from sim.scenarios.runner import TrialResult
from sim.scenarios.spec import ScenarioSpec, spec_from_dict

LEVELS = ("PRELIMINARY", "COLLISION", "FAULT")


class CodeMismatch(RuntimeError):
    """The process running a trial has other code than the one its result key was made for."""


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def where_am_i() -> str:
    try:
        from distributed import get_worker

        return f"{get_worker().address} pid {os.getpid()}"
    except (ImportError, ValueError):
        return f"in-process pid {os.getpid()}"


def summarize(spec: ScenarioSpec, res: TrialResult) -> dict[str, Any]:
    """What a sweep keeps of a trial: onsets per level, contact, minimum distance, criteria."""
    criteria = evaluate(spec.criteria, [res])
    gaps = [g.gap_true_m for g in res.logs if math.isfinite(g.gap_true_m)]
    if res.contact:
        min_distance: float | None = 0.0
    else:
        min_distance = min(gaps) if gaps else None
    first = {}
    for level in LEVELS:
        o = res.first_onset(level)
        first[level.lower()] = None if o is None else {
            "time_s": _r(o.time_s), "ttc_true_s": _r(o.ttc_true_s), "ttc_est_s": _r(o.ttc_est_s),
            "gap_true_m": _r(o.gap_true_m), "reason": o.reason}
    return {
        "passed": all_passed(criteria),
        "criteria": [c.to_json() for c in criteria],
        "first_onsets": first,
        "onsets": [{"level": o.level, "time_s": _r(o.time_s), "ttc_true_s": _r(o.ttc_true_s),
                    "ettc_true_s": _r(o.ettc_true_s), "ttc_est_s": _r(o.ttc_est_s),
                    "ttc_est_enhanced": o.ttc_est_enhanced, "gap_true_m": _r(o.gap_true_m),
                    "range_est_m": _r(o.range_est_m), "reason": o.reason} for o in res.onsets],
        "contact": res.contact,
        "contact_time_s": _r(res.contact_time_s),
        "min_distance_m": _r(min_distance),
        "start_ttc_s": _r(res.start_ttc_s),
        "end_time_s": _r(res.end_time_s),
        "frames": len(res.logs),
        "collision_warnings": sum(o.level == "COLLISION" for o in res.onsets),
        "preliminary_warnings": sum(o.level == "PRELIMINARY" for o in res.onsets),
    }


def warm_up(engines: list[str]) -> dict[str, str]:
    """Import the pipeline and fingerprint the code on a fresh worker (before its first trial is timed)."""
    import sim.scenarios.runner  # noqa: F401
    from sim.sweeps.keys import process_fingerprint

    if "hls" in engines:
        import sim.hls.engine  # noqa: F401
    return {e: process_fingerprint(e) for e in engines}


def run_payload(payload: dict[str, Any]) -> dict[str, Any]:
    """payload: {key, scenario (mapping), code (fingerprint), engine, check_code, single_thread}. Returns
    {result, worker, elapsed_s}; raises on any error. check_code (set on Dask workers): refuse the trial unless
    this process runs the code the key was made for."""
    from sim.scenarios.runner import run_trial
    from sim.sweeps.keys import process_fingerprint

    t0 = time.perf_counter()
    if payload.get("single_thread"):
        import cv2

        cv2.setNumThreads(1)  # one trial per core: no oversubscription by OpenCV's own threads
    here = process_fingerprint(payload["engine"])
    if payload.get("check_code", True) and here != payload["code"]:
        raise CodeMismatch(f"this process runs code {here}, the sweep planned with code {payload['code']}: the "
                           "sources changed since the sweep started, or this worker runs another checkout")
    spec = spec_from_dict(payload["scenario"], "", source=f"sweep trial {payload['key']}")
    res = run_trial(spec, 0)
    return {"result": summarize(spec, res), "worker": where_am_i(),
            "elapsed_s": round(time.perf_counter() - t0, 3)}

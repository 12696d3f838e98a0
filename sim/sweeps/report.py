"""A sweep's tables and summary, built from the plan and the stored trial results only.

  DIR/trials.csv        one row per trial (inputs, warning onsets per level, contact, minimum distance,
                        criteria); DIR/trials.parquet beside it when pyarrow is installed
  DIR/heatmap_*.png     pass rate over two inputs (e.g. subject speed x headway), one panel per facet value
  DIR/summary.md/.json  pass rates by group and point, the failing trials each with the command that replays
                        it alone (platefcw scenario DIR/specs/<key>.yaml)
Rows follow the plan's order (group, point, trial), never the order results arrived in, so the same sweep
gives the same table whichever way it ran.
"""

from __future__ import annotations

import csv
import json
import math
import re
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sim.scenarios.spec import CRITERIA_KEYS, G_MPS2, ScenarioSpec
from sim.sweeps.run import RunStats
from sim.sweeps.spec import SweepSpec, TrialPlan, fmt_value
from sim.sweeps.store import TrialStore, write_atomic

PLAN_COLUMNS = ("sweep", "group", "point", "trial", "key", "seed", "status", "passed")
INPUT_COLUMNS = ("scenario", "engine", "camera", "subject_speed_kmh", "lead_speed_kmh", "headway_m", "start_ttc_s",
                 "lead_decel_g", "lead_brake_at_s", "plate", "plate_prior", "sensor_sigma", "corner_noise_px",
                 "pitch_rms_deg", "pitch_amplitude_deg", "manual_brake", "duration_s", "fps")
RESULT_COLUMNS = ("contact", "contact_time_s", "min_distance_m", "preliminary_onset_s", "preliminary_ttc_s",
                  "collision_onset_s", "collision_ttc_s", "collision_ttc_est_s", "fault_onset_s", "fault_ttc_s",
                  "collision_warnings", "preliminary_warnings", "frames", "end_time_s")
TAIL_COLUMNS = ("attempts", "error")


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def inputs(plan: TrialPlan) -> dict[str, Any]:
    """The trial's main inputs read from its validated scenario (the same for named axes and paths)."""
    s: ScenarioSpec = plan.spec
    d: dict[str, Any] = {k: None for k in INPUT_COLUMNS}
    d.update(scenario=plan.base, engine=s.detection.engine, camera=s.camera.name,
             subject_speed_kmh=_r(s.own.speed_mps * 3.6), plate_prior=s.detection.plate_prior,
             sensor_sigma=s.noise.sensor_sigma, corner_noise_px=s.detection.corner_noise_px,
             pitch_rms_deg=s.pitch.rough_rms_deg, pitch_amplitude_deg=s.pitch.amplitude_deg,
             manual_brake=s.own.manual_brake is not None, duration_s=s.duration_s, fps=s.fps)
    if s.vehicles:
        v = s.vehicles[s.target_index]
        closing = s.own.speed_mps - v.speed_mps
        brake = next((e for e in v.events if e.accel_mps2 < 0), None)
        d.update(lead_speed_kmh=_r(v.speed_mps * 3.6), headway_m=_r(v.gap_m),
                 start_ttc_s=_r(v.gap_m / closing) if closing > 1e-9 else None, plate=v.plate,
                 lead_decel_g=None if brake is None else _r(-brake.accel_mps2 / G_MPS2),
                 lead_brake_at_s=None if brake is None else _r(brake.at_s))
    return d


def build_rows(sweep: SweepSpec, plans: Sequence[TrialPlan], store: TrialStore) -> list[dict[str, Any]]:
    extra_axes = [a for a in sweep.axis_names if a not in INPUT_COLUMNS]
    crit_names = [c for c in CRITERIA_KEYS if any(c in p.spec.criteria.names for p in plans)]
    rows = []
    for p in plans:
        rec = store.load(p.key)
        row: dict[str, Any] = {"sweep": sweep.name, "group": p.group, "point": p.point, "trial": p.trial,
                               "key": p.key, "seed": p.seed}
        status = "pending" if rec is None else rec["status"]
        res = rec["result"] if rec is not None and status == "ok" else None
        row["status"] = status
        row["passed"] = None if status == "pending" else bool(res is not None and res["passed"])
        row.update(inputs(p))
        for a in extra_axes:
            row[a] = p.axes.get(a)
        for c in RESULT_COLUMNS:
            row[c] = None
        for c in crit_names:
            row[f"{c}_passed"] = row[f"{c}_measured"] = None
        if res is not None:
            row.update(contact=res["contact"], contact_time_s=res["contact_time_s"],
                       min_distance_m=res["min_distance_m"], collision_warnings=res["collision_warnings"],
                       preliminary_warnings=res["preliminary_warnings"], frames=res["frames"],
                       end_time_s=res["end_time_s"])
            for level in ("preliminary", "collision", "fault"):
                o = res["first_onsets"].get(level)
                if o is not None:
                    row[f"{level}_onset_s"] = o["time_s"]
                    row[f"{level}_ttc_s"] = o["ttc_true_s"]
                    if level == "collision":
                        row["collision_ttc_est_s"] = o["ttc_est_s"]
            for c in res["criteria"]:
                row[f"{c['name']}_passed"] = c["passed"]
                row[f"{c['name']}_measured"] = c["measured"]
        row["attempts"] = None if rec is None else len(rec["attempts"])
        row["error"] = None if rec is None or status == "ok" else rec.get("error")
        rows.append(row)
    return rows


def _cell(v: Any) -> Any:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if not math.isfinite(v) else round(v, 4)
    if isinstance(v, (dict, list)):
        return json.dumps(v, sort_keys=True)
    return v


def write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = list(rows[0]) if rows else list(PLAN_COLUMNS)
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([_cell(r.get(c)) for c in cols])
    tmp.replace(path)


def write_parquet(path: Path, rows: list[dict[str, Any]]) -> bool:
    """The same table as Parquet when pyarrow is installed (optional: pip install 'platefcw[parquet]')."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return False
    cols = list(rows[0]) if rows else list(PLAN_COLUMNS)
    arrays = {}
    for c in cols:
        vals = [r.get(c) for r in rows]
        present = [v for v in vals if v is not None]
        if present and all(isinstance(v, bool) for v in present):
            arrays[c] = pa.array(vals, pa.bool_())
        elif present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
            arrays[c] = pa.array(vals, pa.int64())
        elif present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
            arrays[c] = pa.array([None if v is None else float(v) for v in vals], pa.float64())
        else:
            arrays[c] = pa.array([None if v is None else (v if isinstance(v, str) else str(_cell(v)))
                                  for v in vals], pa.string())
    pq.write_table(pa.table(arrays), path)
    return True


# ---- aggregation --------------------------------------------------------------------------------------------

def point_table(sweep: SweepSpec, plans: Sequence[TrialPlan], rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out: dict[int, dict[str, Any]] = {}
    for p, r in zip(plans, rows, strict=True):
        pt = out.setdefault(p.point, {"group": p.group, "point": p.point, "axes": p.axes, "trials": p.trials_at_point,
                                      "required": p.required_at_point, "done": 0, "passed": 0, "errors": 0,
                                      "contacts": 0, "_ttc": [], "_dist": []})
        if r["status"] == "pending":
            continue
        pt["done"] += 1
        pt["passed"] += bool(r["passed"])
        pt["errors"] += r["status"] == "error"
        pt["contacts"] += bool(r["contact"])
        if r["collision_ttc_s"] is not None:
            pt["_ttc"].append(r["collision_ttc_s"])
        if r["min_distance_m"] is not None:
            pt["_dist"].append(r["min_distance_m"])
    pts = []
    for pt in out.values():
        ttc, dist = pt.pop("_ttc"), pt.pop("_dist")
        pt["pass_rate"] = round(pt["passed"] / pt["done"], 4) if pt["done"] else None
        pt["collision_ttc_min_s"] = min(ttc) if ttc else None
        pt["collision_ttc_median_s"] = round(statistics.median(ttc), 4) if ttc else None
        pt["collision_warned"] = len(ttc)
        pt["min_distance_m"] = min(dist) if dist else None
        if pt["done"] < pt["trials"]:
            pt["verdict"] = "pending"
        else:
            pt["verdict"] = "pass" if pt["passed"] >= pt["required"] else "FAIL"
        pts.append(pt)
    return pts


def group_table(sweep: SweepSpec, points: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for g in sweep.groups:
        ps = [p for p in points if p["group"] == g.name]
        done = sum(p["done"] for p in ps)
        passed = sum(p["passed"] for p in ps)
        out.append({"group": g.name, "base": g.base, "points": len(ps), "trials": sum(p["trials"] for p in ps),
                    "done": done, "passed": passed, "errors": sum(p["errors"] for p in ps),
                    "pass_rate": round(passed / done, 4) if done else None,
                    "points_passed": sum(p["verdict"] == "pass" for p in ps),
                    "points_judged": sum(p["verdict"] != "pending" for p in ps),
                    "rule": f"{g.trials_required} of {g.trials} trials"})
    return out


def replay_command(store: TrialStore, key: str) -> str:
    spec = store.spec_path(key).resolve()
    return f"platefcw scenario {spec} --report {(store.root / 'replay' / key).resolve()}"


def failing(plans: Sequence[TrialPlan], rows: list[dict[str, Any]], store: TrialStore) -> list[dict[str, Any]]:
    out = []
    seen: set[str] = set()
    for p, r in zip(plans, rows, strict=True):
        if r["status"] == "pending" or r["passed"] or p.key in seen:
            continue
        seen.add(p.key)
        rec = store.load(p.key) or {}
        if r["status"] == "error":
            why = [f"error: {rec.get('error')}"]
        else:
            why = [f"{c['name']}: measured {c['measured']} {c.get('unit', '')}, required {c['required']}".strip()
                   for c in rec["result"]["criteria"] if c["enforced"] and not c["passed"]]
        out.append({"key": p.key, "group": p.group, "point": p.point, "axes": p.axes, "label": p.label,
                    "trial": p.trial, "seed": p.seed, "status": r["status"], "why": why,
                    "spec": str(store.spec_path(p.key)), "replay": replay_command(store, p.key)})
    return out


# ---- heat maps ----------------------------------------------------------------------------------------------

def _sort_key(v: Any) -> tuple[int, float, str]:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return (0, float(v), "")
    return (1, 0.0, str(v))


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", s).strip("-")


def heatmaps(sweep: SweepSpec, rows: list[dict[str, Any]], out_dir: Path) -> list[dict[str, Any]]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    made: list[dict[str, Any]] = []
    for h in sweep.heatmaps:
        sel = [r for r in rows if r["status"] != "pending" and (not h.groups or r["group"] in h.groups)
               and r.get(h.x) is not None and r.get(h.y) is not None]
        if not sel:
            made.append({"x": h.x, "y": h.y, "facet": h.facet, "file": None, "why": "no trial has both values"})
            continue
        facets = sorted({r.get(h.facet) if h.facet else None for r in sel}, key=_sort_key)
        xs = sorted({r[h.x] for r in sel}, key=_sort_key)
        ys = sorted({r[h.y] for r in sel}, key=_sort_key)
        n = len(facets)
        cols = min(n, 4)
        nrows = math.ceil(n / cols)
        w = max(3.2, 0.75 * len(xs) + 1.6)
        hgt = max(2.6, 0.45 * len(ys) + 1.4)
        fig, axes = plt.subplots(nrows, cols, figsize=(w * cols + 1.0, hgt * nrows + 0.6), squeeze=False)
        im = None
        for i, fv in enumerate(facets):
            ax = axes[i // cols][i % cols]
            grid = np.full((len(ys), len(xs)), np.nan)
            count = np.zeros((len(ys), len(xs)), dtype=int)
            passed = np.zeros((len(ys), len(xs)), dtype=int)
            for r in sel:
                if h.facet and r.get(h.facet) != fv:
                    continue
                yi, xi = ys.index(r[h.y]), xs.index(r[h.x])
                count[yi, xi] += 1
                passed[yi, xi] += bool(r["passed"])
            m = count > 0
            grid[m] = passed[m] / count[m]
            im = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap="RdYlGn", vmin=0.0, vmax=1.0,
                           aspect="auto")
            ax.set_facecolor("#dddddd")
            for yi in range(len(ys)):
                for xi in range(len(xs)):
                    if count[yi, xi]:
                        ax.text(xi, yi, f"{passed[yi, xi]}/{count[yi, xi]}", ha="center", va="center", fontsize=7)
            ax.set_xticks(range(len(xs)), [fmt_value(v) for v in xs], fontsize=7, rotation=45 if len(xs) > 8 else 0)
            ax.set_yticks(range(len(ys)), [fmt_value(v) for v in ys], fontsize=7)
            ax.set_xlabel(h.x, fontsize=8)
            ax.set_ylabel(h.y, fontsize=8)
            if h.facet:
                ax.set_title(f"{h.facet} = {fmt_value(fv)}", fontsize=8)
        for j in range(n, nrows * cols):
            axes[j // cols][j % cols].axis("off")
        fig.suptitle(h.title or f"{sweep.name}: pass rate (passed/trials), {h.y} vs {h.x}", fontsize=9)
        if im is not None:
            fig.colorbar(im, ax=axes, shrink=0.8, label="pass rate")
        name = f"heatmap_{_slug(h.x)}_vs_{_slug(h.y)}" + (f"_by_{_slug(h.facet)}" if h.facet else "") + ".png"
        fig.savefig(out_dir / name, dpi=100)
        plt.close(fig)
        made.append({"x": h.x, "y": h.y, "facet": h.facet, "file": name, "cells": int(len(xs) * len(ys))})
    return made


# ---- summary ------------------------------------------------------------------------------------------------

def _v(v: Any, unit: str = "") -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.2f}{unit}"
    return f"{v}{unit}"


def summary_markdown(s: dict[str, Any], sweep: SweepSpec) -> str:
    t = s["totals"]
    rate = "-" if t["pass_rate"] is None else f"{100 * t['pass_rate']:.1f} %"
    lines = [f"# sweep {s['sweep']}", "", s["description"], "",
             f"- trials: {t['trials']} ({t['points']} points); done {t['done']}, pending {t['pending']}, "
             f"errors {t['errors']}",
             f"- passed: {t['passed']} of {t['done']} done ({rate}); points passing their rule: "
             f"{t['points_passed']} of {t['points_judged']} judged",
             f"- code {', '.join(f'{k} {v}' for k, v in s['code'].items())}; summed trial time "
             f"{s['compute_s_total']:.0f} s"]
    r = s.get("run")
    if r:
        tpm = "-" if r["trials_per_min"] is None else f"{r['trials_per_min']:.1f}"
        lines.append(f"- this run: {r['mode']}; ran {r['to_run']} ({r['computed']} ok, {r['failed']} failed, "
                     f"{r['retried']} retried), {r['cached']} already done; {r['elapsed_s']:.0f} s wall "
                     f"({r['startup_s']:.0f} s start-up), {tpm} trials/min"
                     + (f"; {r['stale']} refused by workers running other code (run again)" if r["stale"] else "")
                     + (" - INTERRUPTED" if r["interrupted"] else ""))
    lines += ["", "## Pass rate by group", "", "| group | base | points | trials | passed | pass rate | points "
              "passing | rule per point |", "|---|---|---|---|---|---|---|---|"]
    for g in s["groups"]:
        pr = "-" if g["pass_rate"] is None else f"{100 * g['pass_rate']:.0f} %"
        lines.append(f"| {g['group']} | {g['base']} | {g['points']} | {g['done']}/{g['trials']} | {g['passed']} | "
                     f"{pr} | {g['points_passed']}/{g['points_judged']} | {g['rule']} |")
    for g in sweep.groups:
        pts = [p for p in s["points"] if p["group"] == g.name]
        axes = [a.name for a in g.axes]
        lines += ["", f"### {g.name} (base {g.base})", ""]
        head = axes + ["trials", "passed", "rate", "verdict", "collision onset TTC min / median (s)", "contacts",
                       "min distance (m)"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for p in pts:
            rate_p = "-" if p["pass_rate"] is None else f"{100 * p['pass_rate']:.0f} %"
            cells = [fmt_value(p["axes"][a]) for a in axes] + [
                f"{p['done']}/{p['trials']}", str(p["passed"]), rate_p, p["verdict"],
                f"{_v(p['collision_ttc_min_s'])} / {_v(p['collision_ttc_median_s'])} "
                f"({p['collision_warned']} warned)", str(p["contacts"]), _v(p["min_distance_m"])]
            lines.append("| " + " | ".join(cells) + " |")
    if s["heatmaps"]:
        lines += ["", "## Heat maps", ""]
        for h in s["heatmaps"]:
            if h["file"]:
                lines.append(f"![{h['y']} vs {h['x']}]({h['file']})")
            else:
                lines.append(f"- {h['y']} vs {h['x']}: not drawn ({h['why']})")
    lines += ["", f"## Failing trials ({len(s['failing'])})", ""]
    if not s["failing"]:
        lines.append("none")
    for f in s["failing"]:
        lines.append(f"- `{f['key']}` {f['group']} {f['label']}, trial {f['trial']} (seed {f['seed']}): "
                     + "; ".join(f["why"]))
        lines.append(f"  replay: `{f['replay']}`")
    return "\n".join(lines) + "\n"


def write_report(sweep: SweepSpec, plans: Sequence[TrialPlan], out_dir: str | Path,
                 stats: RunStats | None = None) -> dict[str, Any]:
    """trials.csv (+ .parquet), heat maps, summary.json and summary.md; returns the summary."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    store = TrialStore(out)
    rows = build_rows(sweep, plans, store)
    write_csv(out / "trials.csv", rows)
    files = {"csv": "trials.csv"}
    if write_parquet(out / "trials.parquet", rows):
        files["parquet"] = "trials.parquet"
    points = point_table(sweep, plans, rows)
    groups = group_table(sweep, points)
    maps = heatmaps(sweep, rows, out)
    fails = failing(plans, rows, store)
    done = [r for r in rows if r["status"] != "pending"]
    compute = 0.0
    for key in {p.key for p in plans}:
        rec = store.load(key)
        if rec is not None:
            compute += float(rec.get("elapsed_s") or 0.0)
    s: dict[str, Any] = {
        "sweep": sweep.name, "description": sweep.description, "source": sweep.source,
        "totals": {"trials": len(rows), "points": len(points), "done": len(done),
                   "pending": len(rows) - len(done), "errors": sum(r["status"] == "error" for r in rows),
                   "passed": sum(bool(r["passed"]) for r in done),
                   "pass_rate": round(sum(bool(r["passed"]) for r in done) / len(done), 4) if done else None,
                   "points_passed": sum(p["verdict"] == "pass" for p in points),
                   "points_judged": sum(p["verdict"] != "pending" for p in points)},
        "code": dict(sorted({p.spec.detection.engine: p.code for p in plans}.items())),
        "compute_s_total": round(compute, 1),
        "run": None if stats is None else stats.to_json(),
        "groups": groups, "points": points, "heatmaps": maps, "failing": fails, "files": files}
    s["files"].update({"summary_md": "summary.md", "summary_json": "summary.json", "specs": "specs/",
                       "trials": "trials/"})
    write_atomic(out / "summary.json", json.dumps(s, indent=1, allow_nan=False, default=str) + "\n")
    write_atomic(out / "summary.md", summary_markdown(s, sweep))
    return s

"""The co-simulation report of one scenario (DIR/<scenario>/), in the scenario report's style
(sim/scenarios/report.py): summary.json starts with "scenario", "passed", "criteria", "warning_onsets".

  criteria         the scenario's alarm criteria judged on the HMI device's timeline (collision warning onset
                   by true TTC; no collision warning), then the chain checks: HMI bytes equal the golden-only
                   run's (fault-free runs), records equal golden's frame by frame, the DSP exited 0, and the
                   latency budget (informational when a part has no count: HLS model, host build)
  warning_onsets   the device's alert onsets: level, scenario time, true TTC then (interpolated in the frame)
  golden_only      the same verdict on the golden-only run's stream (golden FPGA side -> bit-true twin)
  float_golden     the float golden scenario's verdict (sim.scenarios.criteria on the same trial)
  records, hmi     equality and the first difference (frame, byte offset)
  latency          latency.budget(): the worst frame against one frame period + 10 ms; latency.csv per frame

Files: summary.json, summary.md, cosim.png (range, TTC, alarm levels over time: chain vs golden, fault windows
shaded), frames.csv, latency.csv, hmi_chain.bin (what the device read), hmi_golden.bin, device_log.jsonl,
golden/ (the float golden scenario report of the trial).
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from sim.cosim.chain import ChainResult
from sim.cosim.latency import budget
from sim.scenarios.criteria import CriterionResult, all_passed, evaluate, no_collision_warning, onset_by_ttc
from sim.scenarios.report import onsets_json
from sim.scenarios.runner import ScenarioResult, TrialResult

LEVEL_VALUE = {"NONE": 0, "PRELIMINARY": 1, "COLLISION": 2, "FAULT": 3}


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def ttc_true_at(trial: TrialResult, t_s: float) -> float:
    """The true TTC at scenario time t_s: the last frame's at or before t_s, less the time since it."""
    logs = [g for g in trial.logs if g.t_s <= t_s + 1e-9]
    if not logs:
        return math.inf
    g = logs[-1]
    return g.ttc_true_s - (t_s - g.t_s) if math.isfinite(g.ttc_true_s) else math.inf


def device_onsets(events: list[Any], trial: TrialResult) -> list[dict[str, Any]]:
    """Rises of the alert level the device received (its alert events), with the true TTC then."""
    out, prev = [], 0
    for e in events:
        if e.kind != "alert":
            continue
        lv = LEVEL_VALUE.get(str(e.data["level"]), 0)
        if lv > prev:
            out.append({"level": str(e.data["level"]), "time_s": _r(e.t), "ttc_true_s": _r(ttc_true_at(trial, e.t)),
                        "trial": trial.trial, "ttc_est_s": _r(e.data["ttc_ms"] / 1000.0)
                        if e.data.get("ttc_ms") is not None else None})
        prev = lv
    return out


def alarm_criteria(spec: Any, onsets_per_trial: list[list[dict[str, Any]]]) -> list[CriterionResult]:
    """The scenario's alarm criteria on device onsets (one list per trial)."""
    c = spec.criteria
    out: list[CriterionResult] = []
    if c.collision_warning_by_ttc_s is not None:
        firsts = [next((o for o in ons if o["level"] == "COLLISION"), None) for ons in onsets_per_trial]
        out.append(onset_by_ttc([None if o is None else (math.inf if o["ttc_true_s"] is None else o["ttc_true_s"])
                                 for o in firsts], c.collision_warning_by_ttc_s, c.trials_required))
    if c.no_collision_warning:
        out.append(no_collision_warning([sum(o["level"] == "COLLISION" for o in ons) for ons in onsets_per_trial]))
    return out


def first_hmi_diff(chain: bytes, golden_frames: list[bytes]) -> dict[str, Any] | None:
    """None when the chain's HMI bytes equal the golden-only run's, else the first differing byte's offset,
    the frame whose bytes hold that offset, and both bytes (None past an end)."""
    golden = b"".join(golden_frames)
    if chain == golden:
        return None
    n = min(len(chain), len(golden))
    i = next((k for k in range(n) if chain[k] != golden[k]), n)
    ends = np.cumsum([len(b) for b in golden_frames])
    frame = int(np.searchsorted(ends, i, side="right")) if len(ends) else 0
    return {"offset": i, "frame": min(frame, max(len(golden_frames) - 1, 0)),
            "chain": chain[i] if i < len(chain) else None, "golden": golden[i] if i < len(golden) else None,
            "chain_bytes": len(chain), "golden_bytes": len(golden)}


def _check(name: str, required: str, measured: float | None, passed: bool, unit: str = "",
           enforced: bool = True, **detail: Any) -> CriterionResult:
    return CriterionResult(name, required, measured, passed, enforced, unit, detail)


def trial_summary(r: ChainResult) -> dict[str, Any]:
    """Everything of one trial (JSON-ready)."""
    tr = r.recording.trial
    on_chain = device_onsets(r.device_events, tr)
    on_golden = device_onsets(r.golden.events, tr)
    rec_bad = [f for f in r.frames if f.records_equal is False]
    state_bad = [f for f in r.frames if f.state_diff]
    hmi_diff = first_hmi_diff(r.device_rx, r.golden.hmi)
    mhz, src = r.fpga_clock
    lat = budget([f.latency for f in r.frames], mhz, src)
    acks = [f.ack for f in r.frames if f.ack is not None]
    return {
        "trial": r.trial, "seed": r.spec.seed + r.trial, "frames": len(r.frames),
        "onsets": on_chain, "golden_only_onsets": on_golden, "float_golden_onsets": onsets_json([tr]),
        "records": {"frames_compared": sum(f.records_equal is not None for f in r.frames),
                    "equal": not rec_bad and not state_bad,
                    "first_diff": None if not rec_bad else {"frame": rec_bad[0].number,
                                                            "detail": rec_bad[0].records_diff},
                    "first_state_diff": None if not state_bad else {"frame": state_bad[0].number,
                                                                    "detail": state_bad[0].state_diff},
                    "frames_differing": len(rec_bad)},
        "link": {"bytes": sum(f.link_bytes for f in r.frames), "rois": sum(f.rois for f in r.frames),
                 "frames_equal_golden_only": sum(f.link_equal for f in r.frames)},
        "hmi": {"device_bytes": len(r.device_rx), "dsp_bytes": len(r.dsp_hmi), "golden_only_bytes":
                len(r.golden_hmi), "equal": hmi_diff is None, "first_diff": hmi_diff,
                "device_wrote_back_bytes": len(r.device_back), "pty": r.pty},
        "dsp": {"kind": r.options.dsp, "exit_code": r.dsp_exit, "frame_acks": len(acks),
                "resets": sum(f.reset for f in r.frames)},
        "latency": lat,
        "timing": {k: round(v, 2) for k, v in r.timing.items()},
    }


def latency_criterion(lat: list[dict[str, Any]]) -> CriterionResult:
    """The latency requirement over the trials' latency.budget() summaries: judged on the alarm-change frames
    only (measured: the worst alarm onset); the worst frame overall and the count of frames over the budget ride
    along in the detail, not judged. Enforced when every part has a count (RTL + QEMU)."""
    n_alarm = sum(len(x["alarm_frames"]) for x in lat)
    worst_alarm = max((x["worst_alarm_frame"]["alarm_ms"] for x in lat if x["worst_alarm_frame"]), default=None)
    worst_any = max((x["worst_frame"] for x in lat if x["worst_frame"]), key=lambda r: r["total_ms"], default=None)
    return _check("latency_budget_ms", f"every alarm-state change: last pixel -> first ALERT_STATE copy at the HMI "
                  f"<= {lat[0]['budget_ms']} ms ({n_alarm} alarm-change frame(s); other frames informational)",
                  worst_alarm, all(x["within"] is not False for x in lat), "ms",
                  enforced=all(x["complete"] for x in lat), alarm_frames=n_alarm,
                  over_budget_alarm_frames=[a["frame"] for x in lat for a in x["alarm_frames"] if not a["within"]],
                  worst_frame_overall=None if worst_any is None else
                  {k: worst_any[k] for k in ("frame", "t_s", "total_ms", "what")},
                  frames_over_budget=sum(x["frames_over_budget"] for x in lat))


def build_summary(results: list[ChainResult]) -> dict[str, Any]:
    r0 = results[0]
    s = r0.spec
    trials = [trial_summary(r) for r in results]
    fault_free = not r0.faults
    crit = alarm_criteria(s, [t["onsets"] for t in trials])
    g_crit = alarm_criteria(s, [t["golden_only_onsets"] for t in trials])
    f_crit = evaluate(s.criteria, [r.recording.trial for r in results])
    hmi_bad = [t for t in trials if not t["hmi"]["equal"]]
    crit.append(_check("hmi_equal_golden_only", "byte for byte (fault-free runs)",
                       None if not hmi_bad else float(hmi_bad[0]["hmi"]["first_diff"]["offset"]),
                       not hmi_bad, "first differing byte offset", enforced=fault_free,
                       first_diff=None if not hmi_bad else hmi_bad[0]["hmi"]["first_diff"]))
    rec_bad = [t for t in trials if not t["records"]["equal"]]
    crit.append(_check("records_equal_golden", "every frame byte for byte, locator state carried",
                       float(sum(t["records"]["frames_differing"] for t in trials)), not rec_bad,
                       "frames differing", first_diff=None if not rec_bad else
                       (rec_bad[0]["records"]["first_diff"] or rec_bad[0]["records"]["first_state_diff"])))
    codes = [t["dsp"]["exit_code"] for t in trials]
    crit.append(_check("dsp_exit_ok", "firmware exit code 0 after STOP (self-test passed)",
                       None if codes[0] is None else float(max(c or 0 for c in codes)),
                       all(c == 0 for c in codes), "exit code"))
    lat = [t["latency"] for t in trials]
    crit.append(latency_criterion(lat))
    onsets = [o for t in trials for o in t["onsets"]]
    return {
        "scenario": s.name, "passed": all_passed(crit), "criteria": [c.to_json() for c in crit],
        "warning_onsets": onsets,
        "description": s.description, "fpga": r0.options.fpga, "dsp": r0.options.dsp,
        "camera": s.camera.name, "image_size": [s.camera.width, s.camera.height], "fps": s.fps,
        "faults": [_fault_json(f) for f in r0.faults],
        "golden_only": {"passed": all_passed(g_crit), "criteria": [c.to_json() for c in g_crit],
                        "warning_onsets": [o for t in trials for o in t["golden_only_onsets"]]},
        "float_golden": {"passed": all_passed(f_crit), "criteria": [c.to_json() for c in f_crit],
                         "warning_onsets": [o for t in trials for o in t["float_golden_onsets"]]},
        "verdicts_equal": all_passed(crit[:len(g_crit)]) == all_passed(g_crit),
        "trials": trials,
        "latency": lat[0] if len(lat) == 1 else {"per_trial": lat},
        "timing": {"elapsed_s": round(sum(r.timing.get("chain_s", 0.0) + r.timing.get("golden_only_s", 0.0)
                                          for r in results), 2),
                   "frames": sum(len(r.frames) for r in results)},
    }


def _fault_json(f: Any) -> dict[str, Any]:
    return {"kind": f.kind, "start_s": f.start_s, "end_s": f.end_s, "rate": f.rate}


def write_frames_csv(path: Path, r: ChainResult) -> None:
    cols = ("frame", "t_s", "delivered", "aborted", "records_equal", "link_bytes", "link_equal", "rois", "ack_status",
            "hmi_bytes", "hmi_sent_s", "reset", "render_s", "fpga_s", "dsp_s", "relay_s", "records_diff")
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        for f in r.frames:
            w.writerow([f.number, round(f.t_s, 4), int(f.delivered), int(f.aborted),
                        "" if f.records_equal is None else int(f.records_equal), f.link_bytes, int(f.link_equal),
                        f.rois, "" if f.ack is None else f.ack.get("status"), len(f.hmi),
                        "" if f.hmi_sent_s is None else round(f.hmi_sent_s, 6), int(f.reset),
                        *(round(f.stage_s.get(k, 0.0), 4) for k in ("render_s", "fpga_s", "dsp_s", "relay_s")),
                        f.records_diff or ""])


def write_latency_csv(path: Path, r: ChainResult) -> None:
    rows = [f.latency for f in r.frames]
    if not rows:
        path.write_text("")
        return
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: ("" if v is None else v) for k, v in row.items()} for row in rows)


def _level_steps(events: list[Any], end_s: float) -> tuple[list[float], list[int]]:
    ts, lv = [0.0], [0]
    for e in events:
        if e.kind == "display":
            v = LEVEL_VALUE.get(str(e.data["level"]), 0)
            if v == 0 and e.data.get("fault_display"):
                v = LEVEL_VALUE["FAULT"]  # what the device shows: a warning first, else the fault
            if v != lv[-1]:
                ts.append(e.t)
                lv.append(v)
    ts.append(end_s)
    lv.append(lv[-1])
    return ts, lv


def plot(path: Path, r: ChainResult) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tr = r.recording.trial
    t = tr.column("t_s")
    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for a in ax:
        for f in r.faults:
            a.axvspan(f.start_s, f.end_s if f.end_s > f.start_s else f.start_s + 0.02, color="grey", alpha=0.25,
                      lw=0)
    g = tr.column("gap_true_m")
    ax[0].plot(t, g, "k-", lw=2, label="true gap")
    ax[0].plot(t, tr.column("range_est_m"), "-", color="tab:blue", label="float golden track")
    ax[0].set_ylabel("range (m)")
    ax[0].legend(fontsize=7, loc="upper right")
    shaded = f"; faults shaded: {', '.join(f.kind for f in r.faults)}" if r.faults else ""
    ax[0].set_title(f"{r.spec.name}: co-simulation {r.options.fpga} -> {r.options.dsp} -> pty -> HMI device, "
                    f"trial {r.trial}{shaded}", fontsize=9)
    tt, te = tr.column("ttc_true_s"), tr.column("ttc_est_s")
    ft = np.array([f.number / r.spec.fps for f in r.recording.frames])
    tw = np.array(r.golden.ttc_s, dtype=np.float64)
    ax[1].plot(t, np.where(tt < 20, tt, np.nan), "k-", lw=2, label="true")
    ax[1].plot(t, np.where(te < 20, te, np.nan), "-", color="tab:blue", label="float golden")
    ax[1].plot(ft, np.where(tw < 20, tw, np.nan), "--", color="tab:orange", label="bit-true DSP (golden-only)")
    ons = [o for o in device_onsets(r.device_events, tr) if o["ttc_true_s"] is not None]
    for o in ons:
        ax[1].plot([o["time_s"]], [o["ttc_true_s"]], "v", color="red" if o["level"] == "COLLISION" else "orange",
                   ms=8, label=f"chain {o['level'].lower()} onset")
    if r.spec.criteria.collision_warning_by_ttc_s is not None:
        ax[1].axhline(r.spec.criteria.collision_warning_by_ttc_s, color="k", lw=0.8, ls=":",
                      label=f"required by {r.spec.criteria.collision_warning_by_ttc_s:g} s")
    ax[1].set_ylim(0, 8)
    ax[1].set_ylabel("TTC (s)")
    ax[1].legend(fontsize=7, loc="upper right")
    end = tr.end_time_s
    ax[2].step(t, tr.column("level"), where="post", color="tab:blue", lw=2, label="float golden (warning stage)")
    xs, ys = _level_steps(r.golden.events, end)
    ax[2].step(xs, np.array(ys) + 0.04, where="post", color="tab:orange", label="golden-only stream at the device")
    xs, ys = _level_steps(r.device_events, end)
    ax[2].step(xs, np.array(ys) - 0.04, where="post", color="tab:red", label="chain at the HMI device (pty)")
    ax[2].set_yticks([0, 1, 2, 3], ["none", "prelim.", "collision", "fault"])
    ax[2].set_ylabel("alarm level")
    ax[2].legend(fontsize=7, loc="upper left")
    ax[-1].set_xlabel("scenario time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_report(results: list[ChainResult], out_dir: str | Path,
                 sources: tuple[str, str, str] | None = None) -> dict[str, Any]:
    """Every file of the report into out_dir (created); returns summary.json's content. sources: the source
    digests (chain.source_digest) when golden was imported, when the firmware was built and at the end; when
    the first two differ the report says the firmware and the twin may be two versions of the tree."""
    from sim.scenarios.report import write_report as scenario_report

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summary = build_summary(results)
    r0 = results[0]
    files = {"summary": str(out / "summary.json"), "plot": str(out / "cosim.png"),
             "frames": str(out / "frames.csv"), "latency": str(out / "latency.csv"),
             "hmi_chain": str(out / "hmi_chain.bin"), "hmi_golden": str(out / "hmi_golden.bin"),
             "device_log": str(out / "device_log.jsonl"), "golden_report": str(out / "golden")}
    plot(out / "cosim.png", r0)
    write_frames_csv(out / "frames.csv", r0)
    write_latency_csv(out / "latency.csv", r0)
    (out / "hmi_chain.bin").write_bytes(r0.device_rx)
    (out / "hmi_golden.bin").write_bytes(r0.golden_hmi)
    with open(out / "device_log.jsonl", "w", encoding="utf-8") as fh:
        for e in r0.device_events:
            fh.write(json.dumps(e.as_json()) + "\n")
    trials = [r.recording.trial for r in results]
    scenario_report(ScenarioResult(r0.spec, trials, sum(t.elapsed_s for t in trials)), out / "golden",
                    device_replay=False)
    summary["files"] = files
    if sources is not None:
        summary["sources"] = {"imported": sources[0], "built": sources[1], "end": sources[2],
                              "build_consistent": sources[0] == sources[1],
                              "changed_during_run": sources[1] != sources[2]}
    (out / "summary.json").write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n", encoding="utf-8")
    (out / "summary.md").write_text(summary_markdown(summary), encoding="utf-8")
    return summary


def _onset_text(ons: list[dict[str, Any]]) -> str:
    return ", ".join(f"{o['level'].lower()} t={o['time_s']} s TTC {o['ttc_true_s']} s" for o in ons) or "no warning"


def _ms(v: float | None, nd: int = 2) -> str:
    return "-" if v is None else f"{v:.{nd}f}"


def latency_markdown(lat: dict[str, Any], max_alarm_rows: int = 12) -> list[str]:
    """The latency table: every alarm-change frame (the requirement) and the worst frame overall (shown, not
    judged), each with its parts and what its HMI bytes are."""
    b = lat["budget_ms"]
    out = [f"latency budget: {lat['requirement']}.", "",
           f"Parts: FPGA {lat['fpga_clock_mhz']} MHz ({lat['fpga_clock_source']}); firmware {lat['fw_clock']}; "
           f"serial {lat['serial']}. DSP wait: the frame waits for the firmware to finish the frames before it "
           "(one core); line wait: the serial line still busy.", "",
           "| row | frame | t (s) | FPGA ms (cycles) | DSP wait ms | firmware ms (instructions) | line wait ms | "
           "serial ms (bytes) | last pixel -> ms | verdict | HMI bytes are |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]

    def row(name: str, r: dict[str, Any], alarm: bool) -> str:
        if alarm:
            ser = f"{_ms(r['alarm_serial_ms'])} to the 1st copy ({_ms(r['serial_ms'])} all {r['hmi_bytes']} bytes)"
            tot, verdict = r["alarm_ms"], "within" if r["alarm_ms"] <= b else "**OVER** (fails)"
        else:
            ser = f"{_ms(r['serial_ms'])} ({r['hmi_bytes']})"
            tot = r["total_ms"]
            verdict = ("alarm change: judged above" if r.get("alarm_change") else
                       "within" if tot <= b else "over, not an alarm change: not judged")
        fw = "-" if r["fw_ms"] is None else f"{_ms(r['fw_ms'])} ({r['fw_instructions']})"
        fp = "-" if r["fpga_ms"] is None else f"{_ms(r['fpga_ms'], 3)} ({r['rtl_cycles']})"
        return (f"| {name} | {r['frame']} | {r['t_s']} | {fp} | {_ms(r['dsp_wait_ms'])} | {fw} | "
                f"{_ms(r['line_wait_ms'])} | {ser} | **{_ms(tot)}** | {verdict} | {r['what']} |")

    alarms = lat["alarm_frames"]
    worst_alarm = (lat["worst_alarm_frame"] or {}).get("frame")
    shown = alarms if len(alarms) <= max_alarm_rows else \
        sorted(sorted(alarms, key=lambda r: -r["alarm_ms"])[:max_alarm_rows], key=lambda r: r["frame"])
    for r in shown:
        out.append(row("alarm onset (worst)" if r["frame"] == worst_alarm else "alarm onset", r, True))
    if not alarms:
        out.append("| alarm onset | - | - | - | - | - | - | - | - | no alarm-state change in the run: nothing "
                   "to judge | - |")
    if len(alarms) > len(shown):
        out.append(f"| ({len(alarms) - len(shown)} more alarm changes, all shorter: latency.csv) | | | | | | | | | | |")
    if lat["worst_frame"]:
        out.append(row("worst frame overall", lat["worst_frame"], False))
    out += ["", f"Frames over {b} ms (whole burst): {lat['frames_over_budget']} of {lat['frames']}"
            + (f" (frames {', '.join(map(str, lat['frames_over_budget_list'][:20]))}"
               f"{', ...' if lat['frames_over_budget'] > 20 else ''})" if lat["frames_over_budget"] else "")
            + f"; max over frames: FPGA {_ms(lat['max_fpga_ms'], 3)} ms, DSP wait {_ms(lat['max_dsp_wait_ms'])} ms, "
              f"firmware {_ms(lat['max_fw_ms'])} ms, serial {_ms(lat['max_serial_ms'])} ms. Per frame: latency.csv."]
    return out


def summary_markdown(s: dict[str, Any]) -> str:
    lines = [f"# co-simulation {s['scenario']}: {'PASSED' if s['passed'] else 'FAILED'}", "", s.get("description", ""),
             "", f"FPGA {s['fpga']}, DSP {s['dsp']}, camera {s['camera']} {s['image_size']}, {s['fps']} frames/s, "
             f"{len(s['trials'])} trial(s)" + (f", faults: {', '.join(f['kind'] for f in s['faults'])}"
                                               if s["faults"] else ""), "",
             "| criterion | required | measured | passed |", "|---|---|---|---|"]
    for c in s["criteria"]:
        m = "-" if c["measured"] is None else f"{c['measured']:.3f} {c['unit']}"
        tag = "" if c.get("enforced", True) else " (informational)"
        lines.append(f"| {c['name']}{tag} | {c['required']} | {m} | {'yes' if c['passed'] else 'NO'} |")
    src = s.get("sources", {})
    if src and not src["build_consistent"]:
        lines += ["", "**The sources changed between importing golden and building the firmware** (digest "
                  f"{src['imported']} -> {src['built']}): the firmware and the twin may be two versions; run it "
                  "again."]
    elif src.get("changed_during_run"):
        lines += ["", f"(Sources changed during the run, digest {src['built']} -> {src['end']}: the firmware and "
                  "golden were loaded before; an RTL or HLS rebuild during the run would pick the change up.)"]
    lines += ["", "| run | verdict | onsets (trial 0) |", "|---|---|---|",
              f"| chain (HMI device on the pty) | {'passed' if s['passed'] else 'FAILED'} | "
              f"{_onset_text([o for o in s['warning_onsets'] if o['trial'] == 0])} |",
              f"| golden-only (golden FPGA side -> bit-true twin) | "
              f"{'passed' if s['golden_only']['passed'] else 'FAILED'} | "
              f"{_onset_text([o for o in s['golden_only']['warning_onsets'] if o['trial'] == 0])} |",
              f"| float golden scenario | {'passed' if s['float_golden']['passed'] else 'FAILED'} | "
              f"{_onset_text([o for o in s['float_golden']['warning_onsets'] if o['trial'] == 0])} |"]
    for t in s["trials"]:
        h, rc, lat = t["hmi"], t["records"], t["latency"]
        d = h["first_diff"]
        lines += ["", f"## trial {t['trial']} ({t['frames']} frames)", "",
                  f"- records: {rc['frames_compared']} frames compared, "
                  + ("all equal to golden's" if rc["equal"] else
                     f"DIFFER: {rc['first_diff'] or rc['first_state_diff']}"),
                  f"- link: {t['link']['bytes']} bytes, {t['link']['rois']} ROIs",
                  f"- HMI: the device read {h['device_bytes']} bytes (golden-only {h['golden_only_bytes']}): "
                  + ("byte for byte equal" if d is None else
                     f"first difference at byte {d['offset']} (frame {d['frame']}): chain {d['chain']}, "
                     f"golden {d['golden']}"),
                  f"- DSP {t['dsp']['kind']}: exit code {t['dsp']['exit_code']}, {t['dsp']['frame_acks']} FRAME_ACKs",
                  "", *latency_markdown(lat),
                  "", "wall time (s): " + ", ".join(f"{k} {v}" for k, v in t["timing"].items())]
    return "\n".join(lines) + "\n"

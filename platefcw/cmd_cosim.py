"""platefcw cosim: scenarios through the whole hardware/firmware chain and the serial HMI (docs/cosim.md)."""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Any, TextIO

from platefcw.common import positive_int

HELP = """\
Co-simulate scenarios through the whole chain, frame by frame:

  render the scenario trial -> plate locator (--fpga rtl: the Verilator harness of rtl/; hls: the HLS C
  model) -> records checked byte for byte against golden's -> FPGA->DSP link (records, ROI pixels, own
  motion, FRAME_END) -> firmware (--dsp qemu: the STM32F405 build on QEMU netduinoplus2 over its USART;
  host: the host build) -> HMI bytes -> a real pty at 115200 baud in scenario time -> the HMI device
  emulator.

Beside it runs the golden-only run (golden's FPGA side -> the same link packing -> golden's bit-true DSP
twin). On a fault-free run the HMI bytes the device reads must equal the golden-only run's byte for byte.

SCENARIO is a built-in name (platefcw scenario --list) or a spec file (.yaml/.json, docs/scenarios.md) that
may add a `faults:` list. Writes DIR/<scenario>/: summary.json (scenario, passed, criteria, warning_onsets;
the chain's verdict from the HMI device's alarm timeline next to the golden-only and float golden verdicts),
summary.md, cosim.png, frames.csv, latency.csv (the latency budget per frame), hmi_chain.bin,
hmi_golden.bin, device_log.jsonl, golden/ (the float golden scenario report); DIR/summary.md and
DIR/index.json over all scenarios given.

Several scenarios run side by side, one process each (--jobs, default up to 3), each with its own QEMU,
harness jobs and pty; the harness processes of all of them share --rtl-slots (default: the cores). The
results are those of a one-at-a-time run (--jobs 1); progress shows one bar (or, not on a terminal, prefixed
lines) per scenario and one summary table at the end.

The latency budget (issue 8: last pixel -> alarm onset under one frame period at 30 frames/s + 10 ms) is
judged on the frames whose HMI output changes the alarm state (an ALERT_STATE change); the worst frame overall
is shown with what its bytes are (e.g. the start-up CONFIG burst) but not judged (docs/cosim.md).

Exit code 0 when every scenario passed, 1 when any failed, 2 on bad input (unknown scenario, bad spec,
bad fault). Needs Verilator (make setup) for --fpga rtl and qemu-system-arm + arm-none-eabi-gcc for
--dsp qemu. The QEMU USART takes roughly 30 kB/s: a 1928x1208 scenario needs minutes (docs/cosim.md).
"""

FAULT_HELP = ("inject a fault (repeatable): KIND@START-END[:RATE] in scenario seconds, e.g. dropout@2.0-2.5 or "
              "serial_bit_errors@0-6:1e-3; kinds: dropout frozen black malformed_lines link_corrupt "
              "serial_bit_errors serial_drop hmi_disconnect dsp_reset")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("cosim", help="scenarios through RTL/HLS -> firmware (QEMU/host) -> pty -> HMI device; report",
                       description=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", nargs="+", metavar="SCENARIO|SPEC.yaml", help="built-in scenario names or spec files")
    p.add_argument("--fpga", choices=("rtl", "hls"), default="rtl",
                   help="FPGA side: rtl (Verilator harness, default) or hls (HLS C model)")
    p.add_argument("--dsp", choices=("qemu", "host"), default="qemu",
                   help="DSP side: qemu (target firmware on netduinoplus2, default) or host (host build)")
    p.add_argument("--report", default="build/cosim", metavar="DIR",
                   help="report folder; one sub-folder per scenario (default build/cosim)")
    p.add_argument("--trials", type=positive_int, default=1,
                   help="seeded trials per scenario (default 1: the chain is slow)")
    p.add_argument("--camera", metavar="PRESET|FILE", help="override the scenario's camera")
    p.add_argument("--fault", action="append", default=[], metavar="KIND@START-END[:RATE]", help=FAULT_HELP)
    p.add_argument("--waves", action="store_true",
                   help="--fpga rtl: an FST waveform of the first frame into DIR/<scenario>/waves.fst")
    p.add_argument("--jobs", "-j", type=positive_int, default=None,
                   help="scenarios at a time, one process each (default: min(3, scenarios))")
    p.add_argument("--rtl-slots", type=positive_int, default=None,
                   help="harness processes at a time over all scenarios of a parallel run (default: the cores)")
    p.add_argument("--dsp-slots", type=positive_int, default=None,
                   help="QEMUs running at a time in a parallel run, each pinned to a core of its own, the others "
                        "paused (default: half the cores, at least 1)")
    p.add_argument("--rtl-nice", type=int, default=None, metavar="N",
                   help="nice value of the harness processes (default: 5 in a parallel run, so QEMU's latency-bound "
                        "hand-offs come first on an idle host; 0 when other jobs load it, or one at a time)")
    p.add_argument("--rtl-workers", type=positive_int, default=None,
                   help="harness processes at a time per scenario (default: 2 with --dsp qemu, which is paused "
                        "while it waits for them; a parallel run: --rtl-slots)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


def parse_faults(texts: list[str]) -> tuple[Any, ...]:
    if not texts:
        return ()
    from sim.cosim.chain import faults_module

    F = faults_module()
    if F is None:
        raise ValueError("--fault needs sim/cosim/faults.py (fault injection), which is not in this tree yet")
    out = []
    for t in texts:
        try:
            out.append(F.parse_fault(t))
        except (ValueError, TypeError) as e:
            raise ValueError(f"--fault {t!r}: {e}") from None
    return tuple(out)


def check_tools(fpga: str, dsp: str) -> None:
    """Fail before the long run when a tool the chain needs is missing, saying how to get it."""
    from platefcw.cli import CliError

    if fpga == "rtl":
        from sim.rtl.engine import verilator_env

        try:
            verilator_env()
        except RuntimeError as e:
            raise CliError(f"--fpga rtl needs Verilator: {e}") from None
    if dsp == "qemu":
        from sim.fw.qemu import tools_missing

        missing = tools_missing()
        if missing:
            raise CliError(f"--dsp qemu needs {', '.join(missing)}: apt-get install qemu-system-arm "
                           "gcc-arm-none-eabi libnewlib-arm-none-eabi (make setup does it), or use --dsp host")


def cosim_scenario(spec: Any, opts: Any, out_dir: Path, digests: tuple[str, str] | None = None) -> dict[str, Any]:
    """Every trial of spec through the chain; the report written to out_dir; its summary. A tool that fails
    (a build, QEMU, the harness) ends the run with its message. digests: sim.cosim.chain.source_digest() when
    the golden side was imported and after the firmware was built (default: both now, the firmware built by
    the chain); the report flags a difference (two versions of the sources met)."""
    from platefcw.cli import CliError
    from sim.cosim.chain import run_chain, source_digest
    from sim.cosim.report import write_report

    check_tools(opts.fpga, opts.dsp)
    d0, d1 = (source_digest(), source_digest()) if digests is None else digests
    try:
        results = [run_chain(spec, opts, i) for i in range(spec.trials)]
    except RuntimeError as e:
        raise CliError(f"{spec.name}: {e}") from e
    return write_report(results, out_dir, sources=(d0, d1, source_digest()))


def run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from golden.camera import get_camera
    from sim.cosim import dsp as D
    from sim.cosim.chain import ChainOptions, load_cosim_spec, source_digest
    from sim.fw.pipeline import spec_config
    from sim.scenarios import with_overrides

    camera = get_camera(args.camera) if args.camera else None
    cli_faults = parse_faults(args.fault)
    loaded = [load_cosim_spec(a) for a in args.scenario]  # every input checked before the long run starts
    if args.waves and args.fpga != "rtl":
        raise ValueError("--waves needs --fpga rtl (the waveform is the RTL's)")
    check_tools(args.fpga, args.dsp)
    root = Path(args.report)
    specs = [(with_overrides(spec, trials=args.trials, camera=camera), faults) for spec, faults in loaded]
    digest = source_digest()
    n = len(specs)
    jobs = min(args.jobs or min(3, n), n)
    if args.fpga == "rtl":  # once here: the scenarios' processes would all build the harness into one folder
        from sim.rtl.engine import build_harness

        build_harness()
        if args.waves:
            build_harness(waves=True)
    elfs: dict[str, Path] = {}
    if args.dsp == "qemu" and jobs == 1:  # every scenario's firmware now, from the sources golden was imported from
        print(f"cosim: building the firmware for {', '.join(s.name for s, _ in specs)}", flush=True)
        for spec, _ in specs:
            elfs[spec.name] = D.build_target(spec_config(spec), D.COSIM_BUILD / spec.name)
    # (a parallel run builds each scenario's firmware in its own process, which imports golden anew: the digests
    # are then taken there, around the build, while the other scenarios are already running)
    built = source_digest()
    slots = args.rtl_slots or os.cpu_count() or 2
    items = []
    for spec, faults in specs:
        out = root / spec.name
        opts = ChainOptions(fpga=args.fpga, dsp=args.dsp, faults=faults + cli_faults, progress=not args.quiet,
                            waves=(out / "waves.fst").resolve() if args.waves else None,
                            rtl_workers=args.rtl_workers or (slots if jobs > 1 else 2),
                            rtl_nice=args.rtl_nice if args.rtl_nice is not None else RTL_NICE if jobs > 1 else 0,
                            elf=elfs.get(spec.name))
        items.append((spec, replace(opts), out))
    errors: list[BaseException] = []
    summaries = run_scenarios(items, (digest, built if args.dsp == "qemu" else digest), jobs=jobs, rtl_slots=slots,
                              dsp_slots=args.dsp_slots or max(1, (os.cpu_count() or 2) // 2), progress=not args.quiet,
                              errors=errors)
    root.mkdir(parents=True, exist_ok=True)
    # scenarios of earlier commands into the same DIR stay in the index and the combined summary
    old = json.loads((root / "index.json").read_text()) if (root / "index.json").is_file() else []
    names = {s["scenario"] for s in summaries}
    index = [e for e in old if e.get("scenario") not in names and (Path(e["report"]) / "summary.json").is_file()]
    index += [{"scenario": s["scenario"], "passed": s["passed"], "report": str(root / s["scenario"])}
              for s in summaries]
    (root / "index.json").write_text(json.dumps(index, indent=2) + "\n", encoding="utf-8")
    every = [json.loads((Path(e["report"]) / "summary.json").read_text()) for e in index]
    (root / "summary.md").write_text(combined_markdown(every), encoding="utf-8")
    print("", combined_markdown(summaries), sep="\n", end="", flush=True)
    failed = [s["scenario"] for s in summaries if not s["passed"]]
    print(f"report: {root}/summary.md, one folder per scenario; {len(summaries) - len(failed)} of "
          f"{len(summaries)} passed" + (f"; failed: {', '.join(failed)}" if failed else ""),
          file=sys.stderr if failed else sys.stdout)
    if errors:  # the scenarios that ended are in the index and the summary; the first error ends the command
        raise errors[0]
    return 1 if failed else 0


# ------------------------------------------------------------------------------------- several at a time

RTL_NICE = 5  # a parallel run starts the harness processes at this nice value: QEMU's hand-offs come first


def _header(spec: Any, opts: Any) -> str:
    return (f"cosim {spec.name}: {spec.frames} frames at {spec.camera.width}x{spec.camera.height}, "
            f"{opts.fpga} -> {opts.dsp} -> pty -> HMI device, {spec.trials} trial(s)")


def run_scenarios(items: list[tuple[Any, Any, Path]], digests: tuple[str, str], *, jobs: int = 1,
                  rtl_slots: int = 2, dsp_slots: int = 1, progress: bool = True,
                  out: TextIO | None = None, errors: list[BaseException] | None = None) -> list[dict[str, Any]]:
    """Each (spec, ChainOptions, report folder) through cosim_scenario; the summaries in the order given.
    jobs > 1: that many scenarios at a time, each in its own process (spawned: its own QEMU, harness jobs, pty
    and HMI device), their harness processes sharing rtl_slots; every scenario's chain is the same as alone,
    so the results are those of jobs=1 (the timing fields apart). A scenario that fails with an error does not
    stop the others; the first error is raised once all have ended, or, given an `errors` list, appended to it
    and the other scenarios' summaries returned (serial runs as before: an error ends the run)."""
    stream = out or sys.stdout
    if jobs <= 1 or len(items) <= 1:
        res = []
        for spec, opts, folder in items:
            print(_header(spec, opts), file=stream, flush=True)
            folder.mkdir(parents=True, exist_ok=True)
            s = cosim_scenario(spec, opts, folder, digests)
            res.append(s)
            print(_line(s), file=stream, flush=True)
        return res
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    ctx = mp.get_context("spawn")  # no fork of a process with threads (the pty, tqdm's monitor)
    events = ctx.Queue()
    slots = ctx.BoundedSemaphore(rtl_slots)
    cores = ctx.Queue()  # the cores a QEMU may run on, one QEMU each: the last cores first
    n_cpu = os.cpu_count() or 1
    for k in range(min(dsp_slots, n_cpu)):
        cores.put(n_cpu - 1 - k)
    view = _Progress([(spec.name, spec.frames * spec.trials) for spec, _, _ in items], progress, stream)
    for spec, opts, _ in items:
        view.say(spec.name, _header(spec, opts))
    results: list[dict[str, Any] | None] = [None] * len(items)
    failures: list[tuple[str, BaseException]] = []
    with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx, initializer=_worker_init,
                             initargs=(events, slots, cores)) as ex:
        futs = {ex.submit(_worker, spec, opts, folder, digests): i for i, (spec, opts, folder) in enumerate(items)}
        pending = set(futs)
        try:
            while pending:
                done, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                view.drain(events)
                for f in done:
                    i = futs[f]
                    name = items[i][0].name
                    try:
                        results[i] = f.result()
                        view.finished(name, _line(results[i]))
                    except BaseException as e:  # noqa: BLE001 -- raised below, once the others have ended
                        failures.append((name, e))
                        view.finished(name, f"  ERROR: {e}")
        except BaseException:  # Ctrl-C (the workers get it too and close their QEMU): start no further scenario
            ex.shutdown(wait=False, cancel_futures=True)
            raise
        finally:
            view.drain(events)
            view.close()
    if failures and errors is None:
        raise failures[0][1]
    if errors is not None:
        errors += [e for _, e in failures]
    return [r for r in results if r is not None]


def _worker_init(events: Any, slots: Any, cores: Any) -> None:
    from sim.cosim import chain

    chain.RTL_SLOTS = slots
    chain.DSP_CORES = cores
    chain.PROGRESS_SINK = lambda name, stage, n: events.put((name, stage, n, time.monotonic()))


def _worker(spec: Any, opts: Any, folder: Path, digests: tuple[str, str]) -> dict[str, Any]:
    from dataclasses import replace

    from sim.cosim import chain
    from sim.cosim import dsp as D
    from sim.fw.pipeline import spec_config

    if opts.dsp == "qemu" and opts.elf is None:  # the scenario's firmware, from the sources golden came from here
        d0 = chain.source_digest()
        opts = replace(opts, elf=D.build_target(spec_config(spec), D.COSIM_BUILD / spec.name))
        digests = (d0, chain.source_digest())
    if chain.PROGRESS_SINK is not None:
        chain.PROGRESS_SINK(spec.name, "start", 0)
    folder.mkdir(parents=True, exist_ok=True)
    return cosim_scenario(spec, opts, folder, digests)


class _Progress:
    """One line of progress per scenario of a parallel run: a tqdm bar each on a terminal (frames through the
    whole chain, the frames rendered beside), else prefixed lines at most every `every_s` per scenario."""

    def __init__(self, scenarios: list[tuple[str, int]], enabled: bool, out: TextIO, every_s: float = 30.0) -> None:
        self.enabled, self.out, self.every_s = enabled, out, every_s
        self.total = dict(scenarios)
        self.state = {name: {"render": 0, "dsp": 0, "t0": None, "said": 0.0} for name, _ in scenarios}
        self.bars: dict[str, Any] = {}
        self.tty = enabled and hasattr(out, "isatty") and out.isatty()
        if self.tty:
            from tqdm import tqdm

            w = max(len(n) for n, _ in scenarios)
            self.bars = {name: tqdm(total=total, desc=f"{name:<{w}} queued", unit="frame", position=k, file=out,
                                    leave=True, dynamic_ncols=True)
                         for k, (name, total) in enumerate(scenarios)}
            self.width = w

    def say(self, name: str, text: str) -> None:
        if self.tty:
            from tqdm import tqdm

            tqdm.write(text, file=self.out)
        else:
            print(text if text.startswith(("cosim", "[")) else f"[{name}] {text.strip()}", file=self.out, flush=True)

    def drain(self, events: Any) -> None:
        import queue

        while True:
            try:
                name, stage, n, t = events.get_nowait()
            except queue.Empty:
                return
            st = self.state.get(name)
            if st is None:
                continue
            if stage == "start":
                st["t0"] = t
                if self.tty:
                    self.bars[name].set_description(f"{name:<{self.width}} chain")
                    self.bars[name].reset(self.total[name])
                elif self.enabled:
                    print(f"[{name}] started", file=self.out, flush=True)
                continue
            st[stage] = n
            if self.tty:
                b = self.bars[name]
                b.n = st["dsp"]
                b.set_postfix_str(f"rendered {st['render']}", refresh=False)
                b.refresh()
            elif self.enabled and (t - st["said"] >= self.every_s or st["dsp"] == self.total[name]):
                st["said"] = t
                el = "" if st["t0"] is None else f", {t - st['t0']:.0f} s"
                print(f"[{name}] {st['dsp']}/{self.total[name]} frames through the chain, {st['render']} "
                      f"rendered{el}", file=self.out, flush=True)

    def finished(self, name: str, line: str) -> None:
        if self.tty:  # a scenario may end before its nominal frame count (the contact ends the trial)
            b = self.bars[name]
            b.total = b.n
            b.set_description(f"{name:<{self.width}} done")
            b.refresh()
        self.say(name, f"[{name}] {line.strip()}")

    def close(self) -> None:
        for b in self.bars.values():
            b.close()


def _line(s: dict[str, Any]) -> str:
    t = s["trials"][0]
    d = t["hmi"]["first_diff"]
    ons = ", ".join(f"{o['level'].lower()} TTC {o['ttc_true_s']} s" for o in s["warning_onsets"] if o["trial"] == 0)
    return (f"  {'passed' if s['passed'] else 'FAILED'}: device onsets {ons or 'none'}; golden-only "
            f"{'passed' if s['golden_only']['passed'] else 'FAILED'}, float golden "
            f"{'passed' if s['float_golden']['passed'] else 'FAILED'}; HMI "
            f"{'equal' if d is None else 'DIFFERS at byte ' + str(d['offset']) + ' (frame ' + str(d['frame']) + ')'}"
            f" ({t['hmi']['device_bytes']} bytes); records {'equal' if t['records']['equal'] else 'DIFFER'}; "
            f"{_latency_text(t['latency'])}; {s['timing']['elapsed_s']} s")


def _latency_text(lat: dict[str, Any]) -> str:
    """Alarm onsets (judged) and the worst frame overall (shown), e.g. for the summary line and table."""
    a, w = lat.get("worst_alarm_frame"), lat.get("worst_frame") or {}
    n = len(lat.get("alarm_frames", []))
    alarm = "no alarm change" if a is None else \
        f"alarm onset worst {a['alarm_ms']} ms (frame {a['frame']}, {a['alarm_change']}; {n} change(s)) " \
        f"{'within' if lat['within'] else 'OVER'} {lat['budget_ms']} ms"
    what = str(w.get("what", "")).split(":")[0]
    return f"{alarm}; worst frame {w.get('total_ms')} ms (frame {w.get('frame')}: {what})"


def combined_markdown(summaries: list[dict[str, Any]]) -> str:
    lines = ["# co-simulation", "", "| scenario | chain | golden-only | float golden | collision onset TTC (chain) "
             "| HMI bytes | records | alarm onset latency (judged) | worst frame (shown) | wall |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        t = s["trials"][0]
        coll = next((o for o in s["warning_onsets"] if o["level"] == "COLLISION" and o["trial"] == 0), None)
        d = t["hmi"]["first_diff"]
        lat = t["latency"]
        w = lat["worst_frame"] or {}
        a = lat.get("worst_alarm_frame")
        alarm = "no alarm change" if a is None else (
            f"{a['alarm_ms']} ms, frame {a['frame']} {a['alarm_change']} (worst of {len(lat['alarm_frames'])}): "
            f"{'within' if lat['within'] else '**OVER**'} {lat['budget_ms']} ms")
        lines.append(
            f"| {s['scenario']} ({s['fpga']} + {s['dsp']}) | {'passed' if s['passed'] else 'FAILED'} | "
            f"{'passed' if s['golden_only']['passed'] else 'FAILED'} | "
            f"{'passed' if s['float_golden']['passed'] else 'FAILED'} | "
            f"{'-' if coll is None else str(coll['ttc_true_s']) + ' s'} | "
            f"{t['hmi']['device_bytes']} {'equal' if d is None else 'differ at ' + str(d['offset'])} | "
            f"{'equal' if t['records']['equal'] else 'DIFFER'} ({t['records']['frames_compared']} frames) | "
            f"{alarm} | {w.get('total_ms')} ms (frame {w.get('frame')}: {str(w.get('what', '')).split(':')[0]}) | "
            f"{s['timing']['elapsed_s']} s |")
    mixed = [s["scenario"] for s in summaries if not s.get("sources", {}).get("build_consistent", True)]
    if mixed:
        lines += ["", f"**{', '.join(mixed)}: the sources changed between importing golden and building the "
                  "firmware**: run again for a clean result."]
    if summaries:
        lat = summaries[0]["trials"][0]["latency"]
        lines += ["", f"Latency requirement: last pixel -> alarm onset (the first copy of an ALERT_STATE change at "
                  f"the HMI device) under one frame period at 30 frames/s + 10 ms ({lat['budget_ms']} ms), judged "
                  "on the frames whose HMI output changes the alarm state; the worst frame overall (whole burst) is "
                  "shown with what its bytes are, not judged.",
                  "", f"FPGA clock: {lat['fpga_clock_mhz']} MHz, {lat['fpga_clock_source']}; firmware: "
                  f"{lat['fw_clock']}; serial: {lat['serial']}.", "",
                  "Per scenario: summary.md, cosim.png, latency.csv, frames.csv in its folder."]
    return "\n".join(lines) + "\n"

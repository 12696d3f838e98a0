"""platefcw cosim: scenarios through the whole hardware/firmware chain and the serial HMI (docs/cosim.md)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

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
    p.add_argument("--rtl-workers", type=positive_int, default=1,
                   help="harness processes at a time (default 1: QEMU keeps a core)")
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
    elfs: dict[str, Path] = {}
    if args.dsp == "qemu":  # every scenario's firmware now, from the sources the golden twin was imported from
        print(f"cosim: building the firmware for {', '.join(s.name for s, _ in specs)}", flush=True)
        for spec, _ in specs:
            elfs[spec.name] = D.build_target(spec_config(spec), D.COSIM_BUILD / spec.name)
    built = source_digest()
    summaries = []
    for spec, faults in specs:
        out = root / spec.name
        opts = ChainOptions(fpga=args.fpga, dsp=args.dsp, faults=faults + cli_faults, progress=not args.quiet,
                            waves=(out / "waves.fst").resolve() if args.waves else None,
                            rtl_workers=args.rtl_workers, elf=elfs.get(spec.name))
        out.mkdir(parents=True, exist_ok=True)
        print(f"cosim {spec.name}: {spec.frames} frames at {spec.camera.width}x{spec.camera.height}, "
              f"{args.fpga} -> {args.dsp} -> pty -> HMI device, {spec.trials} trial(s)", flush=True)
        s = cosim_scenario(spec, replace(opts), out, (digest, built if args.dsp == "qemu" else digest))
        summaries.append(s)
        print(_line(s), flush=True)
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
    failed = [s["scenario"] for s in summaries if not s["passed"]]
    print(f"report: {root}/summary.md, one folder per scenario; {len(summaries) - len(failed)} of "
          f"{len(summaries)} passed" + (f"; failed: {', '.join(failed)}" if failed else ""),
          file=sys.stderr if failed else sys.stdout)
    return 1 if failed else 0


def _line(s: dict[str, Any]) -> str:
    t = s["trials"][0]
    d = t["hmi"]["first_diff"]
    ons = ", ".join(f"{o['level'].lower()} TTC {o['ttc_true_s']} s" for o in s["warning_onsets"] if o["trial"] == 0)
    lat = t["latency"]["worst_frame"] or {}
    return (f"  {'passed' if s['passed'] else 'FAILED'}: device onsets {ons or 'none'}; golden-only "
            f"{'passed' if s['golden_only']['passed'] else 'FAILED'}, float golden "
            f"{'passed' if s['float_golden']['passed'] else 'FAILED'}; HMI "
            f"{'equal' if d is None else 'DIFFERS at byte ' + str(d['offset']) + ' (frame ' + str(d['frame']) + ')'}"
            f" ({t['hmi']['device_bytes']} bytes); records {'equal' if t['records']['equal'] else 'DIFFER'}; "
            f"worst latency {lat.get('total_ms')} ms; {s['timing']['elapsed_s']} s")


def combined_markdown(summaries: list[dict[str, Any]]) -> str:
    lines = ["# co-simulation", "", "| scenario | chain | golden-only | float golden | collision onset TTC (chain) "
             "| HMI bytes | records | worst latency | wall |", "|---|---|---|---|---|---|---|---|---|"]
    for s in summaries:
        t = s["trials"][0]
        coll = next((o for o in s["warning_onsets"] if o["level"] == "COLLISION" and o["trial"] == 0), None)
        d = t["hmi"]["first_diff"]
        lat = t["latency"]
        w = lat["worst_frame"] or {}
        lines.append(
            f"| {s['scenario']} ({s['fpga']} + {s['dsp']}) | {'passed' if s['passed'] else 'FAILED'} | "
            f"{'passed' if s['golden_only']['passed'] else 'FAILED'} | "
            f"{'passed' if s['float_golden']['passed'] else 'FAILED'} | "
            f"{'-' if coll is None else str(coll['ttc_true_s']) + ' s'} | "
            f"{t['hmi']['device_bytes']} {'equal' if d is None else 'differ at ' + str(d['offset'])} | "
            f"{'equal' if t['records']['equal'] else 'DIFFER'} ({t['records']['frames_compared']} frames) | "
            f"{w.get('total_ms')} ms (frame {w.get('frame')}; budget {lat['budget_ms']} ms) | "
            f"{s['timing']['elapsed_s']} s |")
    mixed = [s["scenario"] for s in summaries if not s.get("sources", {}).get("build_consistent", True)]
    if mixed:
        lines += ["", f"**{', '.join(mixed)}: the sources changed between importing golden and building the "
                  "firmware**: run again for a clean result."]
    if summaries:
        lat = summaries[0]["trials"][0]["latency"]
        lines += ["", f"FPGA clock: {lat['fpga_clock_mhz']} MHz, {lat['fpga_clock_source']}; firmware: "
                  f"{lat['fw_clock']}; serial: {lat['serial']}.", "",
                  "Per scenario: summary.md, cosim.png, latency.csv, frames.csv in its folder."]
    return "\n".join(lines) + "\n"

"""platefcw synth: yosys + nextpnr (PyPI YoWASP builds) for ECP5 and iCE40, the ULX3S bitstream, flashing.

Writes OUT/synth.json and OUT/synth.md (LUTs, FFs, block RAMs, DSPs, Fmax per clock, critical path) and each
target's logs and reports under OUT/<target>/. Exit 1 when a target misses its requirement (ecp5: Fmax >= 75
MHz; ulx3s: 25 MHz), 2 when the tools are missing. --flash loads OUT/ulx3s/ulx3s.bit into a ULX3S with
openFPGALoader (building it first if it is missing or older than its sources).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from platefcw.common import positive_int


def add_parser(sub: argparse._SubParsersAction) -> None:
    from sim.synth.flow import TARGETS

    targets = "\n".join(f"  {t.name:6s} {t.device}, {t.frame}, target {t.freq_mhz} MHz: {t.note}"
                        for t in TARGETS.values())
    p = sub.add_parser("synth", help="FPGA synthesis, place and route, ULX3S bitstream and flashing",
                       description=__doc__.split("\n\n")[0] + "\n\ntargets:\n" + targets,
                       epilog="examples:\n  platefcw synth --out build/synth\n"
                              "  platefcw synth --target ulx3s --out build/synth      # the bitstream\n"
                              "  platefcw synth --flash --out build/synth             # load it into a ULX3S",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--target", action="append", choices=[*TARGETS, "all"],
                   help="target to build (repeatable); default: ecp5, ice40 and ulx3s")
    p.add_argument("--out", default="build/synth", metavar="DIR", help="output directory (default build/synth)")
    p.add_argument("--seed", type=positive_int, default=1, help="nextpnr placement seed (default 1)")
    p.add_argument("--rtl", metavar="DIR",
                   help="read pl_*.v and pl_params.vh from DIR (inside the repository) instead of rtl/, to evaluate "
                        "a candidate change")
    p.add_argument("--force", action="store_true",
                   help="run the full synthesis even when the memory inventory says the design cannot fit")
    p.add_argument("--flash", action="store_true",
                   help="load the ULX3S bitstream with openFPGALoader -b ulx3s (build it first if stale)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from sim.synth import flow

    out = Path(args.out)
    try:
        flow.use_rtl(Path(args.rtl) if args.rtl else None)
        if args.flash:
            if args.target:
                raise ValueError("--flash takes no --target (it always loads the ulx3s bitstream)")
            # no loader: say so before spending minutes on a bitstream
            bit = flow.ensure_bitstream(out, args.seed) if shutil.which("openFPGALoader") else flow.bitstream_path(out)
            code, msg = flow.flash(bit)
            print(f"platefcw synth: error: {msg}" if code else msg, file=sys.stderr if code else sys.stdout)
            return code
        names = list(flow.TARGETS) if not args.target or "all" in args.target else list(dict.fromkeys(args.target))
        results = flow.run(names, out, args.seed, force=args.force)
    except flow.SynthError as e:
        raise ValueError(str(e)) from None  # printed as one line, exit 2
    print(flow.markdown(results))
    print(f"platefcw synth: wrote {out / 'synth.json'} and {out / 'synth.md'}")
    bad = flow.failed(results, names)
    if bad:
        missed = ", ".join(f"{n} ({results['targets'][n]['status']})" for n in bad)
        print(f"platefcw synth: requirement missed: {missed}")
        return 1
    return 0

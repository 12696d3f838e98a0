"""platefcw: one command-line entry point, one subcommand per job.

Every subcommand lives in its own module (platefcw/cmd_<name>.py) with `add_parser(subparsers)` and
`run(args) -> int`. Errors the user can fix (bad values, unknown presets, unreadable files) are printed as
one line `platefcw <cmd>: error: ...` with exit code 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

# subcommand name -> module; imported lazily so `platefcw --help` stays fast
COMMANDS = {
    "pose": "platefcw.cmd_pose",
    "render": "platefcw.cmd_render",
    "locate": "platefcw.cmd_locate",
    "vectors": "platefcw.cmd_vectors",
    "hmi": "platefcw.cmd_hmi",
    "scenario": "platefcw.cmd_scenario",
    "sweep": "platefcw.cmd_sweep",
    "bench": "platefcw.cmd_bench",
    "synth": "platefcw.cmd_synth",
    "demo": "platefcw.cmd_demo",
    "cosim": "platefcw.cmd_cosim",
}

DESCRIPTION = """\
Forward collision warning from the licence plate of the car ahead, seen by one camera.

The plate is a rectangle of known size: from its four image corners the pose solvers give its 3-D position
and attitude in closed form. Conventions: camera frame x right, y down, z forward; vehicle body frame x
forward, y left, z up, origin on the ground at the front bumper; Euler angles yaw-pitch-roll about the
camera's y, x, z axes (R = Ry Rx Rz). Distances in metres, angles in degrees, pixels with centres at
integer coordinates.
"""

EPILOG = """\
examples:
  platefcw pose --camera eyeq3 --plate cn-blue --corners 610,470,669,470,669,489,610,489
  platefcw render --camera eyeq3 --range 20 --yaw 10 --out frame.png --truth truth.json
  platefcw locate data/ccpd-dev/images/ccpd_001.jpg --json plates.json --annotate plates.png
  platefcw bench pose --json build/bench/pose.json
  platefcw scenario lvs --report build/scenarios --trials 1
  platefcw sweep fmvss127 --out build/sweeps/fmvss127 --workers 2
  platefcw demo --out build/demo
  platefcw cosim lvs --fpga rtl --dsp qemu --report build/cosim
run `platefcw <command> --help` for each command's options.
"""


class CliError(Exception):
    """A problem with the user's input; printed as one line and exit code 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="platefcw", description=DESCRIPTION, epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module in COMMANDS.values():
        importlib.import_module(module).add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (CliError, ValueError, FileNotFoundError, OSError) as e:
        # ValueError covers CameraConfigError and PlateConfigError: messages written for the user
        print(f"platefcw {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"platefcw {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

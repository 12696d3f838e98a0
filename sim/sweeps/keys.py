"""Result keys: a trial's result is stored under a hash of everything that decides it.

key = sha256 over
  - RESULT_SCHEMA (the layout of a stored result),
  - the code fingerprint: the content of every source and data file a trial runs (golden/ with its tables,
    except golden/fixed/, the firmware's fixed-point models, which no trial imports; sim/scenarios/ without its
    built-in specs; sim/scene/; sim/sweeps/trial.py; for the hls engine also sim/hls/ and hls/) plus the Python,
    numpy and OpenCV versions (tests/test_sim_sweep.py checks that this covers every module a trial imports),
  - the full resolved scenario: repr() of the validated ScenarioSpec (every field, defaults included, speeds in
    SI, the camera and warning configuration as loaded, so a camera file's content counts, not its name),
    without its name, description and source, which decide nothing.
So an edit anywhere in the golden model re-runs every trial (it is the specification), a repeated sweep on the
same code costs nothing, and two sweeps sharing a trial share its result.

The sweep computes the fingerprint when it plans; a Dask worker computes its own once, right after importing
the pipeline (process_fingerprint), and refuses trials planned for other code (sim.sweeps.trial.CodeMismatch):
the sources changed in between, or the worker runs another checkout.
"""

from __future__ import annotations

import hashlib
import platform
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

from sim.scenarios.spec import ScenarioSpec

RESULT_SCHEMA = 1
ROOT = Path(__file__).resolve().parents[2]
_SUFFIXES = (".py", ".yaml", ".yml", ".json", ".toml", ".c", ".h")
_COMMON = ("golden", "sim/__init__.py", "sim/scenarios", "sim/scene", "sim/sweeps/trial.py")
_EXCLUDE = ("sim/scenarios/builtin", "golden/fixed")
_BY_ENGINE = {"hls": ("sim/hls", "hls")}


def code_files(engine: str) -> list[Path]:
    out: list[Path] = []
    for rel in _COMMON + _BY_ENGINE.get(engine, ()):
        p = ROOT / rel
        files = [p] if p.is_file() else sorted(q for q in p.rglob("*") if q.is_file() and q.suffix in _SUFFIXES)
        out += [f for f in files if "__pycache__" not in f.parts
                and not any(f.is_relative_to(ROOT / e) for e in _EXCLUDE)]
    return sorted(set(out))


def code_fingerprint(engine: str) -> str:
    """Hash of the code and tables a trial with this engine runs, as the files are now."""
    import cv2
    import numpy

    h = hashlib.sha256()
    h.update(f"python {platform.python_version()} numpy {numpy.__version__} opencv {cv2.__version__}\n".encode())
    for f in code_files(engine):
        h.update(f.relative_to(ROOT).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()[:16]


@lru_cache(maxsize=8)
def process_fingerprint(engine: str) -> str:
    """The fingerprint when this process first asked: on a worker, right after it imported the pipeline, so the
    code it runs."""
    return code_fingerprint(engine)


def spec_identity(spec: ScenarioSpec) -> str:
    """The resolved scenario as text: everything that decides a trial, nothing that only names it."""
    return repr(replace(spec, name="", description="", source=""))


def trial_key(spec: ScenarioSpec, code: str) -> str:
    h = hashlib.sha256(f"platefcw-sweep-trial {RESULT_SCHEMA}\n{code}\n{spec_identity(spec)}".encode())
    return h.hexdigest()[:24]

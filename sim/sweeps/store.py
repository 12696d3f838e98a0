"""A sweep's output folder: one JSON per trial under its key, one scenario spec per trial, written atomically.

  DIR/trials/<key>.json   {"schema", "key", "status": "ok" | "error", "attempts": [...], "result" | null, ...}
  DIR/specs/<key>.yaml    the trial's whole scenario (one trial, its seed): `platefcw scenario` replays it
A file is written to a temporary name and renamed, so a killed run leaves whole files or none; an unreadable
one (from elsewhere) counts as missing and is run again.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

from sim.sweeps.keys import RESULT_SCHEMA


def write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class TrialStore:
    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self.trials = self.root / "trials"
        self.specs = self.root / "specs"

    def path(self, key: str) -> Path:
        return self.trials / f"{key}.json"

    def spec_path(self, key: str) -> Path:
        return self.specs / f"{key}.yaml"

    def load(self, key: str) -> dict[str, Any] | None:
        p = self.path(key)
        if not p.is_file():
            return None
        try:
            rec = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as e:
            print(f"sweep: ignoring unreadable result {p} ({e}); the trial runs again", file=sys.stderr)
            return None
        if not isinstance(rec, dict) or rec.get("schema") != RESULT_SCHEMA or rec.get("key") != key \
                or rec.get("status") not in ("ok", "error"):
            print(f"sweep: ignoring result {p} of another layout; the trial runs again", file=sys.stderr)
            return None
        return rec

    def save(self, key: str, record: dict[str, Any]) -> None:
        write_atomic(self.path(key), json.dumps(record, indent=1, allow_nan=False) + "\n")

    def write_spec(self, key: str, scenario: dict[str, Any]) -> Path:
        import yaml

        p = self.spec_path(key)
        text = ("# one sweep trial; replay it alone with: platefcw scenario THIS_FILE --report DIR\n"
                + yaml.safe_dump(scenario, sort_keys=False, allow_unicode=True))
        if not (p.is_file() and p.read_text(encoding="utf-8") == text):
            write_atomic(p, text)
        return p

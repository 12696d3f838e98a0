"""Sweep specs (docs/sweeps.md): base scenarios, the axes to vary, trials per point; expanded into trials.

A sweep is one or more groups. A group takes a base scenario (a built-in name or a scenario file), applies its
fixed settings (`set`), then the product of its axes; every point runs `trials` seeded trials. Each trial is a
complete scenario mapping of its own (one trial, its own seed), validated by sim.scenarios.spec, so it can be
written to a file and replayed alone with `platefcw scenario`.

Settings and axes are either named (NAMED_AXES: subject_speed_kmh, headway_m, lead_decel_g, start_ttc_s, ...)
or a path into the scenario mapping (`noise.defocus_px`, `vehicles[1].gap_m`, `target.plate_height_m`,
`warn.collision.hold_s`, and any fault option a scenario spec offers): whatever the scenario format accepts
can be varied, and its own validation names a wrong value.
"""

from __future__ import annotations

import copy
import itertools
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sim.scenarios.spec import BUILTIN_DIR as SCENARIO_BUILTIN_DIR
from sim.scenarios.spec import ENGINES, ScenarioSpec, ScenarioSpecError, spec_from_dict

BUILTIN_DIR = Path(__file__).resolve().parent / "builtin"
G_MPS2 = 9.80665
CONFIG_SUFFIXES = (".json", ".toml", ".yaml", ".yml")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
_PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")

# name -> (what it sets, description); start_ttc_s is applied after every other setting of a trial
NAMED_AXES: dict[str, str] = {
    "subject_speed_kmh": "own.speed_kmh: the subject (own) car's initial speed",
    "lead_speed_kmh": "target.speed_kmh: the lead (target vehicle) initial speed",
    "both_speed_kmh": "own.speed_kmh and target.speed_kmh: both at the same speed (decelerating-lead runs)",
    "headway_m": "target.gap_m: the initial gap to the lead",
    "start_ttc_s": "target.gap_m = start_ttc_s x closing speed (applied last; needs a closing lead)",
    "lead_decel_g": "brake_g of the lead's first braking event (the base must have one)",
    "lead_brake_at_s": "at_s of the lead's first braking event",
    "plate": "target.plate: the lead's plate type",
    "camera": "camera: a preset, a camera file (relative to the sweep file) or a camera table",
    "engine": "detection.engine: golden, hls or truth",
    "sensor_sigma": "noise.sensor_sigma: sensor noise in grey levels",
    "corner_noise_px": "detection.corner_noise_px: truth-engine corner noise",
    "pitch_rms_deg": "pitch.rough_rms_deg: road-roughness pitch vibration",
    "pitch_amplitude_deg": "pitch.amplitude_deg: sine pitch vibration",
    "manual_brake": "own.manual_brake: null (none) or {delay_s, decel_g}",
    "plate_prior": "detection.plate_prior: solve poses with this plate type's size",
}
_SIMPLE = {"subject_speed_kmh": "own.speed_kmh", "lead_speed_kmh": "target.speed_kmh", "headway_m": "target.gap_m",
           "plate": "target.plate", "camera": "camera", "engine": "detection.engine",
           "sensor_sigma": "noise.sensor_sigma", "corner_noise_px": "detection.corner_noise_px",
           "pitch_rms_deg": "pitch.rough_rms_deg", "pitch_amplitude_deg": "pitch.amplitude_deg",
           "manual_brake": "own.manual_brake", "plate_prior": "detection.plate_prior"}
DEFAULT_HEATMAPS = (("subject_speed_kmh", "headway_m"), ("subject_speed_kmh", "lead_speed_kmh"))


class SweepSpecError(ValueError):
    """A sweep spec is invalid; the message names the file, the field and, for a trial, the point."""


@dataclass(frozen=True)
class Axis:
    name: str
    values: tuple[Any, ...]


@dataclass(frozen=True)
class Group:
    name: str
    base: str  # as written: a built-in scenario name or a file
    base_mapping: dict[str, Any]  # the base scenario as read, its file references made absolute
    settings: tuple[tuple[str, Any], ...]
    axes: tuple[Axis, ...]
    trials: int
    seed: int
    trials_required: int
    description: str = ""

    @property
    def points(self) -> int:
        return math.prod(len(a.values) for a in self.axes)


@dataclass(frozen=True)
class Heatmap:
    x: str
    y: str
    facet: str | None = None
    groups: tuple[str, ...] = ()  # empty: every group
    title: str = ""


@dataclass(frozen=True)
class SweepSpec:
    name: str
    groups: tuple[Group, ...]
    heatmaps: tuple[Heatmap, ...]
    description: str = ""
    source: str = ""
    raw: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def axis_names(self) -> list[str]:
        """Every axis of every group, in order of first appearance."""
        out: list[str] = []
        for g in self.groups:
            out += [a.name for a in g.axes if a.name not in out]
        return out


@dataclass
class TrialPlan:
    """One trial of a sweep: where it sits (group, point, trial) and its whole resolved scenario."""

    index: int  # row order in the sweep
    group: str
    point: int  # sweep-wide point number
    trial: int  # trial number at the point
    seed: int
    axes: dict[str, Any]
    base: str
    scenario: dict[str, Any]  # the resolved scenario mapping (what DIR/specs/<key>.yaml holds)
    spec: ScenarioSpec
    trials_at_point: int
    required_at_point: int
    key: str = ""  # set by run.assign_keys
    code: str = ""  # the code fingerprint the key was made with

    @property
    def label(self) -> str:
        return ", ".join(f"{k}={fmt_value(v)}" for k, v in self.axes.items()) or "(base)"


def fmt_value(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, (dict, list)):
        return json.dumps(v, sort_keys=True)
    return str(v)


# ---- reading ------------------------------------------------------------------------------------------------

def _read(path: Path) -> Any:
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".json":
        try:
            return json.loads(text)
        except json.JSONDecodeError as e:
            raise SweepSpecError(f"{path}: not valid JSON: {e}") from None
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise SweepSpecError(f"{path}: not valid YAML: {e}") from None


def _check_keys(d: Any, where: str, allowed: tuple[str, ...]) -> dict[str, Any]:
    if not isinstance(d, dict):
        raise SweepSpecError(f"{where}: expected a table of fields, got {type(d).__name__}")
    unknown = sorted(set(d) - set(allowed))
    if unknown:
        raise SweepSpecError(f"{where}: unknown field(s) {unknown}; allowed: {sorted(allowed)}")
    return d


def _int(v: Any, where: str, lo: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise SweepSpecError(f"{where}: must be an integer >= {lo}, got {v!r}")
    return v


def _text(v: Any, where: str) -> str:
    if not isinstance(v, str) or not v:
        raise SweepSpecError(f"{where}: must be a non-empty string, got {v!r}")
    return v


def _absolute_refs(m: dict[str, Any], base_dir: Path | None) -> None:
    """Relative camera and warn files become absolute, so the trial's own spec file works from anywhere."""
    if base_dir is None:
        return
    for k in ("camera", "warn"):
        v = m.get(k)
        if isinstance(v, str) and v.endswith(CONFIG_SUFFIXES) and not Path(v).is_absolute():
            p = base_dir / v
            if p.is_file():
                m[k] = str(p.resolve())


def load_base(base: str, sweep_dir: Path | None, where: str) -> dict[str, Any]:
    """A base scenario: a built-in scenario name or a scenario file (relative to the sweep file)."""
    if base.endswith((".yaml", ".yml", ".json")):
        p = Path(base)
        if not p.is_absolute() and sweep_dir is not None:
            p = sweep_dir / p
        if not p.is_file():
            raise SweepSpecError(f"{where}: scenario file {str(p)!r} not found")
    else:
        p = SCENARIO_BUILTIN_DIR / f"{base}.yaml"
        if not p.is_file():
            names = sorted(q.stem for q in SCENARIO_BUILTIN_DIR.glob("*.yaml"))
            raise SweepSpecError(f"{where}: unknown built-in scenario {base!r}; choose one of {', '.join(names)} "
                                 "or give a scenario file")
    m = _read(p)
    if not isinstance(m, dict):
        raise SweepSpecError(f"{where}: {p} is not a scenario table")
    _absolute_refs(m, p.parent)
    return m


def axis_values(raw: Any, where: str) -> tuple[Any, ...]:
    """A list of values, a {from, to, step} range (both ends included) or one value."""
    if isinstance(raw, list):
        if not raw:
            raise SweepSpecError(f"{where}: an empty list of values")
        return tuple(raw)
    if isinstance(raw, dict) and set(raw) & {"from", "to", "step"}:
        _check_keys(raw, where, ("from", "to", "step"))
        nums = {}
        for k in ("from", "to", "step"):
            v = raw.get(k)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise SweepSpecError(f"{where}.{k}: must be a finite number, got {v!r}")
            nums[k] = v
        lo, hi, step = nums["from"], nums["to"], nums["step"]
        if step <= 0 or hi < lo:
            raise SweepSpecError(f"{where}: needs step > 0 and to >= from, got {raw}")
        n = int(math.floor((hi - lo) / step + 1e-9)) + 1
        if n > 10_000:
            raise SweepSpecError(f"{where}: {n} values; at most 10000")
        vals = [round(lo + i * step, 10) for i in range(n)]
        if all(isinstance(nums[k], int) for k in nums):
            return tuple(int(v) for v in vals)
        return tuple(float(v) for v in vals)
    return (raw,)


def _axes(raw: Any, where: str) -> tuple[Axis, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, dict):
        raise SweepSpecError(f"{where}: expected a table of axis: values, got {type(raw).__name__}")
    out = []
    for name, vals in raw.items():
        _check_setting_name(str(name), f"{where}.{name}")
        out.append(Axis(str(name), axis_values(vals, f"{where}.{name}")))
    return tuple(out)


def _settings(raw: Any, where: str) -> tuple[tuple[str, Any], ...]:
    if raw is None:
        return ()
    if not isinstance(raw, dict):
        raise SweepSpecError(f"{where}: expected a table of setting: value, got {type(raw).__name__}")
    for name in raw:
        _check_setting_name(str(name), f"{where}.{name}")
    return tuple((str(k), v) for k, v in raw.items())


def _check_setting_name(name: str, where: str) -> None:
    if name in NAMED_AXES:
        return
    try:
        _parse_path(name)
    except SweepSpecError as e:
        raise SweepSpecError(f"{where}: not a named axis ({', '.join(NAMED_AXES)}) nor a scenario path: {e}") from None


GROUP_KEYS = ("name", "description", "base", "set", "axes", "trials", "seed", "trials_required")
TOP_KEYS = ("name", "description", "base", "set", "axes", "trials", "seed", "trials_required", "groups", "heatmaps")


def sweep_from_dict(d: Any, where: str = "", sweep_dir: Path | None = None, source: str = "", *,
                    trials: int | None = None) -> SweepSpec:
    """Validate a sweep mapping; sweep_dir resolves relative base scenario and camera files. trials overrides
    every group's trials per point (the command's --trials)."""
    pre = f"{where}: " if where else ""
    top = _check_keys(d, where or "sweep", TOP_KEYS)
    name = _text(top.get("name"), f"{pre}name")
    if not _NAME.match(name):
        raise SweepSpecError(f"{pre}name: letters, digits, '_', '-', '.' only, got {name!r}")
    top_set = _settings(top.get("set"), f"{pre}set")
    top_axes = _axes(top.get("axes"), f"{pre}axes")
    raw_groups = top.get("groups")
    if raw_groups is None:
        if top.get("base") is None:
            raise SweepSpecError(f"{pre}give base (a scenario) or groups (a list of groups, each with a base)")
        raw_groups = [{"name": name}]
    if not isinstance(raw_groups, list) or not raw_groups:
        raise SweepSpecError(f"{pre}groups: must be a non-empty list")
    groups: list[Group] = []
    for i, rg in enumerate(raw_groups):
        gw = f"{pre}groups[{i}]"
        g = _check_keys(rg, gw, GROUP_KEYS)
        gname = _text(g.get("name"), f"{gw}.name")
        if not _NAME.match(gname):
            raise SweepSpecError(f"{gw}.name: letters, digits, '_', '-', '.' only, got {gname!r}")
        if any(x.name == gname for x in groups):
            raise SweepSpecError(f"{gw}.name: {gname!r} is used twice")
        base = _text(g.get("base", top.get("base")), f"{gw}.base")
        mapping = load_base(base, sweep_dir, f"{gw}.base")
        axes = top_axes + _axes(g.get("axes"), f"{gw}.axes")
        seen: set[str] = set()
        for a in axes:
            if a.name in seen:
                raise SweepSpecError(f"{gw}.axes.{a.name}: axis given twice")
            seen.add(a.name)
        n_trials = trials if trials is not None else g.get("trials", top.get("trials", mapping.get("trials", 1)))
        n_trials = _int(n_trials, f"{gw}.trials", 1)
        seed = _int(g.get("seed", top.get("seed", mapping.get("seed", 1))), f"{gw}.seed", 0)
        base_req = (mapping.get("criteria") or {}).get("trials_required")
        req = g.get("trials_required", top.get("trials_required", base_req))
        req = n_trials if req is None else min(_int(req, f"{gw}.trials_required", 1), n_trials)
        groups.append(Group(gname, base, mapping, top_set + _settings(g.get("set"), f"{gw}.set"), axes, n_trials,
                            seed, req, str(g.get("description", ""))))
    heatmaps = _heatmaps(top.get("heatmaps"), f"{pre}heatmaps", [g.name for g in groups])
    return SweepSpec(name, tuple(groups), heatmaps, str(top.get("description", "") or ""), source, d)


def _heatmaps(raw: Any, where: str, group_names: list[str]) -> tuple[Heatmap, ...]:
    if raw is None:
        return tuple(Heatmap(x, y) for x, y in DEFAULT_HEATMAPS)
    if not isinstance(raw, list):
        raise SweepSpecError(f"{where}: must be a list of {{x, y, facet, groups, title}}")
    out = []
    for i, h in enumerate(raw):
        w = f"{where}[{i}]"
        _check_keys(h, w, ("x", "y", "facet", "groups", "title"))
        gs = h.get("groups") or []
        if not isinstance(gs, list) or any(g not in group_names for g in gs):
            raise SweepSpecError(f"{w}.groups: must list group names ({', '.join(group_names)}), got {gs!r}")
        facet = h.get("facet")
        out.append(Heatmap(_text(h.get("x"), f"{w}.x"), _text(h.get("y"), f"{w}.y"),
                           None if facet is None else _text(facet, f"{w}.facet"), tuple(gs), str(h.get("title", ""))))
    return tuple(out)


def load_sweep(path: str | Path, *, trials: int | None = None) -> SweepSpec:
    p = Path(path)
    if not p.is_file():
        raise SweepSpecError(f"sweep file {str(p)!r} not found")
    try:
        return sweep_from_dict(_read(p), str(p), p.parent, str(p), trials=trials)
    except SweepSpecError as e:
        msg = str(e)
        raise SweepSpecError(msg if msg.startswith(str(p)) else f"{p}: {msg}") from None


def builtin_sweep_names() -> list[str]:
    return sorted(p.stem for p in BUILTIN_DIR.glob("*.yaml"))


def resolve_sweep(arg: str, *, trials: int | None = None) -> SweepSpec:
    """A built-in sweep name or a sweep file."""
    if arg.endswith((".yaml", ".yml", ".json")) or Path(arg).is_file():
        return load_sweep(arg, trials=trials)
    p = BUILTIN_DIR / f"{arg}.yaml"
    if not p.is_file():
        raise SweepSpecError(f"unknown built-in sweep {arg!r}; choose one of {', '.join(builtin_sweep_names())}, "
                             "or give a sweep .yaml file")
    s = load_sweep(p, trials=trials)
    from dataclasses import replace

    return replace(s, source=f"builtin:{arg}")


# ---- applying settings to a scenario mapping ----------------------------------------------------------------

def _parse_path(path: str) -> list[str | int]:
    out: list[str | int] = []
    for part in path.split("."):
        m = _PART.match(part)
        if not m:
            raise SweepSpecError(f"bad path {path!r} (use a.b[0].c)")
        out.append(m.group(1))
        out += [int(i) for i in re.findall(r"\[(\d+)\]", m.group(2))]
    return out


def _target_index(m: dict[str, Any]) -> int:
    vs = m.get("vehicles")
    if not isinstance(vs, list) or not vs:
        raise SweepSpecError("the scenario has no vehicles, so no target to set")
    for i, v in enumerate(vs):
        if isinstance(v, dict) and v.get("target"):
            return i
    return 0


def set_path(m: dict[str, Any], path: str, value: Any) -> None:
    """Set (or with None delete) a field by path; `target` stands for the target vehicle. Setting x_kmh drops
    x_mps and the other way round, so a speed can be overridden in either unit."""
    parts = _parse_path(path)
    if parts[0] == "target":
        target: list[str | int] = ["vehicles", _target_index(m)]
        parts = target + parts[1:]
    node: Any = m
    for i, p in enumerate(parts[:-1]):
        nxt = parts[i + 1]
        if isinstance(p, int):
            if not isinstance(node, list) or p >= len(node):
                raise SweepSpecError(f"{path}: index [{p}] does not exist in the base scenario")
            node = node[p]
        else:
            if not isinstance(node, dict):
                raise SweepSpecError(f"{path}: {p!r} is not inside a table")
            if node.get(p) is None:
                if isinstance(nxt, int):
                    raise SweepSpecError(f"{path}: {p!r} is not a list in the base scenario")
                node[p] = {}
            node = node[p]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise SweepSpecError(f"{path}: index [{last}] does not exist in the base scenario")
        node[last] = copy.deepcopy(value)
        return
    if not isinstance(node, dict):
        raise SweepSpecError(f"{path}: {last!r} is not inside a table")
    if value is None:
        node.pop(last, None)
    else:
        node[last] = copy.deepcopy(value)
    for a, b in (("_kmh", "_mps"), ("_mps", "_kmh")):
        if last.endswith(a):
            node.pop(last[: -len(a)] + b, None)


def _speed_mps(t: dict[str, Any], default: float | None) -> float:
    if t.get("speed_kmh") is not None:
        return float(t["speed_kmh"]) / 3.6
    if t.get("speed_mps") is not None:
        return float(t["speed_mps"])
    if default is None:
        raise SweepSpecError("the own car has no speed")
    return default


def _lead_brake_event(m: dict[str, Any]) -> dict[str, Any]:
    v = m["vehicles"][_target_index(m)]
    for e in v.get("events") or []:
        if isinstance(e, dict) and (e.get("brake_g") is not None or e.get("decel_mps2") is not None):
            return e
    raise SweepSpecError("the lead has no braking event (brake_g or decel_mps2) to change; add one in the base")


def apply_setting(m: dict[str, Any], name: str, value: Any, sweep_dir: Path | None) -> None:
    """One setting or axis value onto a scenario mapping (start_ttc_s: see apply_start_ttc)."""
    if name in ("camera", "warn") and isinstance(value, str) and value.endswith(CONFIG_SUFFIXES) \
            and sweep_dir is not None and not Path(value).is_absolute() and (sweep_dir / value).is_file():
        value = str((sweep_dir / value).resolve())
    if name in _SIMPLE:
        set_path(m, _SIMPLE[name], value)
    elif name == "both_speed_kmh":
        set_path(m, "own.speed_kmh", value)
        set_path(m, "target.speed_kmh", value)
    elif name == "lead_decel_g":
        e = _lead_brake_event(m)
        e.pop("decel_mps2", None)
        e["brake_g"] = value
    elif name == "lead_brake_at_s":
        _lead_brake_event(m)["at_s"] = value
    elif name == "start_ttc_s":
        raise AssertionError("start_ttc_s is applied last, by apply_start_ttc")
    else:
        set_path(m, name, value)


def apply_start_ttc(m: dict[str, Any], ttc_s: Any) -> None:
    if isinstance(ttc_s, bool) or not isinstance(ttc_s, (int, float)) or not ttc_s > 0:
        raise SweepSpecError(f"start_ttc_s: must be a number > 0, got {ttc_s!r}")
    own = m.get("own") or {}
    lead = m["vehicles"][_target_index(m)]
    closing = _speed_mps(own, None) - _speed_mps(lead, 0.0)
    if closing <= 0:
        raise SweepSpecError(f"start_ttc_s: the lead is not closing (closing speed {closing * 3.6:.1f} km/h), so "
                             "no gap gives a TTC; set headway_m instead")
    lead["gap_m"] = round(float(ttc_s) * closing, 4)


# ---- expansion ----------------------------------------------------------------------------------------------

def expand(sweep: SweepSpec, *, engine: str | None = None, sweep_dir: Path | None = None) -> list[TrialPlan]:
    """Every trial of the sweep in order (group, point, trial), each with its resolved, validated scenario.
    engine overrides detection.engine everywhere (the command's --engine)."""
    if engine is not None and engine not in ENGINES:
        raise SweepSpecError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    if sweep_dir is None and sweep.source and not sweep.source.startswith("builtin:"):
        sweep_dir = Path(sweep.source).parent
    elif sweep_dir is None and sweep.source.startswith("builtin:"):
        sweep_dir = BUILTIN_DIR
    plans: list[TrialPlan] = []
    point = 0
    for g in sweep.groups:
        names = [a.name for a in g.axes]
        for combo in itertools.product(*(a.values for a in g.axes)):
            axes = dict(zip(names, combo, strict=True))
            for trial in range(g.trials):
                where = (f"{sweep.source or sweep.name}: group {g.name}, point {point}"
                         + (f" ({', '.join(f'{k}={fmt_value(v)}' for k, v in axes.items())})" if axes else ""))
                m = copy.deepcopy(g.base_mapping)
                try:
                    ttc: Any = None
                    for k, v in list(g.settings) + list(axes.items()):
                        if k == "start_ttc_s":
                            ttc = v
                        else:
                            apply_setting(m, k, v, sweep_dir)
                    if engine is not None:
                        set_path(m, "detection.engine", engine)
                    if ttc is not None:
                        apply_start_ttc(m, ttc)
                except SweepSpecError as e:
                    raise SweepSpecError(f"{where}: {e}") from None
                seed = g.seed + trial
                prefix = sweep.name if g.name == sweep.name else f"{sweep.name}-{g.name}"
                m["name"] = f"{prefix}-p{point:03d}-t{trial}"
                desc = str(m.get("description", "")).strip()
                m["description"] = (f"{desc} [sweep {sweep.name}, group {g.name}: "
                                    f"{', '.join(f'{k}={fmt_value(v)}' for k, v in axes.items()) or 'base'}; "
                                    f"trial {trial}, seed {seed}]").lstrip()
                m["seed"] = seed
                m["trials"] = 1
                if isinstance(m.get("criteria"), dict):
                    m["criteria"].pop("trials_required", None)
                try:
                    spec = spec_from_dict(m, "", base_dir=None, source=f"sweep:{sweep.name}/{g.name}")
                except ScenarioSpecError as e:
                    raise SweepSpecError(f"{where}: {e}") from None
                plans.append(TrialPlan(len(plans), g.name, point, trial, seed, dict(axes), g.base, m, spec,
                                       g.trials, g.trials_required))
            point += 1
    return plans

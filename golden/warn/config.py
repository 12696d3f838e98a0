"""Warning parameters: model constants, criteria per level, hold times, fault detection. Validated on
construction; loadable from a dict, a YAML or a JSON file (warn_config_from_dict, load_warn_config).

Defaults are the values of /work/shared/notes/fcw-facts.md (tagged there as unverified or secondary: they are
defaults to expose, not claims of conformity). Units: m, s, m/s, m/s^2; decelerations are positive numbers.

A level's criteria are Rules: a metric, the value at which it fires (enter) and the value at which it lets go
(leave), so that a value hovering around one threshold cannot make the warning chatter. For metrics where low
is dangerous (TTCs, the danger index, distance margins) leave >= enter; for the required deceleration, where
high is dangerous, leave <= enter.

Rules are tested on confident values (section confidence, golden.warn.models.confident_metrics): every metric
at the safe end of its inputs' confidence interval, TTCs only when their sigma is small enough, and nothing on a
track younger than min_track_age_s. Why: a young track's closing speed is barely known (4 frames old at 44 m:
-20 +- 13 m/s, TTC 2 +- 1.3 s) and its acceleration is noise, and a point estimate that happens to cross a
threshold is not a reason to alarm; an alarm should come when the danger is established, and its TTC should be
right to a few tenths of a second (the TTC shown, and NCAP's onset timing, depend on it).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields
from enum import IntEnum
from pathlib import Path
from typing import Any

from golden.ttc import TtcConfig, TtcConfigError, ttc_config_from_dict

G_MPS2 = 9.80665  # standard gravity: thresholds in g are multiplied by this
ISO_MAX_THRESHOLD_G = 0.68  # ISO 15623: the collision warning is due at a required deceleration of at most this


class WarnConfigError(ValueError):
    """A warning parameter or file is invalid; the message names the field and what is allowed."""


class Metric(IntEnum):
    """Quantities a rule can test. Values are shared with the firmware enum (and with warn.state.Reason)."""

    TTC = 1  # best TTC (s), golden.ttc combination rule
    TTC_RANGE = 2  # range / closing speed (s)
    TTC_SCALE = 3  # plate scale change (s)
    ETTC = 4  # enhanced TTC with relative acceleration (s)
    BERKELEY_W = 5  # Berkeley / PATH danger index (1)
    ISO_DECEL_G = 6  # ISO 15623 deceleration required to avoid the collision (g)
    MAZDA_MARGIN_M = 7  # range minus the Mazda braking distance (m)
    HONDA_MARGIN_M = 8  # range minus the Honda warning distance (m)

    @property
    def key(self) -> str:
        """Name in config files: ttc, ttc_range, ..., honda_margin_m."""
        return self.name.lower()

    @property
    def danger_when_high(self) -> bool:
        return self is Metric.ISO_DECEL_G


def _num(where: str, name: str, v: Any, *, lo: float = 0.0, lo_inclusive: bool = False,
         hi: float = math.inf) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise WarnConfigError(f"{where}.{name} must be a finite number, got {v!r}")
    if v < lo or (v == lo and not lo_inclusive) or v > hi:
        lo_s = f"{'>=' if lo_inclusive else '>'} {lo}"
        raise WarnConfigError(f"{where}.{name} must be {lo_s}{'' if hi == math.inf else f' and <= {hi}'}, got {v!r}")
    return float(v)


def _int(where: str, name: str, v: Any, lo: int = 1) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise WarnConfigError(f"{where}.{name} must be an integer >= {lo}, got {v!r}")
    return v


@dataclass(frozen=True)
class MazdaParams:
    """Mazda (Doi et al. 1994): d_br = 0.5 (v^2/a1 - vl^2/a2) + v tau1 + vr tau2 + d0."""

    a1_mps2: float = 6.0  # own deceleration
    a2_mps2: float = 8.0  # lead deceleration
    tau1_s: float = 0.1
    tau2_s: float = 0.6
    d0_m: float = 5.0

    def __post_init__(self) -> None:
        w = "mazda"
        _num(w, "a1_mps2", self.a1_mps2)
        _num(w, "a2_mps2", self.a2_mps2)
        _num(w, "tau1_s", self.tau1_s, lo_inclusive=True)
        _num(w, "tau2_s", self.tau2_s, lo_inclusive=True)
        _num(w, "d0_m", self.d0_m, lo_inclusive=True)


@dataclass(frozen=True)
class HondaParams:
    """Honda (Fujita et al. 1995): warning d_w = warn_gain vr + warn_offset; braking distance in two branches."""

    warn_gain_s: float = 2.2
    warn_offset_m: float = 6.2
    tau1_s: float = 0.5
    tau2_s: float = 1.5
    a1_mps2: float = 7.8
    a2_mps2: float = 7.8

    def __post_init__(self) -> None:
        w = "honda"
        _num(w, "warn_gain_s", self.warn_gain_s)
        _num(w, "warn_offset_m", self.warn_offset_m, lo_inclusive=True)
        _num(w, "tau1_s", self.tau1_s, lo_inclusive=True)
        _num(w, "tau2_s", self.tau2_s, lo_inclusive=True)
        _num(w, "a1_mps2", self.a1_mps2)
        _num(w, "a2_mps2", self.a2_mps2)
        if self.tau1_s > self.tau2_s:
            raise WarnConfigError(f"honda.tau1_s ({self.tau1_s}) must not exceed honda.tau2_s ({self.tau2_s})")


BRAKING_MODELS = ("honda", "mazda")


@dataclass(frozen=True)
class BerkeleyParams:
    """Berkeley / PATH (Seiler, Song, Hedrick 1998): d_w = 0.5 (v^2 - vl^2)/a + v tau + d0, and the danger
    index w = (d - d_br) / (d_w - d_br). The facts note does not give PATH's own braking distance, so d_br is
    taken from braking_model: "honda" (default: an emergency stop after the delays, so w < 0 means even that
    fails) or "mazda"."""

    a_mps2: float = 6.0
    tau_s: float = 1.2
    d0_m: float = 5.0
    braking_model: str = "honda"

    def __post_init__(self) -> None:
        w = "berkeley"
        _num(w, "a_mps2", self.a_mps2)
        _num(w, "tau_s", self.tau_s, lo_inclusive=True)
        _num(w, "d0_m", self.d0_m, lo_inclusive=True)
        if self.braking_model not in BRAKING_MODELS:
            raise WarnConfigError(f"berkeley.braking_model must be one of {', '.join(BRAKING_MODELS)}, "
                                  f"got {self.braking_model!r}")


@dataclass(frozen=True)
class IsoParams:
    """ISO 15623 required deceleration: own car keeps its speed for reaction_time_s, then brakes."""

    reaction_time_s: float = 1.0  # FMVSS 127 manual-brake runs: the driver brakes 1.0 s after the warning

    def __post_init__(self) -> None:
        _num("iso", "reaction_time_s", self.reaction_time_s, lo_inclusive=True, hi=5.0)


@dataclass(frozen=True)
class ConfidenceParams:
    """How sure an estimate must be before a rule may fire on it (module docstring).

    sigmas: k of the one-sided confidence bounds the rules are tested at: a TTC at 1 / (rate - k sigma_rate)
    (its upper bound, the rate being the near-Gaussian quantity), the ISO deceleration and the distance models
    at range + k sigma, closing speed rate x range - k sigma and the lead's deceleration from the relative
    acceleration - k sigma (so an acceleration within its noise counts as none). 0 tests point estimates.
    max_ttc_sigma_s: a TTC rule fires only on a TTC with a sigma at most this (s), and no collision rule starts
    unless the best TTC is this certain (golden.warn.state). 0.13 s keeps the TTC at a warning's onset within
    0.3 s of the truth at 2.3 sigma (the onset is where the noise happens to favour the alarm, so the error
    there is larger than sigma suggests: measured up to 0.25 s in 40 seeded runs per NCAP case; at 0.15 s,
    0.42 s).
    min_track_age_s: no rule is tested on a track younger than this (s).
    """

    sigmas: float = 1.0
    max_ttc_sigma_s: float = 0.13
    min_track_age_s: float = 0.5

    def __post_init__(self) -> None:
        _num("confidence", "sigmas", self.sigmas, lo_inclusive=True, hi=5.0)
        _num("confidence", "max_ttc_sigma_s", self.max_ttc_sigma_s)
        _num("confidence", "min_track_age_s", self.min_track_age_s, lo_inclusive=True, hi=10.0)


@dataclass(frozen=True)
class InPathParams:
    """A track is in path when |y - y_path(x)| <= lane_half_width_m, y_path the own predicted circle."""

    lane_half_width_m: float = 1.75
    min_speed_mps: float = 1.0  # below this the curvature yaw_rate / speed is not used (straight path)

    def __post_init__(self) -> None:
        _num("in_path", "lane_half_width_m", self.lane_half_width_m)
        _num("in_path", "min_speed_mps", self.min_speed_mps)


@dataclass(frozen=True)
class Rule:
    """Fires when the metric crosses enter; lets go only when it crosses leave (hysteresis)."""

    metric: Metric
    enter: float
    leave: float

    def __post_init__(self) -> None:
        if not isinstance(self.metric, Metric):
            raise WarnConfigError(f"rule metric must be a Metric, got {self.metric!r}")
        w = f"rule {self.metric.key}"
        for name in ("enter", "leave"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise WarnConfigError(f"{w}: '{name}' must be a finite number, got {v!r}")
        if self.metric.danger_when_high:
            if self.leave > self.enter:
                raise WarnConfigError(f"{w}: high values are dangerous, so leave ({self.leave}) must be <= "
                                      f"enter ({self.enter})")
            if not 0.0 < self.enter <= ISO_MAX_THRESHOLD_G:
                raise WarnConfigError(f"{w}: enter must be in (0, {ISO_MAX_THRESHOLD_G}] g (ISO 15623 caps the "
                                      f"collision-warning threshold at {ISO_MAX_THRESHOLD_G} g), got {self.enter}")
        elif self.leave < self.enter:
            raise WarnConfigError(f"{w}: low values are dangerous, so leave ({self.leave}) must be >= "
                                  f"enter ({self.enter})")

    def fires(self, value: float) -> bool:
        return value > self.enter if self.metric.danger_when_high else value < self.enter

    def releases(self, value: float) -> bool:
        return value <= self.leave if self.metric.danger_when_high else value >= self.leave


@dataclass(frozen=True)
class LevelParams:
    """The rules that raise one warning level (any one suffices; checked in order) and its minimum hold."""

    rules: tuple[Rule, ...]
    hold_s: float = 1.0

    def __post_init__(self) -> None:
        if not isinstance(self.rules, tuple) or not all(isinstance(r, Rule) for r in self.rules):
            raise WarnConfigError("level rules must be a tuple of Rule")
        _num("level", "hold_s", self.hold_s, lo_inclusive=True)


@dataclass(frozen=True)
class FaultParams:
    frame_timeout_s: float = 0.2  # FAULT when no camera frame arrived for this long
    frozen_frames: int = 5  # FAULT after this many consecutive frames identical to their predecessor
    implausible_frames: int = 3  # FAULT after this many consecutive implausible measurements
    recovery_s: float = 1.0  # leave FAULT after this long without any fault sign
    max_range_rate_mps: float = 70.0  # physics: no gap changes faster (250 km/h)
    range_jump_margin_m: float = 3.0  # allowed range change per frame = rate x dt + margin + rel x range
    range_jump_rel: float = 0.1

    def __post_init__(self) -> None:
        w = "fault"
        _num(w, "frame_timeout_s", self.frame_timeout_s)
        _int(w, "frozen_frames", self.frozen_frames)
        _int(w, "implausible_frames", self.implausible_frames)
        _num(w, "recovery_s", self.recovery_s, lo_inclusive=True)
        _num(w, "max_range_rate_mps", self.max_range_rate_mps)
        _num(w, "range_jump_margin_m", self.range_jump_margin_m, lo_inclusive=True)
        _num(w, "range_jump_rel", self.range_jump_rel, lo_inclusive=True)


@dataclass(frozen=True)
class OperatingParams:
    """Own-speed window in which warnings are given (FMVSS 127: 10 to 145 km/h)."""

    min_speed_mps: float = 10.0 / 3.6
    max_speed_mps: float = 145.0 / 3.6

    def __post_init__(self) -> None:
        _num("operating", "min_speed_mps", self.min_speed_mps, lo_inclusive=True)
        _num("operating", "max_speed_mps", self.max_speed_mps)
        if self.min_speed_mps >= self.max_speed_mps:
            raise WarnConfigError(f"operating: min_speed_mps ({self.min_speed_mps}) must be below "
                                  f"max_speed_mps ({self.max_speed_mps})")


def _default_preliminary() -> LevelParams:
    return LevelParams((Rule(Metric.BERKELEY_W, 1.0, 1.2), Rule(Metric.TTC, 3.0, 3.3)), hold_s=1.0)


def _default_collision() -> LevelParams:
    # NCAP wants the alert at TTC >= 2.1 s. The rule tests the TTC's upper confidence bound, and a young track's
    # TTC reaches the confidence limit only at 2.2-2.4 s (a plate is first seen at ~70 m): 2.6 s keeps the onset
    # at >= 2.1 s (measured over 40 seeded runs each, truth corners + 0.25 px: onset TTC >= 2.29 s at 72 km/h,
    # >= 2.13 s at 80 km/h, where the plate is first seen at TTC 3.1 s). ISO at its 0.68 g cap.
    return LevelParams((Rule(Metric.TTC, 2.6, 2.9), Rule(Metric.ISO_DECEL_G, ISO_MAX_THRESHOLD_G, 0.55)), hold_s=1.5)


@dataclass(frozen=True)
class WarnConfig:
    mazda: MazdaParams = field(default_factory=MazdaParams)
    honda: HondaParams = field(default_factory=HondaParams)
    berkeley: BerkeleyParams = field(default_factory=BerkeleyParams)
    iso: IsoParams = field(default_factory=IsoParams)
    ttc: TtcConfig = field(default_factory=TtcConfig)
    in_path: InPathParams = field(default_factory=InPathParams)
    preliminary: LevelParams = field(default_factory=_default_preliminary)
    collision: LevelParams = field(default_factory=_default_collision)
    fault: FaultParams = field(default_factory=FaultParams)
    operating: OperatingParams = field(default_factory=OperatingParams)
    confidence: ConfidenceParams = field(default_factory=ConfidenceParams)

    def __post_init__(self) -> None:
        for f in fields(self):
            if not isinstance(getattr(self, f.name), _SECTIONS[f.name]):
                raise WarnConfigError(f"warn config section '{f.name}' must be a {_SECTIONS[f.name].__name__}")
        if not self.collision.rules:
            raise WarnConfigError("collision: at least one rule is needed, or the system can never warn")


_SECTIONS: dict[str, type] = {
    "mazda": MazdaParams, "honda": HondaParams, "berkeley": BerkeleyParams, "iso": IsoParams, "ttc": TtcConfig,
    "in_path": InPathParams, "preliminary": LevelParams, "collision": LevelParams, "fault": FaultParams,
    "operating": OperatingParams, "confidence": ConfidenceParams,
}


def _check_keys(d: Any, allowed: set[str], where: str) -> dict[str, Any]:
    if not isinstance(d, dict):
        raise WarnConfigError(f"{where}: expected a table, got {type(d).__name__}")
    unknown = set(d) - allowed
    if unknown:
        raise WarnConfigError(f"{where}: unknown field(s) {sorted(unknown)}; allowed: {sorted(allowed)}")
    return d


def rule_from_dict(d: Any, where: str) -> Rule:
    d = _check_keys(d, {"metric", "enter", "leave"}, where)
    names = {m.key: m for m in Metric}
    if "metric" not in d or d["metric"] not in names:
        raise WarnConfigError(f"{where}: 'metric' must be one of {', '.join(names)}, got {d.get('metric')!r}")
    if "enter" not in d:
        raise WarnConfigError(f"{where}: 'enter' (the threshold at which the rule fires) is missing")
    # leave defaults to enter: no hysteresis
    return Rule(names[d["metric"]], d["enter"], d.get("leave", d["enter"]))


def _level_from_dict(d: Any, where: str, base: LevelParams) -> LevelParams:
    d = _check_keys(d, {"rules", "hold_s"}, where)
    rules = base.rules
    if "rules" in d:
        if not isinstance(d["rules"], list):
            raise WarnConfigError(f"{where}.rules must be a list of {{metric, enter, leave}}")
        rules = tuple(rule_from_dict(r, f"{where}.rules[{i}]") for i, r in enumerate(d["rules"]))
    return LevelParams(rules, d.get("hold_s", base.hold_s))


def warn_config_from_dict(d: Any, where: str = "warn") -> WarnConfig:
    """Build a WarnConfig from a mapping of sections; missing sections and fields keep their defaults."""
    d = _check_keys(d, set(_SECTIONS), where)
    base = WarnConfig()
    kw: dict[str, Any] = {}
    for name, value in d.items():
        w = f"{where}.{name}"
        if name in ("preliminary", "collision"):
            kw[name] = _level_from_dict(value, w, getattr(base, name))
        elif name == "ttc":
            try:
                kw[name] = ttc_config_from_dict(value, w)
            except TtcConfigError as e:
                raise WarnConfigError(str(e)) from None
        else:
            cls = _SECTIONS[name]
            _check_keys(value, {f.name for f in fields(cls)}, w)
            kw[name] = cls(**value)
    return WarnConfig(**kw)


def load_warn_config(path: str | Path) -> WarnConfig:
    """Read a .yaml/.yml or .json file of sections (see warn_config_from_dict); errors name the file."""
    p = Path(path)
    if not p.is_file():
        raise WarnConfigError(f"warning config file {str(p)!r} not found")
    text = p.read_text(encoding="utf-8")
    if p.suffix == ".json":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise WarnConfigError(f"{p}: not valid JSON: {e}") from None
    elif p.suffix in (".yaml", ".yml"):
        import yaml

        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise WarnConfigError(f"{p}: not valid YAML: {e}") from None
    else:
        raise WarnConfigError(f"{p}: unknown file type {p.suffix!r}; use .yaml, .yml or .json")
    return warn_config_from_dict({} if data is None else data, where=str(p))

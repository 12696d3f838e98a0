"""Kinematics of a scenario: speed profiles, lane changes, the own car's path, and what the camera's car sees.

Speed profiles are piecewise constant acceleration, evaluated exactly (no integration error), so a braking
lead stops where 0.5 v^2 / a says. The own car may turn at a constant yaw rate; its position is then
integrated in small steps. Other vehicles drive along the world x axis with lateral moves from their lane
changes, heading along their velocity. The own car's profile can gain a brake event while a run goes on (the
manual-brake option): events only change the future, never the past.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from sim.scenarios.spec import LaneChange, OwnSpec, SpeedEvent, VehicleSpec

_OWN_STEP_S = 0.002  # integration step of the own path when it turns


class SpeedProfile:
    """Distance s(t), speed v(t) and acceleration a(t) from an initial speed and SpeedEvents (spec.py)."""

    def __init__(self, v0_mps: float, events: tuple[SpeedEvent, ...] = ()) -> None:
        if not (math.isfinite(v0_mps) and v0_mps >= 0.0):
            raise ValueError(f"initial speed must be finite and >= 0, got {v0_mps!r}")
        self.v0 = v0_mps
        self.events = tuple(sorted(events, key=lambda e: e.at_s))
        self._build()

    def _build(self) -> None:
        # segments (t0, s0, v0, a): constant acceleration from t0 to the next segment's t0
        self._segs: list[tuple[float, float, float, float]] = [(0.0, 0.0, self.v0, 0.0)]
        self._t0s = [0.0]
        for i, e in enumerate(self.events):
            t_next = self.events[i + 1].at_s if i + 1 < len(self.events) else math.inf
            s, v, _ = self._eval(e.at_s)
            a = e.accel_mps2
            t_end = t_next if e.duration_s is None else min(t_next, e.at_s + e.duration_s)
            target = e.to_speed_mps
            if a < 0.0:
                target = 0.0 if target is None else max(target, 0.0)
            t_target = math.inf
            if target is not None and a != 0.0:
                t_target = e.at_s + max((target - v) / a, 0.0)  # a target behind us: no change
                t_end = min(t_end, t_target)
            self._push(e.at_s, s, v, a)
            if t_end < t_next:
                s2, v2, _ = self._eval(t_end)
                # at the target, hold it exactly: v + a (target - v) / a is off by rounding (a stop at 4e-15 m/s)
                self._push(t_end, s2, target if t_end == t_target and target is not None else v2, 0.0)

    def _push(self, t0: float, s0: float, v0: float, a: float) -> None:
        while self._t0s and self._t0s[-1] >= t0:  # a later event replaces a segment starting at the same time
            self._t0s.pop()
            self._segs.pop()
        self._t0s.append(t0)
        self._segs.append((t0, s0, max(v0, 0.0), a))

    def _eval(self, t: float) -> tuple[float, float, float]:
        i = max(0, bisect.bisect_right(self._t0s, t) - 1)
        t0, s0, v0, a = self._segs[i]
        dt = t - t0
        if a < 0.0 and v0 + a * dt < 0.0:  # stopped: never reverse
            dt_stop = -v0 / a
            return s0 + v0 * dt_stop + 0.5 * a * dt_stop * dt_stop, 0.0, 0.0
        return s0 + v0 * dt + 0.5 * a * dt * dt, v0 + a * dt, a

    def distance(self, t: float) -> float:
        return self._eval(t)[0]

    def speed(self, t: float) -> float:
        return self._eval(t)[1]

    def accel(self, t: float) -> float:
        return self._eval(t)[2]

    def with_event(self, event: SpeedEvent) -> SpeedProfile:
        """The profile with one more event (which overrides the others from its start on)."""
        return SpeedProfile(self.v0, tuple(e for e in self.events if e.at_s < event.at_s) + (event,))


def _smoothstep5(x: float) -> tuple[float, float]:
    """Quintic smoothstep and its derivative on [0, 1]."""
    x = min(max(x, 0.0), 1.0)
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x)), 30.0 * x * x * (1.0 - x) ** 2


def lateral_at(y0: float, changes: tuple[LaneChange, ...], t: float) -> tuple[float, float]:
    """Lateral position (m) and lateral speed (m/s) at t."""
    y = y0
    for c in changes:
        if t <= c.at_s:
            return y, 0.0
        s, ds = _smoothstep5((t - c.at_s) / c.duration_s)
        if t < c.at_s + c.duration_s:
            return y + (c.to_lateral_m - y) * s, (c.to_lateral_m - y) * ds / c.duration_s
        y = c.to_lateral_m
    return y, 0.0


@dataclass(frozen=True)
class VehicleState:
    """A vehicle in the world frame: rear-face centre (own car: front-bumper centre), heading, speeds."""

    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float  # along the heading
    vx_mps: float  # world velocity
    vy_mps: float
    accel_mps2: float  # longitudinal


@dataclass(frozen=True)
class Relative:
    """A vehicle as seen from the own body frame (x forward, y left; origin at the own front bumper)."""

    gap_m: float  # body x of the rear-face centre
    lateral_m: float
    yaw_rad: float  # heading relative to the own heading
    closing_mps: float  # -d gap / dt
    closing_accel_mps2: float  # -d2 gap / dt2 (straight-road approximation: a_own - a_other)


class OtherVehicle:
    def __init__(self, spec: VehicleSpec) -> None:
        self.spec = spec
        self.profile = SpeedProfile(0.0 if spec.parked else spec.speed_mps, spec.events)

    def state(self, t: float) -> VehicleState:
        s = self.profile.distance(t)
        v = self.profile.speed(t)
        y, vy = lateral_at(self.spec.lateral_m, self.spec.lane_changes, t)
        heading = math.atan2(vy, v) if v > 0.05 else 0.0
        return VehicleState(self.spec.gap_m + s, y, heading, math.hypot(v, vy), v, vy, self.profile.accel(t))


class OwnVehicle:
    """The own car. Query times must not go backwards when it turns (its path is integrated)."""

    def __init__(self, spec: OwnSpec) -> None:
        self.spec = spec
        self.profile = SpeedProfile(spec.speed_mps, spec.events)
        self._t = 0.0
        self._xy = np.array([0.0, spec.lateral_m])

    def add_event(self, event: SpeedEvent) -> None:
        self.profile = self.profile.with_event(event)

    def heading(self, t: float) -> float:
        return self.spec.yaw_rate_rps * t

    def state(self, t: float) -> VehicleState:
        v, a = self.profile.speed(t), self.profile.accel(t)
        w = self.spec.yaw_rate_rps
        if w == 0.0:
            x, y = self.profile.distance(t), self.spec.lateral_m
        else:
            if t < self._t - 1e-12:
                raise ValueError(f"own state asked at {t} s after {self._t} s: a turning path is integrated forward")
            n = max(1, int(math.ceil((t - self._t) / _OWN_STEP_S)))
            ts = np.linspace(self._t, t, n + 1)
            for t0, t1 in zip(ts[:-1], ts[1:], strict=True):
                ds = self.profile.distance(t1) - self.profile.distance(t0)
                h = w * 0.5 * (t0 + t1)
                self._xy = self._xy + ds * np.array([math.cos(h), math.sin(h)])
            self._t = t
            x, y = float(self._xy[0]), float(self._xy[1])
        h = self.heading(t)
        return VehicleState(x, y, h, v, v * math.cos(h), v * math.sin(h), a)


def relative(own: VehicleState, other: VehicleState, yaw_rate_rps: float) -> Relative:
    """The other vehicle in the own body frame, with the rate of its gap (rotating frame: + w y)."""
    c, s = math.cos(own.heading_rad), math.sin(own.heading_rad)
    dx, dy = other.x_m - own.x_m, other.y_m - own.y_m
    gx, gy = c * dx + s * dy, -s * dx + c * dy
    dvx, dvy = other.vx_mps - own.vx_mps, other.vy_mps - own.vy_mps
    rate_x = c * dvx + s * dvy + yaw_rate_rps * gy
    yaw = math.atan2(math.sin(other.heading_rad - own.heading_rad), math.cos(other.heading_rad - own.heading_rad))
    return Relative(gx, gy, yaw, -rate_x, own.accel_mps2 - other.accel_mps2)


def in_contact(rel: Relative, own_width_m: float, other: VehicleSpec) -> bool:
    """The own front has reached the other's rear face with the two bodies overlapping sideways."""
    return rel.gap_m <= 0.0 and rel.gap_m > -other.length_m and abs(rel.lateral_m) < 0.5 * (own_width_m + other.width_m)


def ttc_true(rel: Relative) -> float:
    """Constant-velocity TTC (gap / closing speed), math.inf when not closing: the NCAP metric."""
    return rel.gap_m / rel.closing_mps if rel.closing_mps > 1e-9 and rel.gap_m > 0.0 else math.inf


def ettc_true(rel: Relative) -> float:
    """Enhanced TTC with the true relative acceleration held constant (what golden.ttc's (c) estimates)."""
    from golden.ttc import ttc_enhanced

    e = ttc_enhanced(rel.gap_m, rel.closing_mps, rel.closing_accel_mps2) if rel.gap_m > 0 else None
    return e.value_s if e is not None and e.valid else math.inf

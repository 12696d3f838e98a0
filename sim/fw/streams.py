"""Recorded per-frame input streams of the built-in scenarios, for replaying the DSP firmware's tracking, TTC and
warning stages (C build and fixed-point twins) beside golden.

`record(name)` runs one trial of a built-in scenario through sim.scenarios.runner.run_trial with the `truth`
detection engine (the renderer's corners plus corner noise: isolates the DSP stages from plate location) and
keeps what the tracker and the warning stage take in, per frame: the time, the plate measurements, the own
motion and the camera health. `replay_golden(stream)` runs golden's PlateTracker, select_threat, ttc_for_track
and WarningStateMachine on it again, live, so the reference always is the current golden (its parameters
may change without a new recording). `chain_losses` (python -m sim.fw.streams --losses TRIALS) measures the
fixed-point twins' whole chain against it.

Only inputs are stored, so a stream is cached (build/fw/streams/) under a hash of the scenario's spec file and
RECORDER_VERSION alone. The recorder renders without sensor noise, which the truth engine does not look at;
the only thing the noise changes is the frozen-frame flag (a noisy frame never equals its predecessor), so the
recorder gives the warning stage frame_frozen = False, as the noisy run would.
"""

from __future__ import annotations

import gzip
import hashlib
import pickle
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from golden.track import PlateMeasurement, PlateTracker, TrackState
from golden.ttc import TtcResult, ttc_for_track
from golden.warn import CameraHealth, OwnMotion, WarnConfig, WarningStateMachine, WarnOutput, select_threat

REPO = Path(__file__).resolve().parents[2]
CACHE_DIR = REPO / "build" / "fw" / "streams"
RECORDER_VERSION = 2  # bump when what is recorded changes


@dataclass
class FrameRecord:
    t_s: float
    measurements: list[PlateMeasurement]
    own: OwnMotion | None = None
    health: CameraHealth | None = None


@dataclass
class Stream:
    scenario: str
    trial: int
    frames: list[FrameRecord]


@dataclass
class GoldenFrame:
    """golden's pipeline on one recorded frame."""

    tracks: list[TrackState]
    threat: TrackState | None
    ttc: TtcResult | None
    warn: WarnOutput
    extra: dict[str, Any] = field(default_factory=dict)


@contextmanager
def _recording(frames: list[FrameRecord]) -> Iterator[None]:
    """Patch the runner's tracker and state machine with recording subclasses."""
    import sim.scenarios.runner as runner

    class RecTracker(PlateTracker):
        def update(self, time_s: float, measurements: Any) -> list[TrackState]:
            frames.append(FrameRecord(time_s, list(measurements)))
            return super().update(time_s, measurements)

    class RecWsm(WarningStateMachine):
        def update(self, time_s: float, track: TrackState | None, own: OwnMotion,
                   health: CameraHealth | None = None, ttc: Any = None) -> WarnOutput:
            h = replace(health if health is not None else CameraHealth(), frame_frozen=False)  # module docstring
            frames[-1].own, frames[-1].health = own, h
            return super().update(time_s, track, own, h, ttc)

    saved = runner.PlateTracker, runner.WarningStateMachine
    runner.PlateTracker, runner.WarningStateMachine = RecTracker, RecWsm  # type: ignore[misc]
    try:
        yield
    finally:
        runner.PlateTracker, runner.WarningStateMachine = saved  # type: ignore[misc]


def record(name: str, trial: int = 0, *, cache: bool = True) -> Stream:
    """The input stream of one trial of built-in scenario `name` (truth engine), from the cache when there."""
    from sim.scenarios.runner import run_trial
    from sim.scenarios.spec import BUILTIN_DIR, builtin_spec, with_overrides

    key = hashlib.sha256(f"{RECORDER_VERSION}\n".encode() + (BUILTIN_DIR / f"{name}.yaml").read_bytes())
    path = CACHE_DIR / f"{name}-t{trial}-{key.hexdigest()[:16]}.pkl.gz"
    if cache and path.is_file():
        with gzip.open(path, "rb") as fh:
            s: Stream = pickle.load(fh)
        return s
    spec = with_overrides(builtin_spec(name), engine="truth")
    spec = replace(spec, noise=replace(spec.noise, sensor_sigma=0.0))
    frames: list[FrameRecord] = []
    with _recording(frames):
        run_trial(spec, trial)
    s = Stream(name, trial, frames)
    if cache:
        CACHE_DIR.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + f".{id(s)}.tmp")
        with gzip.open(tmp, "wb") as fh:
            pickle.dump(s, fh)
        tmp.replace(path)
    return s


def replay_golden(s: Stream, cfg: WarnConfig | None = None) -> list[GoldenFrame]:
    """golden's tracker, threat selection, TTC and state machine on a recorded stream, as run_trial drives them."""
    c = cfg if cfg is not None else WarnConfig()
    tracker = PlateTracker()
    wsm = WarningStateMachine(c)
    out = []
    for fr in s.frames:
        assert fr.own is not None
        tracks = tracker.update(fr.t_s, fr.measurements)
        threat = select_threat(tracks, fr.own, c)
        ttc = ttc_for_track(threat, c.ttc) if threat is not None else None
        out.append(GoldenFrame(tracks, threat, ttc, wsm.update(fr.t_s, threat, fr.own, fr.health, ttc=ttc)))
    return out


def builtin_names() -> list[str]:
    from sim.scenarios.spec import builtin_names as names

    return names()


def chain_losses(names: list[str], trials: int = 1) -> dict[str, float]:
    """The fixed-point twins' whole chain (golden/fixed: track_q -> warn_q.select_threat -> ttc_q -> warn_q
    state machine) against golden's pipeline on recorded streams: warning onsets (count, worst frame shift,
    worst TTC difference at the onset), frames whose level differs, frames whose track ids differ, and the
    worst best-TTC difference over the confirmed tracks at least 0.5 s old."""
    from golden.fixed import track_q as kq
    from golden.fixed import ttc_q as tq
    from golden.fixed import warn_q as wq
    from golden.track import TrackerConfig
    from golden.ttc import TtcConfig
    from sim.scenarios.spec import builtin_spec

    wcfg = wq.WarnConfigQ.from_golden(WarnConfig())
    tcfg = tq.TtcConfigQ.from_golden(TtcConfig())
    tot = {"streams": 0, "frames": 0, "onsets": 0, "onset_shift_frames": 0, "onset_ttc_diff_s": 0.0,
           "level_diff_frames": 0, "track_id_diff_frames": 0, "ttc_states": 0, "ttc_diff_s": 0.0}
    for trial in range(trials):
        for n in names:
            s = record(n, trial)
            g = replay_golden(s)
            cfg = kq.TrackConfigQ.from_golden(TrackerConfig(), builtin_spec(n).camera)
            trk, st = kq.TrackerQ(), wq.WarnState()
            keys: dict[str | None, int] = {}
            levels: list[int] = []
            outs: list[wq.WarnOutputQ] = []
            for fr, gf in zip(s.frames, g, strict=True):
                assert fr.own is not None
                t = round(fr.t_s * 1e6)
                _, states, _ = kq.update(trk, t, [kq.MeasQ.from_golden(m, keys) for m in fr.measurements], cfg)
                own = wq.OwnMotionQ.from_golden(fr.own)
                _, i = wq.select_threat(states, own, wcfg)
                _, out = wq.update(st, t, states[i] if i >= 0 else None, own, wq.HealthQ.from_golden(fr.health),
                                   None, wcfg)
                assert out is not None
                levels.append(out.level)
                outs.append(out)
                if [x.track_id for x in gf.tracks] != [x.track_id for x in states]:
                    tot["track_id_diff_frames"] += 1
                    continue
                for gt, qt in zip(gf.tracks, states, strict=True):
                    if gt.confirmed and gt.age_s >= 0.5:
                        a = ttc_for_track(gt, TtcConfig()).best
                        _, b = tq.for_track(qt, tcfg)
                        if b is not None and a.valid and b.best.status == tq.OK:
                            tot["ttc_diff_s"] = max(tot["ttc_diff_s"], abs(a.value_s - b.best.value_s / 65536))
                            tot["ttc_states"] += 1
            gl = [int(f.warn.level) for f in g]
            tot["level_diff_frames"] += sum(a != b for a, b in zip(gl, levels, strict=True))
            go = [(k, lv) for k, lv in enumerate(gl) if lv > (gl[k - 1] if k else 0)]
            qo = [(k, lv) for k, lv in enumerate(levels) if lv > (levels[k - 1] if k else 0)]
            if [lv for _, lv in go] != [lv for _, lv in qo]:
                tot["onset_shift_frames"] = float("inf")
            for (ka, _), (kb, _) in zip(go, qo, strict=False):
                tot["onsets"] += 1
                tot["onset_shift_frames"] = max(tot["onset_shift_frames"], abs(ka - kb))
                if g[ka].warn.ttc_valid and outs[kb].ttc_valid:
                    tot["onset_ttc_diff_s"] = max(tot["onset_ttc_diff_s"],
                                                  abs(g[ka].warn.ttc_s - outs[kb].ttc_s / 65536))
            tot["streams"] += 1
            tot["frames"] += len(s.frames)
    return tot


if __name__ == "__main__":
    # python -m sim.fw.streams [NAME ...]: record the cache (trial 0)
    # python -m sim.fw.streams --losses TRIALS [NAME ...]: the fixed-point chain's losses against golden
    from sim.fw import streams as _module  # pickle the classes under their importable name, not __main__

    args = sys.argv[1:]
    if args[:1] == ["--losses"]:
        print(_module.chain_losses(args[2:] or _module.builtin_names(), int(args[1])))
    else:
        for n in args or _module.builtin_names():
            print(n, len(_module.record(n).frames), "frames", flush=True)


__all__ = ["CACHE_DIR", "FrameRecord", "GoldenFrame", "Stream", "builtin_names", "chain_losses", "record",
           "replay_golden"]

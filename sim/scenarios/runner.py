"""Runs a scenario frame by frame through the golden pipeline.

Per frame: kinematics -> sim.scene.Scene -> render -> detection (engine) -> pose -> PlateTracker -> TTC ->
select_threat -> WarningStateMachine -> HMI frames. The own speed, yaw rate and acceleration go to the warning
stage as if from CAN (exact). The pose and everything after it use the nominal camera: a pitch vibration is
in the picture, not in the calibration. A run stops at contact with any vehicle or at duration_s.

Everything the report needs is logged per frame (FrameLog); the criteria (criteria.py) and the report
(report.py) read only these logs.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from golden.hmi.alarms import WarningLevel
from golden.track import DifferencingTracker, PlateTracker, TrackState, measurements_from_poses, position_in_body
from golden.ttc import ttc_for_track
from golden.warn import CameraHealth, OwnMotion, WarningStateMachine, WarnLevel, select_threat
from sim.scenarios.detection import Detection, make_engine
from sim.scenarios.flatroad import FlatRoadRanger
from sim.scenarios.hmi_stream import HmiStream
from sim.scenarios.motion import OtherVehicle, OwnVehicle, Relative, ettc_true, in_contact, relative, ttc_true
from sim.scenarios.sheet import annotate
from sim.scenarios.spec import ScenarioSpec, SpeedEvent, VehicleSpec
from sim.scenarios.vibration import PitchVibration
from sim.scene import Effects, Scene, Vehicle, random_plate_text, render

F64 = NDArray[np.float64]
NAN = float("nan")
SHEET_SLOTS = 9  # evenly spaced frames on the contact sheet, besides every warning-level change


@dataclass
class FrameLog:
    t_s: float
    gap_true_m: float  # target vehicle; NaN without one
    lateral_true_m: float
    closing_true_mps: float
    closing_accel_true_mps2: float
    ttc_true_s: float  # gap / closing speed (inf when opening)
    ettc_true_s: float  # constant relative acceleration
    own_speed_mps: float
    pitch_deg: float
    detections: int
    range_raw_m: float  # body x of the target's pose this frame (NaN: not detected)
    range_est_m: float  # body x of the target's confirmed track (NaN: none)
    closing_est_mps: float
    target_track: int  # 0: none
    threat_track: int  # the track the warning stage considered (0: none)
    level: int  # WarnLevel
    reason: str
    ttc_est_s: float  # the warning stage's best TTC (inf when not valid)
    ttc_est_enhanced: bool  # the best TTC was the enhanced one (relative acceleration significant)
    flat_contact_m: float  # flat-road baseline from the shadow row (NaN: not available)
    flat_plate_m: float  # flat-road baseline from the plate's bottom edge
    target_corners: F64 | None = None  # ideal pixels of the target detection
    target_plate_size_m: tuple[float, float] | None = None


@dataclass(frozen=True)
class Onset:
    trial: int
    level: str  # PRELIMINARY | COLLISION | FAULT
    time_s: float
    ttc_true_s: float
    ettc_true_s: float
    ttc_est_s: float
    ttc_est_enhanced: bool
    gap_true_m: float
    range_est_m: float
    reason: str

    @property
    def ttc_true_same_kind_s(self) -> float:
        """The true TTC of the kind the estimate is (enhanced or constant-velocity): the fair comparison."""
        return self.ettc_true_s if self.ttc_est_enhanced else self.ttc_true_s


@dataclass
class TrialResult:
    trial: int
    seed: int
    logs: list[FrameLog]
    onsets: list[Onset]
    contact: bool
    contact_time_s: float | None
    start_ttc_s: float
    hmi: HmiStream
    end_time_s: float
    thumbs: list[tuple[float, NDArray[np.uint8]]] = field(default_factory=list)
    elapsed_s: float = 0.0

    def column(self, name: str) -> F64:
        return np.array([getattr(g, name) for g in self.logs], dtype=np.float64)

    def first_onset(self, level: str) -> Onset | None:
        return next((o for o in self.onsets if o.level == level), None)


def _scene_vehicle(spec_v: VehicleSpec, rel: Relative, text: str) -> Vehicle:
    return Vehicle(gap_m=rel.gap_m, lateral_m=rel.lateral_m, yaw_deg=math.degrees(rel.yaw_rad), width_m=spec_v.width_m,
                   height_m=spec_v.height_m, length_m=spec_v.length_m, colour_rgb=spec_v.colour_rgb,
                   plate=spec_v.plate, plate_text=text, plate_height_m=spec_v.plate_height_m)


def _frame_seed(seed: int, k: int) -> int:
    return (seed * 1_000_003 + k * 7919 + 17) % (2**63)


def _target_track(tracks: list[TrackState], rel: Relative | None) -> TrackState | None:
    """The confirmed track nearest the target's true plate, within a gate that grows with range."""
    if rel is None:
        return None
    best: tuple[float, TrackState] | None = None
    for tr in tracks:
        if not tr.confirmed:
            continue
        dx, dy = tr.x_m - rel.gap_m, tr.y_m - rel.lateral_m
        if abs(dx) <= max(2.0, 0.25 * abs(rel.gap_m)) and abs(dy) <= 1.5:
            d = math.hypot(dx, dy)
            if best is None or d < best[0]:
                best = (d, tr)
    return None if best is None else best[1]


def run_trial(spec: ScenarioSpec, trial: int = 0, *, keep_thumbs: bool = False,
              progress: object | None = None) -> TrialResult:
    """One seeded trial. progress: a tqdm bar to advance once per frame (optional)."""
    t_start = time.perf_counter()
    seed = spec.seed + trial
    cam = spec.camera
    own = OwnVehicle(spec.own)
    others = [OtherVehicle(v) for v in spec.vehicles]
    texts = [v.plate_text if v.plate_text is not None else random_plate_text(v.plate_type, seed, i)
             for i, v in enumerate(spec.vehicles)]
    vib = PitchVibration(spec.pitch, seed)
    engine = make_engine(spec.detection, cam, spec.solver, seed)
    flat = FlatRoadRanger(spec.flatroad, cam, seed)
    tracker = PlateTracker() if spec.tracker == "kalman" else DifferencingTracker()
    wsm = WarningStateMachine(spec.warn)
    hmi = HmiStream(spec.hmi_profile)
    ti = spec.target_index if spec.vehicles else -1

    logs: list[FrameLog] = []
    onsets: list[Onset] = []
    thumbs: list[tuple[float, NDArray[np.uint8]]] = []
    prev_img: NDArray[np.uint8] | None = None
    prev_level = WarnLevel.NONE
    contact, contact_time = False, None
    braking_added = False
    n = spec.frames
    slot = max(1, n // SHEET_SLOTS)
    start_ttc = math.inf
    prev_rel: Relative | None = None
    t = 0.0
    for k in range(n):
        t = k / spec.fps
        os_ = own.state(t)
        states = [o.state(t) for o in others]
        rels = [relative(os_, s, spec.own.yaw_rate_rps) for s in states]
        hit = [i for i, r in enumerate(rels) if in_contact(r, spec.own.width_m, spec.vehicles[i])]
        if hit:
            contact = True
            if prev_rel is not None and prev_rel.closing_mps > 0:
                contact_time = logs[-1].t_s + max(prev_rel.gap_m, 0.0) / prev_rel.closing_mps
            else:
                contact_time = t
            break
        rel_t = rels[ti] if ti >= 0 else None
        if k == 0 and rel_t is not None:
            start_ttc = ttc_true(rel_t)

        pitch = vib.pitch_deg(t) if spec.pitch.active else 0.0
        scene_vs = tuple(_scene_vehicle(spec.vehicles[i], r, texts[i]) for i, r in enumerate(rels))
        effects = Effects(noise_sigma=spec.noise.sensor_sigma, defocus_px=spec.noise.defocus_px,
                          motion_blur_px=spec.noise.motion_blur_px,
                          jpeg_quality=spec.noise.jpeg_quality, pitch_vibration_deg=pitch,
                          lane_width_m=spec.lane_width_m, lane_dash_offset_m=-(os_.x_m % 9.0))
        frame = render(Scene(camera=cam, vehicles=scene_vs, effects=effects, seed=_frame_seed(seed, k)))

        dets: list[Detection] = engine.detect(frame)
        meas = []
        for d in dets:
            meas += measurements_from_poses(d.pose, d.corners_ideal_px[None], cam, keys=[d.plate_key])
        tracks = tracker.update(t, meas)
        motion = OwnMotion(os_.speed_mps, spec.own.yaw_rate_rps, os_.accel_mps2)
        threat = select_threat(tracks, motion, spec.warn)
        ttc_res = ttc_for_track(threat, spec.warn.ttc) if threat is not None else None
        frozen = prev_img is not None and np.array_equal(prev_img, frame.image)
        prev_img = frame.image
        out = wsm.update(t, threat, motion, CameraHealth(frame_received=True, frame_frozen=frozen), ttc=ttc_res)
        hmi.update(t, out)

        tdet = next((d for d in dets if d.vehicle_index == ti), None) if ti >= 0 else None
        ttrack = _target_track(tracks, rel_t)
        raw = NAN
        if tdet is not None and tdet.pose.ok[0]:
            raw = float(position_in_body(tdet.pose.T[0], cam)[0])
        fc = fp = NAN
        if rel_t is not None:
            c = flat.from_contact(scene_vs[ti], frame.truth.camera)
            fc = NAN if c is None else c
            if tdet is not None:
                p = flat.from_plate(tdet.corners_ideal_px, tdet.plate_size_m[1])
                fp = NAN if p is None else p
        enhanced = bool(ttc_res is not None and ttc_res.accel_significant and ttc_res.fused.has_rate)
        log = FrameLog(
            t_s=t, gap_true_m=rel_t.gap_m if rel_t else NAN, lateral_true_m=rel_t.lateral_m if rel_t else NAN,
            closing_true_mps=rel_t.closing_mps if rel_t else NAN,
            closing_accel_true_mps2=rel_t.closing_accel_mps2 if rel_t else NAN,
            ttc_true_s=ttc_true(rel_t) if rel_t else math.inf, ettc_true_s=ettc_true(rel_t) if rel_t else math.inf,
            own_speed_mps=os_.speed_mps, pitch_deg=pitch, detections=len(dets), range_raw_m=raw,
            range_est_m=ttrack.x_m if ttrack else NAN, closing_est_mps=ttrack.closing_speed_mps if ttrack else NAN,
            target_track=ttrack.track_id if ttrack else 0, threat_track=out.track_id, level=int(out.level),
            reason=out.reason.name, ttc_est_s=out.ttc_s if out.ttc_valid else math.inf, ttc_est_enhanced=enhanced,
            flat_contact_m=fc, flat_plate_m=fp,
            target_corners=None if tdet is None else tdet.corners_ideal_px.copy(),
            target_plate_size_m=None if tdet is None else tdet.plate_size_m)
        logs.append(log)

        if out.level > prev_level:
            onsets.append(Onset(trial, out.level.name, t, log.ttc_true_s, log.ettc_true_s, log.ttc_est_s, enhanced,
                                log.gap_true_m, log.range_est_m, out.reason.name))
            if out.level == WarnLevel.COLLISION and spec.own.manual_brake is not None and not braking_added:
                mb = spec.own.manual_brake
                own.add_event(SpeedEvent(t + mb.delay_s, -mb.decel_mps2, 0.0, None))
                braking_added = True
        if keep_thumbs and (k % slot == 0 or out.level != prev_level):
            thumbs.append((t, annotate(frame.image, [d.corners_px for d in dets],
                                       None if tdet is None else tdet.corners_px, t_s=t, gap_true_m=log.gap_true_m,
                                       range_est_m=log.range_est_m, ttc_true_s=log.ttc_true_s,
                                       ttc_est_s=log.ttc_est_s, level=int(out.level))))
        prev_level = out.level
        prev_rel = rel_t
        if progress is not None:
            progress.update(1)  # type: ignore[attr-defined]
    end_t = contact_time if contact_time is not None else t
    hmi.finish(end_t)
    return TrialResult(trial, seed, logs, onsets, contact, contact_time, start_ttc, hmi, end_t, thumbs,
                       time.perf_counter() - t_start)


@dataclass
class ScenarioResult:
    spec: ScenarioSpec
    trials: list[TrialResult]
    elapsed_s: float


def _trial_job(args: tuple[ScenarioSpec, int, bool]) -> TrialResult:
    spec, i, thumbs = args
    return run_trial(spec, i, keep_thumbs=thumbs)


def run_scenario(spec: ScenarioSpec, *, progress: bool = True, thumbs: bool = True,
                 workers: int = 1) -> ScenarioResult:
    """Every trial of a scenario (seeds spec.seed, spec.seed + 1, ...); thumbnails of the first trial.

    workers > 1 runs trials in that many processes. Each trial depends only on its own seed, so the result
    is the same as a serial run; the progress bar then advances a trial at a time."""
    from tqdm import tqdm

    t0 = time.perf_counter()
    bar = tqdm(total=spec.trials * spec.frames, desc=f"scenario {spec.name}", unit="frame", disable=not progress,
               file=sys.stderr, leave=False)

    def done(tr: TrialResult) -> None:
        bar.total -= spec.frames - len(tr.logs)  # a run that ended at contact has fewer frames
        bar.refresh()

    try:
        trials: list[TrialResult] = []
        if workers <= 1 or spec.trials <= 1:
            for i in range(spec.trials):
                trials.append(run_trial(spec, i, keep_thumbs=thumbs and i == 0, progress=bar))
                done(trials[-1])
        else:
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor

            # spawn: a forked OpenCV or BLAS thread pool can deadlock the child
            with ProcessPoolExecutor(min(workers, spec.trials), mp_context=mp.get_context("spawn")) as pool:
                jobs = [(spec, i, thumbs and i == 0) for i in range(spec.trials)]
                for tr in pool.map(_trial_job, jobs):
                    trials.append(tr)
                    bar.update(len(tr.logs))
                    done(tr)
    finally:
        bar.close()
    return ScenarioResult(spec, trials, time.perf_counter() - t0)


def warning_level_name(level: int) -> str:
    return WarnLevel(level).name


__all__ = ["FrameLog", "Onset", "ScenarioResult", "TrialResult", "WarningLevel", "run_scenario", "run_trial",
           "warning_level_name"]

"""The DSP firmware's whole pipeline end to end on a scenario: link bytes from the rendered frames, through the
twin (golden/fixed/app_q.py) and the host build (libpfcw), HMI bytes compared byte for byte, and the twin's
warning onsets compared with the float golden pipeline's on the same frames.

`record(spec)` runs one trial of a scenario through sim.scenarios.runner.run_trial with the golden detection
engine, as the scenario tool does, and keeps per frame what the FPGA side hands the DSP: the golden locator's
record stream (golden/locate records, packed as on the wire), the frame pixels of every record's ROI as
pfcw_corners_roi cuts it (corners_q.roi; records whose ROI is not OK or exceeds LINK_ROI_MAX_PIXELS get none,
at most LINK_MAX_ROIS per frame, in record order), the own motion the runner gave the warning stage, and the
frame time (ms, rounded). The same run gives golden's warning level per frame (the float reference).

`link_frames(rec)` turns it into link messages; `run_twin` / `run_c` drive the app with one FRAME_END at a
time (local clock = frame time, so the watchdog never trips); `compare(spec)` does all of it and returns the
figures (python -m sim.fw.pipeline [--json OUT]).

What the firmware does differently from golden's engine, by design or for now (the onset differences come from
these): rank scores only the records that got an ROI (at most LINK_MAX_ROIS a frame, none over
LINK_ROI_MAX_PIXELS; golden ranks every record) from the ROI's pixels alone, without golden's small-box retry
with a wider corner margin (rank_q.score); classify on the fitted corners with the camera as golden's DSP side
(the config's plate is the fallback mode use_classify = 0, golden's plate_prior); no undistortion (the short
scenario's camera has none), frame times on a 1 ms grid, fixed point everywhere.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from golden.camera import PRESETS, Camera
from golden.fixed import app_q as A
from golden.fixed import corners_q as CQ
from golden.fixed import link_q as L
from golden.fixed import rank_q as RQ
from golden.formats import TABLE
from golden.locate import frame_monitor as FM
from golden.locate import records as rec

MAX_ROIS = TABLE.const("LINK_MAX_ROIS")
ROI_MAX_PIXELS = TABLE.const("LINK_ROI_MAX_PIXELS")
_SPEED_Q = TABLE.q("LINK_SPEED").frac_bits
_YAW_Q = TABLE.q("LINK_YAW_RATE").frac_bits
_ACCEL_Q = TABLE.q("LINK_ACCEL").frac_bits


def small_camera(width: int = 640, height: int = 480, hfov_deg: float = 30.0) -> Camera:
    """A reduced camera without lens distortion, mounted as the narrow preset (1.3 m high, 2 m behind the nose)."""
    f = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
    return replace(PRESETS["narrow"], name=f"small-{width}x{height}", width=width, height=height, fx=f, fy=f,
                   cx=(width - 1) / 2.0, cy=(height - 1) / 2.0, dist=(0.0, 0.0, 0.0, 0.0, 0.0),
                   description=f"{width}x{height}, HFOV {hfov_deg} deg, no distortion (firmware pipeline tests)")


def short_spec(duration_s: float = 2.5, gap_m: float = 32.0, speed_mps: float = 10.0) -> Any:
    """The built-in lvs scenario shortened: the own car at speed_mps towards a stopped car gap_m ahead (TTC
    3.2 s at the defaults: a preliminary then a collision warning), the small camera, one trial."""
    from sim.scenarios.spec import builtin_spec, with_overrides

    s = with_overrides(builtin_spec("lvs"), trials=1, engine="golden", camera=small_camera())
    own = replace(s.own, speed_mps=speed_mps)
    v0 = replace(s.vehicles[0], gap_m=gap_m)
    return replace(s, name="lvs-short", duration_s=duration_s, own=own, vehicles=(v0, *s.vehicles[1:]))


@dataclass
class FrameIn:
    """What the FPGA side hands the DSP for one frame, and golden's float output on it."""

    number: int
    time_ms: int
    records: bytes
    rois: list[tuple[int, int, int, int, int, bytes]] = field(default_factory=list)  # (k, x0, y0, w, h, rgb)
    own: tuple[float, float, float] = (0.0, 0.0, 0.0)  # speed m/s, yaw rate rad/s, accel m/s^2
    golden_level: int = 0
    golden_track: int = 0
    golden_ttc_s: float = math.inf  # golden's warning TTC (inf when not valid)
    video: FM.VideoStatus = FM.NONE  # the FPGA frame monitor's status for FRAME_END


@dataclass
class Recording:
    spec: Any
    frames: list[FrameIn]
    plate_size_m: tuple[float, float]
    trial: Any = None  # the sim.scenarios.runner.TrialResult of the run: the float golden scenario's trial


class FrameHook(Protocol):
    """Called by record() once per frame, before the DSP side: the frame's FrameIn (its own motion and golden's
    levels are filled in once the runner's warning stage has run, i.e. before the next call or record()'s
    return), the rendered RGB frame, and the locator state the frame started from and the one it left."""

    def __call__(self, f: FrameIn, rgb: NDArray[np.uint8], state_in: Any, state_out: Any) -> None: ...


def cut_rois(rgb: NDArray[np.uint8], records: tuple[rec.CandidateRecord, ...]) -> list[tuple[int, int, int, int,
                                                                                                 int, bytes]]:
    H, W = rgb.shape[:2]
    out = []
    for k, r in enumerate(records):
        if len(out) >= MAX_ROIS:
            break
        st, (x0, y0, x1, y1), _ = CQ.roi((r.x0, r.y0, r.x1, r.y1), W, H)
        w, h = x1 - x0 + 1, y1 - y0 + 1
        if st != CQ.OK or w * h > ROI_MAX_PIXELS:
            continue
        out.append((k, x0, y0, w, h, np.ascontiguousarray(rgb[y0:y1 + 1, x0:x1 + 1]).tobytes()))
    return out


def record(spec: Any, trial: int = 0, *, on_frame: FrameHook | None = None,
           progress: object | None = None) -> Recording:
    """One trial through run_trial (golden engine), keeping the DSP's inputs and golden's levels per frame.
    on_frame sees every rendered frame (the co-simulation feeds them to the RTL); progress: a tqdm bar."""
    import sim.scenarios.runner as runner
    from golden.detect import find_plates
    from golden.warn import WarningStateMachine, WarnOutput
    from sim.scenarios.detection import GoldenEngine

    frames: list[FrameIn] = []

    class RecEngine(GoldenEngine):
        def _plates(self, rgb: NDArray[np.uint8]) -> list[Any]:
            state_in = self.state
            result, self.state = find_plates(rgb, camera=self.camera, region=self.spec.region, state=self.state)
            st = result.stages
            k = len(frames)
            wire = rec.pack(rec.FrameResult(st.header, st.records))
            frames.append(FrameIn(k, round(k * 1000.0 / spec.fps), wire, cut_rois(rgb, st.records),
                                  video=FM.monitor(rgb)))
            if on_frame is not None:
                on_frame(frames[-1], rgb, state_in, self.state)
            return list(result.plates)

    class RecWsm(WarningStateMachine):
        def update(self, time_s: float, track: Any, own: Any, health: Any = None, ttc: Any = None) -> WarnOutput:
            out = super().update(time_s, track, own, health, ttc)
            f = frames[-1]
            f.own = (own.speed_mps, own.yaw_rate_rps, own.accel_mps2)
            f.golden_level, f.golden_track = int(out.level), int(out.track_id)
            f.golden_ttc_s = float(out.ttc_s) if out.ttc_valid else math.inf
            return out

    def make(dspec: Any, camera: Any, solver: str, seed: int) -> Any:
        return RecEngine(dspec, camera, solver)

    saved = runner.make_engine, runner.WarningStateMachine
    runner.make_engine, runner.WarningStateMachine = make, RecWsm  # type: ignore[assignment,misc]
    try:
        tr = runner.run_trial(spec, trial, progress=progress)
    finally:
        runner.make_engine, runner.WarningStateMachine = saved  # type: ignore[assignment,misc]
    return Recording(spec, frames, plate_size(spec), tr)


def plate_candidates_only(r: Recording, n_frames: int | None = None) -> Recording:
    """The first n_frames with only the ROIs the twin's rank can select (rank_q.score OK with the plate decision
    1): rank's selection and merge look at those only, so the pipeline's output is unchanged, with far fewer link
    bytes (the QEMU UART is slow); the counters of the dropped ROIs differ."""
    out = []
    for f in r.frames[:n_frames]:
        hdr = rec.unpack(f.records)
        W, H = hdr.header.width, hdr.header.height
        keep = []
        for k, x0, y0, w, h, px in f.rois:
            b = hdr.records[k]
            frame = np.zeros((H, W, 3), np.uint8)
            frame[y0:y0 + h, x0:x0 + w] = np.frombuffer(px, np.uint8).reshape(h, w, 3)
            s = RQ.score(frame, (b.x0, b.y0, b.x1, b.y1), min(int(b.area), 0x7FFFFFFF),
                         (x0, y0, x0 + w - 1, y0 + h - 1))
            if s.status == RQ.RS_OK and s.plate:
                keep.append((k, x0, y0, w, h, px))
        out.append(replace(f, rois=keep))
    return replace(r, frames=out)


def _q(x: float, frac: int, lo: int, hi: int) -> int:
    return max(lo, min(hi, round(x * (1 << frac))))


def pack_frame(f: FrameIn, seq: int, *, tick: bool = False, inject: bytes | None = None,
               time_ms: int | None = None) -> tuple[bytes, int]:
    """One frame's link messages as one chunk, from link seq `seq`; returns the chunk and the next seq.
    tick: a TICK(frame time) first (the co-simulation's time-stepped DSP clock). A frame the locator aborted
    (f.video has the aborted bit) has no RECORDS and no ROIs: the FPGA sends nothing for it but FRAME_END."""
    speed, yaw, acc = f.own
    own = L.pack(L.OWN_MOTION, speed=_q(speed, _SPEED_Q, 0, 0xFFFF), yaw_rate=_q(yaw, _YAW_Q, -0x8000, 0x7FFF),
                 accel=_q(acc, _ACCEL_Q, -0x8000, 0x7FFF), valid=7)
    t = (f.time_ms if time_ms is None else time_ms) & 0xFFFFFFFF
    msgs = []
    if tick:
        msgs.append((L.T_TICK, L.pack(L.TICK, time_ms=t)))
    if not f.video.video & FM.ABORTED:
        msgs.append((L.T_RECORDS, f.records))
        msgs += [(L.T_ROI, L.pack_roi(f.number, k, x0, y0, w, h, px)) for k, x0, y0, w, h, px in f.rois]
    msgs.append((L.T_OWN_MOTION, own))
    if inject is not None:
        msgs.append((L.T_WARN_INJECT, inject))
    msgs.append((L.T_FRAME_END, L.pack(L.FRAME_END, frame_number=f.number, time_ms=t, **f.video.fields())))
    c = bytearray()
    for mtype, payload in msgs:
        c += L.put_frame(mtype, seq & 0xFF, payload)
        seq += 1
    return bytes(c), seq


def pack_tick(time_ms: int, seq: int) -> tuple[bytes, int]:
    """A TICK alone (the co-simulation clock while no frame comes); returns it and the next seq."""
    return L.put_frame(L.T_TICK, seq & 0xFF, L.pack(L.TICK, time_ms=time_ms & 0xFFFFFFFF)), seq + 1


def link_frames(r: Recording, *, inject: dict[int, bytes] | None = None,
                time_shift_ms: dict[int, int] | None = None) -> list[bytes]:
    """Each frame's link messages (RECORDS, its ROIs, OWN_MOTION, FRAME_END) as one chunk, one seq counter.
    Tests: inject puts a WARN_INJECT payload before frame k's FRAME_END, time_shift_ms moves its time."""
    out, seq = [], 0
    for f in r.frames:
        c, seq = pack_frame(f, seq, inject=(inject or {}).get(f.number),
                            time_ms=f.time_ms + (time_shift_ms or {}).get(f.number, 0))
        out.append(c)
    return out


def plate_size(spec: Any) -> tuple[float, float]:
    from golden.plates import get_plate

    pt = get_plate(spec.vehicles[spec.target_index].plate)
    return (pt.width_m, pt.height_m)


def spec_config(spec: Any) -> A.AppConfig:
    """The app configuration for a scenario: its camera, plate types from classify in the scenario's region
    (the target's plate size and key 1 for use_classify = 0), golden defaults of the tracker and the scenario's
    warning configuration."""
    return A.AppConfig.from_golden(spec.camera, plate_size(spec), 1, None, spec.warn, use_classify=True,
                                   region=spec.detection.region)


def app_config(r: Recording) -> A.AppConfig:
    return spec_config(r.spec)


PRESET_DIR = Path(__file__).resolve().parents[2] / "build" / "fw" / "preset"


def write_preset(cfg: A.AppConfig, out_dir: Path = PRESET_DIR) -> bool:
    """out_dir/pfcw_app_preset.h: the config's bytes for a -DPFCW_APP_PRESET build (firmware/src/app.c).
    Returns True when the file changed (its build's app.o is then removed: the Makefile does not track it)."""
    b = cfg.to_bytes()
    rows = [", ".join(f"0x{x:02x}" for x in b[i:i + 16]) for i in range(0, len(b), 16)]
    head = ["/* generated by sim/fw/pipeline.py write_preset: a pfcw_app_config_t (golden/fixed/app_q.py"
            " AppConfig.to_bytes) */", "#ifndef PFCW_APP_PRESET_H", "#define PFCW_APP_PRESET_H",
            "#include <stdint.h>", f"static const uint8_t pfcw_app_preset[{len(b)}] = {{"]
    text = "\n".join([*head, *(f"    {r}," for r in rows), "};", "#endif", ""])
    path = out_dir / "pfcw_app_preset.h"
    if path.is_file() and path.read_text() == text:
        return False
    out_dir.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    (out_dir / "stm32f405" / "obj" / "app.o").unlink(missing_ok=True)
    return True


def build_preset_target(cfg: A.AppConfig, out_dir: Path = PRESET_DIR, extra: str = "") -> Path:
    """The target ELF configured with cfg at boot, built in out_dir (sim/fw/qemu.make_target with
    TGT_EXTRA_CFLAGS, plus extra); the preset is written and built under one lock, as make_target builds."""
    import fcntl

    from sim.fw.qemu import make_target

    repo = Path(__file__).resolve().parents[2]
    lock_path = repo / "build" / "fw" / "preset.lock"
    lock_path.parent.mkdir(parents=True, exist_ok=True)
    with open(lock_path, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        write_preset(cfg, out_dir)
        r = make_target("target", build=out_dir, extra_cflags=f"-DPFCW_APP_PRESET -I{out_dir} {extra}".rstrip())
    if r.returncode != 0:
        raise RuntimeError(f"preset target build failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return out_dir / "stm32f405" / "pfcw.elf"


@dataclass
class Run:
    hmi: list[bytes]  # HMI bytes per frame
    levels: list[int]  # warn stage level per frame (warn_output)
    ttc_s: list[float]  # warn stage TTC per frame (ttc_time Q16 as s; inf when not valid)
    acks: list[dict[str, int]]
    counters: dict[str, int]


def run_twin(chunks: list[bytes], times: list[int], cfg: A.AppConfig, profile: int = 0) -> Run:
    a = A.App()
    A.init(a, profile)
    assert A.configure(a, cfg) == A.CFG_OK
    tx = bytearray(A.tx_drain(a))
    hmi, levels, ttcs = [], [], []
    for c, t in zip(chunks, times, strict=True):
        pos = 0
        while pos < len(c):
            _, n = A.rx(a, c, t, pos)
            pos += n
        hmi.append(A.hmi_drain(a))
        o = a.warn_out
        levels.append(o.level if o is not None else 0)
        ttcs.append(o.ttc_s / 65536 if o is not None and o.ttc_valid else math.inf)
        tx += A.tx_drain(a)
    acks = [x[2] for x in L.split_replies(bytes(tx)) if x is not None and x[0] == L.T_FRAME_ACK]
    return Run(hmi, levels, ttcs, acks, dict(a.count))


def run_c(chunks: list[bytes], times: list[int], cfg: A.AppConfig, profile: int = 0, lib: Any = None) -> Run:
    """The host build (or lib, e.g. the host-san one) on the chunks, configured with cfg."""
    from sim.fw import api
    from sim.fw.host import library

    app = api.CApp(library() if lib is None else lib, profile)
    st = app.configure(cfg.to_bytes())
    assert st == A.CFG_OK, f"pfcw_app_configure: {st}"
    tx = bytearray(app.tx_drain())
    hmi, levels, ttcs = [], [], []
    fields = {f.name: f.offset for f in TABLE.message("warn_output").fields}
    lvl_off = next(f.offset for f in TABLE.message("warn_output").fields if f.name == "level")
    for c, t in zip(chunks, times, strict=True):
        pos = 0
        while pos < len(c):
            _, n = app.rx(c, t, pos)
            pos += n
        hmi.append(app.hmi_drain())
        w = app.pipeline()[0]
        levels.append(int.from_bytes(w[lvl_off:lvl_off + 4], "little"))
        tv = int.from_bytes(w[fields["ttc_valid"]:fields["ttc_valid"] + 4], "little")
        ttcs.append(int.from_bytes(w[fields["ttc_s"]:fields["ttc_s"] + 4], "little", signed=True) / 65536
                    if tv else math.inf)
        tx += app.tx_drain()
    acks = [x[2] for x in L.split_replies(bytes(tx)) if x is not None and x[0] == L.T_FRAME_ACK]
    return Run(hmi, levels, ttcs, acks, app.counters()[0])


def first_hmi_diff(a: list[bytes], b: list[bytes]) -> str | None:
    """None when equal, else 'frame k byte i: ...' of the first difference."""
    for k, (x, y) in enumerate(zip(a, b, strict=True)):
        if x != y:
            i = next((i for i, (p, q) in enumerate(zip(x, y, strict=False)) if p != q), min(len(x), len(y)))
            return f"frame {k} byte {i}: C {x[i:i + 1].hex() or 'end'}, twin {y[i:i + 1].hex() or 'end'}"
    return None


def onsets(levels: list[int]) -> list[tuple[int, int]]:
    """(frame, level) where the level rises."""
    return [(k, lv) for k, lv in enumerate(levels) if lv > (levels[k - 1] if k else 0)]


def compare(spec: Any | None = None) -> dict[str, Any]:
    """Record (short_spec() by default), run twin and C, compare; the figures as a dict."""
    return compare_recording(record(short_spec() if spec is None else spec))


def compare_recording(r: Recording) -> dict[str, Any]:
    """Twin and C on a recording's link stream: HMI bytes, replies, counters, levels and TTCs compared; the
    twin's onsets against golden's."""
    s = r.spec
    chunks = link_frames(r)
    times = [f.time_ms for f in r.frames]
    cfg = app_config(r)
    tw = run_twin(chunks, times, cfg)
    cc = run_c(chunks, times, cfg)
    gl = [f.golden_level for f in r.frames]
    go, qo = onsets(gl), onsets(tw.levels)
    pairs = []
    for lv in sorted({lv for _, lv in go} | {lv for _, lv in qo}):
        kg = next((k for k, v in go if v == lv), None)
        kq = next((k for k, v in qo if v == lv), None)
        ttc_diff = None
        if kg is not None and kq is not None and math.isfinite(r.frames[kg].golden_ttc_s) \
                and math.isfinite(tw.ttc_s[kq]):
            ttc_diff = round(tw.ttc_s[kq] - r.frames[kg].golden_ttc_s, 4)
        pairs.append({"level": lv, "golden_frame": kg, "twin_frame": kq,
                      "shift_frames": None if kg is None or kq is None else kq - kg,
                      "golden_ttc_s": None if kg is None else r.frames[kg].golden_ttc_s,
                      "twin_ttc_s": None if kq is None else tw.ttc_s[kq], "ttc_diff_s": ttc_diff})
    return {
        "scenario": s.name, "camera": s.camera.name, "frames": len(r.frames),
        "link_bytes": sum(len(c) for c in chunks), "rois": sum(len(f.rois) for f in r.frames),
        "hmi_bytes": sum(len(h) for h in tw.hmi), "hmi_equal": tw.hmi == cc.hmi,
        "hmi_first_diff": first_hmi_diff(cc.hmi, tw.hmi), "acks_equal": tw.acks == cc.acks,
        "counters_equal": tw.counters == cc.counters, "levels_equal": tw.levels == cc.levels,
        "ttc_equal": tw.ttc_s == cc.ttc_s,
        "counters": tw.counters, "golden_onsets": go, "twin_onsets": qo, "onset_pairs": pairs,
        "level_diff_frames": sum(a != b for a, b in zip(gl, tw.levels, strict=True)),
        "max_ttc_diff_s": max((abs(a - f.golden_ttc_s) for a, f in zip(tw.ttc_s, r.frames, strict=True)
                               if math.isfinite(a) and math.isfinite(f.golden_ttc_s)), default=None),
    }


def corrupt_pixels(r: Recording, seed: int) -> Recording:
    """Hostile pixels with valid framing: in about half the ROIs a few rectangles of noise, saturation or a
    constant (the CRC is made anew when the stream is built), so they reach corners, classify and pose."""
    rng = np.random.default_rng(seed)
    frames = []
    for f in r.frames:
        rois = []
        for k, x0, y0, w, h, px in f.rois:
            a = np.frombuffer(px, np.uint8).reshape(h, w, 3).copy()
            if rng.random() < 0.5:
                for _ in range(int(rng.integers(1, 4))):
                    ya, xa = int(rng.integers(0, h)), int(rng.integers(0, w))
                    yb, xb = ya + int(rng.integers(1, h + 1)), xa + int(rng.integers(1, w + 1))
                    kind = rng.random()
                    blk = a[ya:yb, xa:xb]
                    blk[...] = (rng.integers(0, 256, blk.shape, dtype=np.uint8) if kind < 0.5
                                else np.uint8(255 if kind < 0.75 else int(rng.integers(0, 256))))
            rois.append((k, x0, y0, w, h, a.tobytes()))
        frames.append(replace(f, rois=rois))
    return replace(r, frames=frames)


def san_main(inp: str, out: str) -> None:
    """Subprocess side of the sanitizer run (LD_PRELOAD libasan): the host-san build on pickled (chunks,
    times, config bytes); the Run's HMI bytes, levels, acks and counters pickled to out."""
    import ctypes
    import pickle

    from sim.fw import api
    from sim.fw.host import build

    chunks, times, cfg_bytes = pickle.loads(Path(inp).read_bytes())
    app = api.CApp(ctypes.CDLL(str(build("host-san"))))
    assert app.configure(cfg_bytes) == A.CFG_OK
    hmi = []
    for c, t in zip(chunks, times, strict=True):
        pos = 0
        while pos < len(c):
            pos += app.rx(c, t, pos)[1]
        hmi.append(app.hmi_drain())
        app.tx_drain()
    Path(out).write_bytes(pickle.dumps((hmi, app.counters()[0])))


if __name__ == "__main__":
    # python -m sim.fw.pipeline [--json OUT] [GAP_M SPEED_MPS DURATION_S]
    # python -m sim.fw.pipeline --san IN.pkl OUT.pkl   (the sanitizer subprocess)
    args = sys.argv[1:]
    if args[:1] == ["--san"]:
        san_main(args[1], args[2])
        sys.exit(0)
    rest = args[2:] if args[:1] == ["--json"] else args
    res = compare(short_spec(float(rest[2]), float(rest[0]), float(rest[1])) if len(rest) == 3 else None)
    if args[:1] == ["--json"] and len(args) > 1:
        Path(args[1]).parent.mkdir(parents=True, exist_ok=True)
        Path(args[1]).write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))

"""The whole-chain co-simulation of one scenario trial (issue 8), stage by stage:

  render_trial      the scenario trial through sim/fw/pipeline.record (sim.scenarios.runner.run_trial with
                    golden's engine): per frame the rendered RGB frame, golden's record stream, ROIs and own
                    motion, and the float golden trial (its logs and onsets) for the report
  inject_video      FaultInjector.video: the frame the camera delivers (None: dropout)
  fpga_records      the plate locator on that frame: the Verilator harness (RtlSide: frames batched into one
                    harness process per batch, batches in a pool of processes, the LocatorState of every job
                    preset from golden's and checked against the RTL's own after the frame) or the HLS C model
                    (HlsSide, its own state carried frame to frame)
  check_records     the frame's records byte for byte against golden's on the same frame
  pack_link         RECORDS, the ROI pixels cut from the frame for the FPGA's records (pipeline.cut_rois),
                    OWN_MOTION, FRAME_END (pipeline.pack_frame; a TICK first when the link protocol has one)
  inject_link       FaultInjector.link
  dsp_frame         the firmware: QEMU netduinoplus2 (DspQemu) or the host build (DspHost); FRAME_ACK and the
                    frame's HMI bytes
  relay_serial      those bytes through FaultInjector.serial into a real pty at the frame's scenario time plus
                    its FPGA latency, any wait for the firmware to finish earlier frames (one core) and its
                    firmware time, 115200 baud (serial_link.SerialRelay), to the HMI device
  golden_only_run   the same frames through golden's FPGA side, the same packer and golden's bit-true DSP
                    twin (golden/fixed/app_q.py): the reference HMI byte stream, replayed to a device with the
                    same serial time model

The FPGA stage runs in worker processes while the renderer goes on, and the DSP stage consumes their results
in frame order in a thread, so rendering, RTL simulation and QEMU overlap; QEMU is stopped while the DSP stage
waits (DspQemu.pause) and pinned to one core (in a parallel run, a core it takes from DSP_CORES per frame).
run_chain returns a ChainResult; sim/cosim/report.py writes the report.
"""

from __future__ import annotations

import contextlib
import math
import os
import queue
import shutil
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from golden.locate.pipeline import LocatorState
from sim.cosim import dsp as D
from sim.cosim.latency import FW_MHZ, TICKS_PER_INSN, HmiClassifier, fpga_clock, frame_row
from sim.cosim.serial_link import SerialRelay
from sim.fw import pipeline as P

FPGA_KINDS = ("rtl", "hls", "golden")

# Set by a parallel runner (platefcw/cmd_cosim.py runs one scenario per process) in each worker process:
# RTL_SLOTS, a semaphore shared by every scenario's harness jobs (so N scenarios do not start N x rtl_workers
# harness processes on a 2-core host); PROGRESS_SINK(scenario, stage, frames_done) in place of the tqdm bars.
RTL_SLOTS: Any = None
PROGRESS_SINK: Callable[[str, str, int], None] | None = None
# DSP_CORES: a queue of core numbers shared by the scenarios of a parallel run: a QEMU runs a frame only while it
# holds one (pinned to it) and is paused otherwise, so at most that many QEMUs spin at a time, each on its own core
# (a QEMU whose vCPU shares a core with another spinning vCPU waits a time slice for every byte). None: this
# run's QEMU alone, pinned to the last core.
DSP_CORES: Any = None


class _SinkBar:
    """A tqdm stand-in that reports a stage's frame count to PROGRESS_SINK."""

    def __init__(self, sink: Callable[[str, str, int], None], name: str, stage: str) -> None:
        self.sink, self.name, self.stage, self.n = sink, name, stage, 0

    def update(self, k: int = 1) -> None:
        self.n += k
        self.sink(self.name, self.stage, self.n)

    def close(self) -> None:
        pass


DSP_KINDS = ("qemu", "host", "twin")
REPO = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class ChainOptions:
    fpga: str = "rtl"  # rtl (Verilator harness) | hls (the HLS C model) | golden (golden/locate)
    dsp: str = "qemu"  # qemu (target firmware on netduinoplus2) | host (host build) | twin (app_q.py)
    faults: tuple[Any, ...] = ()  # sim.cosim.faults.Fault
    waves: Path | None = None  # FST of the first frame's RTL run
    progress: bool = True
    icount: bool = True  # QEMU -icount shift=0: instruction counts for the latency budget
    elf: Path | None = None  # a target ELF built beforehand (DspQemu builds its own otherwise)
    rtl_batch: int = 6  # frames per harness process
    rtl_workers: int = 2  # harness processes at a time
    max_ahead: int = 36  # frames rendered ahead of the DSP (bounds the frames held in memory)
    rtl_nice: int = 0  # nice value of the harness processes (a parallel run lowers them below QEMU)

    def check(self) -> None:
        if self.fpga not in FPGA_KINDS:
            raise ValueError(f"unknown --fpga {self.fpga!r}: use rtl (Verilator harness), hls (HLS C model) or "
                             "golden (golden's numpy locator)")
        if self.dsp not in DSP_KINDS:
            raise ValueError(f"unknown --dsp {self.dsp!r}: use qemu (target firmware in QEMU), host (host build) or "
                             "twin (golden's bit-true DSP twin)")


# ------------------------------------------------------------------------------------------------ faults

@dataclass(frozen=True)
class _Video:
    rgb: NDArray[np.uint8]
    line_lengths: tuple[int, ...] | None = None


class NoFaults:
    """The fault-free injector (the interface of sim.cosim.faults.FaultInjector), used while that module is
    absent."""

    def __init__(self, faults: Any = (), seed: int = 0) -> None:
        self.faults = tuple(faults)

    def video(self, index: int, t_s: float, rgb: NDArray[np.uint8]) -> Any:
        return _Video(rgb)

    def link(self, t_s: float, data: bytes) -> bytes:
        return data

    def serial(self, t_s: float, data: bytes) -> bytes:
        return data

    def hmi_connected(self, t_s: float) -> bool:
        return True

    def dsp_reset_between(self, t0_s: float, t1_s: float) -> bool:
        return False

    def active(self, t_s: float) -> list[Any]:
        return []


def faults_module() -> Any:
    try:
        import sim.cosim.faults as F
    except ModuleNotFoundError:
        return None
    return F


def make_injector(faults: tuple[Any, ...], seed: int) -> tuple[Any, Callable[[Any], bool]]:
    F = faults_module()
    if F is None:
        if faults:
            raise ValueError("fault injection needs sim/cosim/faults.py, which is not there yet")
        return NoFaults(), lambda vf: False
    return F.FaultInjector(faults, seed), F.aborted


# ------------------------------------------------------------------------------------------------ frames

@dataclass
class FrameJob:
    """One frame on its way from the renderer to the DSP."""

    f: P.FrameIn  # golden's FrameIn (records, ROIs; own motion once the runner's warning stage ran)
    t_s: float
    rgb: NDArray[np.uint8] | None  # the frame the camera delivered (None: dropout)
    aborted: bool  # a malformed frame the locator aborts (golden's rule)
    golden_records: bytes | None  # golden's records on the delivered frame
    state_in: LocatorState
    state_out: LocatorState
    rendered_s: float = 0.0
    video: Any = None  # the VideoFrame the camera delivered (its line packets, for a malformed frame)


@dataclass
class FpgaOut:
    records: bytes | None
    rois: list[tuple[int, int, int, int, int, bytes]]
    stats: dict[str, int] | None = None
    state_diff: str | None = None  # the FPGA's state after the frame differs from golden's
    wall_s: float = 0.0
    video: Any = None  # the engine's frame monitor status (VideoStatus); None: the packer uses golden's monitor


@dataclass
class FrameTrace:
    number: int
    t_s: float
    time_ms: int
    delivered: bool
    aborted: bool
    records_equal: bool | None  # None: no records on either side (dropout)
    records_diff: str | None
    state_diff: str | None
    link_bytes: int
    link_equal: bool  # the chunk equals the golden-only run's for this frame
    rois: int
    ack: dict[str, int] | None
    hmi: bytes
    hmi_sent_s: float | None  # scenario time the DSP put this frame's HMI bytes on its UART
    latency: dict[str, Any]
    reset: bool = False
    stage_s: dict[str, float] = field(default_factory=dict)


@dataclass
class GoldenOnly:
    hmi: list[bytes]
    levels: list[int]
    ttc_s: list[float]
    events: list[Any]  # the HMI device's events on the golden-only stream


@dataclass
class ChainResult:
    spec: Any
    trial: int
    options: ChainOptions
    frames: list[FrameTrace]
    recording: P.Recording
    golden: GoldenOnly
    device_events: list[Any]
    device_rx: bytes  # what the HMI device read off its pty
    device_back: bytes  # what it wrote back (ACKs, heartbeats)
    dsp_hmi: bytes  # what the DSP sent (before serial faults)
    dsp_exit: int | None
    fpga_clock: tuple[float, str]
    timing: dict[str, float]
    faults: tuple[Any, ...]
    pty: str | None

    @property
    def golden_hmi(self) -> bytes:
        return b"".join(self.golden.hmi)


# ------------------------------------------------------------------------------------------------ FPGA


def _state_diff(got: LocatorState, want: LocatorState) -> str | None:
    if got == want:
        return None
    return f"locator state after the frame: fpga {got}, golden {want}"


Put = Callable[[FrameJob, "Future[FpgaOut]"], None]  # hands a frame's pending FPGA result to the DSP stage


class GoldenSide:
    """Golden's FPGA side itself (the records record() got from golden/locate on the delivered frame)."""

    def submit(self, job: FrameJob, out: Put) -> None:
        fut: Future[FpgaOut] = Future()
        w = job.golden_records
        fut.set_result(FpgaOut(None, []) if job.rgb is None or w is None else FpgaOut(w, _rois(job.rgb, w)))
        out(job, fut)

    def flush(self, out: Put) -> None:
        pass

    def close(self) -> None:
        pass


class HlsSide:
    """The HLS C model (sim/hls/engine.py), synchronously, its own LocatorState carried frame to frame."""

    def __init__(self) -> None:
        self.state = LocatorState()

    def submit(self, job: FrameJob, out: Put) -> None:
        from sim.hls.engine import hls_records_bytes, read_monitor

        fut: Future[FpgaOut] = Future()
        t0 = time.perf_counter()
        if job.rgb is None or job.aborted:  # the C model takes whole frames: malformed lines never reach it
            fut.set_result(FpgaOut(None, []))
        else:
            wire, new = hls_records_bytes(job.rgb, None, self.state)
            self.state = new
            fut.set_result(FpgaOut(wire, _rois(job.rgb, wire), None, _state_diff(new, job.state_out),
                                   time.perf_counter() - t0, read_monitor()))
        out(job, fut)

    def flush(self, out: Put) -> None:
        pass

    def close(self) -> None:
        pass


def _rois(rgb: NDArray[np.uint8], wire: bytes) -> list[tuple[int, int, int, int, int, bytes]]:
    from golden.locate import records as rec

    return P.cut_rois(rgb, rec.unpack(wire).records)


class RtlSide:
    """The Verilator harness, `batch` frames per harness process, `workers` processes at a time. The harness
    starts every job from a reset core with the state preset from the job line, so each job gets golden's
    state before the frame; the RTL's state after it (stats.txt) is checked against golden's, which makes
    the batch equivalent to carrying the RTL's own state frame to frame."""

    def __init__(self, work: Path, batch: int, workers: int, waves: Path | None, nice: int = 0) -> None:
        from sim.rtl.engine import build_harness

        self.work = work
        self.nice = nice
        self.batch = max(1, batch)
        self.pool = ThreadPoolExecutor(max(1, workers), thread_name_prefix="rtl")
        self.pending: list[FrameJob] = []
        self.futures: list[tuple[int, Future[list[FpgaOut]]]] = []
        self.waves = waves
        build_harness()
        if waves is not None:
            build_harness(waves=True)

    def submit(self, job: FrameJob, out: Put) -> None:
        self.pending.append(job)
        if len(self.pending) >= self.batch or (self.waves is not None and job.f.number == 0):
            self.flush(out)

    def flush(self, out: Put) -> None:
        if not self.pending:
            return
        jobs, self.pending = self.pending, []
        waves = self.waves if jobs[0].f.number == 0 else None
        batch_fut = self.pool.submit(self._run, jobs, waves)
        for i, job in enumerate(jobs):
            fut: Future[FpgaOut] = Future()

            def done(bf: Future[list[FpgaOut]], i: int = i, fut: Future[FpgaOut] = fut) -> None:
                if bf.cancelled():  # the run ended early (close()): nobody waits for this frame any more
                    fut.cancel()
                    return
                e = bf.exception()
                if e is not None:
                    fut.set_exception(e)
                else:
                    fut.set_result(bf.result()[i])
            batch_fut.add_done_callback(done)
            out(job, fut)

    def _run(self, jobs: list[FrameJob], waves: Path | None) -> list[FpgaOut]:
        from golden.locate.config import LocatorConfig
        from sim.rtl.engine import Job, read_monitor, read_stats, run_jobs

        t0 = time.perf_counter()
        d = Path(tempfile.mkdtemp(prefix=f"b{jobs[0].f.number:05d}_", dir=self.work))
        words = LocatorConfig().to_words()
        try:
            rj: list[Job | None] = []
            for j in jobs:
                if j.rgb is None:
                    rj.append(None)
                    continue
                p = d / f"f{j.f.number:05d}.rgb"
                p.write_bytes(np.ascontiguousarray(j.rgb, dtype=np.uint8).tobytes())
                h, w = j.rgb.shape[:2]
                lines = None
                if j.aborted:  # the camera's malformed line packets go to the RTL as such: it must abort
                    F = faults_module()
                    lines = F.rtl_job_lines(j.video) if F is not None else None
                rj.append(Job(p, d / f"o{j.f.number:05d}", w, h, words, j.state_in, line_lengths=lines))
            real = [x for x in rj if x is not None]
            if real:
                with RTL_SLOTS if RTL_SLOTS is not None else contextlib.nullcontext():
                    _nice_thread(self.nice)  # the harness process inherits this thread's nice value
                    run_jobs(real, waves=None if waves is None else str(waves), taps=False)
            outs = []
            wall = (time.perf_counter() - t0) / max(1, len(real))
            for j, x in zip(jobs, rj, strict=True):
                if x is None:
                    outs.append(FpgaOut(None, []))
                    continue
                assert j.rgb is not None
                wire = (x.out_dir / "records.bin").read_bytes()
                s = read_stats(x.out_dir)
                got = LocatorState(s["frame_count"], s["prev_mean"] if s["has_prev"] else None)
                video = read_monitor(x.out_dir)
                if j.aborted and not wire:  # aborted as golden's rule says: no records, nothing to cut
                    outs.append(FpgaOut(None, [], s, _state_diff(got, j.state_out), wall, video))
                    continue
                outs.append(FpgaOut(wire, _rois(j.rgb, wire), s, _state_diff(got, j.state_out), wall, video))
            return outs
        finally:
            shutil.rmtree(d, ignore_errors=True)

    def close(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)


def _nice_thread(nice: int) -> None:
    """This thread's nice value (Linux: per thread, and a child process started from it inherits it). The
    harness is throughput work; QEMU's USART hand-offs are latency-bound, so under contention the harness
    should be the one that waits."""
    if nice <= 0:
        return
    with contextlib.suppress(OSError, AttributeError):
        os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), nice)


def check_records(golden: bytes | None, fpga: bytes | None) -> tuple[bool | None, str | None]:
    """(equal, where the first difference is)."""
    from sim.rtl.engine import first_mismatch

    if golden is None and fpga is None:
        return None, None
    if golden is None or fpga is None:
        return False, f"records: fpga {'none' if fpga is None else len(fpga)} bytes, golden " \
                      f"{'none' if golden is None else len(golden)}"
    m = first_mismatch("records.bin", golden, fpga)
    return m is None, m


# ------------------------------------------------------------------------------------------------ the run


def golden_only_run(rec: P.Recording, cfg: Any, tick: bool) -> tuple[list[bytes], P.Run]:
    """Golden's FPGA side -> the chain's packer -> golden's bit-true DSP twin: the reference HMI bytes."""
    chunks, seq = [], 0
    for f in rec.frames:
        c, seq = P.pack_frame(f, seq, tick=tick)
        chunks.append(c)
    return chunks, P.run_twin(chunks, [f.time_ms for f in rec.frames], cfg)


def replay_device(hmi: list[bytes], times_s: list[float], profile: Any, end_s: float) -> list[Any]:
    """Per-frame HMI bytes, sent at the frame's time, through the serial time model to a device (no pty)."""
    relay = SerialRelay(profile, None, pty=False)
    for t, b in zip(times_s, hmi, strict=True):
        relay.advance(t)
        relay.deliver(t, b)
    relay.finish(end_s)
    return relay.events


def run_chain(spec: Any, opts: ChainOptions, trial: int = 0, *, work_dir: Path | None = None) -> ChainResult:
    """One trial of spec through the whole chain."""
    from tqdm import tqdm

    opts.check()
    t_start = time.perf_counter()
    seed = spec.seed + trial
    injector, aborted = make_injector(tuple(opts.faults), seed)
    cfg = P.spec_config(spec)
    tick = D.HAS_TICK
    mhz, clock_src = fpga_clock()
    work = Path(tempfile.mkdtemp(prefix="cosim_", dir=work_dir))
    fault_free = not opts.faults

    dsp = D.make_dsp(opts.dsp, cfg, icount=opts.icount)
    timing: dict[str, float] = {}
    t0 = time.perf_counter()
    if isinstance(dsp, D.DspQemu):
        dsp.elf = opts.elf if opts.elf is not None else D.build_target(cfg)
    timing["dsp_build_s"] = time.perf_counter() - t0
    fpga: RtlSide | HlsSide | GoldenSide = RtlSide(work, opts.rtl_batch, opts.rtl_workers, opts.waves, opts.rtl_nice) \
        if opts.fpga == "rtl" else HlsSide() if opts.fpga == "hls" else GoldenSide()
    timing["fpga_build_s"] = time.perf_counter() - t0 - timing["dsp_build_s"]

    n_frames = spec.frames
    bar_r: Any
    bar_d: Any
    if PROGRESS_SINK is not None:  # a parallel run: the parent process shows one bar per scenario
        bar_r, bar_d = _SinkBar(PROGRESS_SINK, spec.name, "render"), _SinkBar(PROGRESS_SINK, spec.name, "dsp")
    else:
        bar_r = tqdm(total=n_frames, desc=f"{spec.name} render+golden", unit="frame", disable=not opts.progress,
                     leave=False, position=0)
        bar_d = tqdm(total=n_frames, desc=f"{spec.name} {opts.fpga}->{opts.dsp}->hmi", unit="frame",
                     disable=not opts.progress, leave=False, position=1)
    q: queue.Queue[tuple[FrameJob, Future[FpgaOut]] | None] = queue.Queue()
    ahead = threading.Semaphore(opts.max_ahead)
    finalized = threading.Condition()
    n_final = [0]
    traces: list[FrameTrace] = []
    errors: list[BaseException] = []
    relay = SerialRelay(spec.hmi_profile, injector)
    state = {"seq": 0, "hmi_len": 0, "t_prev": -math.inf, "dsp_s": 0.0, "relay_s": 0.0, "fpga_wait_s": 0.0,
             "core_wait_s": 0.0, "dsp_free_s": -math.inf}
    hmi_kind = HmiClassifier()  # what each frame's HMI bytes are: an alarm-state change, a repeat, start-up...

    def wait_final(k: int) -> None:
        with finalized:
            if n_final[0] <= k and not errors:
                dsp.pause()
            while n_final[0] <= k and not errors:
                finalized.wait(0.5)

    cores = DSP_CORES if isinstance(dsp, D.DspQemu) else None

    def consume() -> None:
        try:
            dsp.start()
            if isinstance(dsp, D.DspQemu) and cores is None:
                dsp.pin((os.cpu_count() or 1) - 1)
            while True:
                if q.empty():  # the renderer is behind: QEMU need not spin meanwhile
                    dsp.pause()
                item = q.get()
                if item is None:
                    return
                job, fut = item
                tw = time.perf_counter()
                if not fut.done():  # waiting for the RTL: give it QEMU's core
                    dsp.pause()
                out = fut.result()
                state["fpga_wait_s"] += time.perf_counter() - tw
                wait_final(job.f.number)
                if cores is None:
                    traces.append(dsp_frame(job, out))
                else:
                    tc = time.perf_counter()
                    dsp.pause()
                    core = cores.get()
                    state["core_wait_s"] += time.perf_counter() - tc
                    try:
                        dsp.pin(core)
                        traces.append(dsp_frame(job, out))
                        dsp.pause()
                    finally:
                        cores.put(core)
                ahead.release()
                bar_d.update(1)
        except BaseException as e:  # noqa: BLE001 -- re-raised in the main thread
            errors.append(e)
            while True:  # unblock the renderer until the main thread ends the run
                ahead.release()
                try:
                    if q.get(timeout=0.05) is None:
                        return
                except queue.Empty:
                    pass

    def send_ticks(job: FrameJob) -> None:
        """A dropout: no frame, so the FPGA side sends only the co-simulation clock, a TICK every
        TICK_STEP_MS of scenario time until the next frame; HMI bytes they cause go out at their time."""
        from sim.fw.linkgen import tick_times

        t_next = round((job.f.number + 1) * 1000.0 / spec.fps)
        for u in [job.f.time_ms, *tick_times(job.f.time_ms, t_next)]:
            c, state["seq"] = P.pack_tick(u, state["seq"])
            dsp.send(injector.link(u / 1000.0, c), u, ack="none")
            new, _ = emit(u / 1000.0, u / 1000.0)
            hmi_kind.feed(new)

    def emit(t_s: float, t_emit: float) -> tuple[bytes, float]:
        """The DSP's HMI bytes since the last emit onto the line at t_emit; (bytes, when the line started them)."""
        all_hmi = dsp.hmi_bytes_so_far()
        new, state["hmi_len"] = all_hmi[state["hmi_len"]:], len(all_hmi)
        tr = time.perf_counter()
        relay.advance(t_s)
        start, _ = relay.deliver(t_emit, new)
        state["relay_s"] += time.perf_counter() - tr
        return new, start

    def dsp_frame(job: FrameJob, out: FpgaOut) -> FrameTrace:
        from golden.locate import frame_monitor as FM

        f = job.f
        eq, diff = check_records(job.golden_records, out.records)
        golden_chunk, _ = P.pack_frame(f, state["seq"], tick=tick)
        reset = injector.dsp_reset_between(state["t_prev"], job.t_s)
        state["t_prev"] = job.t_s
        td = time.perf_counter()
        if reset:
            dsp.reset()
            state["dsp_free_s"] = -math.inf  # a fresh firmware has no frames queued
        chunk, ack = b"", None
        if job.rgb is None:
            send_ticks(job)
        else:
            # golden's monitor on the delivered frame; the RTL and HLS engines bring their own (FRAME_END carries
            # the engine's, a difference is a records-level failure of the frame)
            want = FM.ABORTED_FRAME if job.aborted else f.video if fault_free else FM.monitor(job.rgb)
            video = want if out.video is None else out.video
            if video != want:
                eq, diff = False, f"frame monitor: fpga {video}, golden {want}" + (f"; {diff}" if diff else "")
            fin = replace(f, records=out.records or b"", rois=out.rois, video=video)
            chunk, state["seq"] = P.pack_frame(fin, state["seq"], tick=tick)
            sent = injector.link(job.t_s, chunk)
            ack = dsp.send(sent, f.time_ms, ack="required" if sent == chunk else "maybe")
        dt_dsp = time.perf_counter() - td
        state["dsp_s"] += dt_dsp
        rtl_cycles = out.stats["latency"] if out.stats else None
        fw_ticks = int(ack["cycles"]) if ack is not None and isinstance(dsp, D.DspQemu) and opts.icount else None
        # the time model (docs/cosim.md): the records are out rtl_cycles after the last pixel; the firmware is one
        # core, so it starts on them once it has finished the frames before (a firmware slower than the frame
        # period queues frames), and its HMI bytes go out its instruction count later
        t_records = job.t_s + (0.0 if rtl_cycles is None else rtl_cycles / (mhz * 1e6))
        t_start = t_records if fw_ticks is None else max(t_records, state["dsp_free_s"])
        t_emit = t_start + (0.0 if fw_ticks is None else fw_ticks / TICKS_PER_INSN / (FW_MHZ * 1e6))
        if fw_ticks is not None:
            state["dsp_free_s"] = t_emit
        tr = time.perf_counter()
        new, line_start = emit(job.t_s, t_emit)
        lat = frame_row(f.number, job.t_s, rtl_cycles, fw_ticks, len(new), mhz, content=hmi_kind.feed(new),
                        dsp_wait_s=t_start - t_records, line_wait_s=max(0.0, line_start - t_emit) if new else 0.0)
        return FrameTrace(f.number, job.t_s, f.time_ms, job.rgb is not None, job.aborted, eq, diff, out.state_diff,
                          len(chunk), chunk == golden_chunk, len(out.rois), ack, new, t_emit if new else None, lat,
                          reset, {"render_s": job.rendered_s, "fpga_s": out.wall_s, "dsp_s": dt_dsp,
                                  "relay_s": time.perf_counter() - tr})

    def put(job: FrameJob, fut: Future[FpgaOut]) -> None:
        q.put((job, fut))

    gstate = [LocatorState()]
    t_last = [time.perf_counter()]

    def on_frame(f: P.FrameIn, rgb: NDArray[np.uint8], state_in: LocatorState, state_out: LocatorState) -> None:
        with finalized:
            n_final[0] = f.number  # frames before this one have their own motion now
            finalized.notify_all()
        if errors:
            raise RuntimeError("the DSP stage failed") from errors[0]
        t = f.number / spec.fps
        vf = injector.video(f.number, t, rgb)
        delivered = None if vf is None else vf.rgb
        ab = vf is not None and bool(aborted(vf))
        g_rec: bytes | None = f.records
        s_in, s_out = state_in, state_out
        if not fault_free:
            s_in = gstate[0]
            g_rec, s_out = _golden_on(delivered, ab, s_in)
            gstate[0] = s_out
        now = time.perf_counter()
        job = FrameJob(f, t, delivered, ab, g_rec, s_in, s_out, now - t_last[0], vf)
        t_last[0] = now
        ahead.acquire()
        fpga.submit(job, put)

    consumer = threading.Thread(target=consume, name="cosim-dsp", daemon=True)
    consumer.start()
    dsp_exit: int | None = None
    try:
        t0 = time.perf_counter()
        rec = P.record(spec, trial, on_frame=on_frame, progress=bar_r)
        fpga.flush(put)
        timing["render_s"] = time.perf_counter() - t0
        with finalized:
            n_final[0] = len(rec.frames)
            finalized.notify_all()
        q.put(None)
        consumer.join()
        if errors:
            raise errors[0]
        dsp_exit = dsp.stop() if isinstance(dsp, D.DspQemu) else 0
        relay.finish(max(rec.trial.end_time_s, relay.line_free_s))
    finally:
        q.put(None)  # ends the DSP thread on any exit
        bar_r.close()
        bar_d.close()
        fpga.close()
        dsp.close()
        relay.close()
        shutil.rmtree(work, ignore_errors=True)
    timing["chain_s"] = time.perf_counter() - t_start
    timing.update({k: v for k, v in state.items() if k.endswith("_s") and k != "dsp_free_s"})
    timing["dsp_paused_s"] = getattr(dsp, "paused_s", 0.0)

    t0 = time.perf_counter()
    _, twin = golden_only_run(rec, cfg, tick)
    times = [f.number / spec.fps for f in rec.frames]
    gev = replay_device(twin.hmi, times, spec.hmi_profile, rec.trial.end_time_s)
    timing["golden_only_s"] = time.perf_counter() - t0
    return ChainResult(spec, trial, opts, traces, rec, GoldenOnly(twin.hmi, twin.levels, twin.ttc_s, gev),
                       list(relay.events), bytes(relay.received), bytes(relay.back), bytes(relay.offered), dsp_exit,
                       (mhz, clock_src), timing, tuple(opts.faults), relay.port)


def _golden_on(rgb: NDArray[np.uint8] | None, aborted: bool, st: LocatorState) -> tuple[bytes | None,
                                                                                       LocatorState]:
    """Golden's records on the frame the camera delivered (golden's rule: no frame or an aborted one gives
    no records and leaves the state)."""
    from golden.locate import records as rec
    from golden.locate.pipeline import locate_stages

    if rgb is None or aborted:
        return None, st
    stages, new = locate_stages(rgb, None, st)
    return rec.pack(rec.FrameResult(stages.header, stages.records)), new


SOURCE_GLOBS = ("firmware/src/*.c", "firmware/include/*.h", "firmware/port/*/*.[ch]", "golden/fixed/*.py",
                "golden/formats/*.yaml", "golden/formats/dsp/*.yaml", "golden/hmi/*.py", "golden/locate/*.py",
                "rtl/*.v", "rtl/*.vh", "sim/rtl/harness.cpp", "hls/*.c", "hls/*.h")


def source_digest() -> str:
    """A hash of the sources the chain and its golden reference are built from: when it changes during a run,
    the firmware or harness built at one time meets a golden twin imported at another (a shared tree)."""
    import hashlib

    h = hashlib.sha256()
    for g in SOURCE_GLOBS:
        for p in sorted(REPO.glob(g)):
            h.update(str(p.relative_to(REPO)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


def load_cosim_spec(arg: str) -> tuple[Any, tuple[Any, ...]]:
    """A built-in scenario name or a spec file; a spec file may carry a `faults:` list (sim.cosim.faults
    faults_from_spec). Returns (spec, faults). Errors name the file or list the built-in names."""
    from sim.scenarios.spec import ScenarioSpecError, _read_mapping, builtin_spec, spec_from_dict

    if arg == "all":
        raise ScenarioSpecError("the co-simulation runs named scenarios (e.g. lvs lvm lvd), not all")
    p = Path(arg)
    if not (any(arg.endswith(s) for s in (".yaml", ".yml", ".json")) or p.is_file()):
        return builtin_spec(arg), ()
    if not p.is_file():
        raise ScenarioSpecError(f"scenario file {arg!r} not found")
    d = _read_mapping(p)
    faults: tuple[Any, ...] = ()
    if isinstance(d, dict) and "faults" in d:
        d = dict(d)
        items = d.pop("faults")
        F = faults_module()
        if F is None:
            raise ScenarioSpecError(f"{p}: faults: fault injection needs sim/cosim/faults.py, not there yet")
        if not isinstance(items, list):
            raise ScenarioSpecError(f"{p}: faults: must be a list of faults, got {type(items).__name__}")
        try:
            faults = tuple(F.faults_from_spec(items))
        except (ValueError, TypeError, KeyError) as e:
            raise ScenarioSpecError(f"{p}: faults: {e}") from None
    try:
        spec = spec_from_dict(d, "", base_dir=p.parent, source=str(p))
    except ScenarioSpecError as e:
        msg = str(e)
        raise ScenarioSpecError(msg if msg.startswith(str(p)) else f"{p}: {msg}") from None
    return spec, faults

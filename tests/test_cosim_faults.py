"""Fault injection through the co-simulation chain (issue 8; docs/cosim.md "Faults"), measured where the driver
sees it: on the HMI device emulator's events (sim/hmi/emulator.py, on a real pty behind the scenario-time serial
relay of sim/cosim/serial_link.py).

Requirements, one test per fault kind: the fault reaches the HMI within 200 ms of its onset (scenario time; an HMI
disconnect: the device shows link loss within 200 ms); no fault causes a false collision warning (a far-lead
variant, where no warning is due, catches every false alarm; on the warning scenario a collision shown while the
fault-free run shows none is false); every alarm-state change of the fault-free run still reaches the HMI under
1e-3 serial bit errors; the chain recovers when the fault clears (fault display off within the stated time, the
warning back where the fault-free run has one); only a dead line is taken for link loss.

The chain here: one rendering per scenario variant (sim/fw/pipeline.record, golden's FPGA side), then per case
the frames as the camera delivers them (sim/cosim/faults.FaultInjector), golden's locator on every frame a video
fault touched (from the state the frame found), the chain's packer (pipeline.pack_frame with TICK and the frame
monitor's video status), the link fault, the host build of the firmware (sim/cosim/dsp.DspHost, reset for
dsp_reset), the serial relay with its faults, the device. One case also runs sim/cosim/chain.run_chain itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cache
from typing import Any

import numpy as np
import pytest
from numpy.typing import NDArray

from golden.fixed import app_q as A
from golden.hmi.protocol import ALERT_COPIES, ALERT_REPEAT_MS, LINE_SILENCE_MS, Fault
from golden.hmi.stream import FrameDecoder
from golden.locate import frame_monitor as FM
from golden.locate import records as rec
from golden.locate.pipeline import LocatorState, locate_stages
from sim.cosim import faults as F
from sim.cosim.dsp import DspHost
from sim.cosim.serial_link import SerialRelay
from sim.fw import pipeline as P
from sim.fw.linkgen import tick_times
from sim.hmi.emulator import Event

DEADLINE_S = 0.2  # issue 8: a fault reaches the HMI within 200 ms
# the fault display is off again this long after the fault clears: APP_FAULT_CLEAR_FRAMES frames (+ one period);
# frozen: golden's fault.recovery_s of healthy frames first
CLEAR_S = {"frozen": 1.0 + 0.1}
CLEAR_DEFAULT_S = (A.FAULT_CLEAR_FRAMES + 1) / 30
WINDOW = (1.0, 1.4)  # the fault, seconds of scenario time (the warning scenario is in COLLISION by then)

VARIANTS = {"lead": dict(), "far": dict(gap_m=60.0, speed_mps=5.0)}  # short_spec arguments


# ------------------------------------------------------------------------------------------ measuring

@dataclass(frozen=True)
class Shown:
    """What the device showed from t on: the level and whether the fault display was on."""

    t: float
    level: str
    fault: bool


def timeline(events: list[Event]) -> list[Shown]:
    out: list[Shown] = []
    for e in events:
        if e.kind == "display":
            s = Shown(e.t, str(e.data["level"]), bool(e.data["fault_display"]))
            if not out or (out[-1].level, out[-1].fault) != (s.level, s.fault):
                out.append(s)
    return out


def shown_at(tl: list[Shown], t: float) -> Shown:
    cur = Shown(0.0, "NONE", False)
    for s in tl:
        if s.t > t:
            break
        cur = s
    return cur


def fault_delay(tl: list[Shown], onset_s: float) -> float | None:
    """Seconds from onset until the device first shows its fault display (None: never)."""
    return next((s.t - onset_s for s in tl if s.t >= onset_s and s.fault), None)


def clear_delay(tl: list[Shown], end_s: float) -> float | None:
    """Seconds from the fault's end until the fault display is off for good (None: still on at the end)."""
    last_on = max((i for i, s in enumerate(tl) if s.fault), default=None)
    if last_on is None:
        return 0.0
    off = tl[last_on + 1:] if last_on + 1 < len(tl) else []
    return None if not off else max(off[0].t - end_s, 0.0)


def false_collisions(tl: list[Shown], ref: list[Shown], tol_s: float = 0.1) -> list[float]:
    """Times the device starts showing COLLISION while the fault-free run shows none within tol_s."""
    out = []
    for i, s in enumerate(tl):
        if s.level == "COLLISION" and (i == 0 or tl[i - 1].level != "COLLISION"):
            near = [shown_at(ref, s.t + d).level for d in (-tol_s, 0.0, tol_s)]
            if "COLLISION" not in near:
                out.append(s.t)
    return out


def warnings_shown(tl: list[Shown]) -> list[Shown]:
    return [s for s in tl if s.level != "NONE"]


def change_delays(tl: list[Shown], ref: list[Shown], within_s: float) -> list[float | None]:
    """For each level change of the fault-free run, the delay until the run shows that level (None: not within
    within_s of it)."""
    out: list[float | None] = []
    for i, r in enumerate(ref):
        if i and ref[i - 1].level == r.level:
            continue
        hit = next((s.t - r.t for s in tl if r.t - 1e-9 <= s.t <= r.t + within_s and s.level == r.level), None)
        if hit is None and shown_at(tl, r.t).level == r.level:
            hit = 0.0
        out.append(hit)
    return out


def test_measures_can_fail() -> None:
    """The measuring functions on a made-up timeline: each requirement check fails where it must."""
    ref = [Shown(0.0, "NONE", False), Shown(0.7, "PRELIMINARY", False), Shown(0.74, "COLLISION", False)]
    run = [Shown(0.0, "NONE", False), Shown(0.9, "PRELIMINARY", False), Shown(1.25, "NONE", True),
           Shown(1.5, "COLLISION", False), Shown(2.0, "NONE", False), Shown(2.2, "COLLISION", False)]
    d = fault_delay(run, 1.0)
    assert d == pytest.approx(0.25) and not d <= DEADLINE_S  # too late: the check fails
    assert fault_delay(run, 1.3) is None
    assert clear_delay(run, 1.4) == pytest.approx(0.1) and not clear_delay(run, 1.4) <= 0.05
    assert false_collisions(run, ref) == [] and false_collisions(run, ref[:2]) == [1.5, 2.2]
    assert change_delays(run, ref, 0.15) == [0.0, None, None]
    assert change_delays(run, ref, 0.8) == [0.0, pytest.approx(0.2), pytest.approx(0.76)]


# ------------------------------------------------------------------------------------------ the chain

@dataclass
class Recorded:
    spec: Any
    rec: P.Recording
    rgb: list[NDArray[np.uint8]]
    state_in: list[LocatorState]


@cache
def recorded(variant: str) -> Recorded:
    spec = P.short_spec(**VARIANTS[variant])
    rgb: list[NDArray[np.uint8]] = []
    states: list[LocatorState] = []

    def hook(f: P.FrameIn, img: NDArray[np.uint8], state_in: Any, state_out: Any) -> None:
        rgb.append(img)
        states.append(state_in)

    r = P.record(spec, on_frame=hook)
    return Recorded(spec, r, rgb, states)


@dataclass
class CaseRun:
    events: list[Event]
    tl: list[Shown]
    relay: SerialRelay
    injector: F.FaultInjector
    acks: list[dict[str, int]]
    resets: list[float]
    dsp_faults: list[tuple[float, str, bool]]  # (scenario time, code, active) of the FAULT frames the DSP sent

    def rx_errors(self) -> int:
        return sum(v for k, v in self.relay.dev.counters.items() if k.startswith("rx_"))


VIDEO_KINDS = ("dropout", "frozen", "black", "malformed_lines")


def run_case(variant: str, faults: tuple[F.Fault, ...], seed: int = 1) -> CaseRun:
    r = recorded(variant)
    spec = r.spec
    inj = F.FaultInjector(faults, seed)
    dsp = DspHost(P.spec_config(spec), spec.hmi_profile)
    dsp.start()
    relay = SerialRelay(spec.hmi_profile, inj)
    relay.dev.follow_dsp_status = True
    if relay.ser is not None:
        # the pty can take over a second to report room again on a loaded host (seen with -n 2 beside the RTL
        # build): the relay's 1 s write timeout would fail the run, not the fault handling under test
        relay.ser.write_timeout = 10.0
    seq, sent_hmi, t_prev = 0, 0, -math.inf
    acks: list[dict[str, int]] = []
    resets: list[float] = []
    st: LocatorState | None = None  # the locator's own state once a video fault touched a frame

    dsp_faults: list[tuple[float, str, bool]] = []
    decoder = FrameDecoder()

    def emit(t: float) -> None:
        nonlocal sent_hmi
        h = dsp.hmi_bytes_so_far()
        new = h[sent_hmi:]
        dsp_faults.extend((t, m.msg.code.name, m.msg.active) for m in decoder.feed(new)  # type: ignore[union-attr]
                          if isinstance(getattr(m, "msg", None), Fault))
        relay.advance(t)
        relay.deliver(t, new)
        sent_hmi = len(h)

    try:
        for f, img, s_in in zip(r.rec.frames, r.rgb, r.state_in, strict=True):
            t = f.number / spec.fps
            if inj.dsp_reset_between(t_prev, t):
                dsp.reset()
                resets.append(t)
            t_prev = t
            vf = inj.video(f.number, t, img)
            touched = any(x.kind in VIDEO_KINDS and x.start_s <= t for x in faults)
            if vf is None:  # no frame: only the clock, a TICK every 10 ms until the next frame
                t_next = round((f.number + 1) * 1000.0 / spec.fps)
                for u in [f.time_ms, *tick_times(f.time_ms, t_next)]:
                    c, seq = P.pack_tick(u, seq)
                    dsp.send(inj.link(u / 1000.0, c), u, ack="none")
                    emit(u / 1000.0)
                continue
            fin = f
            if touched:
                st = s_in if st is None else st
                if F.aborted(vf):
                    fin = replace(f, records=b"", rois=[], video=FM.ABORTED_FRAME)
                else:
                    stages, st = locate_stages(vf.rgb, None, st)
                    fin = replace(f, records=rec.pack(rec.FrameResult(stages.header, stages.records)),
                                  rois=P.cut_rois(vf.rgb, stages.records), video=FM.monitor(vf.rgb))
            chunk, seq = P.pack_frame(fin, seq, tick=True)
            ack = dsp.send(inj.link(t, chunk), f.time_ms, ack="maybe")
            if ack is not None:
                acks.append(ack)
            emit(t)
        relay.finish(r.rec.trial.end_time_s)
    finally:
        relay.close()
        dsp.close()
    return CaseRun(relay.events, timeline(relay.events), relay, inj, acks, resets, dsp_faults)


@cache
def reference(variant: str) -> CaseRun:
    return run_case(variant, ())


def link_losses(run: CaseRun) -> list[Event]:
    return [e for e in run.events if e.kind == "link" and e.data["state"] == "lost"]


def _fault(text: str) -> tuple[F.Fault, ...]:
    return (F.parse_fault(text),)


def _check_video_like(kind: str, extra: str = "") -> tuple[CaseRun, float, float]:
    """A fault in WINDOW on the far-lead variant: shown within the deadline, no warning at all, cleared in time;
    on the warning scenario: shown in time, no false collision, the warning back after it. Returns the far run
    and the two delays."""
    text = f"{kind}@{WINDOW[0]}-{WINDOW[1]}{extra}"
    far = run_case("far", _fault(text))
    assert not warnings_shown(reference("far").tl), "the far-lead variant must need no warning"
    d = fault_delay(far.tl, WINDOW[0])
    assert d is not None and d <= DEADLINE_S, f"{text}: fault shown after {d} s"
    assert warnings_shown(far.tl) == [], f"{text}: false warnings {warnings_shown(far.tl)}"
    c = clear_delay(far.tl, WINDOW[1])
    limit = CLEAR_S.get(kind, CLEAR_DEFAULT_S)
    assert c is not None and c <= limit, f"{text}: fault display off {c} s after the fault cleared (limit {limit})"
    assert link_losses(far) == [], f"{text}: the device took a video fault for a dead line"
    lead = run_case("lead", _fault(text))
    assert link_losses(lead) == [], f"{text} (warning scenario): the device took it for a dead line"
    ref = reference("lead").tl
    d2 = fault_delay(lead.tl, WINDOW[0])
    assert d2 is not None and d2 <= DEADLINE_S, f"{text} (warning scenario): fault shown after {d2} s"
    assert false_collisions(lead.tl, ref) == [], f"{text}: false collision warnings"
    back = WINDOW[1] + limit + 1 / 30  # the warning is back as in the fault-free run once the display is off
    assert shown_at(lead.tl, back).level == shown_at(ref, back).level == "COLLISION", f"{text}: no warning after"
    return far, d, c


def test_camera_dropout_trips_the_watchdog_in_time_and_recovers() -> None:
    far, d, c = _check_video_like("dropout")
    assert far.injector.counts["frames_dropped"] == 12
    assert any(e.kind == "fault" and e.data["code"] == "NO_CAMERA_FRAMES" for e in far.events)


def test_frozen_frames_raise_frozen_frames() -> None:
    far, _, _ = _check_video_like("frozen")
    assert far.injector.counts["frames_frozen"] == 12
    assert any(e.kind == "fault" and e.data["code"] == "FROZEN_FRAMES" for e in far.events)


def test_black_frames_raise_camera_blocked() -> None:
    far, _, _ = _check_video_like("black")
    assert any(e.kind == "fault" and e.data["code"] == "CAMERA_BLOCKED" for e in far.events)


def test_malformed_lines_abort_frames_and_raise_video_error() -> None:
    far, _, _ = _check_video_like("malformed_lines", ":0.01")
    assert far.injector.counts["frames_malformed"] == 12
    assert any(e.kind == "fault" and e.data["code"] == "VIDEO_ERROR" for e in far.events)
    assert sum(1 for a in far.acks if a["status"] & A.F_NO_RECORDS) == 12


@pytest.mark.parametrize("rate", [1.0, 0.3])
def test_corrupted_link_frames_are_rejected_and_raise_link_error(rate: float) -> None:
    far, _, _ = _check_video_like("link_corrupt", f":{rate}")
    assert far.injector.counts["link_frames_corrupted"] > 0
    assert any(e.kind == "fault" and e.data["code"] == "LINK_ERROR" for e in far.events)
    assert max(a["rx_errors"] for a in far.acks) > 0


# issue 8: every alarm-state change reaches the HMI; taken here as within the 200 ms deadline of a fault (a change
# lost in all ALERT_COPIES copies comes with the next repeat or heartbeat, ALERT_REPEAT_MS later)
BER_WITHIN_S = DEADLINE_S
BER_SEEDS = range(32)  # every seed from 0, none picked: as many as the file's time budget takes (~0.4 s a run)


@pytest.mark.parametrize("base", ["clean", "dropout"])
def test_serial_bit_errors_every_alarm_state_change_still_arrives(base: str) -> None:
    """1e-3 bit errors over the whole run, seeds BER_SEEDS: every level change of the fault-free run (with the
    dropout: also the fault, the alert's end and its return) is shown within BER_WITHIN_S; no false collision, no
    link loss (bytes keep arriving: docs/hmi-protocol.md "Link loss"). A 25-byte frame is lost with p ~ 0.18 at
    1e-3; a change goes out in ALERT_COPIES copies (p ~ 1e-3 that all are lost, then the next ALERT_REPEAT_MS
    repeat or a heartbeat's status bits bring it: docs/hmi-protocol.md "Heartbeat state"). The by-hand run over
    100 seeds is in docs/cosim.md "Faults"."""
    assert ALERT_COPIES == 4 and ALERT_REPEAT_MS <= BER_WITHIN_S * 1000 / 2
    ber = F.parse_fault("serial_bit_errors@0-3:1e-3")
    faults = () if base == "clean" else _fault(f"dropout@{WINDOW[0]}-{WINDOW[1]}")
    ref = reference("lead") if not faults else run_case("lead", faults)
    crc, worst, changes = 0, 0.0, 0
    for seed in BER_SEEDS:
        run = run_case("lead", (*faults, ber), seed=seed)
        assert run.rx_errors() > 0, f"seed {seed}: 1e-3 bit errors must corrupt some frames"
        delays = change_delays(run.tl, ref.tl, within_s=BER_WITHIN_S)
        assert None not in delays, f"seed {seed}: changes {[(s.t, s.level, s.fault) for s in ref.tl]}: " \
                                   f"shown {delays}"
        on = [s.t for s in run.tl if s.fault]
        assert not faults or (on and on[0] - WINDOW[0] <= DEADLINE_S and clear_delay(run.tl, WINDOW[1]) <= 0.1), \
            f"seed {seed}: the dropout's fault display {on[:1]}"
        assert false_collisions(run.tl, ref.tl) == [], f"seed {seed}"
        assert link_losses(run) == [], f"seed {seed}: a noisy line taken for a dead one"
        crc += run.relay.dev.counters["rx_bad_crc"]
        worst = max(worst, *(d for d in delays if d is not None))
        changes += len(delays)
        if not faults:
            far = run_case("far", (ber,), seed=seed + 1)
            assert warnings_shown(far.tl) == [] and far.rx_errors() > 0 and link_losses(far) == [], f"seed {seed}"
    assert crc > len(BER_SEEDS)  # the errors were there: frames rejected by their CRC
    print(f"{base}: {len(BER_SEEDS)} seeds, {changes} changes all shown, worst {worst * 1000:.1f} ms late, "
          f"{crc} frames rejected by the CRC")


def test_serial_dropped_bytes_are_rejected_and_the_alarm_still_arrives() -> None:
    ref = reference("lead")
    run = run_case("lead", _fault(f"serial_drop@{WINDOW[0]}-{WINDOW[1]}:0.05"), seed=7)
    assert run.injector.counts["serial_bytes_dropped"] > 0 and run.rx_errors() > 0
    assert false_collisions(run.tl, ref.tl) == []
    assert shown_at(run.tl, WINDOW[1] + 0.25).level == shown_at(ref.tl, WINDOW[1] + 0.25).level


def test_hmi_disconnect_shows_link_loss_and_the_state_returns_on_reconnect() -> None:
    for variant in ("far", "lead"):
        run = run_case(variant, _fault(f"hmi_disconnect@{WINDOW[0]}-{WINDOW[1]}"))
        lost = link_losses(run)
        # the device alone sees a dead line: HMI_LINE_SILENCE_MS without a byte, within the deadline of the
        # disconnect (the last byte came at most at the disconnect)
        assert len(lost) == 1 and lost[0].data["cause"] == "line_silence", lost
        assert WINDOW[0] + LINE_SILENCE_MS / 1000 - 0.1 <= lost[0].t <= WINDOW[0] + DEADLINE_S, lost[0]
        back = next(e.t for e in run.events if e.kind == "link" and e.data["state"] == "restored")
        assert WINDOW[1] <= back <= WINDOW[1] + 0.1
        ref = reference(variant).tl
        later = WINDOW[1] + 0.25  # the DSP repeats its alert every ALERT_REPEAT_MS
        assert shown_at(run.tl, later) == replace(shown_at(ref, later), t=shown_at(run.tl, later).t)
        assert false_collisions(run.tl, ref) == [] and run.relay.dropped_disconnected > 0


def test_firmware_reset_mid_scenario_is_seen_and_the_chain_recovers() -> None:
    for variant in ("far", "lead"):
        run = run_case(variant, _fault("dsp_reset@1.2"))
        assert run.resets == [pytest.approx(1.2, abs=0.034)]
        restart = next(e.t for e in run.events if e.kind == "peer_restart")
        assert 1.2 <= restart <= 1.2 + DEADLINE_S
        assert any(e.kind == "config" and e.t >= 1.2 for e in run.events)  # the new boot's CONFIG
        assert not any(e.kind == "link" and e.data["state"] == "lost" for e in run.events)
        assert false_collisions(run.tl, reference(variant).tl) == []
        if variant == "far":
            assert warnings_shown(run.tl) == []


# ------------------------------------------------------------------------------------------ the pieces

def test_fault_specs_parse_and_bad_ones_say_why() -> None:
    assert F.parse_fault("dropout@2.0-2.5") == F.Fault("dropout", 2.0, 2.5)
    assert F.parse_fault("serial_bit_errors@0-3:1e-3").rate == 1e-3
    assert F.parse_fault("dsp_reset@1.2") == F.Fault("dsp_reset", 1.2, 1.2)
    assert F.faults_from_spec([{"kind": "black", "start_s": 1, "end_s": 2}, {"kind": "dsp_reset", "start_s": 3}]) \
        == (F.Fault("black", 1.0, 2.0), F.Fault("dsp_reset", 3.0, 3.0))
    for bad, why in [("dropout@2", "start-end"), ("smoke@1-2", "unknown fault kind"), ("black@2-1", "after"),
                     ("serial_drop@1-2", "needs a rate"), ("frozen@1-2:0.5", "takes no rate"),
                     ("link_corrupt@1-2:1.5", r"in \[0, 1\]"), ("dropout 1-2", "expected kind@start-end")]:
        with pytest.raises(F.FaultError, match=why):
            F.parse_fault(bad)
    with pytest.raises(F.FaultError, match=r"faults\[1\]"):
        F.faults_from_spec([{"kind": "black", "start_s": 1, "end_s": 2}, {"kind": "black", "start": 1}])


def test_injector_is_seeded_and_each_stage_has_its_own_stream() -> None:
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (48, 64, 3), dtype=np.uint8)
    data = bytes(rng.integers(1, 256, 3000, dtype=np.uint8))
    fs = (F.parse_fault("malformed_lines@0-1:0.1"), F.parse_fault("serial_bit_errors@0-1:1e-2"))
    a, b = F.FaultInjector(fs, 4), F.FaultInjector(fs, 4)
    va = a.video(0, 0.5, img)
    assert va is not None and va.line_lengths == b.video(0, 0.5, img).line_lengths  # type: ignore[union-attr]
    assert F.aborted(va) and F.rtl_job_lines(va) == va.line_lengths
    sa = a.serial(0.5, data)
    assert sa == b.serial(0.5, data) != data
    assert F.FaultInjector(fs, 4).serial(0.5, data) == sa  # no video call before: the same serial stream
    assert F.FaultInjector(fs, 5).serial(0.5, data) != sa  # another seed, other errors
    assert a.serial(1.0, data) == data  # the fault has cleared (end exclusive)
    assert not F.aborted(F.VideoFrame(img)) and F.rtl_job_lines(F.VideoFrame(img)) is None
    with pytest.raises(F.FaultError, match="48 line packets"):
        F.rtl_job_lines(F.VideoFrame(img, (64,) * 47))


def test_the_rtl_aborts_a_frame_with_malformed_lines_and_keeps_its_state(tmp_path: Any) -> None:
    """sim/rtl/harness.cpp sends the injector's line packets: the RTL flags the frame (ERRORS), sends no records
    and leaves its state as golden's rule says (an aborted frame changes nothing); the same frame well formed
    gives records."""
    from golden.locate.config import LocatorConfig
    from sim.rtl.engine import Job, read_stats, run_jobs

    img = np.random.default_rng(8).integers(0, 256, (48, 64, 3), dtype=np.uint8)
    (tmp_path / "in.rgb").write_bytes(img.tobytes())
    vf = F.FaultInjector(_fault("malformed_lines@0-1"), 2).video(0, 0.0, img)
    assert vf is not None and sum(n != 64 for n in vf.line_lengths or ()) == 1  # rate 0: one line a frame
    st = LocatorState(7, 12)
    words = LocatorConfig().to_words()
    run_jobs([Job(tmp_path / "in.rgb", tmp_path / "good", 64, 48, words, st),
              Job(tmp_path / "in.rgb", tmp_path / "bad", 64, 48, words, st, F.rtl_job_lines(vf))])
    good, bad = read_stats(tmp_path / "good"), read_stats(tmp_path / "bad")
    assert good["err_frames"] == 0 and (tmp_path / "good" / "records.bin").stat().st_size > 0
    assert good["frame_count"] == 8
    assert bad["err_frames"] == 1 and bad["err_flags"] & 0b11  # a line too long or too short
    assert (tmp_path / "bad" / "records.bin").read_bytes() == b""
    assert (bad["frame_count"], bad["prev_mean"]) == (7, 12) and bad["latency"] == 0


def test_the_chain_itself_with_a_dropout() -> None:
    """sim/cosim/chain.run_chain (golden FPGA side, host DSP, the relay on a pty): the same requirements."""
    from sim.cosim.chain import ChainOptions, run_chain

    spec = P.short_spec(**VARIANTS["far"])
    res = run_chain(spec, ChainOptions(fpga="golden", dsp="host", faults=_fault("dropout@1.0-1.4"),
                                       progress=False))
    tl = timeline(res.device_events)
    d = fault_delay(tl, WINDOW[0])
    assert d is not None and d <= DEADLINE_S
    assert warnings_shown(tl) == []
    c = clear_delay(tl, WINDOW[1])
    assert c is not None and c <= CLEAR_DEFAULT_S

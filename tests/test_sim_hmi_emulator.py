"""The HMI device emulator: what it shows and sounds for the DSP's frames, link loss, noise, the WAV and plot
it writes, over a fake clock and over real ptys, sockets and the command line."""

from __future__ import annotations

import argparse
import json
import os
import select
import socket
import stat
import subprocess
import sys
import threading
import time
import tty
import wave
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from golden.formats import TABLE
from golden.hmi.alarms import ALARMS, FLASH_PATTERNS, TONE_PATTERNS, Flash, Profile, Tone, VoicePrompt, WarningLevel
from golden.hmi.protocol import (
    ALERT_COPIES,
    HEARTBEAT_PERIOD_MS,
    LINE_SILENCE_MS,
    LINK_TIMEOUT_MS,
    Ack,
    AckResult,
    AlertState,
    Config,
    Fault,
    FaultCode,
    Frame,
    Heartbeat,
    Message,
    MsgType,
    encode,
)
from golden.hmi.stream import FrameDecoder
from golden.hmi.transport import HmiLink, SendOutcome
from platefcw import cmd_hmi
from sim.hmi.emulator import HmiDevice
from sim.hmi.timeline import VoiceSynth, choose_voice_backend, sampled_tracks

# ------------------------------------------------------------------------------------ fake-clock driver


class Script:
    """Drives an HmiDevice with a fake clock: heartbeats every 0.1 s while `beating`, ticks every 5 ms."""

    def __init__(self, dev: HmiDevice) -> None:
        self.dev = dev
        self.now = 100.0
        self.seq = 0
        self.replies = FrameDecoder()
        self.acks: list[Ack] = []
        self.device_heartbeats: list[Heartbeat] = []
        self.beating = True
        self._next_hb = self.now
        dev.start(self.now)

    @property
    def t(self) -> float:
        return self.now - 100.0

    def _take(self, out: bytes) -> None:
        for r in self.replies.feed(out):
            assert isinstance(r, Frame), r
            if isinstance(r.msg, Ack):
                self.acks.append(r.msg)
            elif isinstance(r.msg, Heartbeat):
                self.device_heartbeats.append(r.msg)

    def send(self, msg: Message) -> int:
        seq, self.seq = self.seq, (self.seq + 1) & 0xFF
        self.raw(encode(msg, seq))
        return seq

    def raw(self, data: bytes) -> None:
        self._take(self.dev.receive(data, self.now))

    def run_until(self, t: float) -> None:
        while self.t < t - 1e-9:
            self.now = min(self.now + 0.005, 100.0 + t)
            if self.beating and self.now >= self._next_hb:
                self.send(Heartbeat(int(self.t * 1000), 1))
                self._next_hb += 0.1
            self._take(self.dev.tick(self.now))

    def events(self, kind: str) -> list[dict[str, Any]]:
        return [{"t": e.t, **e.data} for e in self.dev.events if e.kind == kind]


def displays(s: Script) -> list[tuple[str, str, str, bool]]:
    return [(d["level"], d["flash"], d["tone"], d["fault_display"]) for d in s.events("display")]


@pytest.mark.parametrize("profile", list(Profile))
def test_alerts_produce_the_displays_and_prompts_of_the_profile(profile: Profile) -> None:
    s = Script(HmiDevice(profile))
    s.run_until(0.5)
    seqs = [s.send(AlertState.from_si(WarningLevel.PRELIMINARY, profile, ttc_s=3.0, range_m=50.0))]
    s.run_until(1.0)
    seqs.append(s.send(AlertState.from_si(WarningLevel.COLLISION, profile, ttc_s=1.9, range_m=30.0)))
    s.run_until(1.5)
    seqs.append(s.send(AlertState.from_si(WarningLevel.NONE, profile)))
    s.run_until(2.0)

    def shown(level: WarningLevel) -> tuple[str, str, str, bool]:
        a = ALARMS[profile, level]
        return (level.name, a.flash.name, a.tone.name, False)

    assert displays(s) == [shown(WarningLevel.NONE), shown(WarningLevel.PRELIMINARY),
                           shown(WarningLevel.COLLISION), shown(WarningLevel.NONE)]
    times = [d["t"] for d in s.events("display")][1:]
    assert times == pytest.approx([0.5, 1.0, 1.5])
    expected_voice = [VoicePrompt.SYSTEM_READY] + [ALARMS[profile, lv].voice for lv in
                                                   (WarningLevel.PRELIMINARY, WarningLevel.COLLISION)]
    assert [v["prompt"] for v in s.events("voice")] == [p.name for p in expected_voice if p != VoicePrompt.NONE]
    ok = [(a.acked_seq, a.acked_type) for a in s.acks if a.result == AckResult.OK]
    assert ok == [(q, MsgType.ALERT_STATE) for q in seqs]  # every alert ACKed, nothing else
    assert len(s.device_heartbeats) == pytest.approx(20, abs=1)  # the device beats every 100 ms too


def test_a_silent_line_gives_the_fault_display_after_the_line_silence_and_resuming_clears_it() -> None:
    """No byte at all (a disconnect): link lost HMI_LINE_SILENCE_MS after the last byte, well before the valid-frame
    timeout, and inside issue 8's 200 ms."""
    assert LINE_SILENCE_MS == TABLE.const("HMI_LINE_SILENCE_MS") and HEARTBEAT_PERIOD_MS < LINE_SILENCE_MS < 200
    s = Script(HmiDevice(Profile.PAPER, link_timeout_s=0.3))
    s.run_until(0.5)
    s.send(AlertState.from_si(WarningLevel.COLLISION, Profile.PAPER, ttc_s=1.5))
    s.run_until(1.0)
    s.beating = False
    last_rx = s.dev.last_rx
    assert last_rx is not None and s.dev.last_byte == last_rx
    s.run_until(2.0)
    lost = [e for e in s.events("link") if e["state"] == "lost"]
    assert len(lost) == 1 and lost[0]["cause"] == "line_silence"
    silence = LINE_SILENCE_MS / 1000
    assert silence <= lost[0]["t"] - (last_rx - 100.0) <= silence + 0.006  # one tick of the fake clock
    assert displays(s)[-1] == ("NONE", Flash.FAULT_STEADY.name, "OFF", True)  # the alert is gone, fault shown
    assert s.events("voice")[-1]["prompt"] == "SYSTEM_FAULT"
    assert s.device_heartbeats[-1].status & 0x01 and s.device_heartbeats[-1].status & 0x04
    s.beating = True
    s._next_hb = s.now
    s.run_until(2.5)
    assert [e["state"] for e in s.events("link")] == ["up", "lost", "restored"]
    assert displays(s)[-1] == ("NONE", "OFF", "OFF", False)
    assert s.events("voice")[-1]["prompt"] == "SYSTEM_READY"


def test_bytes_that_never_form_a_valid_frame_give_link_loss_after_the_link_timeout_not_the_silence() -> None:
    """Line noise (bytes keep arriving, every frame rejected, as under heavy bit errors): the line is not silent,
    so the device waits LINK_TIMEOUT_MS after the last valid frame."""
    s = Script(HmiDevice(Profile.PAPER))
    s.run_until(0.5)
    s.beating = False
    last_rx = s.dev.last_rx
    assert last_rx is not None
    bad = bytearray(encode(Heartbeat(600, 1), 77))
    bad[-2] ^= 0x01  # a CRC byte: BAD_CRC
    assert bad[-3] != 0x7D
    while s.t < 0.5 + LINK_TIMEOUT_MS / 1000 + 0.2:
        s.raw(bytes(bad))
        s.run_until(s.t + 0.04)
    lost = [e for e in s.events("link") if e["state"] == "lost"]
    assert len(lost) == 1 and lost[0]["cause"] == "no_valid_frame"
    assert LINK_TIMEOUT_MS / 1000 <= lost[0]["t"] - (last_rx - 100.0) <= LINK_TIMEOUT_MS / 1000 + 0.006
    assert s.dev.counters["rx_bad_crc"] > 10 and displays(s)[-1][3] is True


def test_the_streams_back_to_back_copies_act_once_and_each_is_acked() -> None:
    """The DSP stream sends CONFIG, FAULT and an ALERT_STATE change ALERT_COPIES times with one seq: the device
    acts on the first copy that arrives (a lost first copy: the second), ACKs every copy and shows, plays or
    logs nothing twice."""
    for lost_first in (False, True):
        s = Script(HmiDevice(Profile.PAPER))
        s.run_until(0.2)
        frames = [encode(Config(Profile.FMVSS127), 50), encode(Fault(FaultCode.CAMERA_BLOCKED, True, 0), 51),
                  encode(Fault(FaultCode.CAMERA_BLOCKED, False, 0), 52),
                  encode(AlertState.from_si(WarningLevel.COLLISION, Profile.FMVSS127, ttc_s=1.2), 53)]
        for f in frames:
            for k in range(ALERT_COPIES):
                s.raw(f[:len(f) // 2] if lost_first and k == 0 else f)  # a cut first copy: rejected
            s.run_until(s.t + 0.02)
        copies = ALERT_COPIES - lost_first
        assert [(a.acked_seq, a.result) for a in s.acks if a.result == AckResult.OK] == \
            [(q, AckResult.OK) for q in (50, 51, 52, 53) for _ in range(copies)]
        assert len(s.events("duplicate")) == 4 * (copies - 1)
        assert len(s.events("config")) == 1 and len(s.events("alert")) == 1
        assert [(e["code"], e["active"]) for e in s.events("fault")] == [("CAMERA_BLOCKED", True),
                                                                         ("CAMERA_BLOCKED", False)]
        voices = [v["prompt"] for v in s.events("voice")]
        assert voices == ["SYSTEM_READY", "SYSTEM_FAULT", "SYSTEM_READY"]  # fmvss127 COLLISION: tone, no voice
        assert [d[:3] for d in displays(s)][-1] == ("COLLISION", "RED_STEADY", "FCW_PULSED")


def test_a_device_that_never_hears_the_dsp_shows_the_fault_after_the_startup_timeout() -> None:
    s = Script(HmiDevice(Profile.FMVSS127, startup_timeout_s=2.0))
    s.beating = False
    s.run_until(3.0)
    assert [e["t"] for e in s.events("link")] == pytest.approx([2.0], abs=0.006)
    assert displays(s)[-1][3] is True


def test_a_retransmission_is_acked_again_but_not_acted_on_twice() -> None:
    s = Script(HmiDevice(Profile.PAPER))
    s.run_until(0.2)
    frame = encode(AlertState.from_si(WarningLevel.COLLISION, Profile.PAPER), 200)
    s.raw(frame)
    s.run_until(0.25)
    s.raw(frame)  # our ACK was lost, the DSP sends the same bytes again
    assert [(a.acked_seq, a.result) for a in s.acks] == [(200, AckResult.OK)] * 2
    assert [v["prompt"] for v in s.events("voice")].count("BRAKE") == 1
    assert len(s.events("duplicate")) == 1


def test_rejected_frames_are_answered_with_the_right_nak() -> None:
    s = Script(HmiDevice(Profile.PAPER))
    s.run_until(0.2)
    good = bytearray(encode(Config(Profile.FMVSS127), 33))
    good[-2] ^= 0x01  # a CRC byte (0x00 or 0x7D never flips into a CRC byte here: check it is not stuffed)
    assert good[-3] != 0x7D
    s.raw(bytes(good))
    s.raw(encode(Heartbeat(0), 34)[:-3] + b"\x55\x00")  # a heartbeat with a bad CRC: not answered
    assert [(a.acked_seq, a.acked_type, a.result) for a in s.acks] == [(33, MsgType.CONFIG, AckResult.BAD_CRC)]
    assert s.dev.profile == Profile.PAPER  # the corrupted config was not applied
    assert s.dev.counters["rx_bad_crc"] == 2


def test_noise_on_the_line_is_counted_and_does_not_lose_the_next_alert() -> None:
    rng = np.random.default_rng(5)
    s = Script(HmiDevice(Profile.FMVSS127))
    s.run_until(0.3)
    noise = rng.integers(0, 256, 400, dtype=np.uint8).tobytes()
    s.raw(noise)
    seq = s.send(AlertState.from_si(WarningLevel.COLLISION, Profile.FMVSS127, ttc_s=1.4))
    s.run_until(0.6)
    assert sum(v for k, v in s.dev.counters.items() if k.startswith("rx_")) >= noise.count(0) - 1
    assert displays(s)[-1][:3] == ("COLLISION", "RED_STEADY", "FCW_PULSED")
    assert (seq, AckResult.OK) in [(a.acked_seq, a.result) for a in s.acks]


def test_an_alert_that_stops_being_refreshed_goes_stale() -> None:
    s = Script(HmiDevice(Profile.PAPER, alert_hold_s=1.0))
    s.run_until(0.2)
    s.send(AlertState.from_si(WarningLevel.PRELIMINARY, Profile.PAPER))
    s.run_until(2.0)  # heartbeats continue, no ALERT_STATE repeats
    assert [e["t"] for e in s.events("alert_stale")] == pytest.approx([1.2], abs=0.006)
    assert displays(s)[-1] == ("NONE", "OFF", "OFF", False)


def test_silent_alerts_show_but_do_not_sound_and_repeat_prompt_replays_on_its_rising_edge() -> None:
    s = Script(HmiDevice(Profile.FMVSS127))
    s.run_until(0.2)
    s.send(AlertState.from_si(WarningLevel.COLLISION, Profile.FMVSS127, silent=True))
    s.run_until(0.3)
    assert displays(s)[-1][:3] == ("COLLISION", "RED_STEADY", "OFF")
    p = Profile.PAPER
    s.send(AlertState.from_si(WarningLevel.PRELIMINARY, p))
    for repeat in (True, True, False, True):
        s.run_until(s.t + 0.1)
        s.send(AlertState.from_si(WarningLevel.PRELIMINARY, p, repeat_prompt=repeat))
    assert [v["prompt"] for v in s.events("voice")] == ["SYSTEM_READY"] + ["KEEP_DISTANCE"] * 3


def test_dsp_faults_show_the_fault_display_and_config_sets_profile_and_voice() -> None:
    s = Script(HmiDevice(Profile.PAPER))
    s.run_until(0.2)
    s.send(Fault(FaultCode.FROZEN_FRAMES, True, 500))
    s.run_until(0.3)
    assert displays(s)[-1] == ("NONE", "FAULT_STEADY", "OFF", True)
    s.send(AlertState.from_si(WarningLevel.COLLISION, Profile.PAPER))  # an alert still has the visual
    s.run_until(0.4)
    assert displays(s)[-1] == ("COLLISION", "RED_FLASH", "OFF", True)
    s.send(AlertState.from_si(WarningLevel.NONE, Profile.PAPER))
    s.send(Fault(FaultCode.FROZEN_FRAMES, False))
    s.run_until(0.5)
    assert displays(s)[-1] == ("NONE", "OFF", "OFF", False)
    assert [v["prompt"] for v in s.events("voice")] == ["SYSTEM_READY", "SYSTEM_FAULT", "BRAKE", "SYSTEM_READY"]
    s.send(Config(Profile.FMVSS127, volume_pct=40, brightness_pct=30, voice_enabled=False))
    s.send(AlertState.from_si(WarningLevel.PRELIMINARY, Profile.FMVSS127))
    s.run_until(0.6)
    last = s.events("display")[-1]
    assert (last["profile"], last["volume_pct"], last["brightness_pct"]) == ("fmvss127", 40, 30)
    assert len(s.events("voice")) == 4 and s.dev.counters["voice_muted"] == 1


# -------------------------------------------------------------------------------------- WAV and plot

def dominant_freq(x: np.ndarray, rate: int) -> float:
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    return float(np.argmax(spectrum)) * rate / x.size


def pulse_train(x: np.ndarray, rate: int) -> tuple[float, float, float]:
    """(pulses per second, duty, dominant frequency) of a gated tone, measured from its samples."""
    k = rate // 1000  # 1 ms envelope window: two periods of an 800 Hz tone
    env = np.convolve(np.abs(x), np.ones(k) / k, mode="same")
    on = env > 0.5 * env.max()
    rises = np.flatnonzero(~on[:-1] & on[1:]) + 1
    assert rises.size >= 3, "too few pulses to measure"
    span = slice(rises[0], rises[-1])
    periods = np.diff(rises) / rate
    return 1.0 / float(np.median(periods)), float(on[span].mean()), dominant_freq(x[span], rate)


def read_wav(path: str | Path) -> tuple[np.ndarray, int]:
    with wave.open(str(path), "rb") as w:
        assert (w.getnchannels(), w.getsampwidth()) == (1, 2)
        return np.frombuffer(w.readframes(w.getnframes()), dtype="<i2").astype(np.float64) / 32768, w.getframerate()


def collision_script(profile: Profile) -> Script:
    s = Script(HmiDevice(profile))
    s.run_until(0.5)
    s.send(AlertState.from_si(WarningLevel.PRELIMINARY, profile))
    s.run_until(1.0)
    s.send(AlertState.from_si(WarningLevel.COLLISION, profile))
    for _ in range(10):  # the DSP's repeats keep it alive
        s.run_until(s.t + 0.2)
        s.send(AlertState.from_si(WarningLevel.COLLISION, profile))
    s.send(AlertState.from_si(WarningLevel.NONE, profile))
    s.run_until(3.5)
    s.dev.finish(s.now)
    return s


def test_fmvss127_tone_in_the_wav_meets_the_rule_measured_from_the_samples(tmp_path: Path) -> None:
    s = collision_script(Profile.FMVSS127)
    out = s.dev.write_outputs(tmp_path, voice="tones")
    assert out["voice_backend"] == "tones"
    x, rate = read_wav(out["wav"])
    assert x.size / rate == pytest.approx(3.5, abs=0.01)
    t_on, t_off = [d["t"] for d in s.events("display") if d["level"] == "COLLISION"][0], 3.0
    pulses, duty, freq = pulse_train(x[int(t_on * rate) + 1:int(t_off * rate)], rate)
    assert 6.0 <= pulses <= 12.0 and 0.25 <= duty <= 0.95 and freq >= 800.0  # FMVSS 127 as worded in 2024
    p = TONE_PATTERNS[Tone.FCW_PULSED]
    assert (pulses, duty, freq) == pytest.approx((p.rate_hz, p.duty, p.freq_hz), rel=0.02)
    assert np.abs(x[int(3.05 * rate):]).max() < 0.01  # and silence after the alert ends (no prompt then)


def test_tone_fallback_speaks_prompts_as_beeps_below_the_fcw_tone(tmp_path: Path) -> None:
    s = collision_script(Profile.PAPER)  # paper: voice prompts, no tone
    out = s.dev.write_outputs(tmp_path, voice="tones")
    x, rate = read_wav(out["wav"])
    starts = {v["prompt"]: v["t"] for v in s.events("voice")}
    seg = x[int(starts["KEEP_DISTANCE"] * rate):int((starts["KEEP_DISTANCE"] + 0.25) * rate)]
    assert 300.0 < dominant_freq(seg, rate) < 800.0
    brake = x[int(starts["BRAKE"] * rate):int((starts["BRAKE"] + 0.5) * rate)]
    assert np.abs(brake).max() > 0.1  # the collision prompt is heard
    log = [json.loads(line) for line in Path(out["log"]).read_text().splitlines()]
    assert log[0]["event"] == "start" and log[-1]["event"] == "end"
    assert [e["prompt"] for e in log if e["event"] == "voice"] == ["SYSTEM_READY", "KEEP_DISTANCE", "BRAKE"]


def test_paper_flashing_tracks_follow_the_pattern_and_the_plot_is_written(tmp_path: Path) -> None:
    s = collision_script(Profile.PAPER)
    tr = sampled_tracks(s.dev.events, 3.5, 0.001)
    m = (tr["t"] >= 1.0) & (tr["t"] < 3.0)
    lit = tr["flash"][m]
    p = FLASH_PATTERNS[Flash.RED_FLASH]
    assert lit.mean() == pytest.approx(p.duty, abs=0.01)
    assert np.count_nonzero(~lit[:-1] & lit[1:]) + 1 == pytest.approx(2.0 * p.rate_hz, abs=1)
    assert not tr["tone"].any() and set(np.unique(tr["level"])) == {0, 1, 2}
    out = s.dev.write_outputs(tmp_path, voice="tones")
    png = Path(out["plot"]).read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000


FAKE_ESPEAK = """#!{python}
import math, struct, sys, wave
args = sys.argv[1:]
with open({log!r}, "a") as f:
    f.write(" ".join(args) + "\\n")
path = args[args.index("-w") + 1]
rate = 22050
samples = [0] * int(0.2 * rate) + [int(12000 * math.sin(2 * math.pi * 300 * i / rate)) for i in range(int(0.5 * rate))]
samples += [0] * int(0.2 * rate)
with wave.open(path, "wb") as w:
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(rate)
    w.writeframes(struct.pack("<%dh" % len(samples), *samples))
"""


@pytest.fixture
def fake_espeak(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An espeak-ng on PATH (ahead of any real one) that logs its arguments and writes 0.5 s of 300 Hz padded
    with 0.2 s of silence at 22050 Hz."""
    bindir, log = tmp_path / "bin", tmp_path / "espeak.log"
    bindir.mkdir()
    exe = bindir / "espeak-ng"
    exe.write_text(FAKE_ESPEAK.format(python=sys.executable, log=str(log)))
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setenv("PATH", f"{bindir}{os.pathsep}{os.environ.get('PATH', '')}")
    return log


def test_espeak_prompts_are_used_when_present_trimmed_and_resampled(fake_espeak: Path) -> None:
    assert choose_voice_backend("auto") == "espeak-ng"
    synth = VoiceSynth(choose_voice_backend("auto"))
    clip = synth.clip(VoicePrompt.KEEP_DISTANCE)
    assert clip.size / synth.rate == pytest.approx(0.5, abs=0.01)
    assert synth.failures == []
    assert "keep distance" in fake_espeak.read_text()


def test_forcing_espeak_off_uses_the_tones_and_never_calls_it(fake_espeak: Path, tmp_path: Path) -> None:
    s = collision_script(Profile.PAPER)
    out = s.dev.write_outputs(tmp_path / "out", voice="tones")
    assert out["voice_backend"] == "tones"
    assert not fake_espeak.exists()
    assert VoiceSynth("tones").clip(VoicePrompt.BRAKE).size > 0


def test_without_espeak_auto_falls_back_and_espeak_required_is_an_error(tmp_path: Path,
                                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))  # nothing on PATH
    assert choose_voice_backend("auto") == "tones"
    with pytest.raises(ValueError, match="espeak-ng"):
        choose_voice_backend("espeak")
    with pytest.raises(ValueError):
        choose_voice_backend("festival")
    synth = VoiceSynth("espeak-ng")  # chosen earlier, gone now: still renders, records why
    assert synth.clip(VoicePrompt.BRAKE).size == VoiceSynth("tones").clip(VoicePrompt.BRAKE).size
    assert synth.failures


# --------------------------------------------------------------------------------------- real I/O

@contextmanager
def pty_line() -> Iterator[tuple[str, str, list[bytes]]]:
    """Two pty pairs joined master to master, like `socat pty pty`: returns both slave paths and a list to
    which the test appends noise for the first path's reader (injected between forwarded chunks)."""
    pairs = [os.openpty() for _ in range(2)]
    for _, s in pairs:
        tty.setraw(s)
    (ma, sa), (mb, sb) = pairs
    noise: list[bytes] = []
    stop = threading.Event()

    def bridge() -> None:
        while not stop.is_set():
            while noise:
                os.write(ma, noise.pop(0))
            r, _, _ = select.select([ma, mb], [], [], 0.005)
            for fd in r:
                try:
                    data = os.read(fd, 4096)
                except OSError:
                    continue
                os.write(mb if fd == ma else ma, data)

    th = threading.Thread(target=bridge, daemon=True)
    th.start()
    try:
        yield os.ttyname(sa), os.ttyname(sb), noise
    finally:
        stop.set()
        th.join(2)
        for fd in (ma, sa, mb, sb):
            os.close(fd)


def test_emulator_and_link_over_a_pty_pair(tmp_path: Path) -> None:
    with pty_line() as (dev_path, dsp_path, noise):
        # wall-clock threads on a loaded host: a line silence with more margin over the 100 ms heartbeat than the
        # scenario-time chain needs
        dev = HmiDevice(Profile.PAPER, link_timeout_s=0.3, line_silence_s=0.25)
        ready, stop = threading.Event(), threading.Event()
        th = threading.Thread(target=dev.serve, args=(dev_path,), kwargs={"stop": stop, "ready": ready})
        th.start()
        assert ready.wait(5)
        with HmiLink(dsp_path) as link:
            assert link.send_reliable(Config(Profile.FMVSS127), timeout=2).result.outcome == SendOutcome.ACKED
            time.sleep(0.2)
            link.set_alert(AlertState.from_si(WarningLevel.PRELIMINARY, Profile.FMVSS127, ttc_s=3.0))
            time.sleep(0.3)
            noise.append(bytes(range(256)) * 2)
            time.sleep(0.05)
            t = link.set_alert(AlertState.from_si(WarningLevel.COLLISION, Profile.FMVSS127, ttc_s=1.5))
            assert t is not None and t.wait(2).outcome == SendOutcome.ACKED
            time.sleep(0.3)
            link.set_alert(AlertState.from_si(WarningLevel.NONE, Profile.FMVSS127)).wait(2)
            time.sleep(0.2)
            assert link.peer_alive() and link.peer_heartbeat is not None
            link.heartbeats_enabled = False
            t_quiet = time.monotonic()
            time.sleep(0.6)
        stop.set()
        th.join(5)
    assert dev.t0 is not None
    levels: list[tuple[str, str, str]] = []
    for d in (e.data for e in dev.events if e.kind == "display"):
        if not levels or levels[-1] != (d["level"], d["flash"], d["tone"]):  # config changes show too
            levels.append((d["level"], d["flash"], d["tone"]))
    assert levels[1:4] == [("PRELIMINARY", "AMBER_STEADY", "OFF"), ("COLLISION", "RED_STEADY", "FCW_PULSED"),
                           ("NONE", "OFF", "OFF")]
    assert sum(v for k, v in dev.counters.items() if k.startswith("rx_")) >= 1  # the noise was seen
    lost = [e for e in dev.events if e.kind == "link" and e.data["state"] == "lost"]
    assert len(lost) == 1 and lost[0].data["cause"] == "line_silence"
    # the last heartbeat went out at most one period before t_quiet; the fault follows it by the line silence
    silence = dev.line_silence_s
    assert silence - 0.1 <= dev.t0 + lost[0].t - t_quiet <= silence + 0.1
    assert silence <= lost[0].data["silent_s"] <= silence + 0.05
    out = dev.write_outputs(tmp_path, voice="tones")
    assert Path(out["wav"]).stat().st_size > 44 and Path(out["plot"]).exists()


def test_emulator_over_a_socket_url_ends_when_the_far_end_closes() -> None:
    srv = socket.create_server(("127.0.0.1", 0))
    dev = HmiDevice(Profile.FMVSS127)
    result: dict[str, str] = {}
    th = threading.Thread(target=lambda: result.update(end=dev.serve(f"socket://127.0.0.1:{srv.getsockname()[1]}")))
    th.start()
    conn, _ = srv.accept()
    conn.settimeout(0.05)
    d, acks, seq = FrameDecoder(), [], 0
    deadline = time.monotonic() + 5
    while not acks and time.monotonic() < deadline:
        # pyserial flushes its input when it opens the port: repeat until the device answers, as the DSP would
        conn.sendall(encode(Heartbeat(seq), seq) + encode(AlertState.from_si(2, Profile.FMVSS127, ttc_s=1.0), seq + 1))
        seq += 2
        try:
            data = conn.recv(4096)
        except TimeoutError:
            continue
        acks = [r.msg for r in d.feed(data) if isinstance(r, Frame) and isinstance(r.msg, Ack)]
    conn.close()
    th.join(5)
    srv.close()
    assert acks and all(a.acked_type == MsgType.ALERT_STATE and a.result == AckResult.OK for a in acks)
    assert acks[0].acked_seq % 2 == 1  # only the alerts (odd seqs) are answered
    assert result["end"] == "eof"
    assert dev.level == WarningLevel.COLLISION and dev.events[-1].kind == "end"


CLI = ("import sys, argparse; from platefcw import cmd_hmi; p = argparse.ArgumentParser(); "
       "cmd_hmi.add_parser(p.add_subparsers()); a = p.parse_args(sys.argv[1:]); sys.exit(a.func(a))")


def test_cli_device_on_a_pty_made_by_another_process(tmp_path: Path) -> None:
    master, slave = os.openpty()
    tty.setraw(slave)
    out = tmp_path / "hmi"
    proc = subprocess.Popen([sys.executable, "-c", CLI, "hmi", "--port", os.ttyname(slave), "--out", str(out),
                             "--profile", "fmvss127", "--voice", "tones", "--duration", "20"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        d, got_ack, seq = FrameDecoder(), False, 0
        deadline = time.monotonic() + 15
        while not got_ack and time.monotonic() < deadline:  # until the device is up and answers
            os.write(master, encode(Heartbeat(seq), seq) + encode(AlertState.from_si(2, Profile.FMVSS127), seq + 1))
            seq += 2
            if select.select([master], [], [], 0.1)[0]:
                got_ack = any(isinstance(r, Frame) and isinstance(r.msg, Ack) for r in d.feed(os.read(master, 4096)))
        assert got_ack
        time.sleep(0.2)
    finally:
        os.close(master)  # the far end goes away: end of data
        os.close(slave)
    stdout, stderr = proc.communicate(timeout=30)
    assert proc.returncode == 0, stderr
    summary = json.loads(stdout)
    assert summary["end"] == "eof" and summary["voice_backend"] == "tones"
    log = [json.loads(line) for line in Path(summary["log"]).read_text().splitlines()]
    assert any(e["event"] == "display" and e["level"] == "COLLISION" and e["tone"] == "FCW_PULSED" for e in log)
    assert Path(summary["wav"]).exists() and Path(summary["plot"]).exists()


def test_cli_run_on_loop_url_and_bad_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = argparse.ArgumentParser()
    cmd_hmi.add_parser(p.add_subparsers())
    args = p.parse_args(["hmi", "--port", "loop://", "--duration", "0.4", "--voice", "tones", "--out", str(tmp_path)])
    assert args.func(args) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["end"] == "duration" and (tmp_path / "hmi_log.jsonl").exists()
    for bad in (["--duration", "-1"], ["--profile", "loud"], ["--baud", "0"]):
        with pytest.raises(SystemExit):
            p.parse_args(["hmi", "--port", "loop://", *bad])
    args = p.parse_args(["hmi", "--port", "/nonexistent/tty", "--voice", "tones", "--out", str(tmp_path)])
    with pytest.raises(OSError):  # platefcw.cli prints it as one line, exit 2
        args.func(args)


def test_following_the_dsp_heartbeat_state_repairs_lost_frames_and_sees_a_restart() -> None:
    """follow_dsp_status (docs/hmi-protocol.md "Heartbeat state"): a heartbeat without ALERT_ACTIVE ends the alert
    whose NONE was lost, FAULT_ACTIVE without a FAULT frame raises the fault display, its absence clears the
    faults; an uptime going back is a DSP restart. Without the option the heartbeat's status changes nothing."""
    ok, alert, fault = 0x01, 0x01 | 0x08, 0x04
    script = [(0.05, Heartbeat(0, ok)), (0.1, AlertState.from_si(WarningLevel.COLLISION, Profile.PAPER, ttc_s=1.0)),
              (0.2, Heartbeat(100, alert)), (0.3, Heartbeat(200, ok)), (0.4, Heartbeat(300, fault)),
              (0.45, Fault(FaultCode.LINK_ERROR, True, 0)), (0.5, Heartbeat(400, fault)), (0.6, Heartbeat(500, ok)),
              (0.7, Heartbeat(0, ok))]
    seen = {}
    for follow in (True, False):
        dev = HmiDevice(Profile.PAPER, follow_dsp_status=follow)
        dev.start(0.0)
        states = []
        for seq, (t, msg) in enumerate(script):
            dev.receive(encode(msg, seq), t)
            states.append((dev.level.name, dev.fault_display))
        seen[follow] = (states, [e.kind for e in dev.events])
    states, kinds = seen[True]
    assert states == [("NONE", False), ("COLLISION", False), ("COLLISION", False), ("NONE", False), ("NONE", True),
                      ("NONE", True), ("NONE", True), ("NONE", False), ("NONE", False)]
    assert kinds.count("peer_restart") == 1 and "alert_cleared" in kinds
    states, kinds = seen[False]
    assert states[3] == ("COLLISION", False) and states[4] == ("COLLISION", False)  # the status is not followed
    assert states[5] == ("COLLISION", True) and kinds.count("peer_restart") == 1

"""The target build on QEMU's netduinoplus2 (STM32F405, Cortex-M4F): it boots, passes its self-test, announces
itself, takes a link stream on USART1 and sends on USART2 the HMI bytes its golden twin (golden/fixed/app_q.py)
sends for the same stream, byte for byte; its replies match the twin's but for the cycle counts; the watchdog
raises and clears its fault in real time. Skipped where arm-none-eabi-gcc or qemu-system-arm is missing.

The emulated UART takes 15-30 kB/s, so the streams here are small: few records, small ROIs.

The whole pipeline on the target: a build configured at boot from a generated preset (sim/fw/pipeline.py
build_preset_target: the short scenario's camera, plate and golden's parameters) takes the first 24 frames of
the short scenario (its preliminary and collision onsets), with only the ROIs whose corners the twin finds (the
same candidates reach pose, fewer bytes), and sends the twin's HMI bytes; the warning onsets are in them."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from golden.fixed import app_q as A
from golden.fixed import link_q as L
from golden.hmi import protocol
from golden.hmi.stream import FrameDecoder
from sim.fw import linkgen, pipeline, qemu

assert not qemu.tools_missing(), f"missing {qemu.tools_missing()}: run make setup (tools/bootstrap.sh installs them)"


def twin_run(chunks: list[bytes]) -> tuple[bytes, list[tuple[int, int, dict[str, int]] | None]]:
    a = A.App()
    A.init(a, 0)
    tx = bytearray(A.tx_drain(a))
    hmi = bytearray()
    for k, c in enumerate(chunks):
        pos = 0
        while pos < len(c):
            _, n = A.rx(a, c, 40 * k, pos)
            pos += n
        hmi += A.hmi_drain(a)
        tx += A.tx_drain(a)
    return bytes(hmi), L.split_replies(bytes(tx))


def first_diff(a: bytes, b: bytes) -> str:
    for i, (x, y) in enumerate(zip(a, b, strict=False)):
        if x != y:
            return f"first difference at byte {i}: QEMU {x:#04x}, twin {y:#04x} (lengths {len(a)}, {len(b)})"
    return f"equal up to {min(len(a), len(b))} bytes; lengths {len(a)} and {len(b)}"


def _no_cycles(r: tuple[int, int, dict[str, int]] | None) -> tuple[int, int, dict[str, int]] | None:
    return None if r is None else (r[0], r[1], {**r[2], "cycles": 0})


def _ticked(chunks: list[bytes]) -> tuple[list[bytes], int]:
    """Each chunk after a TICK of twin_run's local time (40 ms a frame): the target's clock is then the twin's,
    whatever pace the host and the emulated UART keep (APP_WATCHDOG_MS is 150 ms); and the next seq."""
    s = linkgen.LinkSender()
    out = [s.tick(40 * k) + s.rechunk(c) for k, c in enumerate(chunks)]
    return out, s.seq


def _frames(seed: int, n: int) -> list[linkgen.LinkFrame]:
    return linkgen.random_frames(seed, n, width=160, height=120, max_records=3, max_rois=1, max_box=(20, 8))


def test_qemu_round_trip_equals_twin() -> None:
    frames = _frames(21, 45)
    chunks, seq = _ticked(linkgen.chunks(frames)[0])
    with qemu.QemuFirmware() as q:
        ready = q.wait_ready()
        assert ready["selftest"] == 0 and ready["stages"] == A.STAGES and ready["max_payload"] == L.MAX_PAYLOAD
        q.send_frames(chunks)
        code = q.stop(seq)
        hmi, replies = q.hmi_bytes(), q.replies()
    assert code == 0, f"semihosting exit code {code:#x} (self-test bits or a fault)"
    want_hmi, want_replies = twin_run(chunks)
    assert hmi == want_hmi, first_diff(hmi, want_hmi)
    assert [_no_cycles(r) for r in replies] == [_no_cycles(r) for r in want_replies]
    acks = [r[2] for r in replies if r is not None and r[0] == L.T_FRAME_ACK]
    assert len(acks) == 45 and all(a["cycles"] > 0 for a in acks)
    kinds = [f.msg.TYPE for f in FrameDecoder().feed(hmi)]  # type: ignore[union-attr]
    assert kinds[0] == protocol.MsgType.CONFIG and protocol.MsgType.ALERT_STATE in kinds


def test_qemu_receiver_loses_no_byte_while_the_app_is_busy(tmp_path: Path) -> None:
    """USART1 is received by interrupt into a 256-byte ring. A test build whose main loop stalls 20 ms after
    each chunk it hands the app (PFCW_PORT_TEST_RX_STALL_MS), with all frames sent at once: some 600 bytes come
    in a stall, more than the ring holds. A full ring leaves the byte in the USART (RTS holds the sender) until
    the main loop takes one: the twin's replies and HMI bytes, no receive error. (Dropping the byte instead
    fails here: rx_errors and the FRAME_ACKs differ.)"""
    r = qemu.make_target("target", build=tmp_path, extra_cflags="-DPFCW_PORT_TEST_RX_STALL_MS=20")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    frames = linkgen.random_frames(24, 4, width=320, height=240, max_records=4, max_rois=4, max_box=(60, 20))
    chunks, seq = _ticked(linkgen.chunks(frames)[0])
    assert sum(map(len, chunks)) > 20 * 256
    with qemu.QemuFirmware(tmp_path / "stm32f405" / "pfcw.elf", build=False) as q:
        q.wait_ready()
        q.send_frames(chunks, window=len(chunks))
        assert q.stop(seq) == 0
        hmi, replies = q.hmi_bytes(), q.replies()
    want_hmi, want_replies = twin_run(chunks)
    assert hmi == want_hmi, first_diff(hmi, want_hmi)
    assert [_no_cycles(r) for r in replies] == [_no_cycles(r) for r in want_replies]
    acks = [r[2] for r in replies if r is not None and r[0] == L.T_FRAME_ACK]
    assert len(acks) == 4 and all(a["rx_errors"] == 0 for a in acks)


def test_qemu_corrupted_link_counts_errors_like_the_twin() -> None:
    rng = np.random.default_rng(22)
    chunks, seq = _ticked(linkgen.chunks(_frames(23, 25))[0])
    bad = []
    for k, c in enumerate(chunks):
        b = bytearray(c)
        if k % 3 == 1:  # keep FRAME_END intact (flow control waits for its ACK): flip in the first messages
            b[int(rng.integers(1, 60))] ^= 1 << int(rng.integers(0, 8))
        bad.append(bytes(b))
    with qemu.QemuFirmware() as q:
        q.wait_ready()
        q.send_frames(bad)
        assert q.stop(seq) == 0
        hmi, replies = q.hmi_bytes(), q.replies()
    want_hmi, want_replies = twin_run(bad)
    assert hmi == want_hmi, first_diff(hmi, want_hmi)
    assert [_no_cycles(r) for r in replies] == [_no_cycles(r) for r in want_replies]
    assert [r for r in replies if r is not None][-1][2]["rx_errors"] > 0


def test_qemu_watchdog_raises_and_clears_the_fault() -> None:
    frames = _frames(24, 16)
    chunks, seq = linkgen.chunks(frames)  # no TICK: the target's own clock (SysTick) runs the watchdog
    with qemu.QemuFirmware() as q:
        q.wait_ready()
        q.send_frames(chunks[:8])
        # quiet until the FAULT shows: APP_WATCHDOG_MS of SysTick time, which QEMU without -icount lets fall
        # behind the wall clock when the host is busy (late timer callbacks lose SysTick interrupts)
        t0 = time.monotonic()
        assert q.hmi.wait_for(lambda d: any(isinstance(f.msg, protocol.Fault)  # type: ignore[union-attr]
                                            for f in FrameDecoder().feed(d)), 20.0)
        assert time.monotonic() - t0 >= 0.9 * A.WATCHDOG_MS / 1000
        time.sleep(0.3)
        q.send_frames(chunks[8:])
        assert q.stop(seq) == 0
        hmi, replies = q.hmi_bytes(), q.replies()
    msgs = [f.msg for f in FrameDecoder().feed(hmi)]  # type: ignore[union-attr]
    faults = [m for m in msgs if isinstance(m, protocol.Fault)]
    n = protocol.ALERT_COPIES  # each FAULT in back-to-back copies (docs/hmi-protocol.md "Sending without ACKs")
    assert [(f.code, f.active) for f in faults] == [(protocol.FaultCode.NO_CAMERA_FRAMES, True)] * n + \
        [(protocol.FaultCode.NO_CAMERA_FRAMES, False)] * n
    hb = [m.uptime_ms for m in msgs if isinstance(m, protocol.Heartbeat)]
    assert all(b - a == 100 for a, b in zip(hb, hb[1:], strict=False))
    assert hb[-1] >= frames[-1].time_ms - frames[0].time_ms + A.WATCHDOG_MS - 100
    acks = [r[2] for r in replies if r is not None and r[0] == L.T_FRAME_ACK]
    assert acks[8]["status"] & A.F_WATCHDOG_RECOVERED


def test_qemu_scenario_pipeline_equals_twin() -> None:
    spec = pipeline.short_spec()
    r = pipeline.plate_candidates_only(pipeline.record(spec), 24)
    chunks, seq = [], 0
    for f in r.frames:  # each frame after a TICK of its time: the target's clock is the twin's, whatever the
        c, seq = pipeline.pack_frame(f, seq, tick=True)  # host's pace (the HMI timers run on it)
        chunks.append(c)
    times = [f.time_ms for f in r.frames]
    cfg = pipeline.spec_config(spec)
    want = pipeline.run_twin(chunks, times, cfg)
    assert [lv for _, lv in pipeline.onsets(want.levels)] == [1, 2]  # the stream reaches both onsets
    elf = pipeline.build_preset_target(cfg)
    with qemu.QemuFirmware(elf, build=False) as q:
        ready = q.wait_ready()
        assert ready["selftest"] == 0 and ready["stages"] == A.STAGES
        q.send_frames(chunks)
        code = q.stop(seq)
        hmi, replies = q.hmi_bytes(), q.replies()
    assert code == 0, f"semihosting exit code {code:#x}"
    want_hmi = b"".join(want.hmi)
    assert hmi == want_hmi, first_diff(hmi, want_hmi)
    acks = [x[2] for x in replies if x is not None and x[0] == L.T_FRAME_ACK]
    assert [{**a, "cycles": 0} for a in acks] == [{**a, "cycles": 0} for a in want.acks]
    assert not any(a["status"] & A.F_NOT_CONFIGURED for a in acks)
    print(f"QEMU pipeline: {len(chunks)} frames, {sum(map(len, chunks))} link bytes, {len(hmi)} HMI bytes equal")


def test_target_size_report_fits_the_part() -> None:
    """make firmware's size report: flash and static RAM within the STM32F405, with room for the stack."""
    import json
    qemu.build_target()
    r = json.loads((qemu.ELF.parent / "size.json").read_text())
    assert 0 < r["flash_bytes"] < r["flash_total"] == 1024 * 1024
    assert 0 < r["ram_static_bytes"] and r["ram_total"] == 128 * 1024 and r["stack_bytes"] >= 8 * 1024
    assert (qemu.ELF.parent / "pfcw.bin").stat().st_size > 0 and (qemu.ELF.parent / "pfcw.map").is_file()
    assert "flash" in (qemu.ELF.parent / "size.txt").read_text()

"""cocotb bench for the locator top (rtl/pl_top_axil.v: pl_top with AXI4-Lite registers), video in and
records out through cocotbext-axi, every message checked byte for byte against golden (records_bytes), and the
frame monitor's registers after each frame against golden's monitor() (golden/locate/frame_monitor.py).
Run from tests/test_rtl_top.py on Icarus and Verilator, MAX_WIDTH = 64, MAX_HEIGHT = 128.

Each test ends with LocatorEnv.finish: the scoreboard matched and the sink holds nothing more.
"""

from __future__ import annotations

import cocotb
import numpy as np
from cocotb.triggers import ClockCycles, RisingEdge
from cocotbext.axi import AxiStreamFrame

from golden.camera import preset
from golden.locate import frame_monitor as FM
from golden.locate.config import LocatorConfig
from golden.locate.pipeline import LocatorState, locate_stages, records_bytes
from golden.locate.records import FrameFlag
from sim.rtl.axi_env import REG, LocatorEnv, field_value, frame_size_word, line_packets
from sim.scene import Effects, Scene, Vehicle, render


def small_plate(w: int = 33, h: int = 17, seed: int = 3) -> np.ndarray:
    img = np.random.default_rng([seed, 0x7663]).integers(0, 256, (h, w, 3), dtype=np.uint8)
    img[5:12, 4:min(29, w - 2)] = (10, 60, 180)
    img[6:11, 6:min(27, w - 2):3] = 245
    return img


def small_config() -> LocatorConfig:
    # small sizes so that small frames give records
    return LocatorConfig(min_w=2, min_h=2, min_area=4, open_h=2, open_w=2, close_gap=4, min_aspect=0)


async def run_frames(env: LocatorEnv, cfg: LocatorConfig, frames: list[np.ndarray],
                     state: LocatorState | None = None) -> LocatorState:
    """Configure, send and expect each frame in turn (the state carries the adaptive threshold)."""
    state = state or LocatorState()
    for f in frames:
        want, state = records_bytes(f, cfg, state)
        env.expect(want)
        await env.configure(cfg, f.shape[1], f.shape[0])
        await env.send_frame(f)
        await env.check_messages()
    return state


# ------------------------------------------------------------------------------------- flow control
@cocotb.test()
async def test_idle_x_backpressure_matrix(dut):
    """Every source idle pattern x every sink pause pattern, one frame each, all chained (each frame's
    threshold comes from the one before): the bytes never depend on the handshakes."""
    idles = ["none", "alternate", "random30", "bursts"]
    pauses = ["none", "random60", "bursts"]
    env = LocatorEnv(dut, seed=10)
    await env.reset()
    cfg = small_config()
    state = LocatorState()
    for k, (idle, pause) in enumerate((i, p) for i in idles for p in pauses):
        dut._log.info("matrix: idle %s x backpressure %s", idle, pause)
        env.set_patterns(idle, pause, seed=k)
        w, h = (33, 17) if k % 2 == 0 else (20, 9)
        state = await run_frames(env, cfg, [small_plate(w, h, k)], state)
    await env.finish()
    assert await env.read(REG["FRAME_COUNT"]) == state.frame_number == len(idles) * len(pauses)


@cocotb.test()
async def test_sizes(dut):
    """Frames 1x1 .. 5x4, a wide strip and the widest and tallest frames the instance takes: the borders
    and the one-column line-buffer bypass."""
    env = LocatorEnv(dut, 5)
    cfg = LocatorConfig(min_w=1, min_h=1, min_area=1, open_h=1, open_w=1, close_gap=2, min_aspect=0, thr_fixed=8)
    rng = np.random.default_rng(7)
    for w, h in [(1, 1), (1, 5), (5, 1), (2, 3), (3, 3), (5, 4), (60, 3), (64, 2), (2, 128)]:
        await env.reset()
        await run_frames(env, cfg, [rng.integers(0, 256, (h, w, 3), dtype=np.uint8)])
        await env.finish(quiet_cycles=20)


# ------------------------------------------------------------------------------------- malformed input
def malformed(kind: str, good: list[AxiStreamFrame], w: int) -> list[AxiStreamFrame]:
    """The line packets of a good frame damaged as a camera or a broken link would."""
    def pixels(k: int) -> list[int]:
        return list(good[k].tdata)

    if kind == "short line":       # line 3 ends two pixels early
        return [*good[:3], AxiStreamFrame(pixels(3)[:w - 2], tuser=0), *good[4:]]
    if kind == "long line":        # line 2 has three pixels too many
        return [*good[:2], AxiStreamFrame(pixels(2) + [1, 2, 3], tuser=0), *good[3:]]
    if kind == "missing tlast":    # lines 4 and 5 come as one packet
        return [*good[:4], AxiStreamFrame(pixels(4) + pixels(5), tuser=0), *good[6:]]
    if kind == "sof glitch":       # tuser on pixel 7 of line 6
        return [*good[:6], AxiStreamFrame(pixels(6), tuser=[int(x == 7) for x in range(w)]), *good[7:]]
    if kind == "frame cut short":  # only 5 lines, then the next frame's SOF
        return good[:5]
    raise ValueError(kind)


# (aborts, cause ERRORS shows afterwards). The glitch is a start of frame inside a frame (err_sof_mid); the
# core takes it as the next frame's first pixel, whose line then ends 7 pixels early: a second abort.
MALFORMED = {"short line": (1, "err_short_line"), "long line": (1, "err_long_line"),
             "missing tlast": (1, "err_long_line"), "sof glitch": (2, "err_short_line"),
             "frame cut short": (1, "err_sof_mid")}
CAUSES = ("err_long_line", "err_short_line", "err_sof_mid", "err_frame_size")


@cocotb.test()
async def test_malformed_frames_are_flagged_counted_and_recovered_from(dut):
    """Each damaged frame is aborted (no message, frame number and adaptive state unchanged), ERRORS shows
    its cause and one more abort, and the next good frame (the next SOF) is byte-exact; nothing hangs."""
    env = LocatorEnv(dut, 3)
    await env.reset()
    env.set_patterns("random30", "random30", seed=3)
    cfg = small_config()
    f = small_plate(33, 17, 4)
    h, w = f.shape[:2]
    await env.configure(cfg, w, h)
    state = LocatorState()
    aborts = 0
    for n, (kind, (n_aborts, cause)) in enumerate(MALFORMED.items(), start=1):
        await env.send(malformed(kind, line_packets(f), w))
        want, state = records_bytes(f, cfg, state)  # the aborted frame left the state alone
        env.expect(want)
        await env.send_frame(f)
        await env.check_messages()
        err = await env.read(REG["ERRORS"])
        aborts += n_aborts
        assert field_value(err, "err_aborts") == aborts, f"{kind}: {err:#010x}"
        assert [field_value(err, c) for c in CAUSES] == [int(c == cause) for c in CAUSES], f"{kind}: {err:#010x}"
        assert await env.read(REG["FRAME_COUNT"]) == n
    # the pixels after a long line's abort arrived outside any frame
    assert field_value(await env.read(REG["ERRORS"]), "err_orphan") == 1
    await env.finish()


@cocotb.test()
async def test_invalid_frame_size_drops_frames_until_written(dut):
    """After reset FRAME_SIZE is 0: a frame is dropped whole (counted, cause err_frame_size), the stream is
    not stalled, and a frame after the write is byte-exact. A size above the instance's MAX_WIDTH too."""
    env = LocatorEnv(dut, 8)
    await env.reset()
    cfg = small_config()
    f = small_plate(20, 9, 8)
    await env.send_frame(f)  # FRAME_SIZE still 0
    assert await env.write(REG["FRAME_SIZE"], frame_size_word(65, 9)) == 0  # in the table's range, above 64
    await env.send_frame(f)
    err = await env.read(REG["ERRORS"])
    assert field_value(err, "err_aborts") == 2 and field_value(err, "err_frame_size") == 1, f"{err:#010x}"
    await run_frames(env, cfg, [f])
    await env.finish()


# ------------------------------------------------------------------------------------- reset
@cocotb.test()
async def test_reset_mid_frame_and_mid_message(dut):
    """A reset in the middle of a frame and one in the middle of a message: the half message is dropped,
    the registers are back at reset values and the next frame is correct (frame 0 again)."""
    env = LocatorEnv(dut, 4)
    await env.reset()
    cfg = small_config()
    f = small_plate(33, 17, 5)
    h, w = f.shape[:2]
    await env.configure(cfg, w, h)
    for p in line_packets(f)[:8]:
        await env.source.send(p)
    await ClockCycles(dut.clk, 150)
    await env.reset()
    assert await env.read(REG["FRAME_SIZE"]) == 0, "reset clears FRAME_SIZE"
    await env.configure(cfg, w, h)
    env.set_patterns("none", "random60", seed=4)
    await env.send_frame(f)
    for _ in range(20000):  # until the message has started
        await RisingEdge(dut.clk)
        if int(dut.m_axis_tvalid.value) and int(dut.m_axis_tready.value):
            break
    await ClockCycles(dut.clk, 40)
    await env.reset()
    assert env.sink.empty()
    env.set_patterns()
    await run_frames(env, cfg, [f])
    await env.finish()


# ------------------------------------------------------------------------------------- limits
def label_overflow_frame(w: int = 64, h: int = 106) -> np.ndarray:
    """Every third row holds strong isolated vertical edges at the odd columns (31 top runs per such row,
    1085 in all): more than the LABELS_MAX = 1024 labels of the table."""
    grey = np.zeros((h, w), np.uint8)
    grey[1::3, 0::4] = 255
    return np.repeat(grey[:, :, None], 3, axis=2)


@cocotb.test()
async def test_label_table_overflow_is_flagged_as_golden_says(dut):
    """LABEL_OVERFLOW and the dropped components as golden has them, RECORD_OVERFLOW for the record budget,
    STATUS mirroring the header."""
    env = LocatorEnv(dut, 9)
    await env.reset()
    cfg = LocatorConfig(close_gap=0, open_h=1, open_w=1, thr_fixed=200, thr_adaptive=0, min_w=1, min_h=1,
                        min_area=1, min_aspect=0, record_limit=3)
    f = label_overflow_frame()
    out, _ = locate_stages(f, cfg, LocatorState())
    assert out.header.top_runs > 1024 and out.header.flags & FrameFlag.LABEL_OVERFLOW, "not an overflow frame"
    assert out.header.flags & FrameFlag.RECORD_OVERFLOW
    await run_frames(env, cfg, [f])
    status = await env.read(REG["STATUS"])
    assert field_value(status, "status_flags") == out.header.flags
    assert field_value(status, "status_records") == out.header.record_count
    assert field_value(status, "status_thr") == out.header.threshold
    await env.finish()


# ------------------------------------------------------------------------------------- frame monitor
def rendered_crops(w: int = 64, h: int = 48) -> list[np.ndarray]:
    """w x h windows around the plate of rendered frames (eyeq3; the instance takes 64 x 128 at most): a day
    scene, a night scene, an overexposed one."""
    out = []
    for range_m, seed, effects in ((15.0, 1, {}), (20.0, 2, {"night": True}), (12.0, 3, {"exposure_gain": 2.5})):
        fr = render(Scene(camera=preset("eyeq3"), vehicles=(Vehicle(range_m, plate_text="A123456"),),
                          effects=Effects(noise_sigma=2.0, **effects), seed=seed))
        cx, cy = np.mean(fr.truth.to_dict()["vehicles"][0]["corners_px"], axis=0).round().astype(int)
        x0, y0 = cx - w // 2, cy - h // 2
        out.append(np.ascontiguousarray(fr.image[y0:y0 + h, x0:x0 + w]))
    return out


async def read_monitor(env: LocatorEnv) -> tuple[FM.VideoStatus, int]:
    """MONITOR and SIGNATURE over AXI4-Lite, as FRAME_END's video fields, and mon_frames."""
    mon, sig = await env.read(REG["MONITOR"]), await env.read(REG["SIGNATURE"])
    video = (FM.MONITOR if field_value(mon, "mon_valid") else 0) | (FM.ABORTED if field_value(mon, "mon_aborted")
                                                                     else 0)
    return FM.VideoStatus(video, field_value(mon, "mon_luma"), field_value(sig, "mon_signature")), \
        field_value(mon, "mon_frames")


@cocotb.test()
async def test_monitor_registers_are_golden_after_each_frame(dut):
    """After each rendered frame MONITOR and SIGNATURE hold golden's monitor() of it; a short line, a frame
    refused for its size: golden's aborted status (ERRORS gives the cause); a repeated frame repeats its
    signature; mon_frames counts every frame that ended or was aborted."""
    env = LocatorEnv(dut, 13)
    await env.reset()
    env.set_patterns("random30", "random30", seed=13)
    assert await read_monitor(env) == (FM.NONE, 0), "reset: no status"
    cfg = small_config()
    crops = rendered_crops()
    state = LocatorState()
    n = 0
    for k, f in enumerate(crops):
        state = await run_frames(env, cfg, [f], state)
        n += 1
        assert await read_monitor(env) == (FM.monitor(f), n), f"rendered frame {k}"
    f = crops[0]
    h, w = f.shape[:2]
    await env.send(malformed("short line", line_packets(f), w))
    n += 1
    assert await read_monitor(env) == (FM.ABORTED_FRAME, n), "short line"
    assert field_value(await env.read(REG["ERRORS"]), "err_short_line") == 1
    state = await run_frames(env, cfg, [f], state)  # the next frame is monitored again
    n += 1
    assert await read_monitor(env) == (FM.monitor(f), n), "after the abort"
    assert await env.write(REG["FRAME_SIZE"], 0) == 0
    await env.send_frame(f)
    n += 1
    assert await read_monitor(env) == (FM.ABORTED_FRAME, n), "frame size 0"
    await run_frames(env, cfg, [f, f], state)  # frozen: the same signature twice
    n += 2
    assert await read_monitor(env) == (FM.monitor(f), n), "repeated frame"
    await env.finish()

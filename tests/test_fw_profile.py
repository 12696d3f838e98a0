"""The firmware profiler's folding (sim/fw/profile.py): instructions per function, calls, and the inclusive
cost rebuilt from program counters alone, on a synthetic trace whose call structure is known."""

from __future__ import annotations

from sim.fw.profile import fold_pcs

# four-byte "instructions"; a symbol table like the ELF's (address, size, name), sorted
SYMS = [(0x100, 0x40, "main"), (0x200, 0x40, "pfcw_app_process_frame"), (0x300, 0x40, "stage"),
        (0x400, 0x40, "helper"), (0x500, 0x40, "tail"), (0x600, 0x40, "pfcw_usart1_handler")]


def run(fn: str, n: int, at: int = 0) -> list[int]:
    base = next(a for a, _, name in SYMS if name == fn)
    return [base + 4 * (at + i) for i in range(n)]


def one_frame() -> list[int]:
    """process_frame (2) calls stage (1), which calls helper (3, interrupted by the USART handler for 5),
    returns into stage (2), tail-calls tail (4), which returns straight to process_frame (1), back to the idle
    loop in main (3)."""
    return (run("pfcw_app_process_frame", 2) + run("stage", 1) + run("helper", 2) + run("pfcw_usart1_handler", 5)
            + run("helper", 1, at=2) + run("stage", 2, at=1) + run("tail", 4) + run("pfcw_app_process_frame", 1, at=2)
            + run("main", 3, at=8))


def test_exclusive_calls_and_inclusive_follow_the_call_structure() -> None:
    fo = fold_pcs(run("main", 2) + one_frame() * 3, SYMS, first=1, last=1)
    assert fo.frames == 1
    assert fo.exclusive == {"pfcw_app_process_frame": 3, "stage": 3, "helper": 3, "pfcw_usart1_handler": 5,
                            "tail": 4, "main": 3}
    assert fo.calls == {"pfcw_app_process_frame": 1, "stage": 1, "helper": 1, "pfcw_usart1_handler": 1,
                        "tail": 1}
    # the interrupt is the port's: not part of what it interrupted; the tail call counts for its caller
    assert fo.inclusive["helper"] == 3
    assert fo.inclusive["stage"] == 3 + 3 + 4
    assert fo.inclusive["tail"] == 4
    assert fo.inclusive["pfcw_app_process_frame"] == 3 + 10
    # main's own instructions are the port's idle loop: its inclusive count is its callees' work
    assert fo.inclusive["main"] == 13


def test_the_window_is_the_frames_asked_for_and_nothing_after() -> None:
    fo = fold_pcs(one_frame() * 4, SYMS, first=1, last=2)
    assert fo.frames == 2
    assert fo.exclusive["stage"] == 6
    assert fo.calls["helper"] == 2


def test_a_loop_back_to_a_functions_first_instruction_is_not_a_new_frame_on_the_stack() -> None:
    pcs = run("pfcw_app_process_frame", 1) + run("stage", 3) + run("stage", 3) + run("pfcw_app_process_frame", 1, at=1)
    fo = fold_pcs(pcs + run("pfcw_app_process_frame", 1), SYMS, first=0, last=0)
    assert fo.calls["stage"] == 2
    assert fo.inclusive["stage"] == 6
    assert fo.inclusive["pfcw_app_process_frame"] == 8

"""Whole-frame regression of rtl/pl_top.v on the vector suite (sim/vectors.py) through the file-driven Verilator
harness (sim/rtl/harness.cpp): every stage tap and records.bin byte-identical with golden; the first mismatch
is reported by case, stage and pixel; the frame monitor's registers (MONITOR, SIGNATURE) after each case equal
golden's monitor() (golden/locate/frame_monitor.py), and golden's aborted status after malformed frames. The
harness is built once with MAX_WIDTH = 4096 (so the max-width case is included) and every case runs in one
harness process."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from golden.locate.config import LocatorConfig
from golden.locate.frame_monitor import ABORTED_FRAME, monitor
from golden.locate.pipeline import LocatorState, locate_stages, records_bytes
from golden.vectors import VectorCase, write_vectors
from sim.rtl.engine import Job, compare_case, read_monitor, read_stats, run_jobs, run_rtl_locator
from sim.vectors import default_suite

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def suite(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    root = tmp_path_factory.mktemp("vectors")
    manifest = write_vectors(root, default_suite(include_photos=True))
    return root, manifest


def _jobs(root: Path, out: Path, manifest: dict) -> list[Job]:
    return [Job(root / c["name"] / "input.rgb", out / c["name"], c["width"], c["height"], manifest["config_words"],
                LocatorState(c["state"]["frame_number"], c["state"]["prev_mean_edge"])) for c in manifest["cases"]]


def _rgb(root: Path, case: dict) -> np.ndarray:
    raw = (root / case["name"] / "input.rgb").read_bytes()
    return np.frombuffer(raw, np.uint8).reshape(case["height"], case["width"], 3)


def test_vector_suite_bit_exact(suite: tuple[Path, dict], tmp_path: Path) -> None:
    root, manifest = suite
    run_jobs(_jobs(root, tmp_path, manifest))
    failures = []
    for c in manifest["cases"]:
        mism = compare_case(root / c["name"], tmp_path / c["name"])
        if mism:
            failures.append(f"{c['name']}: {mism[0]}")
        got, want = read_monitor(tmp_path / c["name"]), monitor(_rgb(root, c))
        if got != want:
            failures.append(f"{c['name']}: frame monitor {got}, golden {want}")
        stats = read_stats(tmp_path / c["name"])
        assert stats["frame_count"] == (c["state"]["frame_number"] + 1) % 2**32
    assert not failures, f"{len(failures)} of {len(manifest['cases'])} cases differ:\n" + "\n".join(failures)


def test_frame_monitor_after_rendered_and_malformed_frames(suite: tuple[Path, dict], tmp_path: Path) -> None:
    """Rendered frames in one harness run, well formed and with the camera's line packets damaged (a short
    line, a long line, as sim/cosim/faults.py sends them): golden's monitor() and records for the good ones,
    golden's aborted status (luma and signature 0), no records and the ERRORS cause for the damaged ones."""
    root, manifest = suite
    cases = {c["name"]: c for c in manifest["cases"]}
    plan = [("render-near", None), ("render-near", "short"), ("render-night", "long"), ("render-night", None),
            ("render-far", "short")]
    jobs = []
    for k, (name, damage) in enumerate(plan):
        c = cases[name]
        w, h = c["width"], c["height"]
        lines = None
        if damage:
            n = [w] * h
            n[h // 3] = w - 5 if damage == "short" else w + 7
            lines = tuple(n)
        jobs.append(Job(root / name / "input.rgb", tmp_path / f"{k}-{name}", w, h, manifest["config_words"],
                        LocatorState(), line_lengths=lines))
    run_jobs(jobs)
    for (name, damage), j in zip(plan, jobs, strict=True):
        rgb = _rgb(root, cases[name])
        stats = read_stats(j.out_dir)
        records = (j.out_dir / "records.bin").read_bytes()
        if damage is None:
            assert read_monitor(j.out_dir) == monitor(rgb), name
            assert records == records_bytes(rgb, LocatorConfig.from_words(manifest["config_words"]))[0], name
        else:
            assert read_monitor(j.out_dir) == ABORTED_FRAME, f"{name} {damage} line"
            assert records == b"" and stats["err_frames"] == 1, f"{name} {damage} line"
            assert stats["err_flags"] & (2 if damage == "short" else 1), f"{name} {damage} line: {stats}"


def test_vector_suite_backpressure(suite: tuple[Path, dict], tmp_path: Path) -> None:
    """The small cases again with 30 % idle input and 50 % output backpressure."""
    root, manifest = suite
    small = {**manifest, "cases": [c for c in manifest["cases"] if c["width"] * c["height"] <= 640 * 480]}
    run_jobs(_jobs(root, tmp_path, small), idle=30, bp=50, seed=7)
    for c in small["cases"]:
        assert not compare_case(root / c["name"], tmp_path / c["name"]), c["name"]


def test_label_table_overflow(tmp_path: Path) -> None:
    """More top runs than LABELS_MAX: dropped components, LABEL_OVERFLOW, identical bytes."""
    rng = np.random.default_rng(11)
    rgb = rng.integers(0, 256, (128, 240, 3), dtype=np.uint8)
    cfg = LocatorConfig(close_gap=0, open_h=1, open_w=1, thr_fixed=110, thr_adaptive=0, min_w=1, min_h=1,
                        min_area=1, min_aspect=0)
    out, _ = locate_stages(rgb, cfg, LocatorState())
    assert out.header.flags & 2, "the frame must overflow the label table"
    write_vectors(tmp_path / "v", [VectorCase("overflow", rgb, "synthetic")], cfg)
    taps, st = run_rtl_locator(rgb, cfg, LocatorState())
    for name, data in taps.items():
        assert data == (tmp_path / "v" / "overflow" / name).read_bytes(), name
    assert st == LocatorState(1, out.header.mean_edge)


def test_manifest_sizes(suite: tuple[Path, dict]) -> None:
    root, manifest = suite
    assert json.loads((root / "manifest.json").read_text())["cases"]


def test_no_taps_run_gives_only_records_and_stats(suite: tuple[Path, dict], tmp_path: Path) -> None:
    """taps=False (what the co-simulation runs): the same records.bin and stats.txt as golden, no stage images."""
    root, manifest = suite
    small = {**manifest, "cases": [c for c in manifest["cases"] if c["width"] * c["height"] <= 320 * 240]}
    assert small["cases"]
    run_jobs(_jobs(root, tmp_path, small), taps=False)
    for c in small["cases"]:
        out = tmp_path / c["name"]
        assert sorted(p.name for p in out.iterdir()) == ["records.bin", "stats.txt"], c["name"]
        assert (out / "records.bin").read_bytes() == (root / c["name"] / "records.bin").read_bytes(), c["name"]
        assert read_monitor(out) == monitor(_rgb(root, c)), c["name"]

"""The one formats table: its own consistency, and the C, Verilog, Python and Markdown generated from it.

The expected symbols are rebuilt here from the table's entries by the naming rule the docs give
(PFCW_/PL_ + name), so a generator that drops, renames or miscomputes a value fails.
"""

from __future__ import annotations

import copy
import subprocess
from pathlib import Path

import pytest
import yaml

from golden.formats import TABLE, TABLE_PATH, FormatsTable, FormatsTableError, load_table, parse_table
from golden.formats.generate import (
    DOC_SECTIONS,
    c_header,
    main,
    python_constants,
    record_layout_markdown,
    registers_markdown,
    splice,
    verilog_include,
)

DOCS = Path(__file__).resolve().parents[1] / "docs"


def expected_symbols() -> dict[str, int]:
    t = TABLE
    e: dict[str, int] = {"TABLE_VERSION": t.table_version}
    e.update({p.name: p.value for p in t.parameters})
    for r in t.registers:
        e[f"REG_{r.name}_OFFSET"] = r.offset
        e[f"REG_{r.name}_RESET"] = sum(f.reset << f.lsb for f in r.fields)
        for f in r.fields:
            n = f.name.upper()
            e |= {f"{n}_LSB": f.lsb, f"{n}_WIDTH": f.width, f"{n}_MASK": ((1 << f.width) - 1) << f.lsb,
                  f"{n}_RESET": f.reset, f"{n}_MIN": f.min, f"{n}_MAX": f.max}
    s = t.stream
    e |= {"STREAM_VERSION": s.version, "STREAM_MAGIC": s.magic, "STREAM_TRAILER_MAGIC": s.trailer_magic,
          "HDR_BYTES": s.header_bytes, "REC_BYTES": s.record_bytes, "TRL_BYTES": s.trailer_bytes}
    for prefix, block in (("HDR", s.header), ("REC", s.record), ("TRL", s.trailer)):
        for f in block:
            e[f"{prefix}_{f.name.upper()}_OFFSET"] = f.offset
            e[f"{prefix}_{f.name.upper()}_SIZE"] = int(f.type[1:]) // 8
    e |= {f"FLAG_{f.name}": 1 << f.bit for f in t.flags}
    e |= {f"STREAM_{c.name}": c.value for c in t.stream_status}
    return e


def expected_dsp_symbols(t: FormatsTable = TABLE) -> dict[str, int]:
    """The DSP fragments' symbols (C and Python only): Q formats, constants, message layouts, enum values."""
    e: dict[str, int] = {}
    for q in t.q_formats:
        e |= {f"Q_{q.name.upper()}_FRAC_BITS": q.frac_bits, f"Q_{q.name.upper()}_ONE": 2 ** q.frac_bits}
    e |= {c.name.upper(): c.value for c in t.dsp_constants}
    for m in t.messages:
        e[f"MSG_{m.name.upper()}_BYTES"] = m.bytes
        for f in m.fields:
            e[f"MSG_{m.name.upper()}_{f.name.upper()}_OFFSET"] = f.offset
            e[f"MSG_{m.name.upper()}_{f.name.upper()}_SIZE"] = int(f.type[1:]) // 8
    e |= {f"{en.name.upper()}_{v.name.upper()}": v.value for en in t.enums for v in en.values}
    return e


SAMPLE_FRAGMENT = {
    "q_formats": [{"name": "RANGE_Q16", "type": "s32", "frac_bits": 16, "unit": "m", "meaning": "range"}],
    "dsp_constants": [{"name": "SAMPLE_MAX_TRACKS", "value": 8, "meaning": "tracks"}],
    "enums": [{"name": "sample_status", "meaning": "a module's status", "values": [
        {"name": "ok", "value": 0, "meaning": "fine"}, {"name": "degenerate", "value": 3, "meaning": "bad quad"}]}],
    "messages": [{"name": "own_speed", "meaning": "own motion", "bytes": 8, "fields": [
        {"name": "speed", "offset": 0, "type": "s32", "meaning": "m/s Q16"},
        {"name": "yaw_rate", "offset": 4, "type": "s32", "meaning": "rad/s Q16"}]}],
}


def sample_table(tmp_path: Path, *fragments: dict) -> FormatsTable:  # type: ignore[type-arg]
    d = tmp_path / "dsp"
    d.mkdir(exist_ok=True)
    for i, f in enumerate(fragments):
        (d / f"m{i}.yaml").write_text(yaml.safe_dump(f))
    return load_table.__wrapped__(TABLE_PATH, d)


# ------------------------------------------------------------------------------------------ the table
def test_register_bounds_agree_with_the_stage_parameters() -> None:
    p = TABLE.params
    f = TABLE.field
    assert f("close_gap").max == p["MAX_CLOSE_GAP"]
    assert f("open_h").max == p["MAX_OPEN_H"] and f("open_w").max == p["MAX_OPEN_W"]
    assert f("colour_dil").max == p["MAX_COLOUR_DIL"]
    assert f("record_limit").max == p["MAX_RECORDS"] and f("status_records").max == p["MAX_RECORDS"]
    assert f("roi_x1").max == p["MAX_WIDTH"] - 1 and f("roi_y1").max == p["MAX_HEIGHT"] - 1
    assert f("max_w").max == p["MAX_WIDTH"] and f("max_h").max == p["MAX_HEIGHT"]
    assert f("colour_enable").width == p["NUM_COLOURS"]
    assert f("id_version").reset == TABLE.table_version
    assert p["GREY_WR"] + p["GREY_WG"] + p["GREY_WB"] == 1 << p["GREY_SHIFT"]


def test_stream_fields_are_wide_enough_for_their_worst_case() -> None:
    p = TABLE.params
    rec = {f.name: f for f in TABLE.stream.record}
    hdr = {f.name: f for f in TABLE.stream.header}
    pixels = p["MAX_WIDTH"] * p["MAX_HEIGHT"]
    assert 255 * pixels < 1 << (8 * rec["edge_sum"].size)
    assert pixels * (p["MAX_WIDTH"] - 1) < 1 << (8 * rec["sum_x"].size)
    assert pixels <= (1 << (8 * rec["area"].size)) - 1
    assert p["LABELS_MAX"] < 1 << (8 * hdr["component_count"].size)
    assert p["LABELS_MAX"] < 1 << (8 * rec["top_run_count"].size)
    assert p["MAX_WIDTH"] <= (1 << (8 * hdr["width"].size)) - 1


def mutated(edit) -> dict:
    data = copy.deepcopy(yaml.safe_load(TABLE_PATH.read_text(encoding="utf-8")))
    edit(data)
    return data


@pytest.mark.parametrize(("edit", "match"), [
    (lambda d: d["registers"][0]["fields"][1].update(lsb=3), "overlaps"),
    (lambda d: d["registers"][1].update(offset=6), "word aligned"),
    (lambda d: d["registers"][1]["fields"][0].update(reset=300), "min <= reset <= max"),
    (lambda d: d["registers"][1]["fields"][0].update(lsb=30), "32-bit word"),
    (lambda d: d["registers"][1]["fields"][0].update(access="wo"), "access"),
    (lambda d: d["stream"]["record"][1].update(offset=3), "offset"),
    (lambda d: d["stream"].update(record_bytes=80), "record_bytes"),
    (lambda d: d["stream"]["header"][0].update(type="u24"), "unknown type"),
    (lambda d: d["flags"][1].update(bit=0), "flag bits"),
    (lambda d: d["parameters"][1].update(name="MAX_WIDTH"), "twice"),
    (lambda d: d["registers"][2]["fields"][0].pop("min"), "min"),
])
def test_an_inconsistent_table_is_refused(edit, match: str) -> None:
    with pytest.raises(FormatsTableError, match=match):
        parse_table(mutated(edit))


# ------------------------------------------------------------------------------------------ generators
def test_c_header_compiles_and_carries_every_value(tmp_path: Path) -> None:
    (tmp_path / "pfcw_formats.h").write_text(c_header())
    status = {f"STREAM_{c.name}" for c in TABLE.stream_status}
    asserts = [f'_Static_assert(PFCW_{n} == {v}u, "{n}");' for n, v in expected_symbols().items()
               if n not in status]
    asserts += [f'_Static_assert((int)PFCW_STREAM_{c.name} == {c.value}, "{c.name}");'
                for c in TABLE.stream_status]
    asserts += [f'_Static_assert((long long)PFCW_{n} == {v}LL, "{n}");' for n, v in expected_dsp_symbols().items()]
    src = '#include "pfcw_formats.h"\n#include "pfcw_formats.h"\n' + "\n".join(asserts) + \
        "\nint main(void) { pfcw_stream_status_t s = PFCW_STREAM_OK; return (int)s; }\n"
    (tmp_path / "t.c").write_text(src)
    r = subprocess.run(["gcc", "-Wall", "-Wextra", "-Werror", "-pedantic", "-std=c11", "t.c", "-o", "t"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert subprocess.run([str(tmp_path / "t")]).returncode == 0


def test_verilog_include_is_accepted_and_carries_every_value(tmp_path: Path) -> None:
    (tmp_path / "pl_params.vh").write_text(verilog_include())
    checks = "\n".join(f'    if (PL_{n} !== 32\'d{v}) begin $display("MISMATCH {n}"); bad = bad + 1; end'
                       for n, v in expected_symbols().items())
    # two modules including it: the include must work per module (no guard swallowing the second copy)
    src = ("`default_nettype none\nmodule other;\n`include \"pl_params.vh\"\nendmodule\n"
           "module t;\n`include \"pl_params.vh\"\n  integer bad;\n  other u_other();\n  initial begin\n"
           f"    bad = 0;\n{checks}\n    if (bad == 0) $display(\"ALL_OK\");\n"
           "    $finish;\n  end\nendmodule\n")
    (tmp_path / "t.v").write_text(src)
    r = subprocess.run(["iverilog", "-g2005", "-Wall", "-s", "t", "-o", "t.vvp", "t.v"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 0 and not r.stderr.strip(), r.stderr
    run = subprocess.run(["vvp", "-n", "t.vvp"], cwd=tmp_path, capture_output=True, text=True)
    assert "ALL_OK" in run.stdout, run.stdout


def test_python_constants_equal_the_table() -> None:
    ns: dict[str, object] = {}
    exec(compile(python_constants(), "pfcw_formats.py", "exec"), ns)
    got = {k: v for k, v in ns.items() if k.isupper()}
    assert got == expected_symbols() | expected_dsp_symbols()


# ------------------------------------------------------------------------------------------ DSP fragments
def test_a_dsp_fragment_reaches_c_and_python_but_not_verilog(tmp_path: Path) -> None:
    t = sample_table(tmp_path, SAMPLE_FRAGMENT)
    assert t.q("RANGE_Q16").frac_bits == 16 and t.const("SAMPLE_MAX_TRACKS") == 8
    assert t.enum("sample_status").value("degenerate") == 3 and t.message("own_speed").bytes == 8
    (tmp_path / "pfcw_formats.h").write_text(c_header(t))
    asserts = "\n".join(f'_Static_assert((long long)PFCW_{n} == {v}, "{n}");'
                        for n, v in expected_dsp_symbols(t).items())
    src = ('#include "pfcw_formats.h"\n' + asserts +
           "\nint main(void) { pfcw_sample_status_t s = PFCW_SAMPLE_STATUS_DEGENERATE; return (int)s - 3; }\n")
    (tmp_path / "t.c").write_text(src)
    r = subprocess.run(["gcc", "-Wall", "-Wextra", "-Werror", "-pedantic", "-std=c11", "t.c", "-o", "t"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert subprocess.run([str(tmp_path / "t")]).returncode == 0
    ns: dict[str, object] = {}
    exec(compile(python_constants(t), "pfcw_formats.py", "exec"), ns)
    assert ns["SAMPLE_STATUS_DEGENERATE"] == 3 and ns["MSG_OWN_SPEED_YAW_RATE_OFFSET"] == 4
    assert "RANGE_Q16" not in verilog_include(t) and "SAMPLE" not in verilog_include(t)


@pytest.mark.parametrize(("frag", "match"), [
    ({"registers": []}, "only"),  # registers belong in table.yaml
    ({"enums": [{"name": "e", "meaning": "m", "values": [{"name": "a", "value": 0, "meaning": ""},
                                                         {"name": "b", "value": 0, "meaning": ""}]}]}, "twice"),
    ({"messages": [{"name": "m", "meaning": "", "bytes": 8, "fields": [
        {"name": "a", "offset": 0, "type": "s16", "meaning": ""},
        {"name": "b", "offset": 4, "type": "s32", "meaning": ""}]}]}, "expected 2"),  # a gap
    ({"q_formats": [{"name": "X", "type": "s32", "frac_bits": 32, "unit": "", "meaning": ""}]}, "frac_bits"),
])
def test_an_inconsistent_fragment_is_refused(tmp_path: Path, frag: dict, match: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(FormatsTableError, match=match):
        sample_table(tmp_path, frag)


def test_names_are_unique_across_fragments(tmp_path: Path) -> None:
    with pytest.raises(FormatsTableError, match="twice"):
        sample_table(tmp_path, SAMPLE_FRAGMENT, {"dsp_constants": SAMPLE_FRAGMENT["dsp_constants"]})


def test_markdown_lists_every_field() -> None:
    regs = registers_markdown()
    for f in TABLE.fields:
        assert f"`{f.name}`" in regs
    rec = record_layout_markdown()
    for f in TABLE.stream.header + TABLE.stream.record + TABLE.stream.trailer:
        assert f"| {f.offset} | `{f.name}` | {f.type} |" in rec


@pytest.mark.parametrize("doc", sorted(DOC_SECTIONS))
def test_docs_hold_the_current_generated_tables(doc: str) -> None:
    name, fn = DOC_SECTIONS[doc]
    text = (DOCS / doc).read_text(encoding="utf-8")
    assert splice(text, name, fn()) == text, f"docs/{doc} is stale: run python -m golden.formats.generate " \
                                             f"OUT --docs docs"


def test_main_writes_all_outputs(tmp_path: Path) -> None:
    written = main(tmp_path / "gen")
    assert sorted(p.name for p in written) == sorted(
        ["pfcw_formats.h", "pl_params.vh", "pfcw_formats.py", "registers.md", "record-layout.md",
         "dsp-formats.md"])
    assert (tmp_path / "gen" / "pfcw_formats.h").read_text() == c_header()

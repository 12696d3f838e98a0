"""Generators: the formats table as a C header, a Verilog include, a Python module and Markdown tables.

Each function returns text; main(outdir) writes them all into one folder (the lead decides where they are
copied: firmware/include/, rtl/, docs/). The docs hold the Markdown between marker comments, refreshed by
`update_docs(docs_dir)`, so a test can check they still match the table.

    python -m golden.formats.generate OUTDIR [--docs DOCS_DIR]
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from golden.formats import TABLE, FormatsTable, StreamField

_BANNER = "Generated from golden/formats/table.yaml by golden/formats/generate.py; do not edit."
_BLOCK_PREFIX = {"header": "HDR", "record": "REC", "trailer": "TRL"}


def _sym(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]", "_", name).upper()


def _stream_blocks(t: FormatsTable) -> list[tuple[str, tuple[StreamField, ...], int]]:
    s = t.stream
    return [("header", s.header, s.header_bytes), ("record", s.record, s.record_bytes),
            ("trailer", s.trailer, s.trailer_bytes)]


def constants(t: FormatsTable = TABLE) -> list[tuple[str, int, str]]:
    """Every named number of the table as (symbol without prefix, value, comment), in table order.

    The C, Verilog and Python generators all print this one list, so they carry the same symbols."""
    out: list[tuple[str, int, str]] = [("TABLE_VERSION", t.table_version, "formats table version")]
    out += [(p.name, p.value, p.meaning) for p in t.parameters]
    for r in t.registers:
        out.append((f"REG_{r.name}_OFFSET", r.offset, f"{r.name}: {r.meaning}"))
        out.append((f"REG_{r.name}_RESET", r.reset_word, f"{r.name} reset word"))
        for f in r.fields:
            n = _sym(f.name)
            out += [(f"{n}_LSB", f.lsb, f"{r.name}[{f.msb}:{f.lsb}] {f.name} ({f.access}): {f.meaning}"),
                    (f"{n}_WIDTH", f.width, ""), (f"{n}_MASK", f.mask, ""), (f"{n}_RESET", f.reset, ""),
                    (f"{n}_MIN", f.min, ""), (f"{n}_MAX", f.max, "")]
    s = t.stream
    out += [("STREAM_VERSION", s.version, "record stream version"),
            ("STREAM_MAGIC", s.magic, "header magic, bytes 'PFCL'"),
            ("STREAM_TRAILER_MAGIC", s.trailer_magic, "trailer magic, bytes 'PFCE'")]
    for block, flds, size in _stream_blocks(t):
        p = _BLOCK_PREFIX[block]
        out.append((f"{p}_BYTES", size, f"bytes in the {block}"))
        for f in flds:
            out += [(f"{p}_{_sym(f.name)}_OFFSET", f.offset, f"{block} {f.name} ({f.type}): {f.meaning}"),
                    (f"{p}_{_sym(f.name)}_SIZE", f.size, "")]
    out += [(f"FLAG_{f.name}", 1 << f.bit, f"header flag bit {f.bit}: {f.meaning}") for f in t.flags]
    out += [(f"STREAM_{c.name}", c.value, f"stream status: {c.meaning}") for c in t.stream_status]
    _check_symbols(out + dsp_constants(t))
    return out


def dsp_constants(t: FormatsTable = TABLE) -> list[tuple[str, int, str]]:
    """The DSP side's named numbers (Q formats, sizes, message layouts; enums separately): C and Python only,
    the FPGA has no use for them."""
    out: list[tuple[str, int, str]] = []
    for q in t.q_formats:
        out += [(f"Q_{_sym(q.name)}_FRAC_BITS", q.frac_bits, f"{q.type}, unit {q.unit}: {q.meaning}"),
                (f"Q_{_sym(q.name)}_ONE", 1 << q.frac_bits, "")]
    out += [(_sym(c.name), c.value, c.meaning) for c in t.dsp_constants]
    for m in t.messages:
        n = _sym(m.name)
        out.append((f"MSG_{n}_BYTES", m.bytes, f"message {m.name}: {m.meaning}"))
        for f in m.fields:
            out += [(f"MSG_{n}_{_sym(f.name)}_OFFSET", f.offset, f"{m.name} {f.name} ({f.type}): {f.meaning}"),
                    (f"MSG_{n}_{_sym(f.name)}_SIZE", f.size, "")]
    return out


def enum_constants(t: FormatsTable = TABLE) -> list[tuple[str, int, str]]:
    """Every enum value as (ENUM_VALUE, value, meaning), the names the C enums and Python constants use."""
    return [(f"{_sym(e.name)}_{_sym(v.name)}", v.value, v.meaning) for e in t.enums for v in e.values]


def _check_symbols(out: list[tuple[str, int, str]]) -> None:
    names = [n for n, _, _ in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"formats table gives clashing generated symbols {dup}; rename the entries")


def _c_comment(text: str) -> str:
    return text.replace("*/", "* /")


def c_header(t: FormatsTable = TABLE) -> str:
    """C11 header: PFCW_* macros (every value UINT32_C / UINT64_C typed) and the stream status enum."""
    lines = [f"/* {_BANNER} */", "#ifndef PFCW_FORMATS_H", "#define PFCW_FORMATS_H", "",
             "#include <stdint.h>", ""]
    status = {f"STREAM_{c.name}" for c in t.stream_status}
    for name, value, comment in constants(t):
        if name in status:
            continue  # the enum below carries the status codes
        if comment:
            lines.append(f"/* {_c_comment(comment)} */")
        ctor = "UINT32_C" if value < 1 << 32 else "UINT64_C"
        lines.append(f"#define PFCW_{name} {ctor}({value:#x})" if name.endswith(("_MASK", "_MAGIC", "_RESET"))
                     else f"#define PFCW_{name} {ctor}({value})")
    lines += ["", "/* Stream decoder status; golden raises StreamError with the same codes. */",
              "typedef enum pfcw_stream_status {"]
    lines += [f"    PFCW_STREAM_{c.name} = {c.value}," for c in t.stream_status]
    lines += ["} pfcw_stream_status_t;", ""]
    _check_symbols(constants(t) + dsp_constants(t) + enum_constants(t))
    if t.q_formats or t.dsp_constants or t.messages:
        lines += ["/* ---- DSP side: fixed-point formats, sizes, link messages (golden/formats/dsp/) ---- */"]
    for name, value, comment in dsp_constants(t):
        if comment:
            lines.append(f"/* {_c_comment(comment)} */")
        lines.append(f"#define PFCW_{name} {'UINT32_C' if value < 1 << 32 else 'UINT64_C'}({value})")
    for e in t.enums:
        lines += ["", f"/* {_c_comment(e.meaning)} */", f"typedef enum pfcw_{e.name} {{"]
        lines += [f"    PFCW_{_sym(e.name)}_{_sym(v.name)} = {v.value}, /* {_c_comment(v.meaning)} */"
                  for v in e.values]
        lines.append(f"}} pfcw_{e.name}_t;")
    lines += ["", "#endif /* PFCW_FORMATS_H */", ""]
    return "\n".join(lines)


def verilog_include(t: FormatsTable = TABLE) -> str:
    """Verilog-2005 `localparam`s, for `include inside a module body (no include guard on purpose: every
    module that includes it needs its own copy of the localparams)."""
    lines = [f"// {_BANNER}", "// Include inside a module body: localparams are module scoped.", ""]
    for name, value, comment in constants(t):
        if comment:
            lines.append(f"// {comment}")
        if value >= 1 << 32:
            raise ValueError(f"{name} = {value} does not fit 32 bits for Verilog")
        if name.endswith(("_MASK", "_MAGIC", "_RESET")):
            lines.append(f"localparam [31:0] PL_{name} = 32'h{value:08X};")
        else:
            lines.append(f"localparam [31:0] PL_{name} = 32'd{value};")
    return "\n".join(lines) + "\n"


def python_constants(t: FormatsTable = TABLE) -> str:
    """A Python module of plain int constants, for consumers that must not parse YAML."""
    lines = [f'"""{_BANNER}"""', "", "from __future__ import annotations", ""]
    for name, value, comment in constants(t) + dsp_constants(t) + enum_constants(t):
        lit = f"{value:#x}" if name.endswith(("_MASK", "_MAGIC", "_RESET")) else str(value)
        lines.append(f"{name} = {lit}" + (f"  # {comment}" if comment and len(comment) < 80 else ""))
    return "\n".join(lines) + "\n"


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def registers_markdown(t: FormatsTable = TABLE) -> str:
    rows = ["| offset | register | bits | field | access | reset | valid | meaning |",
            "|---|---|---|---|---|---|---|---|"]
    for r in t.registers:
        for f in r.fields:
            bits = f"[{f.msb}:{f.lsb}]" if f.width > 1 else f"[{f.lsb}]"
            rows.append(f"| {r.offset:#06x} | {r.name} | {bits} | `{f.name}` | {f.access} | {f.reset} | "
                        f"{f.min}..{f.max} | {_md(f.meaning)} |")
    params = ["| parameter | value | meaning |", "|---|---|---|"]
    params += [f"| `{p.name}` | {p.value} | {_md(p.meaning)} |" for p in t.parameters]
    return "\n".join(rows) + "\n\nStage parameters (fixed at synthesis):\n\n" + "\n".join(params) + "\n"


def record_layout_markdown(t: FormatsTable = TABLE) -> str:
    s = t.stream
    parts = [f"Stream version {s.version}; header magic {s.magic:#010x}, "
             f"trailer magic {s.trailer_magic:#010x};"
             f" CRC: {s.crc}.\n"]
    for block, flds, size in _stream_blocks(t):
        parts.append(f"{block.capitalize()} ({size} bytes):\n")
        rows = ["| offset | field | type | meaning |", "|---|---|---|---|"]
        rows += [f"| {f.offset} | `{f.name}` | {f.type} | {_md(f.meaning)} |" for f in flds]
        parts.append("\n".join(rows) + "\n")
    flags = ["| bit | flag | meaning |", "|---|---|---|"]
    flags += [f"| {f.bit} | `{f.name}` | {_md(f.meaning)} |" for f in t.flags]
    status = ["| code | status | meaning |", "|---|---|---|"]
    status += [f"| {c.value} | `{c.name}` | {_md(c.meaning)} |" for c in t.stream_status]
    parts += ["Header flags:\n", "\n".join(flags) + "\n", "Stream status codes:\n", "\n".join(status) + "\n"]
    return "\n".join(parts)


def dsp_formats_markdown(t: FormatsTable = TABLE) -> str:
    """The DSP fragments as tables: Q formats, sizes, enums, messages."""
    parts = []
    qf = ["| format | type | fractional bits | unit | meaning |", "|---|---|---|---|---|"]
    qf += [f"| `{q.name}` | {q.type} | {q.frac_bits} | {q.unit} | {_md(q.meaning)} |" for q in t.q_formats]
    parts += ["Fixed-point formats (value = stored integer / 2^fractional bits):\n", "\n".join(qf) + "\n"]
    if t.dsp_constants:
        cs = ["| constant | value | meaning |", "|---|---|---|"]
        cs += [f"| `{c.name}` | {c.value} | {_md(c.meaning)} |" for c in t.dsp_constants]
        parts += ["Sizes and limits:\n", "\n".join(cs) + "\n"]
    for e in t.enums:
        rows = ["| value | name | meaning |", "|---|---|---|"]
        rows += [f"| {v.value} | `{v.name}` | {_md(v.meaning)} |" for v in e.values]
        parts += [f"Enum `pfcw_{e.name}_t`: {_md(e.meaning)}\n", "\n".join(rows) + "\n"]
    for m in t.messages:
        rows = ["| offset | field | type | meaning |", "|---|---|---|---|"]
        rows += [f"| {f.offset} | `{f.name}` | {f.type} | {_md(f.meaning)} |" for f in m.fields]
        parts += [f"Message `{m.name}` ({m.bytes} bytes, little-endian): {_md(m.meaning)}\n", "\n".join(rows) + "\n"]
    return "\n".join(parts)


DOC_SECTIONS = {"registers.md": ("registers", registers_markdown),
                "record-layout.md": ("record-layout", record_layout_markdown),
                "dsp-formats.md": ("dsp-formats", dsp_formats_markdown)}


def _markers(name: str) -> tuple[str, str]:
    return (f"<!-- generated:{name} begin (golden/formats/generate.py) -->", f"<!-- generated:{name} end -->")


def splice(doc: str, name: str, generated: str) -> str:
    """doc with the text between the `name` markers replaced by `generated`."""
    begin, end = _markers(name)
    i, j = doc.find(begin), doc.find(end)
    if i < 0 or j < i:
        raise ValueError(f"document has no '{begin}' ... '{end}' markers; add them where the table goes")
    return doc[:i + len(begin)] + "\n" + generated + doc[j:]


def update_docs(docs_dir: str | Path) -> list[Path]:
    """Refresh the generated tables inside docs/registers.md and docs/record-layout.md."""
    written = []
    for fname, (name, fn) in DOC_SECTIONS.items():
        p = Path(docs_dir) / fname
        p.write_text(splice(p.read_text(encoding="utf-8"), name, fn()), encoding="utf-8")
        written.append(p)
    return written


def main(outdir: str | Path, docs_dir: str | Path | None = None) -> list[Path]:
    """Write pfcw_formats.h, pl_params.vh, pfcw_formats.py, registers.md, record-layout.md into outdir."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    files = {"pfcw_formats.h": c_header(), "pl_params.vh": verilog_include(),
             "pfcw_formats.py": python_constants(),
             "registers.md": registers_markdown(), "record-layout.md": record_layout_markdown(),
             "dsp-formats.md": dsp_formats_markdown()}
    written = []
    for name, text in files.items():
        (out / name).write_text(text, encoding="utf-8")
        written.append(out / name)
    if docs_dir is not None:
        written += update_docs(docs_dir)
    return written


def cli(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description="C, Verilog, Python and Markdown from the formats table")
    ap.add_argument("outdir")
    ap.add_argument("--docs", help="also refresh the tables in DOCS/registers.md and DOCS/record-layout.md")
    a = ap.parse_args(argv)
    for p in main(a.outdir, a.docs):
        print(p)


if __name__ == "__main__":
    cli()

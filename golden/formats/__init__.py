"""The one formats table (table.yaml beside this file, plus the DSP fragments in dsp/), loaded, checked, typed.

Everything that two layers must agree on lives in the table: stage parameters, register fields, the
FPGA -> DSP record stream, flag bits, stream status codes, and the DSP side's fixed-point formats, status
enums, buffer sizes and link message layouts. golden reads it here; generate.py turns it into C, Verilog,
Python and Markdown so the layers cannot drift.

The DSP part is split into one fragment per firmware module (dsp/<module>.yaml, read in name order) so
each module's formats sit beside each other; a fragment may hold the lists `q_formats`, `enums`,
`dsp_constants` and `messages`, which are appended to the table's own. One table all the same: names are
checked unique across every file.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import yaml

TABLE_PATH = Path(__file__).with_name("table.yaml")
DSP_DIR = Path(__file__).with_name("dsp")
_FRAGMENT_KEYS = ("q_formats", "enums", "dsp_constants", "messages")

_TYPE_BYTES = {"u8": 1, "u16": 2, "u32": 4, "u64": 8, "s8": 1, "s16": 2, "s32": 4, "s64": 8}


class FormatsTableError(ValueError):
    """The formats table is inconsistent; the message names the entry. Fix table.yaml."""


@dataclass(frozen=True)
class Parameter:
    name: str
    value: int
    meaning: str


@dataclass(frozen=True)
class RegisterField:
    name: str
    register: str
    offset: int  # byte address of the register word
    lsb: int
    width: int
    reset: int
    access: str  # "rw" or "ro"
    min: int
    max: int
    meaning: str

    @property
    def mask(self) -> int:
        """Mask of the field in its register word."""
        return ((1 << self.width) - 1) << self.lsb

    @property
    def msb(self) -> int:
        return self.lsb + self.width - 1


@dataclass(frozen=True)
class Register:
    name: str
    offset: int
    meaning: str
    fields: tuple[RegisterField, ...]
    # False for an rw register that is not configuration (FRAME_SIZE: golden takes the size from the frame
    # itself), so it stays out of the register image that LocatorConfig, HLS and the firmware share
    image: bool = True

    @property
    def access(self) -> str:
        return "rw" if any(f.access == "rw" for f in self.fields) else "ro"

    @property
    def reset_word(self) -> int:
        return sum(f.reset << f.lsb for f in self.fields)


@dataclass(frozen=True)
class StreamField:
    name: str
    block: str  # header, record or trailer
    offset: int
    type: str
    meaning: str

    @property
    def size(self) -> int:
        return _TYPE_BYTES[self.type]

    @property
    def signed(self) -> bool:
        return self.type.startswith("s")

    @property
    def struct_code(self) -> str:
        code = {1: "b", 2: "h", 4: "i", 8: "q"}[self.size]
        return code if self.signed else code.upper()


@dataclass(frozen=True)
class Flag:
    name: str
    bit: int
    meaning: str


@dataclass(frozen=True)
class StatusCode:
    name: str
    value: int
    meaning: str


@dataclass(frozen=True)
class QFormat:
    """A fixed-point format: value = stored integer / 2^frac_bits, stored as `type`."""

    name: str
    type: str
    frac_bits: int
    unit: str
    meaning: str


@dataclass(frozen=True)
class EnumValue:
    name: str
    value: int
    meaning: str


@dataclass(frozen=True)
class EnumDef:
    """A status or kind enum shared by C (typedef enum pfcw_<name>) and golden (TABLE.enum(name))."""

    name: str
    meaning: str
    values: tuple[EnumValue, ...]

    def value(self, name: str) -> int:
        for v in self.values:
            if v.name == name:
                return v.value
        raise KeyError(f"enum {self.name} has no value {name!r}")


@dataclass(frozen=True)
class Constant:
    """A DSP-side size or limit (buffer depths, counts): C macro PFCW_<name>, golden TABLE.const(name)."""

    name: str
    value: int
    meaning: str


@dataclass(frozen=True)
class Message:
    """A fixed-layout little-endian message (FPGA/host -> DSP link payloads), fields contiguous and aligned."""

    name: str
    meaning: str
    fields: tuple[StreamField, ...]
    bytes: int


@dataclass(frozen=True)
class Stream:
    version: int
    magic: int
    trailer_magic: int
    crc: str
    header: tuple[StreamField, ...]
    record: tuple[StreamField, ...]
    trailer: tuple[StreamField, ...]
    header_bytes: int
    record_bytes: int
    trailer_bytes: int


@dataclass(frozen=True)
class FormatsTable:
    table_version: int
    parameters: tuple[Parameter, ...]
    registers: tuple[Register, ...]
    stream: Stream
    flags: tuple[Flag, ...]
    stream_status: tuple[StatusCode, ...]
    q_formats: tuple[QFormat, ...]
    enums: tuple[EnumDef, ...] = ()
    dsp_constants: tuple[Constant, ...] = ()
    messages: tuple[Message, ...] = ()

    def q(self, name: str) -> QFormat:
        for f in self.q_formats:
            if f.name == name:
                return f
        raise KeyError(f"no Q format {name!r} in the formats table")

    def enum(self, name: str) -> EnumDef:
        for e in self.enums:
            if e.name == name:
                return e
        raise KeyError(f"no enum {name!r} in the formats table")

    def const(self, name: str) -> int:
        for c in self.dsp_constants:
            if c.name == name:
                return c.value
        raise KeyError(f"no DSP constant {name!r} in the formats table")

    def message(self, name: str) -> Message:
        for m in self.messages:
            if m.name == name:
                return m
        raise KeyError(f"no message {name!r} in the formats table")

    def param(self, name: str) -> int:
        for p in self.parameters:
            if p.name == name:
                return p.value
        raise KeyError(f"no parameter {name!r} in the formats table")

    @property
    def params(self) -> dict[str, int]:
        return {p.name: p.value for p in self.parameters}

    @property
    def fields(self) -> tuple[RegisterField, ...]:
        return tuple(f for r in self.registers for f in r.fields)

    @property
    def rw_fields(self) -> tuple[RegisterField, ...]:
        """The rw fields of the register image (registers with image: false are left out)."""
        return tuple(f for r in self.registers if r.image for f in r.fields if f.access == "rw")

    @property
    def rw_registers(self) -> tuple[Register, ...]:
        """The rw registers of the register image, i.e. LocatorConfig's words."""
        return tuple(r for r in self.registers if r.access == "rw" and r.image)

    def field(self, name: str) -> RegisterField:
        for f in self.fields:
            if f.name == name:
                return f
        raise KeyError(f"no register field {name!r} in the formats table")

    def flag_mask(self, name: str) -> int:
        for f in self.flags:
            if f.name == name:
                return 1 << f.bit
        raise KeyError(f"no flag {name!r} in the formats table")


def _need(d: Any, key: str, kind: type | tuple[type, ...], where: str) -> Any:
    if not isinstance(d, dict) or key not in d:
        raise FormatsTableError(f"{where}: missing '{key}'")
    v = d[key]
    if not isinstance(v, kind) or (kind is int and isinstance(v, bool)):
        raise FormatsTableError(f"{where}.{key}: expected {kind}, got {v!r}")
    return v


def _entry(d: Any, where: str, spec: dict[str, type]) -> dict[str, Any]:
    return {k: _need(d, k, t, where) for k, t in spec.items()}


def _items(data: Any, key: str, where: str, spec: dict[str, type]) -> list[dict[str, Any]]:
    return [_entry(d, f"{key}[{i}]", spec) for i, d in enumerate(_need(data, key, list, where))]


def _stream_fields(s: dict[str, Any], block: str, where: str = "stream",
                   size_key: str | None = None) -> tuple[StreamField, ...]:
    size_key = size_key or f"{block}_bytes"
    size = _need(s, size_key, int, where)
    out = []
    pos = 0
    key = block if size_key.startswith(block) else "fields"
    for e in _items(s, key, where, {"name": str, "offset": int, "type": str, "meaning": str}):
        f = StreamField(e["name"], block, e["offset"], e["type"], e["meaning"])
        if f.type not in _TYPE_BYTES:
            raise FormatsTableError(f"{where}.{block}.{f.name}: unknown type {f.type!r}; use one of "
                                    f"{sorted(_TYPE_BYTES)}")
        # contiguous, naturally aligned fields: a C or DSP reader may then overlay a struct on a DMA buffer
        if f.offset != pos or f.offset % f.size:
            raise FormatsTableError(f"{where}.{block}.{f.name}: offset {f.offset}, expected {pos}, "
                                    f"aligned to {f.size}")
        pos += f.size
        out.append(f)
    if pos != size:
        raise FormatsTableError(f"{where}.{block}: fields cover {pos} bytes but {size_key} is {size}")
    return tuple(out)


def _enum(d: Any, where: str) -> EnumDef:
    e = _entry(d, where, {"name": str, "meaning": str})
    values = tuple(EnumValue(**v) for v in _items(d, "values", f"{where} ({e['name']})",
                                                  {"name": str, "value": int, "meaning": str}))
    _check_names_unique([v.name for v in values], f"enum {e['name']}")
    _check_names_unique([str(v.value) for v in values], f"enum {e['name']} values")
    return EnumDef(e["name"], e["meaning"], values)


def _message(d: Any, where: str) -> Message:
    e = _entry(d, where, {"name": str, "meaning": str, "bytes": int})
    return Message(e["name"], e["meaning"], _stream_fields(d, e["name"], f"{where} ({e['name']})", "bytes"),
                   e["bytes"])


def _check_names_unique(names: list[str], where: str) -> None:
    seen: set[str] = set()
    for n in names:
        if n in seen:
            raise FormatsTableError(f"{where}: name {n!r} appears twice")
        seen.add(n)


_FIELD_SPEC = {"name": str, "lsb": int, "width": int, "reset": int, "access": str, "min": int, "max": int,
               "meaning": str}


def _register(r: Any, where: str) -> Register:
    e = _entry(r, where, {"name": str, "offset": int, "meaning": str})
    if e["offset"] % 4:
        raise FormatsTableError(f"{where} ({e['name']}): offset {e['offset']:#x} is not word aligned")
    fields = []
    used = 0
    for d in _items(r, "fields", where, _FIELD_SPEC):
        f = RegisterField(register=e["name"], offset=e["offset"], **d)
        fw = f"register {e['name']} field {f.name}"
        if f.access not in ("rw", "ro"):
            raise FormatsTableError(f"{fw}: access must be rw or ro, got {f.access!r}")
        if f.width < 1 or f.lsb < 0 or f.msb > 31:
            raise FormatsTableError(f"{fw}: bits [{f.msb}:{f.lsb}] do not fit a 32-bit word")
        if used & f.mask:
            raise FormatsTableError(f"{fw}: overlaps another field of the register")
        used |= f.mask
        if not 0 <= f.min <= f.reset <= f.max < (1 << f.width):
            raise FormatsTableError(f"{fw}: need 0 <= min <= reset <= max < 2^width")
        fields.append(f)
    image = r.get("image", True)
    if not isinstance(image, bool):
        raise FormatsTableError(f"{where} ({e['name']}): image must be true or false, got {image!r}")
    return Register(e["name"], e["offset"], e["meaning"], tuple(fields), image)


def parse_table(data: Any) -> FormatsTable:
    """Build and check a FormatsTable from the parsed YAML mapping."""
    if not isinstance(data, dict):
        raise FormatsTableError("formats table: expected a mapping at the top level")
    params = tuple(Parameter(**e) for e in _items(data, "parameters", "table",
                                                  {"name": str, "value": int, "meaning": str}))
    regs = tuple(_register(r, f"registers[{i}]")
                 for i, r in enumerate(_need(data, "registers", list, "table")))
    s = _need(data, "stream", dict, "table")
    top = _entry(s, "stream", {"version": int, "magic": int, "trailer_magic": int, "crc": str})
    stream = Stream(**top, header=_stream_fields(s, "header"), record=_stream_fields(s, "record"),
                    trailer=_stream_fields(s, "trailer"), header_bytes=s["header_bytes"],
                    record_bytes=s["record_bytes"], trailer_bytes=s["trailer_bytes"])
    flags = tuple(Flag(**e)
                  for e in _items(data, "flags", "table", {"name": str, "bit": int, "meaning": str}))
    status = tuple(StatusCode(**e) for e in _items(data, "stream_status", "table",
                                                   {"name": str, "value": int, "meaning": str}))
    qf = tuple(QFormat(**e) for e in _items(data, "q_formats", "table",
                                            {"name": str, "type": str, "frac_bits": int, "unit": str,
                                             "meaning": str}))
    for q in qf:
        if q.type not in _TYPE_BYTES or not 0 <= q.frac_bits < 8 * _TYPE_BYTES[q.type]:
            raise FormatsTableError(f"q_formats {q.name}: need a known type and 0 <= frac_bits < its bits")
    enums = tuple(_enum(d, f"enums[{i}]") for i, d in enumerate(data.get("enums", [])))
    consts = tuple(Constant(**e) for e in _items(data, "dsp_constants", "table",
                                                 {"name": str, "value": int, "meaning": str})
                   ) if "dsp_constants" in data else ()
    msgs = tuple(_message(d, f"messages[{i}]") for i, d in enumerate(data.get("messages", [])))
    _check_names_unique([q.name for q in qf], "q_formats")
    _check_names_unique([e.name for e in enums], "enums")
    _check_names_unique([c.name for c in consts] + [p.name for p in params], "dsp_constants and parameters")
    _check_names_unique([m.name for m in msgs], "messages")
    _check_names_unique([p.name for p in params], "parameters")
    _check_names_unique([r.name for r in regs], "registers")
    _check_names_unique([f.name for r in regs for f in r.fields], "register fields")
    _check_names_unique([str(r.offset) for r in regs], "register offsets")
    _check_names_unique([f.name for f in flags], "flags")
    _check_names_unique([str(f.bit) for f in flags], "flag bits")
    _check_names_unique([c.name for c in status], "stream_status")
    _check_names_unique([str(c.value) for c in status], "stream_status values")
    if any(not 0 <= f.bit < 16 for f in flags):
        raise FormatsTableError("flags: every bit must fit the u16 header flags field")
    return FormatsTable(_need(data, "table_version", int, "table"), params, regs, stream, flags, status, qf,
                        enums, consts, msgs)


def merge_fragments(data: dict[str, Any], fragments: list[tuple[str, Any]]) -> dict[str, Any]:
    """table.yaml's mapping with each (file name, mapping) fragment's lists appended, in the order given."""
    out = dict(data)
    for fname, frag in fragments:
        if not isinstance(frag, dict):
            raise FormatsTableError(f"{fname}: expected a mapping at the top level")
        extra = sorted(set(frag) - set(_FRAGMENT_KEYS))
        if extra:
            raise FormatsTableError(f"{fname}: a DSP fragment may hold only {list(_FRAGMENT_KEYS)}, not {extra}")
        for k in _FRAGMENT_KEYS:
            if k in frag:
                if not isinstance(frag[k], list):
                    raise FormatsTableError(f"{fname}.{k}: expected a list")
                out[k] = list(out.get(k, [])) + frag[k]
    return out


@cache
def load_table(path: str | Path = TABLE_PATH, dsp_dir: str | Path | None = DSP_DIR) -> FormatsTable:
    """The parsed, checked table with its DSP fragments (cached: it is read once per process)."""
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    frags = []
    if dsp_dir is not None and Path(dsp_dir).is_dir():
        for f in sorted(Path(dsp_dir).glob("*.yaml")):
            with open(f, encoding="utf-8") as fh:
                frags.append((f"dsp/{f.name}", yaml.safe_load(fh)))
    return parse_table(merge_fragments(data, frags) if isinstance(data, dict) else data)


TABLE = load_table()

"""Flash and RAM use of the target build from `arm-none-eabi-size -A -d` and the linker script's MEMORY lengths,
and the worst-case stack depth from gcc's -fstack-usage files and the ELF's call graph.

    python sim/fw/size_report.py SECTIONS.txt LINKER.ld OUT.json OUT.txt

Flash = every section loaded from flash (vector table, code and constants, .data's initial values); SRAM =
.data + .bss (static), and the stack is what is left of SRAM above them (stack_bytes); CCM = the .ccm section (the
core-coupled 64 KB at 0x10000000, if the linker script has it: statics the firmware places there).
ram_static_bytes is SRAM + CCM.

The stack (stack_max_bytes) is a static bound, computed when pfcw.elf, pfcw.map and the objects' .su files are
beside SECTIONS.txt (the firmware Makefile builds the target with -fstack-usage):

- frames: each function's own stack, the larger of its .su line (the object that holds it comes from the map's
  .text.<function> input sections, so same-named static functions of two files are told apart) and the sum of
  every sp decrement in its body (push / stmdb / vpush, sub sp, [sp, #-n]! stores; counted once whichever paths
  reach them, so an upper bound): gcc's .su leaves out some (the sub sp #16 a function with a by-value struct
  argument starts with), and libgcc / newlib have no .su; a frame gcc calls dynamic, or sp minus a register, is
  reported as unbounded;
- calls: every bl / blx <label> and every branch whose target lies in another function (tail calls, counted
  as calls: a slight overestimate, never an underestimate) in `objdump -d` of the ELF;
- indirect calls (blx rN, bx rN other than lr, ldr pc not from sp): each may reach any address-taken function,
  i.e. one whose Thumb address appears as a data word in the image (literal pools, .data); the sites and that set
  are listed in the report (the app's cycle-counter callback, newlib's init-array walk);
- recursion (a cycle in the graph) makes the bound unbounded (reported);
- exceptions: entry from the reset vector (main's chain), plus the deepest configurable handler (SysTick, the
  IRQs: all at one priority, so they do not nest) and the deepest NMI / fault handler (which may preempt it),
  each with its exception frame: 8 words, or 26 with the FP context when the image has any VFP instruction,
  plus 4 bytes of 8-byte alignment.

stack_max_bytes = main's chain + those two handler chains; static + stack = ram_static_bytes + stack_max_bytes,
the figure against the 64 KB RAM budget. Standard library only (the firmware Makefile runs it with any python3);
the disassembler is $OBJDUMP, else $ARM + objdump, else arm-none-eabi-objdump.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

FLASH_SECTIONS = (".isr_vector", ".text", ".preinit_array", ".init_array", ".fini_array", ".ARM.exidx", ".data")
RAM_SECTIONS = (".data", ".bss")
CCM_SECTIONS = (".ccm",)
RAM_BUDGET = 64 * 1024  # the project's RAM budget (sim/fw/bench.py RAM_BUDGET)
FAULT_VECTORS = range(2, 7)  # NMI, HardFault, MemManage, BusFault, UsageFault: may preempt any other handler
EXC_FRAME, EXC_FRAME_FP, EXC_ALIGN = 32, 104, 4
# the deepest chain below each pipeline stage's entry (its own frame included), for planning the RAM
STAGE_FUNCTIONS = ("pfcw_app_process_frame", "pfcw_link_feed", "pfcw_rank_score", "pfcw_corners_extract",
                   "pfcw_classify_plate", "pfcw_pose_ippe", "pfcw_track_update", "pfcw_ttc_for_track",
                   "pfcw_warn_select_threat", "pfcw_warn_update", "pfcw_hmi_stream_update")


def memory_lengths(ld: str) -> dict[str, int]:
    out = {}
    for name, length in re.findall(r"^\s*(\w+)\s*\([^)]*\)\s*:\s*ORIGIN\s*=\s*\w+\s*,\s*LENGTH\s*=\s*(\d+)K", ld, re.M):
        out[name] = int(length) * 1024
    return out


def report(sections_txt: str, ld: str) -> dict[str, object]:
    sizes = {}
    for line in sections_txt.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[0].startswith(".") and parts[1].isdigit():
            sizes[parts[0]] = int(parts[1])
    mem = memory_lengths(ld)
    flash = sum(sizes.get(s, 0) for s in FLASH_SECTIONS)
    sram = sum(sizes.get(s, 0) for s in RAM_SECTIONS)
    ccm = sum(sizes.get(s, 0) for s in CCM_SECTIONS)
    return {"flash_bytes": flash, "flash_total": mem.get("FLASH", 0), "ram_static_bytes": sram + ccm,
            "sram_static_bytes": sram, "ccm_bytes": ccm, "ccm_total": mem.get("CCM", 0),
            "ram_total": mem.get("RAM", 0), "stack_bytes": mem.get("RAM", 0) - sram,
            "sections": {k: v for k, v in sizes.items() if k in FLASH_SECTIONS + RAM_SECTIONS + CCM_SECTIONS}}


# ---------------------------------------------------------------- worst-case stack

_FUNC = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
_INSN = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
_TARGET = re.compile(r"^([0-9a-f]+) <[^>]+>")
_MAP_SEC = re.compile(r"^ (\.text\.\S+)(?:\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+))?$")
_MAP_CONT = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$")
_REG = re.compile(r"^(?:r(\d+)|sb|sl|fp|ip|sp|lr|pc)$")


def _base(name: str) -> str:
    """A clone's name as gcc's .su spells it: prepare.constprop.0 -> prepare.constprop."""
    return re.sub(r"\.\d+$", "", name)


def _reglist_bytes(ops: str) -> int:
    """Bytes a push / stmdb / vpush register list stores."""
    m = re.search(r"\{([^}]*)\}", ops)
    if not m:
        return 0
    n = 0
    for item in m.group(1).split(","):
        item = item.strip()
        r = re.match(r"^([rds])(\d+)-[rds](\d+)$", item)
        if r:
            count, kind = int(r.group(3)) - int(r.group(2)) + 1, r.group(1)
        else:
            count, kind = 1, item[:1] if item[:1] in "ds" and item[1:].isdigit() else "r"
        n += count * (8 if kind == "d" else 4)
    return n


def _sp_decrements(insns: list[tuple[int, str, str]]) -> tuple[int, bool]:
    """(bytes, bounded): every decrement of sp in a function's body added up (push / stmdb sp! / vpush, sub sp
    #imm, a store with [sp, #-n]! writeback), for code without a .su line (libgcc, newlib): each is counted once
    whichever paths reach it, so the sum bounds the frame; sp minus a register is not bounded."""
    total = 0
    for _, mn, ops in insns:
        base = mn.split(".")[0]
        if base in ("push", "vpush") or (base in ("stmdb", "vstmdb", "stmfd") and ops.startswith("sp!")):
            total += _reglist_bytes(ops)
        elif base in ("sub", "subw") and re.match(r"^sp,\s*(?:sp,\s*)?#", ops):
            total += int(re.search(r"#(\d+)", ops).group(1))  # type: ignore[union-attr]
        elif base in ("sub", "subw") and ops.startswith("sp,"):
            return total, False
        else:
            w = re.search(r"\[sp,\s*#-(\d+)\]!", ops)
            if w and base.startswith("st"):
                total += int(w.group(1))
    return total, True


def _su_frames(tgt: Path) -> dict[tuple[str, str], tuple[int, bool]]:
    """(object stem, function) -> (bytes, bounded) from every .su beside the objects."""
    out: dict[tuple[str, str], tuple[int, bool]] = {}
    for su in sorted(tgt.glob("*/*.su")):
        for line in su.read_text().splitlines():
            parts = line.split("\t")
            if len(parts) < 3:
                continue
            name = parts[0].rsplit(":", 1)[-1]
            key = (su.stem, name)
            bytes_, bounded = int(parts[1]), parts[2].strip() == "static"
            old = out.get(key)
            out[key] = (max(bytes_, old[0]) if old else bytes_, bounded and (old[1] if old else True))
    return out


def _map_objects(map_text: str) -> dict[int, str]:
    """Function address -> the stem of the object it comes from (the map's .text.<function> input sections)."""
    out: dict[int, str] = {}
    lines = map_text.split("Linker script and memory map", 1)[-1].splitlines()
    for i, line in enumerate(lines):
        m = _MAP_SEC.match(line)
        if not m:
            continue
        addr, obj = (m.group(2), m.group(4)) if m.group(2) else (None, None)
        if addr is None and i + 1 < len(lines):
            c = _MAP_CONT.match(lines[i + 1])
            if c:
                addr, obj = c.group(1), c.group(3)
        if addr and obj and int(addr, 16) != 0:
            stem = Path(obj.split("(")[-1].rstrip(")")).stem
            out[int(addr, 16)] = stem
    return out


def _objdump() -> str:
    return os.environ.get("OBJDUMP") or os.environ.get("ARM", "arm-none-eabi-") + "objdump"


def stack_report(tgt: Path) -> dict[str, Any]:
    """The worst-case stack of tgt/pfcw.elf (see the module docstring); {} when the inputs are missing."""
    elf, mapf = tgt / "pfcw.elf", tgt / "pfcw.map"
    if not elf.is_file() or not mapf.is_file() or not list(tgt.glob("*/*.su")):
        return {}
    try:
        dis = subprocess.run([_objdump(), "-d", "--no-show-raw-insn", str(elf)], capture_output=True, text=True,
                             check=True).stdout
        vec = subprocess.run([_objdump(), "-s", "-j", ".isr_vector", str(elf)], capture_output=True, text=True,
                             check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return {}
    funcs: dict[int, str] = {}
    body: dict[int, list[tuple[int, str, str]]] = {}
    words: set[int] = set()
    cur = None
    for line in dis.splitlines():
        m = _FUNC.match(line)
        if m:
            cur = int(m.group(1), 16)
            funcs[cur] = m.group(2)
            body[cur] = []
            continue
        m = _INSN.match(line)
        if m and cur is not None:
            addr, mn, ops = int(m.group(1), 16), m.group(2), m.group(3).split("@")[0].strip()
            if mn == ".word":
                words.add(int(ops, 16))
            else:
                body[cur].append((addr, mn, ops))
    starts = sorted(funcs)

    def owner(addr: int) -> int | None:
        lo, hi = 0, len(starts) - 1
        best = None
        while lo <= hi:
            mid = (lo + hi) // 2
            if starts[mid] <= addr:
                best, lo = starts[mid], mid + 1
            else:
                hi = mid - 1
        return best

    su = _su_frames(tgt)
    objects = _map_objects(mapf.read_text())
    address_taken = sorted({w & ~1 for w in words if w & 1 and (w & ~1) in funcs})
    frame: dict[int, int] = {}
    unbounded: list[str] = []
    su_differs: list[str] = []
    edges: dict[int, set[int]] = {}
    indirect: list[dict[str, Any]] = []
    has_vfp = False
    for f, insns in body.items():
        name = funcs[f]
        key = (objects.get(f, ""), _base(name))
        dec, ok = _sp_decrements(insns)
        frame[f] = dec
        if key in su:
            su_bytes, su_ok = su[key]
            ok = ok and su_ok
            if su_bytes != dec:  # gcc leaves out e.g. the sub sp of a by-value struct's pretend args
                su_differs.append(f"{name}: su {su_bytes}, sp decrements {dec}")
            frame[f] = max(su_bytes, dec)
        if not ok:
            unbounded.append(name)
        out: set[int] = set()
        end = next((s for s in starts if s > f), 1 << 32)
        for addr, mn, ops in insns:
            base = mn.split(".")[0]
            if base.startswith("v"):  # every Thumb-2 mnemonic from v is a VFP one
                has_vfp = True
            t = _TARGET.match(ops)
            if base in ("bl", "blx") and t:
                g = owner(int(t.group(1), 16))
                if g is not None:
                    out.add(g)
            elif (base in ("blx", "bx") and _REG.match(ops) and ops != "lr") or (
                    base == "ldr" and ops.startswith("pc") and "[sp]" not in ops.replace(" ", "")):
                indirect.append({"function": name, "at": hex(addr), "insn": f"{mn} {ops}"})
                out.update(address_taken)
            elif (base.startswith("b") or base.startswith("cb")) and t:
                target = int(t.group(1), 16)
                if not f <= target < end:  # a branch into another function: a tail call
                    g = owner(target)
                    if g is not None:
                        out.add(g)
        out.discard(f)
        edges[f] = out

    depth: dict[int, int] = {}
    best_next: dict[int, int | None] = {}
    cycles: list[str] = []

    def visit(f: int, stack: list[int]) -> int:
        if f in depth:
            return depth[f]
        if f in stack:
            cycles.append(" -> ".join(funcs[g] for g in stack[stack.index(f):] + [f]))
            return 0
        stack.append(f)
        deepest, nxt = 0, None
        for g in sorted(edges.get(f, ())):
            d = visit(g, stack)
            if d > deepest:
                deepest, nxt = d, g
        stack.pop()
        depth[f] = frame.get(f, 0) + deepest
        best_next[f] = nxt
        return depth[f]

    def chain(f: int) -> list[str]:
        out, g = [], f
        while g is not None:
            out.append(f"{funcs[g]} ({frame.get(g, 0)})")
            g = best_next.get(g)
        return out

    vectors = []
    for line in vec.splitlines():
        parts = line.split()
        if len(parts) >= 2 and re.fullmatch(r"[0-9a-f]{7,8}", parts[0]):
            for w in parts[1:5]:
                if re.fullmatch(r"[0-9a-f]{8}", w):
                    vectors.append(int.from_bytes(bytes.fromhex(w), "little"))
    handlers = {i: v & ~1 for i, v in enumerate(vectors) if i >= 1 and v and (v & ~1) in funcs}
    if 1 not in handlers:
        return {}
    reset = handlers[1]
    exc = (EXC_FRAME_FP if has_vfp else EXC_FRAME) + EXC_ALIGN
    main_depth = visit(reset, [])

    def deepest_of(vs: list[int]) -> tuple[int, int | None]:
        best: tuple[int, int | None] = (0, None)
        for h in vs:
            d = exc + visit(h, [])
            if d > best[0]:
                best = (d, h)
        return best

    cfg = deepest_of(sorted({h for i, h in handlers.items() if i >= 7 and h != reset}))
    flt = deepest_of(sorted({h for i, h in handlers.items() if i in FAULT_VECTORS and h != reset}))
    by_name = {n: a for a, n in funcs.items()}
    stages = {n: visit(by_name[n], []) for n in STAGE_FUNCTIONS if n in by_name}
    bounded = not unbounded and not cycles
    return {"stack_max_bytes": main_depth + cfg[0] + flt[0] if bounded else None,
            "stack_main_bytes": main_depth, "stack_irq_bytes": cfg[0], "stack_fault_bytes": flt[0],
            "stack_exception_frame_bytes": exc, "stack_worst_chain": chain(reset),
            "stack_irq_chain": chain(cfg[1]) if cfg[1] is not None else [],
            "stack_fault_chain": chain(flt[1]) if flt[1] is not None else [],
            "stack_indirect_calls": indirect, "stack_address_taken": [funcs[a] for a in address_taken],
            "stack_unbounded": unbounded, "stack_recursion": cycles, "stack_stage_bytes": stages,
            "stack_su_differs": su_differs,
            "stack_method": "gcc -fstack-usage frames + objdump call graph (see sim/fw/size_report.py)"}


def text(r: dict[str, object]) -> str:
    f, ft, m, mt = r["flash_bytes"], r["flash_total"], r["ram_static_bytes"], r["ram_total"]
    assert isinstance(f, int) and isinstance(ft, int) and isinstance(m, int) and isinstance(mt, int)
    out = (f"pfcw.elf (STM32F405): flash {f} B of {ft} B ({100 * f / max(ft, 1):.1f} %), "
           f"RAM {m} B static (SRAM {r['sram_static_bytes']} B of {mt} B, CCM {r['ccm_bytes']} B), "
           f"stack {r['stack_bytes']} B\n")
    if "stack_max_bytes" in r:
        s = r["stack_max_bytes"]
        if isinstance(s, int):
            out += (f"stack worst case {s} B (main {r['stack_main_bytes']} B + interrupt {r['stack_irq_bytes']} B"
                    f" + fault {r['stack_fault_bytes']} B); static + stack {m + s} B of the {RAM_BUDGET} B RAM budget"
                    f" ({'within' if m + s < RAM_BUDGET else 'OVER'})\n")
        else:
            out += f"stack worst case unbounded: {r['stack_unbounded']} {r['stack_recursion']}\n"
    return out


def main(argv: list[str]) -> None:
    sections, ld, out_json, out_txt = argv
    r = report(Path(sections).read_text(), Path(ld).read_text())
    s = stack_report(Path(sections).parent)
    if s:
        r.update(s)
        if isinstance(s["stack_max_bytes"], int):
            r["ram_static_plus_stack_bytes"] = int(r["ram_static_bytes"]) + s["stack_max_bytes"]  # type: ignore
        r["ram_budget"] = RAM_BUDGET
    Path(out_json).write_text(json.dumps(r, indent=2) + "\n")
    Path(out_txt).write_text(text(r))


if __name__ == "__main__":
    main(sys.argv[1:])

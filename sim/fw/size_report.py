"""Flash and RAM use of the target build from `arm-none-eabi-size -A -d` and the linker script's MEMORY lengths.

    python sim/fw/size_report.py SECTIONS.txt LINKER.ld OUT.json OUT.txt

Flash = every section loaded from flash (vector table, code and constants, .data's initial values); SRAM =
.data + .bss (static), and the stack is what is left of SRAM above them; CCM = the .ccm section (the core-coupled
64 KB at 0x10000000, if the linker script has it: statics the firmware places there). ram_static_bytes is SRAM +
CCM, the figure the RAM budget counts. Standard library only (the firmware Makefile runs it with any python3).
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

FLASH_SECTIONS = (".isr_vector", ".text", ".preinit_array", ".init_array", ".fini_array", ".ARM.exidx", ".data")
RAM_SECTIONS = (".data", ".bss")
CCM_SECTIONS = (".ccm",)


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


def text(r: dict[str, object]) -> str:
    f, ft, m, mt = r["flash_bytes"], r["flash_total"], r["ram_static_bytes"], r["ram_total"]
    assert isinstance(f, int) and isinstance(ft, int) and isinstance(m, int) and isinstance(mt, int)
    return (f"pfcw.elf (STM32F405): flash {f} B of {ft} B ({100 * f / max(ft, 1):.1f} %), "
            f"RAM {m} B static (SRAM {r['sram_static_bytes']} B of {mt} B, CCM {r['ccm_bytes']} B), "
            f"stack {r['stack_bytes']} B\n")


def main(argv: list[str]) -> None:
    sections, ld, out_json, out_txt = argv
    r = report(Path(sections).read_text(), Path(ld).read_text())
    Path(out_json).write_text(json.dumps(r, indent=2) + "\n")
    Path(out_txt).write_text(text(r))


if __name__ == "__main__":
    main(sys.argv[1:])

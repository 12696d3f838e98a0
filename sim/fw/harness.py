"""Shared harnesses of the firmware tests (tests/test_fw_*.py).

- `declare`: argtypes and restype of a loaded libpfcw's functions from a table.
- `run_san_script`: a Python script driving the ASan + UBSan host build (firmware/Makefile host-san) in a child
  process, the sanitizer runtimes preloaded; any sanitizer report fails it.
- `case_main`, `px_case_table`, `c_array`, `run_case_table`: a case-table firmware for the Cortex-M4F: a C `main`
  that runs a loop body over `cases.inc` and reports `<TAG> mismatches=.. first=.. <key>=..` through semihosting
  (firmware/port/stm32f405/semihost.c), built with the target flags (firmware/Makefile TGT_CFLAGS) and run on
  QEMU's netduinoplus2 with -icount shift=0 (SysTick advances 0.168 per instruction at 168 MHz).
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sim.fw.host import FW_DIR, REPO, build

PORT_DIR = FW_DIR / "port" / "stm32f405"
MCU = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"]


def declare(lib: ctypes.CDLL, sig: dict[str, tuple[list[Any], Any]]) -> ctypes.CDLL:
    """Sets argtypes and restype of each named function (name -> (argtypes, restype)); returns `lib`."""
    for name, (args, res) in sig.items():
        f = getattr(lib, name)
        f.argtypes, f.restype = args, res
    return lib


# ---------------------------------------------------------------- sanitizers (host)

def _runtime(name: str) -> str:
    return subprocess.run(["gcc", f"-print-file-name={name}"], capture_output=True, text=True,
                          check=True).stdout.strip()


def run_san_script(script: str, timeout: float = 300) -> None:
    """Runs `script.format(root=<repo>, lib=<host-san libpfcw.so>)` under the sanitizer runtimes; it must exit 0,
    print `ok` last and leave no `runtime error` on stderr (AssertionError otherwise)."""
    lib = build("host-san")
    root = str(REPO)
    env = {**os.environ, "LD_PRELOAD": f"{_runtime('libasan.so')} {_runtime('libubsan.so')}",
           "ASAN_OPTIONS": "detect_leaks=0", "UBSAN_OPTIONS": "halt_on_error=1:print_stacktrace=1"}
    r = subprocess.run([sys.executable, "-c", script.format(root=root, lib=str(lib))], capture_output=True,
                       text=True, env=env, cwd=root, check=False, timeout=timeout)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok"), r.stdout[-2000:] + r.stderr[-4000:]
    assert "runtime error" not in r.stderr, r.stderr[-4000:]


# ---------------------------------------------------------------- case tables on the Cortex-M4F (QEMU)

def tools_missing() -> list[str]:
    return [t for t in ("qemu-system-arm", "arm-none-eabi-gcc") if shutil.which(t) is None]


def case_main(header: str, body: str, report: Sequence[tuple[str, str]], *, tag: str, decls: str = "",
              statics: str = "") -> str:
    """A `main` over `cases.inc` (N_CASES and the tables): `body` runs once a case (index `i`) and calls
    MISMATCH_IF(cond) on each check; then one semihosting line `<tag> mismatches=<bad> first=<first>` and
    `<key>=<C expression>` for each of `report`, and the exit code is 1 on any mismatch."""
    keys = ", ".join(f'"{k}"' for k in ("mismatches", "first", *(k for k, _ in report)))
    vals = ", ".join(("bad", "first", *(v for _, v in report)))
    return f"""#include <stdint.h>
#include <string.h>
#include "{header}"
#include "port.h"
#include "semihost.h"
#include "cases.inc"
#define MISMATCH_IF(cond)                  \\
    do {{                                   \\
        if (cond) {{                        \\
            bad++;                         \\
            first = first < i ? first : i; \\
        }}                                  \\
    }} while (0)
{statics}
int main(void)
{{
    pfcw_port_clock_init();
    pfcw_systick_init();
    uint32_t bad = 0, first = N_CASES;
    {decls}
    for (uint32_t i = 0; i < N_CASES; i++) {{
{body}
    }}
    static const char *const keys[] = {{{keys}}};
    const uint32_t vals[] = {{{vals}}};
    pfcw_semihost_report("{tag}", keys, vals, (uint32_t)(sizeof vals / sizeof vals[0]));
    pfcw_port_exit(bad != 0u);
}}
"""


def px_case_table(cases: Sequence[tuple[NDArray[np.uint8], Sequence[int], Sequence[int]]], n_args: int,
                  n_words: int) -> str:
    """cases.inc for (pixels, int32 arguments, int32 words wanted) cases: `case_t cases[N_CASES]` of
    {const uint8_t *px; int32_t a[n_args]; int32_t want[n_words];}."""
    parts, rows = [], []
    for i, (px, args, want) in enumerate(cases):
        parts.append(f"static const uint8_t px{i}[{px.size}] = {{{','.join(map(str, px.ravel().tolist()))}}};\n")
        rows.append(f"{{px{i}, {{{','.join(map(str, args))}}}, {{{','.join(map(str, want))}}}}}")
    return ("".join(parts) + f"#define N_CASES {len(cases)}u\n"
            + f"typedef struct {{ const uint8_t *px; int32_t a[{n_args}]; int32_t want[{n_words}]; }} case_t;\n"
            + "static const case_t cases[N_CASES] = {\n" + ",\n".join(rows) + "\n};\n")


def c_array(name: str, rows: NDArray[np.int64], ctype: str, width: int) -> str:
    """`static const <ctype> <name>[N_CASES][width]` of the rows."""
    body = ",\n".join("{" + ",".join(str(int(v)) for v in row) + "}" for row in rows)
    return f"static const {ctype} {name}[N_CASES][{width}] = {{\n{body}\n}};\n"


def run_case_table(tmp: Path, *, tag: str, main: str, cases: str, sources: Sequence[str],
                   std: str = "gnu11", timeout: float = 300) -> tuple[dict[str, str], int]:
    """Builds main.c + cases.inc in `tmp` with firmware/src/<sources>, the port (startup, port, semihost) and
    the target flags, runs it on QEMU; returns the report's fields (key -> value text) and QEMU's exit code."""
    (tmp / "cases.inc").write_text(cases)
    (tmp / "main.c").write_text(main)
    srcs = [FW_DIR / "src" / f for f in sources] + [PORT_DIR / f for f in ("startup.c", "port.c", "semihost.c")]
    elf = tmp / f"{tag.lower()}.elf"
    built = subprocess.run(["arm-none-eabi-gcc", *MCU, "-mgeneral-regs-only", "-O2", f"-std={std}",
                            "-ffunction-sections", "-fdata-sections", "-ffreestanding", "-Wall", "-Wextra", "-Werror",
                            f"-I{FW_DIR / 'include'}", f"-I{PORT_DIR}", f"-I{tmp}", *map(str, srcs),
                            str(tmp / "main.c"), "-nostartfiles", "--specs=nano.specs", "--specs=nosys.specs",
                            "-Wl,--gc-sections", f"-T{PORT_DIR / 'stm32f405.ld'}", "-Wl,--no-warn-rwx-segments",
                            "-o", str(elf)], capture_output=True, text=True, check=False)
    assert built.returncode == 0, built.stderr[-3000:]
    run = subprocess.run(["qemu-system-arm", "-M", "netduinoplus2", "-display", "none", "-monitor", "none",
                          "-serial", "null", "-kernel", str(elf), "-semihosting-config", "enable=on,target=native",
                          "-icount", "shift=0"], capture_output=True, text=True, check=False, timeout=timeout)
    out = run.stdout + run.stderr  # semihosting SYS_WRITE0 goes to one or the other by QEMU version
    line = next((ln[ln.index(tag):] for ln in out.splitlines() if tag in ln), "")
    assert line, f"no report from the firmware (exit {run.returncode}): {run.stdout[-500:]} {run.stderr[-500:]}"
    return dict(kv.split("=") for kv in line.split()[1:]), run.returncode

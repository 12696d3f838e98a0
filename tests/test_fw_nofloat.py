"""No floating point in the algorithm path: every firmware/src/*.c, built for the Cortex-M4F with the hard-float
ABI (where the compiler is free to use the FPU), has no FPU instruction (VFP mnemonics all start with "v":
vadd.f32, vmul, vcvt, vmov to or from s/d registers, vldr, vpush, vmrs, ...) and calls no soft-float or libm
helper (__aeabi_f*, __aeabi_d*, __aeabi_*2f/2d, __addsf3-style libgcc names, sqrt, floor, ...). A failure names
the file and the function. Skipped where arm-none-eabi-gcc is missing."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

from sim.fw.qemu import make_target

REPO = Path(__file__).resolve().parents[1]
OBJ = REPO / "build" / "fw" / "stm32f405" / "obj"

assert shutil.which("arm-none-eabi-gcc"), "arm-none-eabi-gcc missing: run make setup (tools/bootstrap.sh installs it)"

_FUNC = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")
_INSN = re.compile(r"^\s+[0-9a-f]+:\s+(?:[0-9a-f]{4}\s?){1,2}\s+(\S+)")
_RELOC = re.compile(r"^\s+[0-9a-f]+:\s+R_ARM_\w+\s+(\S+)")
_FLOAT_HELPER = re.compile(r"^(__aeabi_[fd]\w*|__aeabi_\w+2[fd](z)?|__aeabi_[ul]?[il]2[fd]|__\w+[sdt]f[23]|"
                           r"__float\w+|__fix\w+|__extendsfdf2|__truncdfsf2|"
                           r"(sqrt|floor|ceil|round|lround|fabs|sin|cos|tan|atan2?|exp|log|pow|fmod|hypot)f?)$")


def scan(objdump_text: str) -> list[tuple[str, str]]:
    """(function, offending instruction or helper) for every FP use in `objdump -dr` output."""
    bad, func = [], "?"
    for line in objdump_text.splitlines():
        m = _FUNC.match(line)
        if m:
            func = m.group(1)
            continue
        m = _RELOC.match(line)
        if m and _FLOAT_HELPER.match(m.group(1).split("+")[0]):
            bad.append((func, f"call {m.group(1)}"))
            continue
        m = _INSN.match(line)
        if m and m.group(1).startswith("v"):
            bad.append((func, m.group(1)))
    return bad


def _build() -> list[Path]:
    r = make_target("target-objs")
    assert r.returncode == 0, f"make -C firmware target-objs failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    sources = sorted((REPO / "firmware" / "src").glob("*.c"))
    return [OBJ / f"{s.stem}.o" for s in sources]


def test_algorithm_objects_have_no_floating_point() -> None:
    objs = _build()
    assert objs, "no firmware sources"
    problems = []
    for o in objs:
        text = subprocess.run(["arm-none-eabi-objdump", "-dr", str(o)], capture_output=True, text=True,
                              check=True).stdout
        problems += [f"{o.stem}.c: {fn}: {what}" for fn, what in scan(text)]
    assert not problems, "floating point in the algorithm path:\n" + "\n".join(problems[:50])


def test_the_scanner_sees_floating_point(tmp_path: Path) -> None:
    """The scan is only as good as its patterns: a file that does use float is caught, by function."""
    src = tmp_path / "f.c"
    src.write_text("float scale(float x) { return x * 1.5f; }\n"
                   "double twice(double x) { return x + x; }\n"
                   "int soft(int a) { return (int)((float)a * 0.5f); }\n")
    flags = ["-mcpu=cortex-m4", "-mthumb", "-O2", "-c"]
    hard, soft = tmp_path / "hard.o", tmp_path / "soft.o"
    subprocess.run(["arm-none-eabi-gcc", *flags, "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", str(src), "-o", str(hard)],
                   check=True)
    subprocess.run(["arm-none-eabi-gcc", *flags, "-mfloat-abi=soft", str(src), "-o", str(soft)], check=True)
    for o, want in ((hard, {"scale", "twice", "soft"}), (soft, {"scale", "twice", "soft"})):
        text = subprocess.run(["arm-none-eabi-objdump", "-dr", str(o)], capture_output=True, text=True,
                              check=True).stdout
        assert {fn for fn, _ in scan(text)} == want, scan(text)

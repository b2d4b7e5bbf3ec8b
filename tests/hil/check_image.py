#!/usr/bin/env python3
"""Checks a board image (ELF) for what a heap-free, exception-free firmware must not contain,
and against its memory budget.

Reads the symbol table with arm-none-eabi-nm and the section table with arm-none-eabi-objdump.
Fails (exit 1) when a heap or exception symbol appears (defined or referenced), when an unwind
or exception-table section is present, when flash or static RAM exceeds the budget, or when a
vector table entry does not point where the chip's manual says (--vector). Exits 77
(CTest: skipped) when the image has not been built, 1 under CI=true and scripts/test.sh.

--self-test compiles a probe that does use malloc, new and throw with the cross compiler and
checks that this checker reports each of them, and that linking it with the board link flags
fails for want of _sbrk: the check itself can fail.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

# Exact names: the allocator and its newlib reentrant forms, the heap growth hook, and the C++
# exception runtime.
FORBIDDEN_EXACT = {
    "malloc", "free", "calloc", "realloc", "memalign", "posix_memalign", "aligned_alloc",
    "_malloc_r", "_free_r", "_calloc_r", "_realloc_r", "_memalign_r", "_sbrk", "_sbrk_r",
    "__cxa_throw", "__cxa_allocate_exception", "__cxa_free_exception", "__cxa_begin_catch",
    "__cxa_end_catch", "__cxa_rethrow", "__cxa_call_unexpected", "__gxx_personality_v0",
    "__aeabi_unwind_cpp_pr0", "__aeabi_unwind_cpp_pr1", "__aeabi_unwind_cpp_pr2",
}
# Prefixes: every operator new / new[] (_Znw*, _Zna*), the unwinder (_Unwind_*).
FORBIDDEN_PREFIXES = ("_Znw", "_Zna", "_Unwind_")
# operator delete / delete[] appear because every class with a virtual destructor has a
# deleting destructor in its vtable. Allowed only as the board's own trap: defined in the image
# and tiny (it panics); libstdc++'s would call free(), which is forbidden above anyway.
DELETE_PREFIXES = ("_ZdlPv", "_ZdaPv")
DELETE_TRAP_MAX_BYTES = 16
FORBIDDEN_SECTIONS = (".ARM.exidx", ".ARM.extab", ".eh_frame", ".gcc_except_table", ".heap")
FLASH_SECTIONS = (".isr_vector", ".text", ".init_array", ".data")
RAM_SECTIONS = (".data", ".bss", ".noinit", ".stack")


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def symbol_violations(nm, path):
    """(name, why) for every forbidden symbol in the file's symbol table."""
    out = run([nm, "-S", path])
    found = []
    for line in out.splitlines():
        parts = line.split()
        # Defined with size: addr size type name; defined without size: addr type name;
        # undefined: U name.
        if len(parts) == 4:
            size, kind, name = int(parts[1], 16), parts[2], parts[3]
        elif len(parts) == 3:
            size, kind, name = None, parts[1], parts[2]
        elif len(parts) == 2:
            size, kind, name = None, parts[0], parts[1]
        else:
            continue
        if name in FORBIDDEN_EXACT or name.startswith(FORBIDDEN_PREFIXES):
            found.append((name, "heap or exception symbol (%s)" % kind))
        elif name.startswith(DELETE_PREFIXES):
            if kind in ("U", "w", "v") or size is None or size > DELETE_TRAP_MAX_BYTES:
                found.append((name, "operator delete that is not the board's trap (%s, size %s)" % (kind, size)))
    return found


def section_sizes(objdump, path):
    sizes = {}
    for line in run([objdump, "-h", path]).splitlines():
        m = re.match(r"\s*\d+\s+(\S+)\s+([0-9a-fA-F]+)\s", line)
        if m:
            sizes[m.group(1)] = int(m.group(2), 16)
    return sizes


def vector_problems(nm, objcopy, path, expected):
    """Checks the vector table: entry 0 is _estack, entry 1 dc_reset_handler, and every
    expected (exception number -> handler symbol) pair, Thumb bit set."""
    symbols = {}
    for line in run([nm, path]).splitlines():
        parts = line.split()
        if len(parts) == 3:
            symbols[parts[2]] = int(parts[0], 16)
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "vectors.bin")
        subprocess.run([objcopy, "-O", "binary", "--only-section=.isr_vector", path, raw], check=True)
        with open(raw, "rb") as f:
            blob = f.read()
    words = [int.from_bytes(blob[i:i + 4], "little") for i in range(0, len(blob) - 3, 4)]
    problems = []
    wanted = {0: ("_estack", 0), 1: ("dc_reset_handler", 1)}
    for number, name in expected.items():
        wanted[number] = (name, 1)
    for number, (name, thumb) in sorted(wanted.items()):
        if name not in symbols:
            problems.append("vector %d: symbol %s not in the image" % (number, name))
        elif number >= len(words):
            problems.append("vector %d: table has only %d entries" % (number, len(words)))
        elif words[number] != symbols[name] | thumb:
            problems.append("vector %d is 0x%08x, expected %s = 0x%08x" % (number, words[number], name,
                                                                           symbols[name] | thumb))
    if not problems:
        print("vector table: %d entries, %s" % (len(words), ", ".join(
            "%d=%s" % (n, v[0]) for n, v in sorted(wanted.items()))))
    return problems


def check_image(args):
    if not os.path.exists(args.elf):
        return missing("%s not built (build the board preset first: cmake --preset %s && cmake --build build/%s)"
                       % (args.elf, args.board, args.board))
    problems = ["symbol %s: %s" % v for v in symbol_violations(args.nm, args.elf)]
    sizes = section_sizes(args.objdump, args.elf)
    for name in sizes:
        if name.startswith(FORBIDDEN_SECTIONS):
            problems.append("section %s present (unwind/exception tables or heap)" % name)
    flash = sum(sizes.get(s, 0) for s in FLASH_SECTIONS)
    ram = sum(sizes.get(s, 0) for s in RAM_SECTIONS)
    print("%s: flash %d B (%.1f KiB), static RAM incl. stack %d B (%.1f KiB)"
          % (os.path.basename(args.elf), flash, flash / 1024, ram, ram / 1024))
    if ".text" not in sizes or flash == 0:
        problems.append("no .text section: not a board image?")
    if args.max_flash_kib is not None and flash > args.max_flash_kib * 1024:
        problems.append("flash %d B over the budget of %d KiB" % (flash, args.max_flash_kib))
    if args.max_ram_kib is not None and ram > args.max_ram_kib * 1024:
        problems.append("static RAM %d B over the budget of %d KiB" % (ram, args.max_ram_kib))
    if args.vector:
        expected = {}
        for item in args.vector:
            number, name = item.split("=", 1)
            expected[int(number)] = name
        problems += vector_problems(args.nm, args.objcopy, args.elf, expected)
    for p in problems:
        print("FAIL: " + p)
    if not problems:
        print("OK: no malloc/free/_sbrk/operator new/exception runtime, no unwind tables, within budget")
    return 1 if problems else 0


PROBE = r"""
#include <cstdlib>
struct Thing { int x; };
extern "C" void probe_entry() {}
void* volatile sink;  // keeps the compiler from eliding the allocations
int use_heap(int n) {
    void* p = std::malloc(static_cast<std::size_t>(n));
    sink = p;
    std::free(sink);
    Thing* t = new Thing{n};
    sink = t;
    if (n < 0) throw n;
    return n;
}
"""


def self_test(args):
    expected = {"malloc", "free", "__cxa_throw", "__cxa_allocate_exception"}
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "probe.cpp")
        obj = os.path.join(tmp, "probe.o")
        with open(src, "w") as f:
            f.write(PROBE)
        flags = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard", "-Os"]
        subprocess.run([args.cxx, *flags, "-c", src, "-o", obj], check=True)
        names = {name for name, _ in symbol_violations(args.nm, obj)}
        for want in sorted(expected):
            if want not in names:
                failures.append("checker missed %s in the probe" % want)
        if not any(n.startswith("_Znw") for n in names):
            failures.append("checker missed operator new in the probe")
        # The board link: newlib-nano, no startup files, no libnosys. malloc needs _sbrk, which
        # nothing provides, so the link must fail.
        link = subprocess.run([args.cxx, *flags, "-fno-exceptions", "--specs=nano.specs", "-nostartfiles",
                               "-Wl,--gc-sections", "-Wl,-e,probe_entry", "-Wl,--undefined=_Z8use_heapi",
                               obj, "-o", os.path.join(tmp, "probe.elf")],
                              capture_output=True, text=True)
        if link.returncode == 0:
            failures.append("a program using malloc linked with the board flags")
        elif "_sbrk" not in link.stderr:
            failures.append("link failed, but not for want of _sbrk:\n" + link.stderr)
        else:
            print("link with malloc fails as intended: " +
                  next(l for l in link.stderr.splitlines() if "_sbrk" in l).strip())
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print("OK: the checker reports %s and operator new; the board link refuses malloc"
              % ", ".join(sorted(expected)))
    return 1 if failures else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--nm", default="arm-none-eabi-nm")
    p.add_argument("--objdump", default="arm-none-eabi-objdump")
    p.add_argument("--cxx", default="arm-none-eabi-g++")
    p.add_argument("--objcopy", default="arm-none-eabi-objcopy")
    p.add_argument("--vector", action="append", metavar="N=SYMBOL",
                   help="exception number N (16 + IRQ) must point at SYMBOL; repeatable")
    p.add_argument("--board", default="<board>")
    p.add_argument("--max-flash-kib", type=int)
    p.add_argument("--max-ram-kib", type=int)
    p.add_argument("--self-test", action="store_true")
    p.add_argument("elf", nargs="?")
    args = p.parse_args()
    if args.self_test:
        return self_test(args)
    if not args.elf:
        p.error("an ELF image is required")
    return check_image(args)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Groups sources into clang-tidy units for scripts/tidy.sh: the sources that share their compile
flags (the host build's compile_commands.json, the source and its object file aside), in their
given order, N to a unit. Each unit is a generated OUTDIR/unit_K.cpp that includes its sources by
absolute path, with an entry of OUTDIR/compile_commands.json carrying the flags; the sources that
no entry names are listed in OUTDIR/alone.txt, to be checked on their own. Prints the units' paths.

usage: tidy_units.py COMPILE_COMMANDS OUTDIR N SOURCE..."""
import json
import os
import shlex
import sys


def flags_of(entry):
    """The entry's command without its source and its output: what decides how a source parses."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    kept, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a == "-o":
            skip = True
        elif os.path.normpath(os.path.join(entry["directory"], a)) != entry["file"] and a != "-c":
            kept.append(a)
    return kept


def main():
    database, outdir, n, sources = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    entries = {}
    for e in json.load(open(database)):
        e["file"] = os.path.normpath(os.path.join(e["directory"], e["file"]))
        entries[e["file"]] = e
    groups, alone = {}, []
    for s in sources:
        path = os.path.abspath(s)
        e = entries.get(path)
        if e is None:
            alone.append(s)
            continue
        key = json.dumps(flags_of(e))
        groups.setdefault(key, (e["directory"], []))[1].append(path)
    units, commands = [], []
    for key, (directory, paths) in groups.items():
        flags = json.loads(key)
        for k in range(0, len(paths), n):
            unit = os.path.join(outdir, "unit_%d.cpp" % len(units))
            with open(unit, "w") as f:
                f.writelines('#include "%s"\n' % p for p in paths[k:k + n])
            commands.append({"directory": directory, "file": unit,
                             "command": " ".join(shlex.quote(a) for a in flags + ["-c", unit])})
            units.append(unit)
    with open(os.path.join(outdir, "compile_commands.json"), "w") as f:
        json.dump(commands, f, indent=1)
    with open(os.path.join(outdir, "alone.txt"), "w") as f:
        f.writelines(s + "\n" for s in alone)
    print("\n".join(units))


if __name__ == "__main__":
    main()

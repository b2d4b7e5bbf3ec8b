#!/usr/bin/env python3
"""scripts/tidy_units.py on a hand-made compile database: sources with the same flags share units
of N in their given order, a source with other flags gets its own unit with its own flags, a
source no entry names is left to be checked alone, and each unit's command is its sources' flags."""
import json
import os
import shlex
import subprocess
import sys
import tempfile

script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "tidy_units.py")
with tempfile.TemporaryDirectory() as tmp:
    src = os.path.join(tmp, "src")
    os.makedirs(src)
    names = ["a.cpp", "b.cpp", "c.cpp", "d.cpp", "lonely.cpp"]
    for n in names:
        open(os.path.join(src, n), "w").close()
    common = "/usr/bin/c++ -DX -I/inc -O2 -std=c++17"
    db = [{"directory": tmp, "file": os.path.join(src, "a.cpp"), "command": common + " -o a.o -c " + os.path.join(src, "a.cpp")},
          # relative file and the flags in another order: other flags, so another unit
          {"directory": src, "file": "b.cpp", "command": "/usr/bin/c++ -I/inc -DX -O2 -std=c++17 -o b.o -c b.cpp"},
          {"directory": tmp, "file": os.path.join(src, "c.cpp"), "command": common + " -c " + os.path.join(src, "c.cpp") + " -o c.o"},
          {"directory": tmp, "file": os.path.join(src, "d.cpp"), "command": common + " -o d.o -c " + os.path.join(src, "d.cpp")}]
    json.dump(db, open(os.path.join(tmp, "compile_commands.json"), "w"))
    out = os.path.join(tmp, "units")
    os.makedirs(out)
    sources = [os.path.join(src, n) for n in ["d.cpp", "a.cpp", "lonely.cpp", "b.cpp", "c.cpp"]]
    p = subprocess.run([sys.executable, script, os.path.join(tmp, "compile_commands.json"), out, "2"] + sources,
                       capture_output=True, text=True, check=True)
    units = p.stdout.split()
    included = [[line.split('"')[1] for line in open(u)] for u in units]
    expected = [[os.path.join(src, "d.cpp"), os.path.join(src, "a.cpp")], [os.path.join(src, "c.cpp")],
                [os.path.join(src, "b.cpp")]]
    assert included == expected, included
    assert open(os.path.join(out, "alone.txt")).read().split() == [os.path.join(src, "lonely.cpp")]
    commands = json.load(open(os.path.join(out, "compile_commands.json")))
    assert [c["file"] for c in commands] == units
    for c, unit in zip(commands, units):
        args = shlex.split(c["command"])
        assert args[-2:] == ["-c", unit], args
        assert "-o" not in args and not any(a.endswith(".o") for a in args), args
    assert shlex.split(commands[0]["command"])[:-2] == shlex.split(common)
    assert shlex.split(commands[2]["command"])[:-2] == shlex.split("/usr/bin/c++ -I/inc -DX -O2 -std=c++17")
    assert commands[2]["directory"] == src
print("tidy_units: grouping by flags, order, unit size, alone and commands as expected")

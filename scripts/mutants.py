#!/usr/bin/env python3
"""The mutant list's reader and applier for scripts/mutate.sh (one idea: a mutant is an exact text
in a file and its replacement; a text that is not found exactly once is an error, so the list
cannot rot silently).

  mutants.py list LIST                      id, file and why of every mutant
  mutants.py check LIST ROOT                every text found exactly once (exit 1 naming those not)
  mutants.py sync ROOT SCRATCH              make SCRATCH a copy of ROOT's files (git ls-files),
                                            rewriting only files whose content differs (so that
                                            an incremental build rebuilds only what changed)
  mutants.py apply LIST ID SCRATCH          apply mutant ID to the copy in SCRATCH
  mutants.py restore LIST ID ROOT SCRATCH   put the original file back (fresh mtime)
  mutants.py field LIST ID FIELD            print one field of one mutant
"""
import os
import subprocess
import sys


def parse(path):
    mutants, cur = [], {}
    with open(path) as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines + [""], 1):
        if line.startswith("#"):
            continue
        if not line.strip():
            if cur:
                for key in ("id", "file", "from", "to", "why"):
                    if key not in cur:
                        sys.exit("%s: mutant ending at line %d has no '%s:'" % (path, n, key))
                mutants.append(cur)
                cur = {}
            continue
        key, sep, value = line.partition(": ")
        if not sep or key not in ("id", "file", "from", "to", "why", "note", "tests"):
            sys.exit("%s:%d: expected a field id, file, from, to, why, note or tests, got %r" % (path, n, line))
        # "{NL}" in a text stands for a line break (a mutant spanning two lines).
        cur[key] = value.replace("{NL}", "\n") if key in ("from", "to") else value
    ids = [m["id"] for m in mutants]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        sys.exit("%s: duplicate ids %s" % (path, sorted(dup)))
    return mutants


def find(mutants, mid):
    for m in mutants:
        if m["id"] == mid:
            return m
    sys.exit("no mutant '%s' (mutate.sh --list)" % mid)


def occurrences(root, m):
    path = os.path.join(root, m["file"])
    if not os.path.exists(path):
        return path, None, -1
    text = open(path).read()
    return path, text, text.count(m["from"])


def main(argv):
    cmd = argv[1]
    if cmd == "list":
        for m in parse(argv[2]):
            print("%-30s %-55s %s" % (m["id"], m["file"], m["why"]))
    elif cmd == "check":
        bad = 0
        for m in parse(argv[2]):
            path, _, count = occurrences(argv[3], m)
            if count != 1:
                bad += 1
                what = "file missing" if count < 0 else "text found %d times" % count
                print("mutant %s: %s in %s: %r" % (m["id"], what, m["file"], m["from"]), file=sys.stderr)
        if bad:
            sys.exit("%d mutant(s) no longer match the tree: fix scripts/mutants.txt" % bad)
    elif cmd == "sync":
        root, scratch = argv[2], argv[3]
        files = subprocess.run(["git", "-C", root, "ls-files", "-co", "--exclude-standard", "-z"],
                               check=True, capture_output=True).stdout.decode().split("\0")
        files = {f for f in files if f and os.path.isfile(os.path.join(root, f))}
        for f in sorted(files):
            src, dst = os.path.join(root, f), os.path.join(scratch, f)
            data = open(src, "rb").read()
            if os.path.exists(dst) and open(dst, "rb").read() == data:
                continue
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            with open(dst, "wb") as out:
                out.write(data)
            os.chmod(dst, os.stat(src).st_mode & 0o777)
        # Files deleted from the tree go from the copy too (its build folder stays).
        for dirpath, dirnames, filenames in os.walk(scratch):
            rel = os.path.relpath(dirpath, scratch)
            if rel == "build" or rel.startswith("build" + os.sep):
                dirnames[:] = []
                continue
            for name in filenames:
                f = os.path.normpath(os.path.join(rel, name))
                if f not in files:
                    os.remove(os.path.join(dirpath, name))
    elif cmd == "apply":
        m = find(parse(argv[2]), argv[3])
        path, text, count = occurrences(argv[4], m)
        if count != 1:
            sys.exit("mutant %s: text found %d times in %s: %r" % (m["id"], max(count, 0), m["file"], m["from"]))
        with open(path, "w") as out:
            out.write(text.replace(m["from"], m["to"], 1))
    elif cmd == "restore":
        m = find(parse(argv[2]), argv[3])
        src, dst = os.path.join(argv[4], m["file"]), os.path.join(argv[5], m["file"])
        with open(dst, "wb") as out:
            out.write(open(src, "rb").read())
    elif cmd == "field":
        m = find(parse(argv[2]), argv[3])
        print(m.get(argv[4], ""))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv)

#!/usr/bin/env python3
"""campaign_merge.py [--without-timing] [--bare] [--expect N] FILE...: any set of a campaign's JSON-line
files (GNU parallel's output, Slurm array tasks' files, --shard runs on several machines) as one,
on stdout: conditions in the order they first appear, runs in seed order, so the result does not
depend on which machine flew what or finished first. A run found twice (condition and seed) is
kept once when both lines agree and is an error when they do not: two different results for one
seed mean two different binaries or settings. --without-timing drops the wall-clock figures
(wall_time_s, real_time_factor), the only ones that differ between two flights of one seed, so two
campaigns of the same seeds compare line for line; --bare drops the campaign's labels (condition,
exit_code), leaving what dronecourse-sitl --json printed. --expect N fails unless N runs were
merged.
Standard library only. Feed the result to campaign_report.py for the table."""

import json
import sys

TIMING = ("wall_time_s", "real_time_factor")
LABELS = ("condition", "exit_code")


def merge(lines, without_timing=False, bare=False):
    """(merged runs in order, error message or None)."""
    order, runs = [], {}
    for where, line in lines:
        line = line.strip()
        if not line:
            continue
        try:
            run = json.loads(line)
        except json.JSONDecodeError as e:
            return None, "%s: not a JSON line (%s)" % (where, e)
        if not isinstance(run, dict) or "seed" not in run:
            return None, "%s: a run without a seed" % where
        if without_timing:
            for key in TIMING:
                run.pop(key, None)
        condition = run.get("condition", run.get("mission", "?"))
        if bare:
            for key in LABELS:
                run.pop(key, None)
        key = (condition, run["seed"])
        if condition not in order:
            order.append(condition)
        if key in runs:
            if runs[key] != run:
                return None, "%s: condition %s seed %s found twice with different results" % (where, condition, run["seed"])
            continue
        runs[key] = run
    out = []
    for condition in order:
        seeds = sorted(s for (c, s) in runs if c == condition)
        out.extend(runs[(condition, s)] for s in seeds)
    return out, None


def main(argv):
    args = argv[1:]
    without_timing = False
    bare = False
    expect = None
    files = []
    while args:
        a = args.pop(0)
        if a == "--without-timing":
            without_timing = True
        elif a == "--bare":
            bare = True
        elif a == "--expect":
            if not args or not args[0].isdigit():
                print("campaign_merge: --expect takes a count", file=sys.stderr)
                return 2
            expect = int(args.pop(0))
        elif a.startswith("-"):
            print("campaign_merge: unknown option '%s'" % a, file=sys.stderr)
            return 2
        else:
            files.append(a)
    if not files:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    lines = []
    for path in files:
        try:
            with open(path, encoding="utf-8") as f:
                lines.extend(("%s:%d" % (path, k + 1), l) for k, l in enumerate(f))
        except OSError as e:
            print("campaign_merge: %s" % e, file=sys.stderr)
            return 1
    runs, error = merge(lines, without_timing, bare)
    if error:
        print("campaign_merge: " + error, file=sys.stderr)
        return 1
    if expect is not None and len(runs) != expect:
        print("campaign_merge: %d runs merged, %d expected" % (len(runs), expect), file=sys.stderr)
        return 1
    for run in runs:
        # The SITL's own key order is kept (json preserves it), compact as it prints them.
        sys.stdout.write(json.dumps(run, separators=(",", ":")) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""campaign_merge.py [--without-timing] [--bare] [--expect N] [--html PAGE [--report-tool PATH]] FILE...:
any set of a campaign's JSON-line files (GNU parallel's output, Slurm array tasks' files, --shard
runs on several machines) as one, on stdout: conditions in the order they first appear, runs in
seed order, so the result does not depend on which machine flew what or finished first. A run found twice (condition and seed) is
kept once when both lines agree and is an error when they do not: two different results for one
seed mean two different binaries or settings. --without-timing drops the wall-clock figures
(wall_time_s, real_time_factor), the only ones that differ between two flights of one seed, so two
campaigns of the same seeds compare line for line; --bare drops the campaign's labels (condition,
exit_code), leaving what dronecourse-sitl --json printed. --expect N fails unless N runs were
merged. --html PAGE also writes the campaign's HTML page (success per condition, histograms of
touchdown errors and flight times) of the merged runs, by `dronecourse-report campaign`
(--report-tool, default: the tree's build/host/sim_host/dronecourse-report), each run named by
its condition.
Standard library only. Feed the result to campaign_report.py for the table."""

import json
import os
import subprocess
import sys
import tempfile

TIMING = ("wall_time_s", "real_time_factor")
DEFAULT_REPORT_TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "host", "sim_host",
                                   "dronecourse-report")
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
        condition = condition_of(run)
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


def condition_of(run):
    return run.get("condition", run.get("mission", "?"))


def write_page(runs, page, tool):
    """The campaign page of the merged runs by dronecourse-report; an error message or None."""
    if not os.access(tool, os.X_OK):
        return "no dronecourse-report at %s (build it, or give --report-tool)" % tool
    # One file of every run, each naming its condition (a --bare merge has dropped the label;
    # the merge's own key is put back), so the page groups them as the merge did.
    # The page names its source file: run in the temporary folder, it is "merged.jsonl" whatever
    # the folder, so the same runs give the same page.
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "merged.jsonl"), "w", encoding="utf-8") as f:
            for run in runs:
                labelled = run if "condition" in run else dict(condition=condition_of(run), **run)
                f.write(json.dumps(labelled, separators=(",", ":")) + "\n")
        p = subprocess.run([os.path.abspath(tool), "campaign", os.path.abspath(page), "merged.jsonl"], cwd=d,
                           capture_output=True, text=True)
    if p.returncode != 0:
        return "dronecourse-report campaign failed (exit %d): %s" % (p.returncode, (p.stderr or p.stdout).strip())
    return None


def main(argv):
    args = argv[1:]
    without_timing = False
    bare = False
    expect = None
    page = None
    tool = DEFAULT_REPORT_TOOL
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
        elif a in ("--html", "--report-tool"):
            if not args:
                print("campaign_merge: %s takes a file name" % a, file=sys.stderr)
                return 2
            if a == "--html":
                page = args.pop(0)
            else:
                tool = args.pop(0)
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
    if page is not None:
        error = write_page(runs, page, tool)
        if error:
            print("campaign_merge: " + error, file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

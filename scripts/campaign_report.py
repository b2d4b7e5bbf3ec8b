#!/usr/bin/env python3
"""campaign_report.py FILE...: one Markdown report from the JSON lines of a Monte Carlo campaign.

Each line is one run as `dronecourse-sitl --json` prints it, with a "condition" field added by
scripts/campaign.sh (and "exit_code"). Conditions appear in the order of their first line, runs
in seed order, so the report does not depend on which parallel job finished first.
Standard library only: it has to run on a fresh machine next to the build.
"""

import json
import math
import sys

# Two-sided 95 %: the normal quantile 1 - 0.05/2.
Z95 = 1.959963984540054


def wilson_interval(successes, n, z=Z95):
    """95 % Wilson score interval of a success rate; it stays inside [0, 1] and is not empty at
    0/n or n/n, where the normal approximation collapses to a point."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def quantile(values, q):
    """Linear interpolation between order statistics (position q*(n-1)): the common default of
    spreadsheets and numpy, so the numbers can be checked elsewhere."""
    if not values:
        return None
    s = sorted(values)
    pos = q * (len(s) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (pos - lo)


def is_number(v):
    # JSON true/false load as bool, a subclass of int: they are outcomes, not figures.
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


# Fields that identify a run rather than measure it.
NOT_FIGURES = {"seed", "exit_code"}


def figures(run):
    """Every numeric figure of one run, by name: the top-level numbers, and each phase's duration
    (a phase that never ended has none)."""
    out = {}
    for key, value in run.items():
        if key not in NOT_FIGURES and is_number(value):
            out[key] = float(value)
    for p in run.get("phases", []):
        start, end = p.get("start_s"), p.get("end_s")
        if is_number(start) and is_number(end):
            out["phase %s duration_s" % p["name"]] = float(end) - float(start)
    return out


def load(lines):
    """Runs grouped by condition, in the order conditions first appear; runs sorted by seed."""
    groups = {}
    for line in lines:
        line = line.strip()
        if not line:
            continue
        run = json.loads(line)
        groups.setdefault(run.get("condition", run.get("mission", "?")), []).append(run)
    for runs in groups.values():
        runs.sort(key=lambda r: r.get("seed", 0))
    return groups


def fmt(v):
    if v is None:
        return "-"
    if abs(v) >= 1000:
        return "%.0f" % v
    if abs(v) >= 10:
        return "%.2f" % v
    return "%.3f" % v


# The referee's outcome classes (sim_host/sitl/outcome.hpp), in the order the table lists them.
OUTCOMES = ["success", "safe", "crash", "flyaway", "airborne", "landed_armed"]


def outcome_counts(runs):
    """"success 18, crash 2": how many runs ended each way, the classes that occurred only; a run
    without an outcome (it printed no result, or came from an older binary) counts as "none"."""
    counts = {}
    for r in runs:
        o = r.get("outcome") or "none"
        counts[o] = counts.get(o, 0) + 1
    order = [o for o in OUTCOMES if o in counts] + sorted(o for o in counts if o not in OUTCOMES)
    return ", ".join("%s %d" % (o, counts[o]) for o in order)


def summary_table(groups):
    rows = ["| condition | success | 95 % Wilson | per phase (successes/runs) | outcomes |", "|---|---|---|---|---|"]
    for name, runs in groups.items():
        n = len(runs)
        k = sum(1 for r in runs if r.get("success") is True)
        lo, hi = wilson_interval(k, n)
        order, counts = [], {}
        for r in runs:
            for p in r.get("phases", []):
                if p["name"] not in counts:
                    order.append(p["name"])
                    counts[p["name"]] = 0
                counts[p["name"]] += 1 if p.get("success") else 0
        phases = ", ".join("%s %d/%d" % (p, counts[p], n) for p in order)
        rows.append("| %s | %d/%d (%.1f %%) | %.1f-%.1f %% | %s | %s |" % (name, k, n, 100.0 * k / n if n else 0.0,
                                                                         100 * lo, 100 * hi, phases,
                                                                         outcome_counts(runs)))
    return "\n".join(rows)


def figures_table(groups):
    """One row per figure, one column per condition: median / p90 (and how many runs had it,
    when not all)."""
    names = list(groups)
    per_group = {g: [figures(r) for r in runs] for g, runs in groups.items()}
    order = []
    for g in names:
        for f in per_group[g]:
            for key in f:
                if key not in order:
                    order.append(key)
    # The run's own figures first, then the phase durations, each in the order first seen.
    order.sort(key=lambda k: k.startswith("phase "))
    rows = ["| figure (median / p90) | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for key in order:
        cells = []
        for g in names:
            vals = [f[key] for f in per_group[g] if key in f]
            if not vals:
                cells.append("n/a")
                continue
            cell = "%s / %s" % (fmt(quantile(vals, 0.5)), fmt(quantile(vals, 0.9)))
            if len(vals) != len(per_group[g]):
                cell += " (%d)" % len(vals)
            cells.append(cell)
        rows.append("| %s | %s |" % (key, " | ".join(cells)))
    return "\n".join(rows)


def seed_ranges(seeds):
    """[1, 2, 3, 7, 9, 10] -> "1-3, 7, 9-10": a hundred seeds that failed alike fit on one line."""
    out, run = [], []
    for s in sorted(seeds):
        if run and s == run[-1] + 1:
            run.append(s)
            continue
        if run:
            out.append(str(run[0]) if len(run) == 1 else "%d-%d" % (run[0], run[-1]))
        run = [s]
    if run:
        out.append(str(run[0]) if len(run) == 1 else "%d-%d" % (run[0], run[-1]))
    return ", ".join(out)


def failures_list(groups):
    """Each failed run with its seed and reason; runs of one condition that failed for the very same
    reason share a line."""
    out = []
    for name, runs in groups.items():
        by_reason = {}
        for r in runs:
            if r.get("success") is not True:
                by_reason.setdefault(r.get("failure_reason") or "no reason given", []).append(r.get("seed", 0))
        for reason, seeds in by_reason.items():
            label = "seed" if len(seeds) == 1 else "seeds"
            out.append("- %s, %s %s: %s" % (name, label, seed_ranges(seeds), reason))
    return "\n".join(out) if out else "none"


def report(groups):
    return "\n\n".join([
        summary_table(groups),
        "Figures over every run that has them (a count in brackets when not all runs do); "
        "p90 by linear interpolation between order statistics.",
        figures_table(groups),
        "Failures:",
        failures_list(groups),
    ]) + "\n"


def main(argv):
    lines = []
    if len(argv) <= 1:
        lines = sys.stdin.read().splitlines()
    for path in argv[1:]:
        with open(path, encoding="utf-8") as f:
            lines.extend(f.read().splitlines())
    groups = load(lines)
    if not groups:
        print("campaign_report: no runs", file=sys.stderr)
        return 1
    sys.stdout.write(report(groups))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/env python3
"""hil_vs_sitl.py HIL SITL ELF MISSION TOLERANCE_M [SECONDS]: flies one mission and seed on the ARM
flight binary (dronecourse-hil) and in SITL with the same CAN vehicle bus (dronecourse-sitl
--vehicle-bus), both successfully, and checks that the two true trajectories stay within
TOLERANCE_M of each other at every common instant, allowing each instant a time shift of up to
SHIFT_S (0.25 s): floating point differs between the Cortex-M4 and the host build, so the flights
are not bit-identical, and a discrete event decided on a rounding-sensitive threshold can fall a
few ticks apart (seed 1: the re-takeoff from the platform ends, and the truck chase begins, at
151.0 s on the board and 151.2 s on the host); 0.2 s into a 12 m/s intercept is 2.4 m at the same
instant but the same path. Behaviour must be the same: the same path, at most 0.25 s apart. The board's
main-stack high-water mark after the flight (its `board` command) must stay below 75 % of the stack.
Exit 0 pass, 1 fail, 77 skipped (image not built; a failure under CI=true and scripts/test.sh)."""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from skip_policy import missing  # noqa: E402

SHIFT_S = 0.25


def load(path):
    with open(path, newline="") as f:
        return {round(float(r["t_s"]), 3): (float(r["x"]), float(r["y"]), float(r["z"])) for r in csv.DictReader(f)}


def main():
    hil, sitl, elf, mission, tol = sys.argv[1:6]
    seconds = sys.argv[6] if len(sys.argv) > 6 else None
    tol = float(tol)
    if not os.path.exists(elf):
        return missing("%s not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)" % elf)
    with tempfile.TemporaryDirectory() as d:
        extra = ["--time-limit", seconds] if seconds else []
        runs = {
            "hil": [hil, "--firmware", elf, "--mission", mission, "--seed", "1", "--log", d + "/hil.csv"] + extra,
            "sitl": [sitl, "--vehicle-bus", "--mission", mission, "--seed", "1", "--log", d + "/sitl.csv"] + extra,
        }
        stack = None
        for name, cmd in runs.items():
            p = subprocess.run(cmd, capture_output=True, text=True)
            print("%s: exit %d\n%s" % (name, p.returncode, p.stdout.strip()))
            if p.returncode != 0:
                print(p.stderr)
                return 1
            if name == "hil":
                stack = re.search(r"board main stack: high water (\d+) of (\d+) bytes", p.stdout)
        if stack is None:
            print("the HIL summary has no stack high-water line")
            return 1
        high, size = int(stack.group(1)), int(stack.group(2))
        if not 0 < high < size * 3 // 4:
            print("stack high water %d of %d bytes is outside (0, 75 %%)" % (high, size))
            return 1
        a, b = load(d + "/hil.csv"), load(d + "/sitl.csv")
    common = sorted(set(a) & set(b))
    if len(common) < 1000:
        print("only %d common samples" % len(common))
        return 1
    worst, at = 0.0, 0.0
    plain_worst, plain_at = 0.0, 0.0
    first = {}  # when the two first drift apart by each of these distances (where it starts)
    sitl_times = sorted(b)
    index = {t: i for i, t in enumerate(sitl_times)}
    for t in common:
        e = math.dist(a[t], b[t])
        for level in (0.05, 0.1, 0.25, 0.5):
            if e > level and level not in first:
                first[level] = t
        if e > plain_worst:
            plain_worst, plain_at = e, t
        # The window's nearest point is at most e away (the same instant is in it): an instant
        # no farther than the worst so far cannot raise it, so its window is not searched.
        if e <= worst:
            continue
        # The nearest point of the SITL path within +-SHIFT_S of this instant.
        i = index[t]
        lo, hi = i, i
        while lo > 0 and sitl_times[lo - 1] >= t - SHIFT_S - 1e-9:
            lo -= 1
        while hi + 1 < len(sitl_times) and sitl_times[hi + 1] <= t + SHIFT_S + 1e-9:
            hi += 1
        e = min(math.dist(a[t], b[sitl_times[k]]) for k in range(lo, hi + 1))
        if e > worst:
            worst, at = e, t
    if first:
        print("first apart by " + ", ".join("%.2f m at t = %.2f s" % (k, v) for k, v in sorted(first.items())))
    print("HIL vs SITL over %d samples (%.1f s): largest distance %.3f m at t = %.2f s at the same instant; "
          "%.3f m at t = %.2f s within +-%.2f s (tolerance %.2f m)"
          % (len(common), common[-1], plain_worst, plain_at, worst, at, SHIFT_S, tol))
    return 0 if worst <= tol else 1


if __name__ == "__main__":
    sys.exit(main())

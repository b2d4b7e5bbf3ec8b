#!/usr/bin/env python3
"""Whole-run figures of the SITL, measured, never asserted: for each mission, N seeds flown with
--json; prints the real-time factor (min / median / max), wall time, and the mean time each
phase took in simulated seconds. With --baseline ODE_BASELINE, the bare physics of the same world
(no firmware, no CAN) is flown for the same simulated time right before each SITL run, so the two
share the machine's load of that moment, and the ratio of the medians is printed per mission
(the SITL's share of the physics limit). With --callgrind, the instructions of one full mission
under callgrind (repeatable on a noisy machine, unlike seconds), split into the simulator's and
the firmware's parts (callgrind_breakdown.py). With --cache-sim too, callgrind's cache model
also counts the L1 instruction-cache misses of both (the gap between the instruction ratio and
the real-time-factor ratio).

usage: bench_sitl.py SITL [--seeds N] [--missions m1,m2] [--baseline PATH] [--callgrind [--cache-sim]]"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sitl")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--missions", default="hover,waypoints,sonar_landing,target_following,full")
    ap.add_argument("--baseline")
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--cache-sim", action="store_true")
    a = ap.parse_args()
    print("%-17s %5s %8s %8s %8s %9s %9s %8s %6s  %s" % ("mission", "ok", "rtf_min", "rtf_med", "rtf_max", "sim_s",
                                                       "wall_s", "ode_med", "ratio", "mean phase durations (simulated s)"))
    for mission in a.missions.split(","):
        runs, base = [], []
        for seed in range(1, a.seeds + 1):
            p = subprocess.run([a.sitl, "--mission", mission, "--seed", str(seed), "--json"], capture_output=True,
                               text=True)
            run = [json.loads(l) for l in p.stdout.splitlines() if l.startswith("{")]
            if not run:
                break
            if a.baseline:
                # The same simulated time in bare ODE, flown just before the SITL's next run.
                b = subprocess.run([a.baseline, "%.1f" % run[0]["sim_time_s"]], capture_output=True, text=True)
                base.append(json.loads(b.stdout)["real_time_factor"])
            runs += run
        if not runs:
            print("%-17s no output: %s" % (mission, p.stderr.strip()[:200]))
            continue
        rtf = [r["real_time_factor"] for r in runs]
        ode = "%8.1f %6.2f" % (statistics.median(base), statistics.median(rtf) / statistics.median(base)) if base \
            else "%8s %6s" % ("-", "-")
        phases = {}
        for r in runs:
            for ph in r["phases"]:
                if ph["success"] and ph["start_s"] is not None and ph["end_s"] is not None:
                    phases.setdefault(ph["name"], []).append(ph["end_s"] - ph["start_s"])
        desc = ", ".join("%s %.1f" % (k, statistics.mean(v)) for k, v in phases.items())
        print("%-17s %2d/%-2d %8.1f %8.1f %8.1f %9.1f %9.2f %s  %s" % (
            mission, sum(r["success"] for r in runs), len(runs), min(rtf), statistics.median(rtf), max(rtf),
            sum(r["sim_time_s"] for r in runs), sum(r["wall_time_s"] for r in runs), ode, desc))
    if a.callgrind:
        if not shutil.which("valgrind"):
            print("callgrind: valgrind not installed")
            return
        out = os.path.join(os.path.dirname(os.path.abspath(a.sitl)), "callgrind.full.out")
        cache = ["--cache-sim=yes"] if a.cache_sim else []
        p = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + cache +
                           [a.sitl, "--mission", "full", "--seed", "1", "--json"], capture_output=True, text=True)
        sim_s = [json.loads(l) for l in p.stdout.splitlines() if l.startswith("{")][0]["sim_time_s"]
        sitl_ir, sitl_i1 = collected(p.stderr)
        print("\ncallgrind, full mission seed 1 (%.1f s simulated): %.4g instructions, %.3g a simulated second"
              % (sim_s, sitl_ir, sitl_ir / sim_s))
        if a.baseline:
            b = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cache +
                               [a.baseline, "%.1f" % sim_s], capture_output=True, text=True)
            base_ir, base_i1 = collected(b.stderr)
            print("callgrind, bare ODE for the same time: %.4g instructions; SITL / baseline %.2f (its inverse, %.2f,"
                  " is the instruction ratio that the real-time-factor ratio above tracks on a quiet machine)"
                  % (base_ir, sitl_ir / base_ir, base_ir / sitl_ir))
            if sitl_i1 is not None and base_i1 is not None:
                print("callgrind cache model, L1 instruction-cache misses: SITL %.3g, bare ODE %.3g (%.1fx)"
                      % (sitl_i1, base_i1, sitl_i1 / base_i1))
        here = os.path.dirname(os.path.abspath(__file__))
        subprocess.run([sys.executable, os.path.join(here, "callgrind_breakdown.py"), out])


def collected(valgrind_stderr):
    """(instructions, L1i misses or None): the Collected line holds Ir, and with the cache model
    Ir Dr Dw I1mr D1mr ..."""
    refs = [l for l in valgrind_stderr.splitlines() if "Collected" in l]
    if not refs:
        return float("nan"), None
    counts = [float(x) for x in refs[0].split(":")[-1].split()]
    return counts[0], (counts[3] if len(counts) > 3 else None)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Whole-run figures of the SITL, measured, never asserted: for each mission, N seeds flown with
--json; prints the real-time factor (min / median / max), wall time, and the mean time each
phase took in simulated seconds; with --callgrind, the instruction count of one hover run
(repeatable on a noisy machine, unlike seconds).

usage: bench_sitl.py SITL [--seeds N] [--missions m1,m2] [--callgrind]"""
import argparse
import json
import shutil
import statistics
import subprocess


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sitl")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--missions", default="hover,waypoints,sonar_landing,target_following,full")
    ap.add_argument("--callgrind", action="store_true")
    a = ap.parse_args()
    print("%-17s %5s %8s %8s %8s %9s %9s  %s" % ("mission", "ok", "rtf_min", "rtf_med", "rtf_max", "sim_s", "wall_s",
                                                "mean phase durations (simulated s)"))
    for mission in a.missions.split(","):
        p = subprocess.run([a.sitl, "--mission", mission, "--seed", "1", "--batch", str(a.seeds), "--json"],
                           capture_output=True, text=True)
        runs = [json.loads(l) for l in p.stdout.splitlines() if l.startswith("{")]
        if not runs:
            print("%-17s no output: %s" % (mission, p.stderr.strip()[:200]))
            continue
        rtf = [r["real_time_factor"] for r in runs]
        phases = {}
        for r in runs:
            for ph in r["phases"]:
                if ph["success"] and ph["start_s"] is not None and ph["end_s"] is not None:
                    phases.setdefault(ph["name"], []).append(ph["end_s"] - ph["start_s"])
        desc = ", ".join("%s %.1f" % (k, statistics.mean(v)) for k, v in phases.items())
        print("%-17s %2d/%-2d %8.1f %8.1f %8.1f %9.1f %9.2f  %s" % (
            mission, sum(r["success"] for r in runs), len(runs), min(rtf), statistics.median(rtf), max(rtf),
            sum(r["sim_time_s"] for r in runs), sum(r["wall_time_s"] for r in runs), desc))
    if a.callgrind:
        if not shutil.which("valgrind"):
            print("callgrind: valgrind not installed")
            return
        p = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", a.sitl, "--mission",
                            "hover", "--time-limit", "10"], capture_output=True, text=True)
        refs = [l for l in p.stderr.splitlines() if "Collected" in l]
        print("callgrind, 10 s of hover (2500 ticks): %s" % (refs[0].split(":")[-1].strip() if refs else "?"),
              "instructions")


if __name__ == "__main__":
    main()

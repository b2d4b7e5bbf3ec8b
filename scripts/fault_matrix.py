#!/usr/bin/env python3
"""The fault matrix of scripts/faults.sh: each simulator fault at two strengths, where it is an
event at two phases of the full mission (20 s: the waypoints; 100 s: following the truck), N
seeds each, plus the mild faults together. Each case declares the failsafe it expects (the
condition of the first action taken, or "none": the mission copes). Prints one Markdown table:
per case, the referee's outcome counts, the mission's success, and in how many runs the first
failsafe action was the declared one; then the totals of crashes and flyaways."""
import argparse
import collections
import concurrent.futures
import json
import subprocess
import sys

BUS = ["--vehicle-bus"]  # the CAN faults need everything on the bus


def s(*pairs):
    out = []
    for p in pairs:
        out += ["--set", p]
    return out


# name, extra arguments, declared failsafe condition ("none": no action expected; "any": an
# action may or may not be needed, whichever it is must end safe).
CASES = [
    ("wind 5 m/s + gusts", s("SIM_WIND_SPD=5", "SIM_WIND_TURB=5"), "none"),
    ("wind 10 m/s + gusts", s("SIM_WIND_SPD=10", "SIM_WIND_TURB=10"), "any"),
    ("fix lost 10 s @20", s("SIM_POS_LOST_S=20", "SIM_POS_LOST_D=10"), "navigation"),
    ("fix lost for good @20", s("SIM_POS_LOST_S=20", "SIM_POS_LOST_D=100000"), "navigation"),
    ("fix lost 10 s @100", s("SIM_POS_LOST_S=100", "SIM_POS_LOST_D=10"), "navigation"),
    ("fix lost for good @100", s("SIM_POS_LOST_S=100", "SIM_POS_LOST_D=100000"), "navigation"),
    ("fix noise x5 @20", s("SIM_POS_DEGR_S=20", "SIM_POS_DEGR_D=100000", "SIM_POS_DEGR_K=5"), "any"),
    ("fix noise x20 @20", s("SIM_POS_DEGR_S=20", "SIM_POS_DEGR_D=100000", "SIM_POS_DEGR_K=20"), "any"),
    ("fix jump 5 m @20", s("SIM_POS_JUMP_S=20", "SIM_POS_JUMP_N=5"), "any"),
    ("fix jump 20 m @100", s("SIM_POS_JUMP_S=100", "SIM_POS_JUMP_N=20"), "any"),
    ("sonar dropouts 10 %", s("SIM_SON_DROP=0.1"), "none"),
    ("sonar dropouts 50 %", s("SIM_SON_DROP=0.5"), "any"),
    ("sonar spikes 1 %", s("SIM_SON_SPIKE=0.01"), "none"),
    ("sonar spikes 10 %", s("SIM_SON_SPIKE=0.1"), "any"),
    ("sonar stuck 5 s @50", s("SIM_SON_STUCK_S=50", "SIM_SON_STUCK_D=5"), "any"),
    ("sonar stuck 60 s @50", s("SIM_SON_STUCK_S=50", "SIM_SON_STUCK_D=60"), "sonar"),
    ("sonar node off 60 s @50", BUS + s("SIM_CAN_BOFF_EP=1", "SIM_CAN_BOFF_S=50", "SIM_CAN_BOFF_MS=60000"), "sonar"),
    ("camera misses 10 %", s("SIM_CAM_MISS=0.1"), "none"),
    ("camera misses 50 %", s("SIM_CAM_MISS=0.5"), "any"),
    ("camera false 1 %", s("SIM_CAM_FALSE=0.01"), "none"),
    ("camera false 10 %", s("SIM_CAM_FALSE=0.1"), "any"),
    ("gimbal offline 5 s @100", s("SIM_GMB_OFF_S=100", "SIM_GMB_OFF_D=5"), "gimbal"),
    ("gimbal offline for good @100", s("SIM_GMB_OFF_S=100", "SIM_GMB_OFF_D=100000"), "gimbal"),
    ("gimbal stuck 10 s @100", s("SIM_GMB_STK_S=100", "SIM_GMB_STK_D=10"), "any"),
    ("gimbal stuck for good @100", s("SIM_GMB_STK_S=100", "SIM_GMB_STK_D=100000"), "any"),
    ("mag disturbed 0.3 G @20", s("SIM_MAG_EV_S=20", "SIM_MAG_EV_D=20", "SIM_MAG_EV_STR=0.3"), "any"),
    ("mag disturbed 1 G @100", s("SIM_MAG_EV_S=100", "SIM_MAG_EV_D=20", "SIM_MAG_EV_STR=1"), "any"),
    ("rotor at 70 % @20", s("SIM_ROT_FAIL_S=20", "SIM_ROT_FAIL_F=0.7"), "any"),
    ("rotor at 70 % @100", s("SIM_ROT_FAIL_S=100", "SIM_ROT_FAIL_F=0.7"), "any"),
    ("battery 32 % at start", s("SIM_BAT_SOC0=0.32"), "battery_low"),
    # Low before critical: the low's return fires first, the critical's land then overrides it.
    ("battery 12 % at start", s("SIM_BAT_SOC0=0.12"), "battery_low"),
    ("CAN loss 1 %", BUS + s("SIM_CAN_DROP=0.01"), "none"),
    ("CAN loss 5 %", BUS + s("SIM_CAN_DROP=0.05"), "any"),
    ("mild together", BUS + s("SIM_CAN_DROP=0.01", "SIM_WIND_SPD=5", "SIM_WIND_TURB=5", "SIM_CAM_MISS=0.1",
                              "SIM_SON_SPIKE=0.01"), "none"),
]
OUTCOMES = ["success", "safe", "crash", "flyaway", "airborne", "landed_armed"]


def fly(sitl, args, seed):
    cmd = [sitl, "--mission", "full", "--seed", str(seed), "--json"] + args
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, universal_newlines=True).stdout
    lines = [l for l in out.splitlines() if l.startswith("{")]
    if not lines:
        return {"seed": seed, "outcome": "no_result", "success": False, "failsafes": []}
    return json.loads(lines[0])


def first_action(r):
    for e in r.get("failsafes", []):
        if e["action"] not in ("warn", "cleared"):
            return e["condition"]
    return "none"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sitl", required=True)
    p.add_argument("--seeds", type=int, default=20)
    p.add_argument("--start", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--only", default="", help="cases whose name contains this")
    p.add_argument("--raw", default="", help="write every run's JSON line here, with its case")
    a = p.parse_args()
    cases = [c for c in CASES if a.only in c[0]]
    jobs = [(c, seed) for c in cases for seed in range(a.start, a.start + a.seeds)]
    results = collections.defaultdict(list)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {pool.submit(fly, a.sitl, c[1], seed): (c, seed) for c, seed in jobs}
        for f in concurrent.futures.as_completed(futures):
            c, _ = futures[f]
            results[c[0]].append(f.result())
    raw = open(a.raw, "w") if a.raw else None
    print("## Fault matrix: full mission, seeds %d-%d per case\n" % (a.start, a.start + a.seeds - 1))
    print("| case | declared failsafe | " + " | ".join(OUTCOMES) + " | mission success | declared one fired first |")
    print("|---|---|" + "---|" * len(OUTCOMES) + "---|---|")
    totals = collections.Counter()
    for name, _, declared in cases:
        rs = sorted(results[name], key=lambda r: r["seed"])
        if raw:
            for r in rs:
                r["case"] = name
                raw.write(json.dumps(r) + "\n")
        counts = collections.Counter(r.get("outcome", "no_result") for r in rs)
        totals.update(counts)
        success = sum(1 for r in rs if r.get("success"))
        if declared == "any":
            fired = "n/a (%d acted)" % sum(1 for r in rs if first_action(r) != "none")
        else:
            fired = "%d/%d" % (sum(1 for r in rs if first_action(r) == declared), len(rs))
        bad = [str(r["seed"]) for r in rs if r.get("outcome") in ("crash", "flyaway", "no_result")]
        cells = " | ".join(str(counts.get(o, 0)) for o in OUTCOMES)
        print("| %s | %s | %s | %d/%d | %s%s |" % (name, declared, cells, success, len(rs), fired,
                                                  ("; crash/flyaway seeds " + " ".join(bad)) if bad else ""))
    print("\nTotals over %d runs: %s. Crashes %d, flyaways %d." %
          (sum(totals.values()), ", ".join("%s %d" % (o, totals.get(o, 0)) for o in OUTCOMES),
           totals.get("crash", 0), totals.get("flyaway", 0)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

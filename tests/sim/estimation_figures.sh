#!/usr/bin/env bash
# estimation_figures.sh SITL ARGS...: flies the runs (--json) and bounds the navigation filter's
# figures, judged by the referee from the simulator's truth, on every run and over all of them.
set -u
sitl=$1
shift
"$sitl" "$@" --json | python3 -c '
import json, sys
runs = [json.loads(l) for l in sys.stdin.read().splitlines() if l.strip()]
assert runs, "no output"
bad = []
for r in runs:
    s = r["seed"]
    # The goals of the navigation filter, per run: tilt RMS <= 0.01 rad, max <= 0.035 rad (the
    # complementary filter it replaced reached 0.44 rad in the follower turns); yaw RMS <= 0.03 rad
    # with the magnetometer; position within the fix noise (0.05 m per axis).
    if not r["est_tilt_rms_rad"] <= 0.01: bad.append("seed %d tilt RMS %.4f" % (s, r["est_tilt_rms_rad"]))
    if not r["est_tilt_max_rad"] <= 0.035: bad.append("seed %d tilt max %.4f" % (s, r["est_tilt_max_rad"]))
    if not r["est_yaw_rms_rad"] <= 0.03: bad.append("seed %d yaw RMS %.4f" % (s, r["est_yaw_rms_rad"]))
    if not r["est_pos_rms_m"] <= 0.1: bad.append("seed %d position RMS %.3f" % (s, r["est_pos_rms_m"]))
    if not r["success"]: bad.append("seed %d failed: %s" % (s, r["failure_reason"]))
def mean(key):
    return sum(r[key] for r in runs) / len(runs)
# Consistency over the seeds, each group alike: the N-run band of Bar-Shalom. The time-averaged NEES of each run
# counts as one chi-square draw with 3 dof (the samples within a run, 4 ms apart, are far
# from independent; the average of a run varies less than one draw, so this is the conservative
# side), and the mean of N of them times N is chi-square with 3N dof: the 95 % band of the mean
# is [chi2inv(0.025, 3N), chi2inv(0.975, 3N)] / N, [1.25, 5.50] for N = 5 ([2.54, 3.50] for the
# 100-seed campaigns). Wilson-Hilferty gives chi2inv to 0.3 % here without scipy.
def chi2inv(p, k):
    z = {0.025: -1.959964, 0.975: 1.959964}[p]
    return k * (1 - 2 / (9 * k) + z * (2 / (9 * k)) ** 0.5) ** 3
n = len(runs)
lo, hi = chi2inv(0.025, 3 * n) / n, chi2inv(0.975, 3 * n) / n
nv, np_, na = mean("nees_velocity_mean"), mean("nees_position_mean"), mean("nees_attitude_mean")
for name, v in (("attitude", na), ("velocity", nv), ("position", np_)):
    if not lo <= v <= hi: bad.append("mean %s NEES %.2f outside [%.2f, %.2f]" % (name, v, lo, hi))
if bad:
    print("\n".join(bad)); sys.exit(1)
print("ok: %d runs; worst tilt max %.4f rad, worst yaw RMS %.4f rad; mean NEES attitude %.2f velocity %.2f position %.2f"
      " (band [%.2f, %.2f])" % (n, max(r["est_tilt_max_rad"] for r in runs), max(r["est_yaw_rms_rad"] for r in runs),
                                na, nv, np_, lo, hi))
'

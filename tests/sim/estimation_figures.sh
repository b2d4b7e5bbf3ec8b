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
# Consistency over the seeds: the mean NEES of velocity and position inside [1.5, 5] around 3
# (3 dof; wider than the chi-square band of the mean because samples 4 ms apart are not
# independent). Attitude is reported conservative (its covariance larger than its error): held
# below the 3-dof 95 % point 7.8 (over-confidence is the failure that diverges) and above 0.1.
nv, np_, na = mean("nees_velocity_mean"), mean("nees_position_mean"), mean("nees_attitude_mean")
if not 1.5 <= nv <= 5: bad.append("mean velocity NEES %.2f" % nv)
if not 1.5 <= np_ <= 5: bad.append("mean position NEES %.2f" % np_)
if not 0.1 <= na <= 7.8: bad.append("mean attitude NEES %.2f" % na)
if bad:
    print("\n".join(bad)); sys.exit(1)
print("ok: %d runs; worst tilt max %.4f rad, worst yaw RMS %.4f rad; mean NEES attitude %.2f velocity %.2f position %.2f"
      % (len(runs), max(r["est_tilt_max_rad"] for r in runs), max(r["est_yaw_rms_rad"] for r in runs), na, nv, np_))
'

#!/usr/bin/env python3
"""sim_faults.py KIND SITL: flies the SITL with one simulator fault of #13 set on the command
line and checks, from its --json line, that the fault took effect and the referee judged the
outcome it leads to.

  fix_lost     hover, no fix delivered from 15.05 s for 10 s: exactly 100 fixes lost (10 Hz x 10 s);
               the firmware's navigation failsafe descends (outcome safe), and with it not
               watched (FS_NAV_ACT=0) the vehicle is still flying when the fix comes back.
  camera_miss  target following, 30 % of the detections missed at 30 Hz: the missed share of
               the detections the camera would have made is 30 % within 4 binomial sigmas, and
               the mission still succeeds.
  camera_false full mission, 10 % of the captures a false detection anywhere in the image (at the
               ground's distance): with the search pursuing only confirmed tracks the vehicle
               still lands on the truck (pursuing any track, this fault flew 2 of 20 runs away).
  rotor_crash  hover, one rotor's thrust to nothing at 15 s: the referee calls it a crash.
  jump_flyaway hover, the fix jumps 10 m north at 15 s with a 3 m geofence and the navigation
               failsafe not watched (FS_NAV_ACT=0; with it, the rejected fix makes it descend):
               the vehicle, led by the false fix, leaves the fence to the south: a flyaway.
  turbulence   hover in a 5 m/s wind, with and without light turbulence (W20 7.7 m/s): the
               gusts push the hold point further.
  off          hover, no fault: outcome success, and no fault figures in the JSON.
"""
import io
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_json  # noqa: E402


def fly(sitl, *args):
    cmd = [sitl, "--seed", "1", "--json"] + list(args)
    out = subprocess.run(cmd, stdout=subprocess.PIPE, universal_newlines=True).stdout
    (r,) = run_json.runs(io.StringIO(out))
    return r


def sets(*pairs):
    out = []
    for p in pairs:
        out += ["--set", p]
    return out


def main():
    kind, sitl = sys.argv[1], sys.argv[2]
    hover = ["--mission", "hover"]
    if kind == "fix_lost":
        r = fly(sitl, *hover, *sets("SIM_POS_LOST_S=15.05", "SIM_POS_LOST_D=10"))
        assert run_json.num(r, "fault_fixes_lost") == 100, r["fault_fixes_lost"]
        assert r["outcome"] == "safe", (r["outcome"], r["outcome_reason"])
        assert (r["failsafes"][0]["condition"], r["failsafes"][0]["action"]) == ("navigation", "descend"), r["failsafes"]
        unwatched = fly(sitl, *hover, *sets("SIM_POS_LOST_S=15.05", "SIM_POS_LOST_D=10", "FS_NAV_ACT=0"))
        assert unwatched["outcome"] in ("success", "airborne"), unwatched["outcome"]
        assert unwatched["failsafes"] == [], unwatched["failsafes"]
        print("fix lost: %d fixes lost; outcome %s (failsafe descended), %s with it off" %
              (r["fault_fixes_lost"], r["outcome"], unwatched["outcome"]))
    elif kind == "camera_miss":
        r = fly(sitl, "--mission", "target_following", *sets("SIM_CAM_MISS=0.3", "SIM_CAM_RATE=30"))
        missed = run_json.num(r, "fault_camera_missed")
        n = missed + run_json.num(r, "camera_detections")
        sigma = math.sqrt(n * 0.3 * 0.7)
        assert abs(missed - 0.3 * n) <= 4 * sigma, "%d of %d missed, expected %.0f +- %.0f" % (missed, n, 0.3 * n, 4 * sigma)
        assert r["success"] and r["outcome"] == "success", (r["failure_reason"], r["outcome"])
        print("camera: %d of %d detections missed (%.1f %%); mission succeeded" % (missed, n, 100.0 * missed / n))
    elif kind == "camera_false":
        r = fly(sitl, "--mission", "full", *sets("SIM_CAM_FALSE=0.1"))
        false = run_json.num(r, "fault_camera_false")
        assert false >= 10, "%d false detections" % false
        assert r["success"] and r["outcome"] == "success", (r["failure_reason"], r["outcome"], r["outcome_reason"])
        print("camera: %d false detections; mission succeeded, %.3f m from the bed's centre" %
              (false, r["truck_touchdown_offset_m"]))
    elif kind == "rotor_crash":
        r = fly(sitl, *hover, *sets("SIM_ROT_FAIL_S=15", "SIM_ROT_FAIL_F=0"))
        assert r["outcome"] == "crash", (r["outcome"], r["outcome_reason"])
        print("rotor lost: %s - %s" % (r["outcome"], r["outcome_reason"]))
    elif kind == "jump_flyaway":
        r = fly(sitl, *hover, *sets("SIM_POS_JUMP_S=15", "SIM_POS_JUMP_N=10", "SIM_FENCE_RAD=3", "FS_NAV_ACT=0"))
        assert r["outcome"] == "flyaway", (r["outcome"], r["outcome_reason"])
        print("fix jump: %s - %s" % (r["outcome"], r["outcome_reason"]))
    elif kind == "turbulence":
        steady = fly(sitl, *hover, *sets("SIM_WIND_SPD=5"))
        gusty = fly(sitl, *hover, *sets("SIM_WIND_SPD=5", "SIM_WIND_TURB=7.7"))
        a, b = run_json.num(steady, "hover_max_error_m"), run_json.num(gusty, "hover_max_error_m")
        assert b > a, "hover max error %.3f m with turbulence, %.3f m without" % (b, a)
        print("hover max error %.3f m in a steady 5 m/s wind, %.3f m with turbulence" % (a, b))
    elif kind == "off":
        r = fly(sitl, *hover)
        assert r["outcome"] == "success" and r["outcome_reason"] == "", (r["outcome"], r["outcome_reason"])
        assert not any(k.startswith("fault_") or k.startswith("camera_") for k in r), "fault figures without faults"
        print("no fault: outcome success, no fault figures")
    else:
        sys.exit("unknown kind " + kind)


if __name__ == "__main__":
    main()

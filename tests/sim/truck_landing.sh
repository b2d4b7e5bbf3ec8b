#!/usr/bin/env bash
# truck_landing.sh SITL ARGS...: flies target-following runs (--json) and checks each one landed
# on the moving truck's bed and that the referee's landing figures are there and sane: touchdown
# within 0.5 m of the bed's centre (its half-width is 1 m), a touchdown speed relative to the bed
# a landing gear takes (under 1.5 m/s), a first detection before the touchdown and no more than
# 3 minutes before it, the camera on the bed for at least 90 % of the final descent's captures,
# the tracking error within 10 m of the truck under 1 m (these seeds measure 0.17-0.38 m; the
# following campaign's p90 at 6 m/s is 0.43 m), and an abort count that is a count (aborts are
# allowed).
set -u
sitl=$1
shift
"$sitl" "$@" --json | python3 -c '
import json, math, sys
sys.path.insert(0, sys.argv.pop(1))
from run_json import runs, num
rs = runs()
for r in rs:
    l = json.dumps(r)
    seed = r["seed"]
    assert r["success"] is True, "seed %d: %s" % (seed, r["failure_reason"])
    assert num(r, "truck_touchdown_offset_m") <= 0.5, "seed %d: touchdown %.3f m from the bed centre" % (seed, r["truck_touchdown_offset_m"])
    assert 0 <= num(r, "touchdown_relative_speed_m_s") < 1.5, "seed %d: touchdown at %.3f m/s relative to the bed" % (seed, r["touchdown_relative_speed_m_s"])
    assert 0 < num(r, "first_detection_to_touchdown_s") <= 180, "seed %d: first detection to touchdown %.1f s" % (seed, r["first_detection_to_touchdown_s"])
    assert num(r, "first_detection_to_touchdown_s") < num(r, "sim_time_s"), l
    assert num(r, "final_descent_captures") >= 1, l
    assert 0.9 <= num(r, "final_descent_in_view_fraction") <= 1, "seed %d: bed in view at %.3f of %d captures of the final descent" % (seed, r["final_descent_in_view_fraction"], r["final_descent_captures"])
    assert 0 <= num(r, "tracking_rms_near_m") < 1.0, "seed %d: tracking RMS within 10 m %.3f m" % (seed, r["tracking_rms_near_m"])
    ab = r["aborted_descents"]
    assert isinstance(ab, int) and not isinstance(ab, bool) and ab >= 0, "seed %d: aborted_descents %r" % (seed, ab)
    print("seed %d: %.3f m, %.2f m/s, %.1f s from first detection, in view %.3f of %d, near RMS %.3f m, %d aborts" % (
        seed, r["truck_touchdown_offset_m"], r["touchdown_relative_speed_m_s"], r["first_detection_to_touchdown_s"],
        r["final_descent_in_view_fraction"], r["final_descent_captures"], r["tracking_rms_near_m"], ab))
print("ok: %d runs" % len(rs))
' "$(dirname "$0")"

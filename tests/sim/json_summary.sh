#!/usr/bin/env bash
# json_summary.sh SITL ARGS...: --json prints one JSON object per run that python's json module
# parses, with the fields the summary promises (the estimation errors among them).
set -u
sitl=$1
shift
"$sitl" "$@" --json | python3 -c '
import json, sys
lines = [l for l in sys.stdin.read().splitlines() if l.strip()]
assert lines, "no output"
for l in lines:
    r = json.loads(l)
    for key in ("mission", "seed", "success", "phases", "platform_touchdown_error_m", "tracking_rms_m",
                "sim_time_s", "wall_time_s", "real_time_factor",
                "est_tilt_rms_rad", "est_tilt_max_rad", "est_yaw_rms_rad", "est_yaw_max_rad",
                "est_pos_rms_m", "est_vel_rms_m_s", "nees_attitude_mean", "nees_attitude_samples",
                "nees_velocity_mean", "nees_position_mean",
                "tracking_rms_near_m", "first_detection_to_touchdown_s", "touchdown_relative_speed_m_s",
                "final_descent_in_view_fraction", "final_descent_captures", "aborted_descents",
                "nis_position_mean", "nis_velocity_mean", "nis_heading_mean", "accel_clipped"):
        assert key in r, "missing " + key
    # The filter fused fixes and headings: each mean NIS is a positive number, near its degrees
    # of freedom (3, 3, 1) for a consistent filter; a bound of 3x catches a broken one.
    for key, dof in (("nis_position_mean", 3), ("nis_velocity_mean", 3), ("nis_heading_mean", 1)):
        assert isinstance(r[key], float) and 0 < r[key] < 3 * dof, key + " in " + l
    # The SITL sees the firmware estimate, so its errors are numbers, not null.
    assert isinstance(r["est_tilt_rms_rad"], float) and r["est_pos_rms_m"] is not None, l
    # NEES exists exactly when the estimator published estimator_status.
    assert (r["nees_attitude_mean"] is None) == (r["nees_attitude_samples"] == 0), l
    # No landing on the truck in this mission: its figures are null, not zero; the abort count
    # is null where no follower reported (or a count).
    if r["mission"] not in ("full", "target_following"):
        for key in ("first_detection_to_touchdown_s", "touchdown_relative_speed_m_s", "final_descent_in_view_fraction"):
            assert r[key] is None, key + " in " + l
    assert r["aborted_descents"] is None or r["aborted_descents"] >= 0, l
    assert r["success"] is True, r["failure_reason"]
print("ok: %d JSON runs, seeds %s" % (len(lines), [json.loads(l)["seed"] for l in lines]))
'

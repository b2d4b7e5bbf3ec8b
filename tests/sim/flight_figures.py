#!/usr/bin/env python3
"""flight_figures.py PROFILE SITL ARGS...: flies the runs (SITL ARGS --json) and bounds the
referee's figures of every run by the profile's table. Each bound carries its reason; the bounds
come from the 100-seed campaigns (README: medians / p90s) with margin, since the figures are
being improved, not worsened. The point is that a broken flight (a motor's yaw sign flipped, the
image centre taken from the width) fails here although the mission still "succeeds".

A bound is (figure, limit, reason): the figure must be a finite number <= limit. Waypoint times
are bounded from below by physics: a leg cannot be flown faster than POS_MAX_SPEED allows.
"""
import json
import math
import subprocess
import sys

# Bounds shared by the navigation filter in every mission: the complementary filter this one
# replaced reached 0.44 rad in the follower's turns; campaign worst tilt max is 0.025 rad.
NAV = [
    ("est_tilt_rms_rad", 0.01, "tilt RMS: campaign p90 0.003-0.006 rad (a hover reaches 0.0067)"),
    ("est_tilt_max_rad", 0.035, "tilt max: campaign p90 0.016 rad, worst 0.025 rad"),
    ("est_yaw_rms_rad", 0.02, "yaw RMS: campaign p90 0.003-0.008 rad"),
]

PROFILES = {
    "hover": NAV + [
        ("hover_max_error_m", 0.2, "the referee's hover tolerance (the hover phase's own criterion)"),
    ],
    # Started facing 3 rad off the setpoint's north, the vehicle turns on the spot as it climbs:
    # the one flight here that needs the yaw authority (a motor's yaw sign flipped turns the yaw
    # command into roll and pitch, and it flips over). The yaw estimate's error before its first
    # magnetometer alignment (3 rad) dominates its RMS here, so yaw is not bounded.
    "hover_turn": NAV[:2] + [
        ("hover_max_error_m", 0.2, "the referee's hover tolerance, once the turn is over"),
    ],
    "waypoints": NAV,
    "sonar_landing": NAV + [
        ("platform_touchdown_error_m", 0.3, "campaign p90 0.095 m (3 m region), 0.093 m (20 m); 3x margin"),
    ],
    "truck": NAV + [
        ("truck_touchdown_offset_m", 0.6, "campaign p90 0.11-0.34 m by speed; the bed's half-width is 1.05 m"),
        ("tracking_rms_near_m", 1.0, "campaign p90 0.34-0.54 m below 6 m/s; within 10 m the track is good"),
    ],
    "full": NAV + [
        ("platform_touchdown_error_m", 0.3, "campaign p90 0.10 m; 3x margin"),
        ("truck_touchdown_offset_m", 0.6, "campaign p90 0.11-0.34 m by speed; the bed's half-width is 1.05 m"),
        ("tracking_rms_near_m", 1.0, "campaign p90 0.34-0.54 m at 2 and 4.2 m/s"),
    ],
}


def waypoint_legs(params):
    """The default waypoints' legs from the take-off point (NED, m) and the speed limit."""
    start = (0.0, 0.0, -float(params.get("MIS_TKO_HEIGHT", 5)))
    wps = [(35.0, 60.0, -8.0), (0.0, 80.0, -15.0), (-35.0, 55.0, -13.0)]
    points = [start] + wps
    legs = [math.dist(points[k], points[k + 1]) for k in range(len(wps))]
    return legs, float(params.get("POS_MAX_SPEED", 5)), float(params.get("POS_ACCEPT_RAD", 2))


def check_waypoints(r, bad):
    times = r.get("waypoint_times_s")
    if not isinstance(times, list) or len(times) != 3:
        bad.append("waypoint_times_s %r: expected three" % (times,))
        return
    legs, vmax, accept = waypoint_legs({})
    prev = r["phases"][0]["end_s"]  # take-off: airborne
    for k, (t, d) in enumerate(zip(times, legs)):
        dt = t - prev
        # Physics: a leg takes at least (its length less both acceptance radii) / speed limit.
        # Flown legs take 1.05x length / speed limit (seeds 1-5), the first 3.7 s more (the
        # climb to the take-off height first): 1.25x and 5 s leave room for slower, safer flying.
        lo = (d - 2 * accept) / vmax
        hi = 1.25 * d / vmax + (5.0 if k == 0 else 0.0)
        if not lo <= dt <= hi:
            bad.append("waypoint %d: leg of %.1f m in %.1f s, outside [%.1f, %.1f] s" % (k + 1, d, dt, lo, hi))
        prev = t


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in PROFILES:
        sys.exit("usage: flight_figures.py {%s} SITL ARGS..." % "|".join(PROFILES))
    profile = sys.argv[1]
    out = subprocess.run(sys.argv[2:] + ["--json"], capture_output=True, text=True).stdout
    runs = [json.loads(l) for l in out.splitlines() if l.startswith("{")]
    if not runs:
        sys.exit("no JSON runs from %s" % " ".join(sys.argv[2:]))
    failed = False
    for r in runs:
        bad = []
        if r["success"] is not True:
            bad.append("mission failed: %s" % r["failure_reason"])
        figures = []
        for key, limit, reason in PROFILES[profile]:
            v = r.get(key)
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v <= limit
            figures.append("%s %s" % (key, "null" if v is None else "%.4g" % v))
            if not ok:
                bad.append("%s = %s > %g (%s)" % (key, v, limit, reason))
        if r["mission"] in ("full", "waypoints"):
            check_waypoints(r, bad)
            figures.append("waypoints at %s s" % r.get("waypoint_times_s"))
        print("seed %d: %s" % (r["seed"], ", ".join(figures)))
        for b in bad:
            print("  seed %d: %s" % (r["seed"], b))
        failed = failed or bool(bad)
    if failed:
        sys.exit(1)
    print("ok: %d runs within the %s bounds" % (len(runs), profile))


if __name__ == "__main__":
    main()

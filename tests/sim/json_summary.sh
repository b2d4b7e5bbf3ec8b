#!/usr/bin/env bash
# json_summary.sh SITL ARGS...: --json prints one JSON object per run that python's json module
# parses, with the fields the summary promises.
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
                "sim_time_s", "wall_time_s", "real_time_factor"):
        assert key in r, "missing " + key
    assert r["success"] is True, r["failure_reason"]
print("ok: %d JSON runs, seeds %s" % (len(lines), [json.loads(l)["seed"] for l in lines]))
'

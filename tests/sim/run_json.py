"""The SITL's --json lines, read by the sim tests' bound checks (platform_landing.sh,
truck_landing.sh): every run's record, and a figure that must be a finite number."""
import json
import math
import sys


def runs(stream=sys.stdin):
    lines = [l for l in stream.read().splitlines() if l.startswith("{")]
    assert lines, "no output"
    return [json.loads(l) for l in lines]


def num(r, key):
    v = r.get(key)
    assert isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v), \
        "%s is %r (seed %s)" % (key, v, r.get("seed"))
    return v

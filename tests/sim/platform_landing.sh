#!/usr/bin/env bash
# platform_landing.sh MAX_TOUCHDOWN_M MAX_SECONDS SITL ARGS...: flies sonar-landing runs (--json)
# and checks each one landed on the platform within MAX_TOUCHDOWN_M of its centre, within
# MAX_SECONDS of arriving over the search region, and that the referee reports the firmware's
# centre estimate at descent with its sigma: sigma at most 0.035 m (SL_CTR_SIGMA 0.03 and a
# last chord's worth), the estimate within 0.1 m of the truth, and the truth and estimate given.
# PLATFORM_MAX_SIGMA (default 0.035) replaces that sigma bound: a descent taken once the passes
# ran out (SL_PASSES) with the centre known to less than 4 sigma, as a 5 cm top in wind's is.
# Single-run bounds, looser than the campaign goals of issue #17 (median 0.05 m, p90 0.10 m,
# max 0.20 m; median 30 s / 90 s), which only a 100-seed campaign can judge.
set -u
max_td=$1
max_s=$2
sitl=$3
shift 3
"$sitl" "$@" --json | python3 -c '
import json, math, sys
sys.path.insert(0, sys.argv.pop(1))
from run_json import runs, num
max_td, max_s, max_sigma = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
rs = runs()
for r in rs:
    l = json.dumps(r)
    seed = r["seed"]
    assert r["success"] is True, "seed %d: %s" % (seed, r["failure_reason"])
    td = num(r, "platform_touchdown_error_m")
    assert td <= max_td, "seed %d: touchdown %.3f m from the centre (bound %.3f)" % (seed, td, max_td)
    t = num(r, "platform_arrival_to_touchdown_s")
    assert 0 < t <= max_s, "seed %d: arrival to touchdown %.1f s (bound %.0f)" % (seed, t, max_s)
    sigma = num(r, "platform_estimate_sigma_m")
    assert 0 < sigma <= max_sigma, "seed %d: centre sigma %.4f m at descent" % (seed, sigma)
    e = num(r, "platform_estimate_error_m")
    d = math.hypot(num(r, "platform_estimate_north_m") - num(r, "platform_true_north_m"),
                   num(r, "platform_estimate_east_m") - num(r, "platform_true_east_m"))
    assert abs(d - e) < 1e-3, l
    assert e <= 0.1, "seed %d: centre estimate %.3f m off (sigma %.3f)" % (seed, e, sigma)
    print("seed %d: touchdown %.3f m, %.1f s from arrival, estimate %.3f m off, sigma %.3f m" % (seed, td, t, e, sigma))
print("ok: %d runs" % len(rs))
' "$(dirname "$0")" "$max_td" "$max_s" "${PLATFORM_MAX_SIGMA:-0.035}"

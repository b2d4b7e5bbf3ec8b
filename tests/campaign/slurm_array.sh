#!/usr/bin/env bash
# slurm_array.sh SOURCE_DIR SITL: a one-node Slurm cluster started on this machine
# (slurm_local.sh), a campaign submitted to it as a job array of 4 tasks x 2 seeds of the hover
# (scripts/campaign_slurm.sh: --shard K/4 in each task), merged, and the merged runs equal, line
# for line, to dronecourse-sitl --batch over the same seeds on this machine (the wall-clock
# figures aside, the only ones that differ between two flights of a seed). --html is passed on to
# the merge: the campaign page holds the 8 runs (the page itself is checked in a browser by
# campaign.merged_page).
set -u
src=$1 sitl=$2
dir=$(mktemp -d /tmp/dc-slurm.XXXXXX)  # short: the munge socket's path must fit a sun_path
trap '"$src/tests/campaign/slurm_local.sh" stop "$dir"; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

why=$("$src/tests/campaign/slurm_local.sh" start "$dir" 2>&1)
case $? in
    0) ;;
    3) "$src/tests/skip_or_fail.sh" "cannot run a Slurm cluster here: $why"; exit $? ;;
    *) fail "slurm_local.sh: $why" ;;
esac
export SLURM_CONF="$dir/slurm.conf"

"$src/scripts/campaign_slurm.sh" --tasks 4 --seeds 8 --start 5 --condition 'hover|--mission hover' \
    --sitl "$sitl" --out "$dir/out" --html "$dir/out/campaign.html" > "$dir/report.md" 2> "$dir/err" || fail "campaign_slurm.sh: $(tail -n 3 "$dir/err")"
for k in 1 2 3 4; do
    [ "$(grep -c . "$dir/out/task_$k.jsonl")" -eq 2 ] || fail "task $k did not fly its 2 seeds"
done
grep -q '^| hover | 8/8 (100.0 %) |' "$dir/report.md" || fail "no success row: $(head -n 3 "$dir/report.md")"

"$sitl" --mission hover --seed 5 --batch 8 --json > "$dir/local.jsonl" || fail "the local batch failed"
python3 "$src/scripts/campaign_merge.py" --without-timing --bare "$dir/out/runs.jsonl" > "$dir/a" || fail "merge"
python3 "$src/scripts/campaign_merge.py" --without-timing "$dir/local.jsonl" > "$dir/b" || fail "merge"
[ "$(wc -l < "$dir/a")" -eq 8 ] || fail "$(wc -l < "$dir/a") merged runs, 8 expected"
diff "$dir/a" "$dir/b" > "$dir/diff" || fail "Slurm and local runs differ: $(head -c 600 "$dir/diff")"
python3 - "$dir/out/campaign.html" <<'PY' || fail "the campaign page does not hold the 8 runs"
import json, re, sys
page = open(sys.argv[1], encoding="utf-8").read()
data = json.loads(re.search(r'<script id="dc-data" type="application/json">(.*?)</script>', page, re.S).group(1))
runs = [json.loads(l) for src in data["sources"] for l in src["lines"] if l.strip()]
assert data["kind"] == "campaign" and len(runs) == 8 and {r["condition"] for r in runs} == {"hover"}, (data["kind"], len(runs))
PY
echo "ok: 8 runs in 4 array tasks, equal to the local batch, and their campaign page"

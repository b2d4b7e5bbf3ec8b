#!/usr/bin/env bash
# merged_page.sh SOURCE_DIR SITL: the campaign page from the merge step. campaign.sh --html on
# three seeds of two conditions (the hover, and the sonar landing for its touchdown errors): the
# page loads in headless Chromium and shows every condition with its successes and every run in
# the histograms (campaign_page_check.mjs, against the JSON lines). campaign_merge.py --html on
# the same runs dealt into two files, as shards come from two machines, gives the same page,
# byte for byte; without a report tool the merge fails and says why.
set -u
src=$1 sitl=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
skip() { "$src/tests/skip_or_fail.sh" "$1"; exit $?; }
command -v parallel > /dev/null || skip "GNU parallel not installed (scripts/install-deps.sh)"
command -v node > /dev/null && command -v chromium > /dev/null && [ -f "$src/node_modules/playwright-core/package.json" ] ||
    skip "node, chromium or node_modules (scripts/install-deps.sh) missing: campaign page not checked"

"$src/scripts/campaign.sh" --condition 'hover|--mission hover' --condition 'sonar_landing_3m|--mission sonar_landing' \
    --seeds 3 --start 1 --jobs 2 --sitl "$sitl" --raw "$dir/raw.jsonl" --html "$dir/campaign.html" \
    > "$dir/report.md" 2> "$dir/err" || fail "campaign.sh --html: $(tail -n 3 "$dir/err")"
grep -q "campaign page in $dir/campaign.html" "$dir/err" || fail "campaign.sh did not say where the page is"
[ "$(grep -c . "$dir/raw.jsonl")" -eq 6 ] || fail "not 6 runs in the campaign"

node "$src/tests/campaign/campaign_page_check.mjs" "$dir/campaign.html:$dir/raw.jsonl" || fail "the campaign page"

# Dealt like cards: each file has runs of both conditions, out of seed order.
awk 'NR % 2 == 0' "$dir/raw.jsonl" > "$dir/even.jsonl"
awk 'NR % 2 == 1' "$dir/raw.jsonl" > "$dir/odd.jsonl"
python3 "$src/scripts/campaign_merge.py" --html "$dir/merged.html" --report-tool "$(dirname "$sitl")/dronecourse-report" \
    "$dir/even.jsonl" "$dir/odd.jsonl" > "$dir/merged.jsonl" || fail "campaign_merge.py --html"
cmp -s "$dir/merged.html" "$dir/campaign.html" || fail "the page of the shards differs from campaign.sh's"
# No report tool: the merge says so and fails.
python3 "$src/scripts/campaign_merge.py" --html "$dir/x.html" --report-tool /nonexistent/dronecourse-report \
    "$dir/odd.jsonl" > /dev/null 2> "$dir/err2" && fail "a merge without a report tool succeeded"
grep -q "no dronecourse-report at /nonexistent/dronecourse-report" "$dir/err2" || fail "no reason: $(cat "$dir/err2")"
echo "ok"

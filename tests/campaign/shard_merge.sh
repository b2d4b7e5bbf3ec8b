#!/usr/bin/env bash
# shard_merge.sh SOURCE_DIR SITL: the ways of splitting a campaign give the runs of one local
# --batch, line for line (wall-clock figures aside): --shard K/3 on three "machines" merged;
# campaign.sh through GNU parallel, on this machine and through --sshlogin ':' (parallel's name
# for it, the path a remote host takes); merging refuses a seed found twice with two results.
# --jobs 1 and 4 give the default's runs and table. And --batch is quiet when its stderr is not a
# terminal, and shows progress when it is.
set -u
src=$1 sitl=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
merge() { python3 "$src/scripts/campaign_merge.py" --without-timing "$@"; }

"$sitl" --mission hover --seed 3 --batch 6 --json > "$dir/batch.jsonl" 2> "$dir/batch.err" || fail "batch failed"
[ ! -s "$dir/batch.err" ] || fail "--batch wrote to a stderr that is not a terminal: $(head -c 200 "$dir/batch.err")"
merge "$dir/batch.jsonl" > "$dir/want"
[ "$(wc -l < "$dir/want")" -eq 6 ] || fail "the batch did not give 6 runs"

# --jobs: the batch's runs in 1 and in 4 processes are the runs of the default (every core), and
# so is the table printed without --json.
for jobs in 1 4; do
    "$sitl" --mission hover --seed 3 --batch 6 --jobs $jobs --json > "$dir/jobs$jobs.jsonl" || fail "--jobs $jobs failed"
    merge "$dir/jobs$jobs.jsonl" | diff - "$dir/want" > /dev/null || fail "--jobs $jobs differs from the batch"
    "$sitl" --mission hover --seed 3 --batch 6 --jobs $jobs --time-limit 8 | grep -v 'seed [0-9]*: ok' > "$dir/table$jobs" ||
        fail "--jobs $jobs table"
done
diff "$dir/table1" "$dir/table4" > /dev/null || fail "the batch's table differs with --jobs 4: $(diff "$dir/table1" "$dir/table4" | head -5)"
grep -q "^outcomes: success" "$dir/table4" || fail "no outcomes line in the batch's table: $(tail -3 "$dir/table4")"

for k in 1 2 3; do "$sitl" --mission hover --seed 3 --batch 6 --shard "$k/3" --json > "$dir/shard$k.jsonl"; done
[ "$(wc -l < "$dir/shard1.jsonl")" -eq 2 ] || fail "shard 1/3 of 6 runs did not fly 2"
merge "$dir/shard3.jsonl" "$dir/shard1.jsonl" "$dir/shard2.jsonl" > "$dir/got" || fail "merge of the shards"
diff "$dir/got" "$dir/want" > /dev/null || fail "the shards merged differ from the batch"

command -v parallel > /dev/null || { "$src/tests/skip_or_fail.sh" "GNU parallel not installed (scripts/install-deps.sh)"; exit $?; }
for how in "--jobs 2" "--jobs 1 --sshlogin :"; do
    # shellcheck disable=SC2086
    "$src/scripts/campaign.sh" --condition 'hover|--mission hover' --seeds 6 --start 3 $how --sitl "$sitl" \
        --raw "$dir/raw.jsonl" > "$dir/report.md" 2> /dev/null || fail "campaign.sh $how"
    merge --bare "$dir/raw.jsonl" > "$dir/got" || fail "merge of campaign.sh $how"
    diff "$dir/got" "$dir/want" > /dev/null || fail "campaign.sh $how differs from the batch"
done
grep -q '^| hover | 6/6 (100.0 %) |' "$dir/report.md" || fail "no success row in campaign.sh's report"

# A seed twice with different results (here: another condition's binary would) is refused.
sed 's/"success":true/"success":false/' "$dir/shard1.jsonl" > "$dir/other.jsonl"
merge "$dir/shard1.jsonl" "$dir/other.jsonl" > /dev/null 2> "$dir/err" && fail "conflicting duplicates merged"
grep -q "found twice with different results" "$dir/err" || fail "no reason for the refusal: $(cat "$dir/err")"

# On a terminal (script(1) gives it one), the progress line.
if command -v script > /dev/null; then
    script -qec "\"$sitl\" --mission hover --seed 3 --batch 2 --json" /dev/null > "$dir/tty.txt" || fail "batch on a tty"
    grep -q "2/2 runs, 2 successful (100.0 %), 0:00 left" "$dir/tty.txt" || fail "no progress line: $(tail -c 300 "$dir/tty.txt")"
fi
echo "ok"

#!/usr/bin/env bash
# campaign_slurm.sh [--tasks T] [--out DIR] [--html PAGE] [campaign.sh's --seeds --start --only
#                   --condition --set --sitl] [-- SBATCH_OPTIONS...]
#
# The campaign of scripts/campaign.sh on a Slurm cluster: one job array of T tasks
# (sbatch --array=1-T --wait), task K flying every condition's seeds with --shard K/T
# (scripts/campaign_slurm_task.sh); then the tasks' files merged (campaign_merge.py, which
# fails unless every run is there) into DIR/runs.jsonl, with --html the campaign's HTML page
# (by dronecourse-report), and the report (campaign_report.py) into DIR/report.md and on
# stdout. The tree and its build must be at the same path on the compute nodes (a shared file
# system), as for any Slurm job. SBATCH_OPTIONS go to sbatch as they are
# (--partition, --time, --cpus-per-task ...).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
tasks=4
out=""
seeds=100
start=1
sitl="$root/build/host/sim_host/dronecourse-sitl"
pass=()
sbatch_args=()
html=""

die() { echo "campaign_slurm.sh: $*" >&2; exit 2; }
is_uint() { [[ $1 =~ ^[0-9]+$ ]]; }

while [ $# -gt 0 ]; do
    case $1 in
        --tasks) [ $# -ge 2 ] && is_uint "$2" && [ "$2" -gt 0 ] || die "--tasks takes a positive integer"; tasks=$2; shift 2 ;;
        --out) [ $# -ge 2 ] || die "--out takes a directory"; out=$2; shift 2 ;;
        --html) [ $# -ge 2 ] || die "--html takes a file name"; html=$2; shift 2 ;;
        --seeds) [ $# -ge 2 ] && is_uint "$2" && [ "$2" -gt 0 ] || die "--seeds takes a positive integer"; seeds=$2; shift 2 ;;
        --start) [ $# -ge 2 ] && is_uint "$2" || die "--start takes a non-negative integer"; start=$2; shift 2 ;;
        --sitl) [ $# -ge 2 ] || die "--sitl takes a path"; sitl=$2; shift 2 ;;
        --only|--condition|--set) [ $# -ge 2 ] || die "$1 takes a value"; pass+=("$1" "$2"); shift 2 ;;
        --) shift; sbatch_args=("$@"); break ;;
        -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option '$1'" ;;
    esac
done
command -v sbatch >/dev/null || die "sbatch not found: Slurm's client commands are needed (Debian slurm-client)"
[ -x "$sitl" ] || die "no SITL executable at $sitl"
sitl=$(cd "$(dirname "$sitl")" && pwd)/$(basename "$sitl")
[ -n "$out" ] || out=$(mktemp -d "${TMPDIR:-/tmp}/campaign-slurm.XXXXXX")
mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -f "$out"/task_*.jsonl

"$here/campaign.sh" --list-conditions --seeds "$seeds" --start "$start" "${pass[@]}" > "$out/conditions"
ncond=$(grep -c . "$out/conditions")
echo "campaign_slurm.sh: $ncond conditions x $seeds seeds in $tasks array tasks, files in $out" >&2

sbatch --wait --array="1-$tasks" --job-name=dronecourse-campaign --output="$out/task_%a.log" \
    "${sbatch_args[@]}" "$here/campaign_slurm_task.sh" "$out/conditions" "$sitl" "$start" "$seeds" "$tasks" "$out" \
    >&2 || die "the job array failed (its logs: $out/task_*.log)"

shopt -s nullglob
files=("$out"/task_*.jsonl)
[ ${#files[@]} -eq "$tasks" ] || die "${#files[@]} of $tasks tasks left their results (logs: $out/task_*.log)"
page=()
if [ -n "$html" ]; then
    # The report tool built with the SITL that flew, else the tree's.
    tool="$(dirname "$sitl")/dronecourse-report"
    [ -x "$tool" ] || tool="$root/build/host/sim_host/dronecourse-report"
    page=(--html "$html" --report-tool "$tool")
fi
python3 "$here/campaign_merge.py" --expect $((ncond * seeds)) "${page[@]}" "${files[@]}" > "$out/runs.jsonl"
python3 "$here/campaign_report.py" "$out/runs.jsonl" | tee "$out/report.md"

#!/usr/bin/env bash
# campaign.sh [--seeds N] [--start S] [--jobs J] [--only NAME] [--sitl PATH] [--raw FILE]
#             [--set NAME=VALUE]... [--condition 'NAME|ARGS']... [--sshlogin LOGIN]...
#             [--html PAGE] [--list-jobs | --list-conditions]
#
# A Monte Carlo campaign anyone can rerun: the standard conditions, N seeds each from S, flown by
# an already built dronecourse-sitl (nothing is rebuilt, so the numbers belong to that binary),
# J runs at a time on each host, by GNU parallel: this machine alone by default, or the
# --sshlogin hosts (parallel's syntax: [N/]user@host, ':' for this one), which need the tree at
# the same path (a shared home, or the same checkout and build). Prints one Markdown report
# (scripts/campaign_report.py) on stdout; the runs' JSON lines, one per run with its condition, go to --raw FILE (default: a temporary file whose
# name is printed on stderr) so the report can be remade or read further without flying again.
# --html PAGE also writes the campaign's HTML page (histograms of touchdown errors and flight
# times per condition) through campaign_merge.py, by the dronecourse-report beside the SITL.
# --set adds a parameter to every run (after the condition's own), to judge a change of setting
# on the standard set: --set TRK_MODEL=0 flies it all with the constant-velocity tracker.
# --condition replaces the standard set with the conditions given ('hover|--mission hover').
# --list-jobs prints the runs (condition, seed, arguments; one a line), --list-conditions the
# conditions ('NAME|ARGS', the --set ones included), and fly none: the input of
# scripts/campaign_slurm.sh and of any other engine.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
seeds=100
start=1
jobs=2
only=""
sitl="$root/build/host/sim_host/dronecourse-sitl"
raw=""
extra=()
logins=()
list_jobs=0
list_conditions=0
custom=()
html=""

die() { echo "campaign.sh: $*" >&2; exit 2; }
is_uint() { [[ $1 =~ ^[0-9]+$ ]]; }

while [ $# -gt 0 ]; do
    case $1 in
        --seeds) [ $# -ge 2 ] && is_uint "$2" && [ "$2" -gt 0 ] || die "--seeds takes a positive integer"; seeds=$2; shift 2 ;;
        --start) [ $# -ge 2 ] && is_uint "$2" || die "--start takes a non-negative integer"; start=$2; shift 2 ;;
        --jobs) [ $# -ge 2 ] && is_uint "$2" && [ "$2" -gt 0 ] || die "--jobs takes a positive integer"; jobs=$2; shift 2 ;;
        --only) [ $# -ge 2 ] || die "--only takes a condition name"; only=$2; shift 2 ;;
        --sitl) [ $# -ge 2 ] || die "--sitl takes a path"; sitl=$2; shift 2 ;;
        --raw) [ $# -ge 2 ] || die "--raw takes a file name"; raw=$2; shift 2 ;;
        --html) [ $# -ge 2 ] || die "--html takes a file name"; html=$2; shift 2 ;;
        --set) [ $# -ge 2 ] && [[ $2 =~ ^[A-Z][A-Z0-9_]*=[^[:space:]]+$ ]] || die "--set takes NAME=VALUE"
               extra+=(--set "$2"); shift 2 ;;
        --sshlogin) [ $# -ge 2 ] || die "--sshlogin takes a login (parallel's [N/]user@host or ':')"
                    logins+=(--sshlogin "$2"); shift 2 ;;
        --list-jobs) list_jobs=1; shift ;;
        --list-conditions) list_conditions=1; shift ;;
        --condition) [ $# -ge 2 ] && [[ $2 =~ ^[A-Za-z0-9_.-]+\|[^|]+$ ]] || die "--condition takes 'NAME|ARGS'"
                     custom+=("$2"); shift 2 ;;
        -h|--help) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option '$1'" ;;
    esac
done
[ "$list_jobs$list_conditions" != 00 ] || [ -x "$sitl" ] || die "no SITL executable at $sitl (build it: cmake --preset host && cmake --build --preset host)"

# The standard set: NAME, then the arguments that make it. The truck speeds bracket the nominal
# 4.2 m/s; the sonar landing is flown in the course's 3 m region and in a 20 m one; the last is
# the full mission on a non-RTK fix (0.5 m position and 0.1 m/s velocity noise).
conditions=(
    "full_truck_2|--mission full --set SIM_TRK_SPEED=2"
    "full_truck_4.2|--mission full --set SIM_TRK_SPEED=4.2"
    "full_truck_6|--mission full --set SIM_TRK_SPEED=6"
    "following_truck_2|--mission target_following --set SIM_TRK_SPEED=2"
    "following_truck_4.2|--mission target_following --set SIM_TRK_SPEED=4.2"
    "following_truck_6|--mission target_following --set SIM_TRK_SPEED=6"
    "sonar_landing_3m|--mission sonar_landing"
    "sonar_landing_20m|--mission sonar_landing --set SIM_PLAT_AREA=20 --set SL_AREA_SIZE=20"
    "full_truck_4.2_fix_0.5m|--mission full --set SIM_TRK_SPEED=4.2 --set SIM_POS_NOISE=0.5 --set SIM_VEL_NOISE=0.1"
)
[ ${#custom[@]} -eq 0 ] || conditions=("${custom[@]}")

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
selected=()
for c in "${conditions[@]}"; do
    name=${c%%|*}
    if [ -z "$only" ] || [ "$only" = "$name" ]; then selected+=("$c"); fi
done
if [ ${#selected[@]} -eq 0 ]; then
    die "no condition named '$only' (one of: $(printf '%s ' "${conditions[@]%%|*}"))"
fi

# One job a line: condition, seed, arguments (single blanks: they are parallel's columns).
for c in "${selected[@]}"; do
    name=${c%%|*}
    args=${c#*|}
    [ ${#extra[@]} -eq 0 ] || args="$args ${extra[*]}"
    for ((s = start; s < start + seeds; ++s)); do echo "$name $s $args"; done
done > "$work/jobs"

[ "$list_jobs" = 0 ] || { cat "$work/jobs"; exit 0; }
if [ "$list_conditions" = 1 ]; then
    for c in "${selected[@]}"; do
        if [ ${#extra[@]} -eq 0 ]; then echo "$c"; else echo "$c ${extra[*]}"; fi
    done
    exit 0
fi
command -v parallel >/dev/null || die "GNU parallel is not installed (scripts/install-deps.sh, Debian package parallel)"

total=$(wc -l < "$work/jobs")
hosts="this machine"
[ ${#logins[@]} -eq 0 ] || hosts="${logins[*]}"
echo "campaign.sh: $total runs, $jobs at a time on $hosts, with $sitl" >&2
# --keep-order: the lines come out in the jobs' order whichever run finished first; the columns
# of a job line (condition, seed, arguments) are appended to the worker's command line. A bar
# only on a terminal.
bar=()
[ -t 2 ] && bar=(--bar)
[ -n "$raw" ] || raw=$(mktemp "${TMPDIR:-/tmp}/campaign.XXXXXX.jsonl")
parallel --will-cite --keep-order --jobs "$jobs" "${logins[@]}" "${bar[@]}" --colsep ' ' \
    "$here/campaign_worker.sh" "$sitl" :::: "$work/jobs" > "$raw"
echo "campaign.sh: runs' JSON lines in $raw" >&2
if [ -n "$html" ]; then
    # The report tool built with the SITL that flew, else the tree's.
    tool="$(dirname "$sitl")/dronecourse-report"
    [ -x "$tool" ] || tool="$root/build/host/sim_host/dronecourse-report"
    python3 "$here/campaign_merge.py" --html "$html" --report-tool "$tool" "$raw" > /dev/null ||
        die "the campaign page could not be written"
    echo "campaign.sh: campaign page in $html" >&2
fi

# Which binary flew: its checksum always; the source tree's commit only for the tree's own build,
# since a --sitl binary may have been built from anything.
sum=$(sha256sum "$sitl" | cut -c1-12)
origin=""
if [ "$(cd "$(dirname "$sitl")" && pwd)/$(basename "$sitl")" = "$root/build/host/sim_host/dronecourse-sitl" ]; then
    origin="; built in this tree, at $(git -C "$root" describe --always --dirty 2>/dev/null || echo "unknown") when the campaign ran"
fi
echo "## Campaign: seeds $start-$((start + seeds - 1)), $total runs"
echo
echo "SITL \`$sitl\` (sha256 $sum$origin)."
[ ${#extra[@]} -eq 0 ] || { echo; echo "Every run with: ${extra[*]}"; }
echo
python3 "$here/campaign_report.py" "$raw"

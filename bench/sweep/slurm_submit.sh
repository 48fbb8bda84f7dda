#!/usr/bin/env bash
# Submits a sweep to Slurm (docs/benchmarking.md "Slurm"): a job array of
# N tasks (bench/sweep/slurm.sbatch, one shard each) whose --time comes
# from the sweep's budgets and --mem from the memory limit, its task logs
# under OUT/logs, and the merge as a job that waits for the array.
#
#   bench/sweep/slurm_submit.sh --shards N [--ltlmp EXE] [--isolate] [--memory-limit MIB]
#                               [--wait] [--dry-run] SWEEP.yaml OUT [-- SBATCH_OPTION...]
#
#   --shards N          array tasks, one shard each (required)
#   --ltlmp EXE         the ltlmp executable every node runs (default: build/release/apps/ltlmp, else ltlmp on PATH)
#   --isolate           each run in a process of its own (`sweep run --isolate`)
#   --memory-limit MIB  with --isolate: each run's address space; the tasks get --mem=MIB+512M
#   --wait              wait for the merge job (sbatch --wait); exit as it does
#   --dry-run           print the two sbatch commands, submit nothing
#   -- OPTIONS          passed to both sbatch calls (--partition, --account, --qos, ...)
#
# A task's --time is the largest over the shards of the sum of its runs'
# time limits plus 15 s a run (loading, validation), times 1.25, plus 5
# minutes; the merge gets 30 minutes. Prints the array's and the merge's
# job ids. Exit 2 on bad input.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { sed -n '7,17p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
shards="" ltlmp="" isolate=0 memory="" wait=0 dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=${2:?--shards needs N}; shift 2 ;;
    --ltlmp) ltlmp=${2:?--ltlmp needs EXE}; shift 2 ;;
    --isolate) isolate=1; shift ;;
    --memory-limit) memory=${2:?--memory-limit needs MIB}; shift 2 ;;
    --wait) wait=1; shift ;;
    --dry-run) dry=1; shift ;;
    -h|--help) usage ;;
    --*) echo "slurm_submit.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || usage
sweep=$(realpath "$1") out=$(realpath -m "$2"); shift 2
if [ $# -gt 0 ]; then
  [ "$1" = "--" ] || { echo "slurm_submit.sh: unexpected '$1' (sbatch options go after --)" >&2; exit 2; }
  shift
fi
extra=("$@")
[ -f "$sweep" ] || { echo "slurm_submit.sh: $sweep: no such sweep file" >&2; exit 2; }
case "$shards" in ''|*[!0-9]*|0) echo "slurm_submit.sh: --shards N: a whole number of at least 1 is required" >&2; exit 2 ;; esac
case "$memory" in *[!0-9]*) echo "slurm_submit.sh: --memory-limit takes MiB, a whole number" >&2; exit 2 ;; esac
[ -z "$memory" ] || [ "$isolate" -eq 1 ] ||
  { echo "slurm_submit.sh: --memory-limit is the limit of each run's own process: it needs --isolate" >&2; exit 2; }
if [ -z "$ltlmp" ]; then
  if [ -x "$here/../../build/release/apps/ltlmp" ]; then ltlmp=$here/../../build/release/apps/ltlmp; else ltlmp=$(command -v ltlmp || true); fi
fi
[ -n "$ltlmp" ] && [ -x "$ltlmp" ] || { echo "slurm_submit.sh: no ltlmp executable (build it, or --ltlmp EXE)" >&2; exit 2; }
ltlmp=$(realpath "$ltlmp")
# The sweep file is checked here (exit 2 with its message).
if ! err=$("$ltlmp" sweep list "$sweep" 2>&1 > /dev/null); then echo "$err" >&2; exit 2; fi

# Each shard's worst case: its runs' time limits (the id's t=T) and slack.
worst=0
for i in $(seq 1 "$shards"); do
  s=$("$ltlmp" sweep list "$sweep" --shard "$i/$shards" 2>/dev/null |
      awk -F'|' '{ for (k = 1; k <= NF; k++) if ($k ~ /^t=/) { t += substr($k, 3) + 15 } } END { printf "%d", t * 1.25 + 300 }')
  [ "$s" -gt "$worst" ] && worst=$s
done
minutes=$(( (worst + 59) / 60 ))
time_arg=$(printf '%d:%02d:00' $((minutes / 60)) $((minutes % 60)))
logs=$out/logs
env="ALL,SWEEP=$sweep,OUT=$out,LTLMP=$ltlmp,SHARDS=$shards"
[ "$isolate" -eq 1 ] && env+=",ISOLATE=1"
[ -n "$memory" ] && env+=",MEMORY_LIMIT=$memory"
array=(sbatch --parsable --array="1-$shards" --time="$time_arg" --output="$logs/task-%a.out" --export="$env")
[ -n "$memory" ] && array+=(--mem="$((memory + 512))M")
array+=("${extra[@]}" "$here/slurm.sbatch")
files=$(for i in $(seq 1 "$shards"); do printf '%q ' "$out/shard-$i-of-$shards.jsonl"; done)
merge_cmd="$(printf '%q' "$ltlmp") sweep merge $(printf '%q' "$sweep") $files--out $(printf '%q' "$out/merged.jsonl") --ompl-logs $(printf '%q' "$out/ompl") --db $(printf '%q' "$out/benchmark.db")"
merge=(sbatch --parsable --time=30:00 --output="$logs/merge.out" --export=ALL "${extra[@]}")
[ "$wait" -eq 1 ] && merge+=(--wait)
echo "slurm_submit.sh: $shards tasks of $(basename "$sweep"), --time=$time_arg each${memory:+, --mem=$((memory + 512))M}, logs in $logs" >&2
if [ "$dry" -eq 1 ]; then
  printf '%q ' "${array[@]}"; echo
  printf '%q ' "${merge[@]}" --dependency=afterok:JOB --wrap "$merge_cmd"; echo
  exit 0
fi
mkdir -p "$logs"
job=$("${array[@]}") || { echo "slurm_submit.sh: sbatch refused the array" >&2; exit 2; }
echo "array $job"
rc=0
merge_job=$("${merge[@]}" --dependency=afterok:"$job" --wrap "$merge_cmd") || rc=$?
echo "merge ${merge_job:-?} (after the array; its log $logs/merge.out)"
exit "$rc"

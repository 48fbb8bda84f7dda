#!/usr/bin/env bash
# One shard of a sweep per task of a Slurm job array (docs/benchmarking.md).
# The records go to a shared path; merge once every task has ended:
#
#   job=$(sbatch --parsable --array=1-N \
#           --export=ALL,SWEEP=/shared/sweep.yaml,OUT=/shared/results,LTLMP=/shared/ltlmp/build/release/apps/ltlmp \
#           bench/sweep/slurm.sbatch)
#   sbatch --dependency=afterok:$job --export=ALL --wrap \
#     "$LTLMP sweep merge /shared/sweep.yaml /shared/results/shard-*-of-N.jsonl --out /shared/results/merged.jsonl \
#        --ompl-logs /shared/results/ompl --db /shared/results/benchmark.db"
#
# Environment: SWEEP (the sweep file), OUT (a folder every node can write),
# LTLMP (the executable; default ltlmp on PATH), SHARDS (N; default the
# array's task count; give it when resubmitting only some tasks, e.g.
# --array=3,7 with SHARDS=8). Array task I runs shard I/N: the array must be
# 1-based (--array=1-N). A task that is resubmitted, or requeued after a
# node failure, resumes its shard: runs already recorded are skipped, and
# its log is appended to (--open-mode=append), not overwritten. Without
# SHARDS an array that is not 1-N (a resubmission of some tasks) is refused:
# its task count is not the sweep's shard count. ISOLATE=1 runs each run in
# a process of its own (`sweep run --isolate`), MEMORY_LIMIT=MIB limits it.
# bench/sweep/slurm_submit.sh submits this with --time and --mem from the
# sweep's budgets, the logs under OUT and the merge.
#SBATCH --job-name=ltlmp-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=ltlmp-sweep-%A_%a.out
#SBATCH --open-mode=append
#SBATCH --requeue
set -euo pipefail
: "${SWEEP:?slurm.sbatch: set SWEEP to the sweep file (sbatch --export=ALL,SWEEP=...,OUT=...)}"
: "${OUT:?slurm.sbatch: set OUT to a shared results folder}"
: "${SLURM_ARRAY_TASK_ID:?slurm.sbatch: submit it as a job array (sbatch --array=1-N)}"
ltlmp=${LTLMP:-ltlmp}
if [ -z "${SHARDS:-}" ] && { [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] ||
     [ "${SLURM_ARRAY_TASK_MAX:-${SLURM_ARRAY_TASK_COUNT:?}}" != "${SLURM_ARRAY_TASK_COUNT:?}" ]; }; then
  echo "slurm.sbatch: the array is ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX} with ${SLURM_ARRAY_TASK_COUNT} tasks," \
       "not 1-N: set SHARDS to the sweep's shard count when resubmitting some tasks (--export=ALL,SHARDS=N,...)" >&2
  exit 2
fi
shards=${SHARDS:-$SLURM_ARRAY_TASK_COUNT}
mkdir -p "$OUT"
echo "ltlmp sweep: job ${SLURM_ARRAY_JOB_ID:-?} task $SLURM_ARRAY_TASK_ID: shard $SLURM_ARRAY_TASK_ID/$shards on $(hostname)" >&2
isolate=()
[ "${ISOLATE:-0}" = 1 ] && isolate=(--isolate)
[ -n "${MEMORY_LIMIT:-}" ] && isolate+=(--memory-limit "$MEMORY_LIMIT")
exec "$ltlmp" sweep run "$SWEEP" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID-of-$shards.jsonl" "${isolate[@]}"

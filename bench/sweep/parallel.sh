#!/usr/bin/env bash
# Runs a sweep (docs/benchmarking.md) as N shards under GNU parallel, on this
# machine or over ssh hosts, then merges the shards: checks that every run is
# recorded once and writes the merged records, one OMPL benchmark log per
# experiment and Planner Arena's SQLite database.
#
#   bench/sweep/parallel.sh [--shards N] [--jobs J] [--sshlogin LOGINS] [--ltlmp EXE]
#                           [--isolate [--memory-limit MIB]] SWEEP.yaml OUTDIR
#
#   --shards N          shards (default: the number of jobs)
#   --jobs J            shards at a time on each host (default: this machine's cores)
#   --sshlogin LOGINS   GNU parallel's --sshlogin, e.g. "4/node1,4/node2" or ":" (this machine);
#                       OUTDIR, SWEEP, the scenarios and EXE must be at the same path on every host
#                       (a shared file system)
#   --ltlmp EXE         the ltlmp executable (default: build/release/apps/ltlmp, else ltlmp on PATH)
#   --isolate           each run in a process of its own (`sweep run --isolate`): crashes, kills and
#                       allocations past --memory-limit MIB are recorded with their cause
#
# OUTDIR gets shard-I-of-N.jsonl (the records), shard-I-of-N.log (each
# shard's progress), merged.jsonl, ompl/*.log and benchmark.db. Running the
# same command again resumes: each shard skips the runs already in its file.
# Exit: 0 when every run is recorded once, 1 when some are missing, 2 on bad
# input.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { sed -n '7,18p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
shards="" jobs="" sshlogin="" ltlmp="" isolate=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=${2:?--shards needs N}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs J}; shift 2 ;;
    --sshlogin) sshlogin=${2:?--sshlogin needs LOGINS}; shift 2 ;;
    --ltlmp) ltlmp=${2:?--ltlmp needs EXE}; shift 2 ;;
    --isolate) isolate+=" --isolate"; shift ;;
    --memory-limit) isolate+=" --memory-limit $(printf '%q' "${2:?--memory-limit needs MIB}")"; shift 2 ;;
    -h|--help) usage ;;
    --*) echo "parallel.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[ $# -eq 2 ] || usage
sweep=$(realpath "$1")
out=$(realpath -m "$2")
[ -f "$sweep" ] || { echo "parallel.sh: $1: no such sweep file" >&2; exit 2; }
command -v parallel >/dev/null || { echo "parallel.sh: GNU parallel not found (apt-get install parallel)" >&2; exit 2; }
if [ -z "$ltlmp" ]; then
  if [ -x "$here/../../build/release/apps/ltlmp" ]; then ltlmp=$here/../../build/release/apps/ltlmp; else ltlmp=$(command -v ltlmp || true); fi
fi
[ -n "$ltlmp" ] && [ -x "$ltlmp" ] || { echo "parallel.sh: no ltlmp executable (build it, or --ltlmp EXE)" >&2; exit 2; }
ltlmp=$(realpath "$ltlmp")
jobs=${jobs:-$(nproc)}
shards=${shards:-$jobs}
case "$shards$jobs" in *[!0-9]*|"") echo "parallel.sh: --shards and --jobs take whole numbers" >&2; exit 2 ;; esac
[ "$shards" -ge 1 ] || { echo "parallel.sh: --shards must be at least 1" >&2; exit 2; }
# A signal before parallel starts stops here too (see below).
pid="" signalled=""
stop() { signalled=$1; if [ -n "$pid" ]; then kill -INT "$pid" 2>/dev/null || true; fi; }
trap 'stop 143' TERM
trap 'stop 130' INT
# The sweep file is checked once here (exit 2 with its message) before any shard starts.
"$ltlmp" sweep list "$sweep" >/dev/null
mkdir -p "$out/ompl"
if [ -n "$signalled" ]; then echo "parallel.sh: stopped by a signal before any shard started" >&2; exit "$signalled"; fi

q() { printf '%q' "$1"; }
args=(--jobs "$jobs" --joblog "$out/joblog.txt")
[ -n "$sshlogin" ] && args+=(--sshlogin "$sshlogin")
echo "parallel.sh: $shards shards of $(basename "$sweep"), $jobs at a time${sshlogin:+ on $sshlogin}, into $out" >&2
# Each shard's records go to its own file; its progress to its own log.
# parallel runs in the background so that a signal to this script reaches
# it: SIGTERM or SIGINT here is SIGINT to parallel, which stops its shards
# (SIGTERM to each, then KILL: --termseq; a shard stops the run in progress,
# unrecorded) and exits; this script waits for it, so that nothing is left
# running when it exits and an immediate resume cannot meet a live shard
# (which `sweep run` refuses anyway: one writer per record file).
rm -f "$out/joblog.txt"
parallel "${args[@]}" \
  "$(q "$ltlmp") sweep run $(q "$sweep") --shard {}/$shards --out $(q "$out")/shard-{}-of-$shards.jsonl$isolate 2>$(q "$out")/shard-{}-of-$shards.log" \
  ::: $(seq 1 "$shards") &
pid=$!
rc=0
while kill -0 "$pid" 2>/dev/null; do
  wait "$pid" && rc=0 || rc=$?
done
trap - TERM INT
# Failed shards from the joblog (parallel's exit status is capped and counts
# the jobs it never started after a signal as failed).
# (The shards parallel stops on a signal are not in it.)
failed=0 finished=0
if [ -f "$out/joblog.txt" ]; then
  failed=$(awk -F'\t' 'NR > 1 && ($7 != 0 || $8 != 0) { n++ } END { print n + 0 }' "$out/joblog.txt")
  finished=$(awk -F'\t' 'NR > 1 && $7 == 0 && $8 == 0 { n++ } END { print n + 0 }' "$out/joblog.txt")
fi
if [ -n "$signalled" ]; then
  echo "parallel.sh: stopped by a signal: $finished of $shards shards had finished and $failed failed, the others were stopped or never started; run the same command again to resume" >&2
  exit "$signalled"
fi
if [ "$failed" -gt 0 ] || [ "$rc" -ne 0 ]; then
  echo "parallel.sh: $failed of $shards shards failed (their logs: $out/shard-*-of-$shards.log); run again to resume" >&2
fi
files=()
for i in $(seq 1 "$shards"); do
  [ -f "$out/shard-$i-of-$shards.jsonl" ] && files+=("$out/shard-$i-of-$shards.jsonl")
done
[ ${#files[@]} -gt 0 ] || { echo "parallel.sh: no shard wrote records" >&2; exit 1; }
"$ltlmp" sweep merge "$sweep" "${files[@]}" --out "$out/merged.jsonl" --ompl-logs "$out/ompl" --db "$out/benchmark.db"

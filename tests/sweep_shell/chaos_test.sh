#!/usr/bin/env bash
# Chaos on a sweep (CTest: sweep_chaos): 50 runs in 4 shards under
# bench/sweep/parallel.sh, every other round with --isolate; in each of
# ROUNDS rounds (default 24) a random SIGTERM or SIGKILL after a random
# time to a random one of: the driver (parallel.sh), GNU parallel, a shard,
# an isolated run's process; then SIGTERM to the driver if it is still at
# work (as its user would stop it). Drivers killed with SIGKILL leave parallel and
# its shards running on into the next rounds (whose shards then meet their
# files' locks), then are killed with SIGKILL, as a cluster's scheduler
# ends a cancelled job. Then, once nothing is left running, the
# documented resume (the same command again): exit 0, every run recorded
# exactly once (`sweep merge` without --dedupe), no torn line in any file.
#
#   chaos_test.sh LTLMP WORKDIR [ROUNDS] [SEED]
set -euo pipefail
ltlmp=$1 work=$2 rounds=${3:-24} seed=${4:-20261225}
src=$(cd "$(dirname "$0")/../.." && pwd)
py=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel not installed (scripts/setup-debian.sh: parallel)"
rm -rf "$work"; mkdir -p "$work"
SECONDS=0
RANDOM=$seed
sweep=$work/chaos.yaml
out=$work/out
# 50 runs of 1-1.6 s each (the cabinet's HOLD has no path: every run
# spends a whole query time): about 32 s of work on 2 cores, so that most
# rounds find shards at work.
printf '%s\n' "name: chaos" "scenario_dir: $src/data/scenarios" "scenes:" \
  "  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}" \
  "budgets: [{query_time: 1, time_limit: 60}, {query_time: 1.5, time_limit: 60}]" \
  "seeds: {from: 1, to: 25}" > "$sweep"
[ "$("$ltlmp" sweep list "$sweep" 2>/dev/null | wc -l)" -eq 50 ] || fail "the chaos sweep does not have 50 runs"
driver_cmd() {  # round $1
  local iso=()
  [ $(($1 % 2)) -eq 1 ] && iso=(--isolate)
  bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 4 --jobs 2 "${iso[@]}" "$sweep" "$out"
}
exe=$(realpath "$ltlmp")
running() { pgrep -f "sweep run $sweep" > /dev/null || pgrep -f "joblog $out/joblog" > /dev/null; }
# The ltlmp processes of the sweep: shards (PPID not one of them) and
# isolated runs (forked by a shard: same command line).
ltlmps() { pgrep -f "^$exe sweep run $sweep" || true; }
shards() { local all; all=" $(ltlmps | tr '\n' ' ') "; for p in $all; do [[ $all == *" $(ppid "$p") "* ]] || echo "$p"; done; }
runs() { local all; all=" $(ltlmps | tr '\n' ' ') "; for p in $all; do [[ $all == *" $(ppid "$p") "* ]] && echo "$p"; done; true; }
ppid() { awk '{ print $4 }' "/proc/$1/stat" 2>/dev/null || echo 0; }
pick() { local a=(); mapfile -t a; [ ${#a[@]} -gt 0 ] && echo "${a[RANDOM % ${#a[@]}]}"; true; }
declare -A sent=()
left=""  # processes a killed driver left running at the end of the round before
for round in $(seq 1 "$rounds"); do
  driver_cmd "$round" > "$work/round-$round.log" 2>&1 & driver=$!
  d=$((4 + RANDOM % 17)); sleep "$((d / 10)).$((d % 10))"   # 0.4 to 2 s
  if ((RANDOM % 2)); then signal=KILL; else signal=TERM; fi
  target="" what=""
  case $((RANDOM % 4)) in
    0) target=$driver what=driver ;;
    1) target=$({ pgrep -f "joblog $out/joblog" || true; } | pick) what=parallel ;;
    2) target=$(shards | pick) what=shard ;;
    3) if [ $((round % 2)) -eq 1 ]; then target=$(runs | pick) what=run; else target=$(shards | pick) what=shard; fi ;;
  esac
  if [ -n "$target" ] && kill -"$signal" "$target" 2>/dev/null; then
    sent[$what-$signal]=$((${sent[$what-$signal]:-0} + 1))
    echo "round $round: SIG$signal to the $what ($target)"
  else
    echo "round $round: no $what to signal (SIG$signal)"
  fi
  echo "round $round: $(cat "$out"/shard-*-of-4.jsonl 2>/dev/null | wc -l) records" >> "$work/progress.txt"
  # Then the user's SIGTERM to a driver still at work, and it ends (its
  # parallel and shards stopped, or left running when it was killed); at
  # most 60 s.
  sleep 0.3
  kill -TERM "$driver" 2>/dev/null || true
  for _ in $(seq 600); do kill -0 "$driver" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$driver" 2>/dev/null && fail "round $round: the driver still runs after 60 s"
  wait "$driver" 2>/dev/null || true
  # What a killed driver left running goes on into the next round, then is
  # killed as a cluster's scheduler ends a cancelled job's processes.
  for p in $left; do kill -KILL "$p" 2>/dev/null && sent[orphan-KILL]=$((${sent[orphan-KILL]:-0} + 1)); done
  left="$({ pgrep -f "joblog $out/joblog" || true; } | tr '\n' ' ')$(ltlmps | tr '\n' ' ')"
done
echo "signals sent: $(for k in "${!sent[@]}"; do printf '%s=%s ' "$k" "${sent[$k]}"; done)"
[ "${#sent[@]}" -ge 4 ] || fail "fewer than 4 kinds of (target, signal) were hit"
# What killed drivers left running finishes or is stopped by its own parallel.
for _ in $(seq 1200); do running || break; sleep 0.1; done
running && fail "shards still running 120 s after the last round"

echo "== the documented resume"
bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 4 --jobs 2 "$sweep" "$out" > "$work/resume.log" 2>&1 ||
  { cat "$work/resume.log"; fail "the resume did not complete"; }
"$ltlmp" sweep merge "$sweep" "$out"/shard-*-of-4.jsonl --out "$work/merged.jsonl" ||
  fail "the merge after the resume failed (a run missing or recorded twice)"
"$py" - "$out" "$work/merged.jsonl" <<'PY'
import glob, json, sys
ids = []
for f in sorted(glob.glob(sys.argv[1] + "/shard-*-of-4.jsonl")):
    data = open(f).read()
    assert data == "" or data.endswith("\n"), f + ": a torn last line"
    for n, line in enumerate(data.splitlines(), 1):
        r = json.loads(line)  # no torn line inside
        ids.append(r["id"])
assert len(ids) == 50 and len(set(ids)) == 50, (len(ids), len(set(ids)))
merged = [json.loads(l) for l in open(sys.argv[2])]
statuses = {}
for r in merged:
    statuses[r["status"]] = statuses.get(r["status"], 0) + 1
print("every run once:", len(merged), "records", statuses)
PY
echo "sweep_chaos: $rounds rounds, passed in $SECONDS s"

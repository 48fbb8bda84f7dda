#!/usr/bin/env bash
# `ltlmp sweep run --isolate` for real (CTest: sweep_isolate): each run in a
# process of its own under rlimits.
#  1. a run that allocates past --memory-limit (the naive abstraction of
#     PR2-2 k8, Dijkstra: hundreds of MiB a second) is recorded
#     out_of_memory with its peak memory, and the shard's other runs
#     complete; the OMPL log has the status and the memory limit;
#  2. a run's process sent SIGSEGV (as a fault would end it) is recorded
#     crashed (SIGSEGV), the next one sent SIGKILL killed (SIGKILL), the
#     third completes; a resume has nothing left to run;
#  3. SIGKILL to the shard takes its run's process with it; SIGTERM to the
#     shard stops it with exit 143, the run in progress not recorded.
#
#   isolate_test.sh LTLMP WORKDIR
set -euo pipefail
ltlmp=$1 work=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
py=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
SECONDS=0
lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }
# The process running the shard's current run (the shard's only child), once
# it is another than $2; at most 60 s.
child_of() {
  local c
  for _ in $(seq 600); do
    c=$(pgrep -P "$1" | head -n1 || true)
    if [ -n "$c" ] && [ "$c" != "${2:-}" ]; then echo "$c"; return 0; fi
    sleep 0.1
  done
  fail "no run process under shard $1 after 60 s"
}
# Running (a zombie left to an init that does not reap is not).
alive() { [ -r "/proc/$1/stat" ] && ! awk '{ exit $3 == "Z" ? 0 : 1 }' "/proc/$1/stat" 2>/dev/null; }
wait_lines() {  # $1 has $2 complete lines, at most 60 s
  for _ in $(seq 600); do [ "$(lines "$1")" -ge "$2" ] && return 0; sleep 0.1; done; fail "$1: no line $2 after 60 s"
}

echo "== a run past its memory limit: out_of_memory, the others complete"
printf '%s\n' "name: oom" "scenario_dir: $src/data/scenarios" "scenes:" \
  "  - {name: cabinet, file: cabinet.yaml, tasks: [stow], seeds: [1, 2]}" \
  "  - {name: big, file: pr2_2_k8.yaml, tasks: [phi2], planners: [none], abstractions: [naive]}" \
  "budgets: [{query_time: 0.3, time_limit: 60}]" > "$work/oom.yaml"
"$ltlmp" sweep run "$work/oom.yaml" --out "$work/oom.jsonl" --isolate --memory-limit 200 2> "$work/oom.log" ||
  { cat "$work/oom.log"; fail "the shard did not complete"; }
grep -q "big|phi2|.*: out_of_memory" "$work/oom.log" || { cat "$work/oom.log"; fail "no out_of_memory line"; }
"$ltlmp" sweep merge "$work/oom.yaml" "$work/oom.jsonl" --out "$work/oom-merged.jsonl" --ompl-logs "$work/oom-ompl"
"$py" - "$work/oom-merged.jsonl" <<'PY'
import json, sys
recs = {r["scene"] + str(r["seed"]): r for r in map(json.loads, open(sys.argv[1]))}
big = recs["big1"]
assert big["status"] == "out_of_memory" and not big["valid"], big
assert "200 MiB" in big["error"], big["error"]
assert 20 < big["peak_rss_mib"] <= 200, big["peak_rss_mib"]
assert big["isolated"]["memory_mib"] == 200 and big["formula"].startswith("F(drink1@cus2"), big
for k in ("cabinet1", "cabinet2"):
    assert recs[k]["status"] == "solved" and recs[k]["valid"] and recs[k]["peak_rss_mib"] > 0, recs[k]
print("out of memory recorded (peak %.1f MiB), the other runs solved" % big["peak_rss_mib"])
PY
log=$(ls "$work"/oom-ompl/oom.big.*.log)
grep -q "^200 MB per run$" "$log" || fail "$log: no '200 MB per run'"
grep -q "|out_of_memory|" "$log" || fail "$log: no out_of_memory in the status enum"
grep -q "^memory REAL$" "$log" || fail "$log: no memory property"

echo "== a run's process sent SIGSEGV, the next SIGKILL: crashed, killed, the third completes"
printf '%s\n' "name: faults" "scenario_dir: $src/data/scenarios" "scenes:" \
  "  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}" "budgets: [{query_time: 1, time_limit: 60}]" \
  "seeds: [1, 2, 3]" > "$work/faults.yaml"
rec=$work/faults.jsonl
"$ltlmp" sweep run "$work/faults.yaml" --out "$rec" --isolate 2> "$work/faults.log" & shard=$!
c1=$(child_of "$shard"); sleep 0.2; kill -SEGV "$c1"
wait_lines "$rec" 1
c2=$(child_of "$shard" "$c1"); sleep 0.2; kill -KILL "$c2"
wait "$shard" || { cat "$work/faults.log"; fail "the shard did not complete after its runs' faults"; }
"$py" - "$rec" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
assert [r["seed"] for r in recs] == [1, 2, 3], recs
assert (recs[0]["status"], recs[0]["signal"]) == ("crashed", "SIGSEGV"), recs[0]
assert (recs[1]["status"], recs[1]["signal"]) == ("killed", "SIGKILL"), recs[1]
assert recs[2]["status"] == "solved" and recs[2]["valid"], recs[2]
assert all(not r["valid"] for r in recs[:2]) and all(r["id"] and r["provenance"] for r in recs)
print("crashed (SIGSEGV), killed (SIGKILL), solved")
PY
"$ltlmp" sweep run "$work/faults.yaml" --out "$rec" --isolate 2>&1 | grep -q "0 to run" || fail "the resume ran again"
"$ltlmp" sweep merge "$work/faults.yaml" "$rec" -q

echo "== SIGKILL to the shard takes its run with it; SIGTERM: exit 143, the run not recorded"
rec=$work/stop.jsonl
"$ltlmp" sweep run "$work/faults.yaml" --out "$rec" --isolate -q & shard=$!
c=$(child_of "$shard"); sleep 0.2
kill -KILL "$shard"; wait "$shard" 2>/dev/null || true
for _ in $(seq 50); do alive "$c" || break; sleep 0.1; done
! alive "$c" || fail "run process $c outlived its killed shard"
[ "$(lines "$rec")" -eq 0 ] || fail "a run of the killed shard was recorded"
"$ltlmp" sweep run "$work/faults.yaml" --out "$rec" --isolate 2> "$work/stop.log" & shard=$!
wait_lines "$rec" 1
c=$(child_of "$shard"); sleep 0.2
kill -TERM "$shard"; rc=0; wait "$shard" || rc=$?
[ "$rc" -eq 143 ] || { cat "$work/stop.log"; fail "SIGTERM: exit $rc, expected 143"; }
grep -q "interrupted (SIGTERM)" "$work/stop.log" || { cat "$work/stop.log"; fail "no 'interrupted' line"; }
! alive "$c" || fail "run process $c outlived its stopped shard"
[ "$(lines "$rec")" -eq 1 ] || fail "$(lines "$rec") records after SIGTERM in the second run, expected 1"
"$ltlmp" sweep run "$work/faults.yaml" --out "$rec" --isolate -q
"$ltlmp" sweep merge "$work/faults.yaml" "$rec" -q

echo "sweep_isolate: passed in $SECONDS s"

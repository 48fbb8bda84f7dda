#!/usr/bin/env bash
# The sweep's shell paths for real (CTest: sweep_parallel):
#  1. tests/sweep/data/tiny.yaml as 1 shard and as 4 shards under GNU parallel
#     (bench/sweep/parallel.sh, the 4 through --sshlogin 2/: , this machine):
#     the same set of run records (parameters, status, valid);
#  2. a shard killed with SIGKILL mid-run (and a torn last line, as a kill
#     mid-write leaves), then one stopped by SIGTERM, each restarted: complete,
#     no run twice;
#  3. bench/plot's table and plot from the merged records;
#  4. the OMPL logs read by OMPL's own ompl_benchmark_statistics (Debian's
#     ompl-demos) give the same database as `ltlmp sweep ompl-db`;
#  5. SIGTERM to parallel.sh mid-sweep: exit 143, no shard nor parallel left
#     running, and the immediate resume records every run exactly once.
#
#   parallel_test.sh LTLMP WORKDIR
set -euo pipefail
ltlmp=$1 work=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
py=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel not installed (scripts/setup-debian.sh: parallel)"
stats=$(command -v ompl_benchmark_statistics || true)
[ -n "$stats" ] || fail "OMPL's ompl_benchmark_statistics not installed (scripts/setup-debian.sh: ompl-demos)"
rm -rf "$work"; mkdir -p "$work"
tiny=$src/tests/sweep/data/tiny.yaml
SECONDS=0

echo "== 1 shard and 4 shards"
bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 1 --jobs 1 "$tiny" "$work/one"
bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 4 --jobs 2 --sshlogin 2/: "$tiny" "$work/four"
for i in 1 2 3 4; do
  [ -s "$work/four/shard-$i-of-4.jsonl" ] || fail "shard $i of 4 wrote no records"
  "$ltlmp" sweep list "$tiny" --shard $i/4 > "$work/four/list-$i.txt" 2>/dev/null
done
# The same runs, parameters and outcomes; each shard's records carry their shard.
"$py" - "$work/one/merged.jsonl" "$work/four/merged.jsonl" "$work/four" <<'PY'
import json, sys
keys = ("id", "sweep", "scene", "scenario", "task", "abstraction", "search", "planner", "reuse",
        "query_time", "time_limit", "seed", "status", "valid")
def load(p):
    return [json.loads(l) for l in open(p)]
one, four = load(sys.argv[1]), load(sys.argv[2])
assert len(one) == 30, len(one)
a = sorted(tuple(r[k] for k in keys) for r in one)
b = sorted(tuple(r[k] for k in keys) for r in four)
assert a == b, [x for x in a if x not in b][:3]
assert all(r["status"] == "solved" and r["valid"] for r in one), "a tiny run failed"
assert {r["shard"] for r in one} == {"1/1"}
assert {r["shard"] for r in four} == {"1/4", "2/4", "3/4", "4/4"}
for i in range(1, 5):
    recs = load(f"{sys.argv[3]}/shard-{i}-of-4.jsonl")
    listed = open(f"{sys.argv[3]}/list-{i}.txt").read().split("\n")[:-1]
    assert [r["id"] for r in recs] == listed, (i, [r["id"] for r in recs], listed)  # its shard, in sweep order
    assert all(r["machine"]["host"] and r["machine"]["cores"] >= 1 for r in recs)
print("same 30 run records from 1 shard and 4 shards")
PY

echo "== the plots read the merged records"
"$py" "$src/bench/plot/table51_e2e.py" "$work/four/merged.jsonl" > "$work/table.md"
[ "$(grep -c '^| Baxter \|^| PR2-1 \|^| blocker ' "$work/table.md")" -eq 10 ] || { cat "$work/table.md"; fail "table51_e2e.py: expected 10 rows"; }
grep -q '^| blocker | serve | naive | RRTConnect | 3 / 3 / 3 |' "$work/table.md" || fail "table51_e2e.py: no blocker row"
"$py" "$src/bench/plot/sweep.py" "$work/four/merged.jsonl" "$work/tiny.svg"
grep -q '<svg' "$work/tiny.svg" || fail "sweep.py wrote no SVG"

echo "== a shard killed mid-run, then stopped by SIGTERM, restarted each time"
# kill.yaml: 4 cabinet runs of about 0.3 s each (the HOLD into the cabinet
# has no path and spends its whole query time).
kill_sweep=$src/tests/sweep/data/kill.yaml
rec=$work/kill/shard-1-of-1.jsonl
mkdir -p "$work/kill"
count() { if [ -f "$rec" ]; then wc -l < "$rec"; else echo 0; fi; }   # complete lines
wait_records() {  # until the file has $1 complete lines, at most 60 s
  for _ in $(seq 600); do [ "$(count)" -ge "$1" ] && return 0; sleep 0.1; done; fail "no record $1 after 60 s"
}
"$ltlmp" sweep run "$kill_sweep" --out "$rec" -q & pid=$!
wait_records 1; sleep 0.1
kill -KILL "$pid"; wait "$pid" 2>/dev/null || true
n=$(count); [ "$n" -ge 1 ] && [ "$n" -lt 4 ] || fail "after SIGKILL: $n records, expected 1 to 3"
printf '{"sweep":"kill","id":"cabinet|stow|manipul' >> "$rec"   # a write cut short
"$ltlmp" sweep run "$kill_sweep" --out "$rec" > "$work/kill/resume1.log" 2>&1 & pid=$!
wait_records $((n + 1)); sleep 0.1
kill -TERM "$pid"; rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 143 ] || fail "SIGTERM: exit $rc, expected 143"
grep -q "cut a torn last line" "$work/kill/resume1.log" || fail "the torn line was not reported"
grep -q "interrupted (SIGTERM)" "$work/kill/resume1.log" || fail "the interrupted run was not reported"
m=$(count); [ "$m" -gt "$n" ] || fail "the first resume recorded nothing"
"$ltlmp" sweep run "$kill_sweep" --out "$rec" 2> "$work/kill/resume2.log"
grep -q "$m already in" "$work/kill/resume2.log" || fail "the second resume did not skip the $m recorded runs"
"$ltlmp" sweep merge "$kill_sweep" "$rec" --out "$work/kill/merged.jsonl"   # exit 1 on a missing or doubled run
[ "$(count)" -eq 4 ] || fail "$(count) records, expected 4"
"$ltlmp" sweep run "$kill_sweep" --out "$rec" 2>&1 | grep -q "0 to run" || fail "a complete shard ran again"
echo "killed after $n records, stopped after $m, completed with 4, none twice"

echo "== OMPL's statistics script on the logs"
logs=()
while IFS= read -r f; do logs+=("$f"); done < <(LC_ALL=C ls "$work"/four/ompl/*.log)
[ ${#logs[@]} -eq 3 ] || fail "${#logs[@]} OMPL logs, expected 3 (one per scene and task)"
( cd "$work" && "$stats" -d "$work/ompl-script.db" "${logs[@]}" > "$work/ompl-script.out" 2>&1 ) ||
  { cat "$work/ompl-script.out"; fail "ompl_benchmark_statistics could not read the logs"; }
"$ltlmp" sweep ompl-db "${logs[@]}" --db "$work/ompl-ltlmp.db"
"$py" - "$work/ompl-script.db" "$work/ompl-ltlmp.db" "$work/four/benchmark.db" <<'PY'
import sqlite3, sys
a, b = sqlite3.connect(sys.argv[1]), sqlite3.connect(sys.argv[2])
def objects(c):
    return sorted(c.execute("SELECT type, name FROM sqlite_master WHERE name NOT LIKE 'sqlite_%'"))
assert objects(a) == objects(b), (objects(a), objects(b))
for (kind, t) in objects(a):
    cols = lambda c: [(r[1], r[2]) for r in c.execute(f"PRAGMA table_info({t})")]
    assert cols(a) == cols(b), (t, cols(a), cols(b))
    if kind == "table":
        ra, rb = list(a.execute(f"SELECT * FROM {t} ORDER BY 1, 2")), list(b.execute(f"SELECT * FROM {t} ORDER BY 1, 2"))
        assert ra == rb, (t, ra[:2], rb[:2])
# What Planner Arena reads (its server.R): these tables and columns.
need = {"experiments": {"id", "name", "version", "totaltime", "timelimit", "runcount", "hostname", "date"},
        "plannerConfigs": {"id", "name", "settings"}, "enums": {"name", "value", "description"},
        "runs": {"id", "experimentid", "plannerid", "time", "solved"}, "progress": {"runid", "time"}}
for t, cs in need.items():
    have = {r[1] for r in b.execute(f"PRAGMA table_info({t})")}
    assert cs <= have, (t, cs - have)
merged = sqlite3.connect(sys.argv[3])
n = merged.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
assert objects(merged) == objects(b)
assert n == 30, n
print(f"OMPL's script and ltlmp sweep ompl-db: same tables, columns and rows ({n} runs)")
PY
echo "== SIGTERM to parallel.sh: parallel and its shards stop with it, an immediate resume records every run once"
printf '%s\n' "name: slow" "scenario_dir: $src/data/scenarios" "scenes:" \
  "  - {name: cabinet, file: cabinet.yaml, tasks: [stow]}" "budgets: [{query_time: 1, time_limit: 60}]" \
  "seeds: {from: 1, to: 8}" > "$work/slow.yaml"
rc=0
bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 4 --jobs 2 "$work/slow.yaml" "$work/slow" 2> "$work/slow.err" &
driver=$!
sleep 3
kill -TERM "$driver"
wait "$driver" || rc=$?
[ "$rc" -eq 143 ] || { cat "$work/slow.err"; fail "parallel.sh exit $rc after SIGTERM, expected 143"; }
grep -q "stopped by a signal" "$work/slow.err" || { cat "$work/slow.err"; fail "no 'stopped by a signal' line"; }
! pgrep -f "sweep run $work/slow.yaml" > /dev/null || fail "shards still running after parallel.sh exited"
! pgrep -f "joblog $work/slow/joblog" > /dev/null || fail "GNU parallel still running after parallel.sh exited"
bash "$src/bench/sweep/parallel.sh" --ltlmp "$ltlmp" --shards 4 --jobs 2 "$work/slow.yaml" "$work/slow" 2> "$work/slow2.err" ||
  { cat "$work/slow2.err"; fail "the resume did not complete"; }
n=$(cat "$work/slow/"shard-*-of-4.jsonl | wc -l)
[ "$n" -eq 8 ] || fail "$n records after the resume, expected 8 (each run once)"

echo "sweep_parallel: passed in $SECONDS s"

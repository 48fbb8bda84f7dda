#!/usr/bin/env bash
# bench/sweep/slurm.sbatch for real (CTest: sweep_slurm, label slurm): a
# single-node Slurm on localhost (Debian's slurm-wlm and munge), its daemons
# started here with a configuration, key and state of their own in a
# temporary folder and stopped on exit; tests/sweep/data/tiny.yaml as a job
# array of 4 tasks (sbatch --wait), merged by a dependent job, checked.
# Exit 77 (CTest: skipped) with "skipped: WHY" when the daemons cannot start
# here (not installed, not root, munged or slurmd refusing); any failure
# after they are up is a failure.
#
#   slurm_test.sh LTLMP WORKDIR
set -euo pipefail
ltlmp=$(realpath "$1") work=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
skip() { echo "skipped: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
for c in munged slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$c" >/dev/null || skip "'$c' not found (Debian: slurm-wlm, munge; scripts/setup-debian.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "not root (slurmd runs jobs as their user and must be root)"
SECONDS=0
rm -rf "$work"; mkdir -p "$work"
T=$(mktemp -d /tmp/ltlmp-slurm.XXXXXX)   # short: munge's socket path has a length limit
chmod 755 "$T"
mkdir -p "$T/state" "$T/spool" "$T/log"
cleanup() {
  set +e
  if [ -f "$T/slurm.conf" ]; then SLURM_CONF=$T/slurm.conf scancel --full --quiet --user=root 2>/dev/null; fi
  for d in slurmd slurmctld munged; do
    if [ -f "$T/$d.pid" ]; then kill "$(cat "$T/$d.pid")" 2>/dev/null; fi
  done
  for _ in $(seq 50); do
    alive=0
    for d in slurmd slurmctld munged; do
      [ -f "$T/$d.pid" ] && kill -0 "$(cat "$T/$d.pid")" 2>/dev/null && alive=1
    done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  cp -r "$T/log" "$work/daemon-logs" 2>/dev/null
  rm -rf "$T"
}
trap cleanup EXIT

# munge: a key of our own, on our own socket.
dd if=/dev/urandom of="$T/munge.key" bs=128 count=1 status=none
chmod 600 "$T/munge.key"
munged --force --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munged.seed" 2>"$T/log/munged.err" ||
  skip "munged would not start: $(tail -n 1 "$T/log/munged.err")"

# Ports of our own, so that a Slurm already running here is not disturbed.
port=$(( 20000 + ($$ % 20000) ))
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))
cat > "$T/slurm.conf" <<CONF
ClusterName=ltlmptest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/jobcomp.txt
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -f "$SLURM_CONF" 2>"$T/log/slurmctld.err" || skip "slurmctld would not start: $(tail -n 1 "$T/log/slurmctld.err")"
slurmd -f "$SLURM_CONF" -N localhost 2>"$T/log/slurmd.err" || skip "slurmd would not start: $(tail -n 1 "$T/log/slurmd.err")"
up=0
for _ in $(seq 100); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -qx 'idle'; then up=1; break; fi
  sleep 0.2
done
[ $up -eq 1 ] || skip "the node did not come up in 20 s: $(sinfo -h -N -o '%T %E' 2>&1 | head -n 1); $(tail -n 2 "$T/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
echo "slurm up on localhost in ${SECONDS} s (ports $port, $((port + 1)); $cpus CPUs)"

tiny=$src/tests/sweep/data/tiny.yaml
out=$work/results
mkdir -p "$out"
job=$(sbatch --parsable --array=1-4 --chdir="$work" --output="$work/task-%a.out" \
  --export=ALL,SWEEP="$tiny",OUT="$out",LTLMP="$ltlmp" "$src/bench/sweep/slurm.sbatch") ||
  fail "sbatch refused the array"
echo "submitted array job $job (4 tasks)"
files=$(printf "$out/shard-%s-of-4.jsonl " 1 2 3 4)
sbatch --wait --parsable --dependency=afterok:"$job" --chdir="$work" --output="$work/merge.out" --export=ALL \
  --wrap "$ltlmp sweep merge $tiny $files --out $out/merged.jsonl --ompl-logs $out/ompl --db $out/benchmark.db" \
  >/dev/null || { cat "$work"/task-*.out "$work/merge.out" 2>/dev/null; fail "the array or its merge job failed"; }
cat "$work/merge.out"
/usr/bin/python3 - "$out" "$job" <<'PY'
import json, sqlite3, sys
out, job = sys.argv[1], sys.argv[2]
recs = [json.loads(l) for l in open(f"{out}/merged.jsonl")]
assert len(recs) == 30 and len({r["id"] for r in recs}) == 30, len(recs)
assert all(r["status"] == "solved" and r["valid"] for r in recs)
tasks = {r["machine"]["slurm_array_task"] for r in recs}
assert tasks == {"1", "2", "3", "4"}, tasks
assert {r["shard"] for r in recs} == {f"{i}/4" for i in range(1, 5)}
assert all(r["machine"].get("slurm_job") for r in recs)
assert all(r["machine"].get("slurm_array_job") == job for r in recs), {r["machine"].get("slurm_array_job") for r in recs}
n = sqlite3.connect(f"{out}/benchmark.db").execute("SELECT COUNT(*) FROM runs").fetchone()[0]
assert n == 30, n
print(f"slurm array {job}: 4 tasks, 30 runs merged once each, database of {n} runs")
PY
# Resubmitting some tasks: refused without SHARDS (the array's task count is
# not the sweep's shard count), resumed with it, the task's log appended to.
if sbatch --wait --parsable --array=2-3 --chdir="$work" --output="$work/re-%a.out" \
     --export=ALL,SWEEP="$tiny",OUT="$out",LTLMP="$ltlmp" "$src/bench/sweep/slurm.sbatch" >/dev/null 2>&1; then
  fail "a resubmission of tasks 2-3 without SHARDS was not refused"
fi
grep -q "set SHARDS to the sweep's shard count" "$work/re-2.out" || { cat "$work/re-2.out"; fail "no SHARDS message"; }
sbatch --wait --parsable --array=2-3 --chdir="$work" --output="$work/task-%a.out" \
  --export=ALL,SWEEP="$tiny",OUT="$out",LTLMP="$ltlmp",SHARDS=4 "$src/bench/sweep/slurm.sbatch" >/dev/null ||
  { cat "$work/task-2.out"; fail "the resubmission with SHARDS=4 failed"; }
[ "$(grep -c '^ltlmp sweep: job' "$work/task-2.out")" -eq 2 ] || { cat "$work/task-2.out"; fail "task 2's log was not appended to"; }
"$ltlmp" sweep merge "$tiny" $files -q || fail "runs recorded twice after the resubmission"
echo "resubmitted tasks 2-3: refused without SHARDS; with SHARDS=4 resumed (nothing left to run), logs appended"

# sacct without a database: the job completion log (JobCompType=jobcomp/filetxt).
sacct -c -n -P -o JobID,State,ExitCode > "$work/sacct.txt" 2>&1 || { cat "$work/sacct.txt"; fail "sacct -c failed"; }
[ "$(grep -c '|COMPLETED|0:0' "$work/sacct.txt")" -ge 5 ] || { cat "$work/sacct.txt"; fail "sacct -c lists fewer than 5 completed jobs"; }
echo "sacct -c: $(grep -c '|COMPLETED|' "$work/sacct.txt") completed jobs, $(grep -c '|FAILED|' "$work/sacct.txt") failed (the refused resubmission)"
grep -q "|FAILED|" "$work/sacct.txt" || { cat "$work/sacct.txt"; fail "sacct -c does not list the refused resubmission as FAILED"; }

# bench/sweep/slurm_submit.sh: --time from the budgets, --mem from the
# memory limit, task logs under OUT/logs, isolated runs, the merge after.
sub=$work/submitted
"$src/bench/sweep/slurm_submit.sh" --ltlmp "$ltlmp" --shards 2 --isolate --memory-limit 1000 --wait \
  "$src/tests/sweep/data/kill.yaml" "$sub" -- --chdir="$work" > "$work/submit.out" 2>&1 ||
  { cat "$work/submit.out" "$sub"/logs/*.out 2>/dev/null; fail "slurm_submit.sh: the array or its merge failed"; }
array_job=$(awk '/^array / { print $2 }' "$work/submit.out")
scontrol show job "$array_job" > "$work/array-job.txt"
grep -q "TimeLimit=00:09:00" "$work/array-job.txt" || { cat "$work/array-job.txt"; fail "the array's --time is not 9 minutes (2 runs x (60 + 15) s x 1.25 + 300 s)"; }
grep -q "MinMemoryNode=1512M" "$work/array-job.txt" || { cat "$work/array-job.txt"; fail "the array's --mem is not 1512M"; }
for i in 1 2; do grep -q "shard $i/2" "$sub/logs/task-$i.out" || fail "no task log $sub/logs/task-$i.out"; done
grep -q "4 runs, each recorded once" "$sub/logs/merge.out" || { cat "$sub/logs/merge.out"; fail "the merge job's log"; }
/usr/bin/python3 - "$sub/merged.jsonl" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
assert len(recs) == 4 and all(r["status"] == "solved" and r["valid"] for r in recs), recs
assert all(r["isolated"] == {"memory_mib": 1000, "cpu_s": 150.0} for r in recs), [r["isolated"] for r in recs]
print("slurm_submit.sh: --time=00:09:00, --mem=1512M, logs under OUT/logs, 4 isolated runs merged")
PY

echo "sweep_slurm: passed in $SECONDS s"

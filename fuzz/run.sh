#!/usr/bin/env bash
# Fuzzing campaigns (docs/reliability.md).
#   bash fuzz/run.sh SECONDS [TARGET...]          a campaign: every target (or
#       those named) for SECONDS each, as many at once as there are cores; each
#       target's new inputs are merged into fuzz/corpus/TARGET as soon as it
#       is done (minimised: the smallest set with the same coverage), its
#       findings kept in fuzz/findings/TARGET, and one line appended to
#       fuzz/campaigns.tsv (the cumulative figures docs/reliability.md
#       reports; bash fuzz/summary.sh adds them up).
#   bash fuzz/run.sh --smoke SECONDS [TARGET...]  CI: the same runs on the
#       committed corpus from a fixed seed; the corpus stays as it is. Exit 1
#       on any crash, hang (> 1 s for one input), leak or out-of-memory
#       (> 512 MB in one allocation, > 2 GB in all).
# Builds the fuzz preset first (clang; incremental). Exit 2 on bad usage.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
smoke=0
if [ "${1:-}" = "--smoke" ]; then smoke=1; shift; fi
seconds=${1:-}
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: bash fuzz/run.sh [--smoke] SECONDS [TARGET...]" >&2; exit 2
fi
shift
all=(formula hoa scenario geometry urdf srdf mesh cloud plan sweep)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz/run.sh: no target '$t' (targets: ${all[*]})" >&2; exit 2; }
done
if ! command -v clang++ > /dev/null; then echo "fuzz/run.sh: needs clang++ (Debian's clang)" >&2; exit 2; fi

cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "${LTLMP_JOBS:-$(nproc)}"
bin=$root/build/fuzz/fuzz
work=$(mktemp -d "${TMPDIR:-/tmp}/ltlmp-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
jobs=${LTLMP_FUZZ_JOBS:-$(nproc)}
# Third-party leaks only (each explained in the file).
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# The smoke runs start from a fixed seed: the same mutations on every CI run.
seed=""
if [ "$smoke" -eq 1 ]; then seed="-seed=1"; fi

# One target: fuzzing in slices of at most LTLMP_FUZZ_SLICE seconds (600),
# each a fresh process starting from the inputs the last one found (the
# formula table and the mesh caches keep what every input made — by design:
# a CLI process reads one task — so one process's memory grows with the
# hours); new inputs go to $work/T/new, the committed corpus is only read.
# Then, in a campaign, the merge and the campaigns.tsv line, so that what a
# target found is kept even if another is still running when this script
# is stopped. Prints one result line to $work/T/result.
one() {
  local t=$1 left=$seconds rc=0 slice started=$SECONDS
  local w=$work/$t
  mkdir -p "$w/new" "$w/findings"
  : > "$w/log"
  while [ "$left" -gt 0 ] && [ "$rc" -eq 0 ]; do
    slice=$(( left < ${LTLMP_FUZZ_SLICE:-600} ? left : ${LTLMP_FUZZ_SLICE:-600} ))
    "$bin/fuzz_$t" -max_total_time="$slice" -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=512 \
      -dict="$root/fuzz/dict/$t.dict" -artifact_prefix="$w/findings/" -print_final_stats=1 \
      -close_fd_mask=1 $seed "$w/new" "$root/fuzz/corpus/$t" >> "$w/log" 2>&1 || rc=$?
    left=$((left - slice))
  done
  # libFuzzer also keeps inputs that took over 10 s of wall clock
  # (slow-unit-*): with -timeout=1 in force those are stalls of the machine.
  rm -f "$w/findings"/slow-unit-*
  local fuzzed=$((SECONDS - started))   # a finding ends the slices early
  local execs edges ft findings corpus result=ok
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+).*/\1/p' "$w/log" | awk '{s += $1} END {print s + 0}')
  edges=$( { grep -E '^#[0-9]+' "$w/log" || true; } | tail -1 | sed -nE 's/.* cov: ([0-9]+).*/\1/p')
  ft=$( { grep -E '^#[0-9]+' "$w/log" || true; } | tail -1 | sed -nE 's/.* ft: ([0-9]+).*/\1/p')
  findings=$(find "$w/findings" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then result="FAILED (exit $rc)"; fi
  if [ "$findings" -ne 0 ]; then mkdir -p "$root/fuzz/findings/$t" && cp "$w/findings/"* "$root/fuzz/findings/$t/"; fi
  if [ "$smoke" -eq 0 ]; then
    mkdir -p "$w/merged"
    if "$bin/fuzz_$t" -merge=1 -timeout=5 -rss_limit_mb=2048 "$w/merged" "$root/fuzz/corpus/$t" "$w/new" \
         > "$w/merge.log" 2>&1; then
      rm -rf "$root/fuzz/corpus/$t" && mv "$w/merged" "$root/fuzz/corpus/$t"
    else
      result="$result; merge failed (inputs kept in fuzz/findings/$t/unmerged)"
      mkdir -p "$root/fuzz/findings/$t/unmerged" && cp "$w/new/"* "$root/fuzz/findings/$t/unmerged/" 2> /dev/null || true
    fi
  fi
  corpus=$(find "$root/fuzz/corpus/$t" -type f | wc -l)
  if [ "$smoke" -eq 0 ]; then
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$t" "$fuzzed" "$execs" \
      "${edges:-0}" "${ft:-0}" "$corpus" "$findings" >> "$root/fuzz/campaigns.tsv"
  fi
  printf '%-9s %12s %8s %8s %7s %8s  %s\n' "$t" "$execs" "${edges:-?}" "${ft:-?}" "$corpus" "$findings" "$result" \
    > "$w/result"
  if [ "$result" != ok ]; then
    { grep -E 'ERROR|SUMMARY|oracle|timeout|out-of-memory|^ *#[0-9] ' "$w/log" || true; } | head -12 | sed 's/^/    /' >> "$w/result"
    echo "    input kept in fuzz/findings/$t/" >> "$w/result"
  fi
}
export -f one
export bin work seconds root seed smoke
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'one {}' || true

status=0
printf '%-9s %12s %8s %8s %7s %8s  %s\n' target executions edges features corpus findings result
for t in "${targets[@]}"; do
  if [ -f "$work/$t/result" ]; then cat "$work/$t/result"; else echo "$t: no result (the run was cut short)"; status=1; fi
  if [ -f "$work/$t/result" ] && ! head -1 "$work/$t/result" | grep -q ' ok$'; then status=1; fi
done
exit "$status"

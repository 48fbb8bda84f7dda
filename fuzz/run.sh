#!/usr/bin/env bash
# Fuzzing campaigns (docs/reliability.md).
#   bash fuzz/run.sh SECONDS [TARGET...]          a campaign: every target (or
#       those named) for SECONDS each, as many at once as there are cores; the
#       new inputs are merged into fuzz/corpus/TARGET (minimised: the smallest
#       set with the same coverage), findings kept in fuzz/findings/TARGET, and
#       one line per target appended to fuzz/campaigns.tsv (the cumulative
#       figures docs/reliability.md reports).
#   bash fuzz/run.sh --smoke SECONDS [TARGET...]  CI: the same runs on the
#       committed corpus, which stays as it is; exit 1 on any crash, hang
#       (> 1 s for one input), leak or out-of-memory (> 512 MB).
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
all=(formula hoa scenario geometry urdf srdf mesh plan)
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
# The smoke runs start from a fixed seed: the same mutations on every CI run.
seed=""
[ "$smoke" -eq 1 ] && seed="-seed=1"
# Third-party leaks only (each explained in the file).
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

# One target's run: new inputs go to $work/T/new (the committed corpus is
# read, never written, by the fuzzing itself).
one() {
  local t=$1
  mkdir -p "$work/$t/new" "$work/$t/findings"
  local rc=0
  "$bin/fuzz_$t" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=512 -malloc_limit_mb=512 \
    -dict="$root/fuzz/dict/$t.dict" -artifact_prefix="$work/$t/findings/" -print_final_stats=1 \
    -close_fd_mask=3 $seed "$work/$t/new" "$root/fuzz/corpus/$t" > "$work/$t/log" 2>&1 || rc=$?
  echo "$rc" > "$work/$t/rc"
}
export -f one
export bin work seconds root seed
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'one {}'

status=0
printf '%-9s %12s %8s %8s %7s %8s  %s\n' target executions edges features corpus findings result
for t in "${targets[@]}"; do
  log=$work/$t/log
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+).*/\1/p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  edges=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<< "$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<< "$last")
  findings=$(find "$work/$t/findings" -type f | wc -l)
  rc=$(cat "$work/$t/rc")
  result=ok
  if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then result="FAILED (exit $rc)"; status=1; fi
  # Findings are kept (fuzz/findings is not committed: each becomes a
  # regression test in tests/fuzz once fixed).
  if [ "$findings" -ne 0 ]; then mkdir -p "$root/fuzz/findings/$t"; cp "$work/$t/findings/"* "$root/fuzz/findings/$t/"; fi
  if [ "$smoke" -eq 0 ]; then
    # Merge the new inputs into the committed corpus.
    mkdir -p "$work/$t/merged"
    "$bin/fuzz_$t" -merge=1 -timeout=5 -rss_limit_mb=512 "$work/$t/merged" "$root/fuzz/corpus/$t" "$work/$t/new" \
      > "$work/$t/merge.log" 2>&1 || { echo "fuzz/run.sh: merge of $t failed:"; tail -5 "$work/$t/merge.log"; status=1; continue; }
    rm -rf "$root/fuzz/corpus/$t"
    mv "$work/$t/merged" "$root/fuzz/corpus/$t"
  fi
  corpus=$(ls "$root/fuzz/corpus/$t" | wc -l)
  printf '%-9s %12s %8s %8s %7s %8s  %s\n' "$t" "${execs:-?}" "${edges:-?}" "${ft:-?}" "$corpus" "$findings" "$result"
  if [ "$result" != ok ]; then
    grep -E 'ERROR|SUMMARY|oracle|timeout|out-of-memory|^ *#[0-9] ' "$log" | head -12 | sed 's/^/    /'
    echo "    input kept in fuzz/findings/$t/"
  fi
  if [ "$smoke" -eq 0 ]; then
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$t" "$seconds" "${execs:-0}" \
      "${edges:-0}" "${ft:-0}" "$corpus" "$findings" >> "$root/fuzz/campaigns.tsv"
  fi
done
exit "$status"

#!/usr/bin/env bash
# The cumulative figures of every campaign so far (fuzz/campaigns.tsv) and
# the slowest input of each committed corpus, as the Markdown table
# docs/reliability.md shows.
#   bash fuzz/summary.sh            (after fuzz/run.sh has built the targets)
set -euo pipefail
cd "$(dirname "$0")/.."
tsv=fuzz/campaigns.tsv
bin=build/fuzz/fuzz
[ -f "$tsv" ] || { echo "fuzz/summary.sh: no $tsv yet (run bash fuzz/run.sh SECONDS)" >&2; exit 2; }
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"
echo "| target | fuzzed (h:mm) | campaigns | executions | coverage edges (last) | features (last) | corpus (inputs, kB) | findings | slowest corpus input |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
for t in formula hoa scenario geometry urdf srdf mesh plan sweep; do
  read -r secs runs execs edges ft finds < <(awk -F'\t' -v t="$t" '$2 == t {s += $3; n++; e += $4; ed = $5; f = $6; x += $8}
      END {printf "%d %d %d %d %d %d\n", s, n, e, ed, f, x}' "$tsv")
  files=$(ls "fuzz/corpus/$t" | wc -l)
  kb=$(du -sk "fuzz/corpus/$t" | cut -f1)
  slowest="-"
  if [ -x "$bin/fuzz_$t" ]; then
    # libFuzzer runs file arguments once each and says how long each took.
    slowest=$(find "fuzz/corpus/$t" -type f -print0 | xargs -0 "$bin/fuzz_$t" -rss_limit_mb=2048 2>&1 |
      sed -nE 's/^Executed (.*) in ([0-9]+) ms$/\2 \1/p' | sort -n | tail -1 |
      awk '{n = split($2, p, "/"); printf "%d ms (%s)", $1, p[n]}')
  fi
  printf '| `%s` | %d:%02d | %d | %s | %d | %d | %d, %d | %d | %s |\n' "$t" $((secs / 3600)) $(((secs % 3600) / 60)) \
    "$runs" "$(printf "%'d" "$execs")" "$edges" "$ft" "$files" "$kb" "$finds" "$slowest"
done

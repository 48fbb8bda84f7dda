#!/usr/bin/env bash
# Plots the scale rows of bench_task_planning (docs/results.md, "Scale"):
# search time against the number of objects, one line per strategy, log
# scale; only solved rows of the scale_ scenes are drawn (a strategy's line ends where it ran
# out of its 60 s).
#
#   build/bench/bench/product/bench_task_planning --benchmark_filter='^scale/scale_' \
#       --benchmark_format=csv > scale.csv
#   bash bench/plot/scale.sh scale.csv docs/img/scale_time.svg
#
# Needs gnuplot (Debian: gnuplot-nox) and awk.
set -euo pipefail
csv=${1:?usage: scale.sh BENCH.csv OUT.svg}
out=${2:?usage: scale.sh BENCH.csv OUT.svg}
command -v gnuplot >/dev/null || { echo "scale.sh: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One file per strategy: objects, seconds (solved rows of the default
# location graph only).
awk -F, -v dir="$tmp" '
  /^name,/ { for (i = 1; i <= NF; ++i) { h = $i; gsub(/"/, "", h); col[h] = i } next }
  /^"scale\/scale_/ {
    name = $1; gsub(/"/, "", name); n = split(name, part, "/")
    strat = part[3]
    if ($(col["solved"]) + 0 != 1) next
    printf "%d %g\n", $(col["objects"]), $(col["search_s"]) > (dir "/" strat ".dat")
  }' "$csv"
plots=""
title() {
  case $1 in
    wastar2) echo "weighted A* (w = 2)" ;;
    astar) echo "A*" ;;
    anytime) echo "anytime (until proven optimal, or its 10 s)" ;;
    *) echo "$1" ;;
  esac
}
for s in dijkstra astar wastar2 greedy anytime; do
  f="$tmp/$s.dat"
  [ -s "$f" ] || continue
  sort -n "$f" -o "$f"
  plots+="${plots:+, }'$f' using 1:2 with linespoints title '$(title "$s")'"
done
[ -n "$plots" ] || { echo "scale.sh: no solved scale rows in $csv" >&2; exit 1; }
gnuplot <<GP
set terminal svg size 720,440 font 'sans,12' background rgb 'white'
set output '$out'
set title 'Task planning on the scale family (n objects in 2n locations, 12 to 128; 2 cores)'
set xlabel 'objects n'
set ylabel 'search time (s)'
set logscale y
set format y '10^{%L}'
set key top left
set grid
plot $plots
GP
echo "wrote $out"

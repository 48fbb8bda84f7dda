#!/usr/bin/env bash
# Regenerates every plot of docs/results.md: runs the benchmark rows they
# draw (about 4 minutes on 2 cores), keeps google-benchmark's JSON output in
# docs/data/, and draws SVGs into docs/img/ with bench/plot/plot.py (python3
# and gnuplot; Debian: python3, gnuplot-nox, both installed by
# scripts/setup-debian.sh).
#
#   bash bench/plot/plots.sh            # from the repository root
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v gnuplot >/dev/null || { echo "plots.sh: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 2; }
cmake --preset release >/dev/null
cmake --build --preset release -j "${LTLMP_JOBS:-2}" --target bench_task_planning bench_motion
build/release/bench/product/bench_task_planning --benchmark_filter='^(table51/pr2_2|table52|lazy/phi3)' \
  --benchmark_out=docs/data/bench_task.json --benchmark_out_format=json >/dev/null
build/release/bench/motion/bench_motion --benchmark_filter='Segment' \
  --benchmark_out=docs/data/bench_motion.json --benchmark_out_format=json >/dev/null
python3 bench/plot/plot.py docs/data/bench_task.json docs/data/bench_motion.json docs/img

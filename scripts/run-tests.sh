#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root) and runs the
# whole test suite: the release build with every CTest test (the Slurm one
# when its daemons can start here), then the ASan+UBSan build with the unit
# tests, the ThreadSanitizer build with the concurrency tests, then a short
# run of every fuzz target on its committed corpus (fuzz/run.sh --smoke;
# clang). Prints the elapsed time at each stage. Exits non-zero on any
# failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
jobs="${LTLMP_JOBS:-2}"
stage() { printf '== %s  [%02d:%02d elapsed]\n' "$1" $((SECONDS / 60)) $((SECONDS % 60)); }

stage "release build"
cmake --preset release
cmake --build --preset release -j "$jobs"
# `import ltlmp` for Debian's python3 (/usr/local/lib/python3.X/dist-packages;
# docs/python.md), when the module was built.
if [ -f build/release/python/ltlmp/__init__.py ]; then
  cmake --install build/release --component python
fi
stage "release tests"
ctest --preset release -j "$jobs" -LE slurm
# A single-node Slurm on localhost (tests/sweep_shell/slurm_test.sh starts and
# stops its own munged, slurmctld and slurmd); it reports "skipped: WHY"
# (CTest: not run, not failed) where the daemons cannot start.
stage "slurm test (bench/sweep/slurm.sbatch, an array of 4 tasks)"
slurm_log=$(mktemp)
rc=0
ctest --preset release -L slurm -V > "$slurm_log" 2>&1 || rc=$?
grep -E '^[0-9]+: (skipped|slurm|submitted|sweep)|tests passed|Not Run|Skipped' "$slurm_log" || true
if [ "$rc" -ne 0 ]; then cat "$slurm_log"; rm -f "$slurm_log"; exit 1; fi
rm -f "$slurm_log"

stage "asan build"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
stage "asan unit tests"
ctest --preset asan -j "$jobs"

# Calls from several threads at once (tests/concurrency) under
# ThreadSanitizer: only the libraries they reach are built.
stage "tsan build and concurrency tests"
cmake --preset tsan
cmake --build --preset tsan -j "$jobs"
ctest --preset tsan -j "$jobs"

# Every fuzz target for LTLMP_FUZZ_SECONDS (20) on its committed corpus, two
# at a time: fails on any crash, hang, leak or out-of-memory
# (docs/reliability.md).
stage "fuzz smoke (fuzz/run.sh --smoke ${LTLMP_FUZZ_SECONDS:-20})"
bash fuzz/run.sh --smoke "${LTLMP_FUZZ_SECONDS:-20}"
stage "done"

#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root) and runs the
# whole test suite: the release build with every CTest test, then the
# ASan+UBSan build with the unit tests. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
jobs="${LTLMP_JOBS:-2}"

echo "== release build"
cmake --preset release
cmake --build --preset release -j "$jobs"
# `import ltlmp` for Debian's python3 (/usr/local/lib/python3.X/dist-packages;
# docs/python.md), when the module was built.
if [ -f build/release/python/ltlmp/__init__.py ]; then
  cmake --install build/release --component python
fi
echo "== release tests"
ctest --preset release -j "$jobs"

echo "== asan build"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
echo "== asan unit tests"
ctest --preset asan -j "$jobs"

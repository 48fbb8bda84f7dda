#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root), builds ltlmp and
# runs the main job: a plan of a bundled case study. Extra arguments are
# passed to the planner.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "${LTLMP_JOBS:-2}" --target ltlmp
# The Python module too, installed for Debian's python3 (docs/python.md).
if cmake --build --preset release --target help | grep -q '^ltlmp_python:'; then
  cmake --build --preset release -j "${LTLMP_JOBS:-2}" --target ltlmp_python
  cmake --install build/release --component python >/dev/null
fi
exec build/release/apps/ltlmp plan data/scenarios/baxter.yaml --task phi4 "$@"

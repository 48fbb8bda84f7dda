#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root), builds ltlmp and
# runs the main job: a plan of a bundled case study. Extra arguments are
# passed to the planner.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "${LTLMP_JOBS:-2}" --target ltlmp
exe=build/release/apps/ltlmp
if "$exe" --help 2>/dev/null | grep -qE "^ +plan "; then
  exec "$exe" plan data/scenarios/baxter.yaml --task phi4 "$@"
fi
if "$exe" --help 2>/dev/null | grep -q "task-plan"; then
  exec "$exe" task-plan data/scenarios/baxter.yaml --task phi4 "$@"
fi
exec "$exe" translate -F data/tasks/phi4.ltl "$@"

#!/usr/bin/env bash
# Regenerates the point clouds of panda_scan.yaml from panda_clutter.yaml:
# three simulated depth cameras (240 x 180 pixels, 70 degrees) in front of
# and beside the table, the table scanned apart from the rest (its own
# padding, 0). Run from the repository root after a build:
#   data/scenarios/generate_scan.sh [path/to/ltlmp]
set -euo pipefail
ltlmp=${1:-build/release/apps/ltlmp}
here=data/scenarios
cams=(--camera 1.6,0.0,1.1 --look-at 0.45,0.0,0.0
      --camera 0.5,1.5,1.0 --look-at 0.45,0.0,0.0
      --camera 0.5,-1.5,1.0 --look-at 0.45,0.0,0.0)
common=(--width 240 --height 180 --fov 70 -q)
"$ltlmp" scene scan "$here/panda_clutter.yaml" "${cams[@]}" "${common[@]}" --obstacle table -o "$here/scans/panda_table.ply"
"$ltlmp" scene scan "$here/panda_clutter.yaml" "${cams[@]}" "${common[@]}" --obstacle wall --obstacle crate \
  --obstacle post -o "$here/scans/panda_clutter.ply"

#!/bin/bash
# Zero hand edits (issue 32, docs/results.md "Scene init"): `ltlmp scene init`
# on every arm of the shipped descriptions, then `ltlmp plan --task deliver`
# (three sequenced deliveries) and `ltlmp validate` over seeds 1..N.
#   bash bench/sweep/scene_init_robots.sh [OUT_DIR]   (N=20, ROBOTS="panda ur3 ..." to narrow)
# One line per robot: scene init's time, solved and valid of N, each seed's
# plan + validate wall time (both processes, loading included).
set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
L=${LTLMP:-$ROOT/build/release/apps/ltlmp}
OUT=${1:-/tmp/ltlmp_scene_init}
N=${N:-20}
R=$ROOT/data/robots/example-robot-data/robots; P=$ROOT/data/robots
mkdir -p "$OUT"
declare -A A
A[panda]="--urdf $R/panda_description/urdf/panda.urdf --srdf $R/panda_description/srdf/panda.srdf"
A[ur3]="--urdf $R/ur_description/urdf/ur3_gripper.urdf --srdf $R/ur_description/srdf/ur3_gripper.srdf"
A[ur5]="--urdf $R/ur_description/urdf/ur5_gripper.urdf --srdf $R/ur_description/srdf/ur5_gripper.srdf"
A[ur10]="--urdf $R/ur_description/urdf/ur10_robot.urdf"
A[tiago]="--urdf $R/tiago_description/robots/tiago.urdf"
A[talos]="--urdf $R/talos_data/robots/talos_left_arm.urdf --srdf $R/talos_data/srdf/talos.srdf"
A[pr2]="--urdf $R/pr2_description/urdf/pr2.urdf --srdf $R/pr2_description/srdf/pr2.srdf"
A[baxter]="--urdf $R/baxter_description/urdf/baxter.urdf --srdf $R/baxter_description/srdf/baxter_manipulation.srdf"
A[tiago_dual]="--urdf $R/tiago_description/robots/tiago_dual.urdf --group left --group right"
A[five_joint]="--urdf $ROOT/tests/sceneinit/data/five_joint_arm.urdf"
now() { date +%s.%N; }
for name in ${ROBOTS:-panda ur3 ur5 ur10 tiago talos pr2 baxter tiago_dual five_joint}; do
  scene=$OUT/$name.yaml
  t0=$(now)
  # shellcheck disable=SC2086
  if ! "$L" scene init ${A[$name]} --package-path "$P" -o "$scene" -q > "$OUT/$name.init.log" 2>&1; then
    echo "$name: scene init failed: $(tail -1 "$OUT/$name.init.log")"; continue
  fi
  t1=$(now)
  ok=0; val=0; times=""
  for seed in $(seq 1 "$N"); do
    s0=$(now)
    if "$L" plan "$scene" --task deliver --seed "$seed" --json "$OUT/$name.$seed.json" -q > "$OUT/$name.$seed.log" 2>&1; then
      ok=$((ok + 1))
      if "$L" validate "$scene" "$OUT/$name.$seed.json" > "$OUT/$name.$seed.val" 2>&1; then val=$((val + 1))
      else echo "  $name seed $seed invalid: $(head -2 "$OUT/$name.$seed.val" | tr '\n' ' ')"; fi
    else
      echo "  $name seed $seed not solved: $(tail -1 "$OUT/$name.$seed.log")"
    fi
    times="$times $(awk -v a="$s0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')"
  done
  echo "$name: init $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s; solved $ok/$N valid $val/$N; plan + validate s:$times"
done

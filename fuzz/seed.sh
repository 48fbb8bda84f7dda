#!/usr/bin/env bash
# Seeds each target's corpus (fuzz/corpus/NAME) from the inputs ltlmp ships
# and tests: data/, tests/ and what the release build's `ltlmp` writes (HOA
# of the task formulas, plan files of PR2-1 and blocker_fixed). Run once, or
# again after new data; campaigns (fuzz/run.sh) then grow and minimise the
# corpora, which are committed. Needs build/release (cmake --build --preset
# release).
#   bash fuzz/seed.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
ltlmp=$root/build/release/apps/ltlmp
[ -x "$ltlmp" ] || { echo "fuzz/seed.sh: needs $ltlmp (cmake --build --preset release)" >&2; exit 2; }
c=$root/fuzz/corpus
mkdir -p "$c"/{formula,hoa,scenario,geometry,urdf,srdf,mesh,cloud,plan,sweep}
add() {  # add TARGET FILE: a seed named by its content, so that reruns add nothing twice
  local sum; sum=$(sha1sum "$2" | cut -c1-40)
  cp "$2" "$c/$1/seed-$sum"
}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# Formulas: the task files, every scenario's tasks, and the operators of
# docs/ltl.md that no shipped task uses.
for f in data/tasks/*.ltl; do add formula "$f"; done
for f in data/scenarios/*.yaml data/scenarios/generated/*.yaml tests/*/data/*.yaml; do
  { grep -E '^  [A-Za-z0-9_]+: "' "$f" || true; } | sed -E 's/^  [A-Za-z0-9_]+: "(.*)"$/\1/' | while IFS= read -r formula; do
    printf '%s\n' "$formula" > "$tmp/f"; add formula "$tmp/f"
  done
done
while IFS= read -r formula; do printf '%s\n' "$formula" > "$tmp/f"; add formula "$tmp/f"; done <<'FORMULAS'
a U b
!a U (b & X c)
G(a -> F b) & F c
(a R b) | (c W d) | (e M f)
X X a & N b & !X !c
F(a@L1 & F(b@L2 & F(c@L3)))
true U (false | a) <-> b
a xor b -> (c <-> !d)
# comment line
F(x@y) &
 G !(z@w)
FORMULAS

# HOA: every task formula's DFA (within 10 s, under 64 kB) as `translate --format hoa` writes it (Spot's
# `ltl2tgba -D` form: state-based Buchi), co-safe and LTLf.
for f in "$c"/formula/*; do
  for sem in cosafe ltlf; do
    if timeout 10 "$ltlmp" translate -F "$f" --semantics "$sem" --format hoa > "$tmp/h" 2>/dev/null && [ "$(stat -c %s "$tmp/h")" -lt 65536 ]; then add hoa "$tmp/h"; fi
  done
done

# Scenarios: every shipped and test scene.
for f in data/scenarios/*.yaml data/scenarios/generated/*.yaml data/scenarios/two_arms/*.yaml tests/*/data/*.yaml; do
  add scenario "$f"
done

# Geometry: each scenario with its `geometry: {include: F}` inlined (the
# target reads its input in data/scenarios/geometry, where F lies).
for f in data/scenarios/*.yaml; do
  inc=$(sed -nE 's/^geometry: \{include: geometry\/(.*)\}$/\1/p' "$f")
  [ -n "$inc" ] || continue
  { grep -v '^geometry:' "$f"; echo "geometry:"; sed 's/^/  /' "data/scenarios/geometry/$inc"; } > "$tmp/g"
  add geometry "$tmp/g"
done
# Several arms (robot.arms, handoffs): the two-arm scenes with geometry.
for f in data/scenarios/two_arms/*.yaml; do
  inc=$(sed -nE 's/^geometry: \{include: \.\.\/geometry\/(.*)\}$/\1/p' "$f")
  [ -n "$inc" ] || continue
  { grep -v '^geometry:' "$f"; echo "geometry:"; sed 's/^/  /' "data/scenarios/geometry/$inc"; } > "$tmp/g"
  add geometry "$tmp/g"
done

# Robot descriptions and meshes (meshes under 100 kB: the fuzzer's inputs
# stay small), and one tiny mesh of each kind assimp reads.
for f in data/robots/*.urdf data/robots/example-robot-data/robots/*/urdf/*.urdf; do add urdf "$f"; done
for f in data/robots/example-robot-data/robots/*/srdf/*.srdf; do add srdf "$f"; done
find data/robots \( -name '*.stl' -o -name '*.STL' -o -name '*.dae' -o -name '*.obj' \) -size -100k -print0 |
  while IFS= read -r -d '' f; do add mesh "$f"; done
cat > "$tmp/m.stl" <<'STL'
solid tet
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 1 0
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 0 0 1
vertex 1 0 0
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 0 0 1
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 1 0 0
vertex 0 0 1
vertex 0 1 0
endloop
endfacet
endsolid tet
STL
add mesh "$tmp/m.stl"
printf 'o tet\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > "$tmp/m.obj"
add mesh "$tmp/m.obj"
# Point clouds: one tiny file of each format the reader takes.
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0.1 0 0\n0 0.1 0.2\n3 0 1 2\n' > "$tmp/c.ply"
add cloud "$tmp/c.ply"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 0\n0.05 0.02 0.3\n' > "$tmp/c.pcd"
add cloud "$tmp/c.pcd"
printf '# x y z\n0 0 0\n0.2, 0.1, 0.05\n' > "$tmp/c.xyz"
add cloud "$tmp/c.xyz"
cat > "$tmp/m.dae" <<'DAE'
<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#pa" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#tet"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
DAE
add mesh "$tmp/m.dae"

# Plans: the two-arm Baxter's handoffs and two arms at once with motions
# (arm_joints, motions[].arm, with_previous).
for t in deliver there_and_back at_once; do
  "$ltlmp" plan data/scenarios/two_arms/baxter_handoff.yaml --task "$t" --json "$tmp/p.json" > /dev/null && add plan "$tmp/p.json"
done
# Plans: PR2-1's tasks at task level (task-plan) and with motions (plan),
# and blocker_fixed's infeasible answer with its explanation.
for t in phi1 phi2 phi3; do
  "$ltlmp" task-plan data/scenarios/pr2_1.yaml --task "$t" --json "$tmp/p.json" > /dev/null && add plan "$tmp/p.json"
done
# The makespan cost on PR2-1: stats.makespan and stats.minimised.
"$ltlmp" task-plan data/scenarios/pr2_1.yaml --task phi2 --cost makespan --json "$tmp/p.json" > /dev/null && add plan "$tmp/p.json"
# The multi abstraction on PR2-1 (its one arm): steps with "arm" and "arms".
"$ltlmp" task-plan data/scenarios/pr2_1.yaml --task phi1 --abstraction multi --json "$tmp/p.json" > /dev/null && add plan "$tmp/p.json"
"$ltlmp" plan data/scenarios/pr2_1.yaml --task phi1 -q --json "$tmp/p.json" > /dev/null && add plan "$tmp/p.json"
"$ltlmp" plan data/scenarios/blocker_fixed.yaml --task serve -q --json "$tmp/p.json" > /dev/null || true
[ -s "$tmp/p.json" ] && add plan "$tmp/p.json"
# Sweep files: the shipped ones and the tests', their scenes found as from
# bench/sweep (the target reads its input there).
for f in bench/sweep/*.yaml tests/sweep/data/*.yaml; do
  sed -E 's#^scenario_dir: (\.\./)+data/scenarios#scenario_dir: ../../data/scenarios#' "$f" > "$tmp/s"; add sweep "$tmp/s"
done
for t in formula hoa scenario geometry urdf srdf mesh plan sweep; do echo "$t: $(ls "$c/$t" | wc -l) seeds"; done

# Baxter with both arms (issue 21's must-show): the bottle starts at the
# table's left end, which only the left arm reaches, and must end at its
# right end, which only the right arm reaches. No single arm can do it; the
# left arm hands the bottle to the right one above the middle of the table
# (H). `at_once`: each arm moves an object on its own side, the two arms
# moving at the same time. Motions: `ltlmp plan` (docs/geometry.md
# "Several arms").
name: baxter-handoff
locations:
  - {name: A, labels: [left_end]}
  - {name: B, labels: [right_end]}
  - {name: C, labels: [left_front]}
  - {name: D, labels: [right_front]}
  - {name: E, labels: [left_back]}
  - {name: F, labels: [right_back]}
objects:
  - {name: bottle, at: A}
  - {name: cup, at: C}
  - {name: can, at: D}
location_graph:
  intermediate: [IL, H, IR]
  edges: [[A, IL], [C, IL], [E, IL], [IL, H], [H, IR], [IR, B], [IR, D], [IR, F]]
robot:
  arms:
    - {name: left, at: IL, reach: [A, C, E, IL, H]}
    - {name: right, at: IR, reach: [B, D, F, IR, H]}
  handoff: [H]
tasks:
  deliver: "F(bottle@right_end)"
  there_and_back: "F(bottle@right_end & F(bottle@left_end))"
  at_once: "F(cup@left_back) & F(can@right_back)"

geometry: {include: ../geometry/baxter_two_arms.geometry.yaml}

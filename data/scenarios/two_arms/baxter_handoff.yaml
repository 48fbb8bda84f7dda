# Baxter with both arms (issue 21's must-show): the bottle starts at the
# table's left end, which only the left arm reaches, and must end at its
# right end, which only the right arm reaches. No single arm can do it; the
# left arm hands the bottle to the right one above the middle of the table
# (H). Motions: `ltlmp plan` (docs/geometry.md "Arms").
name: baxter-handoff
locations:
  - {name: A, labels: [left_end]}
  - {name: B, labels: [right_end]}
objects:
  - {name: bottle, at: A}
location_graph:
  intermediate: [IL, H, IR]
  edges: [[A, IL], [IL, H], [H, IR], [IR, B]]
robot:
  arms:
    - {name: left, at: IL, reach: [A, IL, H]}
    - {name: right, at: IR, reach: [B, IR, H]}
  handoff: [H]
tasks:
  deliver: "F(bottle@right_end)"
  there_and_back: "F(bottle@right_end & F(bottle@left_end))"

geometry: {include: ../geometry/baxter_two_arms.geometry.yaml}

# Two arms, one cup: the cup starts where only the left arm reaches and must
# end where only the right arm reaches, and no location of interest is in
# both arms' reach: a handoff over H is the only way (docs/abstractions.md,
# "Several arms"). Task level only (no geometry yet).
name: handoff
locations:
  - {name: A, labels: [left_side]}
  - {name: B, labels: [right_side]}
objects:
  - {name: cup, at: A}
location_graph:
  intermediate: [IL, H, IR]
  edges: [[A, IL], [IL, H], [H, IR], [IR, B]]
robot:
  arms:
    - {name: left, at: IL, reach: [A, IL, H]}
    - {name: right, at: IR, reach: [B, IR, H]}
  handoff: [H]
tasks:
  deliver: "F(cup@right_side)"
  there_and_back: "F(cup@right_side & F(cup@left_side))"

# Baxter's bar (thesis Sec. 5.3, data/scenarios/baxter.yaml) with both arms
# at task level: the left arm serves area A (L1) and the left part of box C
# (L4, L5), the right arm area B (L2, L3) and the back of box C (L6); they
# meet over the middle of the table (H), where one hands an object to the
# other. The reach sets are this scene's assumption (no geometry yet): what
# matters is that the snack, starting on the left, can reach customer 2 on
# the right only by a handoff.
name: baxter_two_arms
locations:
  - {name: L1, labels: [cus1]}    # area A
  - {name: L2, labels: [cus2]}    # area B, front
  - {name: L3, labels: [cus2]}    # area B
  - {name: L4, labels: [trash]}   # box C
  - {name: L5, labels: [trash]}   # box C, left
  - {name: L6, labels: [trash]}   # box C, back
objects:
  - {name: can, at: L2}
  - {name: snack, at: L5}
  - {name: tipjar, at: L6}
location_graph:
  intermediate: [IL, H, IR]
  edges: [[L1, IL], [L4, IL], [L5, IL], [IL, H], [H, IR], [IR, L2], [IR, L3], [IR, L6]]
robot:
  arms:
    - {name: left, at: IL, reach: [IL, H, L1, L4, L5]}
    - {name: right, at: IR, reach: [IR, H, L2, L3, L6]}
  handoff: [H]
tasks:
  phi4: "F(can@trash & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)))"
  trash_can: "F(can@trash)"

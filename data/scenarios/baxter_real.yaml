# Baxter case study (thesis Sec. 5.3, Fig. 5.3, task phi4) on the real Baxter
# description (example-robot-data's baxter.urdf and SRDF); the task level is
# baxter.yaml's, unchanged. Area A serves customer 1 (one spot), area B
# customer 2 (two spots), box C is the trash (three spots). The empty can stands in front, in area B; the snack box and
# the tip jar rest at the side and back spots of box C's area.
# This labelling reproduces the thesis' product sizes exactly (Table 5.1
# Baxter row and Table 5.2: 19,370 manipulation / 8,941 naive nodes), see
# docs/abstractions.md.
name: baxter-real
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
tasks:
  phi4: "F(can@trash & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)))"
  trash_can: "F(can@trash)"

# Robot, obstacles and location poses for `ltlmp plan` (docs/geometry.md):
# the published model, baxter.geometry.yaml's table and arc of locations.
geometry: {include: geometry/baxter_real.geometry.yaml}

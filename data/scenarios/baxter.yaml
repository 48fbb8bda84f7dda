# Baxter case study at task level (thesis Sec. 5.3, Fig. 5.3): the empty can
# in front, the snack box on the left, the tip jar at the back; area A serves
# customer 1, area B customer 2, box C is the trash.
name: baxter
locations:
  - {name: L1, labels: [cus1]}    # area A
  - {name: L2, labels: [cus2]}    # area B
  - {name: L3, labels: [trash]}   # box C
  - {name: L4}                    # in front of the robot
  - {name: L5}                    # left
  - {name: L6}                    # back
objects:
  - {name: can, at: L4}
  - {name: snack, at: L5}
  - {name: tipjar, at: L6}
tasks:
  phi4: "F(can@trash & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)))"
  trash_can: "F(can@trash)"

# PR2-1 case study (thesis Sec. 5.2, Fig. 5.1, tasks phi1, phi2) on the real
# PR2 description (example-robot-data's pr2.urdf and SRDF); the task level
# is pr2_1.yaml's, unchanged. A bar with a preparation area and three
# customers, two serving locations each. Both customer-1 locations are
# initially occupied (by the snack box and the tip jar), so serving drink 1
# to customer 1 needs one of them moved first.
name: pr2-1-real
locations:
  - {name: P1, labels: [prep]}
  - {name: P2, labels: [prep]}
  - {name: A1, labels: [cus1]}
  - {name: A2, labels: [cus1]}
  - {name: B1, labels: [cus2]}
  - {name: B2, labels: [cus2]}
  - {name: C1, labels: [cus3]}
  - {name: C2, labels: [cus3]}
objects:
  - {name: drink1, at: P1}
  - {name: drink2, at: P2}
  - {name: snack, at: A1}
  - {name: tipjar, at: A2}
tasks:
  phi1: "F(drink1@cus1)"
  phi2: "F(drink1@cus2 & drink2@prep & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)) & F(snack@cus3 & F(tipjar@cus3)))"
  phi3: "F(snack@cus1) & F(snack@cus2) & F(snack@cus3)"

# Robot, obstacles and location poses for `ltlmp plan` (docs/geometry.md):
# the published model on a rail along the bar, pr2.geometry.yaml's bar and slots.
geometry: {include: geometry/pr2_1_real.geometry.yaml}

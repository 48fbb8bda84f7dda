# PR2-2 (thesis Sec. 5.4) with k = 4 customers and both of the PR2's arms:
# the left arm serves customers 1 and 2, the right arm customers 3 and 4,
# and both reach the prep area P1/P2 and the bar's middle I, where they may
# hand objects over (the default: every node both reach). Motions: the real
# PR2 standing at the bar (geometry/pr2_2_k4_two_arms.geometry.yaml).
name: pr2_2_k4_two_arms
locations:
  - {name: P1, labels: [prep]}
  - {name: P2, labels: [prep]}
  - {name: C1A, labels: [cus1]}
  - {name: C1B, labels: [cus1]}
  - {name: C2A, labels: [cus2]}
  - {name: C2B, labels: [cus2]}
  - {name: C3A, labels: [cus3]}
  - {name: C3B, labels: [cus3]}
  - {name: C4A, labels: [cus4]}
  - {name: C4B, labels: [cus4]}
objects:
  - {name: snack, at: P1}
  - {name: drink1, at: P2}
  - {name: drink2, at: C1A}
  - {name: tipjar, at: C1B}
robot:
  arms:
    - {name: left, at: I, reach: [I, P1, P2, C1A, C1B, C2A, C2B]}
    - {name: right, at: I, reach: [I, P1, P2, C3A, C3B, C4A, C4B]}
tasks:
  phi3: "F(snack@cus1) & F(snack@cus2) & F(snack@cus3) & F(snack@cus4)"
  phi2: "F(drink1@cus2 & drink2@prep & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)) & F(snack@cus3 & F(tipjar@cus3)) & F(snack@cus4 & F(tipjar@cus4)))"
  deliveries: "F(drink1@cus2) & F(snack@cus4)"

geometry: {include: ../geometry/pr2_2_k4_two_arms.geometry.yaml}

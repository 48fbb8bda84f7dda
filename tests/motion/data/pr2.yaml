# The PR2-1 case study's task-level part (a copy for the motion tests),
# geometry included. Both cus1 slots start occupied (thesis Fig. 5.1a).
name: pr2-test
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
  - {name: drink2, at: B1}
  - {name: snack, at: A1}
  - {name: tipjar, at: A2}
geometry: {include: ../../../data/scenarios/geometry/pr2.geometry.yaml}

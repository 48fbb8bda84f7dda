# The Baxter case study's task-level part (a copy for the motion tests; the
# real one is data/scenarios/baxter.yaml), geometry included.
name: baxter-test
locations:
  - {name: L1, labels: [cus1]}
  - {name: L2, labels: [cus1]}
  - {name: L3}
  - {name: L4, labels: [cus2]}
  - {name: L5, labels: [cus2]}
  - {name: L6, labels: [trash]}
objects:
  - {name: can, at: L3}
  - {name: snack, at: L1}
  - {name: tipjar, at: L5}
geometry: {include: ../../../data/scenarios/geometry/baxter.geometry.yaml}

# Clutter that only geometry reveals (docs/scenarios.md, "Clutter"): a
# two-level shelf on the bar. The snack moves from the lower level up to the
# upper one, then the drink from the bar into the lower level.
name: shelf
locations:
  - {name: L, labels: [lower]}
  - {name: U, labels: [upper]}
  - {name: O1, labels: [out]}
  - {name: O2, labels: [out]}
objects:
  - {name: snack, at: L}
  - {name: drink, at: O1}
tasks:
  stock: "F(snack@upper & F(drink@lower))"

geometry: {include: geometry/shelf.geometry.yaml}

# Clutter that only geometry reveals (docs/scenarios.md, "Clutter"): the
# snack must reach the serving spot T, and a tall bottle stands on F right in
# front of it. At task level nothing is in the way (T is free), so the first
# guide carries the snack straight to T; its motion query fails, the loop
# raises the weights of that segment, and the plan that follows moves the
# bottle out of the way first.
name: blocker
locations:
  - {name: S}
  - {name: F}
  - {name: T, labels: [serve]}
  - {name: P}
objects:
  - {name: snack, at: S}
  - {name: bottle, at: F}
tasks:
  serve: "F(snack@serve)"

geometry: {include: geometry/blocker.geometry.yaml}

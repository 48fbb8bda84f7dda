# An impossible task that only geometry reveals (docs/planner.md, "Dead
# transitions"): the blocker scene with a bottle too wide to grasp. At task
# level the snack goes straight to T; in the geometry every approach to T
# collides with the bottle, which cannot be moved: the place at T is removed
# from the product as a fact of that world state, no guide remains, and
# `ltlmp plan` says `infeasible` and why within seconds (the time limit is
# not waited for). `serve_P` (the snack to P) is feasible as usual.
name: blocker-fixed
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
  serve_P: "F(snack@P)"

geometry: {include: geometry/blocker_fixed.geometry.yaml}

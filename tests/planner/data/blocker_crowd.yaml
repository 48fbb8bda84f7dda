# The fixed-blocker scene (data/scenarios/blocker_fixed.yaml) with two more
# objects that could stand anywhere: the snack cannot be put on T while the
# unmovable bottle stands at F, whatever the cup and the can do. The search
# meets that fact once per arrangement of the cup and the can (12 of them);
# the explanation folds them into one and leads with the root cause, the
# bottle that cannot be moved (issue 35 item 7; tests/planner/clutter_test.cpp).
name: blocker-crowd
locations:
  - {name: S}
  - {name: F}
  - {name: T, labels: [serve]}
  - {name: P}
  - {name: Q}
  - {name: R}
objects:
  - {name: snack, at: S}
  - {name: bottle, at: F}
  - {name: cup, at: Q}
  - {name: can, at: R}
tasks:
  serve: "F(snack@serve)"
geometry: {include: blocker_crowd.geometry.yaml}

# Clutter that only geometry reveals (docs/scenarios.md, "Clutter"): the
# ball must end on a `dest` location, W inside a cabinet or V outside,
# where the cup stands. At task level W is the cheaper (cost 3: carry the
# ball there; V needs the cup moved first, cost 7), and every MOVE to W has
# motions, but the cabinet's doorway is lower than the ball is wide, so the
# HOLD segment into the cabinet fails whatever the motion planner tries; the
# loop raises its weights and the final plan moves the cup and puts the ball
# on V.
name: cabinet
locations:
  - {name: B}
  - {name: W, labels: [dest]}
  - {name: V, labels: [dest]}
  - {name: P}
objects:
  - {name: ball, at: B}
  - {name: cup, at: V}
tasks:
  stow: "F(ball@dest)"
  ball_in: "F(ball@W)"       # impossible with motions: the ball never fits through the doorway

geometry: {include: geometry/cabinet.geometry.yaml}

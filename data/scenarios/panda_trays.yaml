# The Panda reaching into trays (issue 32): six trays on the table, their
# walls taller than the fingers can pass beside an object, so every grasp and
# every place is from above. `deliver` sequences three deliveries; with
# `approach: side` in the geometry the scene is refused, and the message (and
# `ltlmp reach`) says why: the fingers meet the tray walls.
name: panda-trays
locations:
  - {name: A1}
  - {name: A2, labels: [dest1]}
  - {name: A3}
  - {name: A4, labels: [dest2]}
  - {name: B1}
  - {name: B2, labels: [dest3]}
objects:
  - {name: cup, at: A1}
  - {name: jar, at: A3}
  - {name: box, at: B1}
tasks:
  deliver: "F(cup@dest1 & F(jar@dest2 & F(box@dest3)))"
  swap: "F(cup@A3 & F(jar@A1))"

geometry: {include: geometry/panda_trays.geometry.yaml}

# A planar 3-link arm (in the x-z plane) and a pebble on B, 4 cm in front of
# spot A on A's approach line: the gripper's pre-image for the box on A is
# free with the pebble there (the gripper stops short of it), but the
# straight approach from it to the grasp would sweep the gripper through the
# pebble. The pre-images cannot see it; the GRASP controller's approach line
# does (docs/geometry.md, "Controller lines"): the box can be grasped at A
# only once the pebble is moved.
name: planar-approach
locations:
  - {name: A}
  - {name: B}
  - {name: C, labels: [dest]}
  - {name: D}
objects:
  - {name: box, at: A}
  - {name: pebble, at: B}
location_graph:
  intermediate: [I]
  edges: [[A, I], [B, I], [C, I], [D, I]]
tasks:
  box_dest: "F(box@dest)"      # cheapest guide grasps the box at once; only moving the pebble first has motions
geometry:
  robot:
    urdf: ../../../data/robots/planar3.urdf
    base_link: base
    tool_link: tool
    gripper_links: [link3]
    home: [-1.57, 0.0, 0.0]
  locations:
    A: {xyz: [0.75, 0.0, -0.025]}
    B: {xyz: [0.69, 0.0, -0.015]}
    C: {xyz: [0.3, 0.0, 0.375]}
    D: {xyz: [0.2, 0.0, -0.5]}
  objects:
    box: {box: [0.04, 0.04, 0.04]}
    pebble: {box: [0.02, 0.02, 0.02]}
  grasp: {approach: side, approach_axis: x, closing_axis: y, approach_direction: [1, 0], yaw_offsets_deg: [0], pregrasp_distance: 0.10}

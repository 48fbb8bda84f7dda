# A planar 3-link arm (in the x-z plane) and a low shelf over spot A: the small
# box is grasped and lifted under it, but the tall bottle, which fits under
# the board resting, would hit it when lifted by the grasp's 5 cm (and could
# not be lowered onto A when placed). So (A, bottle) has no collision-free
# pre-image: the scene loads, and GRASP/PLACE of the bottle at A are left
# out of the planner's product (docs/geometry.md). Both A and C are `dest`;
# the task-level graph makes A the bottle's nearer one (B-A is one move).
name: planar-shelf
locations:
  - {name: A, labels: [dest]}
  - {name: B}
  - {name: C, labels: [dest]}
  - {name: D}
objects:
  - {name: box, at: D}
  - {name: bottle, at: B}
location_graph:
  intermediate: [I]
  edges: [[B, A], [A, I], [B, I], [C, I], [D, I]]
tasks:
  bottle_dest: "F(bottle@dest)"      # optimal without the shelf: bottle to A (cost 2); with it: to C (cost 3)
  bottle_A: "F(bottle@A)"            # needs exactly the unreachable pair: infeasible
  box_A: "F(box@A)"                  # the box fits: A is reachable for it
geometry:
  robot:
    urdf: ../../../data/robots/planar3.urdf
    base_link: base
    tool_link: tool
    gripper_links: [link3]
    home: [-1.57, 0.0, 0.0]
  obstacles:
    - {name: shelf, box: [0.40, 0.30, 0.04], xyz: [0.75, 0.0, 0.22]}   # board from z = 0.20 to 0.24 over A
  locations:
    A: {xyz: [0.75, 0.0, -0.025]}
    B: {xyz: [0.3, 0.0, 0.375]}
    C: {xyz: [0.55, 0.0, -0.35]}
    D: {xyz: [0.2, 0.0, -0.5]}
  objects:
    box: {box: [0.04, 0.04, 0.04]}
    bottle: {box: [0.04, 0.04, 0.20]}
  grasp: {approach: side, approach_axis: x, closing_axis: y, approach_direction: [1, 0], yaw_offsets_deg: [0]}

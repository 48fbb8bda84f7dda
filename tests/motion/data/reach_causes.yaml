# A scene built to fail each way (tests/motion/test_reach.cpp, `ltlmp
# reach`): the arm (reach_arm.urdf, its first joint turning only +-0.6 rad)
# reaches OK; FAR is beyond its reach (ik); BEHIND is reachable only with the
# first joint outside its limits, or with the arm folded into its base
# (joint_limits, self_collision); CAGE has a wall where the side pre-grasp
# would be and a board where the one from above would be (collision); POST
# has a thin post across the side approach (approach_line); LOW has a board
# just over the can, which a lift would meet (lift_line); `wide` is wider
# than the fingers open anywhere (too_wide).
name: reach-causes
locations:
  - {name: OK}
  - {name: FAR}
  - {name: BEHIND}
  - {name: CAGE}
  - {name: POST}
  - {name: LOW}
objects:
  - {name: can, at: OK}
  - {name: wide, at: FAR}
geometry:
  robot:
    urdf: reach_arm.urdf
    base_link: base
    tool_link: tool
    fingers: {links: [left_finger, right_finger], max_opening: 0.06}
    home: [0, -1.2, 1.2, 0, 0.0, 0]
  obstacles:
    - {name: table, box: [2.4, 2.0, 0.04], xyz: [0.3, 0.0, -0.02], padding: 0}
    - {name: wall, box: [0.02, 0.12, 0.3], xyz: [0.36, -0.3, 0.15]}
    - {name: board, box: [0.16, 0.16, 0.02], xyz: [0.45, -0.3, 0.22]}
    - {name: post, box: [0.01, 0.06, 0.3], xyz: [0.555, 0.0, 0.15]}
    - {name: lid, box: [0.16, 0.16, 0.02], xyz: [0.45, 0.3, 0.135]}
  locations:
    OK: {xyz: [0.45, -0.15, 0.0]}
    FAR: {xyz: [1.2, 0.0, 0.0]}
    BEHIND: {xyz: [-0.5, 0.0, 0.0]}
    CAGE: {xyz: [0.45, -0.3, 0.0]}
    POST: {xyz: [0.6, 0.0, 0.0]}
    LOW: {xyz: [0.45, 0.3, 0.0]}
  objects:
    can: {cylinder: [0.02, 0.10]}
    wide: {box: [0.08, 0.08, 0.1]}
  grasp: {approach_axis: x, closing_axis: y}

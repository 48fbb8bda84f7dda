# A planar arm on a turntable (turntable.urdf: `turn` is a continuous joint)
# and a post at angle 0 that the stretched-out arm cannot pass: from B (at
# angle pi) to C (at -pi/2) the arm turns the short way, across the +-pi
# seam. The home comes from the SRDF's group_state `home`, whose turn of
# 4.8 rad (beyond pi) is read as 4.8 - 2 pi (docs/motion.md).
name: turntable
locations:
  - {name: A}
  - {name: B}
  - {name: C}
objects:
  - {name: box, at: B}
tasks:
  to_C: "F(box@C)"
  to_A: "F(box@A)"
geometry:
  robot:
    urdf: turntable.urdf
    srdf: turntable.srdf
    group: arm
    state: home
    gripper_links: [link3]
  obstacles:
    - {name: post, box: [0.1, 0.1, 1.2], xyz: [0.45, 0.0, 0.1]}
  locations:
    A: {xyz: [0.0, 0.75, -0.025]}
    B: {xyz: [-0.75, 0.0, -0.025]}
    C: {xyz: [0.0, -0.75, -0.025]}
  objects:
    box: {box: [0.04, 0.04, 0.04]}
  grasp: {approach_axis: x, closing_axis: y, yaw_offsets_deg: [0]}

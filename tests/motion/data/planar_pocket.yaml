# A planar 3-link arm (in the x-z plane) with two posts beside its base at ±30°: the first link
# cannot swing past them, so configurations with |j1| < 30° form a pocket
# that no path from outside reaches.
name: planar-pocket
locations:
  - {name: left}
  - {name: right}
objects: []
geometry:
  robot:
    urdf: ../../../data/robots/planar3.urdf
    base_link: base
    tool_link: tool
    gripper_links: [link3]
    home: [-1.57, 0.0, 0.0]
  obstacles:
    - {name: post_up, box: [0.04, 0.2, 0.04], xyz: [0.13, 0.0, 0.075]}
    - {name: post_down, box: [0.04, 0.2, 0.04], xyz: [0.13, 0.0, -0.075]}
  locations:
    left: {xyz: [0.5, 0.0, -0.025]}
    right: {xyz: [0.3, 0.0, 0.375]}

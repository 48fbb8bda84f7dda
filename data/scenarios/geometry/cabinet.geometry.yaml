# Geometry of the cabinet scene (docs/scenarios.md, "Clutter"): Baxter's
# right arm at the case study's table, with a closed cabinet on it around W
# whose only opening is a low doorway at the table top, 0.095 m high. The
# empty gripper reaches W's pre-images in front of the doorway and its
# fingers pass the doorway on the approach; the ball (a sphere 0.10 m across,
# graspable: the fingers open 0.11 m) is wider than the doorway is high in
# every orientation, so no HOLD segment can take it into or out of the
# cabinet, while MOVE segments to W succeed. The lift is 1 cm, so that the
# fingers lifting at W stay inside the doorway. Schema: docs/geometry.md.
robot:
  urdf: ../../robots/baxter_right_arm.urdf
  base_link: base
  tool_link: right_gripper_tool
  fingers: {links: [right_gripper_l_finger, right_gripper_r_finger], max_opening: 0.11}
  collision_skip: ../../robots/baxter_right_arm.skip.yaml
  home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
obstacles:
  - {name: table, box: [0.60, 1.40, 0.04], xyz: [0.72, -0.30, -0.20]}
  - {name: floor, box: [4.0, 4.0, 0.02], xyz: [0.0, 0.0, -0.94], padding: 0}
  # The cabinet around W (0.80, -0.259) on a platform 0.05 high: front wall
  # x 0.71..0.73 with the doorway y -0.359..-0.159, z -0.13..-0.035 (0.095
  # high); sides, back and top closed.
  - {name: platform, box: [0.24, 0.32, 0.05], xyz: [0.83, -0.259, -0.155]}
  - {name: front_left, box: [0.02, 0.06, 0.25], xyz: [0.72, -0.129, -0.055]}
  - {name: front_right, box: [0.02, 0.06, 0.25], xyz: [0.72, -0.389, -0.055]}
  - {name: lintel, box: [0.02, 0.32, 0.105], xyz: [0.72, -0.259, 0.0175]}
  - {name: side_left, box: [0.22, 0.02, 0.25], xyz: [0.84, -0.109, -0.055]}
  - {name: side_right, box: [0.22, 0.02, 0.25], xyz: [0.84, -0.409, -0.055]}
  - {name: back, box: [0.02, 0.32, 0.25], xyz: [0.94, -0.259, -0.055]}
  - {name: top, box: [0.24, 0.32, 0.02], xyz: [0.83, -0.259, 0.08]}
  # Stands 0.05 high under the other locations: the wrist behind a grasp at
  # 5.5 cm stays clear of the table top.
  - {name: stand_B, box: [0.14, 0.14, 0.05], xyz: [0.749, 0.037, -0.155]}
  - {name: stand_V, box: [0.14, 0.14, 0.05], xyz: [0.647, -0.682, -0.155]}
  - {name: stand_P, box: [0.14, 0.14, 0.05], xyz: [0.487, -0.842, -0.155]}
locations:             # on the platform and the stands (z -0.13)
  B: {xyz: [0.749, 0.037, -0.13]}
  W: {xyz: [0.80, -0.259, -0.13]}     # inside the cabinet
  V: {xyz: [0.647, -0.682, -0.13], yaw: -0.6277}
  P: {xyz: [0.487, -0.842, -0.13], yaw: -0.9431}
objects:
  ball: {sphere: 0.05}
  cup: {cylinder: [0.03, 0.04], grasp_height: 0.03}   # carried upright it fits the doorway
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z
  closing_axis: y
  approach_from: [0.064, -0.259]   # side grasps along the ray from the right shoulder
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.01

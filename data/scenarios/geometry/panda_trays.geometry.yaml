# Geometry of the Panda trays scene: the Franka Emika Panda as published, on
# a table with six trays whose walls (7 cm) are taller than the fingers can
# pass at an object's side: only grasps from above reach into them.
# World frame = panda_link0 on the table top. Schema: docs/geometry.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/panda_description/urdf/panda.urdf
  srdf: ../../robots/example-robot-data/robots/panda_description/srdf/panda.srdf
  group: arm
  state: default
  fingers: {links: [panda_leftfinger, panda_rightfinger]}
obstacles:
  - {name: table, box: [1.00, 1.60, 0.04], xyz: [0.35, 0.0, -0.02], padding: 0}
  - {name: tray_A1_0, box: [0.010, 0.105, 0.07], xyz: [0.4587, -0.3276, 0.035], rpy: [0, 0, -0.6202]}
  - {name: tray_A1_1, box: [0.010, 0.105, 0.07], xyz: [0.3813, -0.2724, 0.035], rpy: [0, 0, -0.6202]}
  - {name: tray_A1_2, box: [0.085, 0.010, 0.07], xyz: [0.4476, -0.2613, 0.035], rpy: [0, 0, -0.6202]}
  - {name: tray_A1_3, box: [0.085, 0.010, 0.07], xyz: [0.3924, -0.3387, 0.035], rpy: [0, 0, -0.6202]}
  - {name: tray_A2_0, box: [0.010, 0.105, 0.07], xyz: [0.5967, -0.1085, 0.035], rpy: [0, 0, -0.1799]}
  - {name: tray_A2_1, box: [0.010, 0.105, 0.07], xyz: [0.5033, -0.0915, 0.035], rpy: [0, 0, -0.1799]}
  - {name: tray_A2_2, box: [0.085, 0.010, 0.07], xyz: [0.5585, -0.0533, 0.035], rpy: [0, 0, -0.1799]}
  - {name: tray_A2_3, box: [0.085, 0.010, 0.07], xyz: [0.5415, -0.1467, 0.035], rpy: [0, 0, -0.1799]}
  - {name: tray_A3_0, box: [0.010, 0.105, 0.07], xyz: [0.5964, 0.1301, 0.035], rpy: [0, 0, 0.2148]}
  - {name: tray_A3_1, box: [0.010, 0.105, 0.07], xyz: [0.5036, 0.1099, 0.035], rpy: [0, 0, 0.2148]}
  - {name: tray_A3_2, box: [0.085, 0.010, 0.07], xyz: [0.5399, 0.1664, 0.035], rpy: [0, 0, 0.2148]}
  - {name: tray_A3_3, box: [0.085, 0.010, 0.07], xyz: [0.5601, 0.0736, 0.035], rpy: [0, 0, 0.2148]}
  - {name: tray_A4_0, box: [0.010, 0.105, 0.07], xyz: [0.4578, 0.3488, 0.035], rpy: [0, 0, 0.6511]}
  - {name: tray_A4_1, box: [0.010, 0.105, 0.07], xyz: [0.3822, 0.2912, 0.035], rpy: [0, 0, 0.6511]}
  - {name: tray_A4_2, box: [0.085, 0.010, 0.07], xyz: [0.3912, 0.3578, 0.035], rpy: [0, 0, 0.6511]}
  - {name: tray_A4_3, box: [0.085, 0.010, 0.07], xyz: [0.4488, 0.2822, 0.035], rpy: [0, 0, 0.6511]}
  - {name: tray_B1_0, box: [0.010, 0.105, 0.07], xyz: [0.3263, -0.4895, 0.035], rpy: [0, 0, -0.9828]}
  - {name: tray_B1_1, box: [0.010, 0.105, 0.07], xyz: [0.2737, -0.4105, 0.035], rpy: [0, 0, -0.9828]}
  - {name: tray_B1_2, box: [0.085, 0.010, 0.07], xyz: [0.3395, -0.4237, 0.035], rpy: [0, 0, -0.9828]}
  - {name: tray_B1_3, box: [0.085, 0.010, 0.07], xyz: [0.2605, -0.4763, 0.035], rpy: [0, 0, -0.9828]}
  - {name: tray_B2_0, box: [0.010, 0.105, 0.07], xyz: [0.3256, 0.5100, 0.035], rpy: [0, 0, 1.0027]}
  - {name: tray_B2_1, box: [0.010, 0.105, 0.07], xyz: [0.2744, 0.4300, 0.035], rpy: [0, 0, 1.0027]}
  - {name: tray_B2_2, box: [0.085, 0.010, 0.07], xyz: [0.2600, 0.4956, 0.035], rpy: [0, 0, 1.0027]}
  - {name: tray_B2_3, box: [0.085, 0.010, 0.07], xyz: [0.3400, 0.4444, 0.035], rpy: [0, 0, 1.0027]}
locations:              # a tray's centre each, yawed to face the robot
  A1: {xyz: [0.42, -0.3, 0.0], yaw: -0.6202}
  A2: {xyz: [0.55, -0.1, 0.0], yaw: -0.1799}
  A3: {xyz: [0.55, 0.12, 0.0], yaw: 0.2148}
  A4: {xyz: [0.42, 0.32, 0.0], yaw: 0.6511}
  B1: {xyz: [0.3, -0.45, 0.0], yaw: -0.9828}
  B2: {xyz: [0.3, 0.47, 0.0], yaw: 1.0027}
objects:
  cup: {cylinder: [0.025, 0.14]}
  jar: {cylinder: [0.03, 0.14]}
  box: {box: [0.05, 0.05, 0.14]}
grasp:
  approach_axis: z       # the hand's z points out between the fingers
  closing_axis: y        # panda_finger_joint1/2 slide along y
  approach: any          # `approach: side` finds no grasp into a tray (ltlmp reach says why)
  approach_from: [0.0, 0.0]
  grasps: {side: {angle_step_deg: 15}, top: {angle_step_deg: 30}}
  pregrasp_distance: 0.10
  lift: 0.05

# Universal Robots' UR5 as example-robot-data publishes it (published/example-robot-data/robots/
# ur_description/urdf/ur5_joint_limited_robot.urdf with its collision meshes; BSD, see LICENSE) on the table of
# ur5-table-bins, reaching a point beside the left bin. Its base mesh stands on the table top.
name: ur5-published-bins
description: >
  The published UR5 (ur5_joint_limited_robot.urdf, STL collision meshes) on a table between two parts bins, the
  base allowed to touch the table; lattice 12 x 12 x 12 x 10 x 8 x 8; goal beside the left bin.
arm:
  type: urdf
  urdf: published/example-robot-data/robots/ur_description/urdf/ur5_joint_limited_robot.urdf
  base_link: base_link
  tip_link: tool0
  base: {xyz: [0, 0, 0.75]}
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, 0.725]}
  - {type: box, name: bin_left, size: [0.25, 0.2, 0.2], xyz: [0.45, 0.3, 0.85]}
  - {type: box, name: bin_right, size: [0.25, 0.2, 0.2], xyz: [-0.45, -0.3, 0.85]}
allowed_contacts: [[base_link, table]]
task_grid: {center: [0, 0], cells: [16, 12], cell_size: 0.1, z: 0.8, height_tolerance: 0.05}
graph:
  type: lattice
  steps: [12, 12, 12, 10, 8, 8]
motion: {resolution: 0.05}
start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
goal: {point: [0.55, 0.05]}   # beside the left bin

# A UR5-class 6-joint arm (urdf/ur5.urdf: Universal Robots' published kinematics, primitive collision
# geometry) on a table wipes the table top between two parts bins, or reaches a cell beside them.
# Every joint moves: a joint lattice of 12 x 12 x 12 x 10 x 8 x 8 = 1,105,920 vertices, implicit.
name: ur5-table-bins
description: >
  UR5-class arm (urdf/ur5.urdf) on a table between two parts bins; every joint moves on a lattice of
  12 x 12 x 12 x 10 x 8 x 8 = 1,105,920 vertices; 16 x 12 grid of 0.1 m cells over the table top,
  tool within 0.05 m of z = 0.8.
arm:
  type: urdf
  urdf: arms/urdf/ur5.urdf
  base_link: base_link
  tip_link: tool0
  base: {xyz: [0, 0, 0.75]}
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, 0.725]}
  - {type: box, name: bin_left, size: [0.25, 0.2, 0.2], xyz: [0.45, 0.3, 0.85]}
  - {type: box, name: bin_right, size: [0.25, 0.2, 0.2], xyz: [-0.45, -0.3, 0.85]}
task_grid: {center: [0, 0], cells: [16, 12], cell_size: 0.1, z: 0.8, height_tolerance: 0.05}
graph:
  type: lattice
  steps: [4, 4, 4, 3, 2, 2]
motion: {resolution: 0.05}
start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
goal: {point: [0.55, 0.05]}   # beside the left bin

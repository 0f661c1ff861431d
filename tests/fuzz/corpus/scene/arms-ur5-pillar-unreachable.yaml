# The UR5-class arm of ur5-table-bins with a floor-to-ceiling pillar 0.2 m from its pan axis: the
# upper arm cannot swing past it, and the pan joint stops at +-pi, so the goal pose (pan +2.0) is
# free but cannot be reached from the start (pan -1.0). Every joint moves: 1,105,920 vertices.
name: ur5-pillar-unreachable
description: >
  UR5-class arm (urdf/ur5.urdf) beside a pillar that cuts its pan range in two; the goal pose is free
  but on the other side; lattice of 12 x 12 x 12 x 10 x 8 x 8 = 1,105,920 vertices.
arm:
  type: urdf
  urdf: arms/urdf/ur5.urdf
  base_link: base_link
  tip_link: tool0
  base: {xyz: [0, 0, 0.75]}
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, 0.725]}
  - {type: box, name: pillar, size: [0.08, 0.08, 2.5], xyz: [0, 0.2, 1.25]}
task_grid: {center: [0, 0], cells: [16, 12], cell_size: 0.1, z: 0.8, height_tolerance: 0.05}
graph:
  type: lattice
  steps: [12, 12, 12, 10, 8, 8]
motion: {resolution: 0.05}
start: [-1.0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
goal: {joints: [2.0, -1.5708, 1.5708, -1.5708, -1.5708, 0]}

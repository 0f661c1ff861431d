# Franka's Panda as example-robot-data publishes it (published/example-robot-data/robots/
# panda_description/urdf/panda_collision.urdf, spheres and cylinders; Apache-2.0, see its LICENSE)
# standing on a table whose top is at z = -0.001: link0's and link1's lowest spheres reach below it,
# so the scene allows those two links to touch the table (MoveIt's allowed collision matrix).
name: panda-published-table
description: >
  The published Panda (panda_collision.urdf) on a table it stands on (allowed contacts for
  panda_link0 and panda_link1); lattice 6^7 = 279,936 vertices; 10 x 10 grid of 0.1 m cells.
arm:
  type: urdf
  urdf: published/example-robot-data/robots/panda_description/urdf/panda_collision.urdf
  base_link: panda_link0
  tip_link: panda_link8
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, -0.026]}
allowed_contacts: [[panda_link0, table], [panda_link1, table]]
task_grid: {center: [0.4, 0], cells: [10, 10], cell_size: 0.1, z: 0.3, height_tolerance: 0.1}
graph: {type: lattice, steps: 6}
motion: {resolution: 0.05}
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
goal: {point: [0.45, 0.0]}

# KUKA's LBR iiwa 14 (seven joints) as bullet3 publishes it (published/bullet3/data/kuka_iiwa/model.urdf,
# BSD-licensed by its authors inside zlib-licensed bullet3 data; relative mesh paths, its STL collision
# meshes as published), standing on a table and reaching into a shelf's middle compartment. Its base mesh
# stands on the table top.
name: kuka-published-table-shelf
description: >
  The published KUKA iiwa (bullet3's model.urdf, STL collision meshes) on a table in front of a
  three-board shelf, the base allowed to touch the table; lattice 10 x 8 x 6 x 8 x 6 x 8 x 3; the task
  plane is the middle compartment's (z = 0.4, tool within 0.05 m); the goal lies inside it.
arm:
  type: urdf
  urdf: published/bullet3/data/kuka_iiwa/model.urdf
  base_link: lbr_iiwa_link_0
  tip_link: lbr_iiwa_link_7
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, -0.025]}
  - {type: box, name: board_low, size: [0.3, 0.8, 0.02], xyz: [0.8, 0, 0.25]}
  - {type: box, name: board_mid, size: [0.3, 0.8, 0.02], xyz: [0.8, 0, 0.55]}
  - {type: box, name: board_top, size: [0.3, 0.8, 0.02], xyz: [0.8, 0, 0.85]}
  - {type: box, name: back, size: [0.02, 0.8, 0.86], xyz: [0.96, 0, 0.43]}
  - {type: box, name: side_left, size: [0.3, 0.02, 0.86], xyz: [0.8, 0.41, 0.43]}
  - {type: box, name: side_right, size: [0.3, 0.02, 0.86], xyz: [0.8, -0.41, 0.43]}
allowed_contacts: [[lbr_iiwa_link_0, table]]
task_grid: {center: [0.5, 0], cells: [10, 10], cell_size: 0.08, z: 0.4, height_tolerance: 0.05}
graph:
  type: lattice
  steps: [10, 8, 6, 8, 6, 8, 3]
motion: {resolution: 0.05}
start: [0, 0.5, 0, -1.6, 0, 1.0, 0]
goal: {point: [0.7, 0.1]}   # inside the middle compartment

# Kinova's Jaco2 (j2s6s200, six joints and a two-finger hand) as example-robot-data publishes it
# (published/example-robot-data/robots/kinova_description/robots/kinova.urdf, BSD; its fixed joints carry
# <axis xyz="0 0 0"/>, which urdfdom accepts), on a table beside a parts bin. Its Collada collision meshes
# are decimated to at most 1500 triangles each (6.7 MB to 309 KB: see the folder's README.md). Its base
# mesh stands on the table top.
name: kinova-published-table-bin
description: >
  The published Kinova Jaco2 (kinova.urdf, decimated Collada collision meshes) on a table beside a parts
  bin, the base allowed to touch the table; lattice 12 x 10 x 10 x 8 x 8 x 6; goal just in front of the bin.
arm:
  type: urdf
  urdf: published/example-robot-data/robots/kinova_description/robots/kinova.urdf
  srdf: published/example-robot-data/robots/kinova_description/srdf/kinova.srdf
  base_link: base
  tip_link: j2s6s200_end_effector
  base: {xyz: [0, 0, 0.75]}
obstacles:
  - {type: box, name: table, size: [1.6, 1.2, 0.05], xyz: [0, 0, 0.725]}
  - {type: box, name: bin, size: [0.25, 0.2, 0.2], xyz: [0.45, 0.3, 0.85]}
allowed_contacts: [[j2s6s200_link_base, table]]
task_grid: {center: [0, 0], cells: [16, 12], cell_size: 0.1, z: 0.85, height_tolerance: 0.05}
graph:
  type: lattice
  steps: [12, 10, 10, 8, 8, 6]
motion: {resolution: 0.05}
start: [4.71, 2.62, 1.0, 4.2, 1.44, 1.32]
goal: {point: [0.45, 0.15]}   # just in front of the bin (y 0.2 to 0.4)

# panda-shelf on a fine lattice: the Panda-class 7-joint arm (urdf/panda.urdf) with 16 values per
# joint, 16^7 = 268,435,456 vertices, 128 times panda-shelf's 8^7. Far more than a scene maps to task
# cells at load (2^22): each vertex's task cell is computed when something first asks for it, so the
# memory grows with the vertices the search touches. What needs every vertex's cell is refused on
# such a lattice (cover). The goal is a joint configuration, the pose in the middle compartment that
# OSP reaches in panda-shelf; a point goal would load too (its vertices found by a pruned walk of the
# lattice, environments/README.md "Large lattices").
name: panda-fine-shelf
description: >
  Panda-class arm (urdf/panda.urdf) in front of panda-shelf's three-board shelf, every joint on a
  lattice of 16^7 = 268,435,456 vertices whose task cells are computed as the search touches them;
  the goal is a joint pose inside the middle compartment (cover needs every vertex's cell: refused
  on this lattice).
arm:
  type: urdf
  urdf: urdf/panda.urdf
  base_link: panda_link0
  tip_link: tool
obstacles:
  - {type: box, name: floor, size: [2, 2, 0.02], xyz: [0, 0, -0.011]}
  - {type: box, name: board_low, size: [0.3, 0.8, 0.02], xyz: [0.7, 0, 0.3]}
  - {type: box, name: board_mid, size: [0.3, 0.8, 0.02], xyz: [0.7, 0, 0.6]}
  - {type: box, name: board_top, size: [0.3, 0.8, 0.02], xyz: [0.7, 0, 0.9]}
  - {type: box, name: back, size: [0.02, 0.8, 0.9], xyz: [0.86, 0, 0.45]}
  - {type: box, name: side_left, size: [0.3, 0.02, 0.9], xyz: [0.7, 0.41, 0.45]}
  - {type: box, name: side_right, size: [0.3, 0.02, 0.9], xyz: [0.7, -0.41, 0.45]}
task_grid: {origin: [0.1, -0.5], cells: [10, 10], cell_size: 0.08, z: 0.45, height_tolerance: 0.06}
graph: {type: lattice, steps: 16}
motion: {resolution: 0.05}
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # Franka's "ready" pose (not a vertex: snapped, checked)
goal: {joints: [1.2417, 1.7628, -2.0695, -1.7852, -1.2417, 3.2139, 2.8973]}   # panda-shelf's goal pose

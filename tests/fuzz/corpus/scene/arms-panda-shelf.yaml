# A Panda-class 7-joint arm (urdf/panda.urdf: Franka's published kinematics and joint limits,
# primitive collision geometry) reaches into the middle compartment of a shelf. Every joint moves: a
# joint lattice of 8^7 = 2,097,152 vertices, implicit.
name: panda-shelf
description: >
  Panda-class arm (urdf/panda.urdf) in front of a three-board shelf; every joint moves on a lattice of
  8^7 = 2,097,152 vertices; the task plane is the middle compartment's (z = 0.45, tool within 0.06 m),
  a 10 x 10 grid of 0.08 m cells; the goal lies inside the compartment.
arm:
  type: urdf
  urdf: arms/urdf/panda.urdf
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
graph: {type: lattice, steps: 2}
motion: {resolution: 0.05}
start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]   # Franka's "ready" pose
goal: {point: [0.7, 0.1]}

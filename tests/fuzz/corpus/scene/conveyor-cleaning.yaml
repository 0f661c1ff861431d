# Cleaning under a conveyor (the thesis's motivating task, ch. 1-2): a wall-mounted planar 3-link arm
# sweeps a cleaning head 10 cm above the floor, in among the conveyor's legs, around a building column
# and two piles of spilled material. The conveyor (belt, legs, rails, X braces) is one Collada mesh;
# the arm's plane z = 0 cuts its legs, the column and the piles, while the rails, braces and belt
# pass above the arm.
name: conveyor-cleaning
description: >
  Planar 3-link arm (0.7, 0.5, 0.3 m) mounted on a wall, cleaning the floor under a 2 m conveyor
  (meshes/conveyor.dae) among its legs, a column and spill piles; 30 x 16 grid of 0.1 m cells,
  16-sheet graph.
arm:
  type: planar
  self_collision: true
  base: {xyz: [0, -0.85, 0]}
  links:
    - {length: 0.7, limits: [0.0, 3.14159], geometry: [{type: capsule, radius: 0.05}]}
    - {length: 0.5, limits: [-2.5, 2.5], geometry: [{type: capsule, radius: 0.05}]}
    - {name: cleaning_head, length: 0.3, limits: [-2.5, 2.5], geometry: [{type: capsule, radius: 0.04},
                                                                         {type: sphere, name: brush, radius: 0.07, xyz: [0.3, 0, 0]}]}
obstacles:
  # the floor is at z = -0.1; the conveyor stands on it, centred over y = 0.2
  - {type: mesh, name: conveyor, file: meshes/conveyor.dae, xyz: [0, 0.2, -0.1]}
  - {type: box, name: wall, size: [4.0, 0.2, 2.5], xyz: [0, -1.05, 1.1]}
  - {type: mesh, name: column, file: meshes/cylinder.obj, scale: [0.5, 0.5, 3.0], xyz: [1.15, 0.9, 1.1]}
  - {type: sphere, name: spill_pile_a, radius: 0.22, xyz: [-0.5, 0.3, -0.1]}
  - {type: sphere, name: spill_pile_b, radius: 0.18, xyz: [0.55, -0.2, -0.1]}
task_grid:
  origin: [-1.5, -0.9]
  cells: [30, 16]
  cell_size: 0.1
graph:
  type: sheets
  phi_samples: 8
motion:
  resolution: 0.02   # rad: at most 3 cm of tool travel per check
start: [2.0, -1.0, -0.5]
goal:
  point: [-0.85, -0.35]  # west, round the spill pile under the belt

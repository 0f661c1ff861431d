arm:
  type: serial
  joints:
    - {type: revolute, axis: [0, 0, 1], xyz: [0, 0, 0], limits: [-3.14, 3.14]}
    - {type: prismatic, axis: [0, 0, 0], xyz: [1, 0, 0], limits: [5, -5]}
task_grid: {center: [0, 0], cells: [4, 4], cell_size: 0.5, z: 1e400, height_tolerance: -1}
graph: {type: lattice, steps: [1048576, 1048576]}
start: [0, 0]
goal: {joints: [0]}

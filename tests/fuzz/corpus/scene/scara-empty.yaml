# The ch. 3.4 laboratory experiment without obstacles (fig. 3-3): the SCARA of scara-buckets.yaml with
# its spherical end-effector over the same floor and grid, nothing on the floor. What bounds the
# coverage is the arm's reach (joint limits, the elbow held on the start's side) and the grid.
name: scara-empty
description: >
  SCARA (a1 = 0.50 m, a2 = 0.40 m) with a 4 cm spherical tool 0.10 m above an empty floor on an
  18 x 18 grid of 0.1 m cells: the empty workspace of thesis fig. 3-3.
arm:
  type: scara
  base: {xyz: [0, 0, 0.55]}
  links:
    - {name: upper_arm, length: 0.50, limits: [-2.2, 2.2]}
    - {name: forearm, length: 0.40, limits: [-2.6, 2.6]}
    - {name: quill, limits: [-0.45, 0.0]}      # m along +z from the end of the forearm
    - {name: tool, continuous: true, geometry: [{type: sphere, name: tool_ball, radius: 0.04}]}
obstacles:
  - {type: box, name: floor, size: [2.0, 2.0, 0.02], xyz: [0, 0, -0.01]}
task_grid:
  center: [0, 0]
  cells: [18, 18]
  cell_size: 0.1
  z: 0.10                 # the tool height; the quill is held there
  height_tolerance: 0.01
graph:
  type: sheets
motion:
  resolution: 0.01
start: [2.0, 0.9, -0.45, 0]
goal:
  point: [-0.25, -0.45]   # where scara-buckets has bucket d's far side: any plan and cover run work here too

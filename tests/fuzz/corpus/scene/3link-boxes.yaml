# A planar 3-link arm (ch. 4.4) among boxes: the redundant arm's graph has 16 IK sheets, one per tool
# angle phi = 0, pi/4, ..., 7pi/4 and elbow (table 4.1), joined by the eq. 4.4 / 4.5 edges and by phi
# edges. Links may also hit each other (self_collision: true).
name: 3link-boxes
description: >
  Planar 3-link arm (links 4, 3, 2; shoulder continuous, elbow and wrist +-2.5 rad) on a 20 x 20
  task grid of 1 m cells among boxes and a mesh crate; the 16-sheet graph of ch. 4.4.
arm:
  type: planar
  self_collision: true
  links:
    - {length: 4, continuous: true, geometry: [{type: capsule, radius: 0.2}]}
    - {length: 3, limits: [-2.5, 2.5], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 2, limits: [-2.5, 2.5], geometry: [{type: capsule, radius: 0.15}]}
obstacles:
  - {type: box, name: east_block, size: [1.0, 4.0, 2.0], xyz: [6.0, 0.5, 0]}
  - {type: box, name: north_bar, size: [6.0, 0.6, 2.0], xyz: [-2.0, 6.0, 0], rpy: [0, 0, -0.4]}
  - {type: cylinder, name: south_column, radius: 0.8, length: 2.0, xyz: [1.5, -6.0, 0]}
  # box.obj is 1 x 0.6 x 0.4 m; scaled to a 2 x 1.8 x 2 m crate
  - {type: mesh, name: west_crate, file: meshes/box.obj, scale: [2, 3, 5], xyz: [-6.5, -2.0, 0], rpy: [0, 0, 0.8]}
task_grid:
  center: [0, 0]
  cells: [20, 20]
  cell_size: 1
graph:
  type: sheets
  phi_samples: 8
motion:
  resolution: 0.02
start: [0.3, 0.6, 0.6]
goal:
  point: [5.5, -5.5]  # south-east, past the east block

# The thesis's manipulator experiment (ch. 7.4.6): a planar 2-link arm, links 5 and 5, both joints
# limited to [-2pi/3, 2pi/3], its base at the centre of a 20 x 20 task grid of 1 m cells, here among
# obstacles that rise out of the arm's plane (z = 0) so that they stop links as well as the tool.
name: 2link-boxes
description: >
  Thesis 2-link planar arm (a1 = a2 = 5, joint limits +-2pi/3) on a 20 x 20 task grid among four
  boxes and a mesh pillar; the double-sheet graph of ch. 4.3.
arm:
  type: planar
  base: {xyz: [0, 0, 0]}
  links:
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
obstacles:
  - {type: box, name: east_block, size: [1.6, 3.0, 2.0], xyz: [7.2, -1.0, 0]}
  - {type: box, name: north_wall, size: [5.0, 0.8, 2.0], xyz: [-1.5, 7.0, 0], rpy: [0, 0, 0.3]}
  - {type: box, name: south_post, size: [1.2, 1.2, 2.0], xyz: [2.5, -6.5, 0]}
  - {type: box, name: south_west_crate, size: [1.5, 2.5, 2.0], xyz: [-3.0, -7.0, 0], rpy: [0, 0, 0.5]}
  # cylinder.stl: radius 0.3 m, length 0.8 m, axis z; scaled to a pillar of radius 0.9 m and 2.4 m high
  - {type: mesh, name: west_pillar, file: meshes/cylinder.stl, scale: [3, 3, 3], xyz: [-6.5, -3.5, 0]}
task_grid:
  center: [0, 0]
  cells: [20, 20]
  cell_size: 1
graph:
  type: sheets        # the double sheet: elbow up and elbow down joined by eq. 4.4 edges
motion:
  resolution: 0.02    # rad between checked configurations (0.2 m at the tip)
start: [-1.2, 1.0]
goal:
  point: [-6.5, 4.5]  # round the north wall, far from the start

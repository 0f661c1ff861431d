# The thesis's 2-link arm (ch. 7.4.6) with a goal that is free but cut off: a thin radial wall
# stands along the +y axis from 2 m to 10.5 m from the base. The goal's one arm solution inside the
# joint limits (theta1 = 102 deg, elbow 32 deg) is collision-free, but to get there link 1 must turn
# past 90 deg through the wall, and the joint limits (+-120 deg) forbid going the other way round.
# So the goal states are valid and sampling planners keep sampling; a sensor-based search proves
# that no goal vertex can be reached (unreachable: true).
name: 2link-unreachable-wall
description: >
  Thesis 2-link planar arm (a1 = a2 = 5, joint limits +-2pi/3), 20 x 20 task grid; the goal
  (-4.5, 8.5) is collision-free but lies behind a radial wall that link 1 cannot pass.
arm:
  type: planar
  links:
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 5, limits: [-2.0943951023931957, 2.0943951023931957], geometry: [{type: capsule, radius: 0.2}]}
obstacles:
  - {type: box, name: radial_wall, size: [0.1, 8.5, 2.0], xyz: [0, 6.25, 0]}
  - {type: box, name: east_block, size: [1.6, 3.0, 2.0], xyz: [7.2, -1.0, 0]}
task_grid:
  center: [0, 0]
  cells: [20, 20]
  cell_size: 1
graph:
  type: sheets
motion:
  resolution: 0.02
start: [0.2, 1.0]
goal:
  point: [-4.5, 8.5]
